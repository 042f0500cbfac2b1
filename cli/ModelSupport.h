#pragma once
/// @file ModelSupport.h
/// What the model-based subcommands (simulate, ida, elbow) share: loading a model file with
/// user-facing errors, preparing an output folder before any work starts, stopping cleanly on
/// SIGINT/SIGTERM, and the columns of the result tables.

#include "formulations/Formulation.h"
#include "io/ResultTable.h"

#include <memory>
#include <string>
#include <vector>

namespace fsim::cli {

/// Loads and checks a model file: a model file (.yaml), an overlay on an OpenSim model (a .yaml with
/// `osim:`, opensim/OsimOverlay.h) or an OpenSim model (.osim, mapped with the paper's fatigue
/// rates; opensim/OsimToDescription.h). Any error becomes an io::UsageError with its
/// "FILE:LINE: field:" message.
model::ModelDescription loadModelForCommand(const std::string& path);

/// formulations::makeFormulation for a command: an unknown formulation name and a model the
/// formulation refuses (a ModelError, e.g. a tendon slack length the muscle path never exceeds)
/// become an io::UsageError (exit status 2) with the same message.
std::unique_ptr<formulations::Formulation> makeFormulationForCommand(const model::ModelDescription& desc,
                                                                     const std::string& name);

/// Creates `dir` (and parents) and checks that a file can be written in it; throws io::UsageError
/// naming the folder otherwise. Returns the folder path.
std::string prepareOutputFolder(const std::string& dir);

/// Installs SIGINT/SIGTERM handlers that only set a flag, so a long run can stop at the end of
/// the current frame and close its files. interruptRequested() reads the flag.
void installInterruptHandlers();
bool interruptRequested();
/// The signal that set the flag (0 if none).
int interruptSignal();

/// Result-table columns and rows for a static-optimization IDA frame (see IdaCommand.cpp). The row
/// of a "failed" frame has nan for what only the solver gives (activation, force, F_CE, stress, TL,
/// driver efforts, reactions) and keeps time, q, F_PE, the fatigue state, status and iterations.
std::vector<io::ResultColumn> idaColumns(const model::ModelDescription& desc);
void idaRow(const model::ModelDescription& desc, const formulations::IdaFrame& f, std::vector<double>& row);
/// Numeric frame status used in tables: 0 solved, 1 infeasible, 2 failed.
double statusCode(formulations::FrameStatus status);

/// Result-table columns and rows for a forward-simulation sample (see SimulateCommand.cpp): time, q,
/// u, per muscle activation, length, F_CE, F_PE, TL, MA, MR, MF, RC, then energy and constraint error.
std::vector<io::ResultColumn> simulationColumns(const model::ModelDescription& desc);
void simulationRow(const model::ModelDescription& desc, const formulations::Sample& s, std::vector<double>& row);

/// "natural" unless the model's analysis names "simbody" or the model has what only the Simbody
/// formulation expresses (planar or custom joints, coordinate couplers).
std::string defaultFormulation(const model::ModelDescription& desc);

}  // namespace fsim::cli
