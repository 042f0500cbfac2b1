// The `drivers` section: which joint coordinate follows which angle(t), and whether the
// driver's effort is bounded (muscles must then produce the motion).
#include "model/reader/Sections.h"

namespace fsim::model::reader {

namespace {

/// joint and coordinate: an existing coordinate no other driver drives.
void readDrivenCoordinate(const Reader& r, MapReader& m, Driver& d) {
    const Source& src = r.src;
    YAML::Node jn;
    d.jointIndex = r.needJoint(m, jn, d.joint);
    const Joint& j = r.model.joints[static_cast<std::size_t>(d.jointIndex)];
    const int nq = j.coordinateCount();
    if (nq == 0)
        src.fail(jn, m.field("joint"), "joint '" + j.name + "' is " + j.typeName() + " and has no coordinate to drive");
    if (m.has("coordinate")) {
        d.coordinate = coordinateRef(r, j, m.get("coordinate"), m.field("coordinate"));
    }
    for (const Driver& other : r.model.drivers)
        if (other.jointIndex == d.jointIndex && other.coordinate == d.coordinate)
            src.fail(m.line(), m.path(),
                     "coordinate " + std::to_string(d.coordinate) + " of joint '" + j.name +
                         "' is already driven (line " + std::to_string(other.line) + ")");
    for (const CoordinateCoupler& k : r.model.couplers)
        if (k.dependentJoint == d.jointIndex && k.dependentCoordinate == d.coordinate)
            src.fail(m.line(), m.path(),
                     "coordinate " + std::to_string(d.coordinate) + " of joint '" + j.name + "' follows coupler '" +
                         k.name + "' (line " + std::to_string(k.line) + "); drive its independent coordinate instead");
    d.name = static_cast<int>(j.coordinateNames.size()) == nq
                 ? j.coordinateNames[static_cast<std::size_t>(d.coordinate)]
             : nq == 1 ? j.name
                       : j.name + "_" + std::to_string(d.coordinate);
    if (m.has("name")) d.name = name(src, m.get("name"), m.field("name"));
    for (const Driver& other : r.model.drivers)
        if (other.name == d.name)
            src.fail(m.has("name") ? lineOf(m.get("name")) : m.line(), m.field("name"),
                     "duplicate driver name '" + d.name + "'");
}

/// bounded_effort (default: a muscle spans the joint) and eps [N m] (bounded drivers only).
void readEffortBound(const Reader& r, MapReader& m, Driver& d) {
    const Source& src = r.src;
    const Joint& j = r.model.joints[static_cast<std::size_t>(d.jointIndex)];
    d.spannedByMuscle = spannedByMuscle(r.model, d.jointIndex);
    d.boundedEffort = d.spannedByMuscle;
    if (m.has("bounded_effort")) {
        d.boundedEffort = boolean(src, m.get("bounded_effort"), m.field("bounded_effort"));
        if (d.boundedEffort && !d.spannedByMuscle)
            src.fail(m.get("bounded_effort"), m.field("bounded_effort"),
                     "no muscle spans joint '" + j.name +
                         "', so bounding its driver's effort would leave nothing to move it; set "
                         "bounded_effort: false");
    }
    if (m.has("eps")) {
        if (!d.boundedEffort)
            src.fail(m.get("eps"), m.field("eps"), "eps applies only to a driver with bounded_effort: true");
        d.eps = nonNegative(src, m.get("eps"), m.field("eps"), " N m");
    }
}

}  // namespace

void readDrivers(Reader& r, const YAML::Node& n) {
    r.sequence(n, "drivers", false);
    for (std::size_t i = 0; i < n.size(); ++i) {
        MapReader m(r.src, n[i], item("drivers", i));
        Driver d;
        d.line = m.line();
        readDrivenCoordinate(r, m, d);
        const Joint& j = r.model.joints[static_cast<std::size_t>(d.jointIndex)];
        const bool linear = j.motion[static_cast<std::size_t>(d.coordinate)] == MotionType::Translational;
        d.angle = readTimeFunction(r, m.need("angle"), m.field("angle"), linear ? kPlain : kAngleDeg);
        if (const auto& range = j.ranges[static_cast<std::size_t>(d.coordinate)])
            checkDriverInRange(r, d, j, *range, m.get("angle"), m.field("angle"));
        readEffortBound(r, m, d);
        m.finish();
        r.model.drivers.push_back(std::move(d));
    }
}

}  // namespace fsim::model::reader
