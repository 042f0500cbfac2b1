// formulations/simbody/RkfStepper against Simbody's own RungeKuttaFeldbergIntegrator under a
// TimeStepper: the stepper claims Simbody's method, error norm, step-size rule and output-time
// cuts, so on the same system and accuracy it must take the same steps (counts equal) and reach
// the same states, with only the order of the floating-point sums differing.
#include "SimbodyTestModels.h"
#include "formulations/simbody/RkfStepper.h"
#include "formulations/simbody/SimbodyBuilder.h"
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

using namespace fsim;
using fsim::formulations::simbody::RkfStepper;

namespace {

struct Comparison {
    double maxStateDiff = 0;    // largest |y_simbody - y_stepper| over the outputs
    double maxFatigueDiff = 0;  // largest |M_F| difference (muscle 0), if the model has muscles
    int simbodySteps = 0, stepperSteps = 0, simbodyAttempts = 0, stepperAttempts = 0;
};

/// States compared at the outputs up to `stateSpan`, steps counted over `duration`.
Comparison compare(const std::string& file, double accuracy, double duration, double interval, double stateSpan) {
    const model::ModelDescription desc = model::loadModelFile(fsim_test::modelPath(file));
    formulations::simbody::SimbodyModel::Options opt;
    opt.activationFunctions = true;
    auto m = formulations::simbody::buildSimbodyModel(desc, opt);
    SimTK::State a = m->state, b = m->state;
    m->system.realize(b, SimTK::Stage::Instance);
    SimTK::RungeKuttaFeldbergIntegrator integ(m->system);
    integ.setAccuracy(accuracy);
    integ.setConstraintTolerance(std::min(1e-6, accuracy));
    SimTK::TimeStepper ts(m->system, integ);
    ts.initialize(a);
    RkfStepper stepper(m->system, accuracy);
    stepper.initialize(b);
    Comparison c;
    const int n = int(std::lround(duration / interval));
    for (int k = 1; k <= n; ++k) {
        const double tk = k * interval;
        ts.stepTo(tk);
        while (b.getTime() < tk) stepper.step(b, tk);
        const SimTK::State& sa = integ.getState();
        EXPECT_EQ(sa.getTime(), b.getTime());
        for (int i = 0; i < sa.getNY() && tk <= stateSpan + 1e-12; ++i)
            c.maxStateDiff = std::max(c.maxStateDiff, std::abs(sa.getY()[i] - b.getY()[i]));
        if (m->muscles.getNumMuscles() > 0) {
            m->system.realize(sa, SimTK::Stage::Dynamics);
            m->system.realize(b, SimTK::Stage::Dynamics);
            c.maxFatigueDiff = std::max(
                c.maxFatigueDiff, std::abs(m->muscles.getFatigueState(sa, 0).MF - m->muscles.getFatigueState(b, 0).MF));
        }
    }
    c.simbodySteps = integ.getNumStepsTaken();
    c.simbodyAttempts = integ.getNumStepsAttempted();
    c.stepperSteps = stepper.getNumStepsTaken();
    c.stepperAttempts = stepper.getNumStepsAttempted();
    std::printf(
        "[ measured ] %s at %g: steps %d / %d, attempts %d / %d (Simbody / stepper), max |dy| %.2e, "
        "max |dM_F| %.2e\n",
        file.c_str(), accuracy, c.simbodySteps, c.stepperSteps, c.simbodyAttempts, c.stepperAttempts, c.maxStateDiff,
        c.maxFatigueDiff);
    return c;
}

}  // namespace

// The 3D double pendulum (Gimbal shoulder, so q errors go through N Wu N^+) and the elbow arm of
// the FDA benchmark (pins, the passive flexor whose fatigue commits at every step start), 2 s
// with outputs every 10 ms: the same steps and attempts throughout (a different step-size rule or
// error norm would change the counts within a few steps). States: the two differ by the order of
// the sums in each stage (~1e-16 per operation), tolerance 1e-9 (rad, rad/s). The elbow swing
// amplifies that round-off to 1.7e-12 over the 2 s; the double pendulum passes near its Gimbal
// singularity at t ~ 0.15 s, where round-off grows ~1e3x per 10 ms (measured 1e-4 by 2 s), so its
// states are compared over the first 0.1 s (measured 4.8e-14) and only its counts after that.
TEST(SimbodyRkfStepper, TakesSimbodyIntegratorStepsAndReachesItsStates) {
    for (const auto& [file, span] : {std::pair<const char*, double>{"double_pendulum_3d.yaml", 0.1},
                                     std::pair<const char*, double>{"elbow.yaml", 2.0}}) {
        SCOPED_TRACE(file);
        const Comparison c = compare(file, 1e-6, 2.0, 0.01, span);
        EXPECT_EQ(c.simbodySteps, c.stepperSteps);
        EXPECT_EQ(c.simbodyAttempts, c.stepperAttempts);
        EXPECT_GT(c.stepperAttempts, c.stepperSteps);  // the run includes rejected steps
        EXPECT_LT(c.maxStateDiff, 1e-9);
        EXPECT_LT(c.maxFatigueDiff, 1e-12);
    }
}

// A system with constraint equations (the four-bar's loop closure) is not the stepper's: it
// says so, and refuses to start (the formulation uses Simbody's integrator there).
TEST(SimbodyRkfStepper, RefusesSystemsWithConstraints) {
    const model::ModelDescription desc = model::loadModelFile(fsim_test::modelPath("four_bar.yaml"));
    auto m = formulations::simbody::buildSimbodyModel(desc, {});
    SimTK::State s = m->state;
    m->system.realize(s, SimTK::Stage::Instance);
    EXPECT_FALSE(RkfStepper::canStep(s));
    RkfStepper stepper(m->system, 1e-6);
    EXPECT_THROW(stepper.initialize(s), std::logic_error);
}
