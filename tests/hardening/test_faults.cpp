// Faults (issue 9): SIGINT / SIGTERM during `fatiguesim ida --until-failure` leave valid CSV and .sto
// files ending at the last finished frame and summary.json with "interrupted": true; an output
// folder that cannot be written is reported before any work starts.
#include "ToolRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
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

/// Starts `fatiguesim ida LIGHT_ELBOW --until-failure --out OUT`, sends `sig` after 0.5 s, returns
/// the status (SIGKILL and -1 if it has not stopped 30 s after the signal).
int interruptedRun(int sig, const fs::path& out) {
    const std::string model = lightElbow();
    const std::string bin = tool();
    const pid_t pid = fork();
    if (pid == 0) {
        std::freopen("/dev/null", "w", stdout);
        std::freopen((out.string() + ".stderr").c_str(), "w", stderr);
        execl(bin.c_str(), bin.c_str(), "ida", model.c_str(), "--until-failure", "--out", out.c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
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

void checkInterruptedOutputs(int sig, const char* name) {
    const fs::path out = scratch() / (std::string("ida_") + name);
    fs::remove_all(out);
    const int st = interruptedRun(sig, out);
    ASSERT_TRUE(st != -1 && WIFEXITED(st)) << name << " killed the process instead of stopping it (signal "
                               << (WIFSIGNALED(st) ? WTERMSIG(st) : 0) << "): " << readFile(out.string() + ".stderr");

    // summary.json says so and counts the frames written.
    const nlohmann::json s = nlohmann::json::parse(readFile(out / "summary.json"));
    EXPECT_EQ(s.at("interrupted"), true) << s.dump();
    EXPECT_TRUE(s.contains("signal")) << s.dump();
    const int frames = s.at("frames").get<int>();
    EXPECT_GT(frames, 0) << "0.5 s is enough for some frames";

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
    const auto sto = splitLines(readFile(out / "ida_natural.sto"));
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
    ASSERT_GT(end, 0u);
    const long dataRows = static_cast<long>(sto.size() - end - 2);  // minus the column-label line
    EXPECT_EQ(nRows, dataRows);
    EXPECT_EQ(nRows, frames);
    for (std::size_t i = end + 2; i < sto.size(); ++i) ASSERT_EQ(static_cast<long>(fields(sto[i], '\t').size()), nColumns);
}

}  // namespace

TEST(Interrupted, SigintLeavesValidFiles) { checkInterruptedOutputs(SIGINT, "sigint"); }
TEST(Interrupted, SigtermLeavesValidFiles) { checkInterruptedOutputs(SIGTERM, "sigterm"); }

TEST(OutputFolder, UnwritableIsReportedBeforeAnyWork) {
    const std::string model = sourceDir() + "/examples/elbow/elbow.yaml";
    const fs::path file = scratch() / "a_file";
    writeFile(file, "x");
    for (const fs::path& out : {file / "sub", file, fs::path("/proc/fsim_hardening_out")}) {
        const ToolRun r = run("ida " + model + " --duration 1 --out " + out.string());
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("fatiguesim: error: cannot create output folder '" + out.string() + "'"), std::string::npos)
            << r.err;
        EXPECT_EQ(r.err.find("ida["), std::string::npos) << "no work starts: " << r.err;
    }
    EXPECT_EQ(readFile(file), "x") << "nothing written over the file";
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}
