// The joint-space form of a driven tree (natural_coords/JointSpace.h) against independent
// computations: the velocity transformation R against central differences of the assembled
// configuration in each driven angle; R^T Q against the dense product; a muscle's column
// against minus the derivative of its path length (its moment arm); and the reactions from the
// subtrees' wrench balance against those of the minimum-norm multipliers (computeReactions).
#include "TestModels.h"
#include "natural_coords/Constraints.h"
#include "natural_coords/Data.h"
#include "natural_coords/Forces.h"
#include "natural_coords/InverseDynamics.h"
#include "natural_coords/JointSpace.h"
#include "natural_coords/Kinematics.h"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cstdlib>

using namespace fsim::nc;

namespace {

constexpr int kAngles = 4;
using Angles = std::array<double, kAngles>;
const Angles kBase{0.3, -0.4, 0.7, -0.5};

/// A branched tree: ground -u (universal)-> a -r (revolute)-> b, a -s (revolute)-> c -w (weld)-> d.
/// Muscles: "ab" ground -> a -> b (over u and r); "bc" b -> c (over r and s, through a's joints
/// only); "cd" c -> d (over the weld alone: no driver changes its length); "slide" ground -> b with
/// a via point on a that moves with angle r.
/// With `moving`, each angle is th + 0.2 sin(2 pi f t + phase) instead (velocities and
/// accelerations non-zero at t = 0).
Model tree(const Angles& th, bool moving = false) {
    Model model;
    model.addBody("a", 1.2, {0.15, 0.01, 0}, test::boxInertia(1.2, 0.3, 0.05, 0.05));
    model.addBody("b", 0.8, {0.1, 0.02, 0.01}, test::boxInertia(0.8, 0.25, 0.05, 0.04));
    model.addBody("c", 0.6, {0.12, 0, -0.01}, test::boxInertia(0.6, 0.24, 0.04, 0.04));
    model.addBody("d", 0.3, {0.05, 0.01, 0}, test::boxInertia(0.3, 0.1, 0.03, 0.03));
    model.addJoint("u", JointType::Universal, "ground", "a", {{0, 1.0, 0}, {1, 0, 0}, {0, 1, 0}},
                   {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {th[0], th[1]});
    model.addJoint("r", JointType::Revolute, "a", "b", {{0.3, 0, 0}, {0, 0, 1}, {1, 0, 0}},
                   {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}}, {th[2], 0});
    model.addJoint("s", JointType::Revolute, "a", "c", {{0.1, 0.02, 0}, {0, 1, 1}, {1, 0, 0}},
                   {{0, 0, 0}, {0, 1, 1}, {1, 0, 0}}, {th[3], 0});
    model.addJoint("w", JointType::Weld, "c", "d", {{0.24, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                   {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}});
    const auto angle = [&](int k) {
        return moving ? TimeFunction::sinusoid(th[static_cast<std::size_t>(k)], 0.2, 0.8 + 0.3 * k, 0.7 * k + 0.4)
                      : TimeFunction::constant(th[static_cast<std::size_t>(k)]);
    };
    model.addDriver("u", 0, angle(0));
    model.addDriver("u", 1, angle(1));
    model.addDriver("r", 0, angle(2));
    model.addDriver("s", 0, angle(3));
    fsim::MuscleParameters mp;
    mp.maxIsometricForce = 300;
    mp.optimalFiberLength = 0.2;
    mp.name = "ab";
    model.addMuscle(mp, {{"ground", {0.05, 1.2, 0.02}}, {"a", {0.15, 0.04, 0}}, {"b", {0.1, 0.03, 0.01}}},
                    TimeFunction::constant(0.3));
    mp.name = "bc";
    model.addMuscle(mp, {{"b", {0.12, -0.02, 0.01}}, {"c", {0.1, 0.03, -0.02}}}, TimeFunction::constant(0.5));
    mp.name = "cd";
    mp.optimalFiberLength = 0.05;
    model.addMuscle(mp, {{"c", {0.05, 0.03, 0}}, {"d", {0.06, 0.02, 0.01}}}, TimeFunction::constant(0.2));
    mp.name = "slide";
    mp.optimalFiberLength = 0.3;
    const int slide =
        model.addMuscle(mp, {{"ground", {-0.05, 1.1, 0}}, {"a", {0.2, -0.03, 0}}, {"b", {0.15, -0.02, 0}}},
                        TimeFunction::constant(0.4));
    model.setPathPointMoving(slide, 1, "r", 0,
                             {TimeFunction::sinusoid(0.2, 0.03, 0.2, 0.1), TimeFunction::constant(-0.03),
                              TimeFunction::sinusoid(0.0, 0.01, 0.15, 0.4)});
    return model;
}

/// The assembled configuration at the given angles, from the base configuration.
VecX assembled(const Angles& th, const VecX& guess) {
    const Model m = tree(th);
    Data d(m);
    d.q = guess;
    KinematicsOptions o;
    o.tolerance = 1e-14;  // the difference quotients divide the position error by 2 h
    assemblePositions(m, d, 0.0, o);
    return d.q;
}

/// The model at the base angles, its kinematics solved with the given angular velocities and
/// accelerations (sinusoids with those derivatives at t = 0), and forces evaluated.
struct Placed {
    Model model = tree(kBase);
    Data data{model};
    JointSpace space{model};
    Placed() {
        solveKinematics(model, data, 0.0);
        evaluateConstraints(model, data);
        computeForces(model, data);
        space.update(model, data);
    }
};

}  // namespace

// Four cases the constructor must refuse, each with the reason named.
TEST(NcJointSpace, LoopsSphericalAndUndrivenJointsHaveNoJointSpaceForm) {
    EXPECT_NE(JointSpace::unsupportedReason(test::fourBar({}, 0.5)).find("closed loop"), std::string::npos);
    EXPECT_NE(JointSpace::unsupportedReason(test::pendulum(1, 1, test::boxInertia(1, 1, 0.1, 0.1), 0.2))
                  .find("0 drivers on angle 0"),
              std::string::npos);
    Model ball = test::pendulum(1, 1, test::boxInertia(1, 1, 0.1, 0.1), 0.2);
    ball.addBody("bob2", 1, {0.5, 0, 0}, test::boxInertia(1, 1, 0.1, 0.1));
    ball.addJoint("ball", JointType::Spherical, "bob", "bob2", {{1, 0, 0}, {0, 0, 1}, {1, 0, 0}}, {});
    ball.addDriver("pivot", 0, TimeFunction::constant(0.2));
    EXPECT_NE(JointSpace::unsupportedReason(ball).find("spherical"), std::string::npos);
    EXPECT_THROW(JointSpace{ball}, std::invalid_argument);
    EXPECT_EQ(JointSpace::unsupportedReason(tree(kBase)), "");
}

// Column k of R is dq/dtheta_k: central differences with h = 1e-5 rad on configurations
// assembled to 1e-14 (truncation ~h^2 |q'''| ~ 1e-10, round-off 1e-14 / h = 1e-9): 1e-7.
// Phi_q R = [0; I] holds to the kinematics' residual.
TEST(NcJointSpace, VelocityTransformationIsTheDerivativeOfTheConfiguration) {
    Placed p;
    const Eigen::MatrixXd R = p.space.calcVelocityTransformation(p.data);
    ASSERT_EQ(R.cols(), kAngles);
    const double h = 1e-5;
    for (int k = 0; k < kAngles; ++k) {
        Angles plus = kBase, minus = kBase;
        plus[static_cast<std::size_t>(k)] += h;
        minus[static_cast<std::size_t>(k)] -= h;
        const VecX fd = (assembled(plus, p.data.q) - assembled(minus, p.data.q)) / (2 * h);
        EXPECT_LT((fd - R.col(k)).lpNorm<Eigen::Infinity>(), 1e-7) << "driver " << k;
        EXPECT_GT(R.col(k).lpNorm<Eigen::Infinity>(), 0.1);
        VecX col = R.col(k), out(p.data.m);
        applyJacobian(p.data, col, out);
        out[p.model.drivers()[static_cast<std::size_t>(k)].row] -= 1.0;
        EXPECT_LT(out.lpNorm<Eigen::Infinity>(), 1e-10) << "driver " << k;
    }
}

// The subtree accumulation gives R^T Q for any generalised force (random Q, entries of O(1)):
// to round-off, 1e-12.
TEST(NcJointSpace, ProjectionIsRTransposeTimesTheGeneralisedForce) {
    Placed p;
    const Eigen::MatrixXd R = p.space.calcVelocityTransformation(p.data);
    std::srand(11);
    for (int trial = 0; trial < 3; ++trial) {
        const VecX Q = VecX::Random(p.data.n);
        Eigen::VectorXd out(kAngles);
        p.space.project(p.data, Q, out.data());
        EXPECT_LT((out - R.transpose() * Q).lpNorm<Eigen::Infinity>(), 1e-12);
    }
}

// A muscle's column on its unit tension is R^T unitTension = -dL/dtheta, its moment arms:
// against central differences of the path length (h = 1e-5, as above: 1e-8 on arms of
// ~0.01-0.1 m), and the drivers the column leaves out change the length by nothing (the muscle's
// forces are internal to its bodies). "cd" spans only the weld: no driver.
TEST(NcJointSpace, MuscleColumnsAreMomentArmsAndLeaveOutTheJointsTheyDoNotCross) {
    Placed p;
    const int nm = p.model.numMuscles();
    const double h = 1e-5;
    std::vector<std::array<double, kAngles>> dL(static_cast<std::size_t>(nm));
    for (int k = 0; k < kAngles; ++k) {
        Angles plus = kBase, minus = kBase;
        plus[static_cast<std::size_t>(k)] += h;
        minus[static_cast<std::size_t>(k)] -= h;
        const Model mp = tree(plus), mm = tree(minus);
        Data dp(mp), dm(mm);
        dp.q = assembled(plus, p.data.q);
        dm.q = assembled(minus, p.data.q);
        for (int mu = 0; mu < nm; ++mu)
            dL[static_cast<std::size_t>(mu)][static_cast<std::size_t>(k)] =
                (musclePathLength(mp, dp, mu) - musclePathLength(mm, dm, mu)) / (2 * h);
    }
    EXPECT_TRUE(p.space.muscleDrivers(2).empty());
    EXPECT_EQ(p.space.muscleDrivers(0), (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(p.space.muscleDrivers(1), (std::vector<int>{2, 3}));
    for (int mu = 0; mu < nm; ++mu) {
        const std::vector<int>& drivers = p.space.muscleDrivers(mu);
        std::vector<double> arm(drivers.size());
        p.space.projectMuscle(p.data, mu, p.data.unitTensionBlocks.data(), arm.data());
        for (int k = 0; k < kAngles; ++k) {
            const double fd = dL[static_cast<std::size_t>(mu)][static_cast<std::size_t>(k)];
            const auto it = std::find(drivers.begin(), drivers.end(), k);
            if (it == drivers.end()) {
                EXPECT_LT(std::abs(fd), 1e-9) << "muscle " << mu << ", driver " << k;
                continue;
            }
            EXPECT_NEAR(arm[static_cast<std::size_t>(it - drivers.begin())], -fd, 1e-8)
                << "muscle " << mu << ", driver " << k;
            EXPECT_GT(std::abs(fd), 1e-3) << "muscle " << mu << ", driver " << k;
        }
    }
}

// With the minimum-norm multipliers of inverseDynamics (moving drivers, active muscles), R^T of
// the total generalised force Q = g - M q'' is the drivers' multipliers, and the subtree wrench
// balance gives every joint's reaction as computeReactions does from the joint rows'
// multipliers: both to 1e-9 relative (the multipliers' refinement stops at ~1e-14 of Q).
TEST(NcJointSpace, ReactionsFromTheSubtreeBalanceEqualTheMultipliers) {
    const Model model = tree(kBase, /*moving=*/true);
    Data d(model);
    solveKinematics(model, d, 0.0);
    inverseDynamics(model, d);
    ASSERT_GT(d.Mqdd.lpNorm<Eigen::Infinity>(), 0.1);
    const VecX Q = d.g - d.Mqdd;
    JointSpace space(model);
    space.update(model, d);
    std::vector<double> lambdaD(kAngles);
    space.project(d, Q, lambdaD.data());
    const double scale = 1.0 + Q.lpNorm<Eigen::Infinity>();
    for (int k = 0; k < kAngles; ++k)
        EXPECT_NEAR(lambdaD[static_cast<std::size_t>(k)], d.lambda[model.drivers()[static_cast<std::size_t>(k)].row],
                    1e-9 * scale);
    const std::vector<JointReaction> expected = d.jointReactions;
    const std::vector<DriverEffort> efforts = d.driverEfforts;
    for (JointReaction& r : d.jointReactions) r = JointReaction{};
    space.calcReactions(model, d, Q, lambdaD.data());
    for (std::size_t j = 0; j < expected.size(); ++j) {
        EXPECT_LT((d.jointReactions[j].force - expected[j].force).norm(), 1e-9 * scale) << "joint " << j;
        EXPECT_LT((d.jointReactions[j].moment - expected[j].moment).norm(), 1e-9 * scale) << "joint " << j;
        EXPECT_LT((d.jointReactions[j].point - expected[j].point).norm(), 1e-12) << "joint " << j;
        EXPECT_GT(expected[j].force.norm(), 1.0) << "joint " << j;
    }
    for (std::size_t k = 0; k < efforts.size(); ++k) {
        EXPECT_NEAR(d.driverEfforts[k].torque, efforts[k].torque, 1e-9 * scale);
        EXPECT_LT((d.driverEfforts[k].axis - efforts[k].axis).norm(), 1e-14);
    }
}
