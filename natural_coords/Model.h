#pragma once
/// @file Model.h
/// The constant description of a multibody system in natural coordinates (paper Sec. 2.1,
/// de Jalon & Bayo 1994), built programmatically. Header free of Eigen on purpose: model builders
/// (YAML readers, examples) include only this file.
///
/// ## Coordinates (12 per body; the documented equivalent of "2 points + 2 unit vectors")
/// Body b has q_b = [r; e1; e2; e3] (12 numbers, ground axes): r the position of the body-frame
/// origin [m], e1, e2, e3 the body frame's x, y, z axes [1]. A point with body-frame coordinates
/// p = (p1, p2, p3) is at r_P = r + p1 e1 + p2 e2 + p3 e3 = C_p q_b (Eq. 2) with the constant
/// 3x12 C_p = [I, p1 I, p2 I, p3 I]; a body-fixed direction d is d1 e1 + d2 e2 + d3 e3. The
/// coordinates are one basic point plus three unit vectors, a valid natural-coordinate set
/// (de Jalon & Bayo Ch. 2); it makes C, the mass matrix and the reading of frames trivial.
/// q of the system stacks the bodies in the order they were added: body b owns q[12b .. 12b+11].
/// Ground is body index `kGround` (-1) and has no coordinates.
///
/// ## Mass matrix (constant; Eq. 3)
/// M_b = integral C^T C dm = Mbar (x) I3 with the 4x4 Mbar = [[m, m c^T], [m c, J_O]], c the
/// centre of mass in the body frame and J_O = integral n n^T dm the second moments about the body
/// origin in body axes: J_O = 1/2 tr(I_G) E - I_G + m c c^T, I_G the inertia tensor about the
/// centre of mass in body axes. Kinetic energy 1/2 q'^T M q' then equals
/// 1/2 w^T I w + 1/2 m v_G^2 for any motion (tested). I_G must be positive definite and satisfy
/// the strict triangle inequalities (J_G positive definite); a body with a zero principal second
/// moment (a thin rod) is refused: give it a tiny thickness.
///
/// ## Constraints (Eq. 1), all linear or quadratic in q
/// - rigid body, 6 per body: e_i . e_j = delta_ij.
/// - joints between a parent P (body or ground) and a child C, each carrying a joint frame J_P,
///   J_C fixed in its body: origin o (the joint centre) and orthonormal axes (x, y, z) built from
///   the given `axis` (z) and `reference` (x, Gram-Schmidt against z; y = z cross x):
///   * spherical: o_P = o_C (3 equations);
///   * revolute about z: o_P = o_C, z_C . x_P = 0, z_C . y_P = 0 (5);
///     angle theta: rotation of J_C from J_P about z, right-handed:
///     x_C = cos(theta) x_P + sin(theta) y_P; theta = atan2(x_C . y_P, x_C . x_P);
///   * universal: o_P = o_C, x_P . y_C = 0 (4); relative rotation R = Rx(theta1) Ry(theta2):
///     theta1 about x_P (fixed in the parent), then theta2 about y_C (fixed in the child);
///   * weld (also "fixed to ground" when the parent is ground): o_P = o_C, x_C . y_P = 0,
///     y_C . z_P = 0, z_C . x_P = 0 (6); the joint frames coincide.
///   At zero angles the joint frames coincide.
/// - drivers (rheonomic): joint angle = theta(t). With u a unit vector on one body and c, s two
///   on the other such that u . c = cos(angle), u . s = sin(angle):
///   Phi = (u . s) cos(theta(t)) - (u . c) sin(theta(t)) = sin(angle - theta(t)), dimensionless,
///   so its multiplier lambda is in N*m and the driver torque applied by the driver to the
///   child about the driven axis is tau = -lambda (right-hand rule about that axis).
///   revolute: u = x_C, c = x_P, s = y_P; universal theta1: u = y_C, c = y_P, s = z_P;
///   universal theta2: u = x_P, c = x_C, s = z_C.
/// Spherical and weld joints have no drivable angles.
///
/// ## Applied forces (Eq. 5, 6, 9)
/// gravity (ground axes, default (0, -9.81, 0) m/s^2), point forces (components as functions of
/// time, in ground axes or in the body's axes), muscles along via-point paths (fsim::HillMuscle).

#include "core/JointType.h"
#include "core/TimeFunction.h"
#include "core/Types.h"
#include "muscle/HillMuscle.h"

#include <array>
#include <string>
#include <vector>

namespace fsim::nc {

using core::Mat33;
using core::Vec3;
/// Drivers' angles, point-force components and activations as functions of time.
using core::TimeFunction;
/// Weld, revolute, universal, spherical (core/JointType.h).
using core::JointType;
using core::toString;

constexpr int kGround = -1;
constexpr int kCoordsPerBody = 12;

/// Inertia tensor about the centre of mass in body axes [kg m^2]. Products are the tensor's
/// off-diagonal entries, Ixy = -integral x y dm (the convention of Simbody's and OpenSim's
/// Inertia(xx, yy, zz, xy, xz, yz)).
struct Inertia {
    double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
};

struct Body {
    std::string name;
    double mass = 0;    ///< [kg] > 0
    Vec3 com{0, 0, 0};  ///< centre of mass in the body frame [m]
    Inertia inertia;    ///< about the centre of mass, body axes
    /// Default placement used when no joint places the body (initialGuess): origin [m] and
    /// rotation R (columns e1 e2 e3 in ground axes, row-major).
    Vec3 position{0, 0, 0};
    Mat33 rotation{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    /// Mbar (4x4, row-major) of the file comment, computed by addBody [kg, kg m, kg m^2].
    std::array<double, 16> mbar{};
};

/// A frame fixed in a body: its origin `location` [m] and axes, in that body's frame. `axis` is the frame's z,
/// `reference` its x (made orthogonal to z); neither needs to be unit length.
struct JointFrame {
    Vec3 location{0, 0, 0};
    Vec3 axis{0, 0, 1};
    Vec3 reference{1, 0, 0};
};

struct Joint {
    std::string name;
    JointType type = JointType::Revolute;
    int parent = kGround;  ///< body index or kGround
    int child = 0;         ///< body index (not ground)
    JointFrame inParent;   ///< J_P in the parent frame (ground frame if parent is ground)
    JointFrame inChild;    ///< J_C in the child frame
    /// Initial joint angles [rad] used by initialGuess (revolute: [0]; universal: [0], [1]).
    std::array<double, 2> initialAngle{0, 0};
    /// Orthonormal joint axes in the body frames (columns x y z, row-major), set by addJoint.
    Mat33 axesInParent{}, axesInChild{};
    int firstRow = 0, numRows = 0;  ///< its constraint rows (without drivers)
};

/// A rheonomic driver: the angle `coordinate` (0 or 1) of a revolute/universal joint follows f(t).
struct Driver {
    std::string name;
    int joint = 0;
    int coordinate = 0;
    TimeFunction angle;  ///< [rad]
    int row = 0;
};

/// A force applied at a body point; components [N] as functions of time, in ground axes or in
/// the body's axes (a follower force).
struct PointForce {
    std::string name;
    int body = 0;
    Vec3 point{0, 0, 0};  ///< in the body frame [m]
    std::array<TimeFunction, 3> components;
    bool inBodyAxes = false;
};

/// A measured load: a force F(t) at a point P(t) and a couple T(t) on `body`. F and T are in the
/// axes of `forceFrame` (kGround or a body), P in the frame of `pointFrame`. The force acts on the
/// material point of `body` at P: generalized force C_p^T F with p the body-frame coordinates of
/// P at that instant; the couple's is (T x e_i) / 2 on each unit vector e_i (virtual work
/// T . w with e_i' = w x e_i, since sum_i e_i x (T x e_i) = 2 T for an orthonormal frame).
struct ExternalForce {
    std::string name;
    int body = 0;
    int forceFrame = kGround, pointFrame = kGround;
    bool hasForce = false, hasTorque = false;
    std::array<TimeFunction, 3> force, point, torque;  ///< [N], [m], [N m]
};

/// A path point: a body (or ground) and the point's coordinates in that body's frame [m]. A
/// conditional point (Model::setPathPointCondition) is part of the path only while angle
/// `conditionCoordinate` of joint `conditionJoint` (jointAngle, Constraints.h) lies in
/// [activeLo, activeHi] [rad].
struct PathPoint {
    int body = kGround;
    Vec3 point{0, 0, 0};
    int conditionJoint = -1;  ///< -1: always part of the path
    int conditionCoordinate = 0;
    double activeLo = 0, activeHi = 0;
    /// A moving point (Model::setPathPointMoving): `point` component k = location[k](angle
    /// `movingCoordinate` of joint `movingJoint`), the angle in place of a TimeFunction's time.
    int movingJoint = -1;  ///< -1: fixed at `point`
    int movingCoordinate = 0;
    std::array<TimeFunction, 3> location;
    std::array<int, 2> movingJointBodies{kGround, kGround};  ///< that joint's parent and child
};

/// A wrapping surface of a muscle path (wrap/WrapSurface.h, wrap/WrapPath.h): a cylinder, sphere
/// or ellipsoid whose frame W sits on a body (or ground) at p_B = rotation p_W + translation; the
/// quadrant as wrap::Quadrant (axis 0, 1, 2 with sign +-1, or -1 for none); `rangeBegin`,
/// `rangeEnd` the 1-based path points whose segments it may wrap (-1: first / last).
struct PathWrap {
    enum class Shape { Cylinder, Sphere, Ellipsoid };
    Shape shape = Shape::Cylinder;
    int body = kGround;
    Vec3 translation{0, 0, 0};                          ///< [m], body frame
    Mat33 rotation{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  ///< R_BW
    double radius = 0, length = 0;                      ///< [m] cylinder, sphere
    Vec3 dimensions{0, 0, 0};                           ///< [m] ellipsoid semi-axes
    int quadrantAxis = -1, quadrantSign = 0;
    int rangeBegin = -1, rangeEnd = -1;
};

struct Muscle {
    HillMuscle physics;
    std::vector<PathPoint> path;  ///< origin, via points..., insertion (>= 2 points)
    TimeFunction activation;      ///< used by forward dynamics; [0, 1]
    std::vector<PathWrap> wraps;  ///< wrapping surfaces, applied in this order
    const std::string& name() const { return physics.getName(); }
    /// True when the path has wraps, conditional or moving points (the polyline of PathWrapping.h).
    bool hasGeneralPath() const;
    /// The bodies the path's forces act on (its points' and its wraps'), ascending, ground left out.
    std::vector<int> bodies() const;
};

/// One primitive scalar constraint (internal representation; see Constraints.h for the maths).
struct ConstraintRow {
    enum class Kind { PointComponent, Dot, Driver };
    Kind kind = Kind::Dot;
    int bodyA = kGround, bodyB = kGround;
    int component = 0;  ///< PointComponent: 0, 1, 2 (x, y, z)
    Vec3 a{0, 0, 0};    ///< PointComponent: point on A; Dot: direction on A; Driver: u on A
    Vec3 b{0, 0, 0};    ///< PointComponent: point on B; Dot: direction on B; Driver: c on B
    Vec3 s{0, 0, 0};    ///< Driver: s on B
    double value = 0;   ///< Dot: target value of a . b
    int driver = -1;    ///< Driver: index into drivers()
    std::string label;  ///< e.g. "elbow: o.y" (reports, error messages)
};

class Model {
public:
    Model() = default;

    /// Gravity in ground axes [m/s^2].
    void setGravity(const Vec3& g) { gravity_ = g; }
    const Vec3& gravity() const { return gravity_; }

    /// Adds a body and its 6 rigid-body constraints; returns its index. Throws
    /// std::invalid_argument (naming the body) for a non-positive mass, a duplicate name or an
    /// inertia whose second moments about the centre of mass are not positive definite.
    int addBody(const std::string& name, double mass, const Vec3& com, const Inertia& inertiaAboutCom,
                const Vec3& defaultPosition = {0, 0, 0},
                const Mat33& defaultRotation = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    /// Adds a joint between parent (a body name or "ground") and child; returns its index.
    int addJoint(const std::string& name, JointType type, const std::string& parent, const std::string& child,
                 const JointFrame& inParent, const JointFrame& inChild, std::array<double, 2> initialAngle = {0, 0});
    /// Drives angle `coordinate` of the named revolute (0) or universal (0, 1) joint; returns its index.
    int addDriver(const std::string& jointName, int coordinate, const TimeFunction& angle,
                  const std::string& name = "");
    /// A force at `point` (body frame) of the named body; components in ground or body axes.
    int addPointForce(const std::string& name, const std::string& body, const Vec3& point,
                      const std::array<TimeFunction, 3>& components, bool inBodyAxes = false);
    /// A measured load (ExternalForce); frames by body name or "ground". Returns its index.
    int addExternalForce(ExternalForce f, const std::string& body, const std::string& forceFrame,
                         const std::string& pointFrame);
    /// A muscle along path points given as (body name or "ground", point in that body's frame).
    int addMuscle(const MuscleParameters& params, const std::vector<std::pair<std::string, Vec3>>& path,
                  const TimeFunction& activation = TimeFunction::constant(0.0));

    /// Makes via point `point` of muscle `muscle` conditional on angle `coordinate` of the named
    /// revolute or universal joint lying in [lo, hi] [rad]. Throws std::invalid_argument for the
    /// origin or insertion, another joint type, or lo >= hi.
    void setPathPointCondition(int muscle, int point, const std::string& joint, int coordinate, double lo, double hi);
    /// Makes point `point` of muscle `muscle` move on its body: its coordinates are location[k] of
    /// angle `coordinate` of the named revolute or universal joint [rad -> m]. Its velocity has the
    /// term E dlocation/dangle angle', and a tension's force F at it also acts through the angle:
    /// (F . E dlocation/dangle) dangle/dq on the joint's two bodies (Forces.h). Throws
    /// std::invalid_argument for another joint type or a missing coordinate.
    void setPathPointMoving(int muscle, int point, const std::string& joint, int coordinate,
                            const std::array<TimeFunction, 3>& location);
    /// Adds a wrapping surface to muscle `muscle` on the named body (or "ground"); the wrapped
    /// path is wrap/WrapPath.h's (Forces.h). Throws std::invalid_argument naming the muscle for a
    /// non-positive dimension or a cylinder's quadrant along its axis.
    void addMuscleWrap(int muscle, const std::string& body, PathWrap wrap);

    int numBodies() const { return static_cast<int>(bodies_.size()); }
    int numCoordinates() const { return kCoordsPerBody * numBodies(); }
    int numConstraints() const { return static_cast<int>(rows_.size()); }
    int numMuscles() const { return static_cast<int>(muscles_.size()); }
    /// Degrees of freedom if no constraint is redundant: n - m (may be negative when redundant).
    int nominalDegreesOfFreedom() const { return numCoordinates() - numConstraints(); }

    const std::vector<Body>& bodies() const { return bodies_; }
    const std::vector<Joint>& joints() const { return joints_; }
    const std::vector<Driver>& drivers() const { return drivers_; }
    const std::vector<PointForce>& pointForces() const { return forces_; }
    const std::vector<ExternalForce>& externalForces() const { return externalForces_; }
    const std::vector<Muscle>& muscles() const { return muscles_; }
    const std::vector<ConstraintRow>& rows() const { return rows_; }

    /// Body index by name, kGround for "ground"; throws std::invalid_argument if unknown.
    int bodyIndex(const std::string& name) const;
    int jointIndex(const std::string& name) const;

    /// A configuration guess [12 * numBodies()]: walks the joints (tree first), placing each
    /// child from its parent with the joint's initial angles; bodies no joint reaches keep their
    /// default placement. Loop-closing joints are then only approximately satisfied: assemble
    /// with Kinematics' assemblePositions.
    std::vector<double> initialGuess() const;

private:
    void addRow(ConstraintRow r);
    Vec3 gravity_{0, -9.81, 0};
    std::vector<Body> bodies_;
    std::vector<Joint> joints_;
    std::vector<Driver> drivers_;
    std::vector<PointForce> forces_;
    std::vector<ExternalForce> externalForces_;
    std::vector<Muscle> muscles_;
    std::vector<ConstraintRow> rows_;
};

}  // namespace fsim::nc
