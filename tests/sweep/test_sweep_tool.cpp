// `fatiguesim sweep` end to end: a 16-case elbow grid with --jobs 2 interrupted by SIGINT and
// resumed loses and duplicates nothing; shards merge to the whole; merge refuses a missing or
// doubled case; the curve command writes its files.
#include "../hardening/ToolRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <set>
#include <sstream>
#include <thread>

using namespace hardening;

namespace {

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string l; std::getline(ss, l);) out.push_back(l);
    return out;
}

/// Case index -> full line, checking no case is there twice.
std::map<int, std::string> rowsByCase(const fs::path& table) {
    std::map<int, std::string> rows;
    const auto ls = lines(readFile(table));
    for (std::size_t i = 1; i < ls.size(); ++i) {
        const int c = std::stoi(ls[i].substr(0, ls[i].find(',')));
        EXPECT_TRUE(rows.emplace(c, ls[i]).second) << "case " << c << " twice in " << table;
    }
    return rows;
}

std::string data(const std::string& name) { return sourceDir() + "/tests/sweep/data/" + name; }

}  // namespace

TEST(SweepTool, InterruptedStudyResumesWithNothingLostOrDuplicated) {
    const fs::path out = scratch() / "interrupt";
    fs::remove_all(out);
    const pid_t pid = fork();
    if (pid == 0) {
        const std::string t = tool(), sweep = data("grid_sweep.yaml"), o = out.string();
        execl(t.c_str(), t.c_str(), "sweep", "run", sweep.c_str(), "--jobs", "2", "--out", o.c_str(), "--quiet",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    // Interrupt once some cases are in (but not all): wait for 4 rows.
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120)) {
        if (fs::exists(out / "results.csv") && lines(readFile(out / "results.csv")).size() >= 5) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid, SIGINT);
    int st = 0;
    waitpid(pid, &st, 0);
    ASSERT_TRUE(WIFEXITED(st));
    EXPECT_EQ(WEXITSTATUS(st), 130);  // 128 + SIGINT, like `ida`
    const auto partial = rowsByCase(out / "results.csv");
    ASSERT_GE(partial.size(), 4u);
    ASSERT_LT(partial.size(), 16u) << "the study finished before the interrupt; nothing was tested";
    for (const auto& kv : partial) EXPECT_EQ(std::count(kv.second.begin(), kv.second.end(), ','), 7) << kv.second;

    // Without --resume the table is not overwritten.
    ToolRun r = run("sweep run " + data("grid_sweep.yaml") + " --jobs 2 --out " + out.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;

    r = run("sweep run " + data("grid_sweep.yaml") + " --jobs 2 --resume --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto all = rowsByCase(out / "results.csv");
    ASSERT_EQ(all.size(), 16u);
    for (int c = 0; c < 16; ++c) EXPECT_TRUE(all.count(c)) << c;
    for (const auto& kv : partial) EXPECT_EQ(all.at(kv.first), kv.second);  // finished cases kept as they were
    const auto summary = nlohmann::json::parse(readFile(out / "sweep.json"));
    EXPECT_EQ(summary["cases_run_now"].get<int>(), 16 - static_cast<int>(partial.size()));

    // Physics across the table: at each F the endurance time does not grow with the load, and at
    // each load it does not grow with F (more demand or faster fatigue, same capacity; equal
    // only when both fail in the same 1/25 s frame), and the lightest, slowest-fatiguing case
    // lasts strictly longest. Every case fails (status infeasible) within max_time.
    std::map<std::pair<double, double>, double> et;
    for (const auto& kv : all) {
        std::stringstream ss(kv.second);
        std::vector<std::string> f;
        for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
        ASSERT_EQ(f[3], "infeasible") << kv.second;
        et[{-std::stod(f[1]), std::stod(f[2])}] = std::stod(f[4]);
    }
    for (const auto& kv : et) {
        const auto heavier = et.upper_bound({kv.first.first, 1e9});
        if (heavier != et.end()) {
            const auto same = et.find({heavier->first.first, kv.first.second});
            ASSERT_NE(same, et.end());
            EXPECT_LE(same->second, kv.second) << "load " << kv.first.first << " F " << kv.first.second;
        }
        const auto faster = std::next(et.find(kv.first));
        if (faster != et.end() && faster->first.first == kv.first.first) {
            EXPECT_LE(faster->second, kv.second) << "load " << kv.first.first << " F " << kv.first.second;
        }
    }
    EXPECT_GT(et.begin()->second, 2 * et.rbegin()->second);
    EXPECT_TRUE(fs::exists(out / "endurance_vs_loads_hand_load_force_1.png"));
    EXPECT_TRUE(fs::exists(out / "endurance_vs_muscles_elbow_flexors_fatigue_F.svg"));
}

TEST(SweepTool, ShardsMergeToTheWholeAndMergeRefusesGapsAndDoubles) {
    const fs::path out = scratch() / "shards";
    fs::remove_all(out);
    const std::string sweep = data("cluster_sweep.yaml");
    std::string tables;
    for (int k = 1; k <= 3; ++k) {
        const fs::path d = out / ("shard_" + std::to_string(k));
        const ToolRun r = run("sweep run " + sweep + " --quiet --no-figures --jobs 2 --shard " + std::to_string(k) +
                              "/3 --out " + d.string());
        ASSERT_EQ(r.status, 0) << r.err;
        const auto rows = rowsByCase(d / "results.csv");
        EXPECT_EQ(rows.size(), 4u);
        for (const auto& kv : rows) EXPECT_EQ(kv.first % 3, k - 1);
        if (k < 3) tables += " " + (d / "results.csv").string();
    }
    ToolRun m = run("sweep merge " + sweep + " --no-figures --out " + (out / "m1").string() + tables);
    EXPECT_EQ(m.status, 2);
    EXPECT_NE(m.err.find("4 of the 12 cases are in no table (cases 2, 5, 8, 11)"), std::string::npos) << m.err;
    const std::string third = (out / "shard_3" / "results.csv").string();
    m = run("sweep merge " + sweep + " --no-figures --out " + (out / "m2").string() + tables + " " + third + " " +
            third);
    EXPECT_EQ(m.status, 2);
    EXPECT_NE(m.err.find("is also in"), std::string::npos) << m.err;
    m = run("sweep merge " + sweep + " --out " + (out / "m3").string() + tables + " " + third);
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_EQ(rowsByCase(out / "m3" / "results.csv").size(), 12u);
}

TEST(SweepTool, CurveWritesTableFigureAndJson) {
    const fs::path out = scratch() / "curve";
    const ToolRun r =
        run("sweep curve --preset elbow,knee_3ccr --load 0.1:0.95:0.05 --out " + out.string() + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["presets"].size(), 2u);
    EXPECT_EQ(j["presets"][0]["points"].size(), 18u);  // 0.10, 0.15, ..., 0.95
    EXPECT_EQ(j["presets"][1]["empirical_joint"], "knee");
    const auto header = lines(readFile(out / "endurance_curve.csv"))[0];
    EXPECT_EQ(header,
              "target_load,elbow_model_s,frey_law_avin_elbow_s,knee_3ccr_model_s,frey_law_avin_knee_s,rohmert_s");
    EXPECT_GT(fs::file_size(out / "endurance_curve.png"), 1000u);
    EXPECT_TRUE(fs::exists(out / "endurance_curve.svg"));
    const ToolRun bad = run("sweep curve --preset wrist --out " + out.string());
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("unknown fatigue preset 'wrist'"), std::string::npos) << bad.err;
}
