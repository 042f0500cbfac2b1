// The chain-scaling and forward-dynamics cases of bench_formulations.
#include "bench/formulations/BenchSupport.h"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define FSIM_BENCH_HAVE_CALLGRIND 1
#else
#define FSIM_BENCH_HAVE_CALLGRIND 0
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsim::bench {

// ---------------------------------------------------------------------------------------------
// Item 3: synthetic planar chains. Links of 0.3 m and 1 kg hanging from ground (first joint at
// -90 deg), every joint about z and driven by a small sinusoid (2 deg, 0.2 Hz, phases staggered),
// every driver bounded (the muscles produce all joint moments). Per joint two uniarticular
// muscles (one each side, 4 cm off the link axis); per pair of neighbouring joints two biarticular
// muscles with a via point on the middle link: M = 2 N + 2 (N - 1) muscles.
std::string chainYaml(int N) {
    std::ostringstream y;
    y.precision(10);
    y << "name: chain" << N << "\n"
      << "description: synthetic planar chain of " << N << " links for the scaling benchmark\n"
      << "gravity: [0, -9.80665, 0]\n"
      << "bodies:\n";
    for (int i = 0; i < N; ++i)
        y << "  - {name: b" << i << ", mass: 1.0, center_of_mass: [0.15, 0, 0], inertia: [0.0005, 0.0078, 0.0078]}\n";
    y << "joints:\n";
    for (int i = 0; i < N; ++i) {
        y << "  - name: j" << i
          << "\n    type: revolute\n    parent: " << (i == 0 ? std::string("ground") : "b" + std::to_string(i - 1))
          << "\n    child: b" << i << "\n    parent_frame: {location: [" << (i == 0 ? 0.0 : 0.3) << ", 0, 0]}\n"
          << "    child_frame: {location: [0, 0, 0]}\n    initial_angle_deg: " << (i == 0 ? -90 : 0) << "\n";
    }
    y << "drivers:\n";
    for (int i = 0; i < N; ++i)
        y << "  - {joint: j" << i << ", angle: {type: sinusoid, mean_deg: " << (i == 0 ? -90 : 0)
          << ", amplitude_deg: 2, frequency: 0.2, phase_deg: " << (37 * i) % 360
          << "}, bounded_effort: true, eps: 0.001}\n";
    // A point on the parent side of joint i, `back` behind the joint along the parent's link axis
    // and `side` off it. Ground's "link axis" is +y (the chain hangs along -y).
    auto parentPoint = [](int i, double back, double side) {
        std::ostringstream p;
        if (i == 0) p << "{body: ground, location: [" << side << ", " << back << ", 0]}";
        else p << "{body: b" << i - 1 << ", location: [" << 0.3 - back << ", " << side << ", 0]}";
        return p.str();
    };
    y << "muscles:\n";
    // A joint's gravity moment grows like the square of the chain below it, times the tilt the
    // joints above give it: past 64 links the 10 kN uniarticular muscles (400 N m at 4 cm) cannot
    // hold every frame (the 128-link chain's first frame was infeasible with them 4x and 8x
    // stronger), so chains longer than 64 links get uniarticular muscles (N / 64)^4 stronger
    // (16x at N = 128). Chains up to 64 links are unchanged.
    for (int i = 0; i < N; ++i)
        for (int s = -1; s <= 1; s += 2) {
            const double strength = std::max(1.0, std::pow(N / 64.0, 4));
            y << "  - name: u" << i << (s > 0 ? "f" : "e") << "\n"
              << "    max_isometric_force: " << 10000 * strength
              << "\n    optimal_fiber_length: 0.2\n    tendon_slack_length: 0\n"
              << "    path:\n      - " << parentPoint(i, 0.1, 0.04 * s) << "\n"
              << "      - {body: b" << i << ", location: [0.1, " << 0.04 * s << ", 0]}\n"
              << "    fatigue: {preset: paper}\n";
        }
    for (int i = 0; i + 1 < N; ++i)
        for (int s = -1; s <= 1; s += 2) {
            y << "  - name: bi" << i << (s > 0 ? "f" : "e") << "\n"
              << "    max_isometric_force: 5000\n    optimal_fiber_length: 0.5\n    tendon_slack_length: 0\n"
              << "    path:\n      - " << parentPoint(i, 0.1, 0.05 * s) << "\n"
              << "      - {body: b" << i << ", location: [0.15, " << 0.05 * s << ", 0]}\n"
              << "      - {body: b" << i + 1 << ", location: [0.1, " << 0.05 * s << ", 0]}\n"
              << "    fatigue: {preset: paper}\n";
        }
    y << "analysis: {start_time: 0, end_time: 2, frame_rate: 100, cost: sigma3}\n";
    return y.str();
}

namespace {
/// Fastest vs cold reference on the chains: the bar for the fast path (1e-7).
constexpr double kScalingActivationTolerance = 1e-7;

/// "formulation N" -> instructions per steady frame, from the file scripts/bench writes after
/// its callgrind pass (lines "formulation N instructions frames"); empty when there is none.
std::map<std::string, double> readInstructions(const std::string& path) {
    std::map<std::string, double> perFrame;
    if (path.empty()) return perFrame;
    std::FILE* fp = std::fopen(path.c_str(), "r");
    if (!fp) throw std::runtime_error("cannot read the scaling instruction counts '" + path + "'");
    char name[64];
    int N = 0;
    double instructions = 0, frames = 0;
    while (std::fscanf(fp, "%63s %d %lf %lf", name, &N, &instructions, &frames) == 4)
        if (frames > 0) perFrame[std::string(name) + " " + std::to_string(N)] = instructions / frames;
    std::fclose(fp);
    return perFrame;
}

/// The N-link chain (chainYaml) as a model description.
model::ModelDescription chainModel(int N) {
    return model::parseModel(chainYaml(N), "chain" + std::to_string(N) + ".yaml");
}

/// Its IDA over [0, duration] s (not to failure), the same for the timed and the callgrind runs.
IdaOptions chainIdaOptions(const model::ModelDescription& desc, double duration) {
    IdaOptions opt = IdaOptions::fromAnalysis(desc.analysis);
    opt.startTime = 0;
    opt.endTime = duration;
    opt.untilFailure = false;
    return opt;
}
}  // namespace

void scalingCallgrind(int minN, int maxN, const std::vector<std::string>& formulations, double duration, int skip) {
#if FSIM_BENCH_HAVE_CALLGRIND
    for (const std::string& name : formulations)
        for (int N = minN; N <= maxN; N *= 2) {
            const model::ModelDescription desc = chainModel(N);
            std::unique_ptr<Formulation> f = fsim::formulations::makeFormulation(desc, name);
            const IdaOptions opt = chainIdaOptions(desc, duration);
            progress("scaling instructions " + name + ": N = " + std::to_string(N) + " ...");
            int frames = 0;
            f->runStaticOptimization(opt, [&](const IdaFrame&) {
                // Frames skip+1 .. end are counted: the same steady part as the timed runs.
                if (++frames == skip) {
                    CALLGRIND_ZERO_STATS;
                    CALLGRIND_START_INSTRUMENTATION;
                }
                return true;
            });
            const std::string label =
                "fsim-scaling " + name + " " + std::to_string(N) + " " + std::to_string(frames - skip);
            CALLGRIND_DUMP_STATS_AT(label.c_str());
            CALLGRIND_STOP_INSTRUMENTATION;
        }
#else
    (void)minN, (void)maxN, (void)formulations, (void)duration, (void)skip;
    throw std::runtime_error("--scaling-callgrind: built without valgrind/callgrind.h");
#endif
}

json scaling(int minN, int maxN, const std::vector<std::string>& formulations, double duration, double budget,
             int repeats, json& extra, const std::string& instructionsFile) {
    const std::map<std::string, double> instructions = readInstructions(instructionsFile);
    repeats = std::max(repeats, 1);
    out("\nScaling: planar chains, IDA with fatigue, up to %.0f s at 100 Hz (at most ~%.0f s of CPU time each),\n"
        "steady-state CPU time per frame (frames after the 5th), median of %d runs\n",
        duration, budget, repeats);
    out("  %-8s %6s %8s %13s %10s %12s %14s %10s %9s %s\n", "formul.", "bodies", "muscles", "us/frame", "x(N/2)",
        "us/muscle", "instr./frame", "x(N/2)", "fastpath", "status");
    json natural = json::array();
    extra = json::object();
    std::map<std::string, double> worstDoubling, worstInstrDoubling;
    for (const std::string& name : formulations) {
        json list = json::array();
        double prev = kNaN, prevInstr = kNaN;
        double worst = 0, worstInstr = 0;
        for (int N = minN; N <= maxN; N *= 2) {
            const model::ModelDescription desc = chainModel(N);
            std::unique_ptr<Formulation> f = fsim::formulations::makeFormulation(desc, name);
            const IdaOptions opt = chainIdaOptions(desc, duration);
            progress("scaling " + name + ": N = " + std::to_string(N) + " ...");
            const IdaRun r = runIda(*f, opt, true, 5, budget);
            // The same run again from a fresh formulation; only its time is kept.
            std::vector<double> times{r.steadyUsPerFrame};
            for (int k = 1; k < repeats; ++k) {
                std::unique_ptr<Formulation> again = fsim::formulations::makeFormulation(desc, name);
                times.push_back(runIda(*again, opt, false, 5, budget).steadyUsPerFrame);
            }
            const double us = median(times);
            const auto [fastest, slowest] = std::minmax_element(times.begin(), times.end());
            // The timed frames again, untimed, with one cold Ipopt solve each: every frame the fast
            // path answered must give the reference's activations to 1e-7. The reference runs
            // Ipopt to tol 1e-11: at the model's 1e-9 a cold natural-coordinate solve leaves a
            // muscle that sum sigma^3 does not need at a ~ 4e-6 (N = 1, frame 0) or 1e-3 (N = 4),
            // with an objective 3x the optimum's, where 1e-11 gives the optimum to round-off.
            // Frames Ipopt answered in the timed run are reported, not checked (they are Ipopt's).
            IdaOptions refOpt = opt;
            refOpt.referenceSolver = true;
            refOpt.solver.tolerance = 1e-11;
            refOpt.endTime = opt.startTime + (r.frames - 0.5) / opt.frameRate;  // frames 0 .. r.frames - 1
            progress("scaling " + name + ": N = " + std::to_string(N) + ", cold reference over " +
                     std::to_string(r.frames) + " frames ...");
            const IdaRun ref = runIda(*f, refOpt, true, 0);
            double maxDa = 0, maxDaIpopt = 0;
            int compared = 0, worstFrame = -1, worstMuscle = -1;
            for (int i = 0; i < std::min(ref.frames, r.frames); ++i) {
                if (ref.frameStatus[i] != "solved" || r.frameStatus[i] != "solved") continue;
                if (r.solverStatus[i] != "Not_Called") {
                    for (std::size_t m = 0; m < std::min(ref.activations[i].size(), r.activations[i].size()); ++m)
                        maxDaIpopt = std::max(maxDaIpopt, std::fabs(ref.activations[i][m] - r.activations[i][m]));
                    continue;
                }
                for (std::size_t m = 0; m < std::min(ref.activations[i].size(), r.activations[i].size()); ++m)
                    if (std::fabs(ref.activations[i][m] - r.activations[i][m]) > maxDa) {
                        maxDa = std::fabs(ref.activations[i][m] - r.activations[i][m]);
                        worstFrame = i;
                        worstMuscle = int(m);
                    }
                ++compared;
            }
            std::string worstAt;
            if (worstFrame >= 0) {
                const int i = worstFrame;
                worstAt = fmtDouble(" at frame %.0f", i) + ", " + desc.muscles[worstMuscle].parameters.name +
                          fmtDouble(": reference %.9g", ref.activations[i][worstMuscle]) +
                          fmtDouble(" (objective %.12g, ", ref.objectives[i]) + ref.solverStatus[i] +
                          fmtDouble("), fastest %.9g", r.activations[i][worstMuscle]) +
                          fmtDouble(" (objective %.12g, ", r.objectives[i]) + r.solverStatus[i] + ")";
            }
            check("scaling " + name + " N=" + std::to_string(N) + ": fastest vs cold reference",
                  compared == r.fastPath && ref.frames == r.frames && maxDa <= kScalingActivationTolerance,
                  fmtDouble("max |da| %.2g", maxDa) + " over the " + std::to_string(compared) +
                      " fast-path frames of " + std::to_string(r.frames) + worstAt +
                      fmtDouble("; Ipopt's frames %.2g", maxDaIpopt));
            const double dbl = us / prev;
            if (std::isfinite(dbl)) worst = std::max(worst, dbl);
            const int M = int(desc.muscles.size());
            const auto ic = instructions.find(name + " " + std::to_string(N));
            const double instr = ic == instructions.end() ? kNaN : ic->second;
            const double dblInstr = instr / prevInstr;
            if (std::isfinite(dblInstr)) worstInstr = std::max(worstInstr, dblInstr);
            out("  %-8s %6d %8d %13.1f %10s %12.2f %14s %10s %9d %s\n", name.c_str(), N, M, us,
                std::isfinite(dbl) ? fmtDouble("%.2f", dbl).c_str() : "-", us / M,
                std::isfinite(instr) ? fmtDouble("%.4g", instr).c_str() : "-",
                std::isfinite(dblInstr) ? fmtDouble("%.2f", dblInstr).c_str() : "-", r.fastPath,
                r.status == "completed" && r.solved == r.frames ? "all solved" : r.status.c_str());
            check("scaling " + name + " N=" + std::to_string(N) + ": every frame solved",
                  r.status == "completed" && r.solved == r.frames && r.frames >= 10,
                  std::to_string(r.solved) + " of " + std::to_string(r.frames) + " frames solved, status " + r.status);
            json e;
            e["bodies"] = N;
            e["muscles"] = M;
            e["us_per_frame"] = number(us);
            e["us_per_frame_min"] = number(*fastest);
            e["us_per_frame_max"] = number(*slowest);
            e["timed_runs"] = int(times.size());
            e["doubling_ratio"] = number(dbl);
            e["instructions_per_frame"] = number(instr);
            e["instructions_doubling_ratio"] = number(dblInstr);
            e["frames"] = r.frames;
            e["fast_path_frames"] = r.fastPath;
            e["max_diff_reference_activation"] = number(maxDa);
            e["max_diff_reference_activation_ipopt_frames"] = number(maxDaIpopt);
            list.push_back(e);
            prev = us;
            prevInstr = instr;
        }
        worstDoubling[name] = worst;
        if (worstInstr > 0) worstInstrDoubling[name] = worstInstr;
        out("  %-8s largest doubling ratio %.2f (target <= %.1f)", name.c_str(), worst, kTargetDoubling);
        if (worstInstr > 0) out("; in instructions %.2f", worstInstr);
        out("\n");
        if (name == "natural") natural = list;
        else extra[name] = list;
    }
    json w = json::object();
    for (const auto& [k, v] : worstDoubling) w[k] = v;
    extra["largest_doubling_ratio"] = w;
    if (!worstInstrDoubling.empty()) {
        json wi = json::object();
        for (const auto& [k, v] : worstInstrDoubling) wi[k] = v;
        extra["largest_instructions_doubling_ratio"] = wi;
    }
    if (!natural.is_array() || natural.empty()) natural = extra.value(formulations.front(), json::array());
    return natural;
}

// ---------------------------------------------------------------------------------------------
// Item 5: forward dynamics of the elbow arm (muscles at their model activations, fatigue evolving,
// drivers ignored) against real time. Each run is repeated untimed at a 100x tighter accuracy;
// the coordinates' largest difference from it over the first second is the run's own error.
// Checked: natural's error is at most twice Simbody's at equal accuracy (so "natural at least as
// fast at equal accuracy" compares like with like); the two formulations differ by at most
// twice the sum of their errors; their tighter runs agree better than either run is accurate
// (both converge to one answer). The passive double pendulum (shoulder and elbow free) swings
// through the muscle's passive-force kink and amplifies the local error 100-1000x within a
// second, so errors are far above the accuracy; over the whole 10 s they are reported only.
namespace {
using Trajectory = std::vector<std::pair<double, std::vector<double>>>;

Trajectory simulateElbow(const model::ModelDescription& desc, const std::string& name, double duration, double acc,
                         double* wall, double* cpu) {
    std::unique_ptr<Formulation> f = fsim::formulations::makeFormulation(desc, name);
    fsim::formulations::SimulationOptions so;
    so.duration = duration;
    so.outputInterval = 0.01;
    so.accuracy = acc;
    Trajectory tr;
    const double w0 = wallNow(), c0 = cpuNow();
    f->simulate(so, [&](const fsim::formulations::Sample& s) {
        tr.emplace_back(s.time, s.q);
        return true;
    });
    if (wall) *wall = wallNow() - w0;
    if (cpu) *cpu = cpuNow() - c0;
    return tr;
}

/// Largest |q_a - q_b| over the samples up to tEnd.
double largestDifference(const Trajectory& a, const Trajectory& b, double tEnd) {
    double dq = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        if (a[i].first > tEnd + 1e-9) break;
        for (std::size_t k = 0; k < std::min(a[i].second.size(), b[i].second.size()); ++k)
            dq = std::max(dq, std::fabs(a[i].second[k] - b[i].second[k]));
    }
    return dq;
}
}  // namespace

json fda(const std::string& path, const std::vector<std::string>& formulations, double duration,
         const std::vector<double>& accuracies, bool reference) {
    const model::ModelDescription desc = model::loadModelFile(path);
    const double t0 = desc.analysis.startTime, tFirst = t0 + std::min(1.0, duration);
    out("\nForward dynamics of the elbow arm (%s), %.0f s simulated, output every 10 ms\n", path.c_str(), duration);
    out("  %-8s %9s %10s %12s %12s %16s %16s\n", "formul.", "accuracy", "cpu [s]", "x real time", "x real (cpu)",
        "|dq| 100x tighter", "(whole run)");
    json res = json::object();
    res["model"] = path;
    res["duration_s"] = duration;
    json runs = json::array();
    for (double acc : accuracies) {
        std::map<std::string, Trajectory> traj, tight;
        std::map<std::string, json> byName;
        for (const std::string& name : formulations) {
            progress("fda " + name + ": accuracy " + fmtDouble("%g", acc) + " ...");
            double wall = 0, cpu = 0;
            traj[name] = simulateElbow(desc, name, duration, acc, &wall, &cpu);
            double dFirst = kNaN, dAll = kNaN;
            if (reference) {
                progress("fda " + name + ": accuracy " + fmtDouble("%g", acc / 100) + " (reference, untimed) ...");
                tight[name] = simulateElbow(desc, name, duration, acc / 100, nullptr, nullptr);
                dFirst = largestDifference(traj[name], tight[name], tFirst);
                dAll = largestDifference(traj[name], tight[name], t0 + duration);
            }
            json j;
            j["accuracy"] = acc;
            j["wall_s"] = wall;
            j["cpu_s"] = cpu;
            j["x_real_time"] = duration / wall;
            j["x_real_time_cpu"] = duration / cpu;
            j["max_abs_diff_vs_100x_tighter_first_s_rad"] = number(dFirst);
            j["max_abs_diff_vs_100x_tighter_whole_run_rad"] = number(dAll);
            byName[name] = j;
            out("  %-8s %9.0e %10.3f %12.1f %12.1f %16.2e %16.2e\n", name.c_str(), acc, cpu, duration / wall,
                duration / cpu, dFirst, dAll);
        }
        json r;
        r["accuracy"] = acc;
        for (const std::string& name : formulations) r[name] = byName[name];
        if (byName.count("natural") && byName.count("simbody")) {
            r["natural_over_simbody_speed"] =
                byName["natural"]["x_real_time_cpu"].get<double>() / byName["simbody"]["x_real_time_cpu"].get<double>();
        }
        if (reference && byName.count("natural") && byName.count("simbody")) {
            const double dq = largestDifference(traj["natural"], traj["simbody"], tFirst);
            const double dAll = largestDifference(traj["natural"], traj["simbody"], t0 + duration);
            const double dTight = largestDifference(tight["natural"], tight["simbody"], tFirst);
            const double eN = byName["natural"]["max_abs_diff_vs_100x_tighter_first_s_rad"].get<double>();
            const double eS = byName["simbody"]["max_abs_diff_vs_100x_tighter_first_s_rad"].get<double>();
            r["max_abs_coordinate_diff_first_s_rad"] = number(dq);
            r["max_abs_coordinate_diff_whole_run_rad"] = number(dAll);
            r["max_abs_coordinate_diff_100x_tighter_first_s_rad"] = number(dTight);
            out("  natural vs simbody at accuracy %.0e: speed ratio (cpu) %.2f, max |dq| first second %.2e rad "
                "(whole run %.2e; between the 100x tighter runs %.2e)\n",
                acc, r["natural_over_simbody_speed"].get<double>(), dq, dAll, dTight);
            const std::string at = " at accuracy " + fmtDouble("%g", acc);
            check("fda natural error <= 2x simbody's" + at, eN <= 2 * eS,
                  fmtDouble("%.2e", eN) + " vs " + fmtDouble("%.2e rad", eS) + " (first second, vs 100x tighter)");
            check("fda natural vs simbody <= 2x the sum of their errors" + at, dq <= 2 * (eN + eS),
                  fmtDouble("%.2e rad", dq) + " (limit " + fmtDouble("%.2e", 2 * (eN + eS)) + ")");
            check("fda 100x tighter runs agree better than either run" + at, dTight <= std::max(eN, eS),
                  fmtDouble("%.2e rad", dTight) + " (limit " + fmtDouble("%.2e", std::max(eN, eS)) + ")");
        }
        runs.push_back(r);
    }
    // Headline: the first accuracy.
    if (!runs.empty()) {
        for (const std::string& name : formulations) res[name + "_x_real_time"] = runs[0][name]["x_real_time_cpu"];
        if (runs[0].contains("natural_over_simbody_speed"))
            res["natural_over_simbody_speed"] = runs[0]["natural_over_simbody_speed"];
    }
    res["runs"] = runs;
    return res;
}

}  // namespace fsim::bench
