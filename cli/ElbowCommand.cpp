// `fatiguesim elbow`: the paper's elbow case end to end. The static-optimization IDA of
// examples/elbow/elbow.yaml runs until the motion fails, in both formulations, and the results,
// figures and a plain-words reading come out in one folder.
#include "cli/Commands.h"
#include "cli/IdaRun.h"
#include "cli/ModelSupport.h"
#include "formulations/FormulationFactory.h"
#include "io/Plot.h"
#include "io/UsageError.h"
#include "viewer/HtmlView.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#ifndef FSIM_SOURCE_DIR
#define FSIM_SOURCE_DIR "."
#endif

namespace fsim::cli {

namespace {

struct ElbowOptions {
    std::string model = std::string(FSIM_SOURCE_DIR) + "/examples/elbow/elbow.yaml";
    std::string out = "results/elbow";
    std::string formulation = "both";
    std::optional<double> rate;
    bool json = false;
    bool view = false;
};

/// What one formulation's run left, for the summary and the reading.
struct ElbowRun {
    std::string name;
    IdaRunResult result;
    std::vector<double> time, activation, fatigued;  // per solved frame, muscle 0
};

int columnOf(const std::vector<io::ResultColumn>& cols, const std::string& label) {
    for (std::size_t i = 0; i < cols.size(); ++i)
        if (cols[i].label == label) return static_cast<int>(i) + 1;  // gnuplot columns are 1-based
    throw std::runtime_error("no column '" + label + "' in the results");
}

/// Largest activation in [t0, t1] of a run.
double peakBetween(const ElbowRun& r, double t0, double t1) {
    double p = 0.0;
    for (std::size_t k = 0; k < r.time.size(); ++k)
        if (r.time[k] >= t0 && r.time[k] <= t1) p = std::max(p, r.activation[k]);
    return p;
}

void drawFigures(const model::ModelDescription& desc, const std::string& dir, const std::vector<ElbowRun>& runs,
                 std::vector<std::string>& figures) {
    const auto cols = idaColumns(desc);
    const std::string muscle = desc.muscles.at(0).parameters.name;
    const std::string elbowJoint = desc.findJoint("elbow") >= 0 ? "elbow" : desc.joints.back().name;
    const ElbowRun& main = runs.front();
    const std::string csv = main.result.csvPath;
    std::optional<double> failure = main.result.summary.enduranceTime;
    auto both = [&](const std::string& stem, const io::PlotSpec& spec) {
        for (const char* ext : {".png", ".svg"}) {
            const std::string path = dir + "/" + stem + ext;
            io::plotCsv(csv, path, spec);
            figures.push_back(path);
        }
    };
    {
        io::PlotSpec s;
        s.title = "Elbow angle prescribed by the driver (paper Fig. 4b)";
        s.xLabel = "time [s]";
        s.yLabel = "elbow angle [deg]";
        s.series.emplace_back(columnOf(cols, elbowJoint + ".q"), "elbow angle");
        s.series.back().scale = 180.0 / M_PI;
        both("elbow_angle", s);
    }
    {
        io::PlotSpec s;
        s.title = fmt::format("{}: contractile force, activation and fatigue compartments (paper Fig. 5), {}", muscle,
                              main.name);
        s.xLabel = "time [s]";
        s.yLabel = "activation, fraction of motor units";
        s.y2Label = "F_CE [N]";
        s.series.emplace_back(columnOf(cols, muscle + ".F_CE"), "F_CE (right axis)");
        s.series.back().y2 = true;
        s.series.emplace_back(columnOf(cols, muscle + ".activation"), "activation a");
        s.series.emplace_back(columnOf(cols, muscle + ".MA"), "M_A active");
        s.series.emplace_back(columnOf(cols, muscle + ".MR"), "M_R resting");
        s.series.emplace_back(columnOf(cols, muscle + ".MF"), "M_F fatigued");
        if (failure) {
            s.markerX = *failure;
            s.markerLabel = fmt::format("failure {:.1f} s", *failure);
        }
        both("fatigue", s);
    }
    {
        io::PlotSpec s;
        s.title = "Residual capacity against the demanded load";
        s.xLabel = "time [s]";
        s.yLabel = "fraction of the unfatigued maximum";
        s.series.emplace_back(columnOf(cols, muscle + ".RC"), "residual capacity RC = M_A + M_R");
        s.series.emplace_back(columnOf(cols, muscle + ".TL"), "demanded load TL = a RC");
        if (failure) {
            s.markerX = *failure;
            s.markerLabel = fmt::format("motion fails {:.1f} s", *failure);
        }
        both("capacity_vs_demand", s);
    }
    if (runs.size() > 1) {
        io::PlotSpec s;
        s.title = "Activation found by the two formulations";
        s.xLabel = "time [s]";
        s.yLabel = "activation";
        for (const ElbowRun& r : runs) {
            s.series.emplace_back(columnOf(cols, muscle + ".activation"), r.name, &r != &runs.front());
            s.series.back().file = r.result.csvPath;
        }
        both("activation_both", s);
    }
}

int runElbowCommand(const ElbowOptions& o) {
    // First, before the model is read: a signal during a slow set-up (a large model, a sanitizer
    // build) then stops the run after its first frame with valid files, instead of killing it.
    installInterruptHandlers();
    const model::ModelDescription desc = loadModelForCommand(o.model);
    if (desc.muscles.empty()) throw io::UsageError(o.model + ": the elbow case needs at least one muscle");
    const std::string dir = prepareOutputFolder(o.out);
    std::vector<std::string> names;
    if (o.formulation == "both") names = {"natural", "simbody"};
    else names = {o.formulation};

    std::vector<ElbowRun> runs;
    for (const std::string& name : names) {
        std::unique_ptr<formulations::Formulation> f = makeFormulationForCommand(desc, name);
        formulations::IdaOptions options = formulations::IdaOptions::fromAnalysis(desc.analysis);
        options.untilFailure = true;
        if (o.rate) options.frameRate = *o.rate;
        if (!o.json)
            std::fprintf(stderr, "elbow[%s]: static-optimization IDA until the motion fails, %g frames/s\n",
                         name.c_str(), options.frameRate);
        ElbowRun run;
        run.name = name;
        run.result =
            runIdaToFiles(*f, options, dir, "elbow_" + name, !o.json, [&run](const formulations::IdaFrame& fr) {
                if (fr.status != formulations::FrameStatus::Solved || fr.muscles.empty()) return;
                run.time.push_back(fr.time);
                run.activation.push_back(fr.muscles[0].activation);
                run.fatigued.push_back(fr.muscles[0].fatigue.MF);
            });
        runs.push_back(std::move(run));
        if (runs.back().result.interrupted) break;
    }

    double maxDiff = formulations::kNaN;
    if (runs.size() == 2) {
        maxDiff = 0.0;
        const std::size_t n = std::min(runs[0].activation.size(), runs[1].activation.size());
        for (std::size_t k = 0; k < n; ++k)
            maxDiff = std::max(maxDiff, std::fabs(runs[0].activation[k] - runs[1].activation[k]));
    }
    std::vector<std::string> figures;
    drawFigures(desc, dir, runs, figures);

    nlohmann::json summary;
    nlohmann::json forms = nlohmann::json::object();
    for (const ElbowRun& r : runs) {
        nlohmann::json e;
        const auto& s = r.result.summary;
        e["endurance_time_s"] = s.enduranceTime ? nlohmann::json(*s.enduranceTime) : nlohmann::json(nullptr);
        e["last_feasible_time_s"] =
            std::isfinite(s.lastFeasibleTime) ? nlohmann::json(s.lastFeasibleTime) : nlohmann::json(nullptr);
        e["peak_activation"] = r.result.peakActivation;
        const FatigueState fin = s.finalStates.empty() ? FatigueState() : s.finalStates[0];
        e["final_state"] = {{"MA", fin.MA}, {"MR", fin.MR}, {"MF", fin.MF}};
        e["status"] = toString(s.status);
        e["frames"] = s.frames;
        e["frames_per_second"] = r.result.framesPerSecond;
        e["reason"] = s.reason;
        e["outputs"] = {{"csv", r.result.csvPath}, {"sto", r.result.stoPath}};
        forms[r.name] = e;
    }
    summary["formulations"] = forms;
    summary["max_abs_activation_diff"] = std::isnan(maxDiff) ? nlohmann::json(nullptr) : nlohmann::json(maxDiff);
    summary["model"] = o.model;
    summary["figures"] = figures;
    // An interrupted run keeps its files valid but is not a success (exit 128 + signal, as ida).
    bool interrupted = false;
    for (const ElbowRun& x : runs) interrupted = interrupted || x.result.interrupted;
    summary["interrupted"] = interrupted;
    if (interrupted) summary["signal"] = interruptSignal();
    const int status = interrupted ? io::exitStatusForSignal(interruptSignal()) : io::kExitOk;
    const std::string summaryPath = dir + "/summary.json";
    std::ofstream(summaryPath) << summary.dump(2) << "\n";
    if (o.view) {
        const std::string view = viewer::writeRunFolderView(desc, dir, runs.front().name);
        if (!o.json) fmt::print("View: {} (open it in a browser)\n", view);
    }

    if (o.json) {
        std::cout << summary.dump() << std::endl;
        return status;
    }
    const ElbowRun& r = runs.front();
    const auto& s = r.result.summary;
    fmt::print("\nElbow case ({}), results in {}/\n", o.model, dir);
    for (const ElbowRun& x : runs)
        fmt::print("  {:8s} endurance time {}, peak activation {:.3f}, {} frames at {:.0f} frames/s\n", x.name,
                   x.result.summary.enduranceTime ? fmt::format("{:.2f} s", *x.result.summary.enduranceTime) : "none",
                   x.result.peakActivation, x.result.summary.frames, x.result.framesPerSecond);
    if (runs.size() == 2) fmt::print("  largest activation difference between the formulations: {:.2e}\n", maxDiff);
    if (s.enduranceTime && !r.time.empty()) {
        const double period = 4.0;  // the example's motion period; only used for the reading below
        const double first = peakBetween(r, r.time.front(), r.time.front() + period);
        const double last = peakBetween(r, *s.enduranceTime - period, *s.enduranceTime);
        fmt::print(
            "\nWhat happened: the flexors first needed at most {:.0f} % activation per cycle. As fatigued motor "
            "units accumulated (M_F reached {:.0f} %), the nervous system had to recruit more of what was left: "
            "in the last cycle the peak activation was {:.0f} %. At t = {:.1f} s the residual capacity fell below "
            "the load the motion demands, and the movement could no longer be performed.\n",
            100 * first, 100 * r.fatigued.back(), 100 * last, *s.enduranceTime);
    } else {
        fmt::print("\nThe motion stayed feasible for the whole run ({}).\n", s.reason);
    }
    fmt::print("\nFigures: {}\nSummary: {}\n",
               dir + "/fatigue.png (paper Fig. 5), elbow_angle.png, capacity_vs_demand.png", summaryPath);
    if (interrupted)
        fmt::print(stderr, "elbow: interrupted by signal {}; the files above end at the last finished frame\n",
                   interruptSignal());
    return status;
}

}  // namespace

void addElbowCommand(CLI::App& app, CommandAction& run) {
    auto o = std::make_shared<ElbowOptions>();
    CLI::App* cmd = app.add_subcommand("elbow", "The paper's elbow case: IDA with fatigue until the motion fails");
    cmd->footer(
        "Exit status: 0 the runs ended (each to its endurance time or its time limit); 2 bad input; "
        "128 + signal when stopped by a signal (130 SIGINT, 143 SIGTERM; the files written so far are valid and "
        "summary.json says \"interrupted\": true); 1 any other error.");
    cmd->add_option("--model", o->model, "Model file (default examples/elbow/elbow.yaml)");
    cmd->add_option("--out", o->out, "Output folder (default results/elbow)");
    cmd->add_option("--formulation", o->formulation, "natural, simbody or both (default both)")
        ->check(CLI::IsMember({"natural", "simbody", "both"}));
    cmd->add_option("--rate", o->rate, "Frames per second [Hz] (default: the model's frame_rate)");
    cmd->add_flag("--json", o->json, "Print summary.json on stdout");
    cmd->add_flag("--view", o->view,
                  "Also write DIR/view.html: the run in 3D in one self-contained HTML file (fatiguesim view)");
    cmd->callback([o, &run] { run = [o] { return runElbowCommand(*o); }; });
}

}  // namespace fsim::cli
