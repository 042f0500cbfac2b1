#pragma once
/// @file FatigueMuscleSubsystem.h
/// A Simbody force subsystem of Hill-type muscles on via-point paths whose maximum contractile
/// force is reduced by three-compartment fatigue held as Simbody discrete state.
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
/// ### When the fatigue update happens (plugin/README.md)
/// Each muscle has an auto-update discrete variable holding the committed fatigue state M_c and
/// the time t_c it was committed. At any evaluation time t (Dynamics stage) the muscle advances
/// M_c over [t_c, t] with the coupling TL = a RC solved to the fatigue accuracy
/// (setFatigueAccuracy(); FatigueCoupling.h: midpoint steps with step doubling, exact
/// FatigueModel::advance within each piece), and offers (M(t), t) as the variable's update value.
/// A SimTK::Integrator swaps the update in at the start of every internal step (and at
/// initialize()), so M_c/t_c are the state and time at the start of the current step; the error
/// in M_F per step is below the fatigue accuracy however long the step. stepTo() sets the
/// fatigue accuracy to the integrator's accuracy. A time stepper that never swaps auto-update
/// variables (SemiExplicitEulerTimeStepper) keeps t_c at the start: call
/// State::autoUpdateDiscreteVariables() after each of its steps, or use a SimTK::Integrator.
///
/// ### Activation
/// Without activation dynamics (the default) the activation a is the State's discrete variable
/// (setActivation) or a function of time (setActivationFunction). With
/// setActivationDynamics(m, true) that input is the excitation u, and a is a continuous state:
/// da/dt = (u - a) / tau, tau = tau_act (0.01 s) while u > a, tau_deact (0.04 s) otherwise.
///
/// ### Stages
/// Path length, fiber length, moment arms: Position. Lengthening speed, fiber velocity, F_PE,
/// F^_CE: Velocity. TL, fatigue state, RC, F_CE, tension, stress, power: Dynamics.
/// calcPotentialEnergy() is the energy stored in the passive elements (Position data).
///
/// Errors throw std::invalid_argument / std::logic_error naming the muscle and the problem; a
/// query names the method and the stage it needs. An error raised while an integrator realizes the
/// state is kept (getLastError()); stepTo() rethrows it in place of the integrator's own message.

#include "muscle/FatigueModel.h"
#include "muscle/HillMuscle.h"
#include "plugin/MusclePath.h"

#include <SimTKcommon.h>
#include <simbody/internal/ForceSubsystem.h>
#include <simbody/internal/MultibodySystem.h>

#include <string>

namespace SimTK {
class TimeStepper;
}

namespace fsim {

/// Index of a muscle in its FatigueMuscleSubsystem: 0, 1, ... in the order of addMuscle().
SimTK_DEFINE_UNIQUE_INDEX_TYPE(MuscleIndex);

/// The force subsystem handle. Construct it on a MultibodySystem (it adds itself, like
/// GeneralForceSubsystem), add muscles, then realizeTopology(). Every method taking a muscle index
/// throws std::out_of_range naming the method unless 0 <= m < getNumMuscles(); the int overloads
/// at the end are the same methods for loops over plain integers.
class FatigueMuscleSubsystem : public SimTK::ForceSubsystem {
public:
    /// An empty handle (isEmptyHandle()); assign a constructed subsystem to it.
    FatigueMuscleSubsystem() = default;
    explicit FatigueMuscleSubsystem(SimTK::MultibodySystem& system);

    /// True if `s` is a FatigueMuscleSubsystem (Simbody's isInstanceOf/downcast convention).
    static bool isInstanceOf(const SimTK::Subsystem& s);
    /// `s` as a FatigueMuscleSubsystem; std::invalid_argument if it is not one.
    static const FatigueMuscleSubsystem& downcast(const SimTK::Subsystem& s);
    static FatigueMuscleSubsystem& updDowncast(SimTK::Subsystem& s);
    /// The system this subsystem belongs to.
    const SimTK::MultibodySystem& getMultibodySystem() const;

    /// @name Topology (before realizeTopology(); afterwards these throw std::logic_error)
    /// @{
    /// Add a muscle with its path, Hill parameters, fatigue rates and initial fatigue state.
    /// Throws naming the muscle for a path with fewer than two points, a path point on a body that
    /// is not in this subsystem's system, invalid Hill/fatigue parameters or initial state, a
    /// duplicate name, or when topology was already realized. Returns the muscle index.
    MuscleIndex addMuscle(const MuscleParameters& muscle, const MusclePath& path,
                          const FatigueParameters& fatigue = FatigueParameters(),
                          const FatigueState& initialFatigue = FatigueState());
    /// Activation (excitation, with activation dynamics) from a function of time (one argument)
    /// instead of the State. The subsystem takes over ownership. A value outside [0, 1] throws
    /// when realized (Dynamics), naming the muscle, the time and the value.
    void setActivationFunction(MuscleIndex muscle, SimTK::Function* adoptedActivation);
    /// Default value of the muscle's activation discrete variable (0 unless set); in [0, 1]. With
    /// activation dynamics it is also the initial activation state.
    void setDefaultActivation(MuscleIndex muscle, double activation);
    /// First-order activation dynamics for this muscle (off by default): the activation input
    /// becomes the excitation u and a follows da/dt = (u - a)/tau with tau = tauActivation [s]
    /// while u > a and tauDeactivation [s] otherwise (OpenSim's Thelen2003Muscle defaults).
    void setActivationDynamics(MuscleIndex muscle, bool on, double tauActivation = 0.01, double tauDeactivation = 0.04);
    /// @}

    int getNumMuscles() const;
    const std::string& getMuscleName(MuscleIndex muscle) const;
    /// Index of the named muscle; invalid (isValid() false) if there is none.
    MuscleIndex findMuscleIndex(const std::string& name) const;
    const HillMuscle& getHillMuscle(MuscleIndex muscle) const;
    const FatigueModel& getFatigueModel(MuscleIndex muscle) const;
    const MusclePath& getPath(MuscleIndex muscle) const;
    bool hasActivationFunction(MuscleIndex muscle) const;
    bool hasActivationDynamics(MuscleIndex muscle) const;

    /// @name Fatigue accuracy and integration
    /// @{
    /// Absolute tolerance on the M_F error of each integrator step (default 1e-8; > 0).
    void setFatigueAccuracy(double accuracy) const;
    double getFatigueAccuracy() const;
    /// ts.stepTo(time) with the fatigue accuracy set to the integrator's accuracy. If the step
    /// fails because this subsystem raised an error while being realized (an activation outside
    /// [0, 1], a fibre length <= 0, ...), throws std::runtime_error with that error's message and
    /// the integrator's, instead of the integrator's alone.
    void stepTo(SimTK::TimeStepper& ts, double time) const;
    /// The message of the last error this subsystem raised (empty if none since clearLastError()).
    const std::string& getLastError() const;
    void clearLastError() const;
    /// @}

    /// @name State variables
    /// @{
    /// Set the activation (invalidates Dynamics): the discrete variable, or, with activation
    /// dynamics, the activation state. If the state is realized to Dynamics, the fatigue state
    /// reached at the state's time is committed first, so the new activation acts from exactly that
    /// time. Re-initialize the integrator with the changed state. Throws std::invalid_argument
    /// naming the muscle unless 0 <= a <= 1; std::logic_error if the activation is a function of
    /// time (without activation dynamics).
    void setActivation(SimTK::State& state, MuscleIndex muscle, double activation) const;
    /// The activation in effect at the state's time (Time stage for a function, Model otherwise).
    double getActivation(const SimTK::State& state, MuscleIndex muscle) const;
    /// With activation dynamics: set / get the excitation u in [0, 1] (the discrete variable, or
    /// the function at the state's time). Without, the excitation is the activation.
    void setExcitation(SimTK::State& state, MuscleIndex muscle, double excitation) const;
    double getExcitation(const SimTK::State& state, MuscleIndex muscle) const;
    /// Set the committed fatigue state: it holds at the state's current time (t_c is reset, so
    /// no time elapses until the next commit). Validated with FatigueModel::validateState.
    void setFatigueState(SimTK::State& state, MuscleIndex muscle, const FatigueState& fatigue) const;
    /// The committed fatigue state M_c (Model stage) and its commit time t_c (NaN until the first
    /// commit by an integrator).
    const FatigueState& getCommittedFatigueState(const SimTK::State& state, MuscleIndex muscle) const;
    double getFatigueCommitTime(const SimTK::State& state, MuscleIndex muscle) const;
    /// @}

    /// @name Position-stage results
    /// @{
    double getPathLength(const SimTK::State& state, MuscleIndex muscle) const;  ///< L [m]
    double getFiberLength(const SimTK::State& state,
                          MuscleIndex muscle) const;  ///< l = sqrt((L - l_s)^2 + h^2) [m] (HillMuscle.h)
    /// Moment arm about mobility `which` of `mobod`: r = -dL'/du = -dL/dq for a pin [m or
    /// dimensionless for a slider]. Computed, not cached.
    double calcMomentArm(const SimTK::State& state, MuscleIndex muscle, const SimTK::MobilizedBody& mobod,
                         SimTK::MobilizerUIndex which = SimTK::MobilizerUIndex(0)) const;
    /// Ground locations of the path points p_GP [m], origin first.
    SimTK::Array_<SimTK::Vec3> getPathPointLocations(const SimTK::State& state, MuscleIndex muscle) const;
    /// The path as its forces see it (MusclePath.h): `count` points (path points and, inside each
    /// wrapped segment, the two tangent points), each with the body it moves with, its Ground
    /// location [m] and the unit vector of the piece to the next point (zero along a surface and
    /// after the last); a unit tension applies path_geometry::calcPointForce(e_G, count, i, 1) at
    /// point i. Views into the State's cache, valid while it stays realized.
    struct PathPolyline {
        int count = 0;
        const SimTK::MobilizedBodyIndex* body = nullptr;
        const SimTK::Vec3* p_G = nullptr;
        const SimTK::Vec3* e_G = nullptr;
        /// A moving point's dp_G/dq (Ground) and the system u it follows (-1 for the others): the
        /// force f at it also acts on that mobility with f . dp_G.
        const SimTK::Vec3* dp_G = nullptr;
        const int* u = nullptr;
    };
    PathPolyline getPathPolyline(const SimTK::State& state, MuscleIndex muscle) const;
    /// Adds the forces of the muscle's path carrying tension T [N] (paper Eq. 4-6: at each
    /// polyline point T times the difference of its adjacent segments' unit vectors, on the point's
    /// body, about the body origin, in Ground; a moving point's share f . dp_G on the mobility it
    /// follows) to `bodyForces` (indexed by MobilizedBodyIndex) and `mobilityForces` (by system
    /// u). The subsystem applies exactly this with T = getTension at Stage::Dynamics; with another
    /// T it gives, e.g., the active part of the force at another activation without changing the
    /// State. Needs Stage::Position; the vectors must have the system's body and mobility counts.
    void addInPathForces(const SimTK::State& state, MuscleIndex muscle, double tension,
                         SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector& mobilityForces) const;
    /// @}

    /// @name Velocity-stage results
    /// @{
    double getLengtheningSpeed(const SimTK::State& state, MuscleIndex muscle) const;     ///< L' [m/s]
    double getFiberVelocity(const SimTK::State& state, MuscleIndex muscle) const;        ///< l' = L' cos alpha [m/s]
    double getPassiveForce(const SimTK::State& state, MuscleIndex muscle) const;         ///< F_PE along the tendon [N]
    double getMaxContractileForce(const SimTK::State& state, MuscleIndex muscle) const;  ///< F^_CE along the tendon [N]
    /// Length- and speed-dependent quantities (fL, fV, normalized length and velocity, ...).
    const MuscleForceState& getForceState(const SimTK::State& state, MuscleIndex muscle) const;
    /// @}

    /// @name Dynamics-stage results
    /// @{
    double getTargetLoad(const SimTK::State& state, MuscleIndex muscle) const;  ///< TL
    /// The fatigue state in effect at the state's time, M(t) above.
    const FatigueState& getFatigueState(const SimTK::State& state, MuscleIndex muscle) const;
    double getResidualCapacity(const SimTK::State& state, MuscleIndex muscle) const;  ///< RC of M(t)
    double getContractileForce(const SimTK::State& state, MuscleIndex muscle) const;  ///< F_CE [N]
    double getTension(const SimTK::State& state, MuscleIndex muscle) const;           ///< F [N]
    double getStress(const SimTK::State& state, MuscleIndex muscle) const;            ///< F_CE/PCSA [Pa]
    /// Power delivered by the muscle to the bodies, -F L' [W] (includes the passive element's,
    /// whose energy is also in calcPotentialEnergy).
    double getPower(const SimTK::State& state, MuscleIndex muscle) const;
    /// Pieces the last step's fatigue update was split into (FatigueCoupling.h).
    int getNumFatiguePieces(const SimTK::State& state, MuscleIndex muscle) const;
    /// @}

    /// Energy stored in all passive elements [J] (Position stage).
    double calcPassiveEnergy(const SimTK::State& state) const;

    /// @name The same methods by plain int index
    /// @{
    void setActivationFunction(int m, SimTK::Function* f) { setActivationFunction(index(m), f); }
    void setDefaultActivation(int m, double a) { setDefaultActivation(index(m), a); }
    void setActivationDynamics(int m, bool on, double ta = 0.01, double td = 0.04) {
        setActivationDynamics(index(m), on, ta, td);
    }
    const std::string& getMuscleName(int m) const { return getMuscleName(index(m)); }
    const HillMuscle& getHillMuscle(int m) const { return getHillMuscle(index(m)); }
    const FatigueModel& getFatigueModel(int m) const { return getFatigueModel(index(m)); }
    const MusclePath& getPath(int m) const { return getPath(index(m)); }
    bool hasActivationFunction(int m) const { return hasActivationFunction(index(m)); }
    void setActivation(SimTK::State& s, int m, double a) const { setActivation(s, index(m), a); }
    double getActivation(const SimTK::State& s, int m) const { return getActivation(s, index(m)); }
    void setFatigueState(SimTK::State& s, int m, const FatigueState& M) const { setFatigueState(s, index(m), M); }
    const FatigueState& getCommittedFatigueState(const SimTK::State& s, int m) const {
        return getCommittedFatigueState(s, index(m));
    }
    double getFatigueCommitTime(const SimTK::State& s, int m) const { return getFatigueCommitTime(s, index(m)); }
    double getPathLength(const SimTK::State& s, int m) const { return getPathLength(s, index(m)); }
    double getFiberLength(const SimTK::State& s, int m) const { return getFiberLength(s, index(m)); }
    double calcMomentArm(const SimTK::State& s, int m, const SimTK::MobilizedBody& b,
                         SimTK::MobilizerUIndex which = SimTK::MobilizerUIndex(0)) const {
        return calcMomentArm(s, index(m), b, which);
    }
    SimTK::Array_<SimTK::Vec3> getPathPointLocations(const SimTK::State& s, int m) const {
        return getPathPointLocations(s, index(m));
    }
    PathPolyline getPathPolyline(const SimTK::State& s, int m) const { return getPathPolyline(s, index(m)); }
    void addInPathForces(const SimTK::State& s, int m, double tension, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                         SimTK::Vector& mobilityForces) const {
        addInPathForces(s, index(m), tension, bodyForces, mobilityForces);
    }
    double getLengtheningSpeed(const SimTK::State& s, int m) const { return getLengtheningSpeed(s, index(m)); }
    double getFiberVelocity(const SimTK::State& s, int m) const { return getFiberVelocity(s, index(m)); }
    double getPassiveForce(const SimTK::State& s, int m) const { return getPassiveForce(s, index(m)); }
    double getMaxContractileForce(const SimTK::State& s, int m) const { return getMaxContractileForce(s, index(m)); }
    const MuscleForceState& getForceState(const SimTK::State& s, int m) const { return getForceState(s, index(m)); }
    double getTargetLoad(const SimTK::State& s, int m) const { return getTargetLoad(s, index(m)); }
    const FatigueState& getFatigueState(const SimTK::State& s, int m) const { return getFatigueState(s, index(m)); }
    double getResidualCapacity(const SimTK::State& s, int m) const { return getResidualCapacity(s, index(m)); }
    double getContractileForce(const SimTK::State& s, int m) const { return getContractileForce(s, index(m)); }
    double getTension(const SimTK::State& s, int m) const { return getTension(s, index(m)); }
    double getStress(const SimTK::State& s, int m) const { return getStress(s, index(m)); }
    double getPower(const SimTK::State& s, int m) const { return getPower(s, index(m)); }
    /// @}

    class Guts;  // implementation, in FatigueMuscleSubsystemGuts.h

private:
    /// m as a MuscleIndex; std::out_of_range unless 0 <= m < getNumMuscles().
    MuscleIndex index(int m) const;
    const Guts& getGuts() const;
    Guts& updGuts();
};

}  // namespace fsim
