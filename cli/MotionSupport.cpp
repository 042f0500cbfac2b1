#include "cli/MotionSupport.h"

#include "formulations/Formulation.h"
#include "io/UsageError.h"
#include "opensim/OsimOverlay.h"
#include "opensim/OsimReader.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace fsim::cli {

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The .osim behind a model file, or "" for a YAML model file of the project's own.
std::string osimBehind(const std::string& modelPath) {
    if (endsWith(modelPath, ".osim")) return modelPath;
    std::ifstream in(modelPath);
    std::ostringstream text;
    text << in.rdbuf();
    if (!opensim::isOverlay(text.str())) return "";
    return opensim::loadOverlayFile(modelPath).osimFile;
}

/// (joint, coordinate) -> OpenSim coordinate name, for the joints `desc` shares with the .osim.
std::vector<motion::CoordinateName> osimNames(const std::string& modelPath, const model::ModelDescription& desc) {
    std::vector<motion::CoordinateName> out;
    const std::string osim = osimBehind(modelPath);
    if (osim.empty()) return out;
    const opensim::OsimModel m = opensim::readOsimFile(osim);
    for (const opensim::Joint& j : m.joints) {
        const int idx = desc.findJoint(j.name);
        if (idx < 0) continue;
        const int nq = desc.joints[static_cast<std::size_t>(idx)].coordinateCount();
        for (std::size_t k = 0; k < j.coordinates.size() && static_cast<int>(k) < nq; ++k)
            out.push_back({j.coordinates[k], idx, static_cast<int>(k)});
    }
    return out;
}

}  // namespace

std::optional<opensim::OverlayModel> readOverlayForCommand(const std::string& modelPath) {
    std::ifstream in(modelPath);
    std::ostringstream text;
    text << in.rdbuf();
    if (!opensim::isOverlay(text.str())) return std::nullopt;
    try {
        return opensim::parseOverlay(text.str(), modelPath);
    } catch (const std::exception& e) {
        throw io::UsageError(e.what());
    }
}

MotionArgs effectiveMotionArgs(const std::string& modelPath, const MotionArgs& commandLine) {
    if (!commandLine.file.empty() || endsWith(modelPath, ".osim")) return commandLine;
    const std::optional<opensim::OverlayModel> overlay = readOverlayForCommand(modelPath);
    if (!overlay || !overlay->motion) return commandLine;
    const std::optional<opensim::OverlayMotion>& m = overlay->motion;
    MotionArgs a;
    a.file = m->file;
    a.lowpassHz = commandLine.lowpassHz ? commandLine.lowpassHz : m->lowpassHz;
    a.gcv = commandLine.gcv || m->gcv;
    a.ignoreUnmatchedColumns = commandLine.ignoreUnmatchedColumns || m->ignoreUnmatchedColumns;
    a.repeat = commandLine.repeat || m->repeat;
    a.blendSeconds = commandLine.blendSeconds ? commandLine.blendSeconds : m->blendSeconds;
    a.maxRepetitions = commandLine.maxRepetitions ? commandLine.maxRepetitions : m->maxRepetitions;
    return a;
}

void addMotionOptions(CLI::App& cmd, MotionArgs& args, bool required) {
    auto* m = cmd.add_option("--motion", args.file,
                             "OpenSim motion or storage file (.mot, .sto) whose columns drive the model's coordinates "
                             "(matched by name; missing coordinates held at their initial value)");
    if (required) m->required();
    cmd.add_option("--lowpass", args.lowpassHz,
                   "Low-pass the motion's coordinates at this cutoff [Hz] as OpenSim's inverse dynamics does "
                   "(padding, resampling, 3rd-order Butterworth forward and backward)");
    cmd.add_flag("--gcv", args.gcv,
                 "Fit each coordinate with Woltring's GCV-smoothed quintic spline instead of the interpolating one "
                 "OpenSim's inverse dynamics uses (at most 3000 rows)");
    cmd.add_flag("--ignore-unmatched-columns", args.ignoreUnmatchedColumns,
                 "Skip motion columns that name no coordinate (e.g. marker columns) instead of refusing the file");
}

void addRepeatOptions(CLI::App& cmd, MotionArgs& args) {
    cmd.add_flag("--repeat", args.repeat,
                 "Repeat the motion's trial cyclically (the seams blended so q, q', q'' stay continuous) until the "
                 "static optimization becomes infeasible; reports repetitions and time to failure");
    cmd.add_option("--blend", args.blendSeconds,
                   "With --repeat: the blend window at the start of each repetition [s] (default 0.25, at most the "
                   "trial's length)");
    cmd.add_option("--max-repetitions", args.maxRepetitions,
                   "With --repeat: stop after this many repetitions without failure (default 1000)");
}

std::vector<motion::CoordinateName> coordinateNamesForModel(const std::string& modelPath,
                                                            const model::ModelDescription& desc) {
    std::vector<motion::CoordinateName> names;
    try {
        names = osimNames(modelPath, desc);
    } catch (const std::exception& e) {
        throw io::UsageError(e.what());
    }
    for (const formulations::CoordinateRef& c : formulations::coordinateLayout(desc)) {
        bool known = false;
        for (const motion::CoordinateName& n : names) known = known || n.name == c.label;
        if (!known) names.push_back({c.label, c.joint, c.coordinate});
    }
    return names;
}

std::vector<std::string> coordinateOutputNames(const std::string& modelPath, const model::ModelDescription& desc) {
    const std::vector<motion::CoordinateName> osim = osimNames(modelPath, desc);
    std::vector<std::string> out;
    for (const formulations::CoordinateRef& c : formulations::coordinateLayout(desc)) {
        std::string name = c.label;
        for (const motion::CoordinateName& n : osim)
            if (n.joint == c.joint && n.coordinate == c.coordinate) {
                name = n.name;
                break;
            }
        out.push_back(name);
    }
    return out;
}

motion::MotionDrivers applyMotionForCommand(model::ModelDescription& desc, const std::string& modelPath,
                                            const MotionArgs& args, bool quiet) {
    if (args.file.empty()) throw io::UsageError("--lowpass needs --motion FILE");
    motion::MotionDriverOptions o;
    if (args.lowpassHz) {
        if (!(*args.lowpassHz > 0) || !std::isfinite(*args.lowpassHz))
            throw io::UsageError(fmt::format("--lowpass must be a positive cutoff [Hz], got {}", *args.lowpassHz));
        o.processing.lowpassHz = *args.lowpassHz;
    }
    o.ignoreUnmatchedColumns = args.ignoreUnmatchedColumns;
    o.processing.gcvSmoothing = args.gcv;
    const std::vector<motion::CoordinateName> names = coordinateNamesForModel(modelPath, desc);
    try {
        if (const std::string osim = osimBehind(modelPath); !osim.empty())
            o.markers = opensim::readOsimFile(osim).markers;
        const motion::MotionTable table = motion::readMotionFile(args.file);
        motion::MotionDrivers m = motion::applyMotion(desc, table, names, o);
        if (!quiet) {
            std::string used, ignored, held;
            for (const std::string& s : m.matched) used += (used.empty() ? "" : ", ") + s;
            for (const std::string& s : m.ignoredColumns) ignored += (ignored.empty() ? "" : ", ") + s;
            for (const std::string& s : m.heldAtDefault) held += (held.empty() ? "" : ", ") + s;
            std::fprintf(stderr, "motion: %s (%zu rows, %s, %g s to %g s): %s\n", args.file.c_str(), table.time.size(),
                         table.inDegrees ? "degrees" : "radians", m.motion.dataStart, m.motion.dataEnd, used.c_str());
            if (args.lowpassHz)
                std::fprintf(stderr, "motion: padded by %d rows at each end, %s, low-pass %g Hz\n", m.motion.padRows,
                             m.motion.resampled ? fmt::format("resampled at {:.9g} s", m.motion.step).c_str()
                                                : "steps already uniform",
                             *args.lowpassHz);
            if (!ignored.empty()) std::fprintf(stderr, "motion: ignored columns: %s\n", ignored.c_str());
            std::string markers;
            for (const std::string& s : m.markerColumns) markers += (markers.empty() ? "" : ", ") + s;
            if (!markers.empty())
                std::fprintf(stderr, "motion: skipped the model's marker locations: %s\n", markers.c_str());
            if (!held.empty()) std::fprintf(stderr, "motion: held at their initial value: %s\n", held.c_str());
        }
        return m;
    } catch (const motion::MotionError& e) {
        std::string what = e.what();
        const std::string tail = "ignore them explicitly";
        if (endsWith(what, tail)) what += " (--ignore-unmatched-columns)";
        throw io::UsageError(what);
    }
}

void checkMotionCoversForCommand(const motion::MotionDrivers& m, double t0, double t1) {
    try {
        motion::checkMotionCovers(m, t0, t1);
    } catch (const motion::MotionError& e) {
        throw io::UsageError(e.what());
    }
}

}  // namespace fsim::cli
