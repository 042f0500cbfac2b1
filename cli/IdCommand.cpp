// `fatiguesim id`: inverse dynamics of a measured motion, as OpenSim's inverse-dynamics tool
// computes it: the generalised force each coordinate needs for the motion, muscles excluded.
#include "cli/Commands.h"
#include "cli/LoadSupport.h"
#include "cli/ModelSupport.h"
#include "cli/MotionSupport.h"
#include "io/ResultTable.h"
#include "io/UsageError.h"
#include "model/ModelLoader.h"
#include "opensim/OsimReader.h"
#include "opensim/OsimToDescription.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>

namespace fsim::cli {

namespace {

struct IdOptions {
    std::string model;
    MotionArgs motion;
    LoadArgs loads;
    std::string formulation = "simbody";
    std::vector<double> timeRange;  ///< OpenSim's time_range: empty, or {t0, t1}
    std::string out;
    bool json = false;
};

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The model for inverse dynamics: an .osim maps with its wrap objects dropped (they shape only
/// muscle paths, and muscles take no part), any other model file as for every command.
model::ModelDescription loadForInverseDynamics(const std::string& path) {
    if (!endsWith(path, ".osim")) return loadModelForCommand(path);
    try {
        return opensim::toModelDescription(opensim::readOsimFile(path), true).description;
    } catch (const model::ModelError& e) {
        throw io::UsageError(e.what());
    } catch (const opensim::OsimError& e) {
        throw io::UsageError(e.what());
    }
}

int runIdCommand(const IdOptions& o) {
    model::ModelDescription desc = loadForInverseDynamics(o.model);
    // OpenSim's tool excludes the muscles (forces_to_exclude: muscles): the efforts are the joint
    // moments of the motion under gravity and the model's own loads.
    desc.muscles.clear();
    const MotionArgs motionArgs = effectiveMotionArgs(o.model, o.motion);
    if (motionArgs.file.empty())
        throw io::UsageError("id needs a measured motion: --motion FILE (or an overlay's `motion:` section)");
    const motion::MotionDrivers m = applyMotionForCommand(desc, o.model, motionArgs, o.json);
    for (model::Driver& d : desc.drivers) d.boundedEffort = false, d.spannedByMuscle = false;
    // OpenSim's rule: the time range clipped to the data, then the rows from the last at or before
    // its start to the last at or before its end.
    double t0 = m.motion.dataStart, t1 = m.motion.dataEnd;
    if (!o.timeRange.empty()) {
        if (!(o.timeRange[0] < o.timeRange[1]))
            throw io::UsageError(
                fmt::format("--time-range needs a start before its end, got {} {}", o.timeRange[0], o.timeRange[1]));
        t0 = std::max(t0, o.timeRange[0]);
        t1 = std::min(t1, o.timeRange[1]);
        if (!(t0 < t1))
            throw io::UsageError(fmt::format("--time-range {} {} lies outside the motion ({} s to {} s)",
                                             o.timeRange[0], o.timeRange[1], m.motion.dataStart, m.motion.dataEnd));
    }
    const auto [first, last] = motion::frameRange(m.motion.table.time, t0, t1);
    const std::vector<double> frames(m.motion.table.time.begin() + static_cast<long>(first),
                                     m.motion.table.time.begin() + static_cast<long>(last) + 1);
    desc.analysis.startTime = std::min(t0, frames.front());
    desc.analysis.endTime = t1;
    applyExternalLoadsForCommand(desc, effectiveLoadArgs(o.model, o.loads), frames.front(), frames.back(), o.json);
    const std::string dir = prepareOutputFolder(o.out.empty() ? "results/id/" + desc.name : o.out);
    std::unique_ptr<formulations::Formulation> f = makeFormulationForCommand(desc, o.formulation);

    const std::vector<std::string> names = coordinateOutputNames(o.model, desc);
    std::vector<io::ResultColumn> columns{{"time", "s"}};
    // OpenSim's names: <coordinate>_moment [N m], or _force [N] for a translational coordinate.
    const std::vector<formulations::CoordinateRef> layout = formulations::coordinateLayout(desc);
    for (std::size_t c = 0; c < names.size(); ++c) {
        const model::Joint& j = desc.joints[static_cast<std::size_t>(layout[c].joint)];
        const auto k = static_cast<std::size_t>(layout[c].coordinate);
        const bool translational = k < j.motion.size() && j.motion[k] == model::MotionType::Translational;
        columns.push_back(translational ? io::ResultColumn{names[c] + "_force", "N"}
                                        : io::ResultColumn{names[c] + "_moment", "N*m"});
    }
    const std::string stem = dir + "/id_" + o.formulation;
    io::ResultTable table(stem + ".csv", stem + ".sto", "Inverse Dynamics", columns);
    std::vector<double> row(columns.size());
    const auto start = std::chrono::steady_clock::now();
    for (double t : frames) {
        const formulations::InverseDynamicsSample s = f->calcInverseDynamics(t, {});
        row[0] = t;
        for (std::size_t k = 0; k < s.driverEfforts.size() && k + 1 < row.size(); ++k) row[k + 1] = s.driverEfforts[k];
        table.append(row);
    }
    table.close();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.json) {
        nlohmann::json j;
        j["formulation"] = o.formulation;
        j["frames"] = frames.size();
        j["start_time_s"] = frames.front();
        j["end_time_s"] = frames.back();
        j["columns"] = nlohmann::json::array();
        for (std::size_t c = 1; c < columns.size(); ++c) j["columns"].push_back(columns[c].label);
        j["outputs"] = {{"csv", stem + ".csv"}, {"sto", stem + ".sto"}};
        std::cout << j.dump() << std::endl;
    } else {
        fmt::print("id[{}]: {} frames, {:.6g} s to {:.6g} s ({:.0f} frames/s)\nwrote {}.csv, {}.sto\n", o.formulation,
                   frames.size(), frames.front(), frames.back(), seconds > 0 ? frames.size() / seconds : 0.0, stem,
                   stem);
    }
    return io::kExitOk;
}

}  // namespace

void addIdCommand(CLI::App& app, CommandAction& run) {
    auto o = std::make_shared<IdOptions>();
    CLI::App* cmd = app.add_subcommand(
        "id", "Inverse dynamics of a measured motion: the moment each coordinate needs, as OpenSim's ID tool");
    cmd->footer(
        "Writes OUT/id_<formulation>.sto (OpenSim Storage) and .csv: time and one <coordinate>_moment [N m] (or "
        "<coordinate>_force [N] for a translational one) column per coordinate, at the motion's own (processed) time "
        "stamps over its span. Muscles are excluded; gravity, "
        "the model file's loads and --external-loads act. Exit status: 0 done; 2 bad input.");
    cmd->add_option("model", o->model, "Model file: .osim, an overlay on one, or a YAML model file")->required();
    addMotionOptions(*cmd, o->motion, false);
    addExternalLoadOptions(*cmd, o->loads);
    cmd->add_option("--formulation", o->formulation, "simbody (default) or natural")
        ->check(CLI::IsMember({"natural", "simbody"}));
    cmd->add_option("--time-range", o->timeRange,
                    "Analysed span T0 T1 [s] (OpenSim's time_range), clipped to the motion (default: all of it)")
        ->expected(2);
    cmd->add_option("--out", o->out, "Output folder (default results/id/<model name>)");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    cmd->callback([o, &run] { run = [o] { return runIdCommand(*o); }; });
}

}  // namespace fsim::cli
