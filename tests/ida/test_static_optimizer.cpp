// Closed-form checks of the static optimizer on hand-built joint-space problems.
//
// Tolerances: Ipopt stops at tol = 1e-9 on its scaled KKT error (the cost is scaled so that the
// largest weight is 1, and activations are O(1)), and it relaxes bounds internally by 1e-8
// (bound_relax_factor) before projecting the answer back into them. An activation is therefore
// accurate to about 1e-8; the tests use 1e-7 absolute on activations and on the bounded driver
// effort, and 1e-6 relative on force ratios (a ratio of two values each good to ~1e-8 / a).
#include "ida/StaticOptimizer.h"
#include "muscle/HillMuscle.h"
#include "tests/ida/JointProblem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fsim::ida {
namespace {

using test::JointProblem;

// One muscle, one joint, a real Hill muscle slightly beyond optimal length (passive force > 0).
struct OneMuscle {
    HillMuscle muscle{[] {
        MuscleParameters p;
        p.name = "brachialis";
        p.maxIsometricForce = 987.0;
        p.optimalFiberLength = 0.10;
        p.specificTension = 0.6e6;
        return p;
    }()};
    MuscleForceState fs = muscle.calcForceState(/*path length*/ 0.112, /*speed*/ 0.0);
    double r = 0.03;  // moment arm [m]

    JointProblem problem(double torque, double eps) const {
        JointProblem p;
        p.momentArm = {r};
        p.maxForce = {fs.maxContractileForce};
        p.passiveForce = {fs.passiveForce};
        p.pcsa = {muscle.getPCSA()};
        p.eps = {eps};
        p.torque = {torque};
        return p;
    }
};

TEST(StaticOptimizer, OneMuscleOneJointClosedForm) {
    OneMuscle M;
    ASSERT_GT(M.fs.passiveForce, 1.0);  // the passive term must matter in this test
    const double T = 12.0;              // N m
    for (double rc : {1.0, 0.8}) {
        JointProblem jp = M.problem(T, 0.0);  // eps = 0: no driver help (fixed variable)
        ProblemStructure s = jp.structure();
        StaticOptimizer opt(s);
        FrameProblem f = makeFrame(s);
        jp.fill({rc}, f);
        const FrameResult& r = opt.solve(f);
        ASSERT_EQ(r.status, FrameStatus::Solved) << r.ipoptStatus;
        // a = (T - r F_PE) / (r RC F^_CE), by hand.
        const double expected = (T - M.r * M.fs.passiveForce) / (M.r * rc * M.fs.maxContractileForce);
        ASSERT_GT(expected, 0.1);
        ASSERT_LT(expected, 0.9);
        EXPECT_NEAR(r.x[jp.activation(0)], expected, 1e-7) << "RC " << rc;
        EXPECT_NEAR(r.x[jp.driver(0)], 0.0, 1e-12);
        EXPECT_LT(r.constraintViolation, 1e-8);
        const double sigma = expected * rc * M.fs.maxContractileForce / M.muscle.getPCSA();
        EXPECT_NEAR(r.objective / std::pow(sigma, 3), 1.0, 1e-6);
        EXPECT_GT(r.iterations, 0);
    }
}

TEST(StaticOptimizer, BoundedDriverEpsIsActiveAndRespected) {
    OneMuscle M;
    const double T = 12.0;
    for (double eps : {0.5, 2.0}) {
        JointProblem jp = M.problem(T, eps);
        ProblemStructure s = jp.structure();
        StaticOptimizer opt(s);
        FrameProblem f = makeFrame(s);
        jp.fill(f);
        const FrameResult& r = opt.solve(f);
        ASSERT_EQ(r.status, FrameStatus::Solved) << r.ipoptStatus;
        // The driver costs nothing, so it takes all it may: tau = +eps (active bound), and the
        // muscle supplies the rest: a = (T - r F_PE - eps) / (r F^_CE).
        EXPECT_NEAR(r.x[jp.driver(0)], eps, 1e-7);
        EXPECT_LE(r.x[jp.driver(0)], eps);  // never beyond the bound
        const double expected = (T - M.r * M.fs.passiveForce - eps) / (M.r * M.fs.maxContractileForce);
        EXPECT_NEAR(r.x[jp.activation(0)], expected, 1e-7) << "eps " << eps;
        EXPECT_EQ(r.boundViolation, 0.0);
    }
}

TEST(StaticOptimizer, JointWithoutMuscleKeepsFreeDriver) {
    // Joint 0 spanned by the muscle (eps = 0), joint 1 by no muscle (free driver).
    JointProblem jp;
    jp.joints = 2;
    jp.muscles = 1;
    jp.momentArm = {0.04, 0.0};
    jp.maxForce = {800.0};
    jp.passiveForce = {0.0};
    jp.pcsa = {800.0 / 0.6e6};
    jp.eps = {0.0, -1.0};
    jp.torque = {10.0, -37.5};
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    const FrameResult& r = opt.solve(f);
    ASSERT_EQ(r.status, FrameStatus::Solved) << r.ipoptStatus;
    EXPECT_NEAR(r.x[jp.driver(1)], -37.5, 1e-7);
    EXPECT_NEAR(r.x[jp.activation(0)], 10.0 / (0.04 * 800.0), 1e-7);
}

TEST(StaticOptimizer, TwoIdenticalMusclesShareEqually) {
    JointProblem jp;
    jp.muscles = 2;
    jp.momentArm = {0.03, 0.03};
    jp.maxForce = {900.0, 900.0};
    jp.passiveForce = {0.0, 0.0};
    jp.pcsa = {1.5e-3, 1.5e-3};
    jp.eps = {0.0};
    jp.torque = {20.0};
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    const FrameResult& r = opt.solve(f);
    ASSERT_EQ(r.status, FrameStatus::Solved) << r.ipoptStatus;
    const double each = 20.0 / (2 * 0.03 * 900.0);
    EXPECT_NEAR(r.x[jp.activation(0)], each, 1e-7);
    EXPECT_NEAR(r.x[jp.activation(1)], each, 1e-7);
}

TEST(StaticOptimizer, TwoMusclesDifferentPcsaSplitBySigmaCubedKkt) {
    // Same moment arm r, forces F_i = a_i F^_i. min sum (F_i / PCSA_i)^3 s.t. F_1 + F_2 = T / r.
    // KKT: 3 F_i^2 / PCSA_i^3 = mu  =>  F_i proportional to PCSA_i^{3/2}:
    //   F_i = (T / r) PCSA_i^{1.5} / (PCSA_1^{1.5} + PCSA_2^{1.5}).
    JointProblem jp;
    jp.muscles = 2;
    jp.momentArm = {0.03, 0.03};
    jp.maxForce = {1200.0, 500.0};
    jp.passiveForce = {0.0, 0.0};
    jp.pcsa = {1200.0 / 0.6e6, 500.0 / 0.6e6};
    jp.eps = {0.0};
    jp.torque = {25.0};
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    const FrameResult& r = opt.solve(f);
    ASSERT_EQ(r.status, FrameStatus::Solved) << r.ipoptStatus;
    const double F1 = r.x[jp.activation(0)] * 1200.0, F2 = r.x[jp.activation(1)] * 500.0;
    const double p1 = std::pow(jp.pcsa[0], 1.5), p2 = std::pow(jp.pcsa[1], 1.5);
    EXPECT_NEAR(F1 / F2, p1 / p2, 1e-6 * p1 / p2);
    EXPECT_NEAR(F1, 25.0 / 0.03 * p1 / (p1 + p2), 1e-4);  // N; ~1e-7 relative
    EXPECT_NEAR(F2, 25.0 / 0.03 * p2 / (p1 + p2), 1e-4);
    // Not what an equal-activation split would give (the test can tell them apart).
    EXPECT_GT(std::fabs(r.x[jp.activation(0)] - r.x[jp.activation(1)]), 0.05);
}

TEST(StaticOptimizer, DemandAboveCapacityIsReportedInfeasible) {
    OneMuscle M;
    const double eps = 0.5;
    const double capacity = M.r * (M.fs.passiveForce + M.fs.maxContractileForce) + eps;
    JointProblem jp = M.problem(1.2 * capacity, eps);
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    FrameResult r;
    EXPECT_NO_THROW(r = opt.solve(f));
    EXPECT_EQ(r.status, FrameStatus::Infeasible) << r.ipoptStatus;
    EXPECT_GT(r.feasibilityIterations, 0);
    // Reported point: the closest the bounds allow, a = 1, tau = eps; residual = 0.2 capacity.
    EXPECT_NEAR(r.x[jp.activation(0)], 1.0, 1e-7);
    EXPECT_NEAR(r.x[jp.driver(0)], eps, 1e-7);
    EXPECT_NEAR(r.constraintViolation, 0.2 * capacity, 1e-6 * capacity);

    // The same optimizer solves the next, feasible frame (cold again after the failure).
    jp.torque = {0.5 * capacity};
    jp.fill(f);
    const FrameResult& r2 = opt.solve(f);
    EXPECT_EQ(r2.status, FrameStatus::Solved) << r2.ipoptStatus;
    EXPECT_FALSE(r2.warmStarted);
    // Just at capacity is still feasible: a = 1 exactly.
    jp.torque = {capacity};
    jp.fill(f);
    const FrameResult& r3 = opt.solve(f);
    EXPECT_EQ(r3.status, FrameStatus::Solved) << r3.ipoptStatus;
    EXPECT_NEAR(r3.x[jp.activation(0)], 1.0, 1e-6);
}

// solveFastPathOnly answers from the previous verified frame's active set without Ipopt (the
// closed form of BoundedDriverEpsIsActiveAndRespected), refuses without one or beyond capacity
// (Failed, "Not_Called"), and leaves the warm start so that the next solve() is still answered
// by the fast path.
TEST(StaticOptimizer, FastPathOnlyAnswersWithoutIpoptOrLeavesTheFrameUndecided) {
    OneMuscle M;
    const double eps = 0.5, T = 12.0;
    const double capacity = M.r * (M.fs.passiveForce + M.fs.maxContractileForce) + eps;
    JointProblem jp = M.problem(T, eps);
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    EXPECT_EQ(opt.solveFastPathOnly(f).status, FrameStatus::Failed);  // no previous frame
    EXPECT_STREQ(opt.lastResult().ipoptStatus, "Not_Called");
    ASSERT_EQ(opt.solve(f).status, FrameStatus::Solved);
    EXPECT_STRNE(opt.lastResult().ipoptStatus, "Not_Called");  // the first frame is Ipopt's

    for (double torque : {1.1 * T, 1.2 * capacity, 0.9 * T}) {
        jp.torque = {torque};
        jp.fill(f);
        const FrameResult& r = opt.solveFastPathOnly(f);
        EXPECT_STREQ(r.ipoptStatus, "Not_Called");
        EXPECT_EQ(r.iterations, 0);
        if (torque > capacity) {
            EXPECT_EQ(r.status, FrameStatus::Failed) << "beyond capacity";
            continue;
        }
        ASSERT_EQ(r.status, FrameStatus::Solved) << "torque " << torque;
        const double expected = (torque - M.r * M.fs.passiveForce - eps) / (M.r * M.fs.maxContractileForce);
        EXPECT_NEAR(r.x[jp.activation(0)], expected, 1e-9) << "torque " << torque;
        EXPECT_NEAR(r.x[jp.driver(0)], eps, 1e-12);
    }
    jp.torque = {T};
    jp.fill(f);
    const FrameResult& r = opt.solve(f);
    EXPECT_EQ(r.status, FrameStatus::Solved);
    EXPECT_EQ(r.method, SolveMethod::ActiveSet) << "the warm start survived the refused frame";
}

TEST(StaticOptimizer, CrossedBoundsAreInfeasibleNotAnError) {
    OneMuscle M;
    JointProblem jp = M.problem(5.0, 0.0);
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    f.lower[jp.activation(0)] = 0.7;
    f.upper[jp.activation(0)] = 0.6;
    const FrameResult& r = opt.solve(f);
    EXPECT_EQ(r.status, FrameStatus::Infeasible);
    EXPECT_STREQ(r.ipoptStatus, "Crossed_Bounds");
}

TEST(StaticOptimizer, NonFiniteDataIsAFailedFrameNotAnException) {
    OneMuscle M;
    JointProblem jp = M.problem(12.0, 0.5);
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    ASSERT_EQ(opt.solve(f).status, FrameStatus::Solved);
    f.rhs[0] = std::nan("");
    FrameResult r;
    EXPECT_NO_THROW(r = opt.solve(f));
    EXPECT_EQ(r.status, FrameStatus::Failed) << r.ipoptStatus;
    EXPECT_STREQ(r.ipoptStatus, "Invalid_Number_In_Frame");
    jp.fill(f);
    f.jacobianValues[1] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(opt.solve(f).status, FrameStatus::Failed);
    jp.fill(f);  // and the optimizer recovers on the next good frame
    EXPECT_EQ(opt.solve(f).status, FrameStatus::Solved);
}

TEST(StaticOptimizer, OtherFailuresAreReportedWithIpoptStatus) {
    OneMuscle M;
    JointProblem jp = M.problem(12.0, 0.5);
    ProblemStructure s = jp.structure();
    SolverOptions o;
    o.maxIterations = 1;  // cannot converge in one iteration
    StaticOptimizer opt(s, o);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    FrameResult r;
    EXPECT_NO_THROW(r = opt.solve(f));
    EXPECT_EQ(r.status, FrameStatus::Failed);
    EXPECT_STREQ(r.ipoptStatus, "Maximum_Iterations_Exceeded");
    EXPECT_EQ(r.iterations, 1);
}

// SolverOptions::ipoptOptions reach Ipopt and win over the optimizer's own settings: with
// max_iter = 0 given as a user option (maxIterations itself says 200) a cold solve cannot
// converge; a real option typed as written ("1e-7", "adaptive") is accepted; an unknown name, a
// value of the wrong type and an unknown linear solver are errors that name the option.
TEST(StaticOptimizer, IpoptOptionsArePassedThroughAndCheckedByName) {
    OneMuscle M;
    JointProblem jp = M.problem(12.0, 0.5);
    ProblemStructure s = jp.structure();
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    {
        SolverOptions o;
        o.ipoptOptions = {{"max_iter", "0"}, {"bound_relax_factor", "1e-7"}, {"nlp_scaling_method", "none"}};
        StaticOptimizer opt(s, o);
        const FrameResult& r = opt.solve(f);
        EXPECT_EQ(r.status, FrameStatus::Failed);
        EXPECT_STREQ(r.ipoptStatus, "Maximum_Iterations_Exceeded");
    }
    {
        SolverOptions o;
        o.ipoptOptions = {{"mu_strategy", "adaptive"}};
        StaticOptimizer opt(s, o);
        EXPECT_EQ(opt.solve(f).status, FrameStatus::Solved);
    }
    auto message = [&](const SolverOptions& o) {
        try {
            StaticOptimizer opt(s, o);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    SolverOptions unknown;
    unknown.ipoptOptions = {{"no_such_option", "3"}};
    EXPECT_NE(message(unknown).find("'no_such_option' = '3'"), std::string::npos) << message(unknown);
    SolverOptions wrongType;
    wrongType.ipoptOptions = {{"max_iter", "many"}};
    EXPECT_NE(message(wrongType).find("'max_iter' = 'many'"), std::string::npos) << message(wrongType);
    SolverOptions solver;
    solver.linearSolver = "no_such_solver";
    EXPECT_NE(message(solver).find("linear_solver 'no_such_solver'"), std::string::npos) << message(solver);
}

// injectIterationLimitAtSolve counts every solve() call, a frame with non-finite data too, and
// after the injected solve the iteration limit in force before comes back, here the user's own
// max_iter = 1 from ipoptOptions (a cold solve then still fails: it needs ~8 iterations).
TEST(StaticOptimizer, InjectionCountsEverySolveAndRestoresTheUsersIterationLimit) {
    OneMuscle M;
    JointProblem jp = M.problem(12.0, 0.5);
    ProblemStructure s = jp.structure();
    FrameProblem f = makeFrame(s);
    SolverOptions o;
    o.injectIterationLimitAtSolve = 1;
    o.ipoptOptions = {{"max_iter", "1"}};
    StaticOptimizer opt(s, o);
    jp.fill(f);
    f.rhs[0] = std::nan("");
    EXPECT_STREQ(opt.solve(f).ipoptStatus, "Invalid_Number_In_Frame");  // solve 0
    jp.fill(f);
    const FrameResult& r1 = opt.solve(f);  // solve 1: injected
    EXPECT_EQ(r1.status, FrameStatus::Failed);
    EXPECT_STREQ(r1.ipoptStatus, "Maximum_Iterations_Exceeded");
    EXPECT_EQ(r1.iterations, 0);
    const FrameResult& r2 = opt.solve(f);  // solve 2: cold again, the user's max_iter 1
    EXPECT_STREQ(r2.ipoptStatus, "Maximum_Iterations_Exceeded");
    EXPECT_EQ(r2.iterations, 1);
}

TEST(StaticOptimizer, QuadraticGroupTermClosedForm) {
    // x = [a, rho]: c a + rho = b, cost w a^2 + W (k rho)^2 with a group map R = [k].
    // Stationarity: 2 w a = mu c, 2 W k^2 rho = mu  =>  a = mu c / (2 w), rho = mu / (2 W k^2),
    // mu = b / (c^2 / (2 w) + 1 / (2 W k^2)).
    const double c = 3.0, b = 2.0, w = 0.7, W = 0.2, k = 2.0;
    QuadraticGroup g;
    g.name = "reaction";
    g.variables = {1};
    g.map = {k};
    g.rows = 1;
    ProblemStructure s(2, 1, {0, 0}, {0, 1}, {2.0, 2.0}, {g});
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    f.jacobianValues = {c, 1.0};
    f.rhs = {b};
    f.weights = {w, 0.0};
    f.groupWeights = {W};
    const FrameResult& r = opt.solve(f);
    ASSERT_EQ(r.status, FrameStatus::Solved) << r.ipoptStatus;
    const double mu = b / (c * c / (2 * w) + 1 / (2 * W * k * k));
    EXPECT_NEAR(r.x[0], mu * c / (2 * w), 1e-7);
    EXPECT_NEAR(r.x[1], mu / (2 * W * k * k), 1e-7);
    // Raising the joint-load weight moves load from the "reaction" to the muscle.
    f.groupWeights = {10 * W};
    const double a1 = r.x[0];
    const FrameResult& r2 = opt.solve(f);
    ASSERT_EQ(r2.status, FrameStatus::Solved);
    EXPECT_GT(r2.x[0], a1 + 0.01);
}

TEST(ProblemStructure, RejectsInvalidInput) {
    EXPECT_THROW(ProblemStructure(2, 1, {0, 0}, {0, 0}, {2, 2}), std::invalid_argument);  // dup
    EXPECT_THROW(ProblemStructure(2, 1, {0, 1}, {0, 1}, {2, 2}), std::invalid_argument);  // row
    EXPECT_THROW(ProblemStructure(2, 1, {0}, {0}, {2, 1.5}), std::invalid_argument);      // p < 2
    QuadraticGroup g;
    g.variables = {0, 1};
    g.map = {1.0};
    g.rows = 1;  // needs 2 entries
    EXPECT_THROW(ProblemStructure(2, 1, {0}, {0}, {2, 2}, {g}), std::invalid_argument);
    ProblemStructure s(2, 1, {0}, {0}, {2, 2});
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    f.rhs.clear();
    EXPECT_THROW(opt.solve(f), std::invalid_argument);  // programming error: wrong sizes
    f = makeFrame(s);
    f.weights[1] = -1.0;
    EXPECT_THROW(opt.solve(f), std::invalid_argument);  // non-convex cost
}

}  // namespace
}  // namespace fsim::ida
