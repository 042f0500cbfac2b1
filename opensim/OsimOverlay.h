#pragma once
/// @file OsimOverlay.h
/// A model file that takes its bodies, joints and muscles from an OpenSim model and adds what an
/// .osim lacks: fatigue rates (per muscle or for all), initial fatigue states, drivers, loads and
/// analysis settings. opensim/README.md documents the format; opensim/overlays/arm26_fatigue.yaml
/// is an example.
///
///     osim: ../models/arm26/arm26.osim   # required, relative to this file
///     drop_wraps: true                   # default false: the wraps are carried (OsimToDescription.h)
///     drop_muscles: true                 # default false: map the skeleton only (no muscles)
///     fatigue: {preset: elbow}           # every muscle; default the paper's rates
///     initial_state: {MA: 0, MR: 1, MF: 0}
///     muscles:                           # per muscle, over the two above
///       BRA: {fatigue: {F: 0.02, R: 0.003}, initial_state: {MA: 0, MR: 0.9, MF: 0.1}}
///     motion: {file: trial.mot, lowpass_hz: 6}  # optional: a measured motion drives the coordinates
///                                        # (also repeat: true, blend_s: 0.25, max_repetitions: 1000)
///     external_loads: {file: grf.xml}           # optional: measured loads (lowpass_hz: the loads' own)
///     static_optimization: {opensim: true, actuators: so_actuators.xml, reserves: 1}  # ida's defaults
///     drivers: ...   loads: ...   analysis: ...   name: ...   description: ...   (as in a model file)
///
/// Everything a model file may hold besides bodies, joints and muscles is read by the model loader
/// itself, so it is checked as strictly and its messages carry the overlay's own lines. Every error
/// is a model::ModelError "FILE:LINE: FIELD: MESSAGE" naming the overlay; an .osim the reader or
/// the mapping refuses gives its own file:line message after the overlay's `osim` line.

#include "model/ModelDescription.h"

#include <optional>
#include <string>
#include <vector>

namespace fsim::opensim {

/// The overlay's `motion` section: what `--motion`, `--lowpass`, `--gcv` and
/// `--ignore-unmatched-columns` say on the command line (motion/MotionDrivers.h applies it; the
/// command line overrides it).
struct OverlayMotion {
    std::string file;  ///< resolved from the overlay's directory
    std::optional<double> lowpassHz;
    bool gcv = false;
    bool ignoreUnmatchedColumns = false;
    /// `repeat: true`: the trial repeated until the static optimization fails (motion/RepeatedMotion.h),
    /// with `blend_s` [s] and `max_repetitions` when given.
    bool repeat = false;
    std::optional<double> blendSeconds;
    std::optional<int> maxRepetitions;
    int line = 0;  ///< of the section
};

/// The overlay's `external_loads` section: what `--external-loads` and `--loads-lowpass` say on
/// the command line (the command line overrides it).
struct OverlayLoads {
    std::string file;  ///< the ExternalLoads .xml, resolved from the overlay's directory
    std::optional<double> lowpassHz;
    int line = 0;  ///< of the section
};

/// The overlay's `static_optimization` section: what `--opensim-so`, `--activation-exponent`,
/// `--actuators` and `--reserves` say on the command line of `ida` (the command line overrides it).
///
///     static_optimization: {opensim: true, activation_exponent: 2, actuators: so_actuators.xml, reserves: 1}
struct OverlayStaticOptimization {
    bool opensim = false;                      ///< OpenSim's conventions (IdaOptions::opensimStaticOptimization)
    std::optional<double> activationExponent;  ///< >= 2, with opensim only
    std::string actuatorsFile;                 ///< a force-set file (OsimForceSet.h), from the overlay's directory
    std::optional<double> reserves;  ///< a reserve of this optimal force on every driven coordinate without one
    int line = 0;                    ///< of the section
};

struct OverlayModel {
    model::ModelDescription description;
    std::string osimFile;              ///< the .osim as resolved from the overlay's directory
    std::vector<std::string> leftOut;  ///< the mapping's approximations (OsimToDescription.h)
    std::optional<OverlayMotion> motion;
    std::optional<OverlayLoads> externalLoads;
    std::optional<OverlayStaticOptimization> staticOptimization;
};

/// True when `text` (a YAML model file) has a top-level `osim:` key.
bool isOverlay(const std::string& text);

/// Reads the overlay at `path`. Throws model::ModelError.
OverlayModel loadOverlayFile(const std::string& path);

/// Same, from text; `path` names it in messages and locates the .osim.
OverlayModel parseOverlay(const std::string& text, const std::string& path);

}  // namespace fsim::opensim
