#pragma once
/// @file ModelDescription.h
/// A formulation-free description of a musculoskeletal multibody model, as read from a model file
/// (model/README.md documents the YAML format field by field). Both formulations (the Simbody
/// plugin and the natural-coordinate code) build their own model from this one description, so it
/// holds plain data only: no Simbody, no Eigen.
///
/// ### Units and frames (everything below is SI and radians; the *file* uses degrees for angles)
/// - lengths m, masses kg, inertia kg m^2, forces N, torques N m, times s, frequencies Hz,
///   angles rad, angular rates rad/s, stress Pa.
/// - Ground frame G: inertial; gravity is given in it. Each body B has its own body frame; every
///   body-fixed quantity (centre of mass, inertia, named points, joint frames, path points, load
///   application points) is expressed in that body's frame. "ground" is the reserved name of G
///   and may be used wherever a body name is expected, except as a loaded or inertial body.
///
/// ### Joint frames and joint coordinates
/// A joint connects a parent and a child body. On each side it has a joint frame (origin
/// `location`, z axis `axis`, x axis `reference`, y = z cross x), given in that body's frame.
/// All joint coordinates zero <=> the child's joint frame coincides with the parent's. Then
/// R(parent joint frame -> child joint frame) is
/// - revolute:  Rz(q0)              rotation about the common z (`axis`)
/// - universal: Rx(q0) Ry(q1)        body-fixed x-y: q0 about the parent frame's x (`reference`
///                                   on the parent side), then q1 about the child frame's y;
///                                   the two rotation axes stay orthogonal
/// - spherical: Rx(q0) Ry(q1) Rz(q2) body-fixed x-y-z sequence (as Simbody's Gimbal); a
///                                   universal joint is a spherical joint with q2 = 0
/// (the universal convention is the natural-coordinate layer's and Simbody's UniversalJoint's)
/// - weld:      identity (no coordinates): the child is rigidly attached to its parent; the
///              model file writes it `weld` (to any body) or `fixed` (to ground, parent omitted)
/// - planar:    Rz(q0), then the child frame's origin at (q1, q2, 0) [m] in the parent joint frame
/// - custom:    OpenSim's CustomJoint (CustomTransform): rotations R = R(a1, f1) R(a2, f2)
///              R(a3, f3), a body-fixed sequence (each axis turns with the rotations before it),
///              then the child frame's origin at f4 a4 + f5 a5 + f6 a6 in the parent joint frame;
///              each f_k a function (core/CoordinateFunction.h) of one of the joint's coordinates
///              (or a constant); the axes a_k are unit vectors in the parent joint frame
/// and the two frame origins coincide for the other joint types.
///
/// ### Coordinates
/// Each coordinate is rotational (rad) or translational (m): a planar joint's q1, q2 and a custom
/// joint's coordinates declared `translational` are lengths. `Joint::initialAngles` etc. hold the
/// coordinate values in those units. A coordinate coupler (CoordinateCoupler) makes one coordinate
/// a function of another: q_dependent = f(q_independent), enforced as a constraint.

#include "core/CoordinateFunction.h"
#include "core/JointType.h"
#include "core/TimeFunction.h"
#include "core/Types.h"
#include "muscle/FatigueModel.h"
#include "muscle/HillMuscle.h"

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fsim::model {

using core::Mat33;
using core::Vec3;
/// drivers' angles, load scales and activations (core/TimeFunction.h).
using core::TimeFunction;
/// weld, revolute, universal, spherical (core/JointType.h); the file's `fixed` is a weld to ground.
using core::coordinateCount;
using core::JointType;
using core::toString;
/// A function of one coordinate (transform axes, couplers), SI in and out.
using core::CoordinateFunction;

/// Index used for the ground wherever a body index is stored.
constexpr int kGround = -1;

/// A named point fixed on a body [m, body frame].
struct NamedPoint {
    std::string name;
    Vec3 location{0, 0, 0};
};

struct Body {
    std::string name;
    double mass = 0.0;           ///< [kg], > 0
    Vec3 centerOfMass{0, 0, 0};  ///< [m], body frame
    /// Inertia tensor about the centre of mass in body axes [kg m^2]; symmetric positive-definite,
    /// principal moments satisfy the strict triangle inequality I1 + I2 > I3. Off-diagonal
    /// entries are the tensor's entries, I_xy = -integral(x y dm) (the OpenSim/Simbody convention
    /// for inertia_xy).
    Mat33 inertia{};
    std::vector<NamedPoint> points;
    int line = 0;  ///< 1-based line in the model file (0: not from a file)

    /// The named point, or nullptr.
    const NamedPoint* findPoint(const std::string& name) const;
};

/// A joint frame on one body (see the file comment).
struct JointFrame {
    Vec3 location{0, 0, 0};   ///< origin [m], body frame
    Vec3 axis{0, 0, 1};       ///< z axis, unit
    Vec3 reference{1, 0, 0};  ///< x axis, unit, orthogonal to axis
};

/// A joint coordinate's range of motion [rad] (model file `range_deg`), lo < hi. Not enforced by
/// the formulations (no limit forces): the loader checks that every driver of the coordinate
/// stays inside it (model/README.md says how each kind of time function is checked).
struct CoordinateRange {
    double lo = 0.0;  ///< [rad]
    double hi = 0.0;  ///< [rad]
    int line = 0;     ///< 1-based line of the range in the model file
};

enum class MotionType { Rotational, Translational };
/// "rotational" or "translational".
const char* toString(MotionType m);

/// One axis of a custom joint's transform: the angle (rotation) or displacement (translation)
/// along `axis` is function(q_coordinate), or function(0) for a constant axis.
struct TransformAxis {
    Vec3 axis{0, 0, 1};           ///< unit, in the parent joint frame
    int coordinate = -1;          ///< index into the joint's coordinates; -1: constant
    CoordinateFunction function;  ///< [rad] or [m] of the coordinate's value (SI)
    int line = 0;
};

/// A custom joint's motion of the child joint frame C in the parent joint frame P.
struct CustomTransform {
    std::vector<TransformAxis> rotations;     ///< 0..3, applied in order (body-fixed)
    std::vector<TransformAxis> translations;  ///< 0..3, along axes of P
};

struct Joint {
    std::string name;
    JointType type = JointType::Revolute;
    /// Written `type: fixed` in the file: a weld (JointType::Weld) whose parent is ground.
    bool fixed = false;
    std::string parent, child;  ///< body names ("ground" allowed as parent)
    int parentIndex = kGround;  ///< index into ModelDescription::bodies, or kGround
    int childIndex = kGround;
    JointFrame inParent, inChild;
    /// Initial coordinate values [rad or m], coordinateCount() entries.
    std::vector<double> initialAngles;
    std::vector<double> initialRates;  ///< [rad/s or m/s], coordinateCount() entries
    /// Per coordinate (coordinateCount() entries): its range [rad or m], or nullopt for none.
    std::vector<std::optional<CoordinateRange>> ranges;
    /// Per coordinate: rotational or translational (planar: rotational, translational x2).
    std::vector<MotionType> motion;
    /// Per coordinate: its name (the file's `coordinates` of a planar or custom joint; empty for
    /// the other types, whose coordinates are numbered).
    std::vector<std::string> coordinateNames;
    CustomTransform transform;  ///< custom joints only
    int line = 0;

    /// Number of coordinates: core::coordinateCount(type), or a custom joint's own count.
    int coordinateCount() const {
        return type == JointType::Custom ? static_cast<int>(motion.size()) : core::coordinateCount(type);
    }
    /// The type as the file writes it: "fixed" for a fixed joint, else toString(type).
    std::string typeName() const { return fixed ? "fixed" : toString(type); }
};

/// A rheonomic driver: joint coordinate `coordinate` of `joint` follows `angle(t)` [rad].
struct Driver {
    std::string name;
    std::string joint;
    int jointIndex = -1;
    int coordinate = 0;
    TimeFunction angle;  ///< [rad]
    /// Static optimization (Eq. 17): if true, |driver effort| <= eps, so muscles must produce
    /// the motion; if false the effort is free. Defaults to true exactly when a muscle spans
    /// the joint (spannedByMuscle); true on a joint no muscle spans is rejected.
    bool boundedEffort = false;
    double eps = 1e-3;             ///< [N m] (torque of the driven coordinate), >= 0
    bool spannedByMuscle = false;  ///< computed by the loader from the muscle paths
    int line = 0;
};

/// A coordinate actuator (OpenSim's CoordinateActuator; model file `actuators`): a generalised
/// force F_opt u on one joint coordinate, u its control (dimensionless) within
/// [minControl, maxControl] (either may be infinite). The static optimization makes u one more
/// unknown, entering the coordinate's equation of motion as the driver's effort does (scaled by
/// F_opt): a reserve or residual actuator. F_opt is in N m on a rotational coordinate, N on a
/// translational one.
struct CoordinateActuator {
    std::string name;
    int jointIndex = -1;      ///< index into ModelDescription::joints
    int coordinate = 0;       ///< of that joint
    double optimalForce = 1;  ///< F_opt [N m or N] > 0
    double minControl = -std::numeric_limits<double>::infinity();
    double maxControl = std::numeric_limits<double>::infinity();
    int line = 0;
};

/// q_dependent = function(q_independent) [SI], enforced as a constraint by the formulations that
/// offer it (the Simbody one). Both coordinates are tree-joint coordinates.
struct CoordinateCoupler {
    std::string name;
    int dependentJoint = -1, dependentCoordinate = 0;  ///< index into joints, coordinate of it
    int independentJoint = -1, independentCoordinate = 0;
    CoordinateFunction function;
    int line = 0;
};

enum class LoadFrame { Ground, Body };

/// A point force F(t) = scale(t) * force applied at `point` of `body`.
struct PointLoad {
    std::string name;
    std::string body;
    int bodyIndex = -1;
    Vec3 point{0, 0, 0};  ///< application point [m], body frame
    Vec3 force{0, 0, 0};  ///< [N], in ground axes or body axes according to `frame`
    LoadFrame frame = LoadFrame::Ground;
    TimeFunction scale = TimeFunction::constant(1.0);  ///< dimensionless
    int line = 0;
};

/// A measured external load (a ground reaction): a force F(t) applied at a moving point P(t) of
/// `body`, and a free torque T(t) on it, each given per axis as a function of time (a measured one
/// is the natural cubic spline through its samples). F and T are expressed in the axes of
/// `forceFrame` (ground or a body), P in the frame of `pointFrame` (ground or a body: the
/// coordinates of P in that body's frame). At each instant the force acts on the material point of
/// `body` that coincides with P (OpenSim's ExternalForce); the torque is a pure couple.
struct ExternalLoad {
    std::string name;
    std::string body;
    int bodyIndex = -1;        ///< index into ModelDescription::bodies (not ground)
    int forceFrame = kGround;  ///< axes of force and torque: kGround or a body index
    int pointFrame = kGround;  ///< frame of the point: kGround or a body index
    bool hasForce = false, hasTorque = false;
    std::array<TimeFunction, 3> force;   ///< [N]
    std::array<TimeFunction, 3> point;   ///< [m]; unused without a force
    std::array<TimeFunction, 3> torque;  ///< [N m]
    std::string source;                  ///< the file it came from
    int line = 0;                        ///< 1-based line in `source`
};

struct PathPoint {
    std::string body;  ///< body name or "ground"
    int bodyIndex = kGround;
    Vec3 location{0, 0, 0};  ///< [m], body frame
    std::string pointName;   ///< the named point it came from, if any
    /// A conditional point (OpenSim's ConditionalPathPoint; file `active_when`): part of the path
    /// only while coordinate `conditionCoordinate` of tree joint `conditionJoint` (a rotational
    /// coordinate; of a planar or custom joint in the Simbody formulation only) lies in [activeLo, activeHi] [rad]. -1: always part of the path.
    int conditionJoint = -1;
    int conditionCoordinate = 0;
    double activeLo = 0.0, activeHi = 0.0;
    bool isConditional() const { return conditionJoint >= 0; }
    /// A moving point (OpenSim's MovingPathPoint; file `moving`): its location's components are
    /// functions of coordinate `movingCoordinate` of tree joint `movingJoint` (a rotational
    /// coordinate; of a planar or custom joint in the Simbody formulation only): locationFunctions[k] evaluated at the angle [rad] gives component k [m]
    /// (a constant, or a natural cubic spline of the angle: core::TimeFunction with the angle in
    /// place of the time). -1: fixed at `location`.
    int movingJoint = -1;
    int movingCoordinate = 0;
    std::array<TimeFunction, 3> locationFunctions;
    bool isMoving() const { return movingJoint >= 0; }
};

/// A wrapping surface fixed on a body (model file `wrap_objects`). Its own frame W has its origin
/// at the surface's centre (the cylinder's axis along W's z); a point of W is at
/// p_B = rotation p_W + translation in the body frame. OpenSim's conventions: a cylinder of
/// `radius` centred on W's origin, `length` along z; a sphere of `radius`; an ellipsoid with
/// semi-axes `dimensions` along W's x, y, z.
enum class WrapType { Cylinder, Sphere, Ellipsoid };
const char* toString(WrapType t);

struct WrapObject {
    std::string name;
    WrapType type = WrapType::Cylinder;
    std::string body;  ///< body name or "ground"
    int bodyIndex = kGround;
    Vec3 translation{0, 0, 0};  ///< [m], body frame
    /// R_BW, from the file's body-fixed X-Y-Z angles `orientation_deg` (R = Rx Ry Rz).
    Mat33 rotation{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    Vec3 orientation{0, 0, 0};  ///< [rad] the X-Y-Z angles as read
    double radius = 0.0;        ///< [m] > 0 (cylinder, sphere)
    double length = 0.0;        ///< [m] > 0 (cylinder)
    Vec3 dimensions{0, 0, 0};   ///< [m] semi-axes, each > 0 (ellipsoid)
    /// The side the path must pass on: axis 0, 1, 2 (x, y, z of W) with sign +1 or -1, or
    /// axis -1 (sign 0) for any side (`quadrant: all`). A cylinder's quadrant is never along z.
    int quadrantAxis = -1;
    int quadrantSign = 0;
    int line = 0;
};

/// One wrap of a muscle's path (OpenSim's PathWrap): the surface it may wrap over and the range of
/// path points (1-based indices into the muscle's full point list, -1: the first / the last point)
/// whose segments it may wrap. wrap/WrapPath.h gives the rule that picks the segment.
struct MuscleWrap {
    std::string object;  ///< name of a WrapObject
    int objectIndex = -1;
    int rangeBegin = -1, rangeEnd = -1;
    int line = 0;
};

struct Muscle {
    /// Name, F0, l_opt, l_s, v_max, specific tension and the Hill curve set (HillMuscle.h).
    MuscleParameters parameters;
    std::vector<PathPoint> path;    ///< origin, via points, insertion (>= 2)
    std::vector<MuscleWrap> wraps;  ///< applied in this order, each to a segment no earlier one took
    FatigueParameters fatigue;      ///< rates [1/s]
    std::string fatiguePreset;      ///< preset the rates came from ("" if given explicitly)
    FatigueState initialState;      ///< (M_A, M_R, M_F) at the start time
    /// Activation for forward dynamics (`simulate`), dimensionless in [0, 1].
    TimeFunction activation = TimeFunction::constant(0.0);
    /// Bounds of the activation under OpenSim's static-optimization conventions (`min_control`,
    /// `max_control`; an .osim muscle's own), 0 <= minControl <= maxControl <= 1.
    double minControl = 0.0, maxControl = 1.0;
    int line = 0;
    /// 1-based line of `tendon_slack_length` in the model file (the muscle's line when the field
    /// is absent; 0: not from a file), for the geometry check of the formulations.
    int tendonSlackLine = 0;
};

enum class Formulation { Natural, Simbody, Both };
enum class Cost { Sigma3, A2, A3, ForceP };
const char* toString(Formulation f);
const char* toString(Cost c);

/// Options for the static optimizer (Ipopt).
struct SolverOptions {
    double tolerance = 1e-8;   ///< Ipopt `tol`
    int maxIterations = 3000;  ///< Ipopt `max_iter`
    int printLevel = 0;        ///< Ipopt `print_level`, 0..12
    std::string linearSolver = "mumps";
    /// Further Ipopt options passed through verbatim (name, value as written).
    std::vector<std::pair<std::string, std::string>> extra;
};

/// A weighted penalty on one joint's reaction force (the paper's conclusion: simulate a joint
/// pathology by penalising its load). The static optimizer's cost gains weight * |F|^2, F the
/// force the parent exerts on the child through the joint constraint [N], ground axes (the joint
/// reaction of formulations/Formulation.h; the moment is not penalised).
struct ReactionPenalty {
    std::string joint;    ///< joint name
    int jointIndex = -1;  ///< index into ModelDescription::joints
    /// [cost unit / N^2] >= 0: 1/N^2 for the dimensionless costs a2, a3, force_p; Pa^3/N^2 for sigma3.
    double weight = 0.0;
    int line = 0;
};

struct Analysis {
    double startTime = 0.0;    ///< [s]
    double endTime = 1.0;      ///< [s], > startTime
    double frameRate = 100.0;  ///< [Hz], > 0: IDA frames and output samples per second
    Formulation formulation = Formulation::Natural;
    /// Static-optimization cost: sum sigma^3 (paper Eq. 20), sum a^2, sum a^3, or sum F^p.
    Cost cost = Cost::Sigma3;
    double costPower = 2.0;  ///< p of force_p, >= 1
    SolverOptions solver;
    /// `reaction_penalty`: at most one entry per joint, in file order.
    std::vector<ReactionPenalty> reactionPenalties;
};

/// How the joints connect the bodies.
struct JointGraph {
    /// Joints of a spanning tree rooted at ground, in the order a breadth-first search from
    /// ground meets them (a parent body always before its children).
    std::vector<int> treeJoints;
    /// Joints that close kinematic loops (each adds one independent loop).
    std::vector<int> closureJoints;
    /// For each body: the tree joint that connects it towards ground, and the body on the
    /// ground side of that joint (kGround for a body attached directly to ground).
    std::vector<int> inboardJoint;
    std::vector<int> inboardBody;

    bool isTree() const { return closureJoints.empty(); }
    /// True for a tree joint whose file `parent` is the outboard body (the search reached its
    /// `child` first): a tree builder must then mount it the other way round (mobilizer from
    /// child to parent, with the inverse joint transform). False for closure joints.
    bool reversedInTree(int jointIndex, const std::vector<Joint>& joints) const;
    /// E.g. "tree of 3 joints rooted at ground" or "tree of 3 joints rooted at ground plus 1
    /// closure joint (rocker_ground)".
    std::string describe(const std::vector<Joint>& joints) const;
};

struct ModelDescription {
    std::string name;
    std::string description;
    std::string sourceName;            ///< file the model was read from
    Vec3 gravity{0.0, -9.80665, 0.0};  ///< [m/s^2], ground axes
    std::vector<Body> bodies;
    std::vector<Joint> joints;
    std::vector<CoordinateCoupler> couplers;
    std::vector<Driver> drivers;
    std::vector<PointLoad> loads;
    std::vector<WrapObject> wrapObjects;
    /// Measured loads (motion/ExternalLoadFunctions.h makes them from an ExternalLoads file).
    std::vector<ExternalLoad> externalLoads;
    std::vector<Muscle> muscles;
    /// Coordinate actuators (reserves, residuals), at most one per name; after the muscles in
    /// every IDA result.
    std::vector<CoordinateActuator> actuators;
    Analysis analysis;
    JointGraph graph;  ///< computed by the loader

    /// Index of the body (kGround for "ground"); -2 if there is none of that name.
    int findBody(const std::string& name) const;
    int findJoint(const std::string& name) const;
    int findMuscle(const std::string& name) const;
    int findWrapObject(const std::string& name) const;
    /// Total number of joint coordinates.
    int coordinateCount() const;
    /// Tree joints on the path between two bodies (either may be kGround), indices into joints:
    /// first those from bodyA up to the common ancestor, then those from bodyB up to it.
    std::vector<int> treePathJoints(int bodyA, int bodyB) const;
};

}  // namespace fsim::model
