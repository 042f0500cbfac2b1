// The fatigue-aware frame loop against the standalone FatigueModel.
//
// One muscle, one joint, constant demanded torque T, no passive force, no driver help. Each
// frame the optimizer must give a = T / (r RC F^_CE), so the target load the loop feeds the
// fatigue model, TL = a RC = T / (r F^_CE), is constant; the standalone model advanced with that
// constant TL predicts the first frame at which RC < TL, i.e. a > 1: the endurance time.
//
// Tolerances: the loop's TL differs from the exact constant by Ipopt's error on a (~1e-8
// relative), so its states differ from the standalone ones by ~1e-8 at most; RC falls by ~5e-4
// per frame near the crossing, so the first infeasible frame must be exactly the predicted one
// (an ambiguity would need RC - TL within ~1e-8 at a frame: not the case here, asserted below).
// The continuous-time endurance time RC(t) = TL lies in the last frame interval; with TL
// constant the loop's assumption between frames (TL held) is exact, so the located failure
// instant must equal it: to 1e-5 s (the loop's a, hence TL, is Ipopt's to ~1e-8 relative and RC
// falls by ~5e-3 per second there: 2e-6 s; the bisection brackets to 1e-6 dt = 1e-7 s).
#include "ida/FatigueLoop.h"
#include "tests/ida/JointProblem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fsim::ida {
namespace {

using test::JointProblem;

TEST(FatigueLoop, EnduranceTimeMatchesStandaloneFatigueModel) {
    const FatigueParameters P{0.016, 0.0024, 10.0, 10.0};  // paper Table 1
    const double r = 0.03, Fmax = 1000.0, TL = 0.6, dt = 0.1;
    JointProblem jp;
    jp.momentArm = {r};
    jp.maxForce = {Fmax};
    jp.passiveForce = {0.0};
    jp.pcsa = {Fmax / 0.6e6};
    jp.eps = {0.0};
    jp.torque = {TL * r * Fmax};
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FatigueLoop loop(opt, {jp.activation(0)}, {FatigueModel(P)});

    std::vector<double> act, rcs;
    const auto summary = loop.run(
        0.0, dt, 100000, [&](int, double, const std::vector<double>& rc, FrameProblem& f) { jp.fill(rc, f); },
        [&](int, double, const FrameResult& res, const std::vector<FatigueState>&) {
            if (res.status == FrameStatus::Solved) act.push_back(res.x[jp.activation(0)]);
            return true;
        });

    // Standalone prediction: first k with RC_k < TL.
    const FatigueModel model(P);
    FatigueState st;
    int kPred = 0;
    double closest = 1.0;
    while (st.residualCapacity() >= TL) {
        closest = std::min(closest, st.residualCapacity() - TL);
        st = model.advance(st, TL, dt);
        ++kPred;
        ASSERT_LT(kPred, 100000);
    }
    closest = std::min(closest, TL - st.residualCapacity());
    ASSERT_GT(closest, 1e-6) << "RC too close to TL at a frame: the comparison would be ambiguous";

    EXPECT_EQ(summary.lastStatus, FrameStatus::Infeasible) << summary.lastIpoptStatus;
    EXPECT_EQ(summary.firstInfeasibleFrame, kPred);
    EXPECT_NEAR(summary.firstInfeasibleTime, kPred * dt, 1e-9);
    EXPECT_GT(summary.failureProbes, 10);
    EXPECT_EQ(summary.framesSolved, kPred);
    EXPECT_EQ(summary.failedFrames, 0);

    // Continuous-time endurance: RC(t) = TL, by bisection on the exact advance from rest.
    double lo = 0, hi = summary.firstInfeasibleTime;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (model.advance(FatigueState(), TL, mid).residualCapacity() >= TL ? lo : hi) = mid;
    }
    EXPECT_GT(hi, summary.lastSolvedTime);
    EXPECT_NEAR(summary.enduranceTime, hi, 1e-5);
    std::printf("[ info ] endurance: loop %.6f s (frame %d at %.1f s, %d probes), continuous %.6f s, TL %.2f\n",
                summary.enduranceTime, summary.firstInfeasibleFrame, summary.firstInfeasibleTime, summary.failureProbes,
                hi, TL);

    // Activation rises as RC falls, from TL (fresh) towards 1.
    ASSERT_EQ(static_cast<int>(act.size()), kPred);
    EXPECT_NEAR(act.front(), TL, 1e-7);
    for (std::size_t k = 1; k < act.size(); ++k) ASSERT_GE(act[k], act[k - 1] - 1e-9) << "frame " << k;
    EXPECT_GT(act.back(), 0.99);
    EXPECT_LE(act.back(), 1.0);

    // The loop's final state equals the standalone state after kPred frames.
    FatigueState ref;
    for (int k = 0; k < kPred; ++k) ref = model.advance(ref, TL, dt);
    EXPECT_NEAR(loop.states()[0].MF, ref.MF, 1e-7);
    EXPECT_NEAR(loop.states()[0].MA, ref.MA, 1e-7);
}

// Frames at given, uneven times: with the demand constant (TL constant) the fatigue state after
// the frames is the exact solution over the whole span they cover (the gaps, the last frame's
// the gap before it), whatever the spacing; the frames are reported at exactly those times.
TEST(FatigueLoop, FramesAtGivenTimesAdvanceByTheirGaps) {
    const FatigueParameters P{0.016, 0.0024, 10.0, 10.0};  // paper Table 1
    const double r = 0.03, Fmax = 1000.0, TL = 0.6;
    JointProblem jp;
    jp.momentArm = {r};
    jp.maxForce = {Fmax};
    jp.passiveForce = {0.0};
    jp.pcsa = {Fmax / 0.6e6};
    jp.eps = {0.0};
    jp.torque = {TL * r * Fmax};
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FatigueLoop loop(opt, {jp.activation(0)}, {FatigueModel(P)});
    const std::vector<double> times = {0.0, 0.1, 0.15, 2.0, 7.5, 8.0};
    std::vector<double> seen;
    const auto summary = loop.run(
        times, [&](int, double, const std::vector<double>& rc, FrameProblem& f) { jp.fill(rc, f); },
        [&](int, double t, const FrameResult& res, const std::vector<FatigueState>&) {
            EXPECT_EQ(res.status, FrameStatus::Solved);
            seen.push_back(t);
            return true;
        });
    ASSERT_EQ(summary.framesSolved, 6);
    EXPECT_EQ(seen, times);
    const FatigueState exact = FatigueModel(P).advance(FatigueState{}, TL, 8.0 + 0.5);
    EXPECT_NEAR(loop.states()[0].MA, exact.MA, 1e-7);
    EXPECT_NEAR(loop.states()[0].MF, exact.MF, 1e-7);
    EXPECT_THROW(
        loop.run({0.0, 0.0}, [&](int, double, const std::vector<double>& rc, FrameProblem& f) { jp.fill(rc, f); }),
        std::invalid_argument);
}

TEST(FatigueLoop, FatiguedMuscleSharesLessLoad) {
    // Two identical muscles; one starts half fatigued. RC enters the weights and the Jacobian, so
    // the fresh muscle must carry more force: F_i ~ (RC_i^3)^{-1/2} RC_i ... in closed form, with
    // F_i = a_i RC_i F^ and cost sum (F_i / PCSA)^3 the split of force is equal (same PCSA),
    // so a_fatigued = a_fresh * RC_fresh / RC_fatigued.
    JointProblem jp;
    jp.muscles = 2;
    jp.momentArm = {0.03, 0.03};
    jp.maxForce = {1000, 1000};
    jp.passiveForce = {0, 0};
    jp.pcsa = {1000 / 0.6e6, 1000 / 0.6e6};
    jp.eps = {0.0};
    jp.torque = {9.0};
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FatigueLoop loop(opt, {jp.activation(0), jp.activation(1)}, {FatigueModel(), FatigueModel()});
    loop.setStates({FatigueState{0.0, 0.5, 0.5}, FatigueState{}});
    const auto summary = loop.run(
        0.0, 0.05, 1, [&](int, double, const std::vector<double>& rc, FrameProblem& f) { jp.fill(rc, f); },
        [&](int, double, const FrameResult& res, const std::vector<FatigueState>&) {
            const double a0 = res.x[jp.activation(0)], a1 = res.x[jp.activation(1)];
            EXPECT_NEAR(a0 * 0.5, a1 * 1.0, 1e-7);                  // equal forces
            EXPECT_NEAR(a0 * 0.5 * 1000 + a1 * 1000, 300.0, 1e-5);  // sum = T / r
            return true;
        });
    EXPECT_EQ(summary.framesSolved, 1);
    // The fatigued muscle's state advanced with TL = a RC.
    EXPECT_GT(loop.states()[0].MA, 0.0);
}

TEST(FatigueLoop, SolverFailureStopsTheLoopAndIsReported) {
    JointProblem jp;
    jp.momentArm = {0.03};
    jp.maxForce = {1000.0};
    jp.passiveForce = {0.0};
    jp.pcsa = {1000.0 / 0.6e6};
    jp.eps = {0.5};
    jp.torque = {12.0};
    ProblemStructure s = jp.structure();
    SolverOptions o;
    o.maxIterations = 1;  // Ipopt cannot converge: every frame that needs it fails
    StaticOptimizer opt(s, o);
    FatigueLoop loop(opt, {jp.activation(0)}, {FatigueModel()});
    int observed = 0;
    const auto summary = loop.run(
        0.0, 0.1, 50, [&](int, double, const std::vector<double>& rc, FrameProblem& f) { jp.fill(rc, f); },
        [&](int, double, const FrameResult& r, const std::vector<FatigueState>& st) {
            ++observed;
            EXPECT_EQ(r.status, FrameStatus::Failed);
            EXPECT_EQ(st[0].MF, 0.0);  // a failed frame does not advance the fatigue state
            return true;
        });
    EXPECT_EQ(observed, 1);
    EXPECT_EQ(summary.framesRun, 1);
    EXPECT_EQ(summary.failedFrames, 1);
    EXPECT_EQ(summary.lastStatus, FrameStatus::Failed);
    EXPECT_STREQ(summary.lastIpoptStatus, "Maximum_Iterations_Exceeded");
    EXPECT_TRUE(std::isnan(summary.enduranceTime));
    EXPECT_EQ(loop.states()[0].MR, 1.0);
}

// SolverOptions::injectIterationLimitAtSolve: a real Ipopt failure in the middle of a run. The
// frames before it are solved (most by the fast path, which the injection must bypass), the
// injected frame is Failed with Ipopt's own status, and the loop stops there without advancing
// the fatigue state past the last solved frame.
TEST(FatigueLoop, InjectedMidRunFailureStopsAtThatFrame) {
    JointProblem jp;
    jp.momentArm = {0.03};
    jp.maxForce = {1000.0};
    jp.passiveForce = {0.0};
    jp.pcsa = {1000.0 / 0.6e6};
    jp.eps = {0.0};
    jp.torque = {12.0};
    ProblemStructure s = jp.structure();
    SolverOptions o;
    o.injectIterationLimitAtSolve = 7;
    StaticOptimizer opt(s, o);
    FatigueLoop loop(opt, {jp.activation(0)}, {FatigueModel()});
    std::vector<FrameStatus> statuses;
    std::vector<SolveMethod> methods;
    FatigueState before;
    const auto summary = loop.run(
        0.0, 0.1, 50, [&](int, double, const std::vector<double>& rc, FrameProblem& f) { jp.fill(rc, f); },
        [&](int k, double, const FrameResult& r, const std::vector<FatigueState>& st) {
            statuses.push_back(r.status);
            methods.push_back(r.method);
            if (k == 6) before = st[0];
            if (k == 7) {
                EXPECT_EQ(st[0].MF, before.MF);  // not advanced by the failed frame
            }
            return true;
        });
    ASSERT_EQ(statuses.size(), 8u);
    for (int k = 0; k < 7; ++k) EXPECT_EQ(statuses[k], FrameStatus::Solved) << "frame " << k;
    EXPECT_EQ(methods[6], SolveMethod::ActiveSet);  // the fast path was in use before it
    EXPECT_EQ(statuses[7], FrameStatus::Failed);
    EXPECT_EQ(summary.framesRun, 8);
    EXPECT_EQ(summary.framesSolved, 7);
    EXPECT_EQ(summary.lastStatus, FrameStatus::Failed);
    EXPECT_STREQ(summary.lastIpoptStatus, "Maximum_Iterations_Exceeded");
    EXPECT_NEAR(summary.lastSolvedTime, 0.6, 1e-12);
    EXPECT_GT(before.MF, 0.0);
}

}  // namespace
}  // namespace fsim::ida
