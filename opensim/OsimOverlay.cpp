// An overlay: the .osim mapped into a model file, the overlay's own sections read by the model
// loader at their own lines, then the fatigue settings applied muscle by muscle.
#include "opensim/OsimOverlay.h"

#include "model/ModelLoader.h"
#include "muscle/FatigueModel.h"
#include "muscle/FatiguePresets.h"
#include "opensim/OsimReader.h"
#include "opensim/OsimToDescription.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace fsim::opensim {

namespace {

/// Keys only an overlay has: the loader never sees them.
const std::set<std::string> kOverlayKeys = {"osim",    "drop_wraps",     "drop_muscles",
                                            "fatigue", "initial_state",  "muscles",
                                            "motion",  "external_loads", "static_optimization"};

int lineOf(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }

struct Reader {
    const std::string& file;
    [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& msg) const {
        throw model::ModelError(file, lineOf(n), field, msg);
    }
    double number(const YAML::Node& n, const std::string& field) const {
        double x = 0;
        if (!n.IsScalar() || !YAML::convert<double>::decode(n, x)) fail(n, field, "expected a number");
        if (!std::isfinite(x)) fail(n, field, "'" + n.Scalar() + "' is not a finite number");
        return x;
    }
    void onlyKeys(const YAML::Node& n, const std::string& field, const std::set<std::string>& keys) const {
        if (!n.IsMap()) fail(n, field, "expected a mapping");
        for (const auto& kv : n) {
            const std::string k = kv.first.Scalar();
            if (!keys.count(k)) {
                std::string known;
                for (const std::string& x : keys) known += (known.empty() ? "" : ", ") + x;
                fail(kv.first, field.empty() ? k : field + "." + k, "unknown key (known: " + known + ")");
            }
        }
    }

    /// {preset: NAME, F, R, LD, LR} or {F, R[, LD, LR]}.
    void fatigue(const YAML::Node& n, const std::string& field, const std::string& who, model::Muscle& mu) const {
        onlyKeys(n, field, {"preset", "F", "R", "LD", "LR"});
        if (n["preset"]) {
            mu.fatiguePreset = n["preset"].Scalar();
            try {
                mu.fatigue = fatiguePreset(mu.fatiguePreset);
            } catch (const std::invalid_argument& e) {
                fail(n["preset"], field + ".preset", e.what());
            }
        } else {
            for (const char* k : {"F", "R"})
                if (!n[k]) fail(n, field, std::string("needs `preset` or both F and R (missing ") + k + ")");
            mu.fatiguePreset.clear();
            mu.fatigue = FatigueParameters{};
        }
        const std::pair<const char*, double FatigueParameters::*> members[] = {{"F", &FatigueParameters::F},
                                                                               {"R", &FatigueParameters::R},
                                                                               {"LD", &FatigueParameters::LD},
                                                                               {"LR", &FatigueParameters::LR}};
        for (const auto& [k, member] : members)
            if (n[k]) mu.fatigue.*member = number(n[k], field + "." + k);
        try {
            FatigueModel check(mu.fatigue, who);
        } catch (const std::invalid_argument& e) {
            fail(n, field, e.what());
        }
    }

    void initialState(const YAML::Node& n, const std::string& field, const std::string& who, model::Muscle& mu) const {
        onlyKeys(n, field, {"MA", "MR", "MF"});
        for (const char* k : {"MA", "MR", "MF"})
            if (!n[k]) fail(n, field, std::string("missing ") + k);
        const FatigueState s{number(n["MA"], field + ".MA"), number(n["MR"], field + ".MR"),
                             number(n["MF"], field + ".MF")};
        try {
            FatigueModel::validateState(s, who);
        } catch (const std::invalid_argument& e) {
            fail(n, field, e.what());
        }
        mu.initialState = s;
    }
};

/// The overlay's text with the overlay-only top-level entries blanked, line for line.
std::string blankOverlayKeys(const std::string& text, std::string* name, bool* hasGravity) {
    std::istringstream in(text);
    std::ostringstream out;
    std::string line;
    bool blanking = false;
    while (std::getline(in, line)) {
        const bool topLevel = !line.empty() && line[0] != ' ' && line[0] != '\t' && line[0] != '#';
        if (topLevel) {
            const std::string key = line.substr(0, line.find(':'));
            blanking = kOverlayKeys.count(key) > 0;
            if (key == "name") *name = key;
            if (key == "gravity") *hasGravity = true;
        }
        out << (blanking ? "" : line) << "\n";
    }
    return out.str();
}

}  // namespace

bool isOverlay(const std::string& text) {
    try {
        const YAML::Node root = YAML::Load(text);
        return root.IsMap() && root["osim"];
    } catch (const YAML::Exception&) {
        return false;  // the model loader reports it
    }
}

OverlayModel loadOverlayFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw model::ModelError(path, 0, "", "cannot read the file");
    std::ostringstream s;
    s << in.rdbuf();
    return parseOverlay(s.str(), path);
}

OverlayModel parseOverlay(const std::string& text, const std::string& path) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw model::ModelError(path, e.mark.is_null() ? 0 : e.mark.line + 1, "", e.msg);
    }
    const Reader r{path};
    if (!root.IsMap() || !root["osim"])
        r.fail(root, "osim", "an overlay names its OpenSim model with `osim: FILE.osim`");
    for (const char* k : {"bodies", "joints"})
        if (root[k]) r.fail(root[k], k, "an overlay takes its bodies and joints from the .osim model");
    const YAML::Node osimNode = root["osim"];
    if (!osimNode.IsScalar()) r.fail(osimNode, "osim", "expected a file name");
    MappingOptions options;
    if (root["drop_wraps"] && !YAML::convert<bool>::decode(root["drop_wraps"], options.dropWraps))
        r.fail(root["drop_wraps"], "drop_wraps", "expected true or false");
    if (root["drop_muscles"] && !YAML::convert<bool>::decode(root["drop_muscles"], options.dropMuscles))
        r.fail(root["drop_muscles"], "drop_muscles", "expected true or false");

    OverlayModel out;
    const std::filesystem::path osimPath(osimNode.Scalar());
    out.osimFile = osimPath.is_absolute()
                       ? osimPath.string()
                       : (std::filesystem::path(path).parent_path() / osimPath).lexically_normal().string();
    DescriptionMapping mapped;
    try {
        mapped = toModelDescription(readOsimFile(out.osimFile), options);
    } catch (const std::runtime_error& e) {  // OsimError, OsimMappingError
        r.fail(osimNode, "osim", e.what());
    }
    out.leftOut = mapped.leftOut;

    std::string name;
    bool hasGravity = false;
    std::string composed = blankOverlayKeys(text, &name, &hasGravity);
    const int overlayLines = static_cast<int>(std::count(composed.begin(), composed.end(), '\n'));
    std::istringstream gen(mapped.modelText);
    for (std::string line; std::getline(gen, line);) {
        if (line.rfind("name:", 0) == 0 && !name.empty()) continue;
        if (line.rfind("gravity:", 0) == 0 && hasGravity) continue;
        composed += line + "\n";
    }
    try {
        out.description = model::parseModel(composed, path);
    } catch (const model::ModelError& e) {
        if (e.line() <= overlayLines) throw;
        throw model::ModelError(path, 0, e.field(), "in the model mapped from " + out.osimFile + ": " + e.message());
    }

    // Fatigue: the overlay's defaults, then each muscle's own entry.
    std::vector<model::Muscle>& muscles = out.description.muscles;
    for (model::Muscle& mu : muscles) {
        if (root["fatigue"]) r.fatigue(root["fatigue"], "fatigue", mu.parameters.name, mu);
        if (root["initial_state"]) r.initialState(root["initial_state"], "initial_state", mu.parameters.name, mu);
    }
    if (root["muscles"]) {
        const YAML::Node per = root["muscles"];
        if (!per.IsMap()) r.fail(per, "muscles", "expected a mapping from muscle names to their settings");
        for (const auto& kv : per) {
            const std::string mname = kv.first.Scalar();
            const std::string field = "muscles." + mname;
            const int i = out.description.findMuscle(mname);
            if (i < 0) r.fail(kv.first, field, "'" + mname + "' is not a muscle of " + out.osimFile);
            r.onlyKeys(kv.second, field, {"fatigue", "initial_state"});
            if (kv.second["fatigue"]) r.fatigue(kv.second["fatigue"], field + ".fatigue", mname, muscles[i]);
            if (kv.second["initial_state"])
                r.initialState(kv.second["initial_state"], field + ".initial_state", mname, muscles[i]);
        }
    }
    if (root["external_loads"]) {
        const YAML::Node m = root["external_loads"];
        r.onlyKeys(m, "external_loads", {"file", "lowpass_hz"});
        if (!m["file"] || !m["file"].IsScalar())
            r.fail(m, "external_loads.file", "external loads name their file (`file: LOADS.xml`)");
        OverlayLoads ol;
        const std::filesystem::path f(m["file"].Scalar());
        ol.file =
            f.is_absolute() ? f.string() : (std::filesystem::path(path).parent_path() / f).lexically_normal().string();
        ol.line = lineOf(m);
        if (m["lowpass_hz"]) {
            ol.lowpassHz = r.number(m["lowpass_hz"], "external_loads.lowpass_hz");
            if (!(*ol.lowpassHz > 0))
                r.fail(m["lowpass_hz"], "external_loads.lowpass_hz", "a cutoff must be positive [Hz]");
        }
        out.externalLoads = ol;
    }
    if (root["static_optimization"]) {
        const YAML::Node m = root["static_optimization"];
        r.onlyKeys(m, "static_optimization", {"opensim", "activation_exponent", "actuators", "reserves"});
        OverlayStaticOptimization so;
        so.line = lineOf(m);
        if (m["opensim"] && !YAML::convert<bool>::decode(m["opensim"], so.opensim))
            r.fail(m["opensim"], "static_optimization.opensim", "expected true or false");
        if (m["activation_exponent"]) {
            if (!so.opensim)
                r.fail(m["activation_exponent"], "static_optimization.activation_exponent",
                       "goes with `opensim: true` (OpenSim's sum a^p)");
            so.activationExponent = r.number(m["activation_exponent"], "static_optimization.activation_exponent");
            if (!(*so.activationExponent >= 2))
                r.fail(m["activation_exponent"], "static_optimization.activation_exponent",
                       "must be >= 2 (the optimizer needs a C2 cost)");
        }
        if (m["actuators"]) {
            if (!m["actuators"].IsScalar())
                r.fail(m["actuators"], "static_optimization.actuators", "expected a force-set file name");
            const std::filesystem::path f(m["actuators"].Scalar());
            so.actuatorsFile = f.is_absolute()
                                   ? f.string()
                                   : (std::filesystem::path(path).parent_path() / f).lexically_normal().string();
        }
        if (m["reserves"]) {
            so.reserves = r.number(m["reserves"], "static_optimization.reserves");
            if (!(*so.reserves > 0))
                r.fail(m["reserves"], "static_optimization.reserves", "a reserve's optimal force must be positive");
        }
        out.staticOptimization = so;
    }
    if (root["motion"]) {
        const YAML::Node m = root["motion"];
        r.onlyKeys(m, "motion",
                   {"file", "lowpass_hz", "gcv", "ignore_unmatched_columns", "repeat", "blend_s", "max_repetitions"});
        if (!m["file"] || !m["file"].IsScalar())
            r.fail(m, "motion.file", "a motion names its file (`file: TRIAL.mot`)");
        OverlayMotion om;
        const std::filesystem::path f(m["file"].Scalar());
        om.file =
            f.is_absolute() ? f.string() : (std::filesystem::path(path).parent_path() / f).lexically_normal().string();
        om.line = lineOf(m);
        if (m["lowpass_hz"]) {
            om.lowpassHz = r.number(m["lowpass_hz"], "motion.lowpass_hz");
            if (!(*om.lowpassHz > 0)) r.fail(m["lowpass_hz"], "motion.lowpass_hz", "a cutoff must be positive [Hz]");
        }
        for (const auto& [key, flag] :
             {std::make_pair("gcv", &om.gcv), std::make_pair("ignore_unmatched_columns", &om.ignoreUnmatchedColumns),
              std::make_pair("repeat", &om.repeat)})
            if (m[key] && !YAML::convert<bool>::decode(m[key], *flag))
                r.fail(m[key], std::string("motion.") + key, "expected true or false");
        if (m["blend_s"]) {
            om.blendSeconds = r.number(m["blend_s"], "motion.blend_s");
            if (!(*om.blendSeconds > 0)) r.fail(m["blend_s"], "motion.blend_s", "a blend window must be positive [s]");
        }
        if (m["max_repetitions"]) {
            const double n = r.number(m["max_repetitions"], "motion.max_repetitions");
            if (!(n >= 1) || n != std::floor(n) || n > 1e6)
                r.fail(m["max_repetitions"], "motion.max_repetitions", "expected a whole number from 1 to 1000000");
            om.maxRepetitions = static_cast<int>(n);
        }
        out.motion = om;
    }
    return out;
}

}  // namespace fsim::opensim
