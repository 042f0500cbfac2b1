// Planar and custom joints: their named coordinates (rotational or translational), a custom
// joint's transform axes with their functions, and the `couplers` section.
#include "model/reader/Sections.h"

#include <cmath>

namespace fsim::model::reader {

namespace {

/// The keys of one coordinate's values in its unit.
struct CoordinateKeys {
    const char* initial;
    const char* speed;
    const char* range;
    double scale;  ///< file value * scale = stored value
    const char* unit;
};
constexpr CoordinateKeys kRotationalKeys{"initial_deg", "speed_deg_s", "range_deg", kDeg, "deg"};
constexpr CoordinateKeys kTranslationalKeys{"initial_m", "speed_m_s", "range_m", 1.0, "m"};

/// One entry of a joint's `coordinates`; `fixedMotion` is set for a planar joint (its coordinates'
/// kinds are the joint's).
void readCoordinateEntry(Reader& r, const YAML::Node& n, const std::string& path, Joint& j, std::size_t c,
                         const MotionType* fixedMotion) {
    const Source& src = r.src;
    MapReader m(src, n, path);
    const std::string cname = name(src, m.need("name"), m.field("name"));
    for (const Joint& other : r.model.joints)
        for (const std::string& o : other.coordinateNames)
            if (o == cname)
                src.fail(m.get("name"), m.field("name"),
                         "coordinate name '" + cname + "' is already used by joint '" + other.name + "'");
    for (std::size_t k = 0; k < c; ++k)
        if (j.coordinateNames[k] == cname)
            src.fail(m.get("name"), m.field("name"), "duplicate coordinate name '" + cname + "'");
    MotionType motion = fixedMotion ? *fixedMotion : MotionType::Rotational;
    if (m.has("motion")) {
        const MotionType given = choice<MotionType>(
            src, m.get("motion"), m.field("motion"),
            {{"rotational", MotionType::Rotational}, {"translational", MotionType::Translational}}, "motion");
        if (fixedMotion && given != *fixedMotion)
            src.fail(m.get("motion"), m.field("motion"),
                     "coordinate " + std::to_string(c) + " of a planar joint is " + toString(*fixedMotion));
        motion = given;
    }
    const CoordinateKeys& k = motion == MotionType::Rotational ? kRotationalKeys : kTranslationalKeys;
    const CoordinateKeys& wrong = motion == MotionType::Rotational ? kTranslationalKeys : kRotationalKeys;
    for (const char* key : {wrong.initial, wrong.speed, wrong.range})
        if (m.has(key))
            src.fail(m.get(key), m.field(key),
                     std::string("a ") + toString(motion) + " coordinate is written in " + k.unit + ": use '" +
                         (key == wrong.initial ? k.initial
                          : key == wrong.speed ? k.speed
                                               : k.range) +
                         "'");
    j.coordinateNames.push_back(cname);
    j.motion.push_back(motion);
    j.initialAngles.push_back(m.has(k.initial) ? number(src, m.get(k.initial), m.field(k.initial)) * k.scale : 0.0);
    j.initialRates.push_back(m.has(k.speed) ? number(src, m.get(k.speed), m.field(k.speed)) * k.scale : 0.0);
    std::optional<CoordinateRange> range;
    if (m.has(k.range)) {
        const YAML::Node rn = m.get(k.range);
        const std::vector<double> v = numberList(src, rn, m.field(k.range));
        if (v.size() != 2)
            src.fail(rn, m.field(k.range), "expected a range [lo, hi] of 2 numbers (" + std::string(k.unit) + ")");
        if (!(v[0] < v[1]))
            src.fail(rn, m.field(k.range),
                     "the lower end of a range must be below its upper end, got [" + fmt(v[0]) + ", " + fmt(v[1]) +
                         "] " + k.unit);
        range = CoordinateRange{v[0] * k.scale, v[1] * k.scale, lineOf(rn)};
    }
    j.ranges.push_back(range);
    m.finish();
}

/// One axis of `rotations` or `translations`.
TransformAxis readAxis(Reader& r, const YAML::Node& n, const std::string& path, const Joint& j) {
    const Source& src = r.src;
    MapReader m(src, n, path);
    TransformAxis a;
    a.line = m.line();
    a.axis = direction(src, m.need("axis"), m.field("axis"));
    if (m.has("coordinate")) {
        a.coordinate = coordinateRef(r, j, m.get("coordinate"), m.field("coordinate"));
        if (m.has("function")) {
            a.function = readCoordinateFunction(r, m.get("function"), m.field("function"));
            if (a.function.isConstant())
                src.fail(m.get("function"), m.field("function"),
                         "a constant function does not follow coordinate '" +
                             j.coordinateNames[static_cast<std::size_t>(a.coordinate)] + "'; leave `coordinate` out");
        }
    } else {
        a.function = readCoordinateFunction(r, m.need("function"), m.field("function"));
        if (!a.function.isConstant())
            src.fail(m.get("function"), m.field("function"),
                     "an axis without a coordinate must have a constant function, got " + a.function.describe());
    }
    m.finish();
    return a;
}

std::vector<TransformAxis> readAxes(Reader& r, MapReader& m, const char* key, const Joint& j) {
    std::vector<TransformAxis> out;
    if (!m.has(key)) return out;
    const YAML::Node n = r.sequence(m.get(key), m.field(key), false);
    if (n.size() > 3)
        r.src.fail(n, m.field(key), "at most 3 " + std::string(key) + ", got " + std::to_string(n.size()));
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(readAxis(r, n[i], item(m.field(key), i), j));
    // Independent axes, so that each motion has one set of speeds (Simbody's function-based
    // mobilizer needs it): |a1 x a2| and the triple product away from zero.
    auto cross = [](const Vec3& a, const Vec3& b) {
        return Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    };
    for (std::size_t i = 0; i < out.size(); ++i)
        for (std::size_t k = 0; k < i; ++k)
            if (norm(cross(out[i].axis, out[k].axis)) < 1e-6)
                r.src.fail(out[i].line, item(m.field(key), i),
                           "axis is parallel to " + std::string(key) + "[" + std::to_string(k) + "]");
    if (out.size() == 3 && std::fabs(dot(cross(out[0].axis, out[1].axis), out[2].axis)) < 1e-6)
        r.src.fail(out[2].line, item(m.field(key), 2), "the three axes lie in one plane");
    return out;
}

}  // namespace

int coordinateRef(const Reader& r, const Joint& j, const YAML::Node& n, const std::string& field) {
    const int nq = j.coordinateCount();
    if (nq == 0) r.src.fail(n, field, "joint '" + j.name + "' has no coordinates");
    const std::string s = text(r.src, n, field);
    for (int c = 0; c < static_cast<int>(j.coordinateNames.size()); ++c)
        if (j.coordinateNames[static_cast<std::size_t>(c)] == s) return c;
    const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
    if (!digits) {
        std::vector<std::string> names = j.coordinateNames;
        r.src.fail(n, field,
                   "joint '" + j.name + "' has no coordinate '" + s + "'" + suggestion(s, names) +
                       " (known: " + (names.empty() ? "0.." + std::to_string(nq - 1) : listNames(names)) + ")");
    }
    const int c = integer(r.src, n, field);
    if (c < 0 || c >= nq)
        r.src.fail(
            n, field,
            "joint '" + j.name + "' has coordinates 0.." + std::to_string(nq - 1) + ", got " + std::to_string(c));
    return c;
}

CoordinateFunction readCoordinateFunction(const Reader& r, const YAML::Node& n, const std::string& field) {
    const Source& src = r.src;
    MapReader m(src, n, field);
    using K = CoordinateFunction::Kind;
    const K kind = choice<K>(src, m.need("type"), m.field("type"),
                             {{"constant", K::Constant},
                              {"linear", K::Linear},
                              {"polynomial", K::Polynomial},
                              {"simm_spline", K::SimmSpline},
                              {"natural_cubic_spline", K::NaturalCubicSpline},
                              {"multiplier", K::Multiplier}},
                             "function type");
    CoordinateFunction f;
    switch (kind) {
        case K::Constant:
            f = CoordinateFunction::constant(number(src, m.need("value"), m.field("value")));
            break;
        case K::Linear:
            f = CoordinateFunction::linear(
                number(src, m.need("slope"), m.field("slope")),
                m.has("intercept") ? number(src, m.get("intercept"), m.field("intercept")) : 0.0);
            break;
        case K::Polynomial: {
            const std::vector<double> c = numberList(src, m.need("coefficients"), m.field("coefficients"));
            if (c.empty()) src.fail(m.get("coefficients"), m.field("coefficients"), "needs at least one coefficient");
            f = CoordinateFunction::polynomial(c);
            break;
        }
        case K::SimmSpline:
        case K::NaturalCubicSpline: {
            const std::vector<double> x = numberList(src, m.need("x"), m.field("x"));
            const std::vector<double> y = numberList(src, m.need("y"), m.field("y"));
            if (x.size() != y.size())
                src.fail(m.get("y"), m.field("y"),
                         "has " + std::to_string(y.size()) + " values for " + std::to_string(x.size()) + " x values");
            if (x.size() < 2) src.fail(m.get("x"), m.field("x"), "a spline needs at least 2 points");
            for (std::size_t i = 1; i < x.size(); ++i)
                if (!(x[i] > x[i - 1]))
                    src.fail(m.get("x")[i], item(m.field("x"), i),
                             "x values must increase strictly (" + fmt(x[i - 1]) + " then " + fmt(x[i]) + ")");
            f = kind == K::SimmSpline ? CoordinateFunction::simmSpline(x, y)
                                      : CoordinateFunction::naturalCubicSpline(x, y);
            break;
        }
        case K::Multiplier:
            f = CoordinateFunction::multiplier(readCoordinateFunction(r, m.need("function"), m.field("function")),
                                               number(src, m.need("scale"), m.field("scale")));
            break;
    }
    m.finish();
    return f;
}

void readNamedCoordinates(Reader& r, MapReader& m, Joint& j) {
    const Source& src = r.src;
    if (j.type == JointType::Planar) {
        const MotionType kinds[3] = {MotionType::Rotational, MotionType::Translational, MotionType::Translational};
        if (!m.has("coordinates")) {
            j.motion.assign(kinds, kinds + 3);
            j.initialAngles.assign(3, 0.0);
            j.initialRates.assign(3, 0.0);
            j.ranges.assign(3, std::nullopt);
            return;
        }
        const YAML::Node n = r.sequence(m.get("coordinates"), m.field("coordinates"), true);
        if (n.size() != 3)
            src.fail(n, m.field("coordinates"),
                     "a planar joint has 3 coordinates (rotation, x, y), got " + std::to_string(n.size()));
        for (std::size_t c = 0; c < 3; ++c)
            readCoordinateEntry(r, n[c], item(m.field("coordinates"), c), j, c, &kinds[c]);
        return;
    }
    const YAML::Node n = r.sequence(m.need("coordinates"), m.field("coordinates"), false);
    if (n.size() > 6)
        src.fail(n, m.field("coordinates"),
                 "a custom joint has at most 6 coordinates, got " + std::to_string(n.size()));
    for (std::size_t c = 0; c < n.size(); ++c)
        readCoordinateEntry(r, n[c], item(m.field("coordinates"), c), j, c, nullptr);
}

void readCustomTransform(Reader& r, MapReader& m, Joint& j) {
    j.transform.rotations = readAxes(r, m, "rotations", j);
    j.transform.translations = readAxes(r, m, "translations", j);
    // Every coordinate moves something; a translational one only along translations, a rotational
    // one at least one rotation (or any axis: OpenSim couples translations to angles).
    for (int c = 0; c < j.coordinateCount(); ++c) {
        bool used = false;
        for (const auto* list : {&j.transform.rotations, &j.transform.translations})
            for (const TransformAxis& a : *list) used = used || a.coordinate == c;
        if (!used)
            r.src.fail(m.line(), m.field("coordinates") + "[" + std::to_string(c) + "]",
                       "coordinate '" + j.coordinateNames[static_cast<std::size_t>(c)] +
                           "' moves no axis of the joint's rotations or translations");
        if (j.motion[static_cast<std::size_t>(c)] == MotionType::Translational)
            for (const TransformAxis& a : j.transform.rotations)
                if (a.coordinate == c)
                    r.src.fail(a.line, m.field("rotations"),
                               "translational coordinate '" + j.coordinateNames[static_cast<std::size_t>(c)] +
                                   "' cannot turn a rotation axis");
    }
}

void readCouplers(Reader& r, const YAML::Node& n) {
    const Source& src = r.src;
    r.sequence(n, "couplers", false);
    for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string path = item("couplers", i);
        MapReader m(src, n[i], path);
        CoordinateCoupler k;
        k.line = m.line();
        k.name = name(src, m.need("name"), m.field("name"));
        for (const CoordinateCoupler& o : r.model.couplers)
            if (o.name == k.name) src.fail(m.get("name"), m.field("name"), "duplicate coupler name '" + k.name + "'");
        auto side = [&](const char* key, int& joint, int& coordinate) {
            MapReader s(src, m.need(key), m.field(key));
            YAML::Node jn;
            std::string jname;
            joint = r.needJoint(s, jn, jname);
            const Joint& j = r.model.joints[static_cast<std::size_t>(joint)];
            if (std::find(r.model.graph.closureJoints.begin(), r.model.graph.closureJoints.end(), joint) !=
                r.model.graph.closureJoints.end())
                src.fail(jn, s.field("joint"), "joint '" + j.name + "' closes a loop; a coupler needs tree joints");
            coordinate = coordinateRef(r, j, s.need("coordinate"), s.field("coordinate"));
            s.finish();
        };
        side("dependent", k.dependentJoint, k.dependentCoordinate);
        side("independent", k.independentJoint, k.independentCoordinate);
        if (k.dependentJoint == k.independentJoint && k.dependentCoordinate == k.independentCoordinate)
            src.fail(m.get("independent"), m.field("independent"), "is the dependent coordinate itself");
        for (const CoordinateCoupler& o : r.model.couplers)
            if (o.dependentJoint == k.dependentJoint && o.dependentCoordinate == k.dependentCoordinate)
                src.fail(
                    m.get("dependent"), m.field("dependent"),
                    "this coordinate already follows coupler '" + o.name + "' (line " + std::to_string(o.line) + ")");
        for (const CoordinateCoupler& o : r.model.couplers)
            if ((o.dependentJoint == k.independentJoint && o.dependentCoordinate == k.independentCoordinate) ||
                (k.dependentJoint == o.independentJoint && k.dependentCoordinate == o.independentCoordinate))
                src.fail(m.line(), path,
                         "chains with coupler '" + o.name + "' (line " + std::to_string(o.line) +
                             "): a coupler's coordinates must not be another coupler's dependent or its independent");
        k.function = readCoordinateFunction(r, m.need("function"), m.field("function"));
        m.finish();
        r.model.couplers.push_back(std::move(k));
    }
}

}  // namespace fsim::model::reader
