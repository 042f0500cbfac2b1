// The `wrap_objects` section (cylinders, spheres, ellipsoids fixed on bodies) and a muscle's
// `wraps` list (which surfaces its path may wrap over, with an optional range of path points).
#include "model/reader/Sections.h"

#include <cctype>
#include <cmath>

namespace fsim::model::reader {

namespace {

/// R = Rx(a) Ry(b) Rz(c), body-fixed X-Y-Z angles [rad].
Mat33 rotationXYZ(const Vec3& a) {
    const double ca = std::cos(a[0]), sa = std::sin(a[0]), cb = std::cos(a[1]), sb = std::sin(a[1]),
                 cc = std::cos(a[2]), sc = std::sin(a[2]);
    return {{{cb * cc, -cb * sc, sb},
             {sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb},
             {-ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb}}};
}

/// all, +x, -x, +y, -y, +z, -z (x alone means +x).
void readQuadrant(const Source& src, const YAML::Node& n, const std::string& field, WrapObject& w) {
    const std::string t = text(src, n, field);
    if (t == "all") return;
    std::string axis = t;
    int sign = +1;
    if (t.size() == 2 && (t[0] == '+' || t[0] == '-')) {
        sign = t[0] == '-' ? -1 : +1;
        axis = t.substr(1);
    }
    if (axis != "x" && axis != "y" && axis != "z")
        src.fail(n, field, "unknown quadrant '" + t + "' (known: all, +x, -x, +y, -y, +z, -z)");
    w.quadrantAxis = axis[0] - 'x';
    w.quadrantSign = sign;
    if (w.type == WrapType::Cylinder && w.quadrantAxis == 2)
        src.fail(n, field, "quadrant '" + t + "' is along the cylinder's own axis (use all, +x, -x, +y or -y)");
}

}  // namespace

void readWrapObjects(Reader& r, const YAML::Node& n) {
    const Source& src = r.src;
    r.sequence(n, "wrap_objects", false);
    for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string path = item("wrap_objects", i);
        MapReader m(src, n[i], path);
        WrapObject w;
        w.line = m.line();
        w.name = name(src, m.need("name"), m.field("name"));
        if (r.model.findWrapObject(w.name) >= 0)
            src.fail(m.get("name"), m.field("name"), "duplicate wrap object name '" + w.name + "'");
        w.type = choice<WrapType>(
            src, m.need("type"), m.field("type"),
            {{"cylinder", WrapType::Cylinder}, {"sphere", WrapType::Sphere}, {"ellipsoid", WrapType::Ellipsoid}},
            "wrap object type");
        w.bodyIndex = r.bodyRef(m.need("body"), m.field("body"), true);
        w.body = w.bodyIndex == kGround ? "ground" : r.model.bodies[w.bodyIndex].name;
        if (m.has("translation")) w.translation = vec3(src, m.get("translation"), m.field("translation"));
        if (m.has("orientation_deg")) {
            w.orientation = scaled(vec3(src, m.get("orientation_deg"), m.field("orientation_deg")), kDeg);
            w.rotation = rotationXYZ(w.orientation);
        }
        if (w.type == WrapType::Ellipsoid) {
            const YAML::Node d = m.need("dimensions");
            w.dimensions = vec3(src, d, m.field("dimensions"));
            for (double x : w.dimensions)
                if (!(x > 0))
                    src.fail(d, m.field("dimensions"), "every semi-axis must be positive, got " + fmt(x) + " m");
        } else {
            w.radius = positive(src, m.need("radius"), m.field("radius"), " m");
            if (w.type == WrapType::Cylinder) w.length = positive(src, m.need("length"), m.field("length"), " m");
        }
        if (m.has("quadrant")) readQuadrant(src, m.get("quadrant"), m.field("quadrant"), w);
        m.finish();
        r.model.wrapObjects.push_back(std::move(w));
    }
}

void readMuscleWraps(const Reader& r, const YAML::Node& n, const std::string& field, Muscle& mu) {
    const Source& src = r.src;
    r.sequence(n, field, false);
    const int nPoints = static_cast<int>(mu.path.size());
    for (std::size_t k = 0; k < n.size(); ++k) {
        const std::string wp = item(field, k);
        MapReader q(src, n[k], wp);
        MuscleWrap w;
        w.line = q.line();
        const YAML::Node on = q.need("object");
        w.object = name(src, on, q.field("object"));
        w.objectIndex = r.model.findWrapObject(w.object);
        if (w.objectIndex < 0) {
            std::vector<std::string> names;
            for (const WrapObject& o : r.model.wrapObjects) names.push_back(o.name);
            src.fail(on, q.field("object"),
                     "unknown wrap object '" + w.object + "'" + suggestion(w.object, names) +
                         " (known: " + listNames(names) + ")");
        }
        for (const MuscleWrap& prev : mu.wraps)
            if (prev.objectIndex == w.objectIndex)
                src.fail(on, q.field("object"), "the path already wraps over '" + w.object + "'");
        if (q.has("range")) {
            const YAML::Node rn = q.get("range");
            if (!rn.IsSequence() || rn.size() != 2)
                src.fail(rn, q.field("range"), "expected [first, last] path point numbers, got " + describe(rn));
            w.rangeBegin = integer(src, rn[0], q.field("range") + "[0]");
            w.rangeEnd = integer(src, rn[1], q.field("range") + "[1]");
            for (int v : {w.rangeBegin, w.rangeEnd})
                if (v == 0 || v < -1 || v > nPoints)
                    src.fail(rn, q.field("range"),
                             "path point numbers run from 1 to " + std::to_string(nPoints) +
                                 " (-1: the first / the last point), got " + std::to_string(v));
            if (w.rangeBegin > 0 && w.rangeEnd > 0 && w.rangeBegin >= w.rangeEnd)
                src.fail(rn, q.field("range"),
                         "the first point must come before the last, got [" + std::to_string(w.rangeBegin) + ", " +
                             std::to_string(w.rangeEnd) + "]");
        }
        q.finish();
        mu.wraps.push_back(std::move(w));
    }
}

}  // namespace fsim::model::reader
