// A conditional via point (model file `active_when`) in both formulations: while the elbow angle is
// inside its range the path runs through it, outside it runs straight past it, each side equal to
// the hand-computed polyline; the formulations agree, and the moment arm is -dL/dq by central
// differences away from the switch.
#include "formulations/FormulationFactory.h"
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsim;

namespace {

const char* kModel = R"(
bodies:
  - {name: arm, mass: 2, inertia: [0.02, 0.004, 0.02]}
  - {name: forearm, mass: 1.5, inertia: [0.01, 0.002, 0.01]}
joints:
  - {name: shoulder, type: revolute, parent: ground, child: arm}
  - name: elbow
    type: revolute
    parent: arm
    child: forearm
    parent_frame: {location: [0, -0.3, 0], axis: [0, 0, 1]}
muscles:
  - name: flexor
    max_isometric_force: 800
    optimal_fiber_length: 0.2
    path:
      - {body: arm, location: [0.02, -0.05, 0]}
      - {body: arm, location: [0.04, -0.28, 0.01], active_when: {joint: elbow, range_deg: [30, 150]}}
      - {body: forearm, location: [0.02, -0.08, 0]}
)";

using V = std::array<double, 3>;
V rotZ(const V& p, double a) {
    return {std::cos(a) * p[0] - std::sin(a) * p[1], std::sin(a) * p[0] + std::cos(a) * p[1], p[2]};
}
V plus(const V& a, const V& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
double dist(const V& a, const V& b) {
    return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

/// The path by hand: the arm turned by s about ground z, the forearm by e more about the elbow.
double handLength(double s, double e) {
    const V O = rotZ({0.02, -0.05, 0}, s), M = rotZ({0.04, -0.28, 0.01}, s);
    const V I = plus(rotZ({0, -0.3, 0}, s), rotZ({0.02, -0.08, 0}, s + e));
    const bool active = e >= 30 * M_PI / 180 && e <= 150 * M_PI / 180;
    return active ? dist(O, M) + dist(M, I) : dist(O, I);
}

}  // namespace

TEST(ConditionalPoints, BothFormulationsSwitchThePointWithTheElbowAngle) {
    const model::ModelDescription d = model::parseModel(kModel, "conditional.yaml");
    ASSERT_TRUE(d.muscles[0].path[1].isConditional());
    auto nat = formulations::makeFormulation(d, "natural");
    auto sim = formulations::makeFormulation(d, "simbody");
    const double h = 1e-6;
    int inside = 0, outside = 0;
    for (double s : {-0.4, 0.3})
        for (int k = 0; k <= 40; ++k) {
            const double e = -0.5 + 3.3 * k / 40;
            const double L = handLength(s, e);
            for (formulations::Formulation* f : {nat.get(), sim.get()}) {
                f->setState(0.0, {s, e}, {0.0, 0.0});
                EXPECT_NEAR(f->calcMuscleLength(0), L, 1e-14) << "elbow " << e;
            }
            const bool near = std::abs(e - 30 * M_PI / 180) < 2 * h || std::abs(e - 150 * M_PI / 180) < 2 * h;
            if (near) continue;
            (e >= 30 * M_PI / 180 && e <= 150 * M_PI / 180 ? inside : outside) += 1;
            const double fd = -(handLength(s, e + h) - handLength(s, e - h)) / (2 * h);
            for (formulations::Formulation* f : {nat.get(), sim.get()}) {
                f->setState(0.0, {s, e}, {0.0, 0.0});
                EXPECT_NEAR(f->calcMomentArm(0, 1), fd, 1e-8) << "elbow " << e;
            }
        }
    EXPECT_GT(inside, 10);
    EXPECT_GT(outside, 10);
}
