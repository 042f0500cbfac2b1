// Warm-started solves give the same answers as cold ones.
//
// Tolerance: both solves stop at Ipopt's tol = 1e-9 on the same convex problem. Where the solution
// is strictly complementary each is within ~1e-8 of the minimiser. Some frames are nearly
// degenerate: a driver strictly inside |tau| <= eps while a muscle sits at a = 0 with zero
// reduced cost, where the sigma^3 cost has zero curvature; there interior-point iterates approach
// the minimiser only like mu^(1/3) and the two answers were seen to differ by up to 3e-7 N m on
// a driver effort. The test uses 1e-6 * max(1, |x|): far below anything physically visible
// (1e-6 of full activation) and still far below an actual disagreement.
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
    jp.eps = {0.1, 0.1};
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
        const FrameResult& rc0 = optCold.solve(f);
        ASSERT_EQ(rc0.status, FrameStatus::Solved) << "frame " << k << " " << rc0.ipoptStatus;
        EXPECT_FALSE(rc0.warmStarted);
        for (int i = 0; i < s.numVariables(); ++i) {
            EXPECT_NEAR(xw[i], rc0.x[i], 1e-6 * std::max(1.0, std::fabs(rc0.x[i])))
                << "frame " << k << " variable " << i;
            maxDiff = std::max(maxDiff, std::fabs(xw[i] - rc0.x[i]));
        }
        itWarm += iw;
        itCold += rc0.iterations;
    }
    EXPECT_EQ(warmFrames, frames - 1);  // all but the first
    std::printf("[ info ] mean iterations per frame: warm %.2f, cold %.2f; max |x_warm - x_cold| %.2e\n",
                double(itWarm) / frames, double(itCold) / frames, maxDiff);
    // The point of warm starting: fewer iterations.
    EXPECT_LT(itWarm, itCold);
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
