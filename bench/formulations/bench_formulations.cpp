// Whole-analysis benchmarks of FatigueSim through formulations/Formulation.h, and the
// aggregation of every benchmark figure into one table and one JSON object (scripts/bench).
//
//   1. elbow IDA to failure (examples/elbow/elbow.yaml): frames/s of the reference loop
//      (IdaOptions::referenceSolver: one cold Ipopt solve per frame) and of the default fastest
//      method, per formulation, same model, same frames; cross-check: largest activation
//      difference <= 1e-6 and equal endurance times.
//   2. the same for the redundant arm bench/models/arm6.yaml (six arm26 muscles, two joints).
//   3. scaling: planar chains of N = 1, 2, 4, ... bodies, two muscles per joint and two
//      biarticular muscles over each pair of neighbouring joints: steady-state microseconds per
//      IDA frame against N and against the number of muscles, and the doubling ratio.
//   5. forward dynamics (Formulation::simulate) of the elbow arm, natural vs Simbody, each
//      against real time.
//   7. full body (bench/models/full_body.yaml: 23 moving joints, 39 coordinates, 92 muscles):
//      the reference loop vs the fastest method over the model's analysis span, cross-checked on
//      every frame as in 1.
//   8. OpenSim's arm26 (examples/arm26_repeat/arm26_repeat.yaml) on its measured 1 s trial
//      repeated 20 times (motion/RepeatedMotion.h), with fatigue: the same figures and
//      cross-check over those repetitions.
//   4, 6 and the memory figure are measured by other programs (bench_plugin, bench_fatigue,
//   /usr/bin/time around `fatiguesim ida`); scripts/bench passes their outputs in and this
//   program puts them in the table and in results/bench/bench.json.
//
// Exit status: 0 if every cross-check passed, 1 if one failed, 2 on a usage or run error.
#include "bench/formulations/BenchSupport.h"
// Every ratio compares two figures measured in this run on the same input.

#include <nlohmann/json.hpp>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef FSIM_SOURCE_DIR
#define FSIM_SOURCE_DIR "."
#endif

namespace {

using namespace fsim::bench;

// ---------------------------------------------------------------------------------------------
// Items 4 and 6: Google Benchmark JSON outputs of bench_plugin and bench_fatigue.
json readJsonFile(const std::string& p) {
    std::ifstream in(p);
    if (!in) throw std::runtime_error("cannot read " + p);
    return json::parse(in);
}
double toUnit(const json& b, const char* key, double nsPer) {
    const std::string unit = b.value("time_unit", "ns");
    const double scale = unit == "ns" ? 1.0 : unit == "us" ? 1e3 : unit == "ms" ? 1e6 : 1e9;
    return b.at(key).get<double>() * scale / nsPer;
}

json plugin(const std::string& p, double& headline) {
    const json j = readJsonFile(p);
    std::map<int, std::map<int, double>> us;  // n -> kind -> CPU us
    for (const json& b : j.at("benchmarks")) {
        if (b.value("run_type", "iteration") != "iteration") continue;
        int kind = 0, n = 0;
        if (std::sscanf(b.at("name").get<std::string>().c_str(), "BM_ForceEvaluation/%d/%d", &kind, &n) == 2)
            us[n][kind] = toUnit(b, "cpu_time", 1e3);
    }
    out("\nSimbody plugin: one force evaluation (realize Dynamics after a q change), CPU [us] (bench_plugin)\n");
    out("  %6s %12s %12s %13s %22s %12s\n", "N", "chain only", "plugin", "CableSpring", "ratio (net of chain)",
        "ratio (raw)");
    json list = json::array();
    headline = kNaN;
    int largest = -1;
    for (const auto& [n, t] : us) {
        if (t.size() < 3) continue;
        const double base = t.at(0), pl = t.at(1), cable = t.at(2);
        const double net = (pl - base) / (cable - base), raw = pl / cable;
        out("  %6d %12.3f %12.3f %13.3f %22.3f %12.3f\n", n, base, pl, cable, net, raw);
        list.push_back({{"muscles", n},
                        {"chain_us", base},
                        {"plugin_us", pl},
                        {"cablespring_us", cable},
                        {"ratio_net_of_chain", net},
                        {"ratio_raw", raw}});
        if (n > largest) {
            largest = n;
            headline = net;
        }
    }
    out("  headline: ratio net of the chain at N = %d: %.3f (target <= %.1f)\n", largest, headline, kTargetPluginRatio);
    return list;
}

json fatigue(const std::string& p, double& headline) {
    const json j = readJsonFile(p);
    out("\nFatigueModel::advance, ns per call (bench_fatigue)\n");
    json list = json::array();
    headline = kNaN;
    for (const json& b : j.at("benchmarks")) {
        if (b.value("run_type", "iteration") != "iteration") continue;
        const std::string name = b.at("name").get<std::string>();
        const double ns = toUnit(b, "cpu_time", 1.0);
        out("  %-34s %9.1f ns\n", name.c_str(), ns);
        list.push_back({{"name", name}, {"ns", ns}});
        if (name.rfind("BM_Advance", 0) == 0) headline = std::isfinite(headline) ? std::max(headline, ns) : ns;
    }
    out("  headline: slowest advance variant %.1f ns\n", headline);
    return list;
}

// "seconds:kilobytes"
std::pair<double, double> parseMemory(const std::string& s) {
    const auto c = s.find(':');
    if (c == std::string::npos) throw std::invalid_argument("--memory-* wants SECONDS:KB, got " + s);
    return {std::stod(s.substr(0, c)), std::stod(s.substr(c + 1))};
}

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> v;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) v.push_back(item);
    return v;
}

void usage() {
    std::fprintf(stderr,
                 "Usage: bench_formulations [options]\n"
                 "  --sections LIST       elbow,arm,full_body,opensim,scaling,fda (default: all six)\n"
                 "  --formulations LIST   natural,simbody (default: both)\n"
                 "  --elbow FILE          elbow model (default examples/elbow/elbow.yaml)\n"
                 "  --arm FILE            redundant arm (default bench/models/arm6.yaml)\n"
                 "  --full-body FILE      full-body-sized model (default bench/models/full_body.yaml)\n"
                 "  --opensim FILE        OpenSim overlay with a measured trial (default\n"
                 "                        examples/arm26_repeat/arm26_repeat.yaml)\n"
                 "  --opensim-repetitions N  repetitions of its trial (default 20)\n"
                 "  --gait FILE           gait2354 overlay with GRF and actuators (default\n"
                 "                        examples/gait2354_so/gait2354_so.yaml)\n"
                 "  --gait-rate HZ        its frame rate (default 600, the GRF's)\n"
                 "  --best-repeats K      runs of the fastest method, median reported (default 3)\n"
                 "  --scaling-min N --scaling-max N   smallest and largest chain (default 1, 128)\n"
                 "  --scaling-formulations LIST  (default natural,simbody)\n"
                 "  --scaling-duration S  simulated seconds per chain (default 2)\n"
                 "  --scaling-budget S    CPU seconds of steady frames per chain run at most (default 3)\n"
                 "  --scaling-repeats K   timed runs per chain, median reported (default 5)\n"
                 "  --scaling-instructions FILE  instructions per chain run (scripts/bench's callgrind pass)\n"
                 "  --scaling-callgrind   only that pass: run the chains under callgrind, dump each run\n"
                 "  --fda-duration S      (default 10)\n"
                 "  --fda-accuracies LIST integrator accuracies of the fda runs (default 1e-8,1e-6)\n"
                 "  --fda-no-reference    skip the untimed 100x tighter fda runs and their checks\n"
                 "  --plugin-json FILE    bench_plugin --benchmark_format=json output\n"
                 "  --fatigue-json FILE   bench_fatigue --benchmark_format=json output\n"
                 "  --memory-short S:KB --memory-long S:KB   peak RSS of two elbow runs\n"
                 "  --out FILE            write the JSON object there (default results/bench/bench.json)\n"
                 "  --json                print the JSON object on stdout (table on stderr)\n");
}

}  // namespace

int main(int argc, char** argv) {
    std::set<std::string> sections{"elbow", "arm", "full_body", "opensim", "scaling", "fda"};
    std::vector<std::string> formulations{"natural", "simbody"};
    std::vector<std::string> scalingFormulations{"natural", "simbody"};
    const std::string src = FSIM_SOURCE_DIR;
    std::string elbowPath = src + "/examples/elbow/elbow.yaml", armPath = src + "/bench/models/arm6.yaml";
    std::string fullBodyPath = src + "/bench/models/full_body.yaml";
    std::string opensimPath = src + "/examples/arm26_repeat/arm26_repeat.yaml";
    int opensimRepetitions = 20;
    std::string gaitPath = src + "/examples/gait2354_so/gait2354_so.yaml";
    double gaitRate = 600.0;
    std::string pluginJson, fatigueJson, outPath = "results/bench/bench.json", memShort, memLong;
    CaseOptions co;
    int scalingMax = 128, scalingMin = 1, scalingRepeats = 5;
    double scalingDuration = 2.0, scalingBudget = 3.0, fdaDuration = 10.0;
    std::string scalingInstructions;
    bool scalingCallgrindOnly = false;
    std::vector<double> fdaAccuracies{1e-8, 1e-6};
    bool fdaReference = true;
    bool jsonOut = false;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            auto next = [&]() -> std::string {
                if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
                return argv[++i];
            };
            if (a == "--sections") {
                const auto v = split(next());
                sections = std::set<std::string>(v.begin(), v.end());
            } else if (a == "--formulations") formulations = split(next());
            else if (a == "--scaling-formulations") scalingFormulations = split(next());
            else if (a == "--elbow") elbowPath = next();
            else if (a == "--arm") armPath = next();
            else if (a == "--full-body") fullBodyPath = next();
            else if (a == "--opensim") opensimPath = next();
            else if (a == "--opensim-repetitions") opensimRepetitions = std::max(1, std::stoi(next()));
            else if (a == "--gait") gaitPath = next();
            else if (a == "--gait-rate") gaitRate = std::stod(next());
            else if (a == "--best-repeats") co.bestRepeats = std::stoi(next());
            else if (a == "--scaling-max") scalingMax = std::stoi(next());
            else if (a == "--scaling-min") scalingMin = std::max(1, std::stoi(next()));
            else if (a == "--scaling-duration") scalingDuration = std::stod(next());
            else if (a == "--scaling-budget") scalingBudget = std::stod(next());
            else if (a == "--scaling-repeats") scalingRepeats = std::stoi(next());
            else if (a == "--scaling-instructions") scalingInstructions = next();
            else if (a == "--scaling-callgrind") scalingCallgrindOnly = true;
            else if (a == "--fda-duration") fdaDuration = std::stod(next());
            else if (a == "--fda-no-reference") fdaReference = false;
            else if (a == "--fda-accuracies") {
                fdaAccuracies.clear();
                for (const std::string& v : split(next())) fdaAccuracies.push_back(std::stod(v));
            } else if (a == "--plugin-json") pluginJson = next();
            else if (a == "--fatigue-json") fatigueJson = next();
            else if (a == "--memory-short") memShort = next();
            else if (a == "--memory-long") memLong = next();
            else if (a == "--out") outPath = next();
            else if (a == "--json") jsonOut = true;
            else if (a == "-h" || a == "--help") {
                usage();
                return 0;
            } else throw std::invalid_argument("unknown option " + a);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_formulations: %s\n", e.what());
        usage();
        return 2;
    }
    if (jsonOut) g_table = stderr;
    if (scalingCallgrindOnly) {
        try {
            scalingCallgrind(scalingMin, scalingMax, scalingFormulations, scalingDuration, 5);
            return 0;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "bench_formulations: %s\n", e.what());
            return 2;
        }
    }
    co.formulations = formulations;

    json result;
    try {
        out("FatigueSim benchmarks. Ratios compare figures measured in this run on the same input.\n");
        if (sections.count("elbow")) result["elbow_ida"] = idaCase("Elbow", elbowPath, co);
        if (sections.count("arm")) result["arm_ida"] = idaCase("Arm6", armPath, co);
        if (sections.count("full_body"))
            result["full_body_ida"] = idaCase("Full body", fullBodyPath, co, /*toFailure=*/false);
        if (sections.count("opensim")) {
            result["opensim_ida"] = opensimIdaCase(opensimPath, opensimRepetitions, co);
            result["opensim_ida"]["gait2354"] = opensimGaitCase(gaitPath, gaitRate, co);
        }
        if (sections.count("scaling")) {
            json extra;
            result["scaling"] = scaling(scalingMin, scalingMax, scalingFormulations, scalingDuration, scalingBudget,
                                        scalingRepeats, extra, scalingInstructions);
            result["scaling_other"] = extra;
        }
        double pluginRatio = kNaN, xia = kNaN;
        if (!pluginJson.empty()) {
            result["plugin"] = plugin(pluginJson, pluginRatio);
            result["plugin_vs_cablespring_ratio"] = number(pluginRatio);
        }
        if (sections.count("fda"))
            result["fda"] = fda(elbowPath, formulations, fdaDuration, fdaAccuracies, fdaReference);
        if (!fatigueJson.empty()) {
            result["xia"] = fatigue(fatigueJson, xia);
            result["xia_ns_per_advance"] = number(xia);
        }
        if (!memShort.empty() && !memLong.empty()) {
            const auto [s1, k1] = parseMemory(memShort);
            const auto [s2, k2] = parseMemory(memLong);
            const double growth = k2 - k1;
            out("\nPeak memory (max RSS, /usr/bin/time) of `fatiguesim ida elbow.yaml --formulation natural`:\n");
            out("  %.0f s analysed: %.0f kB; %.0f s analysed: %.0f kB; growth %.0f kB (%.1f%%) for %.1fx the length\n",
                s1, k1, s2, k2, growth, 100.0 * growth / k1, s2 / s1);
            const bool flat = growth <= std::max(0.05 * k1, 2048.0);
            check("peak memory flat with run length", flat,
                  fmtDouble("%.0f kB", k1) + " -> " + fmtDouble("%.0f kB", k2) + " (limit +max(5%, 2 MB))");
            result["memory"] = {{"short_run_s", s1},
                                {"short_run_max_rss_kb", k1},
                                {"long_run_s", s2},
                                {"long_run_max_rss_kb", k2},
                                {"flat", flat}};
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_formulations: %s\n", e.what());
        return 2;
    }

    // Targets, judged on the figures above.
    out("\nTargets\n");
    json targets = json::array();
    auto target = [&](const std::string& what, double value, double limit, bool atLeast) {
        if (!std::isfinite(value)) return;
        const bool met = atLeast ? value >= limit : value <= limit;
        const double by = atLeast ? limit / value : value / limit;
        out("  %-52s %10.2f  %s %-8g %s\n", what.c_str(), value, atLeast ? ">=" : "<=", limit,
            met ? "met" : fmtDouble("MISSED (by %.2fx)", by).c_str());
        targets.push_back({{"what", what}, {"value", value}, {"limit", limit}, {"met", met}});
    };
    if (result.contains("elbow_ida")) {
        for (const auto& [name, j] : result["elbow_ida"]["per_formulation"].items()) {
            target("elbow " + name + " fastest [frames/s]",
                   j["best_frames_per_s"].is_number() ? j["best_frames_per_s"].get<double>() : kNaN,
                   kTargetElbowFramesPerSecond, true);
            target("elbow " + name + " fastest / reference", j["ratio"].is_number() ? j["ratio"].get<double>() : kNaN,
                   kTargetElbowRatio, true);
        }
    }
    if (result.contains("full_body_ida")) {
        for (const auto& [name, j] : result["full_body_ida"]["per_formulation"].items())
            target("full body " + name + " fastest [frames/s]",
                   j["best_frames_per_s"].is_number() ? j["best_frames_per_s"].get<double>() : kNaN,
                   name == "simbody" ? kTargetFullBodySimbody : kTargetFullBodyNatural, true);
    }
    if (result.contains("opensim_ida")) {
        for (const auto& [name, j] : result["opensim_ida"]["per_formulation"].items())
            target("OpenSim arm26 " + name + " fastest [frames/s]",
                   j["best_frames_per_s"].is_number() ? j["best_frames_per_s"].get<double>() : kNaN,
                   kTargetOpenSimArm26, true);
        if (result["opensim_ida"].contains("gait2354"))
            for (const auto& [name, j] : result["opensim_ida"]["gait2354"]["per_formulation"].items())
                target("OpenSim gait2354 " + name + " fastest [frames/s]",
                       j["best_frames_per_s"].is_number() ? j["best_frames_per_s"].get<double>() : kNaN,
                       kTargetOpenSimGait2354, true);
    }
    if (result.contains("scaling_other") && result["scaling_other"].contains("largest_doubling_ratio"))
        for (const auto& [name, v] : result["scaling_other"]["largest_doubling_ratio"].items())
            target("scaling " + name + ": largest cost ratio when N doubles", v.get<double>(), kTargetDoubling, false);
    if (result.contains("fda"))
        for (const json& r : result["fda"]["runs"]) {
            const double acc = r["accuracy"].get<double>();
            // Speed targets at the two accuracies the targets name (1e-6 and 1e-8).
            const double limit = std::fabs(acc / 1e-6 - 1) < 1e-9   ? kTargetFdaLoose
                                 : std::fabs(acc / 1e-8 - 1) < 1e-9 ? kTargetFdaTight
                                                                    : kNaN;
            for (const std::string& name : formulations)
                if (r.contains(name) && std::isfinite(limit))
                    target("fda " + name + " at accuracy " + fmtDouble("%g", acc) + " [x real time, cpu]",
                           r[name]["x_real_time_cpu"].get<double>(), limit, true);
            if (r.contains("natural_over_simbody_speed"))
                target("fda natural / simbody speed at accuracy " + fmtDouble("%g", acc),
                       r["natural_over_simbody_speed"].get<double>(), 1.0, true);
        }
    if (result.contains("plugin_vs_cablespring_ratio") && result["plugin_vs_cablespring_ratio"].is_number())
        target("plugin / CableSpring (largest N, net of chain)", result["plugin_vs_cablespring_ratio"].get<double>(),
               kTargetPluginRatio, false);
    result["targets"] = targets;

    bool allPassed = true;
    json checks = json::array();
    out("\nCross-checks\n");
    for (const Check& c : g_checks) {
        allPassed = allPassed && c.passed;
        out("  %-6s %s: %s\n", c.passed ? "ok" : "FAILED", c.name.c_str(), c.detail.c_str());
        checks.push_back({{"name", c.name}, {"passed", c.passed}, {"detail", c.detail}});
    }
    result["checks"] = checks;
    result["all_checks_passed"] = allPassed;

    if (!outPath.empty()) {
        std::ofstream f(outPath);
        if (!f) {
            std::fprintf(stderr, "bench_formulations: cannot write %s\n", outPath.c_str());
            return 2;
        }
        f << result.dump(2) << "\n";
        out("\nWrote %s\n", outPath.c_str());
    }
    if (jsonOut) std::cout << result.dump(2) << std::endl;
    out("%s\n", allPassed ? "All cross-checks passed." : "SOME CROSS-CHECKS FAILED.");
    return allPassed ? 0 : 1;
}
