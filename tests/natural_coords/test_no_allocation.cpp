// "No allocation in the step loop": counts calls of the global operator new while forward-
// dynamics steps (both integrators) and inverse-dynamics frames run on a model with every kind
// of force (gravity, point forces in ground and body axes, a muscle with a via point, one wrapping
// over a cylinder and an ellipsoid, a conditional via point).
#include "TestModels.h"
#include "natural_coords/Constraints.h"
#include "natural_coords/Data.h"
#include "natural_coords/ForwardDynamics.h"
#include "natural_coords/InverseDynamics.h"
#include "natural_coords/Kinematics.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> gAllocations{0};
}

void* operator new(std::size_t n) {
    ++gAllocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace fsim::nc;

namespace {

Model armLike(bool driven) {
    Model model;
    model.addBody("upper", 2.0, {0, -0.15, 0}, test::boxInertia(2.0, 0.07, 0.3, 0.07));
    model.addBody("lower", 1.5, {0, -0.15, 0}, test::boxInertia(1.5, 0.06, 0.3, 0.06));
    const JointFrame z0{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
    model.addJoint("shoulder", JointType::Revolute, "ground", "upper", z0, z0, {0.2, 0});
    model.addJoint("elbow", JointType::Revolute, "upper", "lower", {{0, -0.3, 0}, {0, 0, 1}, {1, 0, 0}}, z0, {1.0, 0});
    if (driven) {
        model.addDriver("shoulder", 0, TimeFunction::sinusoid(0.2, 0.1, 0.5, 0));
        model.addDriver("elbow", 0, TimeFunction::spline({0, 1, 2}, {1.0, 1.4, 0.9}));
    }
    model.addPointForce("P", "lower", {0, -0.3, 0},
                        {TimeFunction::constant(0), TimeFunction::constant(-20), TimeFunction::constant(0)});
    model.addPointForce("F", "upper", {0, -0.2, 0},
                        {TimeFunction::sinusoid(0, 5, 1, 0), TimeFunction::constant(0), TimeFunction::constant(0)},
                        true);
    fsim::MuscleParameters mp;
    mp.name = "flexor";
    mp.maxIsometricForce = 500;
    mp.optimalFiberLength = 0.2;  // path ~0.35 m: fiber near optimal length
    mp.tendonSlackLength = 0.15;
    model.addMuscle(mp, {{"ground", {0.02, 0.05, 0}}, {"upper", {0.03, -0.2, 0}}, {"lower", {0.02, -0.04, 0}}},
                    TimeFunction::constant(0.2));
    // An extensor over a cylinder at the elbow and an ellipsoid on the upper arm: the wrapped path.
    mp.name = "extensor";
    const int ext =
        model.addMuscle(mp, {{"ground", {-0.02, 0.05, 0}}, {"upper", {-0.03, -0.2, 0}}, {"lower", {-0.02, -0.04, 0}}},
                        TimeFunction::constant(0.1));
    PathWrap cylinder;
    cylinder.radius = 0.025;
    cylinder.length = 0.1;
    cylinder.translation = {0, -0.3, 0};
    model.addMuscleWrap(ext, "upper", cylinder);
    PathWrap ellipsoid;
    ellipsoid.shape = PathWrap::Shape::Ellipsoid;
    ellipsoid.dimensions = {0.03, 0.05, 0.04};
    ellipsoid.translation = {-0.01, -0.1, 0};
    model.addMuscleWrap(ext, "upper", ellipsoid);
    // The flexor's via point only while the elbow is inside [0.9, 1.2] rad (the frames cross it).
    model.setPathPointCondition(0, 1, "elbow", 0, 0.9, 1.2);
    return model;
}

}  // namespace

// Zero allocations is exact: the count is an integer and any heap use in the loop shows as >= 1.
TEST(NcNoAllocation, ForwardDynamicsSteps) {
    const Model model = armLike(false);
    Data d(model);
    assemblePositions(model, d, 0.0);
    computeAccelerations(model, d, BaumgarteOptions{0, 0});
    stepAugmentedLagrangian(model, d, 1e-3);  // warm-up outside the count
    const long before = gAllocations.load();
    for (int k = 0; k < 50; ++k) stepAugmentedLagrangian(model, d, 1e-3);
    for (int k = 0; k < 50; ++k) stepBaumgarteRK4(model, d, 5e-4);
    const DynamicsReport r = report(model, d);
    EXPECT_EQ(gAllocations.load() - before, 0);
    EXPECT_LT(r.positionViolation, 1e-6);
}

TEST(NcNoAllocation, InverseDynamicsFrames) {
    const Model model = armLike(true);
    Data d(model);
    solveKinematics(model, d, 0.0);
    inverseDynamics(model, d);
    const long before = gAllocations.load();
    for (int k = 1; k <= 100; ++k) {
        solveKinematics(model, d, 0.01 * k);
        inverseDynamics(model, d);
    }
    EXPECT_EQ(gAllocations.load() - before, 0);
    EXPECT_LT(d.idaResidual, 1e-8);
}
