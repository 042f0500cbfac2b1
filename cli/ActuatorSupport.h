#pragma once
/// @file ActuatorSupport.h
/// `ida`'s static-optimization settings besides the cost: `--opensim-so`, `--activation-exponent`,
/// `--actuators FILE.xml` (an OpenSim force-set file of CoordinateActuators, opensim/OsimForceSet.h)
/// and `--reserves F` (a reserve actuator of optimal force F, control unbounded, on every driven
/// coordinate that has no actuator), each from the command line or else from an overlay's
/// `static_optimization:` section (opensim/OsimOverlay.h).

#include "model/ModelDescription.h"

#include <optional>
#include <string>

namespace fsim::cli {

struct StaticOptimizationArgs {
    bool opensimSo = false;
    std::optional<double> activationExponent;
    std::string actuatorsFile;
    std::optional<double> reserves;  ///< [N m, or N on a translational coordinate]
};

/// The command line's, each field missing there taken from the overlay's section (when the model
/// file is an overlay that has one).
StaticOptimizationArgs effectiveStaticOptimizationArgs(const std::string& modelPath,
                                                       const StaticOptimizationArgs& commandLine);

/// Appends the force-set file's actuators (each coordinate by its OpenSim name or the
/// description's label) and then the reserves to `desc.actuators`; prints one line on stderr
/// unless `quiet`. Throws io::UsageError: the file's own errors, an unknown coordinate
/// ("FILE:LINE: <CoordinateActuator name="x">: ..."), a name a muscle or another actuator has, a
/// non-positive --reserves.
void applyActuatorsForCommand(model::ModelDescription& desc, const std::string& modelPath,
                              const StaticOptimizationArgs& args, bool quiet);

}  // namespace fsim::cli
