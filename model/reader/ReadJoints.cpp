// The `joints` section: type, parent and child, joint frames, initial angles and speeds, and
// coordinate ranges.
#include "model/reader/Sections.h"

namespace fsim::model::reader {

namespace {

/// |cos| allowed between a joint axis and its reference (about 0.006 degrees off 90).
constexpr double kPerpendicularTolerance = 1e-4;

/// parent_frame / child_frame: location, axis (z) and reference (x, made exactly orthogonal).
JointFrame jointFrame(const Source& src, MapReader& parentMap, const std::string& key, const Body* body) {
    JointFrame f;
    if (!parentMap.has(key)) return f;
    MapReader m(src, parentMap.get(key), parentMap.field(key));
    if (m.has("location")) f.location = location(src, m.get("location"), m.field("location"), body);
    if (m.has("axis")) f.axis = direction(src, m.get("axis"), m.field("axis"));
    if (m.has("reference")) {
        f.reference = direction(src, m.get("reference"), m.field("reference"));
        const double c = dot(f.reference, f.axis);
        if (std::fabs(c) > kPerpendicularTolerance)
            src.fail(m.get("reference"), m.field("reference"),
                     "must be perpendicular to axis (cosine of the angle between them is " + fmt(c) + ")");
    } else {
        // Default: body x, or body y when the axis is within ~25 degrees of x.
        const Vec3 e = std::fabs(f.axis[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        f.reference = e;
    }
    // Exact orthonormality (removes round-off of the user's numbers).
    f.reference = minus(f.reference, scaled(f.axis, dot(f.reference, f.axis)));
    f.reference = scaled(f.reference, 1.0 / norm(f.reference));
    m.finish();
    return f;
}

/// One angle per coordinate (a number for one coordinate, else a list) [deg], stored in rad.
std::vector<double> angles(const Source& src, const YAML::Node& n, const std::string& field, int count,
                           const char* what) {
    std::vector<double> v;
    if (n.IsSequence()) {
        v = numberList(src, n, field);
    } else {
        v.push_back(number(src, n, field));
    }
    if (static_cast<int>(v.size()) != count)
        src.fail(n, field,
                 "this joint has " + std::to_string(count) + " coordinate" + (count == 1 ? "" : "s") +
                     ", so it needs " + std::to_string(count) + " " + what + (count == 1 ? "" : " (a list)") +
                     ", got " + std::to_string(v.size()));
    for (double& x : v) x *= kDeg;
    return v;
}

/// One coordinate's `[lo, hi]` in degrees: finite, lo < hi; stored in radians.
CoordinateRange coordinateRange(const Source& src, const YAML::Node& n, const std::string& field) {
    if (!n.IsSequence() || n.size() != 2 || n[0].IsSequence() || n[1].IsSequence())
        src.fail(n, field,
                 "expected a range [lo, hi] of 2 numbers (deg), got " +
                     (n.IsSequence() ? "a list of " + std::to_string(n.size()) : describe(n)));
    const double lo = number(src, n[0], item(field, 0));
    const double hi = number(src, n[1], item(field, 1));
    if (!(lo < hi))
        src.fail(n, field,
                 "the lower end of a range must be below its upper end, got [" + fmt(lo) + ", " + fmt(hi) + "] deg");
    return {lo * kDeg, hi * kDeg, lineOf(n)};
}

/// `range_deg`: `[lo, hi]` for a one-coordinate joint, else one `[lo, hi]` (or `~`, no range)
/// per coordinate; `[[lo, hi]]` is accepted for one coordinate too.
std::vector<std::optional<CoordinateRange>> coordinateRanges(const Source& src, const YAML::Node& n,
                                                             const std::string& field, int nq,
                                                             const std::string& typeWord) {
    if (nq == 0) src.fail(n, field, "a " + typeWord + " joint has no coordinates");
    std::vector<std::optional<CoordinateRange>> out(static_cast<std::size_t>(nq));
    if (nq == 1 && !(n.IsSequence() && n.size() == 1 && (n[0].IsSequence() || n[0].IsNull()))) {
        out[0] = coordinateRange(src, n, field);
        return out;
    }
    const std::string shape = nq == 1 ? "[lo, hi]"
                                      : "a list of " + std::to_string(nq) +
                                            " ranges [[lo, hi], ...] (one per "
                                            "coordinate, ~ for one without a range)";
    if (!n.IsSequence() || static_cast<int>(n.size()) != nq)
        src.fail(n, field,
                 "this joint has " + std::to_string(nq) + " coordinates, so range_deg needs " + shape + ", got " +
                     (n.IsSequence() ? "a list of " + std::to_string(n.size()) : describe(n)));
    for (std::size_t c = 0; c < n.size(); ++c) {
        if (n[c].IsNull()) continue;
        if (!n[c].IsSequence())
            src.fail(n, field,
                     "this joint has " + std::to_string(nq) + " coordinates, so range_deg needs " + shape +
                         ", got a list of numbers");
        out[c] = coordinateRange(src, n[c], item(field, c));
    }
    return out;
}

/// type, parent and child. `fixed` is a weld whose parent is ground (and may be omitted).
void readTypeAndBodies(Reader& r, MapReader& m, Joint& j) {
    const Source& src = r.src;
    const YAML::Node typeNode = m.need("type");
    j.type = choice<JointType>(src, typeNode, m.field("type"),
                               {{"fixed", JointType::Weld},
                                {"revolute", JointType::Revolute},
                                {"spherical", JointType::Spherical},
                                {"universal", JointType::Universal},
                                {"planar", JointType::Planar},
                                {"custom", JointType::Custom},
                                {"weld", JointType::Weld}},
                               "joint type");
    j.fixed = typeNode.Scalar() == "fixed";
    const bool fixed = j.fixed;
    if (fixed && !m.has("parent")) {
        j.parentIndex = kGround;
    } else {
        j.parentIndex = r.bodyRef(m.need("parent"), m.field("parent"), true);
    }
    if (fixed && j.parentIndex != kGround)
        src.fail(m.get("parent"), m.field("parent"),
                 "a 'fixed' joint attaches a body to ground; use type 'weld' to attach it to "
                 "another body");
    j.childIndex = r.bodyRef(m.need("child"), m.field("child"), false);
    j.parent = j.parentIndex == kGround ? "ground" : r.model.bodies[j.parentIndex].name;
    j.child = r.model.bodies[static_cast<std::size_t>(j.childIndex)].name;
    if (j.parentIndex == j.childIndex)
        src.fail(m.get("child"), m.field("child"), "parent and child are the same body '" + j.child + "'");
}

/// initial_angle_deg, initial_speed_deg_s and range_deg, one entry per coordinate.
void readCoordinates(const Source& src, MapReader& m, Joint& j, const std::string& typeWord) {
    const int nq = coordinateCount(j.type);
    j.motion.assign(static_cast<std::size_t>(nq), MotionType::Rotational);
    j.initialAngles.assign(static_cast<std::size_t>(nq), 0.0);
    j.initialRates.assign(static_cast<std::size_t>(nq), 0.0);
    for (const char* key : {"initial_angle_deg", "initial_speed_deg_s"}) {
        if (!m.has(key)) continue;
        if (nq == 0) src.fail(m.get(key), m.field(key), "a " + typeWord + " joint has no coordinates");
        const bool isAngle = std::string(key) == "initial_angle_deg";
        (isAngle ? j.initialAngles : j.initialRates) =
            angles(src, m.get(key), m.field(key), nq, isAngle ? "angles" : "speeds");
    }
    j.ranges.assign(static_cast<std::size_t>(nq), std::nullopt);
    if (m.has("range_deg")) j.ranges = coordinateRanges(src, m.get("range_deg"), m.field("range_deg"), nq, typeWord);
}

}  // namespace

void readJoints(Reader& r, const YAML::Node& n) {
    const Source& src = r.src;
    r.sequence(n, "joints", true);
    for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string path = item("joints", i);
        MapReader m(src, n[i], path);
        Joint j;
        j.line = m.line();
        j.name = name(src, m.need("name"), m.field("name"));
        if (r.model.findJoint(j.name) >= 0)
            src.fail(m.get("name"), m.field("name"), "duplicate joint name '" + j.name + "'");
        readTypeAndBodies(r, m, j);
        j.inParent = jointFrame(src, m, "parent_frame", r.bodyPtr(j.parentIndex));
        j.inChild = jointFrame(src, m, "child_frame", r.bodyPtr(j.childIndex));
        if (j.type == JointType::Planar || j.type == JointType::Custom) readNamedCoordinates(r, m, j);
        else readCoordinates(src, m, j, j.typeName());
        if (j.type == JointType::Custom) readCustomTransform(r, m, j);
        m.finish();
        r.model.joints.push_back(std::move(j));
    }
}

}  // namespace fsim::model::reader
