#pragma once
/// @file NaturalBuilder.h
/// model::ModelDescription -> fsim::nc::Model (natural coordinates, 12 per body).
/// - bodies in description order (nc body b = description body b), inertia tensor as given;
/// - joints in description order (nc joint j = description joint j): fixed -> weld to ground,
///   weld, revolute, universal, spherical; closure joints are ordinary joints (natural
///   coordinates take loops natively); joint frames as in the file (axis = z, reference = x);
/// - drivers from model::TimeFunction (optional; revolute and universal coordinates only:
///   natural_coords has no driver for spherical-joint angles, such drivers are listed in
///   BuildResult::unsupportedDrivers and left out);
/// - gravity, point loads F(t) = scale(t) * force in ground or body axes, muscles along their
///   paths with their activation functions (or constants given by the caller).

#include "natural_coords/Model.h"
#include "validation/ModelDescription.h"

#include <string>
#include <vector>

namespace fsim::validation::natural {

/// nc::TimeFunction with the same values as f (scaled by `scale`; exact for every type, as
/// constant, sinusoid and spline are linear in their values).
nc::TimeFunction toNc(const model::TimeFunction& f, double scale = 1.0);

struct BuildOptions {
    bool drivers = true;  ///< add the description's drivers (rheonomic constraints)
    /// Constant activations per muscle (description order) instead of the activation functions;
    /// empty: the description's activation functions.
    std::vector<double> activations;
};

struct BuildResult {
    nc::Model model;
    std::vector<int> driverIndex;  ///< per description driver: nc driver index, or -1
    std::vector<std::string> unsupportedDrivers;  ///< names of drivers left out (spherical)
};

/// Throws std::runtime_error naming the body/joint/muscle natural_coords refuses.
BuildResult buildNaturalModel(const model::ModelDescription& desc, const BuildOptions& opt = {});

/// "name" of a driver for messages ("driver 2 (elbow)" when it has no name).
std::string driverLabel(const model::ModelDescription& desc, int d);

}  // namespace fsim::validation::natural
