// The `actuators` section: coordinate actuators (reserves, residuals), each a generalised force
// optimal_force * control on one joint coordinate.
#include "model/reader/Sections.h"

#include <limits>

namespace fsim::model::reader {

namespace {

/// A control bound: a number, or YAML's .inf / -.inf (OpenSim's unbounded control).
double controlBound(const Source& src, const YAML::Node& n, const std::string& field) {
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (const char* w : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF", "inf", "+inf"})
        if (s == w) return inf;
    for (const char* w : {"-.inf", "-.Inf", "-.INF", "-inf"})
        if (s == w) return -inf;
    return number(src, n, field);
}

/// The coordinate: `joint` with `coordinate` (a name or an index, default 0), or `coordinate`
/// alone naming a planar or custom joint's coordinate, or a one-coordinate joint by its name.
void readActuatedCoordinate(const Reader& r, MapReader& m, CoordinateActuator& a) {
    const Source& src = r.src;
    if (m.has("joint")) {
        YAML::Node jn;
        std::string jointName;
        a.jointIndex = r.needJoint(m, jn, jointName);
        const Joint& j = r.model.joints[static_cast<std::size_t>(a.jointIndex)];
        if (j.coordinateCount() == 0)
            src.fail(jn, m.field("joint"), "joint '" + j.name + "' is " + j.typeName() + " and has no coordinate");
        a.coordinate = m.has("coordinate") ? coordinateRef(r, j, m.get("coordinate"), m.field("coordinate")) : 0;
        return;
    }
    const YAML::Node cn = m.need("coordinate");
    const std::string s = text(src, cn, m.field("coordinate"));
    std::vector<std::string> known;
    for (std::size_t ji = 0; ji < r.model.joints.size(); ++ji) {
        const Joint& j = r.model.joints[ji];
        for (int c = 0; c < static_cast<int>(j.coordinateNames.size()); ++c) {
            known.push_back(j.coordinateNames[static_cast<std::size_t>(c)]);
            if (known.back() == s) a.jointIndex = static_cast<int>(ji), a.coordinate = c;
        }
        if (j.coordinateNames.empty() && j.coordinateCount() == 1) {
            known.push_back(j.name);
            if (j.name == s) a.jointIndex = static_cast<int>(ji), a.coordinate = 0;
        }
    }
    if (a.jointIndex < 0)
        src.fail(cn, m.field("coordinate"),
                 "no coordinate '" + s + "'" + suggestion(s, known) + " (known: " + listNames(known) +
                     "; a coordinate of a joint with several unnamed ones needs `joint` and its index)");
}

}  // namespace

void readActuators(Reader& r, const YAML::Node& n) {
    r.sequence(n, "actuators", false);
    const Source& src = r.src;
    for (std::size_t i = 0; i < n.size(); ++i) {
        MapReader m(src, n[i], item("actuators", i));
        CoordinateActuator a;
        a.line = m.line();
        readActuatedCoordinate(r, m, a);
        const Joint& j = r.model.joints[static_cast<std::size_t>(a.jointIndex)];
        const bool named = static_cast<int>(j.coordinateNames.size()) == j.coordinateCount();
        a.name = (named                      ? j.coordinateNames[static_cast<std::size_t>(a.coordinate)]
                  : j.coordinateCount() == 1 ? j.name
                                             : j.name + "_" + std::to_string(a.coordinate)) +
                 "_reserve";
        if (m.has("name")) a.name = name(src, m.get("name"), m.field("name"));
        for (const CoordinateActuator& other : r.model.actuators)
            if (other.name == a.name)
                src.fail(m.has("name") ? lineOf(m.get("name")) : m.line(), m.field("name"),
                         "duplicate actuator name '" + a.name + "' (line " + std::to_string(other.line) + ")");
        for (const Muscle& mu : r.model.muscles)
            if (mu.parameters.name == a.name)
                src.fail(m.has("name") ? lineOf(m.get("name")) : m.line(), m.field("name"),
                         "actuator name '" + a.name + "' is a muscle's name (line " + std::to_string(mu.line) + ")");
        const bool linear = j.motion[static_cast<std::size_t>(a.coordinate)] == MotionType::Translational;
        a.optimalForce = positive(src, m.need("optimal_force"), m.field("optimal_force"), linear ? " N" : " N m");
        if (m.has("min_control")) a.minControl = controlBound(src, m.get("min_control"), m.field("min_control"));
        if (m.has("max_control")) a.maxControl = controlBound(src, m.get("max_control"), m.field("max_control"));
        if (!(a.minControl <= a.maxControl) || a.minControl == std::numeric_limits<double>::infinity() ||
            a.maxControl == -std::numeric_limits<double>::infinity())
            src.fail(m.has("min_control") ? m.get("min_control") : m.get("max_control"),
                     m.field(m.has("min_control") ? "min_control" : "max_control"),
                     "needs min_control <= max_control (got [" + fmt(a.minControl) + ", " + fmt(a.maxControl) +
                         "]), neither bound infinite on its wrong side");
        m.finish();
        r.model.actuators.push_back(std::move(a));
    }
}

}  // namespace fsim::model::reader
