#pragma once
/// @file ReferenceKinematics.h
/// Internal to validation/: the body frames of a tree model at given coordinates, composed joint
/// by joint from the model description's own definitions (model/ModelDescription.h: joint frames,
/// each joint type's rotation and translation, a custom joint's axes and functions), with no
/// formulation involved: the reference the Simbody formulation is checked against on models the
/// natural-coordinate formulation cannot express.

#include "model/ModelDescription.h"

#include <array>
#include <vector>

namespace fsim::validation::detail {

/// A rigid transform: p_G = R p_B + p.
struct RefFrame {
    std::array<std::array<double, 3>, 3> R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    model::Vec3 p{0, 0, 0};
};

/// Every body's frame in ground at q (formulations::coordinateLayout order). Tree models only
/// (std::invalid_argument otherwise).
std::vector<RefFrame> referenceBodyFrames(const model::ModelDescription& d, const std::vector<double>& q);

/// A point fixed on body b [m, body frame] in ground.
model::Vec3 referencePoint(const std::vector<RefFrame>& frames, int body, const model::Vec3& p_B);

}  // namespace fsim::validation::detail
