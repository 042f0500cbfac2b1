// The IDA cases of bench_formulations (elbow, arm6, full body): one timed run, and the reference
// loop against the fastest method per formulation with their cross-checks.
#include "bench/formulations/BenchSupport.h"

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

// skip: frames left out of steadyUsPerFrame (the first is a cold Ipopt solve). budget > 0: stop
// the run (observer returns false) once the steady part has lasted `budget` seconds of CPU time
// and has at least 5 frames.
IdaRun runIda(Formulation& f, const IdaOptions& opt, bool keep, int skip, double budget) {
    IdaRun r;
    double tSkip = kNaN, tLast = kNaN;
    int framesAtSkip = 0;
    const double w0 = wallNow(), c0 = cpuNow();
    const IdaSummary s = f.runStaticOptimization(opt, [&](const IdaFrame& fr) {
        ++r.frames;
        if (fr.status == FrameStatus::Solved) ++r.solved;
        if (fr.solverStatus == "Not_Called") ++r.fastPath;
        r.ipoptIterations += fr.iterations;
        if (keep) {
            r.frameStatus.push_back(toString(fr.status));
            std::vector<double> a;
            a.reserve(fr.muscles.size());
            for (const auto& m : fr.muscles) a.push_back(m.activation);
            r.activations.push_back(std::move(a));
            r.objectives.push_back(fr.objective);
            r.solverStatus.push_back(fr.solverStatus);
        }
        const double now = cpuNow();
        if (r.frames == skip) {
            tSkip = now;
            framesAtSkip = r.frames;
        }
        tLast = now;
        return !(budget > 0 && std::isfinite(tSkip) && r.frames >= framesAtSkip + 5 && now - tSkip > budget);
    });
    r.wall = wallNow() - w0;
    r.cpu = cpuNow() - c0;
    r.status = toString(s.status);
    r.endurance = s.enduranceTime;
    r.lastFeasible = s.lastFeasibleTime;
    if (std::isfinite(tSkip) && r.frames > framesAtSkip)
        r.steadyUsPerFrame = 1e6 * (tLast - tSkip) / (r.frames - framesAtSkip);
    return r;
}

json idaCase(const std::string& label, const std::string& path, const CaseOptions& co, bool toFailure) {
    return idaCaseOn(label, model::loadModelFile(path), path, co, toFailure);
}

json idaCaseOn(const std::string& label, const model::ModelDescription& desc, const std::string& path,
               const CaseOptions& co, bool toFailure, const std::function<void(IdaOptions&)>& adjust) {
    json per = json::object();
    json headline;
    double headlineBest = -1;
    const std::string span = toFailure ? std::string("to failure")
                                       : fmtDouble("over %g s", desc.analysis.endTime - desc.analysis.startTime) +
                                             " (the model's analysis span)";
    out("\n%s IDA %s: %s (%d muscles, %d coordinates, %.0f Hz)\n", label.c_str(), span.c_str(), path.c_str(),
        int(desc.muscles.size()), desc.coordinateCount(), desc.analysis.frameRate);
    out("  %-8s %7s %10s %11s %11s %7s %11s %11s %7s %10s %9s %s\n", "formul.", "frames", "endurance", "reference",
        "fastest", "ratio", "reference", "fastest", "ratio", "max|da|", "fast-path", "check");
    out("  %-8s %7s %10s %11s %11s %7s %11s %11s %7s %10s %9s\n", "", "", "[s]", "[fr/s cpu]", "[fr/s cpu]", "cpu",
        "[fr/s wall]", "[fr/s wall]", "wall", "", "frames");
    for (const std::string& name : co.formulations) {
        IdaOptions opt = IdaOptions::fromAnalysis(desc.analysis);
        opt.untilFailure = toFailure;
        if (adjust) adjust(opt);
        std::unique_ptr<Formulation> f = fsim::formulations::makeFormulation(desc, name);

        opt.referenceSolver = true;
        progress(label + " " + name + ": reference loop (one cold Ipopt solve per frame) " + span + " ...");
        const IdaRun ref = runIda(*f, opt, true, 0);
        progress(label + " " + name + ": reference " + std::to_string(ref.frames) + " frames, " +
                 fmtDouble("%.1f", ref.framesPerSecond()) + " frames/s");

        opt.referenceSolver = false;
        std::vector<IdaRun> bests;
        for (int k = 0; k < std::max(1, co.bestRepeats); ++k) {
            progress(label + " " + name + ": fastest method, run " + std::to_string(k + 1) + " ...");
            bests.push_back(runIda(*f, opt, k == 0, 0));
        }
        // The median run by wall time (the first run keeps the activations for the check).
        std::vector<double> walls, cpus;
        for (const IdaRun& b : bests) {
            walls.push_back(b.wall);
            cpus.push_back(b.cpu);
        }
        const double medianWall = median(walls);
        const double medianCpu = median(cpus);
        const IdaRun& best0 = bests.front();
        const double bestWallFps = best0.frames / medianWall;
        const double bestFps = best0.frames / medianCpu;  // headline: process CPU time (one core)

        // Cross-check: same frames, same statuses, same endurance time, activations within 1e-6.
        double maxDiff = 0;
        int compared = 0, worstFrame = -1, worstMuscle = -1;
        int overTolerance = 0;  // frames whose activations differ by more than the tolerance
        bool sameStatus = ref.frames == best0.frames;
        for (int i = 0; i < std::min(ref.frames, best0.frames); ++i) {
            if (ref.frameStatus[i] != best0.frameStatus[i]) sameStatus = false;
            if (ref.frameStatus[i] != "solved" || best0.frameStatus[i] != "solved") continue;
            const auto& a = ref.activations[i];
            const auto& b = best0.activations[i];
            double frameDiff = 0;
            for (std::size_t m = 0; m < std::min(a.size(), b.size()); ++m)
                frameDiff = std::max(frameDiff, std::fabs(a[m] - b[m]));
            if (frameDiff > kActivationTolerance) ++overTolerance;
            for (std::size_t m = 0; m < std::min(a.size(), b.size()); ++m)
                if (std::fabs(a[m] - b[m]) > maxDiff) {
                    maxDiff = std::fabs(a[m] - b[m]);
                    worstFrame = i;
                    worstMuscle = int(m);
                }
            ++compared;
        }
        const bool sameEndurance = ref.endurance.has_value() == best0.endurance.has_value() &&
                                   (!ref.endurance || *ref.endurance == *best0.endurance);
        // To failure both runs must end infeasible; over a fixed span they must end the same way.
        const bool endedAsAsked =
            toFailure ? ref.status == "infeasible" && best0.status == "infeasible" : ref.status == best0.status;
        const bool ok = maxDiff <= kActivationTolerance && sameEndurance && sameStatus && endedAsAsked && compared > 0;
        std::ostringstream detail;
        detail << "max |da| = " << maxDiff << " over " << compared << " frames (limit " << kActivationTolerance << ")";
        if (worstFrame >= 0)
            detail << " at frame " << worstFrame << ", " << desc.muscles[worstMuscle].parameters.name << ": reference "
                   << ref.activations[worstFrame][worstMuscle] << ", fastest "
                   << best0.activations[worstFrame][worstMuscle];
        if (overTolerance > 0) detail << "; " << overTolerance << " frames over the limit";
        detail << "; endurance reference " << (ref.endurance ? fmtDouble("%.4f s", *ref.endurance) : "none")
               << ", fastest " << (best0.endurance ? fmtDouble("%.4f s", *best0.endurance) : "none") << "; status "
               << ref.status << " / " << best0.status << "; frames " << ref.frames << " / " << best0.frames;
        check(label + " " + name + ": reference vs fastest", ok, detail.str());
        const double ratio = bestFps / ref.cpuFramesPerSecond();
        out("  %-8s %7d %10s %11.1f %11.1f %7.1f %11.1f %11.1f %7.1f %10.2e %9d %s\n", name.c_str(), best0.frames,
            best0.endurance ? fmtDouble("%.2f", *best0.endurance).c_str() : "none", ref.cpuFramesPerSecond(), bestFps,
            ratio, ref.framesPerSecond(), bestWallFps, bestWallFps / ref.framesPerSecond(), maxDiff, best0.fastPath,
            ok ? "ok" : "FAILED");

        json j;
        j["baseline_frames_per_s"] = number(ref.cpuFramesPerSecond());
        j["best_frames_per_s"] = number(bestFps);
        j["ratio"] = number(ratio);
        j["max_abs_activation_diff"] = number(maxDiff);
        if (worstFrame >= 0) {
            j["max_diff_frame"] = worstFrame;
            j["max_diff_muscle"] = desc.muscles[worstMuscle].parameters.name;
            j["max_diff_reference_activation"] = ref.activations[worstFrame][worstMuscle];
            j["max_diff_fastest_activation"] = best0.activations[worstFrame][worstMuscle];
            j["frames_over_tolerance"] = overTolerance;
        }
        j["frames"] = best0.frames;
        j["compared_frames"] = compared;
        j["status"] = best0.status;
        j["endurance_time_s"] = best0.endurance ? json(*best0.endurance) : json(nullptr);
        j["reference_endurance_time_s"] = ref.endurance ? json(*ref.endurance) : json(nullptr);
        j["timing"] = "process CPU time (single-threaded: time on one core); wall-clock figures in *_wall_*";
        j["baseline_wall_frames_per_s"] = number(ref.framesPerSecond());
        j["best_wall_frames_per_s"] = number(bestWallFps);
        j["wall_ratio"] = number(bestWallFps / ref.framesPerSecond());
        j["best_wall_s_runs"] = walls;
        j["reference_wall_s"] = ref.wall;
        j["best_fast_path_frames"] = best0.fastPath;
        j["best_ipopt_iterations"] = best0.ipoptIterations;
        j["reference_ipopt_iterations"] = ref.ipoptIterations;
        j["cross_check_passed"] = ok;
        per[name] = j;
        if (bestFps > headlineBest) {
            headlineBest = bestFps;
            headline = j;
            headline["formulation"] = name;
        }
    }
    json res = json::object();
    for (const char* k : {"baseline_frames_per_s", "best_frames_per_s", "ratio", "max_abs_activation_diff"})
        res[k] = headline.contains(k) ? headline[k] : json(nullptr);
    res["formulation"] = headline.contains("formulation") ? headline["formulation"] : json(nullptr);
    res["model"] = path;
    res["per_formulation"] = per;
    return res;
}

}  // namespace fsim::bench
