// The per-frame pieces of the natural IDA that must cost O(N) on chains.
// 1. The compact per-muscle storage of unitTension and chi (Data.h: 12 values per body on the
// muscle's path) against the dense nm x n rows, which stay filled for their readers: equal
// entry for entry (the same products, so exactly), zero off the path, and the compact
// rank-one update of the system matrix equal to the dense one. The models have muscles with
// a ground point, several via points on one body, bodies out of index order along the path and
// a body left out of every path, so that slots, duplicates and ordering are all exercised.
// 2. The smaller Tikhonov shift of the minimum-norm solves on a fully driven chain
// (Data::minNormRegularization, as the IDA sets it): the same q, q', q'' in fewer steps.
// 3. Velocities and accelerations iterated with the position correction's factorisation
// (Data::minNormReuse, as the IDA sets it): the same q', q'' as with a fresh one.
#include "TestModels.h"
#include "natural_coords/Constraints.h"
#include "natural_coords/Data.h"
#include "natural_coords/Forces.h"
#include "natural_coords/Kinematics.h"

#include <gtest/gtest.h>

using namespace fsim::nc;

namespace {

Model chainWithMuscles() {
    Model model;
    const char* names[] = {"l0", "l1", "l2", "l3", "l4"};
    std::string parent = "ground";
    for (int i = 0; i < 5; ++i) {
        model.addBody(names[i], 1.0 + 0.1 * i, {0, -0.15, 0}, test::boxInertia(1.0, 0.04, 0.3, 0.04));
        model.addJoint(std::string("j") + names[i], JointType::Revolute, parent, names[i],
                       {{0, parent == "ground" ? 0.0 : -0.3, 0}, {0, 0, 1}, {1, 0, 0}},
                       {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}}, {0.2 + 0.1 * i});
        model.addDriver(std::string("j") + names[i], 0, TimeFunction::sinusoid(0.2 + 0.1 * i, 0.3, 0.5, 0.1 * i));
        parent = names[i];
    }
    fsim::MuscleParameters mp;
    mp.maxIsometricForce = 400;
    mp.optimalFiberLength = 0.2;
    mp.name = "ground_l0_l1";
    model.addMuscle(
        mp, {{"ground", {0.05, 0.0, 0}}, {"l0", {0.04, -0.1, 0}}, {"l0", {0.05, -0.2, 0}}, {"l1", {0.03, -0.05, 0}}},
        TimeFunction::constant(0.4));
    mp.name = "l3_to_l1";  // bodies out of index order along the path
    model.addMuscle(mp, {{"l3", {-0.03, -0.1, 0.01}}, {"l2", {-0.04, -0.15, 0}}, {"l1", {-0.03, -0.2, 0}}},
                    TimeFunction::constant(0.2));
    mp.name = "l2_l3";
    model.addMuscle(mp, {{"l2", {0.03, -0.2, 0}}, {"l3", {0.03, -0.08, -0.01}}}, TimeFunction::constant(0.7));
    return model;  // l4 is on no path
}

/// Planar chain of n driven revolute links of 0.3 m hanging from ground (the benchmark's shape).
Model drivenChain(int n) {
    Model model;
    std::string parent = "ground";
    for (int i = 0; i < n; ++i) {
        const std::string name = "c" + std::to_string(i);
        model.addBody(name, 1.0, {0, -0.15, 0}, test::boxInertia(1.0, 0.04, 0.3, 0.04));
        model.addJoint("j" + name, JointType::Revolute, parent, name,
                       {{0, parent == "ground" ? 0.0 : -0.3, 0}, {0, 0, 1}, {1, 0, 0}},
                       {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}}, {0.1});
        model.addDriver("j" + name, 0, TimeFunction::sinusoid(0.1, 0.2, 0.5, 0.2 * i));
        parent = name;
    }
    return model;
}

}  // namespace

// sigma_min(Phi_q) falls with the chain's length, and each refinement step of a minimum-norm
// solve shrinks the residual by ~eps / sigma_min^2. Fully driven, Phi_q has full column rank, so
// both shifts converge to the same unique q, q', q'' (seen: differences <= 1e-13, 1.5e-13 and
// 4e-12 with |q'| ~ 10 and |q''| ~ 80 at 48 links; the bounds 1e-10, 1e-9, 1e-8 leave margin for
// other compilers and libraries); the smaller shift needs fewer steps (seen 30 against 54).
TEST(NcMuscleBlocks, SmallerShiftSameDrivenKinematicsFewerSteps) {
    const Model model = drivenChain(48);
    Data a(model), b(model);
    b.minNormRegularization = 1e-11;
    int stepsA = 0, stepsB = 0;
    for (int frame = 0; frame < 5; ++frame) {
        const double t = 0.05 * frame;
        for (Data* d : {&a, &b}) {
            if (frame > 0) predictState(*d, t);
            assemblePositions(model, *d, t);
            evaluateConstraints(model, *d);
            d->wm2 = -d->phit;
            (d == &a ? stepsA : stepsB) += minimumNormCorrection(*d, d->wm2, d->qd);
            evaluateConstraints(model, *d);
            d->wm2 = d->gamma;
            (d == &a ? stepsA : stepsB) += minimumNormCorrection(*d, d->wm2, d->qdd);
        }
        EXPECT_LT((a.q - b.q).lpNorm<Eigen::Infinity>(), 1e-10) << "frame " << frame;
        EXPECT_LT((a.qd - b.qd).lpNorm<Eigen::Infinity>(), 1e-9) << "frame " << frame;
        EXPECT_LT((a.qdd - b.qdd).lpNorm<Eigen::Infinity>(), 1e-8) << "frame " << frame;
        EXPECT_GT(a.qdd.lpNorm<Eigen::Infinity>(), 0.01);
        EXPECT_LT(positionViolation(model, b), 1e-11);
        EXPECT_LT(velocityViolation(model, b), 1e-12);
    }
    EXPECT_LT(stepsB, stepsA);
}

// Fully driven, q' and q'' are unique, so the refined minimum-norm iteration reaches them with
// the factorisation of any nearby configuration (here the frame's predicted q, one position
// correction away). The IDA's sequence (prediction, one-step position corrections, velocities,
// accelerations) with and without reuse: differences seen <= 2e-15 in q, 1.5e-14 in q', 8e-12 in
// q'' (|q'| ~ 9, |q''| ~ 75 at 48 links: round-off of the iterations); the bounds 1e-12, 1e-10
// and 1e-9 leave two orders of margin. minNormQ != q afterwards shows that the velocities and
// accelerations were iterated with the position correction's factorisation, not a fresh one.
TEST(NcMuscleBlocks, ReusedFactorisationSameDrivenKinematics) {
    const Model model = drivenChain(48);
    Data a(model), b(model);
    a.minNormRegularization = b.minNormRegularization = 1e-11;
    b.minNormReuse = true;
    KinematicsOptions opt;
    opt.correctionSteps = 1;
    for (int frame = 0; frame < 5; ++frame) {
        const double t = 0.01 * frame;
        for (Data* d : {&a, &b}) {
            if (frame > 0) predictState(*d, t);
            solveKinematics(model, *d, t, opt);
        }
        EXPECT_LT((a.q - b.q).lpNorm<Eigen::Infinity>(), 1e-12) << "frame " << frame;
        EXPECT_LT((a.qd - b.qd).lpNorm<Eigen::Infinity>(), 1e-10) << "frame " << frame;
        EXPECT_LT((a.qdd - b.qdd).lpNorm<Eigen::Infinity>(), 1e-9) << "frame " << frame;
        EXPECT_GT(b.qdd.lpNorm<Eigen::Infinity>(), 0.01);
        EXPECT_LT(velocityViolation(model, b), 1e-12);
        if (frame > 0) {
            EXPECT_EQ(a.minNormQ, a.q);
            EXPECT_GT((b.minNormQ - b.q).lpNorm<Eigen::Infinity>(), 0.0);
        }
    }
}

TEST(NcMuscleBlocks, CompactRowsEqualDenseRows) {
    const Model model = chainWithMuscles();
    Data d(model);
    ASSERT_EQ(d.nm, 3);
    EXPECT_EQ(d.muscleBodyStart, (std::vector<int>{0, 2, 5, 7}));
    EXPECT_EQ(d.muscleBodies, (std::vector<int>{0, 1, 1, 2, 3, 2, 3}));
    srand(11);
    for (int trial = 0; trial < 4; ++trial) {
        assemblePositions(model, d, 0.3 * trial);
        d.qd = VecX::Random(d.n);
        for (int k = 0; k < d.nm; ++k) d.residualCapacity[k] = 1.0 - 0.1 * trial;
        computeForces(model, d);
        VecX sum = d.gExt, sumPE = VecX::Zero(d.n);
        for (int k = 0; k < d.nm; ++k) {
            for (int b = 0; b < model.numBodies(); ++b) {
                const double* c = muscleGradient(d, k, b);
                const double* u = muscleUnitTension(d, k, b);
                ASSERT_EQ(c == nullptr, u == nullptr);
                ASSERT_EQ(c == nullptr, muscleSlot(d, k, b) < 0);
                for (int i = 0; i < 12; ++i) {
                    // Exactly: the dense rows are copies of the blocks.
                    EXPECT_EQ(d.chi(k, 12 * b + i), c ? c[i] : 0.0) << "muscle " << k << " body " << b;
                    EXPECT_EQ(d.unitTension(k, 12 * b + i), u ? u[i] : 0.0) << "muscle " << k << " body " << b;
                }
            }
            EXPECT_EQ(muscleGradient(d, k, kGround), nullptr);
            EXPECT_EQ(muscleGradient(d, k, 4), nullptr);
            const VecX G = d.unitTension.row(k).transpose();
            EXPECT_GT(G.norm(), 0.1);
            EXPECT_NEAR(G.dot(d.qd), -d.pathSpeed[k], 1e-12);  // power of a unit tension = -L'
            sum += d.tension[k] * G;
            sumPE += d.muscleState[k].passiveForce * G;
        }
        // g = gExt + sum F unitTension, gPE = sum F_PE unitTension (Eq. 9, 13): same sums as
        // computeForces forms, in the same order, so to the last bit.
        EXPECT_EQ((d.g - sum).lpNorm<Eigen::Infinity>(), 0.0);
        EXPECT_EQ((d.gPE - sumPE).lpNorm<Eigen::Infinity>(), 0.0);
    }
}

// A fed with the compact blocks equals A fed with the dense n-vector (same products per block).
TEST(NcMuscleBlocks, CompactRankOneEqualsDense) {
    const Model model = chainWithMuscles();
    Data d(model);
    assemblePositions(model, d, 0.1);
    evaluateConstraints(model, d);
    computeForces(model, d);
    srand(5);
    const VecX b = VecX::Random(d.n);
    VecX xDense(d.n), xCompact(d.n);
    for (int pass = 0; pass < 2; ++pass) {
        d.A.assemble(d.jac, 1e3, true, 0.0);
        for (int k = 0; k < d.nm; ++k) {
            const double w = 2.5 + k;
            if (pass == 0) {
                const VecX G = d.unitTension.row(k).transpose();
                d.A.addRankOne(k, G, w);
            } else {
                d.A.addRankOne(k, d.unitTensionBlocks.data() + 12 * d.muscleBodyStart[k], w);
            }
        }
        d.A.factorize();
        d.A.solve(b, pass == 0 ? xDense : xCompact);
    }
    EXPECT_EQ((xDense - xCompact).lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_GT(xDense.norm(), 0.0);
}
