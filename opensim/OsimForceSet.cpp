// OpenSim force-set files of coordinate actuators (OsimForceSet.h).
#include "opensim/OsimForceSet.h"

#include "opensim/OsimXml.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace fsim::opensim {

ForceSetFile parseForceSet(const std::string& text, const std::string& fileName) {
    using detail::Xml;
    pugi::xml_document doc;
    const pugi::xml_parse_result ok =
        doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
    const Xml x(fileName, text);
    if (!ok) {
        int line = 1;
        for (std::ptrdiff_t i = 0; i < ok.offset && i < static_cast<std::ptrdiff_t>(text.size()); ++i)
            line += text[i] == '\n';
        throw OsimError(fileName + ":" + std::to_string(line) + ": not well-formed XML: " + ok.description());
    }
    pugi::xml_node set = doc.child("ForceSet");
    if (!set) {
        const pugi::xml_node root = doc.child("OpenSimDocument");
        if (root) {
            set = root.child("ForceSet");
            if (!set) x.fail(root, "holds no <ForceSet> (a force-set file of coordinate actuators)");
        } else {
            throw OsimError(fileName + ": not a force-set file (no <ForceSet>, nor an <OpenSimDocument> holding one)");
        }
    }
    x.checkChildren(set, {"objects", "defaults", "groups"});
    ForceSetFile out;
    out.file = fileName;
    for (pugi::xml_node f = set.child("objects").first_child(); f; f = f.next_sibling()) {
        if (f.type() != pugi::node_element) continue;
        const std::string tag = f.name();
        if (tag != "CoordinateActuator")
            x.fail(f, "a force-set file here holds CoordinateActuators only (a " + tag +
                          " is not read; write a pelvis residual as a CoordinateActuator on the pelvis coordinate)");
        x.checkChildren(f, {"coordinate", "optimal_force", "min_control", "max_control", "isDisabled", "appliesForce"});
        CoordinateActuator a;
        a.name = f.attribute("name").value();
        a.line = x.lineOf(f);
        if (a.name.empty()) x.fail(f, "has no name");
        for (const CoordinateActuator& other : out.actuators)
            if (other.name == a.name)
                x.fail(f, "a second actuator named '" + a.name + "' (line " + std::to_string(other.line) + ")");
        a.coordinate = detail::lastPathComponent(Xml::text(f, "coordinate"));
        if (a.coordinate.empty()) x.failField(f, "coordinate", "names no coordinate");
        a.optimalForce = x.number(f, "optimal_force", 1.0);
        if (!(a.optimalForce > 0)) x.failField(f, "optimal_force", "must be positive");
        a.minControl = x.control(f, "min_control", -HUGE_VAL);
        a.maxControl = x.control(f, "max_control", HUGE_VAL);
        if (!(a.minControl <= a.maxControl) || a.minControl == HUGE_VAL || a.maxControl == -HUGE_VAL)
            x.fail(f, "min_control " + std::to_string(a.minControl) + " is above max_control " +
                          std::to_string(a.maxControl));
        if (!x.boolean(f, "isDisabled", false) && x.boolean(f, "appliesForce", true)) out.actuators.push_back(a);
    }
    return out;
}

ForceSetFile readForceSetFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw OsimError(path + ": cannot open the force-set file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parseForceSet(ss.str(), path);
}

}  // namespace fsim::opensim
