// Faults: SIGINT / SIGTERM during `fatiguesim ida --until-failure` leave valid CSV and .sto
// files ending at the last finished frame and summary.json with "interrupted": true, and exit with
// 128 + signal; a real Ipopt failure injected mid-run (--inject-solver-failure-at-frame) stops the
// run there with valid files, summary.json status "failed" and exit 3, in both formulations; an
// output folder that cannot be written is reported before any work starts.
#include "ToolRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <thread>
#include <vector>

using namespace hardening;

namespace {

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string l; std::getline(ss, l);) out.push_back(l);
    return out;
}

std::vector<double> fields(const std::string& line, char sep) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, sep);) {
        char* end = nullptr;
        const double x = std::strtod(f.c_str(), &end);
        EXPECT_TRUE(!f.empty() && end == f.c_str() + f.size()) << "not a number: '" << f << "' in " << line;
        v.push_back(x);
    }
    return v;
}

/// The elbow model with a 5 N hand load instead of 100 N: feasible for well over an hour of motion,
/// so `--until-failure` is still running when the signal comes (the 100 N model fails at t = 63 s,
/// under 0.5 s of computing in an optimised build).
std::string lightElbow() {
    std::string text = readFile(sourceDir() + "/examples/elbow/elbow.yaml");
    const std::string heavy = "force: [0, -100, 0]";
    EXPECT_NE(text.find(heavy), std::string::npos);
    text.replace(text.find(heavy), heavy.size(), "force: [0, -5, 0]");
    const fs::path p = scratch() / "elbow_light.yaml";
    writeFile(p, text);
    return p.string();
}

/// Whether the run writing into `out` has started: its output folder holds a file.
bool startedWriting(const fs::path& out) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out, ec))
        if (e.is_regular_file(ec)) return true;
    return false;
}

/// Starts `fatiguesim ida LIGHT_ELBOW --until-failure --out OUT`, sends `sig` 0.3 s after the run
/// has started writing (at most 30 s of waiting for that), returns the status (SIGKILL and -1 if it
/// has not stopped 30 s after the signal). A fixed delay from the start was not enough: a
/// sanitizer build of the tool takes ~0.6 s to reach main.
int interruptedRun(int sig, const fs::path& out, std::vector<std::string> args = {}) {
    const std::string model = lightElbow();
    const std::string bin = tool();
    if (args.empty()) args = {"ida", model, "--until-failure", "--out", out.string()};
    std::vector<char*> argv{const_cast<char*>(bin.c_str())};
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        std::freopen("/dev/null", "w", stdout);
        std::freopen((out.string() + ".stderr").c_str(), "w", stderr);
        execv(bin.c_str(), argv.data());
        _exit(127);
    }
    for (int i = 0; i < 3000 && !startedWriting(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(pid, sig);
    int st = 0;
    for (int i = 0; i < 3000; ++i) {
        if (waitpid(pid, &st, WNOHANG) == pid) return st;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(pid, SIGKILL);
    waitpid(pid, &st, 0);
    ADD_FAILURE() << "still running 30 s after the signal";
    return -1;
}

/// Checks an OpenSim .sto file: nRows in its header equals its data rows, each with nColumns
/// fields; returns nRows (-1 when the header is missing).
long checkStoRows(const fs::path& path) {
    const auto sto = splitLines(readFile(path));
    long nRows = -1, nColumns = -1;
    std::size_t end = 0;
    for (std::size_t i = 0; i < sto.size(); ++i) {
        if (sto[i].rfind("nRows=", 0) == 0) nRows = std::stol(sto[i].substr(6));
        if (sto[i].rfind("nColumns=", 0) == 0) nColumns = std::stol(sto[i].substr(9));
        if (sto[i] == "endheader") {
            end = i;
            break;
        }
    }
    EXPECT_GT(end, 0u) << path;
    if (end == 0) return -1;
    EXPECT_EQ(nRows, static_cast<long>(sto.size() - end - 2)) << path;  // minus the column-label line
    for (std::size_t i = end + 2; i < sto.size(); ++i)
        EXPECT_EQ(static_cast<long>(fields(sto[i], '\t').size()), nColumns) << path << " row " << i;
    return nRows;
}

void checkInterruptedOutputs(int sig, const char* name) {
    const fs::path out = scratch() / (std::string("ida_") + name);
    fs::remove_all(out);
    const int st = interruptedRun(sig, out);
    ASSERT_TRUE(st != -1 && WIFEXITED(st))
        << name << " killed the process instead of stopping it (signal " << (WIFSIGNALED(st) ? WTERMSIG(st) : 0)
        << "): " << readFile(out.string() + ".stderr");
    // Stopped cleanly, but not a success: the shell convention 128 + signal (130 SIGINT, 143
    // SIGTERM), so that `fatiguesim ida ... && next-step` does not carry on.
    EXPECT_EQ(WEXITSTATUS(st), 128 + sig) << name << ": " << readFile(out.string() + ".stderr");

    // summary.json says so and counts the frames written.
    const nlohmann::json s = nlohmann::json::parse(readFile(out / "summary.json"));
    EXPECT_EQ(s.at("interrupted"), true) << s.dump();
    EXPECT_EQ(s.at("signal"), sig) << s.dump();
    const int frames = s.at("frames").get<int>();
    EXPECT_GT(frames, 0) << "0.3 s of running is enough for some frames";

    // CSV: a header and `frames` complete rows (as many fields as the header), times every 1/50 s.
    const std::string csvText = readFile(out / "ida_natural.csv");
    ASSERT_FALSE(csvText.empty());
    EXPECT_EQ(csvText.back(), '\n') << "the last row is complete";
    const auto csv = splitLines(csvText);
    ASSERT_GE(csv.size(), 2u);
    const std::size_t columns = static_cast<std::size_t>(std::count(csv[0].begin(), csv[0].end(), ',') + 1);
    EXPECT_EQ(static_cast<int>(csv.size()) - 1, frames);
    for (std::size_t i = 1; i < csv.size(); ++i) {
        const auto v = fields(csv[i], ',');
        ASSERT_EQ(v.size(), columns) << "row " << i;
        EXPECT_NEAR(v[0], (i - 1) / 50.0, 1e-9) << "row " << i;
    }

    // .sto: nRows in the header equals the data rows, each with nColumns fields.
    EXPECT_EQ(checkStoRows(out / "ida_natural.sto"), frames);
}

/// `fatiguesim ida elbow.yaml --formulation F --duration 10 --inject-solver-failure-at-frame 150`:
/// frame 150 (t = 3 s) gets a real Ipopt failure; the run must stop there, say so, keep valid files
/// ending at that frame and exit with status 3.
void checkSolverFailure(const std::string& formulation) {
    const fs::path out = scratch() / ("ida_failure_" + formulation);
    fs::remove_all(out);
    const ToolRun r = run("ida " + sourceDir() + "/examples/elbow/elbow.yaml --formulation " + formulation +
                          " --duration 10 --inject-solver-failure-at-frame 150 --out " + out.string());
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find("fatiguesim: ida[" + formulation +
                         "]: the solver failed at frame 150 (t = 3 s): Ipopt status Maximum_Iterations_Exceeded"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.out.find("ida[" + formulation + "]: failed after 151 frames"), std::string::npos) << r.out;

    // CSV: frames 0..149 solved (status 0, activations in (0, 1]), then the failed frame 150
    // (status 2, no solution: nan activation, F_CE, efforts and reactions; time, q and the fatigue
    // state in effect still written), and nothing after it.
    const std::string csvText = readFile(out / ("ida_" + formulation + ".csv"));
    ASSERT_FALSE(csvText.empty());
    EXPECT_EQ(csvText.back(), '\n');
    const auto csv = splitLines(csvText);
    ASSERT_EQ(csv.size(), 1u + 151u) << "header + frames 0..150";
    std::vector<std::string> header;
    {
        std::stringstream ss(csv[0]);
        for (std::string h; std::getline(ss, h, ',');) header.push_back(h);
    }
    auto col = [&](const std::string& label) {
        const auto it = std::find(header.begin(), header.end(), label);
        EXPECT_NE(it, header.end()) << label << " in " << csv[0];
        return static_cast<std::size_t>(it - header.begin());
    };
    const std::size_t cStatus = col("status[-]"), cA = col("elbow_flexors.activation[-]"),
                      cF = col("elbow_flexors.F_CE[N]"), cRC = col("elbow_flexors.RC[-]"),
                      cMA = col("elbow_flexors.MA[-]"), cQ = col("elbow.q[rad]"), cEffort = col("elbow.effort[N*m]"),
                      cReaction = col("elbow.reaction_Fy[N]"), cIter = col("iterations[-]");
    for (std::size_t i = 1; i < csv.size(); ++i) {
        const auto v = fields(csv[i], ',');
        ASSERT_EQ(v.size(), header.size()) << "row " << i;
        const int frame = static_cast<int>(i) - 1;
        EXPECT_NEAR(v[0], frame / 50.0, 1e-9) << "row " << i;
        EXPECT_TRUE(std::isfinite(v[cQ]) && std::isfinite(v[cRC]) && std::isfinite(v[cMA])) << csv[i];
        if (frame < 150) {
            ASSERT_EQ(v[cStatus], 0.0) << "frame " << frame << " solved: " << csv[i];
            EXPECT_TRUE(v[cA] > 0.0 && v[cA] <= 1.0) << csv[i];
            EXPECT_TRUE(std::isfinite(v[cF]) && std::isfinite(v[cEffort]) && std::isfinite(v[cReaction])) << csv[i];
        } else {
            EXPECT_EQ(v[cStatus], 2.0) << "frame 150 failed: " << csv[i];
            EXPECT_TRUE(std::isnan(v[cA]) && std::isnan(v[cF]) && std::isnan(v[cEffort]) && std::isnan(v[cReaction]))
                << "no solution written for the failed frame: " << csv[i];
            EXPECT_EQ(v[cIter], 0.0) << "max_iter 0: " << csv[i];
            EXPECT_NEAR(v[cQ], (90.0 + 30.0 * std::sin(2 * M_PI * 0.25 * 3.0)) * M_PI / 180.0, 1e-9)
                << "the driven elbow angle at t = 3 s";
        }
    }

    // .sto: nRows equals the data rows (151), each row with nColumns fields.
    EXPECT_EQ(checkStoRows(out / ("ida_" + formulation + ".sto")), 151);

    // summary.json: failed, with the reason and where.
    const nlohmann::json s = nlohmann::json::parse(readFile(out / "summary.json"));
    EXPECT_EQ(s.at("status"), "failed") << s.dump();
    EXPECT_EQ(s.at("interrupted"), false) << s.dump();
    EXPECT_EQ(s.at("frames"), 151) << s.dump();
    EXPECT_TRUE(s.at("endurance_time_s").is_null()) << "a solver failure is not an endurance time: " << s.dump();
    const std::string reason = s.at("reason").get<std::string>();
    EXPECT_NE(reason.find("frame 150"), std::string::npos) << reason;
    EXPECT_NE(reason.find("Maximum_Iterations_Exceeded"), std::string::npos) << reason;
    EXPECT_EQ(s.at("failure").at("frame"), 150) << s.dump();
    EXPECT_NEAR(s.at("failure").at("time_s").get<double>(), 3.0, 1e-12) << s.dump();
    EXPECT_EQ(s.at("failure").at("solver_status"), "Maximum_Iterations_Exceeded") << s.dump();
    EXPECT_NEAR(s.at("last_feasible_time_s").get<double>(), 149 / 50.0, 1e-12) << s.dump();
}

}  // namespace

TEST(SolverFailure, MidRunNatural) { checkSolverFailure("natural"); }
TEST(SolverFailure, MidRunSimbody) { checkSolverFailure("simbody"); }

TEST(SolverFailure, InjectionFlagIsCheckedAndDocumented) {
    const ToolRun bad = run("ida " + sourceDir() +
                            "/examples/elbow/elbow.yaml --duration 1 --inject-solver-failure-at-frame -3 --out " +
                            (scratch() / "inject_bad").string());
    EXPECT_EQ(bad.status, 2) << bad.err;
    EXPECT_NE(bad.err.find("--inject-solver-failure-at-frame must be a frame number >= 0, got -3"), std::string::npos)
        << bad.err;
    const ToolRun help = run("ida --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--inject-solver-failure-at-frame"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("Testing aid (fault injection)"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("3 the solver failed on a frame"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("130 SIGINT, 143 SIGTERM"), std::string::npos) << help.out;
}

TEST(Interrupted, SigintLeavesValidFiles) { checkInterruptedOutputs(SIGINT, "sigint"); }
TEST(Interrupted, SigtermLeavesValidFiles) { checkInterruptedOutputs(SIGTERM, "sigterm"); }

// `fatiguesim elbow` and `fatiguesim simulate` follow the same convention: stopped by a signal,
// they exit 128 + signal, not 0, so a script does not take a partial run for a finished one.
TEST(Interrupted, ElbowExitsWithTheSignalStatus) {
    const fs::path out = scratch() / "elbow_sigint";
    fs::remove_all(out);
    const int st = interruptedRun(
        SIGINT, out, {"elbow", "--model", lightElbow(), "--formulation", "natural", "--out", out.string()});
    ASSERT_TRUE(st != -1 && WIFEXITED(st)) << readFile(out.string() + ".stderr");
    EXPECT_EQ(WEXITSTATUS(st), 128 + SIGINT) << readFile(out.string() + ".stderr");
    const nlohmann::json s = nlohmann::json::parse(readFile(out / "summary.json"));
    EXPECT_EQ(s.at("interrupted"), true) << s.dump();
    EXPECT_EQ(s.at("signal"), SIGINT) << s.dump();
    EXPECT_EQ(s.at("formulations").at("natural").at("endurance_time_s"), nullptr) << s.dump();
}

TEST(Interrupted, SimulateExitsWithTheSignalStatus) {
    const fs::path out = scratch() / "simulate_sigterm";
    fs::remove_all(out);
    const int st =
        interruptedRun(SIGTERM, out, {"simulate", lightElbow(), "--duration", "3000", "--out", out.string()});
    ASSERT_TRUE(st != -1 && WIFEXITED(st)) << readFile(out.string() + ".stderr");
    EXPECT_EQ(WEXITSTATUS(st), 128 + SIGTERM) << readFile(out.string() + ".stderr");
}

TEST(OutputFolder, UnwritableIsReportedBeforeAnyWork) {
    const std::string model = sourceDir() + "/examples/elbow/elbow.yaml";
    const fs::path file = scratch() / "a_file";
    writeFile(file, "x");
    for (const fs::path& out : {file / "sub", file, fs::path("/proc/fsim_hardening_out")}) {
        const ToolRun r = run("ida " + model + " --duration 1 --out " + out.string());
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("fatiguesim: error: cannot create output folder '" + out.string() + "'"),
                  std::string::npos)
            << r.err;
        EXPECT_EQ(r.err.find("ida["), std::string::npos) << "no work starts: " << r.err;
    }
    EXPECT_EQ(readFile(file), "x") << "nothing written over the file";
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}
