#pragma once
/// @file ExternalLoadFunctions.h
/// An ExternalLoads file (ExternalLoads.h) as the description's measured loads
/// (model::ExternalLoad): each ExternalForce that applies its force becomes one load whose force,
/// point and torque components are the natural cubic splines (core::TimeFunction::spline) through
/// the data file's columns, in the file's units (N, m, N m).
///
/// OpenSim's inverse-dynamics tool low-passes only the coordinates
/// (`lowpass_cutoff_frequency_for_coordinates`); it fits the load data as read with splines, and
/// the ExternalLoads' `lowpass_cutoff_frequency_for_load_kinematics` concerns the kinematics of a
/// point expressed in a body, not the force data. So by default the data are used as read; with
/// `lowpassHz` every column is processed as the coordinates are (Processing.h: reflected padding,
/// resampling to uniform steps, the zero-lag 3rd-order Butterworth), and the splines pass through
/// the filtered samples.

#include "model/ModelDescription.h"
#include "motion/ExternalLoads.h"

#include <optional>
#include <vector>

namespace fsim::motion {

struct ExternalLoadOptions {
    std::optional<double> lowpassHz;  ///< [Hz]; none: the data as read
};

/// Throws MotionError ("FILE:LINE: <ExternalForce name="x">: ...") for a body or frame the model
/// does not have, or a force applied to ground.
std::vector<model::ExternalLoad> toExternalLoads(const ExternalLoads& loads, const model::ModelDescription& desc,
                                                 const ExternalLoadOptions& options = {});

/// Reads the file and appends its loads to `desc.externalLoads`; returns how many it added.
std::size_t applyExternalLoads(model::ModelDescription& desc, const std::string& path,
                               const ExternalLoadOptions& options = {});

}  // namespace fsim::motion
