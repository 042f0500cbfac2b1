#pragma once
/// @file OsimForceSet.h
/// An OpenSim force-set file as OpenSim's tools take it (StaticOptimization's, CMC's and RRA's
/// `force_set_files`, e.g. `gait2354_StaticOptimization_Actuators.xml`): a `<ForceSet>` at the top,
/// or one inside an `<OpenSimDocument>`, whose `<objects>` are CoordinateActuators (name,
/// `coordinate`, `optimal_force` > 0, `min_control` <= `max_control`, either written as a number or
/// an infinity: `-inf`, `Inf`, `infinity`; absent: unbounded). `<defaults>` and `<groups>` are
/// skipped; a disabled actuator (`isDisabled` true, `appliesForce` false) is left out.
///
/// Refused (OsimError "FILE:LINE: <Element name="x">: ..."): any other element among the objects,
/// including PointActuator and TorqueActuator (OpenSim's pelvis residuals FX..MZ are often written
/// so: write them as CoordinateActuators on the pelvis coordinates instead), an actuator without a
/// coordinate, a non-positive optimal force, min_control above max_control, two actuators of one
/// name. The coordinate names are not checked here (the file has no model): the caller resolves
/// them against its model and reports an unknown one at the actuator's line.

#include "opensim/OsimModel.h"

#include <string>
#include <vector>

namespace fsim::opensim {

struct ForceSetFile {
    std::string file;
    std::vector<CoordinateActuator> actuators;  ///< file order; `coordinate` as written (last path component)
};

/// Reads the file at `path`. Throws OsimError.
ForceSetFile readForceSetFile(const std::string& path);
/// Parses `text` as the content of a file called `fileName`.
ForceSetFile parseForceSet(const std::string& text, const std::string& fileName);

}  // namespace fsim::opensim
