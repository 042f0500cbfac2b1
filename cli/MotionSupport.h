#pragma once
/// @file MotionSupport.h
/// `--motion FILE`, `--lowpass HZ`, `--gcv` and `--ignore-unmatched-columns` for the commands that take a
/// measured motion (id, ida, simulate): the motion file read, processed and made the model's
/// drivers (motion/MotionDrivers.h), with every motion error as an io::UsageError.

#include "model/ModelDescription.h"
#include "motion/MotionDrivers.h"
#include "opensim/OsimOverlay.h"

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace fsim::cli {

struct MotionArgs {
    std::string file;                 ///< empty: no motion
    std::optional<double> lowpassHz;  ///< OpenSim's lowpass_cutoff_frequency_for_coordinates
    bool ignoreUnmatchedColumns = false;
    bool gcv = false;  ///< GCV-smoothed coordinate splines instead of interpolating ones
    /// ida only: the trial repeated until the static optimization fails (motion/RepeatedMotion.h).
    bool repeat = false;
    std::optional<double> blendSeconds;  ///< the blend window [s] (default 0.25 s)
    std::optional<int> maxRepetitions;   ///< the cap of a repeated run (default 1000)
};

/// The overlay (YAML next to an .osim) at modelPath, parsed; nullopt when the file is not an
/// overlay. A bad overlay is an io::UsageError naming file, line and key.
std::optional<opensim::OverlayModel> readOverlayForCommand(const std::string& modelPath);

/// The motion a command runs: `--motion` and its flags when `--motion` is given; else the model
/// file's own (an overlay's `motion:` section, opensim/OsimOverlay.h) with `--lowpass`, `--gcv`
/// and `--ignore-unmatched-columns` from the command line over it; else none (empty file).
MotionArgs effectiveMotionArgs(const std::string& modelPath, const MotionArgs& commandLine);

/// Adds the four options to `cmd` (`--motion` required when `required`).
void addMotionOptions(CLI::App& cmd, MotionArgs& args, bool required);

/// Adds `--repeat`, `--blend S` and `--max-repetitions N` (ida).
void addRepeatOptions(CLI::App& cmd, MotionArgs& args);

/// The names a motion column may give each coordinate of `desc`: the description's coordinate
/// labels (formulations::coordinateLayout) and, for an .osim or an overlay on one, the OpenSim
/// coordinate names of the joints of the same name.
std::vector<motion::CoordinateName> coordinateNamesForModel(const std::string& modelPath,
                                                            const model::ModelDescription& desc);

/// The OpenSim coordinate name of each coordinate of `desc` in coordinateLayout order (the label
/// where the model file gives none).
std::vector<std::string> coordinateOutputNames(const std::string& modelPath, const model::ModelDescription& desc);

/// Reads `args.file` and replaces desc's drivers with the motion's; prints on stderr (unless
/// `quiet`) which columns drive which coordinates, what is ignored and what is held. Throws
/// io::UsageError for a bad motion file, a low-pass without a motion, or a cutoff that is not
/// positive.
motion::MotionDrivers applyMotionForCommand(model::ModelDescription& desc, const std::string& modelPath,
                                            const MotionArgs& args, bool quiet);

/// io::UsageError unless the motion covers [t0, t1].
void checkMotionCoversForCommand(const motion::MotionDrivers& m, double t0, double t1);

}  // namespace fsim::cli
