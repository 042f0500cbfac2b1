#pragma once
/// @file OsimModel.h
/// An OpenSim model as read from a .osim file, faithfully and formulation-free: what the file
/// says, in OpenSim's own terms and units (SI: m, kg, kg m^2, N, s, rad), with every element
/// knowing the XML line it came from. The 3.x and 4.x layouts of the same model give the same
/// OsimModel (`sameModel`): frames are resolved to bodies, so joints carry their two offsets and
/// path points and wrap objects their location in a body.
///
/// Conventions (OpenSim's):
/// - Orientations are body-fixed X-Y-Z rotation angles (rad): R = Rx(a) Ry(b) Rz(c).
/// - A frame offset (translation t, orientation R) maps a point from the offset frame to its body:
///   p_B = R p_F + t.
/// - A joint connects frame P (fixed in the parent body, offset `parentOffset`) to frame C (fixed
///   in the child, offset `childOffset`). A CustomJoint's SpatialTransform moves C relative to P
///   by its three rotations (rotation1..3, in order) and then its three translations
///   (translation1..3): rotations first, then translations. Each axis's angle or displacement is
///   its function of its coordinate. Reading keeps the axes and functions as written; the
///   kinematics built from them belong to the formulations.
/// - Inertia is about the body's mass centre, in the body frame: (Ixx, Iyy, Izz, Ixy, Ixz, Iyz).

#include "opensim/OsimFunction.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fsim::opensim {

using Vec3 = std::array<double, 3>;

/// A rigid offset: p_B = R(orientation) p_F + translation.
struct Offset {
    Vec3 translation{0, 0, 0};  ///< m
    Vec3 orientation{0, 0, 0};  ///< body-fixed X-Y-Z angles, rad
};

struct Body {
    std::string name;
    int line = 0;
    double mass = 0;                                  ///< kg
    Vec3 massCenter{0, 0, 0};                         ///< m, in the body frame
    std::array<double, 6> inertia{0, 0, 0, 0, 0, 0};  ///< kg m^2 about the mass centre
};

enum class MotionType { Rotational, Translational, Coupled };
const char* toString(MotionType t);

struct Coordinate {
    std::string name;
    int line = 0;
    std::string joint;  ///< the joint that owns it
    MotionType motionType = MotionType::Rotational;
    double defaultValue = 0;               ///< rad or m
    double defaultSpeed = 0;               ///< rad/s or m/s
    std::array<double, 2> range{-10, 10};  ///< rad or m (OpenSim's default when absent)
    bool clamped = false;                  ///< kept inside `range` by the simulation
    bool locked = false;                   ///< held at its value
    bool prescribed = false;               ///< moved by `prescribedFunction` of time
    FunctionPtr prescribedFunction;        ///< null unless given
};

/// One of a CustomJoint's six axes: rotation1..3, translation1..3.
struct TransformAxis {
    std::string name;                      ///< "rotation1", ..., "translation3"
    std::vector<std::string> coordinates;  ///< the coordinate it depends on (empty: constant)
    Vec3 axis{0, 0, 0};                    ///< unit-free direction in frame P (not normalised)
    FunctionPtr function;                  ///< angle (rad) or displacement (m) of the coordinate
};

enum class JointType { Weld, Pin, Universal, Planar, Custom };
const char* toString(JointType t);

struct Joint {
    std::string name;
    int line = 0;
    JointType type = JointType::Weld;
    std::string parentBody, childBody;
    Offset parentOffset;                          ///< frame P in the parent body
    Offset childOffset;                           ///< frame C in the child body
    bool reverse = false;                         ///< 3.x `reverse`: the joint is defined from child to parent
    std::vector<std::string> coordinates;         ///< in the joint's order
    std::vector<TransformAxis> spatialTransform;  ///< 6 axes for a CustomJoint, else empty
};

enum class PathPointKind { Fixed, Conditional, Moving };
const char* toString(PathPointKind k);

struct PathPoint {
    std::string name;
    int line = 0;
    PathPointKind kind = PathPointKind::Fixed;
    std::string body;
    Vec3 location{0, 0, 0};  ///< m in `body` (Fixed, Conditional)
    /// Conditional: active while coordinate lies in [range[0], range[1]].
    std::string coordinate;
    std::array<double, 2> range{0, 0};
    /// Moving: location component k = locationFunctions[k](value of locationCoordinates[k]).
    std::array<FunctionPtr, 3> locationFunctions;
    std::array<std::string, 3> locationCoordinates;
};

struct PathWrap {
    int line = 0;
    std::string wrapObject;            ///< name of a WrapObject
    std::string method = "hybrid";     ///< hybrid, midpoint or axial (ellipsoids)
    std::array<int, 2> range{-1, -1};  ///< 1-based path-point indices, -1 = first / last
};

struct GeometryPath {
    std::vector<PathPoint> points;
    std::vector<PathWrap> wraps;
};

enum class WrapKind { Cylinder, Sphere, Ellipsoid };
const char* toString(WrapKind k);

struct WrapObject {
    std::string name;
    int line = 0;
    WrapKind kind = WrapKind::Cylinder;
    std::string body;
    Offset offset;                 ///< frame W in the body (xyz_body_rotation, translation)
    std::string quadrant = "all";  ///< OpenSim's text: all, +x, -x, x, ...
    bool active = true;
    double radius = 0;         ///< m (cylinder, sphere)
    double length = 0;         ///< m (cylinder)
    Vec3 dimensions{0, 0, 0};  ///< semi-axes, m (ellipsoid)
};

enum class MuscleModel { Thelen2003, DeGrooteFregly2016 };
const char* toString(MuscleModel m);

struct Muscle {
    std::string name;
    int line = 0;
    MuscleModel model = MuscleModel::Thelen2003;
    double maxIsometricForce = 0;        ///< F0, N
    double optimalFiberLength = 0;       ///< l_opt, m
    double tendonSlackLength = 0;        ///< l_s, m
    double pennationAngleAtOptimal = 0;  ///< rad
    /// The remaining numeric properties exactly as written (e.g. FmaxTendonStrain, KshapeActive,
    /// max_contraction_velocity, tendon_strain_at_one_norm_force); a property the file leaves out
    /// takes OpenSim's default, which the consumer applies.
    std::map<std::string, double> properties;
    /// Boolean properties as written (ignore_tendon_compliance, ...).
    std::map<std::string, bool> flags;
    /// Text options as written (tendon_compliance_dynamics_mode).
    std::map<std::string, std::string> options;
    GeometryPath path;
};

struct CoordinateActuator {
    std::string name;
    int line = 0;
    std::string coordinate;
    double optimalForce = 1;  ///< N or N m per unit control
    double minControl = -1e300, maxControl = 1e300;
};

/// dependent = function(independent).
struct CoordinateCouplerConstraint {
    std::string name;
    int line = 0;
    bool enforced = true;
    std::vector<std::string> independentCoordinates;
    std::string dependentCoordinate;
    FunctionPtr function;
};

/// Contact geometry (4.x ContactGeometrySet): a sphere or a half-space fixed in a body.
struct ContactGeometry {
    std::string name;
    int line = 0;
    std::string kind;  ///< "ContactSphere" or "ContactHalfSpace"
    std::string body;
    Offset offset;      ///< location and orientation in the body
    double radius = 0;  ///< m (sphere)
};

/// A SmoothSphereHalfSpaceForce between a contact sphere and a half-space, with its parameters.
struct ContactForce {
    std::string name;
    int line = 0;
    std::string sphere, halfSpace;
    std::map<std::string, double> properties;  ///< stiffness, dissipation, frictions, smoothings
};

struct OsimModel {
    std::string name;
    std::string file;              ///< as given to the reader
    int version = 0;               ///< OpenSimDocument Version (30000, 40000, ...)
    Vec3 gravity{0, -9.80665, 0};  ///< m/s^2 in ground
    std::vector<Body> bodies;      ///< ground first (mass 0)
    std::vector<Joint> joints;
    std::vector<Coordinate> coordinates;  ///< in the order of their joints
    std::vector<CoordinateCouplerConstraint> couplers;
    std::vector<Muscle> muscles;
    std::vector<CoordinateActuator> coordinateActuators;
    std::vector<WrapObject> wrapObjects;
    std::vector<ContactGeometry> contactGeometry;
    std::vector<ContactForce> contactForces;
    /// The MarkerSet's marker names (no physics: an inverse-kinematics result names its marker
    /// columns after them).
    std::vector<std::string> markers;

    const Body* findBody(const std::string& n) const;
    const Coordinate* findCoordinate(const std::string& n) const;
    const WrapObject* findWrapObject(const std::string& n) const;
};

/// Equal in every physical field (names, numbers, functions, paths; not the XML lines, file or
/// version). On a difference, `why` (if given) says where: "joint r_elbow: childOffset".
bool sameModel(const OsimModel& a, const OsimModel& b, std::string* why = nullptr);

}  // namespace fsim::opensim
