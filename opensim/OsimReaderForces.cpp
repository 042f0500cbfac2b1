// The .osim reader: muscles and their paths, coordinate actuators, wrap objects, contact.
#include "opensim/OsimReaderImpl.h"

#include <cmath>
#include <cstring>

namespace fsim::opensim::detail {

namespace {
constexpr double kPi = 3.14159265358979323846;

bool oneOf(const std::string& s, std::initializer_list<const char*> names) {
    for (const char* n : names)
        if (s == n) return true;
    return false;
}
}  // namespace

void ModelReader::readWrapObjects(pugi::xml_node set, const std::string& body) {
    const Xml& x = m_xml;
    for (pugi::xml_node w : x.objectsOf(set)) {
        const std::string tag = w.name();
        WrapObject o;
        o.name = w.attribute("name").value();
        o.line = x.lineOf(w);
        o.body = body;
        if (tag == "WrapCylinder") o.kind = WrapKind::Cylinder;
        else if (tag == "WrapSphere") o.kind = WrapKind::Sphere;
        else if (tag == "WrapEllipsoid") o.kind = WrapKind::Ellipsoid;
        else x.fail(w, "unknown wrap object type (known: WrapCylinder, WrapSphere, WrapEllipsoid)");
        if (m_model.findWrapObject(o.name)) x.fail(w, "a second wrap object named '" + o.name + "'");
        x.checkChildren(w,
                        {"xyz_body_rotation", "translation", "active", "quadrant", "radius", "length", "dimensions"});
        o.offset = {x.vec3(w, "translation", {0, 0, 0}), x.vec3(w, "xyz_body_rotation", {0, 0, 0})};
        o.active = x.boolean(w, "active", true);
        const std::string q = Xml::text(w, "quadrant");
        o.quadrant = q.empty() ? "all" : q;
        if (!oneOf(o.quadrant, {"all", "x", "+x", "-x", "y", "+y", "-y", "z", "+z", "-z"}))
            x.failField(w, "quadrant", "'" + o.quadrant + "' is not all, +x, -x, +y, -y, +z or -z");
        if (o.kind == WrapKind::Ellipsoid) {
            o.dimensions = x.vec3(w, "dimensions");
            for (double d : o.dimensions)
                if (!(d > 0)) x.failField(w, "dimensions", "must all be positive");
        } else {
            o.radius = x.number(w, "radius");
            if (!(o.radius > 0)) x.failField(w, "radius", "must be positive");
            if (o.kind == WrapKind::Cylinder) {
                o.length = x.number(w, "length", 1.0);
                if (!(o.length > 0)) x.failField(w, "length", "must be positive");
                if (o.quadrant.find('z') != std::string::npos)
                    x.failField(w, "quadrant", "of a cylinder cannot be along its own axis z");
            }
        }
        m_model.wrapObjects.push_back(o);
    }
}

void ModelReader::readForce(pugi::xml_node f) {
    const Xml& x = m_xml;
    const std::string tag = f.name();
    if (tag == "Thelen2003Muscle" || tag == "DeGrooteFregly2016Muscle") return readMuscle(f);
    if (tag == "CoordinateActuator") {
        x.checkChildren(f, {"coordinate", "optimal_force", "min_control", "max_control", "isDisabled", "appliesForce"});
        CoordinateActuator a;
        a.name = f.attribute("name").value();
        a.line = x.lineOf(f);
        a.coordinate = needCoordinate(f, Xml::text(f, "coordinate"));
        a.optimalForce = x.number(f, "optimal_force", 1.0);
        a.minControl = x.control(f, "min_control", -INFINITY);
        a.maxControl = x.control(f, "max_control", INFINITY);
        if (!(a.optimalForce > 0)) x.failField(f, "optimal_force", "must be positive");
        if (a.minControl > a.maxControl) x.fail(f, "min_control is above max_control");
        if (!x.boolean(f, "isDisabled", false) && x.boolean(f, "appliesForce", true))
            m_model.coordinateActuators.push_back(a);
        return;
    }
    if (tag == "SmoothSphereHalfSpaceForce") {
        static const char* const kNumbers[] = {"stiffness",
                                               "dissipation",
                                               "static_friction",
                                               "dynamic_friction",
                                               "viscous_friction",
                                               "transition_velocity",
                                               "derivative_smoothing",
                                               "hertz_smoothing",
                                               "hunt_crossley_smoothing",
                                               "constant_contact_force"};
        x.checkChildren(
            f, {"socket_sphere", "socket_half_space", "stiffness", "dissipation", "static_friction", "dynamic_friction",
                "viscous_friction", "transition_velocity", "derivative_smoothing", "hertz_smoothing",
                "hunt_crossley_smoothing", "constant_contact_force", "isDisabled", "appliesForce"});
        ContactForce c;
        c.name = f.attribute("name").value();
        c.line = x.lineOf(f);
        c.sphere = lastPathComponent(Xml::text(f, "socket_sphere"));
        c.halfSpace = lastPathComponent(Xml::text(f, "socket_half_space"));
        auto find = [&](const std::string& n, const char* kind) {
            for (const ContactGeometry& g : m_model.contactGeometry)
                if (g.name == n && g.kind == kind) return;
            x.fail(f, std::string(kind) + " '" + n + "' does not exist in the ContactGeometrySet");
        };
        find(c.sphere, "ContactSphere");
        find(c.halfSpace, "ContactHalfSpace");
        for (const char* k : kNumbers)
            if (f.child(k)) c.properties[k] = x.number(f, k);
        if (!x.boolean(f, "isDisabled", false) && x.boolean(f, "appliesForce", true))
            m_model.contactForces.push_back(c);
        return;
    }
    x.fail(f,
           "unknown force type (known: Thelen2003Muscle, DeGrooteFregly2016Muscle, CoordinateActuator, "
           "SmoothSphereHalfSpaceForce)");
}

void ModelReader::readMuscle(pugi::xml_node mn) {
    const Xml& x = m_xml;
    const bool thelen = std::string(mn.name()) == "Thelen2003Muscle";
    static const std::initializer_list<const char*> kThelenNumbers = {"min_control",
                                                                      "max_control",
                                                                      "optimal_force",
                                                                      "max_contraction_velocity",
                                                                      "activation_time_constant",
                                                                      "deactivation_time_constant",
                                                                      "FmaxTendonStrain",
                                                                      "FmaxMuscleStrain",
                                                                      "KshapeActive",
                                                                      "KshapePassive",
                                                                      "Af",
                                                                      "Flen",
                                                                      "minimum_activation",
                                                                      "fv_linear_extrap_threshold",
                                                                      "maximum_pennation_angle",
                                                                      "default_activation",
                                                                      "default_fiber_length",
                                                                      "activation1",
                                                                      "activation2"};
    static const std::initializer_list<const char*> kDeGrooteNumbers = {"min_control",
                                                                        "max_control",
                                                                        "optimal_force",
                                                                        "max_contraction_velocity",
                                                                        "activation_time_constant",
                                                                        "deactivation_time_constant",
                                                                        "default_activation",
                                                                        "default_normalized_tendon_force",
                                                                        "active_force_width_scale",
                                                                        "fiber_damping",
                                                                        "tendon_strain_at_one_norm_force",
                                                                        "passive_fiber_strain_at_one_norm_force"};
    static const std::initializer_list<const char*> kFlags = {"isDisabled", "appliesForce", "ignore_tendon_compliance",
                                                              "ignore_activation_dynamics",
                                                              "ignore_passive_fiber_force"};
    const auto& numbers = thelen ? kThelenNumbers : kDeGrooteNumbers;
    Muscle m;
    m.name = mn.attribute("name").value();
    m.line = x.lineOf(mn);
    m.model = thelen ? MuscleModel::Thelen2003 : MuscleModel::DeGrooteFregly2016;
    for (const Muscle& o : m_model.muscles)
        if (o.name == m.name) x.fail(mn, "a second muscle named '" + m.name + "'");
    for (pugi::xml_node c = mn.first_child(); c; c = c.next_sibling()) {
        if (c.type() != pugi::node_element || Xml::isVisual(c.name())) continue;
        const std::string t = c.name();
        if (oneOf(t, {"GeometryPath", "max_isometric_force", "optimal_fiber_length", "tendon_slack_length",
                      "pennation_angle_at_optimal"}))
            continue;
        if (oneOf(t, numbers)) m.properties[t] = x.number(mn, t.c_str());
        else if (oneOf(t, kFlags)) m.flags[t] = x.boolean(mn, t.c_str(), false);
        else if (!thelen && t == "tendon_compliance_dynamics_mode") m.options[t] = Xml::text(mn, t.c_str());
        else
            x.fail(c, std::string("unknown property of a ") + mn.name() +
                          " (it may affect the dynamics, so it is not ignored)");
    }
    m.maxIsometricForce = x.number(mn, "max_isometric_force");
    m.optimalFiberLength = x.number(mn, "optimal_fiber_length");
    m.tendonSlackLength = x.number(mn, "tendon_slack_length");
    m.pennationAngleAtOptimal = x.number(mn, "pennation_angle_at_optimal", 0.0);
    if (!(m.maxIsometricForce > 0)) x.failField(mn, "max_isometric_force", "(F0) must be positive");
    if (!(m.optimalFiberLength > 0)) x.failField(mn, "optimal_fiber_length", "must be positive");
    if (m.tendonSlackLength < 0) x.failField(mn, "tendon_slack_length", "is negative");
    if (m.pennationAngleAtOptimal < 0 || m.pennationAngleAtOptimal >= kPi / 2)
        x.failField(mn, "pennation_angle_at_optimal", "must lie in [0, pi/2)");
    m.path = readPath(x.need(mn, "GeometryPath"));
    m_model.muscles.push_back(m);
}

GeometryPath ModelReader::readPath(pugi::xml_node pn) {
    const Xml& x = m_xml;
    x.checkChildren(pn, {"PathPointSet", "PathWrapSet"});
    GeometryPath g;
    for (pugi::xml_node p : x.objectsOf(pn.child("PathPointSet"))) g.points.push_back(readPathPoint(p));
    if (g.points.size() < 2) x.fail(pn, "a path needs at least two points");
    for (pugi::xml_node w : x.objectsOf(pn.child("PathWrapSet"))) {
        if (std::string(w.name()) != "PathWrap") x.fail(w, "a PathWrapSet holds PathWrap elements only");
        x.checkChildren(w, {"wrap_object", "method", "range"});
        PathWrap pw;
        pw.line = x.lineOf(w);
        pw.wrapObject = Xml::text(w, "wrap_object");
        if (!m_model.findWrapObject(pw.wrapObject))
            x.failField(w, "wrap_object", "'" + pw.wrapObject + "' is not a wrap object of the model");
        const std::string method = Xml::text(w, "method");
        pw.method = method.empty() ? "hybrid" : method;
        if (!oneOf(pw.method, {"hybrid", "midpoint", "axial"}))
            x.failField(w, "method", "'" + pw.method + "' is not hybrid, midpoint or axial");
        if (w.child("range")) {
            const auto r = x.numbers(w, "range", 2);
            for (int k = 0; k < 2; ++k) {
                if (r[k] != std::floor(r[k])) x.failField(w, "range", "holds path-point numbers (integers)");
                pw.range[k] = static_cast<int>(r[k]);
                if (pw.range[k] > static_cast<int>(g.points.size()))
                    x.failField(w, "range", "goes past the path's " + std::to_string(g.points.size()) + " points");
            }
            if (pw.range[0] >= 1 && pw.range[1] >= 1 && pw.range[0] > pw.range[1])
                x.failField(w, "range", "has its first point after its last");
        }
        g.wraps.push_back(pw);
    }
    return g;
}

PathPoint ModelReader::readPathPoint(pugi::xml_node pn) {
    const Xml& x = m_xml;
    const std::string tag = pn.name();
    PathPoint p;
    p.name = pn.attribute("name").value();
    p.line = x.lineOf(pn);
    if (tag == "PathPoint") {
        p.kind = PathPointKind::Fixed;
        x.checkChildren(pn, {"location", "body", "socket_parent_frame"});
    } else if (tag == "ConditionalPathPoint") {
        p.kind = PathPointKind::Conditional;
        x.checkChildren(pn, {"location", "body", "socket_parent_frame", "range", "coordinate", "socket_coordinate"});
    } else if (tag == "MovingPathPoint") {
        p.kind = PathPointKind::Moving;
        x.checkChildren(
            pn, {"location", "body", "socket_parent_frame", "x_location", "y_location", "z_location", "x_coordinate",
                 "y_coordinate", "z_coordinate", "socket_x_coordinate", "socket_y_coordinate", "socket_z_coordinate"});
    } else {
        x.fail(pn, "unknown path point type (known: PathPoint, ConditionalPathPoint, MovingPathPoint)");
    }
    const FrameRef at = readAttachment(pn);
    p.body = at.body;
    p.location = applyOffset(at.offset, x.vec3(pn, "location", {0, 0, 0}));
    if (p.kind == PathPointKind::Conditional) {
        const auto r = x.numbers(pn, "range", 2);
        if (r[0] > r[1]) x.failField(pn, "range", "has its lower end above its upper end");
        p.range = {r[0], r[1]};
        const char* field = pn.child("socket_coordinate") ? "socket_coordinate" : "coordinate";
        p.coordinate = needCoordinate(pn.child(field) ? pn.child(field) : pn, Xml::text(pn, field));
    }
    if (p.kind == PathPointKind::Moving) {
        if (at.offset.orientation != Vec3{0, 0, 0} || at.offset.translation != Vec3{0, 0, 0})
            x.fail(pn, "a moving path point on an offset frame is not read (attach it to a body)");
        const char* axes[] = {"x", "y", "z"};
        for (int k = 0; k < 3; ++k) {
            const std::string loc = std::string(axes[k]) + "_location";
            p.locationFunctions[k] = readFunctionSlot(x, pn, loc.c_str());
            if (!p.locationFunctions[k]) x.fail(pn, "missing <" + loc + ">");
            const std::string sock = "socket_" + std::string(axes[k]) + "_coordinate";
            const std::string old = std::string(axes[k]) + "_coordinate";
            const std::string field = pn.child(sock.c_str()) ? sock : old;
            p.locationCoordinates[k] =
                needCoordinate(pn.child(field.c_str()) ? pn.child(field.c_str()) : pn, Xml::text(pn, field.c_str()));
        }
    }
    return p;
}

void ModelReader::readContactGeometry(pugi::xml_node set) {
    const Xml& x = m_xml;
    for (pugi::xml_node g : x.objectsOf(set)) {
        const std::string tag = g.name();
        if (tag != "ContactSphere" && tag != "ContactHalfSpace")
            x.fail(g, "unknown contact geometry (known: ContactSphere, ContactHalfSpace)");
        x.checkChildren(g, {"socket_frame", "body", "radius", "location", "orientation"});
        ContactGeometry c;
        c.name = g.attribute("name").value();
        c.line = x.lineOf(g);
        c.kind = tag;
        const FrameRef at = readAttachment(g);
        if (at.offset.orientation != Vec3{0, 0, 0} || at.offset.translation != Vec3{0, 0, 0})
            x.fail(g, "contact geometry on an offset frame is not read (attach it to a body)");
        c.body = at.body;
        c.offset = {x.vec3(g, "location", {0, 0, 0}), x.vec3(g, "orientation", {0, 0, 0})};
        if (tag == "ContactSphere") {
            c.radius = x.number(g, "radius");
            if (!(c.radius > 0)) x.failField(g, "radius", "must be positive");
        }
        m_model.contactGeometry.push_back(c);
    }
}

}  // namespace fsim::opensim::detail
