// `fatiguesim simulate`: forward dynamics of a model file with fatiguing muscles.
#include "cli/Commands.h"
#include "cli/LoadSupport.h"
#include "cli/ModelSupport.h"
#include "cli/MotionSupport.h"
#include "formulations/FormulationFactory.h"
#include "io/UsageError.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

namespace fsim::cli {

namespace {

struct SimulateOptions {
    std::string model;
    std::string formulation;
    std::optional<double> duration;
    std::optional<double> rate;
    std::string out;
    bool json = false;
    MotionArgs motion;
    LoadArgs loads;
};

int runSimulateCommand(const SimulateOptions& o) {
    // First, before the model is read: a signal during a slow set-up (a large model, a sanitizer
    // build) then stops the run after its first frame with valid files, instead of killing it.
    installInterruptHandlers();
    model::ModelDescription desc = loadModelForCommand(o.model);
    const MotionArgs motionArgs = effectiveMotionArgs(o.model, o.motion);
    if (!motionArgs.file.empty() || motionArgs.lowpassHz) {
        // Forward dynamics ignores drivers: the motion gives the initial angles and rates, q(t0) and
        // q'(t0) of its splines (coordinates without a column keep theirs).
        const std::vector<model::Driver> ownDrivers = desc.drivers;
        const motion::MotionDrivers m = applyMotionForCommand(desc, o.model, motionArgs, o.json);
        const double t0 = desc.analysis.startTime;
        checkMotionCoversForCommand(m, t0, t0);
        for (const model::Driver& d : desc.drivers) {
            model::Joint& j = desc.joints[static_cast<std::size_t>(d.jointIndex)];
            j.initialAngles[static_cast<std::size_t>(d.coordinate)] = d.angle.value(t0);
            j.initialRates[static_cast<std::size_t>(d.coordinate)] = d.angle.derivative(t0);
        }
        desc.drivers = ownDrivers;
    }
    const std::string formulation = o.formulation.empty() ? defaultFormulation(desc) : o.formulation;
    formulations::SimulationOptions options;
    options.duration = o.duration ? *o.duration : desc.analysis.endTime - desc.analysis.startTime;
    const double rate = o.rate ? *o.rate : desc.analysis.frameRate;
    if (!(options.duration > 0) || !std::isfinite(options.duration))
        throw io::UsageError(fmt::format("--duration must be positive [s], got {}", options.duration));
    if (!(rate > 0) || !std::isfinite(rate))
        throw io::UsageError(fmt::format("--rate must be positive [Hz], got {}", rate));
    options.outputInterval = 1.0 / rate;
    applyExternalLoadsForCommand(desc, effectiveLoadArgs(o.model, o.loads), desc.analysis.startTime,
                                 desc.analysis.startTime + options.duration, o.json);
    const std::string dir = prepareOutputFolder(o.out.empty() ? "results/simulate/" + desc.name : o.out);
    std::unique_ptr<formulations::Formulation> f = makeFormulationForCommand(desc, formulation);

    const std::string stem = dir + "/simulate_" + formulation;
    io::ResultTable table(stem + ".csv", stem + ".sto", desc.name + " forward dynamics (" + formulation + ")",
                          simulationColumns(desc));
    std::vector<double> row;
    double energy0 = formulations::kNaN, maxDrift = 0.0, maxConstraint = 0.0, tEnd = 0.0;
    bool interrupted = false;
    const auto start = std::chrono::steady_clock::now();
    f->simulate(options, [&](const formulations::Sample& s) {
        simulationRow(desc, s, row);
        table.append(row);
        if (std::isnan(energy0)) energy0 = s.energy;
        if (std::isfinite(s.energy)) maxDrift = std::max(maxDrift, std::fabs(s.energy - energy0));
        if (std::isfinite(s.constraintError)) maxConstraint = std::max(maxConstraint, s.constraintError);
        tEnd = s.time;
        if (interruptRequested()) {
            interrupted = true;
            return false;
        }
        return true;
    });
    table.close();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.json) {
        nlohmann::json j{{"formulation", formulation},
                         {"samples", table.rows()},
                         {"end_time_s", tEnd},
                         {"interrupted", interrupted},
                         {"max_constraint_error", maxConstraint},
                         {"max_energy_change_J", maxDrift},
                         {"wall_time_s", wall},
                         {"outputs", {{"csv", stem + ".csv"}, {"sto", stem + ".sto"}}}};
        std::cout << j.dump() << std::endl;
    } else {
        fmt::print(
            "simulate[{}]: {} samples to t = {:.3f} s in {:.2f} s wall{}; largest constraint error {:.2e}, "
            "energy change {:.3e} J (muscles do work when active)\n",
            formulation, table.rows(), tEnd, wall, interrupted ? " (interrupted)" : "", maxConstraint, maxDrift);
        fmt::print("wrote {}.csv, {}.sto\n", stem, stem);
    }
    // Interrupted: the files are valid up to the last sample, but the run is not a success.
    return interrupted ? io::exitStatusForSignal(interruptSignal()) : io::kExitOk;
}

}  // namespace

void addSimulateCommand(CLI::App& app, CommandAction& run) {
    auto o = std::make_shared<SimulateOptions>();
    CLI::App* cmd = app.add_subcommand("simulate", "Forward dynamics of a model file with fatiguing muscles");
    cmd->footer(
        "Exit status: 0 the simulation reached its end; 2 bad input; 128 + signal when stopped by a signal "
        "(130 SIGINT, 143 SIGTERM; the CSV and .sto end at the last sample); 1 any other error.");
    cmd->add_option("model", o->model, "Model file (YAML)")->required();
    cmd->add_option("--formulation", o->formulation, "simbody or natural (default: the model's, else natural)")
        ->check(CLI::IsMember({"natural", "simbody"}));
    cmd->add_option("--duration", o->duration, "Simulated time [s] (default: the model's analysis span)");
    cmd->add_option("--rate", o->rate, "Output samples per second [Hz] (default: the model's frame_rate)");
    cmd->add_option("--out", o->out, "Output folder (default results/simulate/<model name>)");
    addMotionOptions(*cmd, o->motion, false);
    addExternalLoadOptions(*cmd, o->loads);
    cmd->add_flag("--json", o->json, "Print one JSON object");
    cmd->callback([o, &run] { run = [o] { return runSimulateCommand(*o); }; });
}

}  // namespace fsim::cli
