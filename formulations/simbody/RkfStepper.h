#pragma once
/// @file RkfStepper.h
/// SimTK::RungeKuttaFeldbergIntegrator's steps, taken without SimTK::Integrator's bookkeeping,
/// for a system without constraints or event triggers (canStep()). The same method: Fehlberg's
/// tableau with the 4th-order solution propagated, the error estimate y5 - y4, Simbody's
/// weighted RMS error norm (q errors scaled by N Wu N^+ at the step end, u and z errors by the
/// relative scaling at the step start; the largest of the three), a step accepted when that
/// norm is at most the accuracy, and Simbody's step-size rule (AbstractIntegratorRep::
/// adjustStepSize: h 0.9 (accuracy / err)^(1/4), grown only by more than 1.2x and not after a
/// step cut short, shrunk only after a failed step, by 0.1x to 5x) and step cut (a step that
/// would pass tMax ends there, as a TimeStepper stops every step at the next output time). So
/// the steps and the answer are Simbody's, to round-off.
///
/// What it leaves out is what costs there and is not needed without constraints or events:
/// Simbody's integrator evaluates its stages with SimTK::Vector expressions (a heap Vector per
/// operator), copies the previous state and its derivatives each step, computes event-trigger
/// and report bookkeeping through the TimeStepper, and its error norm allocates per call; on the
/// elbow FDA that is ~17 % of the run (callgrind). Here the stages work in buffers allocated once.
///
/// Each stage is evaluated as Simbody's integrators do (time and y set, prescribeQ/prescribeU,
/// realized to Acceleration), the prescribe calls left out when no mobilizer has a prescribed
/// motion (they would write nothing). The error norm reads the step end at Position stage (N);
/// with q' = u for every mobilizer (pins, sliders, universals, planars, welds) its N Wu N^+ is
/// Wu itself, applied without the two operator calls, and a rejected step's end is not realized. The State's auto-update discrete variables (the plugin's fatigue
/// commits) are swapped at the start of every step, as SimTK::Integrator does.

#include <Simbody.h>

namespace fsim::formulations::simbody {

class RkfStepper {
public:
    /// True when the state (realized to Instance) has no constraint equations and no event
    /// triggers: then stepping needs no projection and no event handling.
    static bool canStep(const SimTK::State& state);

    /// accuracy: relative, as SimTK::Integrator::setAccuracy (> 0).
    RkfStepper(const SimTK::System& system, double accuracy);

    /// Start from `state` (its time and y): realizes it to Acceleration. The first step size is
    /// Simbody's: the system's default time scale / 10. Throws std::logic_error unless canStep().
    void initialize(SimTK::State& state);
    /// One accepted step from the state's time, ending at tMax if it would pass it: on return
    /// `state` is at the step end, realized to Acceleration. Throws std::runtime_error naming
    /// the time when the step size underflows (after repeated failed steps; the message of the
    /// last realization that threw, if any, is appended).
    void step(SimTK::State& state, double tMax);

    int getNumStepsTaken() const { return steps_; }
    int getNumStepsAttempted() const { return attempts_; }
    /// Realizations to Acceleration (stage evaluations and accepted step ends).
    int getNumRealizations() const { return realizations_; }

private:
    void evaluate(SimTK::State& s, double t, const SimTK::Vector& y, SimTK::Vector& ydot);
    /// Time and y set (q prescribed if anything is), realized to Position.
    void realizePosition(SimTK::State& s, double t, const SimTK::Vector& y) const;
    /// From Position: u prescribed if anything is, realized to Acceleration.
    void realizeAcceleration(SimTK::State& s) const;
    double calcErrorNorm(const SimTK::State& s1);

    const SimTK::System& system_;
    double accuracy_;
    double h_ = 0;
    int nq_ = 0, nu_ = 0, nz_ = 0;
    SimTK::Vector y0_, f0_, y1_, ytmp_, err_, k_[5], uScale_, zScale_, dq_, du_, dqw_;
    bool prescribe_ = true;   ///< some mobilizer's q or u is prescribed (Motion)
    bool identityN_ = false;  ///< q' = u for every mobilizer (N = I)
    int steps_ = 0, attempts_ = 0, realizations_ = 0;
};

}  // namespace fsim::formulations::simbody
