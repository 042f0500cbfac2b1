// `fatiguesim ida --repeat` (runs the built tool): arm26's inverse-kinematics trial repeated until the
// static optimization fails. The repetitions counted as the frames pass (the progress lines) against
// floor(time to failure / period) from the located failure; the two formulations against each other;
// a fatigue-free run ending at its stated cap; the refusals.
#include "../hardening/ToolRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <regex>
#include <string>

using hardening::run;

namespace {

const std::string kMotion = hardening::sourceDir() + "/tests/motion/data/arm26_InverseKinematics.mot";

/// An overlay on arm26 driven by the IK trial, repeated, with a hand load of `loadN` newtons and
/// the fatigue section `fatigue`.
std::string overlay(const std::string& name, double loadN, const std::string& fatigue) {
    const auto path = hardening::scratch() / (name + ".yaml");
    hardening::writeFile(
        path, "name: " + name + "\nosim: " + hardening::sourceDir() +
                  "/opensim/models/arm26/arm26.osim\ndrop_wraps: true\n" + fatigue + "\nmotion: {file: " + kMotion +
                  ", lowpass_hz: 6, ignore_unmatched_columns: true, repeat: true}\n"
                  "drivers:\n"
                  "  - {joint: r_shoulder, angle: {type: constant, value_deg: 0}, bounded_effort: false}\n"
                  "  - {joint: r_elbow, angle: {type: constant, value_deg: 45}, bounded_effort: true, eps: 0.001}\n"
                  "loads:\n"
                  "  - {name: hand, body: r_ulna_radius_hand, point: [0, -0.3, 0], force: [0, " +
                  std::to_string(-loadN) +
                  ", 0], expressed_in: ground}\n"
                  "analysis: {start_time: 0, end_time: 1, frame_rate: 50}\n");
    return path.string();
}

nlohmann::json summary(const hardening::fs::path& dir) {
    return nlohmann::json::parse(hardening::readFile(dir / "summary.json"));
}

/// The largest K of the progress lines "repeat: repetition K done".
int lastRepetitionDone(const std::string& err) {
    const std::regex line("repeat: repetition ([0-9]+) done");
    int last = 0;
    for (auto it = std::sregex_iterator(err.begin(), err.end(), line); it != std::sregex_iterator(); ++it)
        last = std::max(last, std::stoi((*it)[1]));
    return last;
}

}  // namespace

TEST(MotionRepeat, RepetitionsAgreeWithTheTimeToFailureInBothFormulations) {
    const std::string model = overlay("arm26_repeat_60N", 60.0, "fatigue: {preset: elbow}");
    double failure[2] = {0, 0};
    int i = 0;
    for (const std::string formulation : {"natural", "simbody"}) {
        const auto out = hardening::scratch() / ("repeat_" + formulation);
        const hardening::ToolRun r = run("ida " + model + " --formulation " + formulation + " --out " + out.string());
        ASSERT_EQ(r.status, 0) << r.err;
        const nlohmann::json s = summary(out);
        ASSERT_EQ(s["status"], "infeasible") << r.out;
        const nlohmann::json& rep = s["repeat"];
        EXPECT_DOUBLE_EQ(rep["period_s"].get<double>(), 1.0);
        const double t = rep["time_to_failure_s"].get<double>();
        EXPECT_NEAR(t, s["endurance_time_s"].get<double>(), 1e-12);  // the trial starts at 0 s
        EXPECT_NEAR(rep["repetitions"].get<double>(), t / 1.0, 1e-12);
        // Counted while the frames ran against the located failure instant.
        const int counted = lastRepetitionDone(r.err);
        EXPECT_GT(counted, 2);
        EXPECT_EQ(counted, static_cast<int>(std::floor(t / rep["period_s"].get<double>()))) << r.err;
        EXPECT_EQ(rep["whole_repetitions"].get<int>(), counted);
        // The blend returns the elbow from 90 to 1 degree: its size is said, in degrees too.
        EXPECT_GT(rep["blend_largest_change_deg"].get<double>(), 85.0);
        EXPECT_EQ(rep["blend_largest_change_driver"], "r_elbow");
        EXPECT_NE(r.out.find("repeat: failure after"), std::string::npos) << r.out;
        failure[i++] = t;
    }
    std::printf("arm26 60 N repeated: failure after %.4f s (natural), %.4f s (simbody)\n", failure[0], failure[1]);
    EXPECT_NEAR(failure[0], failure[1], 1e-3);
}

TEST(MotionRepeat, AFatigueFreeRunEndsAtItsCap) {
    const std::string model = overlay("arm26_repeat_nofatigue", 20.0, "fatigue: {F: 0, R: 0}");
    const auto out = hardening::scratch() / "repeat_nofatigue";
    const hardening::ToolRun r = run("ida " + model + " --max-repetitions 4 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json s = summary(out);
    EXPECT_EQ(s["status"], "completed");
    EXPECT_EQ(s["frames"], 4 * 50 + 1);
    EXPECT_TRUE(s["repeat"]["repetitions"].is_null());
    EXPECT_EQ(s["repeat"]["max_repetitions"], 4);
    EXPECT_EQ(lastRepetitionDone(r.err), 4);
    EXPECT_NE(r.out.find("no failure within the cap of 4 repetitions"), std::string::npos) << r.out;
}

TEST(MotionRepeat, RefusesWhatAUserGetsWrong) {
    const std::string model = overlay("arm26_repeat_refusals", 20.0, "fatigue: {preset: elbow}");
    hardening::ToolRun r = run("ida " + model + " --duration 2");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--repeat runs until failure"), std::string::npos) << r.err;
    r = run("ida " + model + " --blend 1.5");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--blend must be in (0, 1] s"), std::string::npos) << r.err;
    r = run("ida " + model + " --max-repetitions 0");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--max-repetitions must be at least 1"), std::string::npos) << r.err;
    r = run("ida " + hardening::sourceDir() + "/opensim/overlays/arm26_fatigue.yaml --blend 0.3 --motion " + kMotion +
            " --ignore-unmatched-columns --duration 1");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--blend and --max-repetitions go with --repeat"), std::string::npos) << r.err;
    r = run("ida " + hardening::sourceDir() + "/opensim/overlays/arm26_fatigue.yaml --repeat");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--repeat repeats a measured motion"), std::string::npos) << r.err;
}

TEST(MotionRepeat, TheExampleFailsWithinMinutesAndDrawsItsFigures) {
    // The README's command for examples/arm26_repeat: the lift fails within ten minutes of simulated
    // time, after whole repetitions, in the flexors' figures.
    const auto out = hardening::scratch() / "arm26_repeat_example";
    const hardening::ToolRun r =
        run("ida " + hardening::sourceDir() + "/examples/arm26_repeat/arm26_repeat.yaml --plot --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json s = summary(out);
    ASSERT_EQ(s["status"], "infeasible");
    const double t = s["repeat"]["time_to_failure_s"].get<double>();
    EXPECT_GT(t, 60.0);
    EXPECT_LT(t, 600.0);
    EXPECT_DOUBLE_EQ(s["repeat"]["blend_window_s"].get<double>(), 0.5);
    EXPECT_EQ(s["outputs"]["figures"].size(), 12u);  // png and svg for each of the six muscles
    for (const auto& f : s["outputs"]["figures"])
        EXPECT_TRUE(hardening::fs::file_size(f.get<std::string>()) > 1000) << f;
}
