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
    explicit PolishSetup(const JointProblem& j, KktPolisher::LinearAlgebra la = KktPolisher::LinearAlgebra::Auto)
        : jp(j),
          s(jp.structure()),
          f(makeFrame(s)),
          t(new FrameTNLP(s)),
          p(s, *t, la),
          x(s.numVariables(), 0.5),
          lambda(s.numEqualities(), 0.0),
          zL(s.numVariables(), 0.0),
          zU(s.numVariables(), 0.0),
          active(s.numVariables(), 0) {
        jp.fill(f);
        t->setFrame(&f);
    }
    KktPolisher::Outcome solve(KktPolisher::Settings st = {}) { return p.solve(x, active, lambda, zL, zU, st); }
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

// Every closed-form test runs with both factorisations of the KKT matrix (dense LU, KLU).
class KktPolisherAlgebra : public ::testing::TestWithParam<KktPolisher::LinearAlgebra> {};
INSTANTIATE_TEST_SUITE_P(DenseAndSparse, KktPolisherAlgebra,
                         ::testing::Values(KktPolisher::LinearAlgebra::Dense, KktPolisher::LinearAlgebra::Sparse));

TEST_P(KktPolisherAlgebra, CorrectsAWrongActiveSetToTheClosedForm) {
    PolishSetup S(twoMuscles(), GetParam());
    ASSERT_EQ(S.p.linearAlgebra(), GetParam());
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

TEST_P(KktPolisherAlgebra, FreeVariableLeavingItsBoundBecomesActive) {
    // Driver |tau| <= 2 costs nothing; all free at the start, Newton wants the driver to carry
    // everything; it must end at +2 (active) with the muscle carrying the rest.
    JointProblem jp;
    jp.momentArm = {0.03};
    jp.maxForce = {1000.0};
    jp.passiveForce = {0.0};
    jp.pcsa = {1000.0 / 0.6e6};
    jp.eps = {2.0};
    jp.torque = {9.5};
    PolishSetup S(jp, GetParam());
    const auto out = S.solve();
    ASSERT_TRUE(out.verified);
    EXPECT_EQ(S.active[0], +1);
    EXPECT_EQ(S.x[0], 2.0);
    EXPECT_NEAR(S.x[1], 7.5 / 30.0, 1e-9);
    EXPECT_GT(S.zU[0], 0.0);  // a strictly positive multiplier on the active driver bound
}

TEST_P(KktPolisherAlgebra, InfeasibleFrameIsNeverVerified) {
    JointProblem jp = twoMuscles();
    jp.torque = {0.03 * (1200.0 + 500.0) * 1.05};  // 5% beyond both muscles at a = 1
    PolishSetup S(jp, GetParam());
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

// A chain-like problem big enough for Auto to choose the sparse factorisation: J joints, a
// flexor and an extensor on each, two biarticular muscles over each pair of neighbours, bounded
// drivers, torques of both signs (so that about half the muscles are at a = 0). The dense and
// the sparse factorisation solve the same Newton systems, so from the same (wrong: all free)
// start both must verify the same KKT point (by different paths: the sparse one keeps slower
// chord steps, as a refactorisation costs more there); they differ only by round-off, amplified near
// a = 0 where sigma^3 is flat, hence 1e-9 on activations (a in [0, 1]).
JointProblem chain(int J) {
    JointProblem jp;
    jp.joints = J;
    jp.muscles = 2 * J + 2 * (J - 1);
    jp.momentArm.assign(static_cast<std::size_t>(jp.muscles * J), 0.0);
    int m = 0;
    auto setArm = [&](int mu, int j, double r) { jp.momentArm[static_cast<std::size_t>(mu * J + j)] = r; };
    for (int j = 0; j < J; ++j) {
        setArm(m++, j, 0.03 + 0.001 * j);
        setArm(m++, j, -0.025);
    }
    for (int j = 0; j + 1 < J; ++j) {
        setArm(m, j, 0.02);
        setArm(m++, j + 1, 0.015);
        setArm(m, j, -0.018);
        setArm(m++, j + 1, -0.02);
    }
    for (int k = 0; k < jp.muscles; ++k) {
        jp.maxForce.push_back(600.0 + 37.0 * (k % 7));
        jp.passiveForce.push_back(k % 3 == 0 ? 5.0 : 0.0);
        jp.pcsa.push_back(jp.maxForce.back() / 0.6e6);
    }
    for (int j = 0; j < J; ++j) {
        jp.eps.push_back(0.5);
        jp.torque.push_back(12.0 * std::sin(0.7 * j + 0.3));
    }
    return jp;
}

TEST(KktPolisher, DenseAndSparseFactorisationsAgreeOnAChain) {
    const JointProblem jp = chain(40);
    PolishSetup D(jp, KktPolisher::LinearAlgebra::Dense);
    PolishSetup S(jp);  // Auto
    ASSERT_GT(S.s.numVariables() + S.s.numEqualities(), KktPolisher::kSparseAbove);
    ASSERT_EQ(S.p.linearAlgebra(), KktPolisher::LinearAlgebra::Sparse);
    KktPolisher::Settings st;
    st.maxActiveSetChanges = 500;  // from "all free" the bounds are found one by one
    const auto od = D.solve(st);
    const auto os = S.solve(st);
    ASSERT_TRUE(od.verified);
    ASSERT_TRUE(os.verified);
    int atZero = 0;
    for (int k = 0; k < jp.muscles; ++k) {
        const int i = jp.activation(k);
        EXPECT_NEAR(D.x[static_cast<std::size_t>(i)], S.x[static_cast<std::size_t>(i)], 1e-9) << "muscle " << k;
        EXPECT_EQ(D.active[static_cast<std::size_t>(i)], S.active[static_cast<std::size_t>(i)]) << "muscle " << k;
        atZero += S.active[static_cast<std::size_t>(i)] < 0;
    }
    EXPECT_GT(atZero, 10);  // the case exercises active bounds, not only free variables
    // Torque balance holds at the sparse answer (the KKT test's 1e-8 N m).
    for (int j = 0; j < jp.joints; ++j) {
        double tau = S.x[static_cast<std::size_t>(jp.driver(j))];
        for (int k = 0; k < jp.muscles; ++k)
            tau += jp.momentArm[static_cast<std::size_t>(k * jp.joints + j)] *
                   (jp.maxForce[static_cast<std::size_t>(k)] * S.x[static_cast<std::size_t>(jp.activation(k))] +
                    jp.passiveForce[static_cast<std::size_t>(k)]);
        EXPECT_NEAR(tau, jp.torque[static_cast<std::size_t>(j)], 1e-8) << "joint " << j;
    }
}

// Active-set changes on the KLU path are bordered updates of the last factorisation
// (KktBorders.cpp), not refactorisations. Warm from one frame's answer, frames whose torques
// changed enough to switch muscles over must reach the KKT point that the dense LU (a
// factorisation of the frame's own KKT matrix at every Newton step) reaches: first a violent
// change (every third torque reversed: dozens of active-set changes), then a mild one (one joint
// reversed, the others +2 %). Both must have taken bordered steps. 1e-9 on activations as above.
TEST(KktPolisher, BorderedActiveSetChangesAgreeWithTheDenseSolve) {
    PolishSetup D(chain(40), KktPolisher::LinearAlgebra::Dense);
    PolishSetup S(chain(40));
    ASSERT_EQ(S.p.linearAlgebra(), KktPolisher::LinearAlgebra::Sparse);
    KktPolisher::Settings st;
    st.maxActiveSetChanges = 500;
    ASSERT_TRUE(D.solve(st).verified);
    ASSERT_TRUE(S.solve(st).verified);
    for (int frame = 0; frame < 2; ++frame) {
        for (PolishSetup* P : {&D, &S}) {
            for (int j = 0; j < P->jp.joints; ++j) {
                double& tau = P->jp.torque[static_cast<std::size_t>(j)];
                tau *= frame == 0 ? (j % 3 == 0 ? -0.5 : 1.3) : (j == 17 ? -1.0 : 1.02);
            }
            P->jp.fill(P->f);
        }
        const long before = S.p.borderedSteps();
        const auto od = D.solve(st);
        const auto os = S.solve(st);
        ASSERT_TRUE(od.verified) << "frame " << frame;
        ASSERT_TRUE(os.verified) << "frame " << frame;
        EXPECT_GE(os.activeSetChanges, 2) << "frame " << frame;
        EXPECT_GT(S.p.borderedSteps(), before) << "frame " << frame;
        for (int k = 0; k < S.jp.muscles; ++k) {
            const auto i = static_cast<std::size_t>(S.jp.activation(k));
            EXPECT_NEAR(D.x[i], S.x[i], 1e-9) << "frame " << frame << ", muscle " << k;
            // The same active status, except for a muscle at its bound to round-off (1e-12): free
            // at a = 4e-15 in one solve and held at 0 in the other is the same point, and which
            // of the two a solve reports depends on the last bit of a multiplier near 0.
            const bool atBound = std::fabs(D.x[i]) <= 1e-12 && std::fabs(S.x[i]) <= 1e-12;
            if (!atBound) {
                EXPECT_EQ(D.active[i], S.active[i])
                    << "frame " << frame << ", muscle " << k << ": x dense " << D.x[i] << ", sparse " << S.x[i];
            }
        }
    }
}

// The fast path on a chain whose drivers have tight bounds (|tau| <= 1e-3 N m) and whose torques
// move frame by frame: muscles switch on and off and some sit at a = 0 where sigma^3 is flat.
// Regression (Simbody benchmark chains, N >= 4): the linear-convergence-to-a-bound rule once
// fixed every muscle at 0 while the drivers were being pushed far past their bounds, and no
// frame verified. Every frame after the first must be verified by the fast path, with the same
// activations as a cold Ipopt + polish solve of that frame (1e-7: both are KKT points verified
// to round-off; the margin covers the flat directions at a ~ 0).
TEST(KktPolisher, FastPathFollowsAChainWithTightDriverBounds) {
    JointProblem jp = chain(8);
    for (double& e : jp.eps) e = 1e-3;
    ProblemStructure s = jp.structure();
    StaticOptimizer fast(s);
    SolverOptions coldOptions;
    coldOptions.warmStart = false;
    coldOptions.activeSetFastPath = false;
    StaticOptimizer cold(s, coldOptions);
    FrameProblem f = makeFrame(s);
    int fastFrames = 0;
    const int frames = 60;
    for (int k = 0; k < frames; ++k) {
        for (int j = 0; j < jp.joints; ++j) jp.torque[static_cast<std::size_t>(j)] = 0.5 * std::sin(0.7 * j + 0.05 * k);
        jp.fill(f);
        const FrameResult rf = fast.solve(f);
        ASSERT_EQ(rf.status, FrameStatus::Solved) << "frame " << k;
        const SolveMethod method = rf.method;
        const std::vector<double> xf = rf.x;
        const FrameResult& rc = cold.solve(f);
        ASSERT_EQ(rc.status, FrameStatus::Solved) << "frame " << k;
        ASSERT_EQ(rc.method, SolveMethod::IpoptPolished) << "frame " << k;
        for (int m = 0; m < jp.muscles; ++m)
            EXPECT_NEAR(xf[static_cast<std::size_t>(jp.activation(m))],
                        rc.x[static_cast<std::size_t>(jp.activation(m))], 1e-7)
                << "frame " << k << " muscle " << m;
        fastFrames += method == SolveMethod::ActiveSet;
    }
    EXPECT_GE(fastFrames, frames - 4);  // measured: 58 of 59 (one frame changes more bounds than the fast path tries)
}

}  // namespace
}  // namespace fsim::ida
