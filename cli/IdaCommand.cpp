// `fatiguesim ida`: static-optimization inverse dynamics with fatigue on a model file.
#include "cli/ActuatorSupport.h"
#include "cli/Commands.h"
#include "cli/IdaFigures.h"
#include "cli/IdaRun.h"
#include "cli/LoadSupport.h"
#include "cli/ModelSupport.h"
#include "cli/MotionSupport.h"
#include "formulations/FormulationFactory.h"
#include "io/UsageError.h"
#include "motion/Processing.h"
#include "motion/RepeatedMotion.h"
#include "viewer/HtmlView.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>

namespace fsim::cli {

namespace {

struct IdaCommandOptions {
    std::string model;
    std::string formulation;
    bool untilFailure = false;
    std::optional<double> duration;
    std::optional<double> rate;
    std::string out;
    bool json = false;
    std::optional<long> injectFailureAtFrame;
    bool view = false;
    bool plot = false;
    MotionArgs motion;
    LoadArgs loads;
    StaticOptimizationArgs so;
    std::optional<double> startTime, endTime;
};

nlohmann::json stateJson(const FatigueState& s) { return {{"MA", s.MA}, {"MR", s.MR}, {"MF", s.MF}}; }

constexpr double kDeg = 180.0 / 3.14159265358979323846;

/// The motion's trial repeated (motion/RepeatedMotion.h) over the model's drivers; prints the blend.
motion::RepeatedMotion repeatForCommand(model::ModelDescription& desc, const motion::MotionDrivers& m,
                                        const MotionArgs& args, bool quiet) {
    motion::RepeatOptions ro;
    if (args.blendSeconds) ro.blendWindow = *args.blendSeconds;
    if (args.maxRepetitions) ro.repetitions = *args.maxRepetitions;
    const double t0 = m.motion.dataStart, t1 = m.motion.dataEnd;
    if (ro.repetitions < 1)
        throw io::UsageError(fmt::format("--max-repetitions must be at least 1, got {}", ro.repetitions));
    if (!(ro.blendWindow > 0) || ro.blendWindow > (t1 - t0) * (1 + 1e-12))
        throw io::UsageError(
            fmt::format("--blend must be in (0, {:.9g}] s (the trial's length), got {} s", t1 - t0, ro.blendWindow));
    motion::RepeatedMotion r;
    try {
        r = motion::repeatMotion(desc, t0, t1, ro, args.file);
    } catch (const motion::MotionError& e) {
        throw io::UsageError(e.what());
    }
    if (!quiet) {
        std::fprintf(stderr,
                     "repeat: the trial %.9g s to %.9g s (period %.9g s), at most %d repetitions, blend %.9g s\n", t0,
                     t1, r.period, r.repetitions, r.blendWindow);
        for (const motion::RepeatedDriver& d : r.drivers)
            std::fprintf(
                stderr, "repeat: %s: end minus start %.6g (%.4g deg), the blend changes q by at most %.6g (%.4g deg)\n",
                d.driver.c_str(), d.jump[0], d.jump[0] * kDeg, d.largestChange, d.largestChange * kDeg);
    }
    return r;
}

nlohmann::json repeatJson(const motion::RepeatedMotion& r, const formulations::IdaSummary& s) {
    nlohmann::json j;
    j["trial_start_s"] = r.start;
    j["period_s"] = r.period;
    j["blend_window_s"] = r.blendWindow;
    j["max_repetitions"] = r.repetitions;
    j["blend_largest_change"] = r.largestChange;
    j["blend_largest_change_deg"] = r.largestChange * kDeg;
    j["blend_largest_change_driver"] = r.largestChangeDriver;
    nlohmann::json per = nlohmann::json::object();
    for (const motion::RepeatedDriver& d : r.drivers)
        per[d.driver] = {{"largest_change", d.largestChange},
                         {"jump_q", d.jump[0]},
                         {"jump_qdot", d.jump[1]},
                         {"jump_qddot", d.jump[2]}};
    j["drivers"] = per;
    if (s.enduranceTime) {
        const double t = *s.enduranceTime - r.start;
        j["time_to_failure_s"] = t;
        j["repetitions"] = t / r.period;
        j["whole_repetitions"] = static_cast<long>(std::floor(t / r.period + 1e-12));
    } else {
        j["time_to_failure_s"] = nullptr;
        j["repetitions"] = nullptr;
        j["whole_repetitions"] = nullptr;
    }
    return j;
}

int runIdaCommand(const IdaCommandOptions& cmdOptions) {
    // First, before the model is read: a signal during a slow set-up (a large model, a sanitizer
    // build) then stops the run after its first frame with valid files, instead of killing it.
    installInterruptHandlers();
    IdaCommandOptions o = cmdOptions;
    o.so = effectiveStaticOptimizationArgs(o.model, cmdOptions.so);
    model::ModelDescription desc = loadModelForCommand(o.model);
    std::optional<motion::MotionDrivers> motion;
    std::optional<motion::RepeatedMotion> repeated;
    const MotionArgs motionArgs = effectiveMotionArgs(o.model, o.motion);
    if (motionArgs.repeat && motionArgs.file.empty())
        throw io::UsageError("--repeat repeats a measured motion: give --motion FILE (or a `motion:` section)");
    if (!motionArgs.repeat && (o.motion.blendSeconds || o.motion.maxRepetitions))
        throw io::UsageError("--blend and --max-repetitions go with --repeat");
    if (!motionArgs.file.empty() || motionArgs.lowpassHz) {
        if (o.untilFailure && !motionArgs.repeat)
            throw io::UsageError(
                "--until-failure runs past the end of any measured motion; give --duration instead, or --repeat to "
                "repeat the trial until it fails");
        if (motionArgs.repeat && o.duration)
            throw io::UsageError("--repeat runs until failure (at most --max-repetitions); it takes no --duration");
        motion = applyMotionForCommand(desc, o.model, motionArgs, o.json);
        if (motionArgs.repeat) repeated = repeatForCommand(desc, *motion, motionArgs, o.json);
    }
    const std::string formulation = o.formulation.empty() ? defaultFormulation(desc) : o.formulation;
    formulations::IdaOptions options = formulations::IdaOptions::fromAnalysis(desc.analysis);
    if (o.rate) {
        if (!(*o.rate > 0) || !std::isfinite(*o.rate))
            throw io::UsageError(fmt::format("--rate must be positive [Hz], got {}", *o.rate));
        options.frameRate = *o.rate;
    }
    if (o.duration) {
        if (!(*o.duration > 0) || !std::isfinite(*o.duration))
            throw io::UsageError(fmt::format("--duration must be positive [s], got {}", *o.duration));
        options.endTime = options.startTime + *o.duration;
    }
    if (o.startTime || o.endTime) {
        if (o.duration) throw io::UsageError("--duration goes without --start-time/--end-time");
        if (o.startTime) options.startTime = *o.startTime;
        if (o.endTime) options.endTime = *o.endTime;
        if (!std::isfinite(options.startTime) || !std::isfinite(options.endTime) ||
            !(options.endTime > options.startTime))
            throw io::UsageError(
                fmt::format("--start-time {} s must be before --end-time {} s", options.startTime, options.endTime));
    }
    options.untilFailure = o.untilFailure;
    if (o.so.activationExponent && !o.so.opensimSo)
        throw io::UsageError("--activation-exponent goes with --opensim-so");
    if (o.so.opensimSo) {
        options.opensimStaticOptimization = true;
        if (o.so.activationExponent) {
            if (!(*o.so.activationExponent >= 2) || !std::isfinite(*o.so.activationExponent))
                throw io::UsageError(
                    fmt::format("--activation-exponent must be >= 2 (the optimizer needs a C2 cost), got {}",
                                *o.so.activationExponent));
            options.activationExponent = *o.so.activationExponent;
        }
        if (o.untilFailure || repeated)
            throw io::UsageError(
                "--opensim-so analyses the motion's own frames; it takes no --until-failure or --repeat");
    }
    if (repeated) {
        // Until failure from the trial's start, at most the repetitions built (the functions end there).
        options.startTime = repeated->start;
        options.untilFailure = true;
        options.maxTime = repeated->period * repeated->repetitions;
        // The muscle geometry is checked on the first two repetitions: every later one is the second.
        desc.analysis.startTime = repeated->start;
        desc.analysis.endTime = repeated->start + repeated->period * std::min(2, repeated->repetitions);
    } else if (motion) {
        checkMotionCoversForCommand(*motion, options.startTime, options.endTime);
        // The formulation checks muscle geometry over the analysis span: the span that is run,
        // inside the motion (beyond its ends the splines only continue as parabolas).
        desc.analysis.startTime = options.startTime;
        desc.analysis.endTime = options.endTime;
        if (o.so.opensimSo) {
            // OpenSim's tool analyses the (processed) motion's own rows, from the last at or
            // before the start to the last at or before the end, as `fatiguesim id` does.
            const std::vector<double>& rows = motion->motion.table.time;
            const auto [first, last] = motion::frameRange(rows, options.startTime, options.endTime);
            options.frameTimes.assign(rows.begin() + static_cast<long>(first),
                                      rows.begin() + static_cast<long>(last) + 1);
            desc.analysis.startTime = std::min(options.startTime, options.frameTimes.front());
        }
    }
    applyActuatorsForCommand(desc, o.model, o.so, o.json);
    const LoadArgs loads = effectiveLoadArgs(o.model, o.loads);
    if (!loads.file.empty() && o.untilFailure)
        throw io::UsageError("--until-failure runs past the end of any measured load; give --duration instead");
    applyExternalLoadsForCommand(desc, loads, options.startTime, options.endTime, o.json);
    if (o.injectFailureAtFrame) {
        if (*o.injectFailureAtFrame < 0)
            throw io::UsageError(fmt::format("--inject-solver-failure-at-frame must be a frame number >= 0, got {}",
                                             *o.injectFailureAtFrame));
        options.injectSolverFailureAtFrame = *o.injectFailureAtFrame;
    }
    const std::string dir = prepareOutputFolder(o.out.empty() ? "results/ida/" + desc.name : o.out);

    std::unique_ptr<formulations::Formulation> f = makeFormulationForCommand(desc, formulation);
    if (!o.json)
        std::fprintf(stderr, "ida[%s]: %s, %s at %g Hz\n", formulation.c_str(), o.model.c_str(),
                     options.untilFailure ? "until the motion fails"
                                          : fmt::format("{} s to {} s", options.startTime, options.endTime).c_str(),
                     options.frameRate);
    if (options.opensimStaticOptimization && !o.json)
        std::fprintf(stderr,
                     "ida[%s]: OpenSim's static-optimization conventions: no passive fibre force, sum a^%g over %zu "
                     "muscles and %zu actuators, %zu frames at the motion's time stamps\n",
                     formulation.c_str(), options.activationExponent, desc.muscles.size(), desc.actuators.size(),
                     options.frameTimes.size());
    // Per actuator over the solved frames: sum of force^2, peak |force| and its time.
    const std::size_t na = desc.actuators.size();
    std::vector<double> actSq(na, 0.0), actPeak(na, 0.0), actPeakTime(na, 0.0);
    int actFrames = 0;
    std::function<void(const formulations::IdaFrame&)> perRepetition;
    int repetitionsDone = 0;
    std::function<void(const formulations::IdaFrame&)> perRepeatFrame;
    if (repeated && !o.json)
        perRepeatFrame = [&](const formulations::IdaFrame& frame) {
            const int k = static_cast<int>(std::floor((frame.time - repeated->start) / repeated->period + 1e-9));
            if (k <= repetitionsDone || frame.status != formulations::FrameStatus::Solved) return;
            repetitionsDone = k;
            double rc = 1.0;
            std::string weakest;
            for (std::size_t m = 0; m < frame.muscles.size() && m < desc.muscles.size(); ++m)
                if (frame.muscles[m].residualCapacity() <= rc) {
                    rc = frame.muscles[m].residualCapacity();
                    weakest = desc.muscles[m].parameters.name;
                }
            std::fprintf(stderr, "repeat: repetition %d done at t = %.3f s, lowest residual capacity %.3f (%s)\n", k,
                         frame.time, rc, weakest.c_str());
        };
    perRepetition = [&](const formulations::IdaFrame& frame) {
        if (frame.status == formulations::FrameStatus::Solved && frame.actuators.size() == na) {
            ++actFrames;
            for (std::size_t a = 0; a < na; ++a) {
                const double F = frame.actuators[a].force;
                actSq[a] += F * F;
                if (std::abs(F) > std::abs(actPeak[a])) actPeak[a] = F, actPeakTime[a] = frame.time;
            }
        }
        if (perRepeatFrame) perRepeatFrame(frame);
    };
    const IdaRunResult r = runIdaToFiles(*f, options, dir, "ida_" + formulation, !o.json, perRepetition);

    const std::string summaryPath = dir + "/summary.json";
    nlohmann::json s;
    s["model"] = o.model;
    if (motion)
        s["motion"] = {
            {"file", motionArgs.file},
            {"lowpass_hz", motionArgs.lowpassHz ? nlohmann::json(*motionArgs.lowpassHz) : nlohmann::json(nullptr)},
            {"gcv", motionArgs.gcv},
            {"ignored_columns", motion->ignoredColumns},
            {"held_at_initial_value", motion->heldAtDefault}};
    if (repeated) {
        s["motion"]["repeat"] = true;
        s["repeat"] = repeatJson(*repeated, r.summary);
    }
    s["formulation"] = formulation;
    s["frames"] = r.summary.frames;
    s["status"] = toString(r.summary.status);
    s["interrupted"] = r.interrupted;
    if (r.interrupted) s["signal"] = interruptSignal();
    s["endurance_time_s"] =
        r.summary.enduranceTime ? nlohmann::json(*r.summary.enduranceTime) : nlohmann::json(nullptr);
    s["last_feasible_time_s"] = std::isfinite(r.summary.lastFeasibleTime) ? nlohmann::json(r.summary.lastFeasibleTime)
                                                                          : nlohmann::json(nullptr);
    s["reason"] = r.summary.reason;
    const bool failed = r.summary.status == formulations::RunStatus::Failed;
    if (failed && r.lastFrame.index >= 0)
        s["failure"] = {{"frame", r.lastFrame.index},
                        {"time_s", r.lastFrame.time},
                        {"solver_status", r.lastFrame.solverStatus},
                        {"iterations", r.lastFrame.iterations}};
    s["peak_activation"] = r.peakActivation;
    {
        // Residual and reserve sizes: what a user checks first.
        nlohmann::json acts = nlohmann::json::object();
        for (std::size_t a = 0; a < na; ++a) {
            const model::CoordinateActuator& A = desc.actuators[a];
            const bool linear =
                desc.joints[static_cast<std::size_t>(A.jointIndex)].motion[static_cast<std::size_t>(A.coordinate)] ==
                model::MotionType::Translational;
            acts[A.name] = {{"unit", linear ? "N" : "N*m"},
                            {"optimal_force", A.optimalForce},
                            {"rms_force", actFrames > 0 ? std::sqrt(actSq[a] / actFrames) : 0.0},
                            {"peak_force", actPeak[a]},
                            {"peak_time_s", actPeakTime[a]}};
        }
        s["actuators"] = acts;
    }
    s["frames_per_second"] = r.framesPerSecond;
    nlohmann::json finals = nlohmann::json::object();
    for (std::size_t m = 0; m < r.summary.finalStates.size() && m < desc.muscles.size(); ++m)
        finals[desc.muscles[m].parameters.name] = stateJson(r.summary.finalStates[m]);
    s["final_state"] = finals;
    s["outputs"] = {{"csv", r.csvPath}, {"sto", r.stoPath}, {"summary", summaryPath}};
    if (o.plot)
        s["outputs"]["figures"] = drawMuscleFatigueFigures(
            desc, r.csvPath, dir, r.summary.enduranceTime,
            repeated ? fmt::format(", {} repeated", desc.name) : fmt::format(", {}", desc.name));
    {
        std::ofstream js(summaryPath);
        js << s.dump(2) << "\n";
    }
    const std::string view = o.view ? viewer::writeRunFolderView(desc, dir, formulation) : "";
    if (o.json) {
        nlohmann::json j;
        j["formulation"] = formulation;
        j["frames"] = r.summary.frames;
        j["status"] = toString(r.summary.status);
        j["endurance_time_s"] = s["endurance_time_s"];
        j["last_feasible_time_s"] = s["last_feasible_time_s"];
        j["interrupted"] = r.interrupted;
        j["reason"] = r.summary.reason;
        if (repeated) j["repeat"] = s["repeat"];
        j["outputs"] = s["outputs"];
        std::cout << j.dump() << std::endl;
    } else {
        fmt::print("ida[{}]: {} after {} frames ({:.0f} frames/s){}\n", formulation, toString(r.summary.status),
                   r.summary.frames, r.framesPerSecond, r.interrupted ? ", interrupted" : "");
        if (r.summary.enduranceTime)
            fmt::print("endurance time: {:.3f} s ({})\n", *r.summary.enduranceTime, r.summary.reason);
        else if (!r.summary.reason.empty()) fmt::print("{}\n", r.summary.reason);
        if (repeated && r.summary.enduranceTime) {
            const nlohmann::json& rj = s["repeat"];
            fmt::print(
                "repeat: failure after {:.3f} repetitions of the {:.4g} s trial ({} whole), {:.3f} s to failure\n",
                rj["repetitions"].get<double>(), repeated->period, rj["whole_repetitions"].get<long>(),
                rj["time_to_failure_s"].get<double>());
        } else if (repeated && r.summary.status == formulations::RunStatus::Completed && !r.interrupted)
            fmt::print(
                "repeat: no failure within the cap of {} repetitions ({:.6g} s): the static optimization "
                "stayed feasible (the muscles do not fatigue enough under this load); raise the load or "
                "--max-repetitions\n",
                repeated->repetitions, repeated->period * repeated->repetitions);
        fmt::print("wrote {}, {}, {}{}\n", r.csvPath, r.stoPath, summaryPath, view.empty() ? "" : ", " + view);
        if (o.plot) {
            std::string list;
            for (const auto& p : s["outputs"]["figures"]) list += (list.empty() ? "" : ", ") + p.get<std::string>();
            fmt::print("figures: {}\n", list);
        }
    }
    // A solver failure is not a result (unlike an infeasible frame): say where and why on stderr,
    // whatever the output mode, and exit with its own status.
    if (failed)
        std::fprintf(stderr,
                     "fatiguesim: ida[%s]: the solver failed at frame %d (t = %.6g s): Ipopt status %s after %d "
                     "iterations; the results end at that frame (exit status %d)\n",
                     formulation.c_str(), r.lastFrame.index, r.lastFrame.time, r.lastFrame.solverStatus.c_str(),
                     r.lastFrame.iterations, io::kExitSolverFailed);
    // Interrupted: the shell convention 128 + signal, so that `fatiguesim ida ... && next` stops.
    if (r.interrupted) return io::exitStatusForSignal(interruptSignal());
    return failed ? io::kExitSolverFailed : io::kExitOk;
}

}  // namespace

void addIdaCommand(CLI::App& app, CommandAction& run) {
    auto o = std::make_shared<IdaCommandOptions>();
    CLI::App* cmd =
        app.add_subcommand("ida", "Static-optimization inverse dynamics with muscle fatigue, frame by frame");
    cmd->footer(
        "Exit status: 0 the run ended (completed, or an infeasible frame: the endurance time); 2 bad input "
        "(nothing run); 3 the solver failed on a frame (summary.json status \"failed\", the files end at that "
        "frame); 128 + signal when stopped by a signal at the end of a frame (130 SIGINT, 143 SIGTERM; the files "
        "are valid and summary.json says \"interrupted\": true); 1 any other error.");
    cmd->add_option("model", o->model, "Model file (YAML)")->required();
    cmd->add_option("--formulation", o->formulation, "natural (the paper's method) or simbody")
        ->check(CLI::IsMember({"natural", "simbody"}));
    auto* until = cmd->add_flag("--until-failure", o->untilFailure, "Run until the motion can no longer be performed");
    auto* duration =
        cmd->add_option("--duration", o->duration, "Analysed time [s] (default: the model's analysis span)");
    until->excludes(duration);
    cmd->add_option("--rate", o->rate, "Frames per second [Hz] (default: the model's frame_rate)");
    cmd->add_option("--out", o->out, "Output folder (default results/ida/<model name>)");
    addMotionOptions(*cmd, o->motion, false);
    addRepeatOptions(*cmd, o->motion);
    addExternalLoadOptions(*cmd, o->loads);
    cmd->add_option("--start-time", o->startTime, "First analysed time [s] (default: the model's analysis start)");
    cmd->add_option("--end-time", o->endTime, "Last analysed time [s] (default: the model's analysis end)");
    cmd->add_option("--actuators", o->so.actuatorsFile,
                    "OpenSim force-set file (.xml) of CoordinateActuators (reserves, pelvis residuals) added to the "
                    "static optimization: control u within [min_control, max_control], force optimal_force * u");
    cmd->add_option("--reserves", o->so.reserves,
                    "Add a reserve actuator of this optimal force [N m, or N] with unbounded control on every driven "
                    "coordinate that has no actuator (OpenSim/Moco's \"add reserves\")");
    cmd->add_flag("--opensim-so", o->so.opensimSo,
                  "OpenSim's StaticOptimization conventions (use_muscle_physiology): force a F0 fL fV cos(alpha) "
                  "without the passive fibre force, cost sum a^p, activations within each muscle's "
                  "[min_control, max_control], frames at the motion's own time stamps; fatigue still scales the "
                  "capacity by RC");
    cmd->add_option("--activation-exponent", o->so.activationExponent,
                    "p of the --opensim-so cost sum a^p (default 2, OpenSim's; >= 2)");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    cmd->add_flag("--plot", o->plot,
                  "Also draw a figure per muscle in the style of the paper's Fig. 5 (OUT/fatigue_<muscle>.png, .svg; "
                  "needs gnuplot)");
    cmd->add_flag("--view", o->view,
                  "Also write OUT/view.html: the run in 3D in one self-contained HTML file (fatiguesim view)");
    cmd->add_option("--inject-solver-failure-at-frame", o->injectFailureAtFrame,
                    "Testing aid (fault injection): give frame N (0-based) a real Ipopt failure (no iteration "
                    "allowed: Maximum_Iterations_Exceeded), so the run stops there as a failed run (exit 3)");
    cmd->callback([o, &run] { run = [o] { return runIdaCommand(*o); }; });
}

}  // namespace fsim::cli
