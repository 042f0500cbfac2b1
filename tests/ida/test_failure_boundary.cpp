// The failure instant located by FatigueLoop's bisection against its closed form, for the warm
// optimizer (active-set fast path) and the cold reference (Ipopt every frame, polished).
//
// One muscle on one joint without driver help: x = [tau, a], tau = 0 (eps = 0), 0 <= a <= 1,
// row tau + r RC F^ a = T. With T = TL r F^ the target load is TL every solved frame, so the
// fatigue state between the last solved frame and the failure is the exact advance from rest
// with TL held, and the least residual at time t is max(0, T - r F^ RC(t)). The bisection seeks
// the instant it exceeds the constraint tolerance (FatigueLoop.h), RC(t_f) = TL - tol / (r F^),
// 3.9e-8 s after the exact capacity boundary RC(t_0) = TL here (RC falls by 8.6e-3 per s), so
// the located instant (the bracket's upper end) lies in [t_0, t_0 + 1e-6 dt + 3.9e-8 s].
// Probes between t_0 and the Infeasible threshold's instant RC = TL - 1e-6 / (r F^), 3.9e-6 s
// later, are neither solvable nor Infeasible; the cold reference's Ipopt decided some of them
// one way and the warm optimizer another before the least residual was exact.
#include "ida/FatigueLoop.h"
#include "ida/StaticOptimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fsim::ida {
namespace {

const FatigueParameters kPaper{0.016, 0.0024, 10.0, 10.0};  // paper Table 1
constexpr double kStart = 43.0;  // [s] of fatigue at TL before the first frame (keeps the run short)

FatigueLoop::Summary runToFailure(const SolverOptions& o, double rF, double T, double TL, double dt) {
    ProblemStructure s(2, 1, {0, 0}, {0, 1}, {2.0, 3.0});
    StaticOptimizer opt(s, o);
    const FatigueModel model(kPaper);
    FatigueLoop loop(opt, {1}, {model});
    loop.setStates({model.advance(FatigueState(), TL, kStart)});
    return loop.run(kStart, dt, 1000, [&](int, double, const std::vector<double>& rc, FrameProblem& f) {
        f.jacobianValues = {1.0, rF * rc[0]};
        f.rhs = {T};
        f.lower = {0.0, 0.0};
        f.upper = {0.0, 1.0};
        f.weights = {0.0, std::pow(rc[0] * 1000.0 / 1.6e-3, 3)};
    });
}

TEST(FailureBoundary, WarmAndColdSolversLocateTheExactCapacityBoundary) {
    const double rF = 30.0, TL = 0.6, T = TL * rF, dt = 0.1;  // r F^ = 30 N m
    SolverOptions cold;
    cold.warmStart = false;
    cold.activeSetFastPath = false;
    cold.polish = true;
    const double threshold = SolverOptions().infeasibilityThreshold;
    const FatigueLoop::Summary warm = runToFailure(SolverOptions(), rF, T, TL, dt);
    const FatigueLoop::Summary ref = runToFailure(cold, rF, T, TL, dt);

    // Closed forms by bisection on the exact advance from rest with TL held.
    const FatigueModel model(kPaper);
    auto instant = [&](double rcLevel) {
        double lo = 0, hi = warm.firstInfeasibleTime;
        for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            (model.advance(FatigueState(), TL, mid).residualCapacity() >= rcLevel ? lo : hi) = mid;
        }
        return hi;
    };
    const double tol = SolverOptions().constraintTolerance;
    const double t0 = instant(TL), tf = instant(TL - tol / rF), tThreshold = instant(TL - threshold / rF);
    std::printf(
        "[ info ] exact boundary %.9f s, located %.9f s, threshold instant %.9f s; warm %.9f s (%d "
        "probes, %d unsolved before), cold %.9f s (%d probes, %d unsolved before)\n",
        t0, tf, tThreshold, warm.enduranceTime, warm.failureProbes, warm.unsolvedFeasibleProbes, ref.enduranceTime,
        ref.failureProbes, ref.unsolvedFeasibleProbes);
    ASSERT_GT(tThreshold - t0, 30 * FatigueLoop::kFailureTimeTolerance * dt);  // a band worth probing

    for (const FatigueLoop::Summary* S : {&warm, &ref}) {
        EXPECT_EQ(S->lastStatus, FrameStatus::Infeasible);
        EXPECT_EQ(S->failedFrames, 0);
        // The bracket's upper end: within the bisection's tolerance above t_f (the states and
        // TL are exact to round-off: a = T / (r F^ RC) is a verified KKT point every frame).
        EXPECT_GE(S->enduranceTime, tf - 1e-9);
        EXPECT_LE(S->enduranceTime, tf + FatigueLoop::kFailureTimeTolerance * dt + 1e-9);
    }
    EXPECT_EQ(warm.enduranceTime, ref.enduranceTime);
    EXPECT_EQ(warm.firstInfeasibleFrame, ref.firstInfeasibleFrame);
}

}  // namespace
}  // namespace fsim::ida
