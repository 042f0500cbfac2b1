#pragma once
/// @file SimbodyBuilder.h
/// A model description (model/ModelDescription.h) -> a Simbody MultibodySystem with the
/// plugin's fatiguing muscles.
///
/// - Bodies: Body::Rigid with the description's mass, centre of mass and inertia (the
///   description's inertia is about the COM in body axes; Simbody wants it about the body origin:
///   shifted with the parallel-axis theorem).
/// - Tree joints (JointGraph::treeJoints) -> mobilizers with F = the parent's joint frame and
///   M = the child's joint frame: revolute -> Pin (about z), universal -> Universal (Rx(q0) Ry(q1)),
///   spherical -> Gimbal (body-fixed Rx Ry Rz), weld (the file's fixed and weld) -> Weld, planar ->
///   Planar and custom -> FunctionBased (FunctionMobilizers.h). A joint written with its
///   outboard body as parent (JointGraph::reversedInTree) is mounted from the child's side with
///   MobilizedBody::Reverse, so its q and u keep the description's meaning. For all these
///   mobilizers u = dq/dt, so the description's coordinates are the mobilizer q's one to one.
/// - Closure joints -> one scalar constraint per equation, so that the ones that are redundant
///   at the assembled initial configuration can be disabled (a planar loop's out-of-plane
///   equations): the origins coincide (three PointInPlane, normals = the parent joint frame's
///   axes) and the rotation is that of the joint type (ConstantAngle pi/2 between axes:
///   revolute z_C _|_ x_P, y_P; universal y_C _|_ x_P; weld y_C _|_ x_P, z_C _|_ y_P,
///   x_C _|_ z_P; spherical none). Planar and custom joints must be tree joints.
/// - Coordinate couplers -> Constraint::CoordinateCoupler (FunctionMobilizers.h), kept with the
///   closure equations (ClosureEquation::coupler), so assembly, projection and the IDA's null
///   space treat them alike.
/// - Drivers (only with Options::drivers) -> Constraint::PrescribedMotion on the coordinate's q,
///   its core::TimeFunction wrapped as a SimTK::Function (derivatives to order 2). A driver on a
///   closure joint's coordinate is not supported (throws).
/// - Gravity, point loads (ground or body axes, times scale(t)) and external loads in one
///   AppliedForceSubsystem (AppliedForces.h), muscles (fsim::FatigueMuscleSubsystem, parameters, fatigue rates, initial
///   states; activation from the description's time function with Options::activationFunctions,
///   else a discrete variable set by the caller).

#include "core/TimeFunction.h"
#include "formulations/simbody/AppliedForces.h"
#include "model/ModelDescription.h"
#include "plugin/FatigueMuscleSubsystem.h"

#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

namespace fsim::formulations::simbody {

/// A core::TimeFunction as a SimTK::Function of one argument (time).
class TimeFunctionAdapter : public SimTK::Function {
public:
    explicit TimeFunctionAdapter(core::TimeFunction f) : f_(std::move(f)) {}
    SimTK::Real calcValue(const SimTK::Vector& x) const override { return f_.evaluate(x[0], 0); }
    SimTK::Real calcDerivative(const SimTK::Array_<int>& components, const SimTK::Vector& x) const override;
    int getArgumentSize() const override { return 1; }
    int getMaxDerivativeOrder() const override { return 2; }
    SimTK::Function* clone() const override { return new TimeFunctionAdapter(f_); }

private:
    core::TimeFunction f_;
};

/// Where a description coordinate lives in Simbody.
struct CoordinateMap {
    int joint = -1;
    int coordinate = 0;
    bool closure = false;             ///< coordinate of a closure joint: no mobility (computed from poses)
    SimTK::MobilizedBodyIndex mobod;  ///< tree joints: the mobilizer
    int qIndex = -1, uIndex = -1;     ///< system q and u index (tree joints)
};

/// One scalar equation of a closure joint, or a coordinate coupler's constraint.
struct ClosureEquation {
    int joint = -1;    ///< the closure joint, or -1 for a coupler
    int coupler = -1;  ///< index into ModelDescription::couplers, or -1 for a closure joint
    SimTK::ConstraintIndex constraint;
    bool enabled = true;
};

/// A built system. Not copyable (the subsystem handles refer to `system`).
struct SimbodyModel {
    struct Options {
        bool drivers = false;              ///< drivers as PrescribedMotion constraints
        bool activationFunctions = false;  ///< muscles follow the description's a(t)
        /// Fold bodies welded to Ground (directly or through other such welds) into Ground: no
        /// mobilized body, their children mounted on Ground, their path points and wrap surfaces
        /// re-expressed in Ground, their (constant) weight's potential energy kept as a constant,
        /// loads on them left out (Ground does not move). A welded body still gets its mobilizer
        /// when a closure joint, a moving path point or an external load refers to it.
        bool foldGroundWelds = false;
    };

    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    AppliedForceSubsystem forces{system};  ///< gravity and loads (AppliedForces.h)
    fsim::FatigueMuscleSubsystem muscles{system};

    const model::ModelDescription* desc = nullptr;
    Options options;
    std::vector<SimTK::MobilizedBodyIndex> bodies;      ///< per description body (Ground if folded)
    std::vector<bool> folded;                           ///< per description body: folded into Ground
    std::vector<SimTK::Transform> X_GB;                 ///< per description body: its pose if folded
    std::vector<SimTK::MobilizedBodyIndex> jointMobod;  ///< per joint: its mobilizer (tree), else invalid
    std::vector<bool> reversed;                         ///< per joint
    std::vector<CoordinateMap> coordinates;             ///< coordinateLayout() order
    std::vector<ClosureEquation> closure;               ///< all closure equations and couplers
    std::vector<SimTK::ConstraintIndex> drivers;        ///< per driver (Options::drivers)
    std::vector<int> driverCoordinate;                  ///< per driver: index in the layout
    SimTK::State state;                                 ///< default state, assembled at the initial angles

    SimbodyModel() = default;
    SimbodyModel(const SimbodyModel&) = delete;
    SimbodyModel& operator=(const SimbodyModel&) = delete;

    /// The mobilized body of a description body index (kGround -> Ground; a folded body ->
    /// Ground: give it stations through station()).
    const SimTK::MobilizedBody& body(int index) const {
        return index == model::kGround ? matter.getGround() : matter.getMobilizedBody(bodies.at(index));
    }
    /// A station p_B of description body `index` in the frame of body(index): p_B itself, or
    /// X_GB p_B for a folded body.
    SimTK::Vec3 station(int index, const SimTK::Vec3& p_B) const {
        return index != model::kGround && folded.at(index) ? X_GB[index] * p_B : p_B;
    }
    /// Ground rotation of a joint frame on body `bodyIndex`.
    SimTK::Rotation jointFrameRotationInGround(const SimTK::State& s, int bodyIndex, const model::JointFrame& f) const;
    /// Largest closure-constraint position error (enabled equations) at s (Position stage).
    double closureError(const SimTK::State& s) const;
};

/// Builds the system, realizes topology and model, sets the initial angles and rates, and
/// assembles closed loops (throws std::runtime_error with the residual if that fails). The
/// closure equations found redundant at the assembled configuration are disabled.
std::unique_ptr<SimbodyModel> buildSimbodyModel(const model::ModelDescription& desc,
                                                const SimbodyModel::Options& options);

/// Joint frame (origin, axes) as a Simbody Transform in its body's frame.
SimTK::Transform toTransform(const model::JointFrame& f);

inline SimTK::Vec3 toVec3(const model::Vec3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }
inline model::Vec3 fromVec3(const SimTK::Vec3& v) { return model::Vec3{v[0], v[1], v[2]}; }

/// Orthonormal basis (Gram-Schmidt with re-orthogonalisation) of the span of `vectors` (each of
/// size n); `independent` receives the indices of the vectors kept (a vector is dependent when
/// its remainder is below tol times its norm, or below tol absolutely).
std::vector<std::vector<double>> orthonormalBasis(const std::vector<std::vector<double>>& vectors, double tol,
                                                  std::vector<int>* independent);

/// orthonormalBasis on row-major buffers, without allocation: the same arithmetic in the same
/// order (Gram-Schmidt, two passes; a vector is dependent when its remainder is below tol times
/// max(1, its norm)). `in` holds `count` vectors of size n; the basis goes to `out` (room for
/// `count` vectors); `v` is scratch of size n. Returns the basis size.
int orthonormalBasisInto(const double* in, int count, int n, double tol, double* out, double* v);

}  // namespace fsim::formulations::simbody
