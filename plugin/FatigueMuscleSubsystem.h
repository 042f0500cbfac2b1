#pragma once
/// @file FatigueMuscleSubsystem.h
/// A Simbody force subsystem of Hill-type muscles on via-point paths whose maximum contractile
/// force is reduced by three-compartment fatigue held as Simbody discrete state (issue 3).
///
/// Per muscle (paper Sec. 2.2 and 2.5):
///
///   F    = F_PE(l~) + F_CE                        tension, the same in every path segment
///   F_CE = a * RC * F^_CE,  F^_CE = F0 fL(l~) fV(v~)                       (Eq. 7, Eq. 22)
///   RC   = M_A + M_R = 1 - M_F                                             (Eq. 21)
///   TL   target load fed to the fatigue model over each step (below)
///
/// applied at every path point along the adjacent segment unit vectors (Eq. 4-6, MusclePath.h).
/// The fatigue state (M_A, M_R, M_F) evolves by Eq. 23-26 through fsim::FatigueModel::advance.
///
/// ### When the fatigue update happens (see plugin/README.md)
/// Each muscle has an auto-update discrete variable holding the committed fatigue state M_c and
/// the time t_c it was committed. At any evaluation time t (Dynamics stage), with dt = t - t_c,
/// the muscle uses
///
///   a_m  = a(t_c + dt/2)                                  activation at the step midpoint
///   TL   = a_m * RC( advance(M_c, a_m * RC(M_c), dt/2) )  RC at the midpoint (predictor)
///   M(t) = advance(M_c, TL, dt)                           (TL = a * RC(M_c) when dt = 0)
///
/// and offers (M(t), t) as the variable's update value. A SimTK::Integrator swaps the update in
/// at the start of every internal step (and at initialize()), so M_c/t_c are the state and time
/// at the start of the current step. Consequences:
/// - the force is continuous in time, also across the swap (RC at the end of one step equals RC
///   at the start of the next), so the integrator's error control sees a smooth force;
/// - over one step TL is held constant at its midpoint value: the fatigue history is second
///   order in the step size h (error per step ~ h^3 |d^2 TL/dt^2|); fatigue rates are ~0.01/s,
///   so this is far below the mechanical integration error for ordinary steps;
/// - fsim::FatigueModel::advance is exact for constant TL, so no error comes from the stiffness
///   of Eq. 26 (rates up to L_D = 10/s) whatever the step;
/// - the activation used for the force is a(t) itself; TL uses a(t_c + dt/2);
/// - a time stepper that never swaps auto-update variables (SemiExplicitEulerTimeStepper) keeps
///   t_c at the start: the fatigue still evolves, but over one ever-longer "step"; use a
///   SimTK::Integrator (or call State::autoUpdateDiscreteVariables() yourself after each step).
///
/// ### Stages
/// Path length, fiber length, moment arms: Position. Lengthening speed, fiber velocity, F_PE,
/// F^_CE: Velocity. TL, fatigue state, RC, F_CE, tension, stress, power: Dynamics.
/// calcPotentialEnergy() is the energy stored in the passive elements (Position data).
///
/// Errors throw std::invalid_argument / std::logic_error naming the muscle and the problem.

#include "muscle/FatigueModel.h"
#include "muscle/HillMuscle.h"
#include "plugin/MusclePath.h"

#include <SimTKcommon.h>
#include <simbody/internal/ForceSubsystem.h>
#include <simbody/internal/MultibodySystem.h>

#include <string>

namespace fsim {

/// The force subsystem handle. Construct it on a MultibodySystem (it adds itself, like
/// GeneralForceSubsystem), add muscles, then realizeTopology(). Muscle indices are 0, 1, ... in
/// the order of addMuscle().
class FatigueMuscleSubsystem : public SimTK::ForceSubsystem {
public:
    explicit FatigueMuscleSubsystem(SimTK::MultibodySystem& system);

    /// @name Topology (before realizeTopology(); afterwards these throw std::logic_error)
    /// @{
    /// Add a muscle with its path, Hill parameters, fatigue rates and initial fatigue state.
    /// Throws naming the muscle for a path with fewer than two points, a path point on a body that
    /// is not in this subsystem's system, invalid Hill/fatigue parameters or initial state, a
    /// duplicate name, or when topology was already realized. Returns the muscle index.
    int addMuscle(const MuscleParameters& muscle, const MusclePath& path,
                  const FatigueParameters& fatigue = FatigueParameters(),
                  const FatigueState& initialFatigue = FatigueState());
    /// Activation from a function of time a(t) (one argument) instead of the State. The subsystem
    /// takes over ownership. Values outside [0, 1] throw when realized (Dynamics).
    void setActivationFunction(int muscle, SimTK::Function* adoptedActivation);
    /// Default value of the muscle's activation discrete variable (0 unless set); in [0, 1].
    void setDefaultActivation(int muscle, double activation);
    /// @}

    int getNumMuscles() const;
    const std::string& getMuscleName(int muscle) const;
    /// Index of the named muscle, or -1.
    int findMuscleIndex(const std::string& name) const;
    const HillMuscle& getHillMuscle(int muscle) const;
    const FatigueModel& getFatigueModel(int muscle) const;
    const MusclePath& getPath(int muscle) const;
    bool hasActivationFunction(int muscle) const;

    /// @name State variables
    /// @{
    /// Set the activation discrete variable (invalidates Dynamics). If the state is realized to
    /// Dynamics, the fatigue state reached at the state's time is committed first, so the new
    /// activation acts from exactly that time (otherwise from the last commit t_c). Re-initialize
    /// the integrator with the changed state. Throws std::invalid_argument naming the muscle
    /// unless 0 <= a <= 1; std::logic_error if the activation is a function of time.
    void setActivation(SimTK::State& state, int muscle, double activation) const;
    /// The activation in effect at the state's time (Time stage for a function, any stage for the
    /// discrete variable).
    double getActivation(const SimTK::State& state, int muscle) const;
    /// Set the committed fatigue state: it holds at the state's current time (t_c is reset, so
    /// no time elapses until the next commit). Validated with FatigueModel::validateState.
    void setFatigueState(SimTK::State& state, int muscle, const FatigueState& fatigue) const;
    /// The committed fatigue state M_c (any stage) and its commit time t_c (NaN until the first
    /// commit by an integrator).
    const FatigueState& getCommittedFatigueState(const SimTK::State& state, int muscle) const;
    double getFatigueCommitTime(const SimTK::State& state, int muscle) const;
    /// @}

    /// @name Position-stage results
    /// @{
    double getPathLength(const SimTK::State& state, int muscle) const;        ///< L [m]
    double getFiberLength(const SimTK::State& state, int muscle) const;       ///< l = L - l_s [m]
    /// Moment arm about mobility `which` of `mobod`: r = -dL'/du = -dL/dq for a pin [m or
    /// dimensionless for a slider]. Computed, not cached.
    double calcMomentArm(const SimTK::State& state, int muscle, const SimTK::MobilizedBody& mobod,
                         SimTK::MobilizerUIndex which = SimTK::MobilizerUIndex(0)) const;
    /// Ground locations of the path points p_GP [m], origin first.
    SimTK::Array_<SimTK::Vec3> getPathPointLocations(const SimTK::State& state, int muscle) const;
    /// @}

    /// @name Velocity-stage results
    /// @{
    double getLengtheningSpeed(const SimTK::State& state, int muscle) const;  ///< L' [m/s]
    double getFiberVelocity(const SimTK::State& state, int muscle) const;     ///< l' [m/s]
    double getPassiveForce(const SimTK::State& state, int muscle) const;      ///< F_PE [N]
    double getMaxContractileForce(const SimTK::State& state, int muscle) const;  ///< F^_CE [N]
    /// Length- and speed-dependent quantities (fL, fV, normalized length and velocity, ...).
    const MuscleForceState& getForceState(const SimTK::State& state, int muscle) const;
    /// @}

    /// @name Dynamics-stage results
    /// @{
    double getTargetLoad(const SimTK::State& state, int muscle) const;        ///< TL
    /// The fatigue state in effect at the state's time, M(t) above.
    const FatigueState& getFatigueState(const SimTK::State& state, int muscle) const;
    double getResidualCapacity(const SimTK::State& state, int muscle) const;  ///< RC of M(t)
    double getContractileForce(const SimTK::State& state, int muscle) const;  ///< F_CE [N]
    double getTension(const SimTK::State& state, int muscle) const;           ///< F [N]
    double getStress(const SimTK::State& state, int muscle) const;            ///< F_CE/PCSA [Pa]
    /// Power delivered by the muscle to the bodies, -F L' [W].
    double getPower(const SimTK::State& state, int muscle) const;
    /// @}

    /// Energy stored in all passive elements [J] (Position stage).
    double calcPassiveEnergy(const SimTK::State& state) const;

    class Guts;  // implementation, in FatigueMuscleSubsystem.cpp

private:
    const Guts& getGuts() const;
    Guts& updGuts();
};

}  // namespace fsim
