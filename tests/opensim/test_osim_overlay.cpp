// The arm26 overlay: bodies, joints and muscles from the .osim, fatigue rates from the overlay's
// default and per-muscle entries (equal to the named presets), drivers and loads read by the model
// loader; and bad overlays refused with the overlay's file, line and field.
#include "model/ModelLoader.h"
#include "muscle/FatiguePresets.h"
#include "opensim/OsimOverlay.h"
#include "opensim/OsimReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace fsim::opensim;

namespace {
const std::string kOverlay = std::string(FSIM_OSIM_MODELS_DIR) + "/../overlays/arm26_fatigue.yaml";

std::string overlayText() {
    std::ifstream in(kOverlay);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string replaced(std::string t, const std::string& from, const std::string& to) {
    const size_t p = t.find(from);
    if (p == std::string::npos) throw std::runtime_error("marker not found: " + from);
    return t.replace(p, from.size(), to);
}

int lineOf(const std::string& t, const std::string& marker) {
    return 1 + static_cast<int>(std::count(t.begin(), t.begin() + static_cast<long>(t.find(marker)), '\n'));
}

/// The error of an overlay text placed where the example is (so its `osim` path resolves).
std::string errorOf(const std::string& text) {
    try {
        parseOverlay(text, kOverlay);
    } catch (const fsim::model::ModelError& e) {
        return e.what();
    }
    return "(loaded without error)";
}

bool sameRates(const fsim::FatigueParameters& a, const fsim::FatigueParameters& b) {
    return a.F == b.F && a.R == b.R && a.LD == b.LD && a.LR == b.LR;
}
}  // namespace

TEST(OsimOverlay, TheArm26ExampleTakesItsModelFromTheOsimAndItsFatigueFromTheOverlay) {
    const std::string text = overlayText();
    ASSERT_TRUE(isOverlay(text));
    const OverlayModel o = loadOverlayFile(kOverlay);
    const fsim::model::ModelDescription& d = o.description;
    const OsimModel arm = readOsimFile(o.osimFile);
    EXPECT_EQ(d.name, "arm26_fatigue");
    ASSERT_EQ(d.bodies.size(), 2u);
    EXPECT_EQ(d.bodies[0].mass, arm.bodies[1].mass);
    ASSERT_EQ(d.muscles.size(), 6u);
    for (const auto& mu : d.muscles) {
        const bool bra = mu.parameters.name == "BRA";
        EXPECT_TRUE(sameRates(mu.fatigue, fsim::fatiguePreset(bra ? "paper" : "elbow"))) << mu.parameters.name;
        EXPECT_EQ(mu.fatiguePreset, bra ? "paper" : "elbow");
        EXPECT_EQ(mu.initialState.MR, 1.0);
    }
    ASSERT_EQ(d.drivers.size(), 2u);
    EXPECT_EQ(d.drivers[1].joint, "r_elbow");
    EXPECT_EQ(d.drivers[1].line, lineOf(text, "  - joint: r_elbow"));  // the loader read the overlay's own lines
    ASSERT_EQ(d.loads.size(), 1u);
    EXPECT_EQ(d.loads[0].force[1], -20.0);
    EXPECT_EQ(d.analysis.frameRate, 25.0);
    // arm26's wraps are used: four wrap objects, seven PathWraps, none left out.
    EXPECT_EQ(d.wrapObjects.size(), 4u);
    size_t wraps = 0;
    for (const auto& mu : d.muscles) wraps += mu.wraps.size();
    EXPECT_EQ(wraps, 7u);
    EXPECT_EQ(std::count_if(o.leftOut.begin(), o.leftOut.end(),
                            [](const std::string& s) { return s.find("wrap over") != std::string::npos; }),
              0);
}

TEST(OsimOverlay, DropWrapsRunsThePathsStraightAndListsEveryDroppedWrap) {
    const std::string t = overlayText();
    const OverlayModel o = parseOverlay(replaced(t, "\nosim: ", "\ndrop_wraps: true\nosim: "), kOverlay);
    EXPECT_TRUE(o.description.wrapObjects.empty());
    for (const auto& mu : o.description.muscles) EXPECT_TRUE(mu.wraps.empty()) << mu.parameters.name;
    EXPECT_EQ(std::count_if(o.leftOut.begin(), o.leftOut.end(),
                            [](const std::string& s) { return s.find("wrap over") != std::string::npos; }),
              7);
}

TEST(OsimOverlay, BadOverlaysAreRefusedWithTheOverlaysFileLineAndField) {
    const std::string t = overlayText();
    std::string unknownPreset;
    try {
        fsim::fatiguePreset("elbw");
    } catch (const std::invalid_argument& e) {
        unknownPreset = e.what();
    }
    std::string bad = replaced(t, "fatigue: {preset: elbow}", "fatigue: {preset: elbw}");
    EXPECT_EQ(errorOf(bad),
              kOverlay + ":" + std::to_string(lineOf(bad, "elbw")) + ": fatigue.preset: " + unknownPreset);

    bad = replaced(t, "  BRA: {fatigue", "  BRB: {fatigue");
    EXPECT_EQ(errorOf(bad), kOverlay + ":" + std::to_string(lineOf(bad, "BRB")) +
                                ": muscles.BRB: 'BRB' is not a muscle of " + loadOverlayFile(kOverlay).osimFile);

    bad = replaced(t, "BRA: {fatigue: {preset: paper}}", "BRA: {fatigue: {F: -0.1, R: 0.002}}");
    const std::string err = errorOf(bad);
    EXPECT_EQ(err.rfind(kOverlay + ":" + std::to_string(lineOf(bad, "F: -0.1")) + ": muscles.BRA.fatigue: ", 0), 0u)
        << err;

    bad = replaced(t, "initial_state: {MA: 0, MR: 1, MF: 0}", "initial_state: {MA: 0, MR: 1, MF: 0.5}");
    EXPECT_EQ(errorOf(bad).rfind(kOverlay + ":" + std::to_string(lineOf(bad, "MF: 0.5")) + ": initial_state: ", 0), 0u);

    // What the model loader reads keeps the overlay's lines.
    bad = replaced(t, "amplitude_deg: 30", "amplitude_deg: 80");
    try {
        parseOverlay(bad, kOverlay);
        ADD_FAILURE() << "a driver outside the elbow's range was accepted";
    } catch (const fsim::model::ModelError& e) {
        EXPECT_EQ(e.file(), kOverlay);
        EXPECT_EQ(e.line(), lineOf(bad, "amplitude_deg: 80"));
        EXPECT_EQ(e.field(), "drivers[1].angle.amplitude_deg");
    }
    bad = replaced(t, "loads:", "lods:");
    try {
        parseOverlay(bad, kOverlay);
        ADD_FAILURE() << "an unknown key was accepted";
    } catch (const fsim::model::ModelError& e) {
        EXPECT_EQ(e.line(), lineOf(bad, "lods:"));
        EXPECT_EQ(e.field(), "lods");
    }

    bad = replaced(t, "arm26/arm26.osim", "arm26/arm62.osim");
    EXPECT_EQ(errorOf(bad).rfind(kOverlay + ":" + std::to_string(lineOf(bad, "osim:")) + ": osim: ", 0), 0u);

    bad = t + "bodies: []\n";
    EXPECT_EQ(errorOf(bad), kOverlay + ":" + std::to_string(lineOf(bad, "bodies:")) +
                                ": bodies: an overlay takes its bodies and joints from the .osim model");
}
