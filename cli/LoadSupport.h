#pragma once
/// @file LoadSupport.h
/// `--external-loads XML` and `--loads-lowpass HZ` for the commands that take a measured motion:
/// the ExternalLoads file read and its loads added to the description
/// (motion/ExternalLoadFunctions.h), with every load error as an io::UsageError.

#include "model/ModelDescription.h"

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace fsim::cli {

struct LoadArgs {
    std::string file;                 ///< empty: no external loads
    std::optional<double> lowpassHz;  ///< the load data's own low-pass (OpenSim's tool has none)
};

void addExternalLoadOptions(CLI::App& cmd, LoadArgs& args);

/// The loads a command applies: `--external-loads` and `--loads-lowpass` when `--external-loads` is
/// given; else the overlay's `external_loads:` section (opensim/OsimOverlay.h) with `--loads-lowpass`
/// over it; else none.
LoadArgs effectiveLoadArgs(const std::string& modelPath, const LoadArgs& commandLine);

/// Adds the file's loads to `desc` (nothing without a file); prints on stderr (unless `quiet`)
/// which body each load acts on. Throws io::UsageError for a bad file, a body the model lacks, a
/// `--loads-lowpass` without a file, or load data that do not cover [t0, t1].
void applyExternalLoadsForCommand(model::ModelDescription& desc, const LoadArgs& args, double t0, double t1,
                                  bool quiet);

}  // namespace fsim::cli
