#include "motion/ExternalLoads.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fsim::motion {

namespace {

std::string trim(const std::string& s) {
    std::size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

/// 1-based lines of pugixml's byte offsets.
class Lines {
public:
    explicit Lines(const std::string& text) {
        starts_.push_back(0);
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') starts_.push_back(static_cast<std::ptrdiff_t>(i + 1));
    }
    int of(pugi::xml_node n) const {
        const std::ptrdiff_t off = n.offset_debug();
        return static_cast<int>(std::upper_bound(starts_.begin(), starts_.end(), off) - starts_.begin());
    }

private:
    std::vector<std::ptrdiff_t> starts_;
};

std::string element(pugi::xml_node n) {
    const std::string name = n.attribute("name").value();
    return "<" + std::string(n.name()) + (name.empty() ? "" : " name=\"" + name + "\"") + ">";
}

}  // namespace

ExternalLoads readExternalLoads(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MotionError(path + ": cannot open the external loads file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseExternalLoads(text.str(), path);
}

ExternalLoads parseExternalLoads(const std::string& text, const std::string& path) {
    const Lines lines(text);
    auto fail = [&](pugi::xml_node n, const std::string& what) -> void {
        throw MotionError(path + ":" + std::to_string(lines.of(n)) + ": " + element(n) + ": " + what);
    };
    pugi::xml_document doc;
    const pugi::xml_parse_result ok = doc.load_buffer(text.data(), text.size());
    if (!ok) {
        int line = 1;
        for (std::ptrdiff_t i = 0; i < ok.offset && i < static_cast<std::ptrdiff_t>(text.size()); ++i)
            line += text[static_cast<std::size_t>(i)] == '\n';
        throw MotionError(path + ":" + std::to_string(line) + ": not well-formed XML: " + ok.description());
    }
    pugi::xml_node root = doc.child("OpenSimDocument");
    pugi::xml_node el = root ? root.child("ExternalLoads") : doc.child("ExternalLoads");
    if (!el) throw MotionError(path + ":1: no <ExternalLoads> element: not an OpenSim external loads file");
    ExternalLoads out;
    out.source = path;
    out.name = el.attribute("name").value();
    pugi::xml_node dataNode;
    std::vector<pugi::xml_node> forceNodes;
    for (pugi::xml_node c : el.children()) {
        if (c.type() != pugi::node_element) continue;
        const std::string tag = c.name();
        if (tag == "objects") {
            for (pugi::xml_node f : c.children()) {
                if (f.type() != pugi::node_element) continue;
                if (std::string(f.name()) != "ExternalForce")
                    fail(f, "unknown element in objects (known: ExternalForce)");
                forceNodes.push_back(f);
            }
        } else if (tag == "datafile") {
            dataNode = c;
        } else if (tag == "groups" || tag == "external_loads_model_kinematics_file" ||
                   tag == "lowpass_cutoff_frequency_for_load_kinematics") {
            // groups: named sets of objects (no load); the kinematics options belong to OpenSim's
            // older tools, which moved the points with a kinematics file.
        } else {
            fail(c, "unknown element (known: objects, groups, datafile)");
        }
    }
    if (!dataNode || trim(dataNode.text().get()).empty()) fail(el, "no <datafile>: the loads need their data file");
    const std::filesystem::path dataPath =
        std::filesystem::path(path).parent_path() / std::filesystem::path(trim(dataNode.text().get()));
    out.dataFile = dataPath.string();
    out.data = readMotionFile(out.dataFile);

    std::set<std::string> names;
    for (pugi::xml_node f : forceNodes) {
        ExternalForce e;
        e.name = f.attribute("name").value();
        e.line = lines.of(f);
        if (!names.insert(e.name).second) fail(f, "a second ExternalForce of this name");
        for (pugi::xml_node c : f.children()) {
            if (c.type() != pugi::node_element) continue;
            const std::string tag = c.name(), value = trim(c.text().get());
            if (tag == "appliesForce") {
                if (value != "true" && value != "false") fail(c, "expected true or false, got '" + value + "'");
                e.appliesForce = value == "true";
            } else if (tag == "applied_to_body") {
                e.appliedToBody = value;
            } else if (tag == "force_expressed_in_body") {
                if (!value.empty()) e.forceExpressedIn = value;
            } else if (tag == "point_expressed_in_body") {
                if (!value.empty()) e.pointExpressedIn = value;
            } else if (tag == "force_identifier") {
                e.forceIdentifier = value;
            } else if (tag == "point_identifier") {
                e.pointIdentifier = value;
            } else if (tag == "torque_identifier") {
                e.torqueIdentifier = value;
            } else if (tag == "data_source_name" || tag == "display" || tag == "isDisabled") {
                // one data file per ExternalLoads; display only
            } else {
                fail(c, "unknown element in <ExternalForce name=\"" + e.name +
                            "\"> (known: appliesForce, applied_to_body, force_expressed_in_body, "
                            "point_expressed_in_body, force_identifier, point_identifier, torque_identifier, "
                            "data_source_name)");
            }
        }
        if (e.appliedToBody.empty()) fail(f, "no <applied_to_body>");
        // OpenSim: the columns of an identifier are those whose label begins with it.
        auto columnsOf = [&](const std::string& id, const char* what, std::array<int, 3>& cols) {
            if (id.empty()) return;
            std::vector<int> found;
            std::string list;
            for (std::size_t k = 0; k < out.data.labels.size(); ++k)
                if (out.data.labels[k].compare(0, id.size(), id) == 0) {
                    found.push_back(static_cast<int>(k));
                    list += (list.empty() ? "" : ", ") + out.data.labels[k];
                }
            if (found.size() != 3)
                fail(f, std::string(what) + " '" + id + "' matches " + std::to_string(found.size()) + " columns of " +
                            out.dataFile + (found.empty() ? "" : " (" + list + ")") +
                            "; an ExternalForce needs exactly 3 (x, y, z)");
            for (int k = 0; k < 3; ++k) cols[static_cast<std::size_t>(k)] = found[static_cast<std::size_t>(k)];
        };
        if (e.appliesForce) columnsOf(e.forceIdentifier, "force_identifier", e.forceColumns);
        columnsOf(e.pointIdentifier, "point_identifier", e.pointColumns);
        columnsOf(e.torqueIdentifier, "torque_identifier", e.torqueColumns);
        if (!e.hasForce() && !e.hasTorque()) fail(f, "applies neither a force nor a torque");
        if (e.hasPoint() && !e.hasForce()) fail(f, "a point_identifier without a force");
        out.forces.push_back(std::move(e));
    }
    return out;
}

void checkBodies(const ExternalLoads& loads, const std::vector<std::string>& bodies) {
    auto known = [&](const std::string& b) {
        return b == "ground" || std::find(bodies.begin(), bodies.end(), b) != bodies.end();
    };
    for (const ExternalForce& e : loads.forces) {
        const std::string where =
            loads.source + ":" + std::to_string(e.line) + ": <ExternalForce name=\"" + e.name + "\">: ";
        for (const auto& [field, body] : {std::make_pair("applied_to_body", e.appliedToBody),
                                          std::make_pair("force_expressed_in_body", e.forceExpressedIn),
                                          std::make_pair("point_expressed_in_body", e.pointExpressedIn)})
            if (!known(body)) throw MotionError(where + field + " '" + body + "': the model has no such body");
    }
}

}  // namespace fsim::motion
