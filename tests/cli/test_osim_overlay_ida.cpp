// `fatiguesim ida` on the arm26 overlay (an .osim plus fatigue, drivers and a hand load): the natural
// and Simbody formulations, built from the same imported description, end in the same fatigue state
// of every muscle; the brachialis, given the paper's faster rates, fatigues more than the biceps
// heads that share its work with the elbow rates; `ida` on the bare arm26.osim (its wraps included)
// runs in both formulations to the same fatigue states; `fatiguesim validate` runs the overlay in
// both formulations and every check passes.
#include "../hardening/ToolRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>

using hardening::run;

namespace {
nlohmann::json idaSummary(const std::string& formulation) {
    const auto out = hardening::scratch() / ("arm26_overlay_" + formulation);
    const hardening::ToolRun r =
        run("ida " + hardening::sourceDir() + "/opensim/overlays/arm26_fatigue.yaml --duration 2 --formulation " +
            formulation + " --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(hardening::readFile(out / "summary.json"));
}
}  // namespace

TEST(OsimOverlayIda, BothFormulationsEndInTheSameFatigueStateOfEveryMuscle) {
    const nlohmann::json a = idaSummary("natural"), b = idaSummary("simbody");
    ASSERT_EQ(a["final_state"].size(), 6u);
    EXPECT_EQ(a["status"], "completed");
    double worst = 0;
    for (const auto& [muscle, state] : a["final_state"].items())
        for (const char* k : {"MA", "MR", "MF"}) {
            const double d = std::abs(state[k].get<double>() - b["final_state"][muscle][k].get<double>());
            EXPECT_LT(d, 1e-8) << muscle << " " << k;
            worst = std::max(worst, d);
        }
    std::printf("arm26 overlay, 2 s of IDA: largest natural/Simbody difference in a fatigue fraction %.1e\n", worst);
    const auto& s = a["final_state"];
    EXPECT_GT(s["BRA"]["MF"].get<double>(), s["BIClong"]["MF"].get<double>());
    EXPECT_GT(s["BIClong"]["MF"].get<double>(), 0.0);
    EXPECT_EQ(s["TRIlong"]["MF"].get<double>(), 0.0);  // the extensors stay at rest lifting a load
}

TEST(OsimOverlayIda, TheBareArm26OsimRunsWithItsWrapsInBothFormulations) {
    const std::string osim = hardening::sourceDir() + "/opensim/models/arm26/arm26.osim";
    std::map<std::string, nlohmann::json> summary;
    for (const char* f : {"natural", "simbody"}) {
        const auto out = hardening::scratch() / (std::string("arm26_plain_") + f);
        const hardening::ToolRun r = run("ida " + osim + " --duration 1 --formulation " + f + " --out " + out.string());
        ASSERT_EQ(r.status, 0) << r.err;
        summary[f] = nlohmann::json::parse(hardening::readFile(out / "summary.json"));
        EXPECT_EQ(summary[f]["status"], "completed") << f;
        EXPECT_EQ(summary[f]["final_state"].size(), 6u) << f;
    }
    for (const auto& [muscle, state] : summary["natural"]["final_state"].items())
        for (const char* k : {"MA", "MR", "MF"})
            EXPECT_NEAR(state[k].get<double>(), summary["simbody"]["final_state"][muscle][k].get<double>(), 1e-8)
                << muscle << " " << k;
}

TEST(OsimOverlayIda, ValidateRunsTheArm26OverlayInBothFormulationsAndEveryCheckPasses) {
    const auto out = hardening::scratch() / "arm26_overlay_validate";
    const hardening::ToolRun r =
        run("validate " + hardening::sourceDir() + "/opensim/overlays/arm26_fatigue.yaml --json --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["models"].size(), 1u);
    const nlohmann::json& m = j["models"][0];
    EXPECT_EQ(m["name"], "arm26_fatigue");
    // Kinematics, muscle lengths and moment arms, forward dynamics, inverse dynamics and static
    // optimization with fatigue: the groups of a muscle-driven tree model.
    std::set<std::string> groups;
    for (const auto& c : m["checks"]) {
        EXPECT_TRUE(c["passed"].get<bool>()) << c.dump();
        const std::string name = c["name"];
        groups.insert(name.substr(0, name.find('.')));
    }
    EXPECT_EQ(groups, (std::set<std::string>{"kinematics", "muscle", "fda", "id", "so"}));
}
