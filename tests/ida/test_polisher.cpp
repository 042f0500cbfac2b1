// The active-set Newton solve / KKT test (KktPolisher) on its own.
//
// Tolerances: a verified result satisfies stationarity to 1e-9 (scaled cost, weights <= 1) and
// |A x - b| <= 1e-8; Newton converges quadratically, so the closed forms are met to ~1e-12;
// the checks use 1e-9 on activations.
#include "ida/FrameTnlp.h"
#include "ida/KktPolisher.h"
#include "tests/ida/JointProblem.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fsim::ida {
namespace {

using test::JointProblem;

struct PolishSetup {
    JointProblem jp;
    ProblemStructure s;
    FrameProblem f;
    Ipopt::SmartPtr<FrameTNLP> t;
    KktPolisher p;
    std::vector<double> x, lambda, zL, zU;
    KktPolisher::ActiveSet active;
    explicit PolishSetup(const JointProblem& j)
        : jp(j), s(jp.structure()), f(makeFrame(s)), t(new FrameTNLP(s)), p(s, *t),
          x(s.numVariables(), 0.5), lambda(s.numEqualities(), 0.0), zL(s.numVariables(), 0.0),
          zU(s.numVariables(), 0.0), active(s.numVariables(), 0) {
        jp.fill(f);
        t->setFrame(&f);
    }
    KktPolisher::Outcome solve() { return p.solve(x, active, lambda, zL, zU, {}); }
};

JointProblem twoMuscles() {
    JointProblem jp;
    jp.muscles = 2;
    jp.momentArm = {0.03, 0.03};
    jp.maxForce = {1200.0, 500.0};
    jp.passiveForce = {0.0, 0.0};
    jp.pcsa = {1200.0 / 0.6e6, 500.0 / 0.6e6};
    jp.eps = {0.0};
    jp.torque = {25.0};
    return jp;
}

TEST(KktPolisher, CorrectsAWrongActiveSetToTheClosedForm) {
    PolishSetup S(twoMuscles());
    // Wrong guess: both muscles off (at a = 0). Their multipliers have the wrong sign, so the
    // solver must release them and find the sigma^3 split F_i ~ PCSA_i^1.5.
    S.active = {-1, -1, -1};
    const auto out = S.solve();
    ASSERT_TRUE(out.verified);
    EXPECT_GE(out.activeSetChanges, 1);
    const double p1 = std::pow(S.jp.pcsa[0], 1.5);
    const double p2 = std::pow(S.jp.pcsa[1], 1.5);
    EXPECT_NEAR(S.x[1] * 1200.0, 25.0 / 0.03 * p1 / (p1 + p2), 1e-9 * 1200.0);
    EXPECT_NEAR(S.x[2] * 500.0, 25.0 / 0.03 * p2 / (p1 + p2), 1e-9 * 500.0);
    EXPECT_EQ(S.active[1], 0);
    EXPECT_EQ(S.active[2], 0);
    EXPECT_EQ(S.x[0], 0.0);  // the fixed driver stays exactly at its bound
}

TEST(KktPolisher, FreeVariableLeavingItsBoundBecomesActive) {
    // Driver |tau| <= 2 costs nothing; all free at the start, Newton wants the driver to carry
    // everything; it must end at +2 (active) with the muscle carrying the rest.
    JointProblem jp;
    jp.momentArm = {0.03};
    jp.maxForce = {1000.0};
    jp.passiveForce = {0.0};
    jp.pcsa = {1000.0 / 0.6e6};
    jp.eps = {2.0};
    jp.torque = {9.5};
    PolishSetup S(jp);
    const auto out = S.solve();
    ASSERT_TRUE(out.verified);
    EXPECT_EQ(S.active[0], +1);
    EXPECT_EQ(S.x[0], 2.0);
    EXPECT_NEAR(S.x[1], 7.5 / 30.0, 1e-9);
    EXPECT_GT(S.zU[0], 0.0);  // a strictly positive multiplier on the active driver bound
}

TEST(KktPolisher, InfeasibleFrameIsNeverVerified) {
    JointProblem jp = twoMuscles();
    jp.torque = {0.03 * (1200.0 + 500.0) * 1.05};  // 5% beyond both muscles at a = 1
    PolishSetup S(jp);
    S.active = {-1, +1, +1};
    const auto out = S.solve();
    EXPECT_FALSE(out.verified);
}

TEST(KktPolisher, IdentifyUsesDistanceAndMultipliers) {
    PolishSetup S(twoMuscles());
    const std::vector<double> x = {0.0, 2e-5, 0.4}, zL = {0.0, 1e-9, 1e-12}, zU = {0, 0, 0};
    S.p.identify(x.data(), zL.data(), zU.data(), S.active);
    EXPECT_EQ(S.active[0], -1);  // fixed variable
    EXPECT_EQ(S.active[1], -1);  // 2e-5 from its bound, below 1e-4 of the range
    EXPECT_EQ(S.active[2], 0);
}

}  // namespace
}  // namespace fsim::ida
