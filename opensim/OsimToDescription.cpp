// OsimModel -> a model file in the project's format -> the loader's ModelDescription.
#include "opensim/OsimToDescription.h"

#include "model/ModelLoader.h"
#include "muscle/HillCurves.h"
#include "wrap/WrapSurface.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace fsim::opensim {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
constexpr double kDeg = 180.0 / 3.14159265358979323846;

Vector3d toEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

Matrix3d rotationXYZ(const Vec3& a) {
    return (Eigen::AngleAxisd(a[0], Vector3d::UnitX()) * Eigen::AngleAxisd(a[1], Vector3d::UnitY()) *
            Eigen::AngleAxisd(a[2], Vector3d::UnitZ()))
        .toRotationMatrix();
}

std::string num(double x) {
    std::ostringstream s;
    s << std::setprecision(17) << x;
    return s.str();
}
std::string vec(const Vector3d& v) { return "[" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]"; }

std::string where(const OsimModel& m, int line, const std::string& tag, const std::string& name) {
    return m.file + ":" + std::to_string(line) + ": <" + tag + " name=\"" + name + "\">: ";
}

bool isConstant(const TransformAxis& a) { return a.coordinates.empty() || a.function->getTypeName() == "Constant"; }

/// The joint as the description sees it: type, frame rotations and axes in P and C, and the constant
/// translation of C's origin in P; for planar and custom joints the text of their coordinates and
/// transform (`body`).
struct MappedJoint {
    std::string type;
    Vector3d axisP = Vector3d::UnitZ(), referenceP = Vector3d::UnitX();  ///< in P
    Vector3d translationP = Vector3d::Zero();
    std::string body;  ///< the joint's `coordinates`, `rotations`, `translations` lines
};

std::string numList(const std::vector<double>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
    return s + "]";
}

/// An OpenSim function as the model file's `function` mapping (model/README.md).
std::string functionText(const OsimFunction& f) {
    const std::string t = f.getTypeName();
    const FunctionParameters p = f.parameters();
    if (t == "Constant") return "{type: constant, value: " + num(p.coefficients[0]) + "}";
    if (t == "LinearFunction")
        return "{type: linear, slope: " + num(p.coefficients[0]) + ", intercept: " + num(p.coefficients[1]) + "}";
    if (t == "PolynomialFunction") return "{type: polynomial, coefficients: " + numList(p.coefficients) + "}";
    if (t == "SimmSpline" || t == "NaturalCubicSpline")
        return std::string("{type: ") + (t == "SimmSpline" ? "simm_spline" : "natural_cubic_spline") +
               ", x: " + numList(p.x) + ", y: " + numList(p.y) + "}";
    if (t == "MultiplierFunction")
        return "{type: multiplier, scale: " + num(p.scale) + ", function: " + functionText(*p.inner) + "}";
    throw std::logic_error("functionText: unknown function type " + t);
}

bool isIdentity(const OsimFunction& f) {
    return f.getTypeName() == "LinearFunction" && f.calcValue(0) == 0 && f.calcValue(1) == 1;
}

/// Does a coordinate turn a rotation axis of its joint (then it is rotational in the description)?
bool turnsARotation(const Joint& j, const std::string& c) {
    for (int a = 0; a < 3 && a < static_cast<int>(j.spatialTransform.size()); ++a)
        for (const std::string& x : j.spatialTransform[a].coordinates)
            if (x == c) return true;
    return false;
}

/// A coordinate's range as the description can hold it (lo < hi); a range that is one value (a
/// coordinate meant to stay put) is left out, with a note, and so is a locked coordinate's lock.
bool usableRange(const Coordinate& c, std::vector<std::string>& leftOut) {
    if (c.locked) leftOut.push_back(c.name + ": locked in the .osim; the description's coordinate is free");
    if (c.range[0] < c.range[1]) return true;
    std::ostringstream s;
    s << c.name << ": range [" << c.range[0] << ", " << c.range[1] << "] is empty or one value; not mapped";
    leftOut.push_back(s.str());
    return false;
}

/// `coordinates:` of a planar or custom joint: names, motion, initial values, speeds and ranges.
std::string coordinatesText(const OsimModel& m, const Joint& j, std::vector<std::string>& leftOut) {
    std::string y = "    coordinates:\n";
    for (const std::string& cn : j.coordinates) {
        const Coordinate& c = *m.findCoordinate(cn);
        const bool rot =
            c.motionType == MotionType::Rotational || (c.motionType == MotionType::Coupled && turnsARotation(j, cn));
        const double k = rot ? kDeg : 1.0;
        const std::string u = rot ? "_deg" : "_m";
        y += "      - {name: " + cn + ", motion: " + (rot ? "rotational" : "translational") + ", initial" + u + ": " +
             num(c.defaultValue * k);
        if (c.defaultSpeed != 0)
            y += std::string(", speed") + (rot ? "_deg_s" : "_m_s") + ": " + num(c.defaultSpeed * k);
        if (usableRange(c, leftOut))
            y += ", range" + u + ": [" + num(c.range[0] * k) + ", " + num(c.range[1] * k) + "]";
        y += "}\n";
    }
    return y;
}

/// `rotations:` and `translations:` of a custom joint; axes that do nothing (zero direction, or a
/// constant zero) are left out.
std::string transformText(const OsimModel& m, const Joint& j) {
    const std::string at = where(m, j.line, toString(j.type), j.name);
    std::string rot, tra;
    for (int a = 0; a < 6; ++a) {
        const TransformAxis& ax = j.spatialTransform[a];
        const Vector3d u = toEigen(ax.axis);
        if (u.norm() == 0) continue;
        if (ax.coordinates.size() > 1)
            throw OsimMappingError(at + ax.name + " is a function of " + std::to_string(ax.coordinates.size()) +
                                   " coordinates; the description's axes follow one coordinate each");
        std::string line = "      - {axis: " + vec(u);
        if (isConstant(ax)) {
            const double v = ax.function->calcValue(0);
            if (v == 0) continue;
            line += ", function: {type: constant, value: " + num(v) + "}";
        } else {
            line += ", coordinate: " + ax.coordinates[0];
            if (!isIdentity(*ax.function)) line += ", function: " + functionText(*ax.function);
        }
        (a < 3 ? rot : tra) += line + "}\n";
    }
    std::string y;
    if (!rot.empty()) y += "    rotations:\n" + rot;
    if (!tra.empty()) y += "    translations:\n" + tra;
    return y;
}

/// A CustomJoint that is a revolute joint of the description: one rotation about a constant axis
/// by its coordinate itself, the other rotations constant zero, the translations constant.
bool isRevoluteCustom(const Joint& j, int& rotating) {
    rotating = -1;
    for (int a = 0; a < 3; ++a) {
        const TransformAxis& ax = j.spatialTransform[a];
        if (isConstant(ax)) {
            if (ax.function->calcValue(0) != 0) return false;
            continue;
        }
        if (rotating >= 0 || !isIdentity(*ax.function)) return false;
        rotating = a;
    }
    for (int a = 3; a < 6; ++a)
        if (!isConstant(j.spatialTransform[a])) return false;
    return true;
}

MappedJoint mapJoint(const OsimModel& m, const Joint& j, std::vector<std::string>& leftOut) {
    const std::string at = where(m, j.line, toString(j.type), j.name);
    MappedJoint r;
    switch (j.type) {
        case JointType::Weld:
            r.type = j.parentBody == m.bodies[0].name ? "fixed" : "weld";
            return r;
        case JointType::Pin:
            r.type = "revolute";
            return r;
        case JointType::Universal:
            r.type = "universal";
            return r;
        case JointType::Planar:
            r.type = "planar";
            r.body = coordinatesText(m, j, leftOut);
            return r;
        case JointType::Custom:
            break;
    }
    int rotating = -1;
    if (!isRevoluteCustom(j, rotating)) {
        r.type = "custom";
        r.body = coordinatesText(m, j, leftOut) + transformText(m, j);
        return r;
    }
    for (int a = 3; a < 6; ++a) {
        const TransformAxis& ax = j.spatialTransform[a];
        const Vector3d u = toEigen(ax.axis);
        if (u.norm() > 0) r.translationP += ax.function->calcValue(0) * u.normalized();
    }
    if (rotating < 0) {
        r.type = j.parentBody == m.bodies[0].name ? "fixed" : "weld";
        if (r.translationP.norm() != 0) r.type = "weld";  // a weld to ground, its parent frame moved
        return r;
    }
    r.type = "revolute";
    r.axisP = toEigen(j.spatialTransform[rotating].axis).normalized();
    const Vector3d x = std::abs(r.axisP.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
    r.referenceP = (x - x.dot(r.axisP) * r.axisP).normalized();
    return r;
}

/// The muscle's curves: a Thelen2003Muscle's own constants (OpenSim's defaults for those left out),
/// as the named set they equal or as explicit constants; a DeGrooteFregly2016Muscle's as the
/// degroote2016 set with its passive strain and active width scale (its fiber damping, which the
/// rigid undamped fibre does not model, is a note in leftOut when it is not zero).
std::string curveSet(const Muscle& mu, std::vector<std::string>& leftOut) {
    auto prop = [&](const char* k, double dflt) {
        const auto it = mu.properties.find(k);
        return it == mu.properties.end() ? dflt : it->second;
    };
    if (mu.model == MuscleModel::DeGrooteFregly2016) {
        const fsim::HillCurveConstants g = fsim::HillCurveConstants::deGroote2016();
        const double damping = prop("fiber_damping", 0.0);
        if (damping != 0.0)
            leftOut.push_back(mu.name + ": fiber_damping " + num(damping) + " not modelled (undamped fibre)");
        const double e0 = prop("passive_fiber_strain_at_one_norm_force", g.passiveStrainAtF0),
                     s = prop("active_force_width_scale", g.activeWidthScale);
        if (e0 == g.passiveStrainAtF0 && s == g.activeWidthScale) return g.name;
        return "{set: degroote2016, passive_fiber_strain_at_one_norm_force: " + num(e0) +
               ", active_force_width_scale: " + num(s) + "}";
    }
    const fsim::HillCurveConstants d = fsim::HillCurveConstants::openSimThelen2003();
    const double gamma = prop("KshapeActive", d.activeShape), kpe = prop("KshapePassive", d.passiveShape),
                 e0 = prop("FmaxMuscleStrain", d.passiveStrainAtF0), af = prop("Af", d.af), flen = prop("Flen", d.flen);
    for (const char* name : {"opensim-thelen2003", "thelen2003"}) {
        const fsim::HillCurveConstants c = fsim::HillCurveConstants::byName(name);
        if (gamma == c.activeShape && kpe == c.passiveShape && e0 == c.passiveStrainAtF0 && af == c.af &&
            flen == c.flen)
            return name;
    }
    return "{KshapeActive: " + num(gamma) + ", KshapePassive: " + num(kpe) + ", FmaxMuscleStrain: " + num(e0) +
           ", Af: " + num(af) + ", Flen: " + num(flen) + "}";
}

/// The joint that owns a coordinate and the coordinate as the description names it: its name for
/// the joints mapped planar or custom, else its index.
std::pair<std::string, std::string> coordinateOfJoint(const OsimModel& m, const std::string& c) {
    for (const Joint& j : m.joints)
        for (size_t k = 0; k < j.coordinates.size(); ++k)
            if (j.coordinates[k] == c) {
                int rotating = -1;
                const bool named =
                    j.type == JointType::Planar || (j.type == JointType::Custom && !isRevoluteCustom(j, rotating));
                return {j.name, named ? c : std::to_string(k)};
            }
    return {"", ""};
}

/// `couplers:` for the enforced CoordinateCouplerConstraints of one independent coordinate.
std::string couplersText(const OsimModel& m, std::vector<std::string>& leftOut) {
    std::string y;
    for (const CoordinateCouplerConstraint& k : m.couplers) {
        const std::string at = where(m, k.line, "CoordinateCouplerConstraint", k.name);
        if (!k.enforced) {
            leftOut.push_back(k.name + ": coupler not enforced in the .osim, not mapped");
            continue;
        }
        if (k.independentCoordinates.size() != 1)
            throw OsimMappingError(at + "couples " + std::to_string(k.independentCoordinates.size()) +
                                   " independent coordinates; the description's couplers follow one");
        const auto dep = coordinateOfJoint(m, k.dependentCoordinate),
                   ind = coordinateOfJoint(m, k.independentCoordinates[0]);
        if (dep.first.empty() || ind.first.empty()) throw OsimMappingError(at + "names a coordinate no joint has");
        if (y.empty()) y = "couplers:\n";
        y += "  - name: " + k.name + "\n    dependent: {joint: " + dep.first + ", coordinate: " + dep.second +
             "}\n    independent: {joint: " + ind.first + ", coordinate: " + ind.second +
             "}\n    function: " + functionText(*k.function) + "\n";
    }
    return y;
}

/// A ConditionalPathPoint's `active_when`: the joint owning its coordinate, the coordinate's place
/// in that joint and the range in degrees.
std::string conditionText(const OsimModel& m, const PathPoint& p) {
    const Coordinate* c = m.findCoordinate(p.coordinate);
    if (!c) throw OsimMappingError(where(m, p.line, toString(p.kind), p.name) + "no coordinate '" + p.coordinate + "'");
    for (const Joint& j : m.joints)
        for (size_t k = 0; k < j.coordinates.size(); ++k)
            if (j.coordinates[k] == c->name)
                return "{joint: " + j.name + ", coordinate: " + std::to_string(k) + ", range_deg: [" +
                       num(p.range[0] * kDeg) + ", " + num(p.range[1] * kDeg) + "]}";
    throw OsimMappingError(where(m, p.line, toString(p.kind), p.name) + "coordinate '" + p.coordinate +
                           "' belongs to no joint");
}

/// The joint owning a coordinate and the coordinate's place in it.
std::pair<const Joint*, int> ownerOf(const OsimModel& m, const std::string& coordinate) {
    for (const Joint& j : m.joints)
        for (size_t k = 0; k < j.coordinates.size(); ++k)
            if (j.coordinates[k] == coordinate) return {&j, static_cast<int>(k)};
    return {nullptr, 0};
}

/// A MovingPathPoint's `moving`: its coordinate's joint and place, and each component as a number
/// (Constant) or a natural cubic spline of the angle: exact through two samples for a
/// LinearFunction, else through samples over the coordinate's range, 121 refined where the spline
/// is off at a midpoint by more than 1e-10 m (the largest deviation left is listed in leftOut when
/// above 1e-12 m).
std::string movingText(const OsimModel& m, const PathPoint& p, std::vector<std::string>& leftOut,
                       const std::string& muscle) {
    const std::string at = where(m, p.line, toString(p.kind), p.name);
    const std::string& cn = p.locationCoordinates[0];
    for (int k = 1; k < 3; ++k)
        if (p.locationCoordinates[k] != cn)
            throw OsimMappingError(at + "its components follow different coordinates (" + cn + ", " +
                                   p.locationCoordinates[k] + "); the description's moving point follows one");
    const Coordinate* c = m.findCoordinate(cn);
    const auto owner = ownerOf(m, cn);
    if (!c || !owner.first) throw OsimMappingError(at + "coordinate '" + cn + "' belongs to no joint");
    std::string text = "{joint: " + owner.first->name + ", coordinate: " + std::to_string(owner.second);
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        const FunctionPtr& f = p.locationFunctions[k];
        text += std::string(", ") + axes[k] + ": ";
        if (f->getTypeName() == "Constant") {
            text += num(f->calcValue(0));
            continue;
        }
        const bool linear = f->getTypeName() == "LinearFunction";
        const double lo = c->range[0], hi = c->range[1];
        std::vector<double> xs;
        const int n0 = linear ? 2 : 121;
        for (int i = 0; i < n0; ++i) xs.push_back(lo + (hi - lo) * i / (n0 - 1));
        auto samples = [&](const std::vector<double>& x) {
            std::vector<double> y;
            for (double v : x) y.push_back(f->calcValue(v));
            return y;
        };
        std::vector<double> ys = samples(xs);
        double worst = 0;
        // Refine where the spline through the samples is off at an interval's midpoint (a
        // SimmSpline's closely spaced knots), until within 1e-10 m or 16 rounds.
        for (int round = 0; !linear && round < 16; ++round) {
            const model::TimeFunction g = model::TimeFunction::spline(xs, ys);
            std::vector<double> refined;
            worst = 0;
            for (size_t i = 0; i + 1 < xs.size(); ++i) {
                refined.push_back(xs[i]);
                const double x = 0.5 * (xs[i] + xs[i + 1]), e = std::abs(g.value(x) - f->calcValue(x));
                worst = std::max(worst, e);
                if (e > 1e-10) refined.push_back(x);
            }
            refined.push_back(xs.back());
            if (refined.size() == xs.size()) break;
            xs = refined;
            ys = samples(xs);
        }
        std::string angles, values;
        for (size_t i = 0; i < xs.size(); ++i) {
            angles += (i ? ", " : "") + num(xs[i] * kDeg);
            values += (i ? ", " : "") + num(ys[i]);
        }
        text += "{angles_deg: [" + angles + "], values: [" + values + "]}";
        if (worst > 1e-12) {
            std::ostringstream s;
            s << std::setprecision(2) << muscle << ": " << p.name << " " << axes[k] << " (" << f->describe()
              << ") carried as a natural cubic spline through " << xs.size() << " samples over " << cn
              << "'s range, within " << worst << " m";
            leftOut.push_back(s.str());
        }
    }
    return text + "}";
}

/// One `wrap_objects` entry: the object's type, body, frame and dimensions, its quadrant in the
/// canonical spelling (an unknown one is refused at its line).
std::string wrapObjectText(const OsimModel& m, const WrapObject& w) {
    std::string quadrant;
    try {
        quadrant = wrap::Quadrant::parse(w.quadrant).toString();
    } catch (const std::invalid_argument& e) {
        throw OsimMappingError(where(m, w.line, toString(w.kind), w.name) + e.what());
    }
    std::ostringstream y;
    const Vector3d angles = toEigen(w.offset.orientation) * kDeg;
    y << "  - name: " << w.name << "\n    type: "
      << (w.kind == WrapKind::Cylinder ? "cylinder"
          : w.kind == WrapKind::Sphere ? "sphere"
                                       : "ellipsoid")
      << "\n    body: " << w.body << "\n    translation: " << vec(toEigen(w.offset.translation))
      << "\n    orientation_deg: " << vec(angles) << "\n    quadrant: \"" << quadrant << "\"\n";
    if (w.kind == WrapKind::Ellipsoid) y << "    dimensions: " << vec(toEigen(w.dimensions)) << "\n";
    else y << "    radius: " << num(w.radius) << "\n";
    if (w.kind == WrapKind::Cylinder) y << "    length: " << num(w.length) << "\n";
    return y.str();
}

}  // namespace

DescriptionMapping toModelDescription(const OsimModel& m, bool dropWraps, bool holdDefaultPose) {
    MappingOptions o;
    o.dropWraps = dropWraps;
    o.holdDefaultPose = holdDefaultPose;
    return toModelDescription(m, o);
}

DescriptionMapping toModelDescription(const OsimModel& m, const MappingOptions& options) {
    const bool dropWraps = options.dropWraps || options.dropMuscles, holdDefaultPose = options.holdDefaultPose;
    DescriptionMapping out;
    std::ostringstream y;
    y << "name: " << (m.name.empty() ? "osim" : m.name) << "\n";
    y << "gravity: " << vec(toEigen(m.gravity)) << "\n";
    y << "bodies:\n";
    for (size_t b = 1; b < m.bodies.size(); ++b) {
        const Body& body = m.bodies[b];
        if (!(body.mass > 0))
            throw OsimMappingError(where(m, body.line, "Body", body.name) + "a body without mass cannot be mapped");
        std::array<double, 6> I = body.inertia;
        // A flat plate's principal moments meet I1 + I2 = I3 exactly, which the description's
        // loader refuses (a body has thickness): the two smaller ones gain half the excess plus
        // 1e-6 of the largest between them (diagonal tensors; others go to the loader as written).
        if (I[3] == 0 && I[4] == 0 && I[5] == 0) {
            int k = 0;
            for (int i = 1; i < 3; ++i)
                if (I[i] > I[k]) k = i;
            const int a = (k + 1) % 3, b = (k + 2) % 3;
            const double excess = I[k] - I[a] - I[b];
            if (I[k] > 0 && excess > -1e-9 * I[k]) {
                const double add = (excess + 1e-6 * I[k]) / 2;
                I[a] += add;
                I[b] += add;
                std::ostringstream note;
                note << body.name << ": inertia meets I1 + I2 = I3 (a flat plate); the two smaller moments gain " << add
                     << " kg m^2 each";
                out.leftOut.push_back(note.str());
            }
        }
        y << "  - name: " << body.name << "\n    mass: " << num(body.mass)
          << "\n    center_of_mass: " << vec(toEigen(body.massCenter)) << "\n    inertia: [" << num(I[0]) << ", "
          << num(I[1]) << ", " << num(I[2]) << ", " << num(I[3]) << ", " << num(I[4]) << ", " << num(I[5]) << "]\n";
    }
    y << "joints:\n";
    for (const Joint& j : m.joints) {
        const MappedJoint mj = mapJoint(m, j, out.leftOut);
        const Matrix3d Rp = rotationXYZ(j.parentOffset.orientation), Rc = rotationXYZ(j.childOffset.orientation);
        y << "  - name: " << j.name << "\n    type: " << mj.type << "\n";
        if (mj.type != "fixed") y << "    parent: " << j.parentBody << "\n";
        y << "    child: " << j.childBody << "\n";
        y << "    parent_frame: {location: " << vec(toEigen(j.parentOffset.translation) + Rp * mj.translationP)
          << ", axis: " << vec(Rp * mj.axisP) << ", reference: " << vec(Rp * mj.referenceP) << "}\n";
        y << "    child_frame: {location: " << vec(toEigen(j.childOffset.translation))
          << ", axis: " << vec(Rc * mj.axisP) << ", reference: " << vec(Rc * mj.referenceP) << "}\n";
        if (!mj.body.empty()) {
            y << mj.body;
            continue;
        }
        std::string angles, ranges;
        for (const std::string& cn : j.coordinates) {
            const Coordinate& c = *m.findCoordinate(cn);
            if (c.motionType != MotionType::Rotational)
                throw OsimMappingError(where(m, c.line, "Coordinate", c.name) + "a " + toString(c.motionType) +
                                       " coordinate has no counterpart in the model description");
            angles += (angles.empty() ? "" : ", ") + num(c.defaultValue * kDeg);
            const bool hasRange = usableRange(c, out.leftOut);
            if (j.coordinates.size() == 1 && hasRange) ranges = num(c.range[0] * kDeg) + ", " + num(c.range[1] * kDeg);
            else if (j.coordinates.size() > 1)
                ranges += (ranges.empty() ? "" : ", ") +
                          (hasRange ? "[" + num(c.range[0] * kDeg) + ", " + num(c.range[1] * kDeg) + "]" : "~");
        }
        if (j.coordinates.size() == 1) {
            y << "    initial_angle_deg: " << angles << "\n";
            if (!ranges.empty()) y << "    range_deg: [" << ranges << "]\n";
        } else if (j.coordinates.size() > 1) {
            y << "    initial_angle_deg: [" << angles << "]\n    range_deg: [" << ranges << "]\n";
        }
    }
    y << couplersText(m, out.leftOut);
    if (options.dropMuscles) {
        if (!m.muscles.empty())
            out.leftOut.push_back(std::to_string(m.muscles.size()) + " muscles dropped (skeleton only)");
    }
    // Wrap objects some muscle wraps over (active ones; OsimKinematics skips inactive ones too).
    std::vector<std::string> usedWraps;
    if (!dropWraps && !options.dropMuscles)
        for (const Muscle& mu : m.muscles)
            for (const PathWrap& w : mu.path.wraps) {
                const WrapObject* o = m.findWrapObject(w.wrapObject);
                if (!o)
                    throw OsimMappingError(where(m, w.line, "PathWrap", w.wrapObject) + "no wrap object of that name");
                if (o->active && std::find(usedWraps.begin(), usedWraps.end(), o->name) == usedWraps.end())
                    usedWraps.push_back(o->name);
            }
    if (!usedWraps.empty()) y << "wrap_objects:\n";
    for (const std::string& name : usedWraps) y << wrapObjectText(m, *m.findWrapObject(name));
    if (!options.dropMuscles && !m.muscles.empty()) y << "muscles:\n";
    for (const Muscle& mu : m.muscles) {
        if (options.dropMuscles) break;
        const std::string at = where(m, mu.line, toString(mu.model), mu.name);
        if (dropWraps)
            for (const PathWrap& w : mu.path.wraps)
                out.leftOut.push_back(mu.name + ": wrap over " + w.wrapObject + " dropped (the path runs straight)");
        y << "  - name: " << mu.name << "\n    max_isometric_force: " << num(mu.maxIsometricForce)
          << "\n    optimal_fiber_length: " << num(mu.optimalFiberLength)
          << "\n    tendon_slack_length: " << num(mu.tendonSlackLength) << "\n    curves: " << curveSet(mu, out.leftOut)
          << "\n";
        if (mu.pennationAngleAtOptimal != 0)
            y << "    pennation_angle_deg: " << num(mu.pennationAngleAtOptimal * kDeg) << "\n";
        const auto vmax = mu.properties.find("max_contraction_velocity");
        if (vmax != mu.properties.end()) y << "    max_contraction_velocity: " << num(vmax->second) << "\n";
        // OpenSim's controls are unbounded by default; an activation stays within [0, 1].
        for (const char* k : {"min_control", "max_control"}) {
            const auto c = mu.properties.find(k);
            if (c != mu.properties.end()) y << "    " << k << ": " << num(std::clamp(c->second, 0.0, 1.0)) << "\n";
        }
        y << "    path:\n";
        for (const PathPoint& p : mu.path.points) {
            if (p.kind == PathPointKind::Moving) {
                y << "      - {body: " << p.body << ", moving: " << movingText(m, p, out.leftOut, mu.name) << "}\n";
                continue;
            }
            y << "      - {body: " << p.body << ", location: " << vec(toEigen(p.location));
            if (p.kind == PathPointKind::Conditional) y << ", active_when: " << conditionText(m, p);
            y << "}\n";
        }
        if (!dropWraps && !mu.path.wraps.empty()) {
            std::string wraps;
            for (const PathWrap& w : mu.path.wraps) {
                if (!m.findWrapObject(w.wrapObject)->active) {
                    out.leftOut.push_back(mu.name + ": wrap over " + w.wrapObject +
                                          " skipped (the object is inactive)");
                    continue;
                }
                wraps += "      - {object: " + w.wrapObject;
                if (w.range[0] > 0 || w.range[1] > 0)
                    wraps += ", range: [" + std::to_string(w.range[0] > 0 ? w.range[0] : -1) + ", " +
                             std::to_string(w.range[1] > 0 ? w.range[1] : -1) + "]";
                wraps += "}\n";
            }
            if (!wraps.empty()) y << "    wraps:\n" << wraps;
        }
    }
    if (holdDefaultPose) {
        // Every coordinate held at its default value: a static posture for an .osim run alone.
        std::string drivers;
        for (const Joint& j : m.joints)
            for (size_t k = 0; k < j.coordinates.size(); ++k) {
                const Coordinate& c = *m.findCoordinate(j.coordinates[k]);
                // A translational coordinate's value is in m, a rotational one's in degrees.
                const bool linear = !(c.motionType == MotionType::Rotational ||
                                      (c.motionType == MotionType::Coupled && turnsARotation(j, c.name)));
                drivers +=
                    "  - {joint: " + j.name + ", coordinate: " + std::to_string(k) + ", angle: {type: constant, " +
                    (linear ? "value: " + num(c.defaultValue) : "value_deg: " + num(c.defaultValue * kDeg)) + "}}\n";
            }
        if (!drivers.empty()) y << "drivers:\n" << drivers;
    }
    // Coordinate actuators: on the joint owning the coordinate, by the coordinate's place in it.
    std::string actuators;
    for (const CoordinateActuator& a : m.coordinateActuators) {
        for (const Joint& j : m.joints)
            for (size_t k = 0; k < j.coordinates.size(); ++k)
                if (j.coordinates[k] == a.coordinate) {
                    actuators += "  - {name: " + a.name + ", joint: " + j.name + ", coordinate: " + std::to_string(k) +
                                 ", optimal_force: " + num(a.optimalForce);
                    for (const auto& [key, v] :
                         {std::make_pair("min_control", a.minControl), std::make_pair("max_control", a.maxControl)})
                        if (std::isfinite(v)) actuators += std::string(", ") + key + ": " + num(v);
                    actuators += "}\n";
                }
    }
    if (!actuators.empty()) y << "actuators:\n" << actuators;
    if (!m.contactForces.empty())
        out.leftOut.push_back(std::to_string(m.contactForces.size()) + " contact forces not mapped");
    out.modelText = y.str();
    try {
        out.description = model::parseModel(out.modelText, m.file + " (as a model description)");
    } catch (const model::ModelError& e) {
        throw OsimMappingError(m.file + ": the mapped model is refused by the model loader: " + e.what());
    }
    return out;
}

}  // namespace fsim::opensim
