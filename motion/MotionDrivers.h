#pragma once
/// @file MotionDrivers.h
/// A motion file as the drivers of a model description: every joint coordinate follows its column
/// (processed as Processing.h says, in radians, through its natural quintic spline, so q' and q''
/// are the spline's derivatives), or is held at its initial value when the file has no column for
/// it, as OpenSim's inverse-dynamics tool holds a missing coordinate at its default.
///
/// Columns are matched to coordinates by name (`CoordinateName`: the caller lists the names a
/// coordinate answers to, e.g. an OpenSim coordinate name and the description's own label). A
/// column labelled with an OpenSim 4.x state path `/jointset/JOINT/COORDINATE/value` matches
/// COORDINATE; `.../speed` columns are not needed (the speeds are the spline's derivatives) and are
/// skipped. Every other column must name a coordinate, or the motion is refused naming the
/// column and listing the coordinates, unless `ignoreUnmatchedColumns` (OpenSim's tool ignores
/// them; an inverse-kinematics file often carries marker columns too). Two columns for one
/// coordinate, and a file that matches no coordinate at all, are refused.
///
/// A driver the description had for a coordinate keeps its name, bounded_effort and eps and takes
/// the motion's angle; a coordinate without one gets a driver named after its joint (and
/// coordinate index), its effort bounded exactly when a muscle spans the joint, eps 1e-3 N m.

#include "model/ModelDescription.h"
#include "motion/Processing.h"

#include <string>
#include <vector>

namespace fsim::motion {

struct CoordinateName {
    std::string name;  ///< what a column may call it
    int joint = -1;    ///< index into ModelDescription::joints
    int coordinate = 0;
};

struct MotionDriverOptions {
    ProcessingOptions processing;
    bool ignoreUnmatchedColumns = false;
    /// The model's marker names: a column `<marker>_tx`, `_ty` or `_tz` of one of them (OpenSim's
    /// inverse kinematics writes the markers' locations so) is skipped, not refused.
    std::vector<std::string> markers;
};

struct MotionDrivers {
    ProcessedMotion motion;
    std::vector<std::string> matched;         ///< "column -> joint[coordinate]", one per used column
    std::vector<std::string> ignoredColumns;  ///< unmatched (with ignoreUnmatchedColumns) and speed columns
    std::vector<std::string> markerColumns;   ///< `<marker>_tx/_ty/_tz` columns skipped
    std::vector<std::string> heldAtDefault;   ///< coordinates the file does not move, "joint[k]"
    /// The rows OpenSim's tool analyses for the file's own span (Processing.h frameRange): their times.
    std::vector<double> frameTimes;
};

/// Replaces `desc.drivers` with the motion's. Throws MotionError ("FILE:LINE: ..." for a column,
/// naming the label row's line).
MotionDrivers applyMotion(model::ModelDescription& desc, const MotionTable& table,
                          const std::vector<CoordinateName>& names, const MotionDriverOptions& options);

/// Throws MotionError unless [t0, t1] lies within the file's own span (1e-9 s allowed): a motion
/// must cover the analysis span.
void checkMotionCovers(const MotionDrivers& m, double t0, double t1);

}  // namespace fsim::motion
