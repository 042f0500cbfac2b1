#pragma once
/// @file AnyModelFile.h
/// One entry point for every kind of model file a user hands to the toolkit: an OpenSim `.osim`
/// (mapped with the default fatigue rates and every coordinate held at its default value,
/// OsimToDescription.h), a YAML overlay that adds fatigue,
/// drivers and loads to an `.osim` (a top-level `osim:` key, OsimOverlay.h), or the project's own
/// YAML model file (model/README.md).

#include "model/ModelDescription.h"

#include <string>

namespace fsim::opensim {

/// Reads the model file at `path`, choosing the reader by the file: `.osim` by its extension, an
/// overlay by its `osim:` key, anything else as a YAML model file. Throws model::ModelError (YAML
/// and overlay files), OsimError (an .osim the reader refuses) or OsimMappingError (a kind of OsimError: an .osim
/// element the model description cannot express), each naming the file and line.
model::ModelDescription loadAnyModelFile(const std::string& path);

}  // namespace fsim::opensim
