// The feasibility decision near the threshold (ida/LeastResidual.h): frames whose least residual
// is known in closed form just above and just below SolverOptions::infeasibilityThreshold.
//
// The frame: one joint spanned by two muscles and driven by two bounded drivers,
//   x = [tau_1, tau_2, a_1, a_2],  tau_1 + tau_2 + c_1 a_1 + c_2 a_2 = b,
//   |tau_i| <= eps, 0 <= a_m <= 1, cost sum (c_m a_m)^3 (sigma^3 with unit PCSA).
// The most the frame can produce is 2 eps + c_1 + c_2 (every variable at its upper bound), so for
// b = 2 eps + c_1 + c_2 + delta with delta >= 0 the least residual is exactly delta, at
// x = (eps, eps, 1, 1). Where the drivers are free (delta = 0: any feasible point is a least-
// residual point) tau_1 - tau_2 has no cost in the least-residual problem, and the polish's
// regularisation is what makes its Newton system regular.
#include "ida/LeastResidual.h"
#include "ida/StaticOptimizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <vector>

namespace fsim::ida {
namespace {

constexpr double kEps = 0.5, kC1 = 60.0, kC2 = 40.0;  // N m
constexpr double kCapacity = 2 * kEps + kC1 + kC2;    // 101 N m

ProblemStructure jointStructure() { return ProblemStructure(4, 1, {0, 0, 0, 0}, {0, 1, 2, 3}, {2.0, 2.0, 3.0, 3.0}); }

void fillJoint(double b, FrameProblem& f) {
    f.jacobianValues = {1.0, 1.0, kC1, kC2};
    f.rhs = {b};
    f.lower = {-kEps, -kEps, 0.0, 0.0};
    f.upper = {kEps, kEps, 1.0, 1.0};
    f.weights = {0.0, 0.0, kC1 * kC1 * kC1, kC2 * kC2 * kC2};
}

// b carries round-off of ~1e-14 relative (1.4e-14 N m at 101): the closed-form least residual
// is delta to that, and the polished one is an exact Newton step of a quadratic (no iteration
// error), so 1e-12 N m bounds both.
constexpr double kExact = 1e-12;

TEST(LeastResidual, PolishedResidualIsTheClosedFormWhereIpoptsIsNot) {
    const ProblemStructure s = jointStructure();
    LeastResidual lr(s, SolverOptions{});  // Ipopt tol 1e-9, as the optimizer's default
    FrameProblem f = makeFrame(s);
    for (double delta : {0.0, 0.5e-6, 1.5e-6, 1e-3}) {
        fillJoint(kCapacity + delta, f);
        const LeastResidual::Result& r = lr.solve(f);
        ASSERT_TRUE(r.converged) << delta;
        ASSERT_TRUE(r.verified) << delta;
        EXPECT_NEAR(r.residual, delta, kExact) << delta;
        if (delta > 0) {
            EXPECT_DOUBLE_EQ(lr.x()[0], kEps);
            EXPECT_DOUBLE_EQ(lr.x()[1], kEps);
            EXPECT_DOUBLE_EQ(lr.x()[2], 1.0);
            EXPECT_DOUBLE_EQ(lr.x()[3], 1.0);
        }
        // Ipopt's residual is an upper bound (its x is within the bounds) ...
        EXPECT_GE(r.ipoptResidual, delta - kExact) << delta;
        std::printf("[ info ] delta %.1e: least residual by Ipopt %.3e, polished %.3e\n", delta, r.ipoptResidual,
                    r.residual);
        // ... that near the threshold is too coarse to decide: ~sqrt(tol) above delta.
        if (delta < 1e-5) {
            EXPECT_GT(r.ipoptResidual - delta, 1e-6) << delta;
        }
    }
}

TEST(LeastResidual, WarmSolvesGiveTheClosedFormWithoutIpopt) {
    // A failure-time bisection's probes: nearby frames on both sides of the capacity. Each warm
    // solve starts from the previous answer; whatever the start, a verified answer is the QP's
    // minimiser, so every residual is the closed form max(delta, 0) — and beyond the capacity,
    // where the previous probe's active bounds are this one's, without calling Ipopt.
    const ProblemStructure s = jointStructure();
    LeastResidual lr(s, SolverOptions{});
    FrameProblem f = makeFrame(s);
    int withoutIpopt = 0;
    const double deltas[] = {1e-3, 1.5e-6, 0.5e-6, 2e-3, 0.0, -10.0, -1e-7, 3e-6, 1e-3};
    for (std::size_t k = 0; k < std::size(deltas); ++k) {
        const double delta = deltas[k];
        fillJoint(kCapacity + delta, f);
        const LeastResidual::Result& r = lr.solveWarm(f);
        ASSERT_TRUE(r.verified) << delta;
        EXPECT_NEAR(r.residual, std::max(delta, 0.0), kExact) << delta;
        if (delta > 0) {
            EXPECT_DOUBLE_EQ(lr.x()[2], 1.0) << delta;
            EXPECT_DOUBLE_EQ(lr.x()[3], 1.0) << delta;
        }
        if (k == 0) {
            EXPECT_GT(r.ipoptIterations, 0);  // nothing to start from: cold
        } else if (k < 4) {
            EXPECT_EQ(r.ipoptIterations, 0) << delta;  // the previous probe's active bounds hold
        }
        if (r.ipoptIterations == 0) ++withoutIpopt;
    }
    std::printf("[ info ] %d of %zu warm solves without Ipopt\n", withoutIpopt, std::size(deltas));
}

TEST(LeastResidual, FramesJustAboveAndJustBelowTheThresholdAreClassified) {
    const ProblemStructure s = jointStructure();
    StaticOptimizer opt(s);
    const double threshold = opt.options().infeasibilityThreshold;  // 1e-6 N m
    FrameProblem f = makeFrame(s);

    // 1.5 threshold above capacity: Infeasible, at the least-residual point.
    fillJoint(kCapacity + 1.5 * threshold, f);
    const FrameResult& above = opt.solve(f);
    EXPECT_EQ(above.status, FrameStatus::Infeasible) << above.ipoptStatus;
    EXPECT_NEAR(above.leastResidual, 1.5 * threshold, kExact);
    EXPECT_NEAR(above.constraintViolation, 1.5 * threshold, kExact);
    EXPECT_DOUBLE_EQ(above.x[2], 1.0);
    EXPECT_DOUBLE_EQ(above.x[3], 1.0);

    // 0.5 threshold above capacity: not Infeasible (Ipopt's own least residual, 3.3e-5, says it
    // is), and not Solved either (A x = b cannot be met to 1e-8 within the bounds, though Ipopt's
    // Solve_Succeeded answer claims it with a residual of 5e-7): Failed, residual reported.
    fillJoint(kCapacity + 0.5 * threshold, f);
    const FrameResult& below = opt.solve(f);
    EXPECT_EQ(below.status, FrameStatus::Failed)
        << below.ipoptStatus << " cv " << below.constraintViolation << " bv " << below.boundViolation;
    EXPECT_NEAR(below.leastResidual, 0.5 * threshold, kExact);

    // Exactly at capacity: Solved at a = 1 (a KKT point).
    fillJoint(kCapacity, f);
    const FrameResult& at = opt.solve(f);
    EXPECT_EQ(at.status, FrameStatus::Solved) << at.ipoptStatus;
    EXPECT_NEAR(at.x[2], 1.0, 1e-9);
    EXPECT_NEAR(at.x[3], 1.0, 1e-9);
    EXPECT_TRUE(std::isnan(at.leastResidual));
}

}  // namespace
}  // namespace fsim::ida
