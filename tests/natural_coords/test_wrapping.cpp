// Wrapped muscle paths in natural coordinates (PathWrapping.h): along a driven motion of a two-link
// arm whose extensor wraps over a cylinder at the elbow and an ellipsoid on the upper arm, the
// lengthening speed equals dL/dt by central differences in time, the unit tension's power is -L'
// (tangent points carry the contact force to the wrap's body), and the cylinder engages and releases.
#include "TestModels.h"
#include "natural_coords/Data.h"
#include "natural_coords/Forces.h"
#include "natural_coords/Kinematics.h"

#include <gtest/gtest.h>

using namespace fsim::nc;

namespace {

Model wrappedArm(bool movingViaPoint = false) {
    Model model;
    model.addBody("upper", 2.0, {0, -0.15, 0}, test::boxInertia(2.0, 0.07, 0.3, 0.07));
    model.addBody("lower", 1.5, {0, -0.15, 0}, test::boxInertia(1.5, 0.06, 0.3, 0.06));
    const JointFrame z0{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
    model.addJoint("shoulder", JointType::Revolute, "ground", "upper", z0, z0, {0.2, 0});
    model.addJoint("elbow", JointType::Revolute, "upper", "lower", {{0, -0.3, 0}, {0, 0, 1}, {1, 0, 0}}, z0, {1.0, 0});
    model.addDriver("shoulder", 0, TimeFunction::sinusoid(0.2, 0.3, 0.5, 0));
    model.addDriver("elbow", 0, TimeFunction::sinusoid(0.2, 1.6, 0.25, 0));
    fsim::MuscleParameters mp;
    mp.name = "extensor";
    mp.maxIsometricForce = 500;
    mp.optimalFiberLength = 0.2;
    mp.tendonSlackLength = 0.15;
    const int ext = model.addMuscle(
        mp, {{"ground", {-0.02, 0.05, 0.01}}, {"upper", {-0.03, -0.2, 0}}, {"lower", {-0.02, -0.04, -0.005}}});
    PathWrap cylinder;
    cylinder.radius = 0.025;
    cylinder.length = 0.1;
    cylinder.translation = {0, -0.3, 0};
    cylinder.rotation = {{{1, 0, 0}, {0, std::cos(0.1), -std::sin(0.1)}, {0, std::sin(0.1), std::cos(0.1)}}};
    model.addMuscleWrap(ext, "upper", cylinder);
    PathWrap ellipsoid;
    ellipsoid.shape = PathWrap::Shape::Ellipsoid;
    ellipsoid.dimensions = {0.03, 0.05, 0.04};
    ellipsoid.translation = {-0.01, -0.1, 0};
    model.addMuscleWrap(ext, "upper", ellipsoid);
    if (movingViaPoint)  // the via point slides on the upper arm with the elbow angle
        model.setPathPointMoving(ext, 1, "elbow", 0,
                                 {TimeFunction::sinusoid(-0.03, 0.01, 0.2, 0), TimeFunction::constant(-0.2),
                                  TimeFunction::sinusoid(0.0, 0.005, 0.1, 0.3)});
    return model;
}

double lengthAt(const Model& model, Data& d, double t) {
    KinematicsOptions opt;
    opt.tolerance = 1e-14;  // the difference quotient divides the position error by 2 h
    solveKinematics(model, d, t, opt);
    computeForces(model, d);
    return d.pathLength[0];
}

}  // namespace

class NcWrapping : public ::testing::TestWithParam<bool> {};

// With the via point fixed, and moving with the elbow angle (its force then also acts through the
// angle on both arm segments' coordinates).
TEST_P(NcWrapping, LengtheningSpeedIsDLdtAndTheUnitTensionsPowerIsMinusIt) {
    const Model model = wrappedArm(GetParam());
    Data d(model);
    const double h = 1e-4;  // truncation ~ h^2 L''' / 6 ~ 1e-10 m/s
    int both = 0, one = 0;
    for (int k = 0; k <= 80; ++k) {
        const double t = 4.0 * k / 80;
        const double fd = (lengthAt(model, d, t + h) - lengthAt(model, d, t - h)) / (2 * h);
        lengthAt(model, d, t);
        const std::size_t points = d.wrapWork[0].points.size();
        // Skip the rare instant whose wrapping changes within the step.
        lengthAt(model, d, t + h);
        const bool same = d.wrapWork[0].points.size() == points;
        lengthAt(model, d, t - h);
        if (!same || d.wrapWork[0].points.size() != points) continue;
        lengthAt(model, d, t);
        (points == 7 ? both : one) += 1;  // 3 points and 2 tangent points per wrapping surface
        EXPECT_NEAR(d.pathSpeed[0], fd, 1e-8) << "t = " << t;
        const VecX G = d.unitTension.row(0).transpose();
        EXPECT_NEAR(G.dot(d.qd), -d.pathSpeed[0], 1e-12) << "t = " << t;
        EXPECT_NEAR(musclePathLength(model, d, 0), d.pathLength[0], 1e-15);
        EXPECT_NEAR(musclePathSpeed(model, d, 0), d.pathSpeed[0], 1e-15);
    }
    EXPECT_GT(both, 5);
    EXPECT_GT(one, 5);
}

INSTANTIATE_TEST_SUITE_P(FixedAndMovingViaPoint, NcWrapping, ::testing::Values(false, true));

TEST(NcWrappingErrors, ABadSurfaceIsRefusedNamingTheMuscle) {
    Model model = wrappedArm();
    PathWrap bad;
    bad.radius = -0.01;
    bad.length = 0.1;
    try {
        model.addMuscleWrap(0, "upper", bad);
        ADD_FAILURE() << "a negative radius was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("muscle 'extensor': WrapCylinder: radius must be positive"),
                  std::string::npos)
            << e.what();
    }
}
