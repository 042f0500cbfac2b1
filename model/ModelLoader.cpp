// The model file reader: ModelError, the order in which the sections are read, and the entry
// points. The sections themselves are mapped in model/reader/ (one file each).
#include "model/ModelLoader.h"

#include "model/reader/Sections.h"

#include <fstream>
#include <sstream>

namespace fsim::model {

namespace {

std::string formatError(const std::string& file, int line, const std::string& field, const std::string& message) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    if (!field.empty()) s += field + ": ";
    return s + message;
}

/// The whole file, section by section in dependency order (reader/Sections.h).
ModelDescription readModel(const std::string& sourceName, const YAML::Node& root) {
    using namespace reader;
    Reader r{Source{sourceName}, {}, {}};
    r.model.sourceName = sourceName;
    if (!root.IsDefined() || root.IsNull())
        r.src.fail(1, "", "the model file is empty (expected a mapping with 'bodies' and 'joints')");
    MapReader top(r.src, root, "");
    // Misspelt sections are reported first: a misspelt `muscels` must not surface as a confusing
    // error about drivers that no muscle spans.
    top.allow({"name", "description", "gravity", "analysis", "bodies", "joints", "couplers", "wrap_objects", "muscles",
               "drivers", "loads", "actuators"});
    top.finish();
    if (top.has("name")) r.model.name = name(r.src, top.get("name"), "name");
    if (top.has("description")) r.model.description = text(r.src, top.get("description"), "description");
    if (top.has("gravity")) r.model.gravity = vec3(r.src, top.get("gravity"), "gravity");
    if (top.has("analysis")) readAnalysis(r, top.get("analysis"));
    readBodies(r, top.need("bodies"));
    readJoints(r, top.need("joints"));
    buildJointGraph(r);
    if (r.penaltyNode) readReactionPenalties(r, *r.penaltyNode);
    if (top.has("couplers")) readCouplers(r, top.get("couplers"));
    if (top.has("wrap_objects")) readWrapObjects(r, top.get("wrap_objects"));
    if (top.has("muscles")) readMuscles(r, top.get("muscles"));
    if (top.has("drivers")) readDrivers(r, top.get("drivers"));
    if (top.has("loads")) readLoads(r, top.get("loads"));
    if (top.has("actuators")) readActuators(r, top.get("actuators"));
    top.finish();
    return std::move(r.model);
}

}  // namespace

ModelError::ModelError(std::string file, int line, std::string field, std::string message)
    : std::runtime_error(formatError(file, line, field, message)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      message_(std::move(message)) {}

ModelDescription parseModel(const std::string& text, const std::string& sourceName) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw ModelError(sourceName, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    }
    ModelDescription m;
    try {
        m = readModel(sourceName, root);
    } catch (const ModelError&) {
        throw;
    } catch (const YAML::Exception& e) {
        throw ModelError(sourceName, e.mark.is_null() ? 0 : e.mark.line + 1, "", e.msg);
    }
    if (m.name.empty()) {
        // Default name: the file name without folders and extension.
        std::string base = sourceName.substr(sourceName.find_last_of("/\\") + 1);
        const std::size_t dot = base.find_last_of('.');
        m.name = dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
    }
    return m;
}

ModelDescription loadModelFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ModelError(path, 0, "", "cannot open the model file");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw ModelError(path, 0, "", "cannot read the model file");
    return parseModel(ss.str(), path);
}

}  // namespace fsim::model
