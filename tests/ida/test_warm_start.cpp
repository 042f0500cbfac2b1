// Warm-started solves give the same answers as cold ones.
//
// Tolerances. With the polish (default) every solved frame is a KKT point verified to
// stationarity 1e-9 (scaled) and |A x - b| <= 1e-8, reached by Newton's method on the identified
// active set: warm (mostly the active-set fast path) and cold (Ipopt from scratch, then polish)
// land on the same point to ~1e-10, so they must agree to 1e-8 * max(1, |x|).
// Without the polish, Ipopt's own answers differ more where the solution is degenerate (a
// driver strictly inside |tau| <= eps while a muscle sits at a = 0 with zero reduced cost: the
// sigma^3 cost has zero curvature there and interior-point iterates approach a = 0 only like
// mu^(1/3)); differences of 1e-5 were seen. The test against raw Ipopt therefore checks the
// objective (well conditioned: 1e-6 relative, plus 1e-12 absolute in scaled units) and the
// activations only to 1e-3.
#include "ida/StaticOptimizer.h"
#include "tests/ida/JointProblem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fsim::ida {
namespace {

using test::JointProblem;

// Two joints, five muscles (one biarticular), bounded drivers.
JointProblem twoJoints() {
    JointProblem jp;
    jp.joints = 2;
    jp.muscles = 5;
    jp.momentArm = {0.030, 0.0,    //
                    0.025, 0.0,    //
                    0.020, 0.015,  // biarticular
                    0.0,   0.040,  //
                    0.0,   -0.030};
    jp.maxForce = {900, 600, 400, 1100, 700};
    jp.passiveForce = {5, 0, 2, 0, 1};
    for (double F : jp.maxForce) jp.pcsa.push_back(F / 0.6e6);
    jp.eps = {1e-3, 1e-3};
    jp.torque = {0, 0};
    return jp;
}

TEST(WarmStart, SameAnswersAsColdOverASmoothMotion) {
    JointProblem jp = twoJoints();
    ProblemStructure s = jp.structure();
    SolverOptions cold;
    cold.warmStart = false;
    StaticOptimizer optWarm(s), optCold(s, cold);
    FrameProblem f = makeFrame(s);
    long itWarm = 0, itCold = 0;
    int warmFrames = 0;
    double maxDiff = 0;
    int fastFrames = 0;
    const int frames = 60;
    for (int k = 0; k < frames; ++k) {
        const double t = 0.01 * k;
        jp.torque = {15.0 + 8.0 * std::sin(2 * M_PI * t), 10.0 + 12.0 * std::cos(2 * M_PI * t)};
        std::vector<double> rc = {1.0 - 0.002 * k, 1.0, 0.97, 1.0 - 0.001 * k, 1.0};
        jp.fill(rc, f);
        const FrameResult& rw = optWarm.solve(f);
        ASSERT_EQ(rw.status, FrameStatus::Solved) << "frame " << k << " " << rw.ipoptStatus;
        const std::vector<double> xw = rw.x;
        const int iw = rw.iterations;
        warmFrames += rw.warmStarted;
        fastFrames += rw.method == SolveMethod::ActiveSet;
        const FrameResult& rc0 = optCold.solve(f);
        ASSERT_EQ(rc0.status, FrameStatus::Solved) << "frame " << k << " " << rc0.ipoptStatus;
        EXPECT_FALSE(rc0.warmStarted);
        for (int i = 0; i < s.numVariables(); ++i) {
            EXPECT_NEAR(xw[i], rc0.x[i], 1e-8 * std::max(1.0, std::fabs(rc0.x[i])))
                << "frame " << k << " variable " << i;
            maxDiff = std::max(maxDiff, std::fabs(xw[i] - rc0.x[i]));
        }
        itWarm += iw;
        itCold += rc0.iterations;
    }
    EXPECT_EQ(warmFrames, frames - 1);  // all but the first
    std::printf("[ info ] %d of %d frames by the active-set fast path\n", fastFrames, frames);
    EXPECT_GT(fastFrames, frames / 2);
    std::printf("[ info ] mean iterations per frame: warm %.2f, cold %.2f; max |x_warm - x_cold| %.2e\n",
                double(itWarm) / frames, double(itCold) / frames, maxDiff);
    // The point of warm starting: fewer iterations.
    EXPECT_LT(itWarm, itCold);
}

TEST(WarmStart, PolishedAnswersAgreeWithRawIpopt) {
    JointProblem jp = twoJoints();
    ProblemStructure s = jp.structure();
    SolverOptions raw;
    raw.polish = false;
    raw.activeSetFastPath = false;
    StaticOptimizer optDefault(s), optRaw(s, raw);
    FrameProblem f = makeFrame(s);
    double maxDiff = 0;
    for (int k = 0; k < 60; ++k) {
        const double t = 0.01 * k;
        jp.torque = {15.0 + 8.0 * std::sin(2 * M_PI * t), 10.0 + 12.0 * std::cos(2 * M_PI * t)};
        jp.fill(f);
        const FrameResult& a = optDefault.solve(f);
        ASSERT_EQ(a.status, FrameStatus::Solved);
        EXPECT_NE(a.method, SolveMethod::Ipopt);  // every frame verified
        const std::vector<double> xa = a.x;
        const double fa = a.objective;
        const FrameResult& b = optRaw.solve(f);
        ASSERT_EQ(b.status, FrameStatus::Solved);
        EXPECT_EQ(b.method, SolveMethod::Ipopt);
        EXPECT_EQ(b.newtonIterations, 0);
        // The verified point is not worse than Ipopt's (both satisfy A x = b to 1e-8; 1e-7
        // relative allows for the cost of that constraint slack).
        EXPECT_LE(fa, b.objective * (1 + 1e-7));
        EXPECT_NEAR(fa, b.objective, 1e-6 * b.objective);
        for (int m = 0; m < jp.muscles; ++m) {
            EXPECT_NEAR(xa[jp.activation(m)], b.x[jp.activation(m)], 1e-3);
            maxDiff = std::max(maxDiff, std::fabs(xa[jp.activation(m)] - b.x[jp.activation(m)]));
        }
    }
    std::printf("[ info ] max |a_polished - a_raw_ipopt| %.2e\n", maxDiff);
}

TEST(WarmStart, ResetForcesColdStart) {
    JointProblem jp = twoJoints();
    jp.torque = {12.0, 9.0};
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    EXPECT_FALSE(opt.solve(f).warmStarted);
    EXPECT_TRUE(opt.solve(f).warmStarted);
    opt.resetWarmStart();
    EXPECT_FALSE(opt.solve(f).warmStarted);
}

}  // namespace
}  // namespace fsim::ida
