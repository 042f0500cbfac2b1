// The KKT polish on a degenerate frame: muscles that sum sigma^3 does not need sit at a = 0 with
// a zero bound multiplier, and the polisher must reach that point whichever side it starts from.
//
// One joint, x = [tau, a1, a2, R]: a driver tau (|tau| <= eps, no cost), a flexor and an extensor
// (moment arms +r, -r, maximum force F, cost w a^3 each) and the joint's compressive reaction R
// (free, no cost), as in a natural-coordinate frame, where co-contraction loads the joint:
//   tau + r F a1 - r F a2 = T        (moment)
//   R   -   F a1 -   F a2 = 0        (reaction)
// With |T| < eps the driver alone can carry T, so the optimum is, in closed form,
//   tau = T, a1 = a2 = 0, R = 0,
// with every multiplier zero (lambda = 0: tau and R are free and costless), so a1 = a2 = 0 is
// degenerate: zero gradient, zero curvature, zero bound multiplier.
//
// Two starts, each as the scaling bench's chains meet them (every test compares with the closed form):
// - from above: both muscles co-contracting at 0.2, all free. The co-contraction direction moves
//   R by 2F per unit of activation, so a regularisation d on R's diagonal adds d (2F)^2 of
//   curvature along it; with d = 1e-12 and F = 1e4 that is 4e-4, which swamps 6 w a below
//   a ~ 1e-5: with it Newton crawls (a step of ~1 % per iteration) until its round-off-floor rule
//   stops it ~1e-6 short of 0 (as on the natural chain N = 16, frame 52: 8.3e-7).
// - the driver held at its bound: tau = eps is active and the extensor carries T - eps. Its
//   multiplier z_tau = 3 w a2^2 / (r F) has the wrong sign but is tiny (7e-16 for a2 = 3e-7):
//   an absolute test at 1e-14 alone accepts it and leaves a2 = 3e-7 instead of 0 (as the chains'
//   cold reference did at N = 16 in both formulations).
//
// Tolerance 1e-9 on activations, 100x below the bench's 1e-7: a muscle fixed at its bound is
// exactly 0, one left free has stopped where Newton's step is below stepTolerance (1e-10).
#include "ida/FrameTnlp.h"
#include "ida/KktPolisher.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fsim::ida {
namespace {

constexpr double kR = 0.04;    // moment arm [m]
constexpr double kF = 1e4;     // maximum force [N]
constexpr double kEps = 1e-3;  // driver bound [N m]

struct Degenerate {
    ProblemStructure s{4, 2, {0, 0, 0, 1, 1, 1}, {0, 1, 2, 1, 2, 3}, {2, 3, 3, 2}};
    FrameProblem f = makeFrame(s);
    Ipopt::SmartPtr<FrameTNLP> t = new FrameTNLP(s);
    KktPolisher p;
    std::vector<double> x = std::vector<double>(4, 0.0), lambda = std::vector<double>(2, 0.0);
    std::vector<double> zL = std::vector<double>(4, 0.0), zU = std::vector<double>(4, 0.0);
    KktPolisher::ActiveSet active = KktPolisher::ActiveSet(4, 0);
    Degenerate(double torque, KktPolisher::LinearAlgebra la) : p(s, *t, la) {
        f.jacobianValues = {1.0, kR * kF, -kR * kF, -kF, -kF, 1.0};
        f.rhs = {torque, 0.0};
        const double inf = std::numeric_limits<double>::infinity();
        f.lower = {-kEps, 0.0, 0.0, -inf};
        f.upper = {kEps, 1.0, 1.0, inf};
        f.weights = {0.0, 1.0, 1.0, 0.0};
        t->setFrame(&f);
    }
    KktPolisher::Outcome solve() { return p.solve(x, active, lambda, zL, zU, KktPolisher::Settings{}); }
    /// From both muscles co-contracting at 0.2 (the joint compressed by 0.4 F), all free.
    KktPolisher::Outcome solveFromCoContraction() {
        x = {0.0, 0.2, 0.2, 0.4 * kF};
        return solve();
    }
};

class DegenerateFrame : public ::testing::TestWithParam<KktPolisher::LinearAlgebra> {};
INSTANTIATE_TEST_SUITE_P(DenseAndSparse, DegenerateFrame,
                         ::testing::Values(KktPolisher::LinearAlgebra::Dense, KktPolisher::LinearAlgebra::Sparse));

constexpr double kTorque = 0.4 * kEps;
constexpr double kTol = 1e-9;

TEST_P(DegenerateFrame, CoContractionSlidesToZero) {
    Degenerate D(kTorque, GetParam());
    const auto out = D.solveFromCoContraction();
    ASSERT_TRUE(out.verified);
    EXPECT_NEAR(D.x[1], 0.0, kTol);
    EXPECT_NEAR(D.x[2], 0.0, kTol);
    EXPECT_NEAR(D.x[0], kTorque, kTol * kR * kF);  // the driver carries all of T
    EXPECT_NEAR(D.x[3], 0.0, kTol * 2 * kF);       // no co-contraction, no compression
    EXPECT_EQ(D.active[0], 0);
}

TEST_P(DegenerateFrame, DriverHeldAtItsBoundIsReleased) {
    Degenerate D(kTorque, GetParam());
    // tau at +eps: the extensor carries T - eps < 0, the flexor is off.
    D.active = {+1, -1, 0, 0};
    D.x = {kEps, 0.0, (kEps - kTorque) / (kR * kF), (kEps - kTorque) / kR};
    const auto out = D.solve();
    ASSERT_TRUE(out.verified);
    EXPECT_NEAR(D.x[1], 0.0, kTol);
    EXPECT_NEAR(D.x[2], 0.0, kTol);
    EXPECT_NEAR(D.x[0], kTorque, kTol * kR * kF);
    EXPECT_EQ(D.active[0], 0);
}

TEST_P(DegenerateFrame, TinyWrongSignOnTheDriverIsNotAccepted) {
    // Same, with T - eps chosen so that the extensor needs only a2 = 3e-7 with the driver at its
    // bound: z_tau = 3 a2^2 / (r F) = 6.75e-16 (scaled cost, weights 1), below the absolute test
    // 1e-14 but all of its one term lambda_0 (tau enters the moment row with 1), far above
    // round-off. Accepting it leaves a2 at 3e-7.
    const double a2 = 3e-7;
    Degenerate D(kEps - a2 * kR * kF, GetParam());
    D.active = {+1, -1, 0, 0};
    D.x = {kEps, 0.0, a2, a2 * kF};
    const auto out = D.solve();
    ASSERT_TRUE(out.verified);
    EXPECT_NEAR(D.x[2], 0.0, kTol);
    EXPECT_NEAR(D.x[0], kEps - a2 * kR * kF, kTol * kR * kF);
    EXPECT_EQ(D.active[0], 0);
}

TEST_P(DegenerateFrame, NeededMuscleStaysAtItsClosedForm) {
    // |T| > eps: the driver saturates at +eps and the flexor carries the rest,
    // a1 = (T - eps) / (r F), the extensor at 0 with a positive multiplier. The round-off test on
    // wrong signs must not release what belongs at a bound.
    const double torque = kEps + 0.3 * kR * kF;
    Degenerate D(torque, GetParam());
    const auto out = D.solveFromCoContraction();
    ASSERT_TRUE(out.verified);
    EXPECT_NEAR(D.x[1], 0.3, kTol);
    EXPECT_NEAR(D.x[2], 0.0, kTol);
    EXPECT_EQ(D.active[0], +1);
    EXPECT_EQ(D.active[2], -1);
}

TEST_P(DegenerateFrame, DriverDriftingPastItsBoundLeavesTheFaceEarly) {
    // T just above eps: the driver saturates at +eps and the flexor carries the remainder,
    // a1 = 1e-3 (closed form, as NeededMuscleStaysAtItsClosedForm). From co-contraction at 0.2
    // with everything free, the first face's optimum is tau = T, a1 = a2 = 0: both muscles slide
    // there, halving each step, and the driver follows at the same rate, passing eps while
    // 0.4 N m short of T. Converging that face first (to a ~ 2e-5, where the stationarity test
    // passes) made the whole solve 21 Newton steps (dense) and 26 (KLU); leaving it once tau is
    // beyond eps by 4 of its own steps, 14 and 15.
    const double torque = kEps + 1e-3 * kR * kF;
    Degenerate D(torque, GetParam());
    const auto out = D.solveFromCoContraction();
    ASSERT_TRUE(out.verified);
    EXPECT_EQ(D.active[0], +1);
    EXPECT_EQ(D.x[0], kEps);
    EXPECT_NEAR(D.x[1], 1e-3, kTol);
    EXPECT_NEAR(D.x[2], 0.0, kTol);
    EXPECT_NEAR(D.x[3], 1e-3 * kF, kTol * 2 * kF);  // compression of the flexor alone
    EXPECT_LT(out.newtonIterations, 18);
}

}  // namespace
}  // namespace fsim::ida
