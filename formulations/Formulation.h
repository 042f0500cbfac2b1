#pragma once
/// @file Formulation.h
/// The one interface through which the command-line tool and the validation suite use a
/// multibody formulation built from a model file. Two implementations, independent of each other:
///
///   makeSimbodyFormulation(desc)   formulations/simbody/   Simbody + the plugin (plugin/)
///   makeNaturalFormulation(desc)   formulations/natural/   natural coordinates (natural_coords/)
///
/// Everything here is formulation-free: no Simbody, no Eigen, no natural-coordinate types.
///
/// ### Conventions shared by both implementations (model/README.md has the model file side)
/// - Units SI and radians. Vectors in ground axes unless said otherwise.
/// - Joint coordinates q: the description's joint coordinates, joints in description order and
///   each joint's coordinates in its own order (coordinateLayout()); angle conventions as in
///   ModelDescription.h (revolute Rz(q0), universal Rx(q0) Ry(q1), spherical Rx Ry Rz body-fixed,
///   planar Rz(q0) then (q1, q2) [m], custom its own transform). u = dq/dt [rad/s or m/s].
///   A translational coordinate's moment arm is -dL/dq [dimensionless] and its driver effort a
///   force [N].
/// - Moment arm of muscle m about coordinate k: r = -dL/dq_k [m] (positive when shortening the
///   muscle increases q_k), on tree models; with all other coordinates held.
/// - Driver effort: the generalised force the driver applies along its coordinate, conjugate to
///   it (power = effort * dq/dt) [N m]. For a revolute joint: the torque about the joint axis that
///   the driver applies to the child (and the opposite to the parent).
/// - Joint reaction: the force and moment that the parent exerts on the child through the joint
///   constraint (not the driver effort, not muscle forces), reduced to the child's joint-frame
///   origin, ground axes [N, N m]. Closure joints report theirs the same way. A planar joint's
///   lacks the moment about its z and the force along its x and y (its mobilities); a custom
///   joint's is the whole force its mobilizer transmits (its mobilities mix rotation and
///   translation, so no part of that force is singled out as the driver's).
/// - Target load TL = F_CE / F^_CE = a * RC (F^_CE is the unfatigued maximum).
///
/// A method that the formulation does not offer for the given model or options throws
/// NotSupported (a std::runtime_error); anything else wrong throws std::runtime_error.

#include "ida/FrameStatus.h"
#include "model/ModelDescription.h"

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsim::formulations {

using ida::FrameStatus;
using model::Vec3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Thrown when a formulation does not offer what was asked for this model or these options (e.g.
/// joint-load penalties in the Simbody formulation, a joint type one formulation lacks). The
/// message says what and, where there is one, what to use instead. Callers that compare the
/// formulations (the validation suite) report such a check as "not available" instead of failed.
class NotSupported : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// How a static-optimization IDA run ended.
enum class RunStatus {
    Completed,   ///< every frame asked for was solved (or the observer stopped the run)
    Infeasible,  ///< it stopped at an infeasible frame: the endurance time
    Failed,      ///< it stopped at a frame the solver failed on (not a result)
};
/// "completed" | "infeasible" | "failed": the words of summary.json and `--json`.
const char* toString(RunStatus s);

/// One joint coordinate of the description.
struct CoordinateRef {
    int joint = -1;      ///< index into ModelDescription::joints
    int coordinate = 0;  ///< 0 .. coordinateCount(type) - 1
    /// The coordinate's own name (planar and custom joints that name theirs); else "elbow" for a
    /// one-coordinate joint, "shoulder_1", ... for the others.
    std::string label;
};
/// The coordinate order used for q and u everywhere.
std::vector<CoordinateRef> coordinateLayout(const model::ModelDescription& desc);
/// Index in the layout of (joint, coordinate), or -1.
int findCoordinate(const std::vector<CoordinateRef>& layout, int joint, int coordinate);

/// One muscle at one instant.
struct MuscleSample {
    double activation = kNaN;           ///< a
    double pathLength = kNaN;           ///< L [m]
    double lengtheningSpeed = kNaN;     ///< L' [m/s]
    double passiveForce = kNaN;         ///< F_PE along the tendon [N] (HillMuscle.h: pennation)
    double maxContractileForce = kNaN;  ///< F^_CE = F0 fL fV cos alpha, unfatigued, along the tendon [N]
    double contractileForce = kNaN;     ///< F_CE = a RC F^_CE [N]
    double stress = kNaN;               ///< sigma = F_CE / PCSA [Pa]
    double targetLoad = kNaN;           ///< TL = a RC
    /// The muscle's force in the equations of motion [N]: F_CE + F_PE, or F_CE alone under
    /// OpenSim's static-optimization conventions (IdaOptions::opensimStaticOptimization).
    double force = kNaN;
    FatigueState fatigue;  ///< in effect during this instant / frame
    double residualCapacity() const { return fatigue.residualCapacity(); }
};

/// One coordinate actuator (model::CoordinateActuator) in one IDA frame.
struct ActuatorSample {
    double control = kNaN;  ///< u [-]
    double force = kNaN;    ///< F_opt u [N m, or N on a translational coordinate]
};

struct JointReaction {
    Vec3 force{kNaN, kNaN, kNaN};   ///< [N], ground axes, by the parent on the child
    Vec3 moment{kNaN, kNaN, kNaN};  ///< [N m], about the child's joint-frame origin
};

/// One instant of a forward simulation.
struct Sample {
    double time = 0.0;
    std::vector<double> q, u;           ///< coordinateLayout() order
    std::vector<MuscleSample> muscles;  ///< description order
    double energy = kNaN;               ///< kinetic + gravitational + passive-muscle energy [J]
    double constraintError = kNaN;      ///< largest constraint violation (formulation's own measure)
};

struct SimulationOptions {
    double duration = 1.0;         ///< [s] from the analysis start time
    double outputInterval = 0.01;  ///< [s] between observer calls (the first at the start)
    double accuracy = 1e-8;        ///< integrator accuracy (relative) or its equivalent
};

/// Inverse dynamics (no optimization) at one instant of the driven motion.
struct InverseDynamicsSample {
    double time = 0.0;
    std::vector<double> q, u, udot;        ///< coordinateLayout() order
    std::vector<double> driverEfforts;     ///< description driver order [N m]
    std::vector<JointReaction> reactions;  ///< description joint order (fixed/weld included)
};

struct IdaOptions {
    double startTime = 0.0, endTime = 1.0;  ///< [s] frames t_k = startTime + k / frameRate
    double frameRate = 100.0;               ///< [Hz]
    bool untilFailure = false;              ///< ignore endTime: run until the first infeasible frame
    double maxTime = 3600.0;                ///< [s] safety limit of an untilFailure run
    model::Cost cost = model::Cost::Sigma3;
    double costPower = 2.0;
    model::SolverOptions solver;
    /// The reference baseline of the benchmarks: every frame one cold Ipopt solve (no warm start,
    /// no active-set fast path; the KKT polish of Ipopt's answer stays on, so that degenerate
    /// frames are exact too). Same answers, much slower.
    bool referenceSolver = false;
    /// Fault injection for tests: frame k (0-based) gets a real Ipopt failure (a cold solve
    /// allowed no iteration: Maximum_Iterations_Exceeded), so the run stops there with status
    /// Failed. -1: never. Maps to ida::SolverOptions::injectIterationLimitAtSolve.
    long injectSolverFailureAtFrame = -1;
    /// OpenSim's StaticOptimization conventions (use_muscle_physiology): muscle force
    /// a RC F0 fL fV cos(alpha) only, the passive fibre force F_PE left out of the equations of
    /// motion; cost sum a^activationExponent (replaces `cost`); activations bounded by each
    /// muscle's [minControl, maxControl]. Fatigue still scales the capacity by RC.
    bool opensimStaticOptimization = false;
    double activationExponent = 2.0;  ///< p of sum a^p under opensimStaticOptimization (>= 2)
    /// Frame times [s], increasing; when non-empty they replace startTime + k / frameRate (the
    /// fatigue state advances by the gap to the next frame, the last by the gap before it).
    std::vector<double> frameTimes;
    /// Options from a model's analysis section.
    static IdaOptions fromAnalysis(const model::Analysis& a);
    /// Joint-load penalties (model file `analysis.reaction_penalty`): the cost gains
    /// weight * |F|^2 per entry, F the joint reaction force [N] (JointReaction::force; the
    /// moment is not penalised). Natural formulation only; the Simbody one refuses a non-empty list.
    std::vector<model::ReactionPenalty> reactionPenalties;
    /// Natural formulation: pose each frame in joint space (formulations/natural/IdaProblem.h:
    /// every constraint multiplier but the drivers' eliminated, the reactions recovered from each
    /// subtree's wrench balance) when the model is a fully driven tree and no reaction is
    /// penalised; false keeps the paper's form with every multiplier an unknown. The two have the
    /// same solutions; the joint-space one is smaller (the system Simbody's formulation solves).
    /// The Simbody formulation is always in joint space and ignores this.
    bool eliminateReactions = true;
};

/// One frame of the static-optimization inverse dynamics (paper Sec. 2.4-2.5).
struct IdaFrame {
    int index = 0;
    double time = 0.0;
    std::vector<double> q, u, udot;
    std::vector<MuscleSample> muscles;  ///< activations solved; fatigue state of this frame
    std::vector<double> driverEfforts;  ///< [N m]
    /// Description actuator order (IdaActuators.h); the last solve's values on an unsolved frame.
    std::vector<ActuatorSample> actuators;
    std::vector<JointReaction> reactions;
    FrameStatus status = FrameStatus::Solved;  ///< toString: "solved" | "infeasible" | "failed"
    std::string solverStatus;                  ///< Ipopt's status name, or "Not_Called" (fast path)
    int iterations = 0;
    double objective = kNaN;
};

/// What an IDA run reports (both formulations build it with makeIdaSummary, IdaSummary.h, so the
/// same outcome gives the same status and the same reason text).
struct IdaSummary {
    int frames = 0;  ///< frames attempted
    RunStatus status = RunStatus::Completed;
    /// The failure instant [s] when status is Infeasible: located between the last feasible and
    /// the first infeasible frame from the continuous fatigue state and the motion's demand
    /// (ida/FatigueLoop.h "Endurance time"), so it does not step with the frame rate.
    std::optional<double> enduranceTime;
    double lastFeasibleTime = kNaN;         ///< time of the last solved frame [s]
    int firstInfeasibleFrame = -1;          ///< index of the infeasible frame, -1 if none
    double firstInfeasibleTime = kNaN;      ///< its time [s]
    std::string reason;                     ///< plain words, e.g. "frame 3151 (t = 63.02 s) infeasible: ..."
    std::vector<FatigueState> finalStates;  ///< per muscle, after the last solved frame
};

/// A model built in one formulation. Not thread-safe. Every method that needs something the model
/// does not have (e.g. inverse dynamics without drivers) throws std::runtime_error saying so.
class Formulation {
public:
    virtual ~Formulation() = default;
    /// "simbody" or "natural".
    virtual std::string name() const = 0;
    virtual const model::ModelDescription& description() const = 0;

    /// @name Kinematics
    /// @{
    /// Places the model at time t with coordinates q and rates u (coordinateLayout order). For a
    /// closed loop q must be consistent; the formulation assembles it (Newton) and throws
    /// std::runtime_error with the residual if it cannot.
    virtual void setState(double t, const std::vector<double>& q, const std::vector<double>& u) = 0;
    /// Places the model on the motion the drivers prescribe at time t (coordinates without a
    /// driver keep the description's initial values; loops assembled) and returns q, u (and
    /// udot in InverseDynamicsSample form is not needed here).
    virtual Sample setDrivenState(double t) = 0;
    /// Where a point fixed on a body is, and how fast it moves, at the current state [m, m/s].
    virtual Vec3 calcPointLocation(int body, const Vec3& p_B) const = 0;
    virtual Vec3 calcPointVelocity(int body, const Vec3& p_B) const = 0;
    /// Muscle path length L [m] and lengthening speed L' [m/s] at the current state.
    virtual double calcMuscleLength(int muscle) const = 0;
    virtual double calcMuscleLengtheningSpeed(int muscle) const = 0;
    /// r = -dL/dq_k [m] at the current state (tree models).
    virtual double calcMomentArm(int muscle, int coordinate) const = 0;
    /// @}

    /// Forward dynamics from the description's initial angles and rates at the analysis start
    /// time, muscles driven by their activation functions, fatigue evolving, drivers ignored.
    /// `observer` is called every outputInterval with the formulation placed at the sample (so
    /// calcPointLocation() etc. answer for it); it returns false to stop.
    virtual void simulate(const SimulationOptions& options, const std::function<bool(const Sample&)>& observer) = 0;

    /// Inverse dynamics at time t of the driven motion with the muscles at the given activations
    /// (description order; empty = all zero) and residual capacity 1.
    virtual InverseDynamicsSample calcInverseDynamics(double t, const std::vector<double>& activations) = 0;

    /// Static-optimization inverse dynamics with fatigue (Eq. 15-20 and 21-26): frame by frame,
    /// muscle fatigue states advancing with each frame's target loads (fsim::ida::FatigueLoop).
    /// `observer` gets every frame (solved or not) as soon as it is done; it returns false to
    /// stop the run early: status Completed with the frames done so far, unless the frame it
    /// stopped on ended the run anyway (infeasible or failed): then that outcome, as without the
    /// observer.
    virtual IdaSummary runStaticOptimization(const IdaOptions& options,
                                             const std::function<bool(const IdaFrame&)>& observer) = 0;
};

std::unique_ptr<Formulation> makeSimbodyFormulation(const model::ModelDescription& desc);
std::unique_ptr<Formulation> makeNaturalFormulation(const model::ModelDescription& desc);

}  // namespace fsim::formulations
