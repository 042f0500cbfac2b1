// The .osim reader: document, bodies, frames, joints, coordinates and constraints.
#include "opensim/OsimReader.h"

#include "opensim/OsimReaderImpl.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace fsim::opensim {

namespace detail {

namespace {
const char* const kJointTypes = "WeldJoint, PinJoint, UniversalJoint, PlanarJoint, CustomJoint";
}

OsimModel ModelReader::read(pugi::xml_node model) {
    const Xml& x = m_xml;
    m_model.name = model.attribute("name").value();
    m_model.file = x.getFile();
    x.checkChildren(
        model, {"length_units", "force_units", "gravity", "Ground", "BodySet", "JointSet", "ConstraintSet", "ForceSet",
                "ContactGeometrySet", "ControllerSet", "ProbeSet", "ComponentSet", "components", "defaults"});
    const std::string lu = Xml::text(model, "length_units"), fu = Xml::text(model, "force_units");
    if (!lu.empty() && lu != "meters" && lu != "m") x.failField(model, "length_units", "'" + lu + "' is not meters");
    if (!fu.empty() && fu != "N" && fu != "Newtons" && fu != "newtons")
        x.failField(model, "force_units", "'" + fu + "' is not N");
    m_model.gravity = x.vec3(model, "gravity", m_model.gravity);

    if (!m_v3) {
        const pugi::xml_node g = model.child("Ground");
        Body ground;
        ground.name = g && g.attribute("name") ? g.attribute("name").value() : "ground";
        ground.line = x.lineOf(g ? g : model);
        m_model.bodies.push_back(ground);
        if (g) {
            x.checkChildren(g, {"WrapObjectSet"});
            readWrapObjects(g.child("WrapObjectSet"), ground.name);
        }
    }
    readBodies(model.child("BodySet"));
    if (m_v3) {
        for (const Body& b : std::vector<Body>(m_model.bodies)) readBodyJoint3(m_bodyNodes.at(b.name));
    } else {
        for (pugi::xml_node j : x.objectsOf(model.child("JointSet"))) readJoint(j, "");
    }
    // Every body but ground hangs on exactly one joint.
    std::map<std::string, int> asChild;
    for (const Joint& j : m_model.joints) ++asChild[j.childBody];
    for (const Body& b : m_model.bodies) {
        if (&b == &m_model.bodies.front()) continue;
        if (asChild[b.name] == 0) x.fail(m_bodyNodes.at(b.name), "no joint connects this body to the model");
        if (asChild[b.name] > 1) x.fail(m_bodyNodes.at(b.name), "more than one joint has this body as child");
    }
    for (pugi::xml_node mk : x.objectsOf(model.child("MarkerSet")))
        if (std::string(mk.name()) == "Marker") m_model.markers.push_back(mk.attribute("name").value());
    readConstraints(model.child("ConstraintSet"));
    readContactGeometry(model.child("ContactGeometrySet"));
    for (pugi::xml_node f : x.objectsOf(model.child("ForceSet"))) readForce(f);
    if (pugi::xml_node comps = model.child("components"))
        for (pugi::xml_node f = comps.first_child(); f; f = f.next_sibling())
            if (f.type() == pugi::node_element) readForce(f);
    for (const char* set : {"ControllerSet", "ProbeSet", "ComponentSet"}) {
        const auto objs = x.objectsOf(model.child(set));
        if (!objs.empty()) x.fail(objs.front(), std::string("elements of the ") + set + " are not read");
    }
    return m_model;
}

void ModelReader::readBodies(pugi::xml_node bodySet) {
    const Xml& x = m_xml;
    if (!bodySet) throw OsimError(x.getFile() + ": the model has no <BodySet>");
    for (pugi::xml_node b : x.objectsOf(bodySet)) {
        if (std::string(b.name()) != "Body") x.fail(b, "a BodySet holds Body elements only");
        Body body;
        body.name = b.attribute("name").value();
        body.line = x.lineOf(b);
        if (body.name.empty()) x.fail(b, "a body needs a name");
        if (m_bodyNodes.count(body.name) || (!m_v3 && body.name == m_model.bodies.front().name))
            x.fail(b, "a second body named '" + body.name + "'");
        x.checkChildren(b, {"mass", "mass_center", "inertia", "inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy",
                            "inertia_xz", "inertia_yz", "Joint", "WrapObjectSet"});
        body.mass = x.number(b, "mass", 0.0);
        if (body.mass < 0) x.failField(b, "mass", "is negative");
        body.massCenter = x.vec3(b, "mass_center", {0, 0, 0});
        if (b.child("inertia")) {
            const auto v = x.numbers(b, "inertia", 6);  // 4.x: Ixx Iyy Izz Ixy Ixz Iyz
            for (int i = 0; i < 6; ++i) body.inertia[i] = v[i];
        } else {
            const char* f[] = {"inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz"};
            for (int i = 0; i < 6; ++i) body.inertia[i] = x.number(b, f[i], 0.0);
        }
        const auto& I = body.inertia;
        if (I[0] < 0 || I[1] < 0 || I[2] < 0 || I[0] + I[1] < I[2] * (1 - 1e-9) || I[1] + I[2] < I[0] * (1 - 1e-9) ||
            I[0] + I[2] < I[1] * (1 - 1e-9))
            x.fail(b, "the principal moments of inertia break the triangle inequality (no rigid body has them)");
        m_bodyNodes[body.name] = b;
        m_model.bodies.push_back(body);
        readWrapObjects(b.child("WrapObjectSet"), body.name);
    }
    if (m_v3) {
        if (m_model.bodies.empty() || (m_model.bodies.front().name != "ground"))
            throw OsimError(x.getFile() + ": the first body of a 3.x model must be 'ground'");
    }
}

void ModelReader::readBodyJoint3(pugi::xml_node body) {
    const pugi::xml_node holder = body.child("Joint");
    std::vector<pugi::xml_node> js;
    for (pugi::xml_node c = holder.first_child(); c; c = c.next_sibling())
        if (c.type() == pugi::node_element) js.push_back(c);
    if (js.size() > 1) m_xml.fail(holder, "holds more than one joint");
    if (!js.empty()) readJoint(js[0], body.attribute("name").value());
}

ModelReader::FrameRef ModelReader::readOffsetFrame(pugi::xml_node f) const {
    m_xml.checkChildren(f, {"socket_parent", "translation", "orientation"});
    FrameRef r = resolveFrame(f, Xml::text(f, "socket_parent"));
    if (r.offset.translation != Vec3{0, 0, 0} || r.offset.orientation != Vec3{0, 0, 0})
        m_xml.fail(f, "an offset frame on another offset frame is not read (attach it to a body)");
    r.offset.translation = m_xml.vec3(f, "translation", {0, 0, 0});
    r.offset.orientation = m_xml.vec3(f, "orientation", {0, 0, 0});
    return r;
}

ModelReader::FrameRef ModelReader::resolveFrame(pugi::xml_node at, const std::string& path,
                                                const std::map<std::string, FrameRef>* local) const {
    if (path.empty()) m_xml.fail(at, "a frame reference is empty");
    const std::string last = lastPathComponent(path);
    if (local && local->count(last) && path.find('/') == std::string::npos) return local->at(last);
    if (m_model.findBody(last)) return {last, {}};
    if (m_frames.count(path)) return m_frames.at(path);
    m_xml.fail(at, "frame '" + path + "' is not a body or a frame of the model");
}

ModelReader::FrameRef ModelReader::readAttachment(pugi::xml_node n) const {
    if (m_v3) {
        const std::string b = Xml::text(n, "body");
        if (b.empty()) m_xml.fail(n, "missing <body>");
        if (!m_model.findBody(b)) m_xml.failField(n, "body", "'" + b + "' is not a body of the model");
        return {b, {}};
    }
    const char* field = n.child("socket_parent_frame") ? "socket_parent_frame" : "socket_frame";
    if (!n.child(field)) m_xml.fail(n, "missing <socket_parent_frame>");
    return resolveFrame(n, Xml::text(n, field));
}

std::string ModelReader::needCoordinate(pugi::xml_node at, const std::string& nameOrPath) const {
    const std::string c = lastPathComponent(nameOrPath);
    if (c.empty()) m_xml.fail(at, "no coordinate named");
    if (!m_model.findCoordinate(c)) m_xml.fail(at, "coordinate '" + c + "' does not exist");
    return c;
}

void ModelReader::readJoint(pugi::xml_node jn, const std::string& childBody3) {
    const Xml& x = m_xml;
    Joint j;
    j.name = jn.attribute("name").value();
    j.line = x.lineOf(jn);
    const std::string tag = jn.name();
    if (tag == "WeldJoint") j.type = JointType::Weld;
    else if (tag == "PinJoint") j.type = JointType::Pin;
    else if (tag == "UniversalJoint") j.type = JointType::Universal;
    else if (tag == "PlanarJoint") j.type = JointType::Planar;
    else if (tag == "CustomJoint") j.type = JointType::Custom;
    else x.fail(jn, std::string("unknown joint type (known: ") + kJointTypes + ")");
    for (const Joint& o : m_model.joints)
        if (o.name == j.name) x.fail(jn, "a second joint named '" + j.name + "'");

    std::vector<pugi::xml_node> coords;
    if (m_v3) {
        x.checkChildren(jn, {"parent_body", "location_in_parent", "orientation_in_parent", "location", "orientation",
                             "CoordinateSet", "reverse", "SpatialTransform"});
        j.parentBody = Xml::text(jn, "parent_body");
        if (!m_model.findBody(j.parentBody))
            x.failField(jn, "parent_body", "'" + j.parentBody + "' is not a body of the model");
        j.childBody = childBody3;
        j.parentOffset = {x.vec3(jn, "location_in_parent", {0, 0, 0}), x.vec3(jn, "orientation_in_parent", {0, 0, 0})};
        j.childOffset = {x.vec3(jn, "location", {0, 0, 0}), x.vec3(jn, "orientation", {0, 0, 0})};
        j.reverse = x.boolean(jn, "reverse", false);
        coords = x.objectsOf(jn.child("CoordinateSet"));
    } else {
        x.checkChildren(jn, {"socket_parent_frame", "socket_child_frame", "coordinates", "frames", "SpatialTransform"});
        std::map<std::string, FrameRef> local;
        if (pugi::xml_node fs = jn.child("frames"))
            for (pugi::xml_node f = fs.first_child(); f; f = f.next_sibling()) {
                if (f.type() != pugi::node_element) continue;
                if (std::string(f.name()) != "PhysicalOffsetFrame")
                    x.fail(f, "a joint's frames must be PhysicalOffsetFrame");
                const FrameRef r = readOffsetFrame(f);
                const std::string fname = f.attribute("name").value();
                local[fname] = r;
                m_frames["/jointset/" + j.name + "/" + fname] = r;
            }
        const FrameRef p =
            resolveFrame(x.need(jn, "socket_parent_frame"), Xml::text(jn, "socket_parent_frame"), &local);
        const FrameRef c = resolveFrame(x.need(jn, "socket_child_frame"), Xml::text(jn, "socket_child_frame"), &local);
        j.parentBody = p.body;
        j.parentOffset = p.offset;
        j.childBody = c.body;
        j.childOffset = c.offset;
        for (pugi::xml_node cn = jn.child("coordinates").first_child(); cn; cn = cn.next_sibling())
            if (cn.type() == pugi::node_element) coords.push_back(cn);
    }
    if (j.childBody == m_model.bodies.front().name) x.fail(jn, "ground cannot be a joint's child");
    if (j.childBody == j.parentBody) x.fail(jn, "the joint connects body '" + j.childBody + "' to itself");
    for (pugi::xml_node c : coords) readCoordinate(c, j);

    const size_t n = j.coordinates.size();
    const size_t expected[] = {0, 1, 2, 3};
    if (j.type != JointType::Custom && n != expected[static_cast<int>(j.type)])
        x.fail(jn, "a " + tag + " has " + std::to_string(expected[static_cast<int>(j.type)]) +
                       " coordinates, this one " + std::to_string(n));
    if (j.type == JointType::Custom) {
        const pugi::xml_node st = x.need(jn, "SpatialTransform");
        x.checkChildren(st, {"TransformAxis"});
        const char* names[] = {"rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"};
        std::set<std::string> used;
        for (const char* an : names) {
            const pugi::xml_node a = st.find_child_by_attribute("TransformAxis", "name", an);
            if (!a) x.fail(st, std::string("missing <TransformAxis name=\"") + an + "\">");
            x.checkChildren(a, {"coordinates", "axis", "function", "Constant", "LinearFunction", "PolynomialFunction",
                                "SimmSpline", "NaturalCubicSpline", "MultiplierFunction"});
            TransformAxis t;
            t.name = an;
            std::istringstream is(Xml::text(a, "coordinates"));
            for (std::string c; is >> c;) {
                bool ours = false;
                for (const std::string& jc : j.coordinates) ours = ours || jc == c;
                if (!ours) x.fail(a, "coordinate '" + c + "' is not one of the joint's");
                t.coordinates.push_back(c);
                used.insert(c);
            }
            if (t.coordinates.size() > 1) x.fail(a, "an axis of more than one coordinate is not read");
            t.axis = x.vec3(a, "axis");
            if (std::hypot(t.axis[0], t.axis[1], t.axis[2]) < 1e-12) x.failField(a, "axis", "is zero");
            t.function = readFunctionSlot(x, a, "function");
            if (!t.function && !t.coordinates.empty()) x.fail(a, "an axis with a coordinate needs a function");
            if (!t.function) t.function = makeConstant(0.0);
            j.spatialTransform.push_back(t);
        }
        for (const std::string& c : j.coordinates)
            if (!used.count(c)) x.fail(jn, "coordinate '" + c + "' moves no axis of the SpatialTransform");
    }
    // Motion types (4.x never writes them; a 3.x file may leave them out).
    for (size_t k = 0; k < n; ++k) {
        Coordinate& c = *std::find_if(m_model.coordinates.begin(), m_model.coordinates.end(),
                                      [&](const Coordinate& o) { return o.name == j.coordinates[k]; });
        if (m_motionTypeWritten.count(c.name)) continue;
        if (j.type == JointType::Planar) c.motionType = k == 0 ? MotionType::Rotational : MotionType::Translational;
        else if (j.type == JointType::Custom) {
            bool rot = false, trans = false;
            for (size_t a = 0; a < 6; ++a)
                for (const std::string& ac : j.spatialTransform[a].coordinates)
                    if (ac == c.name) (a < 3 ? rot : trans) = true;
            c.motionType = rot && trans ? MotionType::Coupled
                           : trans      ? MotionType::Translational
                                        : MotionType::Rotational;
        } else c.motionType = MotionType::Rotational;
    }
    m_model.joints.push_back(j);
}

void ModelReader::readCoordinate(pugi::xml_node cn, Joint& joint) {
    const Xml& x = m_xml;
    if (std::string(cn.name()) != "Coordinate") x.fail(cn, "a joint's coordinates must be Coordinate elements");
    x.checkChildren(
        cn, {"motion_type", "default_value", "default_speed_value", "range", "clamped", "locked", "prescribed_function",
             "prescribed", "is_free_to_satisfy_constraints", "Constant", "LinearFunction", "PolynomialFunction",
             "SimmSpline", "NaturalCubicSpline", "MultiplierFunction"});
    Coordinate c;
    c.name = cn.attribute("name").value();
    if (c.name.empty()) x.fail(cn, "a coordinate needs a name");
    if (m_model.findCoordinate(c.name)) x.fail(cn, "a second coordinate named '" + c.name + "'");
    c.line = x.lineOf(cn);
    c.joint = joint.name;
    const std::string mt = Xml::text(cn, "motion_type");
    if (!mt.empty()) {
        if (mt == "rotational") c.motionType = MotionType::Rotational;
        else if (mt == "translational") c.motionType = MotionType::Translational;
        else if (mt == "coupled") c.motionType = MotionType::Coupled;
        else x.failField(cn, "motion_type", "'" + mt + "' is not rotational, translational or coupled");
        m_motionTypeWritten.insert(c.name);
    }
    c.defaultValue = x.number(cn, "default_value", 0.0);
    c.defaultSpeed = x.number(cn, "default_speed_value", 0.0);
    if (cn.child("range")) {
        const auto r = x.numbers(cn, "range", 2);
        if (r[0] > r[1]) x.failField(cn, "range", "has its lower end above its upper end");
        c.range = {r[0], r[1]};
    }
    c.clamped = x.boolean(cn, "clamped", false);
    c.locked = x.boolean(cn, "locked", false);
    c.prescribed = x.boolean(cn, "prescribed", false);
    c.prescribedFunction = readFunctionSlot(x, cn, "prescribed_function");
    if (c.prescribed && !c.prescribedFunction) x.fail(cn, "prescribed without a <prescribed_function>");
    joint.coordinates.push_back(c.name);
    m_model.coordinates.push_back(c);
}

void ModelReader::readConstraints(pugi::xml_node set) {
    const Xml& x = m_xml;
    for (pugi::xml_node cn : x.objectsOf(set)) {
        if (std::string(cn.name()) != "CoordinateCouplerConstraint")
            x.fail(cn, "unknown constraint type (known: CoordinateCouplerConstraint)");
        x.checkChildren(cn, {"isDisabled", "isEnforced", "independent_coordinate_names", "dependent_coordinate_name",
                             "coupled_coordinates_function", "scale_factor", "Constant", "LinearFunction",
                             "PolynomialFunction", "SimmSpline", "NaturalCubicSpline", "MultiplierFunction"});
        CoordinateCouplerConstraint k;
        k.name = cn.attribute("name").value();
        k.line = x.lineOf(cn);
        k.enforced = cn.child("isEnforced") ? x.boolean(cn, "isEnforced", true) : !x.boolean(cn, "isDisabled", false);
        std::istringstream is(Xml::text(cn, "independent_coordinate_names"));
        for (std::string c; is >> c;) k.independentCoordinates.push_back(needCoordinate(cn, c));
        if (k.independentCoordinates.size() != 1) x.fail(cn, "exactly one independent coordinate is read");
        k.dependentCoordinate = needCoordinate(cn, Xml::text(cn, "dependent_coordinate_name"));
        k.function = readFunctionSlot(x, cn, "coupled_coordinates_function");
        if (!k.function) x.fail(cn, "missing <coupled_coordinates_function>");
        if (cn.child("scale_factor") && x.number(cn, "scale_factor") != 1.0)
            x.fail(cn, "a scale_factor other than 1 is not read");
        m_model.couplers.push_back(k);
    }
}

}  // namespace detail

OsimModel parseOsim(const std::string& text, const std::string& fileName) {
    pugi::xml_document doc;
    const pugi::xml_parse_result ok =
        doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
    detail::Xml xml(fileName, text);
    if (!ok) {
        int line = 1;
        for (std::ptrdiff_t i = 0; i < ok.offset && i < static_cast<std::ptrdiff_t>(text.size()); ++i)
            line += text[i] == '\n';
        throw OsimError(fileName + ":" + std::to_string(line) + ": not well-formed XML: " + ok.description());
    }
    const pugi::xml_node root = doc.child("OpenSimDocument");
    if (!root) throw OsimError(fileName + ": not an OpenSim model (no <OpenSimDocument>)");
    const int version = root.attribute("Version").as_int(0);
    if (version < 30000)
        xml.fail(root, "Version " + std::string(root.attribute("Version").value()) +
                           " is older than OpenSim 3.0 (30000); resave the model with OpenSim 3 or 4");
    const pugi::xml_node model = root.child("Model");
    if (!model) xml.fail(root, "no <Model>");
    return detail::ModelReader(xml, version).read(model);
}

OsimModel readOsimFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw OsimError(path + ": cannot open the file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parseOsim(ss.str(), path);
}

}  // namespace fsim::opensim
