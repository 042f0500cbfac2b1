#pragma once
/// @file MuscleGeometryCheck.h
/// Refuses a model whose muscles cannot exist on its own motion: a tendon slack length l_s at or
/// above the muscle-tendon length l_MT leaves the fibre no length (l_M cos(alpha) = l_MT - l_s <= 0),
/// and every Hill curve evaluated there would be a number without meaning.

#include "formulations/Formulation.h"

#include <memory>

namespace fsim::formulations {

/// Samples the drivers' motion (Formulation::setDrivenState) at `samples` evenly spaced times over
/// [analysis.startTime, analysis.endTime], both ends included, and requires l_MT(t) - l_s > 0 for
/// every muscle at every sample. Throws model::ModelError naming the model file, the line of the
/// muscle's tendon_slack_length and `muscles[i].tendon_slack_length`, with l_s, the shortest l_MT [m] and the time it occurs [s].
/// Leaves the formulation at the start time's driven state.
void checkTendonSlackLengths(Formulation& formulation, int samples = 201);

/// The same check with the lengths of straight segments between each muscle's path points, placed by
/// `skeleton` (a formulation of `desc` without its muscles, placed on the same drivers' motion);
/// errors name `desc`'s file and lines.
void checkStraightPathSlackLengths(Formulation& skeleton, const model::ModelDescription& desc, int samples = 201);

/// The Simbody formulation of `desc` with its tendon slack lengths checked (checkTendonSlackLengths).
/// The plugin itself refuses a muscle without fibre length when the system is first realised
/// (std::invalid_argument, without the model file's line); then the muscle is found on the straight
/// paths of the skeleton (checkStraightPathSlackLengths) and reported as model::ModelError.
std::unique_ptr<Formulation> makeCheckedSimbodyFormulation(const model::ModelDescription& desc);

/// The same check for a model description on its own (as read from a model file): builds the
/// natural formulation, whose kinematics never refuse a configuration, and checks on it; a model
/// the natural formulation cannot express (NotSupported) is checked on the Simbody formulation.
void checkMuscleGeometry(const model::ModelDescription& desc);

}  // namespace fsim::formulations
