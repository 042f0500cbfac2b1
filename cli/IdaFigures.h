#pragma once
/// @file IdaFigures.h
/// `ida --plot`: one figure per muscle in the style of the paper's Fig. 5 (activation and the
/// three fatigue compartments M_A, M_R, M_F against time, the contractile force on the right-hand
/// axis, the failure instant marked), drawn by gnuplot (io/Plot.h) from the run's CSV.

#include "model/ModelDescription.h"

#include <optional>
#include <string>
#include <vector>

namespace fsim::cli {

/// Writes `<dir>/fatigue_<muscle>.png` and `.svg` per muscle from `csv` (idaColumns layout); the
/// paths written. `failure` [s] is marked when given; `subtitle` ends each title.
std::vector<std::string> drawMuscleFatigueFigures(const model::ModelDescription& desc, const std::string& csv,
                                                  const std::string& dir, std::optional<double> failure,
                                                  const std::string& subtitle);

}  // namespace fsim::cli
