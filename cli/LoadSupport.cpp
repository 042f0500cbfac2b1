#include "cli/LoadSupport.h"

#include "io/UsageError.h"
#include "motion/ExternalLoadFunctions.h"
#include "opensim/OsimOverlay.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <sstream>

namespace fsim::cli {

void addExternalLoadOptions(CLI::App& cmd, LoadArgs& args) {
    cmd.add_option("--external-loads", args.file,
                   "OpenSim ExternalLoads .xml (with its data file): measured forces, points and torques on bodies "
                   "(ground reactions)");
    cmd.add_option("--loads-lowpass", args.lowpassHz,
                   "Low-pass the load data at HZ as the coordinates are (OpenSim's ID tool leaves them unfiltered)");
}

LoadArgs effectiveLoadArgs(const std::string& modelPath, const LoadArgs& commandLine) {
    if (!commandLine.file.empty()) return commandLine;
    std::ifstream in(modelPath);
    std::ostringstream text;
    text << in.rdbuf();
    if (!opensim::isOverlay(text.str())) return commandLine;
    LoadArgs out = commandLine;
    try {
        const opensim::OverlayModel o = opensim::parseOverlay(text.str(), modelPath);
        if (o.externalLoads) {
            out.file = o.externalLoads->file;
            if (!out.lowpassHz) out.lowpassHz = o.externalLoads->lowpassHz;
        }
    } catch (const std::exception& e) {
        throw io::UsageError(e.what());
    }
    return out;
}

void applyExternalLoadsForCommand(model::ModelDescription& desc, const LoadArgs& args, double t0, double t1,
                                  bool quiet) {
    if (args.file.empty()) {
        if (args.lowpassHz) throw io::UsageError("--loads-lowpass needs --external-loads XML");
        return;
    }
    if (args.lowpassHz && !(*args.lowpassHz > 0))
        throw io::UsageError(fmt::format("--loads-lowpass must be positive, got {}", *args.lowpassHz));
    try {
        const motion::ExternalLoads loads = motion::readExternalLoads(args.file);
        const double d0 = loads.data.time.front(), d1 = loads.data.time.back();
        // 1e-5 s: a resampled motion's time stamps lie off the file's by round-off of its grid.
        if (t0 < d0 - 1e-5 || t1 > d1 + 1e-5)
            throw io::UsageError(
                fmt::format("{}: the load data ({}) span {:.6g} s to {:.6g} s, not the analysed {:.6g} s to {:.6g} s",
                            args.file, loads.dataFile, d0, d1, t0, t1));
        motion::ExternalLoadOptions o;
        o.lowpassHz = args.lowpassHz;
        std::vector<model::ExternalLoad> added = motion::toExternalLoads(loads, desc, o);
        for (model::ExternalLoad& l : added) {
            if (!quiet)
                std::cerr << fmt::format("external load '{}' on {}{}{}\n", l.name, l.body, l.hasForce ? ": force" : "",
                                         l.hasTorque ? (l.hasForce ? " and torque" : ": torque") : "");
            desc.externalLoads.push_back(std::move(l));
        }
    } catch (const motion::MotionError& e) {
        throw io::UsageError(e.what());
    }
}

}  // namespace fsim::cli
