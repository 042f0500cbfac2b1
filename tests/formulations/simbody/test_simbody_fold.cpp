// SimbodyModel::Options::foldGroundWelds (the forward-dynamics system): bodies welded to Ground
// folded into it must leave the motion, the energy, the muscle paths and every point's location
// as they are with the welds as Simbody mobilizers. The model welds a torso to Ground and a
// clavicle to the torso, both with offset and rotated joint frames, hangs a two-link arm from the
// clavicle, and runs an active, fatiguing muscle from the torso over a cylinder fixed on the
// clavicle to the forearm; a load on the torso (which cannot move) and one on the forearm in body
// axes.
#include "formulations/Formulation.h"
#include "formulations/simbody/RkfStepper.h"
#include "formulations/simbody/SimbodyBuilder.h"
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using namespace fsim;
using fsim::formulations::Vec3;
using fsim::formulations::simbody::RkfStepper;
using fsim::formulations::simbody::SimbodyModel;

namespace {

const char* kFoldYaml = R"(
name: fold
gravity: [0, -9.80665, 0]
bodies:
  - {name: torso, mass: 20, center_of_mass: [0.01, -0.2, 0.02], inertia: [0.3, 0.15, 0.3],
     points: {origin: [0.05, -0.05, 0.12]}}
  - {name: clavicle, mass: 0.5, center_of_mass: [0.03, 0, 0.01], inertia: [0.002, 0.001, 0.002]}
  - {name: arm, mass: 1.86, center_of_mass: [0, -0.18, 0], inertia: [0.0148, 0.0046, 0.0132],
     points: {elbow_center: [0.006, -0.29, -0.012]}}
  - {name: forearm, mass: 1.53, center_of_mass: [0, -0.18, 0], inertia: [0.0193, 0.0016, 0.0201],
     points: {insertion: [-0.003, -0.024, 0.001], hand: [0, -0.3, 0]}}
joints:
  - name: torso_fixed
    type: fixed
    child: torso
    parent_frame: {location: [0.1, 1.2, -0.05], axis: [0.1, 0.2, 1], reference: [1, 0, -0.1]}
    child_frame: {location: [0.02, 0, 0.01], axis: [0, 0.1, 1], reference: [1, 0, 0]}
  - name: clavicle_weld
    type: weld
    parent: torso
    child: clavicle
    parent_frame: {location: [0, -0.02, 0.15], axis: [0.2, 0, 1], reference: [1, 0.1, -0.2]}
  - name: shoulder
    type: revolute
    parent: clavicle
    child: arm
    parent_frame: {location: [0.02, -0.01, 0.03], axis: [-0.06, 0.0023, 0.998]}
    initial_angle_deg: 20
  - name: elbow
    type: revolute
    parent: arm
    child: forearm
    parent_frame: {location: elbow_center, axis: [0.0494, 0.0366, 0.998]}
    initial_angle_deg: 80
loads:
  - {name: on_torso, body: torso, point: [0.1, 0, 0], force: [5, 0, 0], expressed_in: ground}
  - {name: hand_load, body: forearm, point: hand, force: [0, -20, 3], expressed_in: body}
wrap_objects:
  - {name: knob, type: cylinder, body: clavicle, translation: [0.03, -0.06, 0.05], radius: 0.02, length: 0.2}
muscles:
  - name: flexor
    max_isometric_force: 800
    optimal_fiber_length: 0.2
    tendon_slack_length: 0.1
    path:
      - {body: torso, location: origin}
      - {body: forearm, location: insertion}
    wraps: [{object: knob}]
    fatigue: {preset: paper}
    activation: {type: constant, value: 0.4}
analysis: {start_time: 0, end_time: 1, frame_rate: 100}
)";

std::unique_ptr<SimbodyModel> build(const model::ModelDescription& desc, bool fold) {
    SimbodyModel::Options o;
    o.activationFunctions = true;
    o.foldGroundWelds = fold;
    return formulations::simbody::buildSimbodyModel(desc, o);
}

}  // namespace

// The same equations: at 101 states along 1 s of the swing (the welds-as-mobilizers system
// integrated at 1e-8; the fatigue state it reached given to the other), both systems give the
// same derivatives (q' and u'), the same energy (kinetic + gravity + the muscle's passive energy;
// the folded bodies' weight is a constant) and the same muscle path over the wrap. Tolerances: round-off
// of the frames composed once (folded) or by Simbody at every realization, relative to the
// values' scale: 1e-12 on u' (~10 rad/s^2) and on the energy (~50 J), 1e-14 m on the path.
TEST(SimbodyFold, WeldsFoldedIntoGroundKeepTheEquationsEnergyAndPaths) {
    const model::ModelDescription desc = model::parseModel(kFoldYaml, "fold.yaml");
    auto a = build(desc, false), b = build(desc, true);
    EXPECT_EQ(a->matter.getNumBodies(), 5);  // Ground, torso, clavicle, arm, forearm
    EXPECT_EQ(b->matter.getNumBodies(), 3);  // Ground, arm, forearm
    SimTK::State sa = a->state, sb = b->state;
    a->system.realize(sa, SimTK::Stage::Instance);
    b->system.realize(sb, SimTK::Stage::Instance);
    ASSERT_EQ(sa.getNY(), sb.getNY());
    RkfStepper stepper(a->system, 1e-8);
    stepper.initialize(sa);
    double dydot = 0, de = 0, dl = 0, overStraight = 0, swing = 0, lMin = 1e9, lMax = 0;
    const double q0 = sa.getQ()[1];
    for (int k = 0; k <= 100; ++k) {
        while (sa.getTime() < 0.01 * k) stepper.step(sa, 0.01 * k);
        a->system.realize(sa, SimTK::Stage::Acceleration);
        sb.setTime(sa.getTime());
        sb.updY() = sa.getY();
        b->muscles.setFatigueState(sb, 0, a->muscles.getFatigueState(sa, 0));  // M(t), as sa's step reached it
        b->system.realize(sb, SimTK::Stage::Acceleration);
        for (int i = 0; i < sa.getNY(); ++i) dydot = std::max(dydot, std::abs(sa.getYDot()[i] - sb.getYDot()[i]));
        de = std::max(de, std::abs(a->system.calcEnergy(sa) - b->system.calcEnergy(sb)));
        const double la = a->muscles.getPathLength(sa, 0);
        dl = std::max(dl, std::abs(la - b->muscles.getPathLength(sb, 0)));
        const SimTK::Vec3 p0 = a->body(0).findStationLocationInGround(sa, SimTK::Vec3(0.05, -0.05, 0.12));
        const SimTK::Vec3 p1 = a->body(3).findStationLocationInGround(sa, SimTK::Vec3(-0.003, -0.024, 0.001));
        overStraight = std::max(overStraight, la - (p1 - p0).norm());
        lMin = std::min(lMin, la);
        lMax = std::max(lMax, la);
        swing = std::max(swing, std::abs(sa.getQ()[1] - q0));
    }
    std::printf(
        "[ measured ] folded vs mobilized welds, 101 states over 1 s: |d ydot| %.2e, |dE| %.2e J, |dL| %.2e m; "
        "elbow swing %.2f rad, path %.4f..%.4f m (up to %.2e m over the straight line), final M_F %.3e\n",
        dydot, de, dl, swing, lMin, lMax, overStraight, a->muscles.getFatigueState(sa, 0).MF);
    EXPECT_GT(swing, 0.1);          // it moves
    EXPECT_GT(overStraight, 1e-3);  // and the path wraps the cylinder on the folded clavicle
    EXPECT_LT(dydot, 1e-12);
    EXPECT_LT(de, 1e-12);
    EXPECT_LT(dl, 1e-14);
}

// Points on folded bodies through the Formulation: after setState (the folded forward-dynamics
// system) every body point lies where the driven-state system (welds as mobilizers) puts it at
// the same coordinates: 1e-14 m (round-off of two frame compositions).
TEST(SimbodyFold, PointsOnFoldedBodiesAreWhereTheWeldsPutThem) {
    model::ModelDescription desc = model::parseModel(kFoldYaml, "fold.yaml");
    auto f = formulations::makeSimbodyFormulation(desc);
    const std::vector<double> q = {20 * M_PI / 180, 80 * M_PI / 180}, u = {0.3, -0.7};
    f->setDrivenState(0.0);  // no drivers: the initial angles, welds as mobilizers
    std::vector<Vec3> unfolded;
    for (int b = 0; b < 4; ++b)
        for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{0.1, -0.2, 0.3}}) unfolded.push_back(f->calcPointLocation(b, p));
    f->setState(0.0, q, u);
    int i = 0;
    for (int b = 0; b < 4; ++b)
        for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{0.1, -0.2, 0.3}}) {
            const Vec3 x = f->calcPointLocation(b, p);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(x[c], unfolded[i][c], 1e-14) << "body " << b;
            ++i;
        }
    // A folded body's points do not move.
    const Vec3 v = f->calcPointVelocity(1, {0.1, -0.2, 0.3});
    for (int c = 0; c < 3; ++c) EXPECT_EQ(v[c], 0.0);
}
