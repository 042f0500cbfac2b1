#pragma once
// Shared by the whole-analysis benchmarks (bench_formulations.cpp, IdaCases.cpp,
// ScalingAndFda.cpp): clocks, the table and progress output, the cross-checks, one timed IDA run.
#include "formulations/FormulationFactory.h"
#include "model/ModelLoader.h"

#include <nlohmann/json.hpp>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace fsim::bench {

using json = nlohmann::ordered_json;
using fsim::formulations::Formulation;
using fsim::formulations::FrameStatus;
using fsim::formulations::IdaFrame;
using fsim::formulations::IdaOptions;
using fsim::formulations::IdaSummary;
namespace model = fsim::model;

inline constexpr double kActivationTolerance = 1e-6;  // reference vs fastest method
inline const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The targets the figures are judged against.
inline constexpr double kTargetElbowFramesPerSecond = 5000.0;
inline constexpr double kTargetElbowRatio = 50.0;
inline constexpr double kTargetDoubling = 2.2;
inline constexpr double kTargetPluginRatio = 1.5;
inline constexpr double kTargetFullBodySimbody = 5000.0;  // frames/s of the fastest method
inline constexpr double kTargetFullBodyNatural = 2000.0;
/// OpenSim's arm26 on its measured trial with fatigue, fastest method [frames/s].
inline constexpr double kTargetOpenSimArm26 = 20000.0;
inline constexpr double kTargetOpenSimGait2354 = 2000.0;
inline constexpr double kTargetFdaLoose = 100.0;  // x real time (CPU) at integrator accuracy 1e-6
inline constexpr double kTargetFdaTight = 30.0;   // x real time (CPU) at integrator accuracy 1e-8

inline double wallNow() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
inline double cpuNow() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// The table goes to stdout, or to stderr when stdout carries the JSON object (--json).
inline FILE* g_table = stdout;
inline void out(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
inline void out(const char* fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    std::vfprintf(g_table, fmt, ap);
    va_end(ap);
    std::fflush(g_table);
}
// Progress lines (stderr, never mixed into the JSON).
inline void progress(const std::string& s) {
    std::fprintf(stderr, "[bench] %s\n", s.c_str());
    std::fflush(stderr);
}

inline json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/// The middle of v (the upper of the two middle values for an even count); v non-empty.
inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

struct Check {
    std::string name;
    bool passed = false;
    std::string detail;
};
inline std::vector<Check> g_checks;
inline void check(const std::string& name, bool passed, const std::string& detail) {
    g_checks.push_back({name, passed, detail});
    if (!passed) progress("CHECK FAILED: " + name + ": " + detail);
}

inline std::string fmtDouble(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// ---------------------------------------------------------------------------------------------
// One IDA run, timed, with what the cross-check and the profile need.
struct IdaRun {
    int frames = 0;
    int solved = 0;
    int fastPath = 0;          // frames verified by the active-set fast path (Ipopt not called)
    long ipoptIterations = 0;  // over all frames
    std::string status;
    std::optional<double> endurance;
    double lastFeasible = kNaN;
    double wall = 0, cpu = 0;        // the whole runStaticOptimization call (build included)
    double steadyUsPerFrame = kNaN;  // process CPU time, frames after the first `skip`
    std::vector<std::string> frameStatus;
    std::vector<std::vector<double>> activations;  // per frame (kept only when asked)
    std::vector<double> objectives;                // per frame (kept only when asked)
    std::vector<std::string> solverStatus;         // per frame: Ipopt's status or "Not_Called"

    double framesPerSecond() const { return wall > 0 ? frames / wall : kNaN; }
    double cpuFramesPerSecond() const { return cpu > 0 ? frames / cpu : kNaN; }
};

// skip: frames left out of steadyUsPerFrame (the first is a cold Ipopt solve). budget > 0: stop
// the run (observer returns false) once the steady part has lasted `budget` seconds of CPU time
// and has at least 5 frames.
IdaRun runIda(Formulation& f, const IdaOptions& opt, bool keep, int skip, double budget = 0);

// ---------------------------------------------------------------------------------------------
// Items 1, 2 and 7: reference loop vs fastest method, per formulation.
struct CaseOptions {
    std::vector<std::string> formulations;
    int bestRepeats = 3;
};
/// Items 1, 2 and 7: reference loop vs fastest method, per formulation
/// (IdaCases.cpp); toFailure: until the motion fails, else over the model's analysis span.
json idaCase(const std::string& label, const std::string& path, const CaseOptions& co, bool toFailure = true);
/// The same on a description already prepared (`path` names it in the output).
/// `adjust`, if given, changes the options of every run (e.g. OpenSim's conventions).
json idaCaseOn(const std::string& label, const model::ModelDescription& desc, const std::string& path,
               const CaseOptions& co, bool toFailure, const std::function<void(IdaOptions&)>& adjust = {});
/// OpenSim's arm26 on its measured trial (an overlay with a `motion:` section, e.g.
/// examples/arm26_repeat/arm26_repeat.yaml), the trial repeated `repetitions` times
/// (motion/RepeatedMotion.h), with fatigue, over those repetitions: idaCaseOn's figures
/// (OpenSimCase.cpp).
json opensimIdaCase(const std::string& overlayPath, int repetitions, const CaseOptions& co);
/// gait2354 walking with its ground reactions under OpenSim's static-optimization conventions with
/// the overlay's residuals and reserves (examples/gait2354_so/gait2354_so.yaml), frames at `frameRate`
/// over the overlay's window, fatigue evolving: idaCaseOn's figures for the Simbody formulation, and
/// the natural formulation's refusal as its status (OpenSimGaitCase.cpp).
json opensimGaitCase(const std::string& overlayPath, double frameRate, const CaseOptions& co);
/// Item 3: IDA cost of synthetic planar chains against their size (ScalingAndFda.cpp).
/// Each chain's timed run is made `repeats` times and the median CPU time per frame reported
/// (one run of the small chains lasts a few ms, so one interruption decides a single run).
/// `instructionsFile`: instruction counts of scalingCallgrind's run (scripts/bench), or empty.
json scaling(int minN, int maxN, const std::vector<std::string>& formulations, double duration, double budget,
             int repeats, json& extra, const std::string& instructionsFile = {});
/// The same chains under `valgrind --tool=callgrind --instr-atstart=no`: each run's frames after
/// the first `skip` are instrumented and dumped with the description
/// "fsim-scaling <formulation> <N> <frames>" (scripts/bench reads the dumps' totals).
void scalingCallgrind(int minN, int maxN, const std::vector<std::string>& formulations, double duration, int skip);
/// Item 5: forward dynamics of the elbow arm against real time (ScalingAndFda.cpp).
/// `reference`: also run each case untimed at a 100x tighter accuracy and check the answers
/// (off: timing only, e.g. under callgrind).
json fda(const std::string& path, const std::vector<std::string>& formulations, double duration,
         const std::vector<double>& accuracies, bool reference = true);

}  // namespace fsim::bench
