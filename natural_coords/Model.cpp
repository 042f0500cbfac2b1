#include "natural_coords/Model.h"

#include "natural_coords/Inertia.h"
#include "natural_coords/PathWrapping.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsim::nc {

namespace {

Eigen::Vector3d toE(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 fromE(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
Eigen::Matrix3d toE(const Mat33& m) {
    Eigen::Matrix3d r;
    r << m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2];
    return r;
}
Mat33 fromE(const Eigen::Matrix3d& m) {
    return {{{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}}};
}

/// Orthonormal axes (columns x y z) from z = axis and x = reference made orthogonal to z.
Eigen::Matrix3d frameAxes(const JointFrame& f, const std::string& who) {
    Eigen::Vector3d z = toE(f.axis);
    if (z.norm() < 1e-12) throw std::invalid_argument("joint '" + who + "': zero axis");
    z.normalize();
    Eigen::Vector3d x = toE(f.reference);
    x -= x.dot(z) * z;
    if (x.norm() < 1e-9)
        throw std::invalid_argument("joint '" + who + "': reference direction is parallel to the axis");
    x.normalize();
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = z.cross(x);
    R.col(2) = z;
    return R;
}

Eigen::Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rotY(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace

void Model::addRow(ConstraintRow r) { rows_.push_back(std::move(r)); }

int Model::bodyIndex(const std::string& name) const {
    if (name == "ground") return kGround;
    for (int i = 0; i < numBodies(); ++i)
        if (bodies_[i].name == name) return i;
    throw std::invalid_argument("natural_coords: unknown body '" + name + "'");
}

int Model::jointIndex(const std::string& name) const {
    for (int i = 0; i < static_cast<int>(joints_.size()); ++i)
        if (joints_[i].name == name) return i;
    throw std::invalid_argument("natural_coords: unknown joint '" + name + "'");
}

int Model::addBody(const std::string& name, double mass, const Vec3& com, const Inertia& inertia,
                   const Vec3& defaultPosition, const Mat33& defaultRotation) {
    if (name.empty() || name == "ground")
        throw std::invalid_argument("natural_coords: invalid body name '" + name + "'");
    for (const auto& b : bodies_)
        if (b.name == name) throw std::invalid_argument("natural_coords: duplicate body '" + name + "'");
    Body b;
    b.name = name;
    b.mass = mass;
    b.com = com;
    b.inertia = inertia;
    b.position = defaultPosition;
    b.rotation = defaultRotation;
    b.mbar = massMatrix4(mass, com, inertia, name);  // validates
    const int idx = numBodies();
    bodies_.push_back(b);
    // Rigid-body constraints: e_i . e_j = delta_ij (6 rows).
    static const char* axisName[3] = {"e1", "e2", "e3"};
    for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) {
            ConstraintRow r;
            r.kind = ConstraintRow::Kind::Dot;
            r.bodyA = r.bodyB = idx;
            r.a = {0, 0, 0};
            r.b = {0, 0, 0};
            r.a[i] = 1;
            r.b[j] = 1;
            r.value = (i == j) ? 1.0 : 0.0;
            r.label = name + ": rigid " + axisName[i] + "." + axisName[j];
            addRow(r);
        }
    return idx;
}

int Model::addJoint(const std::string& name, JointType type, const std::string& parent, const std::string& child,
                    const JointFrame& inParent, const JointFrame& inChild, std::array<double, 2> initialAngle) {
    for (const auto& j : joints_)
        if (j.name == name) throw std::invalid_argument("natural_coords: duplicate joint '" + name + "'");
    Joint j;
    j.name = name;
    j.type = type;
    j.parent = bodyIndex(parent);
    j.child = bodyIndex(child);
    if (j.child == kGround) throw std::invalid_argument("joint '" + name + "': the child cannot be ground");
    if (j.child == j.parent) throw std::invalid_argument("joint '" + name + "': parent and child are the same body");
    if (type == JointType::Planar || type == JointType::Custom)
        throw std::invalid_argument("joint '" + name + "': natural coordinates have no " + toString(type) + " joints");
    j.inParent = inParent;
    j.inChild = inChild;
    j.initialAngle = initialAngle;
    const Eigen::Matrix3d RP = frameAxes(inParent, name), RC = frameAxes(inChild, name);
    j.axesInParent = fromE(RP);
    j.axesInChild = fromE(RC);
    j.firstRow = numConstraints();

    // Coincident joint centres: o_P - o_C = 0 (3 rows).
    static const char* comp[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        ConstraintRow r;
        r.kind = ConstraintRow::Kind::PointComponent;
        r.bodyA = j.parent;
        r.bodyB = j.child;
        r.component = k;
        r.a = inParent.location;
        r.b = inChild.location;
        r.label = name + ": centre " + comp[k];
        addRow(r);
    }
    // Orientation rows: (direction on child) . (direction on parent) = 0.
    auto dotRow = [&](int childAxis, int parentAxis, const std::string& what) {
        ConstraintRow r;
        r.kind = ConstraintRow::Kind::Dot;
        r.bodyA = j.child;
        r.bodyB = j.parent;
        r.a = fromE(Eigen::Vector3d(RC.col(childAxis)));
        r.b = fromE(Eigen::Vector3d(RP.col(parentAxis)));
        r.value = 0.0;
        r.label = name + ": " + what;
        addRow(r);
    };
    switch (type) {
        case JointType::Spherical:
            break;
        case JointType::Revolute:
            dotRow(2, 0, "zC.xP");
            dotRow(2, 1, "zC.yP");
            break;
        case JointType::Universal:
            dotRow(1, 0, "yC.xP");
            break;
        case JointType::Weld:
            dotRow(0, 1, "xC.yP");
            dotRow(1, 2, "yC.zP");
            dotRow(2, 0, "zC.xP");
            break;
        case JointType::Planar:
        case JointType::Custom:
            break;  // refused above
    }
    j.numRows = numConstraints() - j.firstRow;
    joints_.push_back(j);
    return static_cast<int>(joints_.size()) - 1;
}

int Model::addDriver(const std::string& jointName, int coordinate, const TimeFunction& angle, const std::string& name) {
    const int ji = jointIndex(jointName);
    const Joint& j = joints_[ji];
    const int nAngles = j.type == JointType::Revolute ? 1 : j.type == JointType::Universal ? 2 : 0;
    if (coordinate < 0 || coordinate >= nAngles)
        throw std::invalid_argument("driver on joint '" + jointName + "': a " + toString(j.type) + " joint has " +
                                    std::to_string(nAngles) + " drivable angle(s), coordinate " +
                                    std::to_string(coordinate) + " requested");
    Driver d;
    d.name = name.empty() ? jointName + "_driver" + std::to_string(coordinate) : name;
    d.joint = ji;
    d.coordinate = coordinate;
    d.angle = angle;
    d.row = numConstraints();
    const Eigen::Matrix3d RP = toE(j.axesInParent), RC = toE(j.axesInChild);
    ConstraintRow r;
    r.kind = ConstraintRow::Kind::Driver;
    r.driver = static_cast<int>(drivers_.size());
    r.label = d.name;
    if (j.type == JointType::Revolute) {  // u = xC, c = xP, s = yP
        r.bodyA = j.child;
        r.bodyB = j.parent;
        r.a = fromE(Eigen::Vector3d(RC.col(0)));
        r.b = fromE(Eigen::Vector3d(RP.col(0)));
        r.s = fromE(Eigen::Vector3d(RP.col(1)));
    } else if (coordinate == 0) {  // universal theta1: u = yC, c = yP, s = zP
        r.bodyA = j.child;
        r.bodyB = j.parent;
        r.a = fromE(Eigen::Vector3d(RC.col(1)));
        r.b = fromE(Eigen::Vector3d(RP.col(1)));
        r.s = fromE(Eigen::Vector3d(RP.col(2)));
    } else {  // universal theta2: u = xP, c = xC, s = zC
        r.bodyA = j.parent;
        r.bodyB = j.child;
        r.a = fromE(Eigen::Vector3d(RP.col(0)));
        r.b = fromE(Eigen::Vector3d(RC.col(0)));
        r.s = fromE(Eigen::Vector3d(RC.col(2)));
    }
    addRow(r);
    drivers_.push_back(d);
    return static_cast<int>(drivers_.size()) - 1;
}

int Model::addPointForce(const std::string& name, const std::string& body, const Vec3& point,
                         const std::array<TimeFunction, 3>& components, bool inBodyAxes) {
    PointForce f;
    f.name = name;
    f.body = bodyIndex(body);
    if (f.body == kGround) throw std::invalid_argument("point force '" + name + "': cannot act on ground");
    f.point = point;
    f.components = components;
    f.inBodyAxes = inBodyAxes;
    forces_.push_back(f);
    return static_cast<int>(forces_.size()) - 1;
}

int Model::addExternalForce(ExternalForce f, const std::string& body, const std::string& forceFrame,
                            const std::string& pointFrame) {
    f.body = bodyIndex(body);
    if (f.body == kGround) throw std::invalid_argument("external force '" + f.name + "': cannot act on ground");
    f.forceFrame = bodyIndex(forceFrame);
    f.pointFrame = bodyIndex(pointFrame);
    externalForces_.push_back(std::move(f));
    return static_cast<int>(externalForces_.size()) - 1;
}

int Model::addMuscle(const MuscleParameters& params, const std::vector<std::pair<std::string, Vec3>>& path,
                     const TimeFunction& activation) {
    if (path.size() < 2)
        throw std::invalid_argument("muscle '" + params.name + "': a path needs at least 2 points (origin, insertion)");
    Muscle m{HillMuscle(params), {}, activation, {}};
    for (const auto& p : path)
        m.path.push_back(PathPoint{bodyIndex(p.first), p.second, -1, 0, 0, 0, -1, 0, {}, {kGround, kGround}});
    muscles_.push_back(std::move(m));
    return static_cast<int>(muscles_.size()) - 1;
}

std::vector<int> Muscle::bodies() const {
    std::vector<int> b;
    for (const PathPoint& p : path)
        if (p.body >= 0) b.push_back(p.body);
    for (const PathWrap& w : wraps)
        if (w.body >= 0) b.push_back(w.body);
    for (const PathPoint& p : path)
        if (p.movingJoint >= 0)
            for (int jb : p.movingJointBodies)
                if (jb >= 0) b.push_back(jb);
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
    return b;
}

bool Muscle::hasGeneralPath() const {
    if (!wraps.empty()) return true;
    for (const PathPoint& p : path)
        if (p.conditionJoint >= 0 || p.movingJoint >= 0) return true;
    return false;
}

void Model::setPathPointMoving(int muscle, int point, const std::string& joint, int coordinate,
                               const std::array<TimeFunction, 3>& location) {
    if (muscle < 0 || muscle >= numMuscles())
        throw std::invalid_argument("setPathPointMoving: no muscle " + std::to_string(muscle));
    Muscle& mu = muscles_[muscle];
    if (point < 0 || point >= static_cast<int>(mu.path.size()))
        throw std::invalid_argument("muscle '" + mu.name() + "': no path point " + std::to_string(point));
    const int j = jointIndex(joint);
    const JointType t = joints_[j].type;
    const int nc = t == JointType::Revolute ? 1 : t == JointType::Universal ? 2 : 0;
    if (coordinate < 0 || coordinate >= nc)
        throw std::invalid_argument("muscle '" + mu.name() + "': joint '" + joint + "' has no angle " +
                                    std::to_string(coordinate) + " (revolute: 0; universal: 0, 1)");
    PathPoint& p = mu.path[point];
    p.movingJoint = j;
    p.movingCoordinate = coordinate;
    p.location = location;
    p.movingJointBodies = {joints_[j].parent, joints_[j].child};
}

void Model::setPathPointCondition(int muscle, int point, const std::string& joint, int coordinate, double lo,
                                  double hi) {
    if (muscle < 0 || muscle >= numMuscles())
        throw std::invalid_argument("setPathPointCondition: no muscle " + std::to_string(muscle));
    Muscle& mu = muscles_[muscle];
    if (point <= 0 || point + 1 >= static_cast<int>(mu.path.size()))
        throw std::invalid_argument("muscle '" + mu.name() + "': only a via point may be conditional");
    const int j = jointIndex(joint);
    const JointType t = joints_[j].type;
    const int nc = t == JointType::Revolute ? 1 : t == JointType::Universal ? 2 : 0;
    if (coordinate < 0 || coordinate >= nc)
        throw std::invalid_argument("muscle '" + mu.name() + "': joint '" + joint + "' has no angle " +
                                    std::to_string(coordinate) + " (revolute: 0; universal: 0, 1)");
    if (!(lo < hi)) throw std::invalid_argument("muscle '" + mu.name() + "': a condition's range needs lo < hi");
    PathPoint& p = mu.path[point];
    p.conditionJoint = j;
    p.conditionCoordinate = coordinate;
    p.activeLo = lo;
    p.activeHi = hi;
}

void Model::addMuscleWrap(int muscle, const std::string& body, PathWrap w) {
    if (muscle < 0 || muscle >= numMuscles())
        throw std::invalid_argument("addMuscleWrap: no muscle " + std::to_string(muscle));
    w.body = bodyIndex(body);
    try {
        makeSurface(w);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("muscle '" + muscles_[muscle].name() + "': " + e.what());
    }
    muscles_[muscle].wraps.push_back(w);
}

std::vector<double> Model::initialGuess() const {
    const int nb = numBodies();
    std::vector<Eigen::Matrix3d> R(nb);
    std::vector<Eigen::Vector3d> r(nb);
    std::vector<bool> placed(nb, false);
    bool progress = true;
    while (progress) {
        progress = false;
        for (const Joint& j : joints_) {
            if (placed[j.child]) continue;
            if (j.parent != kGround && !placed[j.parent]) continue;
            const Eigen::Matrix3d RPg = j.parent == kGround ? Eigen::Matrix3d::Identity() : R[j.parent];
            const Eigen::Vector3d rPg = j.parent == kGround ? Eigen::Vector3d::Zero() : r[j.parent];
            Eigen::Matrix3d rel = Eigen::Matrix3d::Identity();
            if (j.type == JointType::Revolute) rel = rotZ(j.initialAngle[0]);
            if (j.type == JointType::Universal) rel = rotX(j.initialAngle[0]) * rotY(j.initialAngle[1]);
            // R_C = R_P A_P rel A_C^T (A: joint axes in the body frames).
            R[j.child] = RPg * toE(j.axesInParent) * rel * toE(j.axesInChild).transpose();
            const Eigen::Vector3d centre = rPg + RPg * toE(j.inParent.location);
            r[j.child] = centre - R[j.child] * toE(j.inChild.location);
            placed[j.child] = true;
            progress = true;
        }
    }
    std::vector<double> q(static_cast<std::size_t>(numCoordinates()));
    for (int b = 0; b < nb; ++b) {
        if (!placed[b]) {
            R[b] = toE(bodies_[b].rotation);
            r[b] = toE(bodies_[b].position);
        }
        for (int k = 0; k < 3; ++k) {
            q[12 * b + k] = r[b][k];
            for (int a = 0; a < 3; ++a) q[12 * b + 3 + 3 * a + k] = R[b](k, a);
        }
    }
    return q;
}

}  // namespace fsim::nc
