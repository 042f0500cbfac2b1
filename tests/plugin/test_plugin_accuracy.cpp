// Fatigue as accurate as the integrator: one muscle at full activation on a damped pendulum
// against the closed form of the fatigue model under a = 1, and under a sinusoidal activation the
// error against a fine standalone solution shrinking with the accuracy asked for.
#include "FullActivationClosedForm.h"
#include "PluginTestModels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using fsim::FatigueState;
using fsim::test::PendulumModel;

namespace {

struct FullActivationRun {
    FatigueState M;
    int steps = 0;
};

/// The case: the pendulum held at a = 1 for `duration` s, RK-Merson at `accuracy`, no
/// maximum step size; stepTo() ties the fatigue accuracy to the integrator's.
FullActivationRun runFullActivation(double accuracy, double duration) {
    PendulumModel model(fsim::test::holdingMuscle(), 2.0);
    SimTK::State s = model.system.realizeTopology();
    model.muscles.setActivation(s, model.muscle, 1.0);
    SimTK::RungeKuttaMersonIntegrator integ(model.system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(model.system, integ);
    ts.initialize(s);
    model.muscles.stepTo(ts, duration);
    const SimTK::State& sf = integ.getState();
    model.system.realize(sf, SimTK::Stage::Dynamics);
    return {model.muscles.getFatigueState(sf, model.muscle), integ.getNumStepsTaken()};
}

/// M(t) of the continuous problem TL = a(t) RC(t) for the sine activation, by 1 ms midpoint
/// steps with a half-step RC predictor (second order; its own error ~1e-11 at 60 s, well below
/// the tolerances compared).
FatigueState sineReference(double tEnd) {
    const fsim::FatigueModel model(fsim::FatigueParameters{});
    FatigueState M;
    const double h = 1e-3;
    const int n = int(std::lround(tEnd / h));
    for (int k = 0; k < n; ++k) {
        const double aMid = fsim::test::SineActivation::value((k + 0.5) * h);
        const FatigueState half = model.advance(M, aMid * M.residualCapacity(), 0.5 * h);
        M = model.advance(M, aMid * half.residualCapacity(), h);
    }
    return M;
}

FatigueState runSine(double accuracy, double tEnd) {
    PendulumModel model(fsim::test::holdingMuscle(), 2.0);
    model.muscles.setActivationFunction(model.muscle, new fsim::test::SineActivation);
    SimTK::State s = model.system.realizeTopology();
    SimTK::RungeKuttaMersonIntegrator integ(model.system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(model.system, integ);
    ts.initialize(s);
    model.muscles.stepTo(ts, tEnd);
    model.system.realize(integ.getState(), SimTK::Stage::Dynamics);
    return model.muscles.getFatigueState(integ.getState(), model.muscle);
}

}  // namespace

// The closed form at 20 s is M_F = 0.2666053 (paper rates). The plugin's error must follow the
// accuracy: <= 1e-5 at 1e-6 and <= 1e-7 at 1e-8 (the bounds of the requirement; the per-step
// tolerance is the accuracy and the mechanics settle after a few seconds, so only a few steps
// remain to accumulate error).
TEST(PluginAccuracy, FullActivationFatigueMatchesClosedFormAtTheIntegratorAccuracy) {
    const fsim::FatigueParameters p;
    const auto exact = fsim::test::fullActivationFatigue(p.F, p.R, p.LD, 20.0);
    EXPECT_NEAR(exact[2], 0.2666053, 1e-7) << "the closed form itself";
    const FullActivationRun r6 = runFullActivation(1e-6, 20.0);
    const FullActivationRun r8 = runFullActivation(1e-8, 20.0);
    std::printf("M_F(20 s): closed form %.9f; accuracy 1e-6: %.9f (%d steps); 1e-8: %.9f (%d steps)\n", exact[2],
                r6.M.MF, r6.steps, r8.M.MF, r8.steps);
    EXPECT_LE(std::abs(r6.M.MF - exact[2]), 1e-5);
    EXPECT_LE(std::abs(r8.M.MF - exact[2]), 1e-7);
    EXPECT_NEAR(r8.M.MA + r8.M.MR + r8.M.MF, 1.0, 1e-14);
}

// Under a(t) = 0.5 + 0.3 sin(0.3 t) the error in M_F at 60 s against the fine reference shrinks
// as the accuracy is tightened from 1e-4 to 1e-6 to 1e-8, and stays within 60 times the accuracy
// (a per-step tolerance summed over at most ~one step per second is far below that).
TEST(PluginAccuracy, SineActivationFatigueErrorShrinksWithAccuracy) {
    const FatigueState ref = sineReference(60.0);
    double err[3];
    const double acc[3] = {1e-4, 1e-6, 1e-8};
    for (int i = 0; i < 3; ++i) err[i] = std::abs(runSine(acc[i], 60.0).MF - ref.MF);
    std::printf("|M_F - ref| at 60 s: 1e-4: %.2e, 1e-6: %.2e, 1e-8: %.2e (M_F = %.6f)\n", err[0], err[1], err[2],
                ref.MF);
    for (int i = 0; i < 3; ++i) EXPECT_LE(err[i], 60 * acc[i]) << "accuracy " << acc[i];
    // Loose accuracies are limited by the longest piece (0.05 s) rather than the tolerance, so
    // 1e-4 and 1e-6 may agree to within a few per cent; 1e-8 must be clearly better.
    EXPECT_LE(err[1], 1.1 * err[0]);
    EXPECT_LT(err[2], 0.5 * err[1]);
    EXPECT_GT(ref.MF, 0.2) << "the muscle must fatigue for the test to mean much";
}

// At rest (a = 0, the muscle's default, no function) TL = a RC = 0 over every step, so each step
// advances the fatigue state in one exact piece. Relax branch of Eq. 26 (M_A > TL = 0):
// M_A' = -(L_R + F) M_A, M_F' = F M_A - R M_F, so with k = L_R + F
//   M_A(t) = M_A0 e^{-k t},   M_F(t) = M_F0 e^{-R t} + F M_A0 (e^{-R t} - e^{-k t}) / (k - R).
// The run must match that to round-off (each step's closed form composes; ~100 steps of a few
// ulps each), whatever the integrator's accuracy.
TEST(PluginAccuracy, RestRecoveryMatchesClosedFormInOnePiecePerStep) {
    PendulumModel model(fsim::test::holdingMuscle(), 2.0);
    SimTK::State s = model.system.realizeTopology();
    FatigueState M0;
    M0.MA = 0.3;
    M0.MR = 0.5;
    M0.MF = 0.2;
    model.muscles.setFatigueState(s, model.muscle, M0);
    SimTK::RungeKuttaFeldbergIntegrator integ(model.system);
    integ.setAccuracy(1e-6);
    SimTK::TimeStepper ts(model.system, integ);
    ts.initialize(s);
    const double T = 5.0;
    model.muscles.stepTo(ts, T);
    const SimTK::State& sf = integ.getState();
    model.system.realize(sf, SimTK::Stage::Dynamics);
    const FatigueState M = model.muscles.getFatigueState(sf, model.muscle);
    const fsim::FatigueParameters p;
    const double k = p.LR + p.F;
    const double MA = M0.MA * std::exp(-k * T);
    const double MF = M0.MF * std::exp(-p.R * T) + p.F * M0.MA * (std::exp(-p.R * T) - std::exp(-k * T)) / (k - p.R);
    std::printf("rest recovery over 5 s (%d steps): M_A %.3e (closed form %.3e), M_F %.15f (closed form %.15f)\n",
                integ.getNumStepsTaken(), M.MA, MA, M.MF, MF);
    EXPECT_NEAR(M.MA, MA, 1e-13);
    EXPECT_NEAR(M.MF, MF, 1e-13);
    EXPECT_NEAR(M.MA + M.MR + M.MF, 1.0, 1e-14);
    EXPECT_EQ(model.muscles.getNumFatiguePieces(sf, model.muscle), 1);
    EXPECT_EQ(model.muscles.getTargetLoad(sf, model.muscle), 0.0);
}
