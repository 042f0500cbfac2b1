// Coordinate actuators from OpenSim: an .osim's own CoordinateActuators mapped into the model
// description (2D_gait's lumbarAct), and force-set files as OpenSim's tools take them, good and bad
// (each error naming the file, the XML line and the element).
#include "model/ModelLoader.h"
#include "opensim/OsimForceSet.h"
#include "opensim/OsimOverlay.h"
#include "opensim/OsimReader.h"
#include "opensim/OsimToDescription.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace fsim::opensim;

namespace {

const std::string kModels = FSIM_OSIM_MODELS_DIR;

std::string errorOf(const std::string& text) {
    try {
        parseForceSet(text, "set.xml");
    } catch (const OsimError& e) {
        return e.what();
    }
    return "no error";
}

const char* kHead = "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n";  // lines 1-2

}  // namespace

TEST(OsimActuators, TwoDGaitLumbarActuatorIsMappedWithItsCoordinateForceAndBounds) {
    const OsimModel gait = readOsimFile(kModels + "/gait2d/2D_gait.osim");
    ASSERT_EQ(gait.coordinateActuators.size(), 1u);
    const DescriptionMapping d = toModelDescription(gait, MappingOptions{});
    ASSERT_EQ(d.description.actuators.size(), 1u);
    const fsim::model::CoordinateActuator& a = d.description.actuators[0];
    EXPECT_EQ(a.name, "lumbarAct");
    const fsim::model::Joint& j = d.description.joints.at(static_cast<std::size_t>(a.jointIndex));
    // The joint that owns `lumbar` in the .osim, the coordinate's place in it.
    const Joint* owner = nullptr;
    for (const Joint& oj : gait.joints)
        if (std::find(oj.coordinates.begin(), oj.coordinates.end(), "lumbar") != oj.coordinates.end()) owner = &oj;
    ASSERT_NE(owner, nullptr);
    EXPECT_EQ(j.name, owner->name);
    EXPECT_EQ(owner->coordinates.at(static_cast<std::size_t>(a.coordinate)), "lumbar");
    EXPECT_EQ(a.optimalForce, 1.0);
    EXPECT_EQ(a.minControl, -150.0);
    EXPECT_EQ(a.maxControl, 150.0);
    EXPECT_TRUE(std::none_of(d.leftOut.begin(), d.leftOut.end(), [](const std::string& s) {
        return s.find("actuator") != std::string::npos;
    })) << ::testing::PrintToString(d.leftOut);
}

TEST(OsimActuators, ForceSetFileInAnOpenSimDocumentWithOpenSimsInfinities) {
    const std::string text = std::string(kHead) +
                             "<ForceSet name=\"so\">\n"
                             "  <defaults><CoordinateActuator name=\"default\"/></defaults>\n"
                             "  <objects>\n"
                             "    <CoordinateActuator name=\"FY\">\n"  // line 6
                             "      <coordinate>pelvis_ty</coordinate><optimal_force>2</optimal_force>\n"
                             "      <min_control>-Inf</min_control><max_control> infinity </max_control>\n"
                             "    </CoordinateActuator>\n"
                             "    <CoordinateActuator name=\"hip_r\">\n"
                             "      <coordinate>/jointset/hip_r/hip_flexion_r</coordinate>\n"
                             "      <optimal_force>300</optimal_force><min_control>-1</min_control>\n"
                             "      <max_control>0.5</max_control>\n"
                             "    </CoordinateActuator>\n"
                             "    <CoordinateActuator name=\"off\"><coordinate>x</coordinate>\n"
                             "      <isDisabled>true</isDisabled></CoordinateActuator>\n"
                             "  </objects>\n"
                             "  <groups/>\n"
                             "</ForceSet>\n</OpenSimDocument>\n";
    const ForceSetFile f = parseForceSet(text, "set.xml");
    ASSERT_EQ(f.actuators.size(), 2u);
    EXPECT_EQ(f.actuators[0].name, "FY");
    EXPECT_EQ(f.actuators[0].line, 6);
    EXPECT_EQ(f.actuators[0].coordinate, "pelvis_ty");
    EXPECT_EQ(f.actuators[0].optimalForce, 2.0);
    EXPECT_EQ(f.actuators[0].minControl, -HUGE_VAL);
    EXPECT_EQ(f.actuators[0].maxControl, HUGE_VAL);
    EXPECT_EQ(f.actuators[1].coordinate, "hip_flexion_r");  // a 4.x path's last component
    EXPECT_EQ(f.actuators[1].minControl, -1.0);
    EXPECT_EQ(f.actuators[1].maxControl, 0.5);
    // A bare <ForceSet> at the top reads the same.
    const std::string bare =
        text.substr(text.find("<ForceSet"), text.find("</OpenSimDocument>") - text.find("<ForceSet"));
    EXPECT_EQ(parseForceSet(bare, "set.xml").actuators.size(), 2u);
}

TEST(OsimActuators, BadForceSetFilesAreRefusedWithFileLineAndElement) {
    const auto set = [](const std::string& objects) {
        return std::string(kHead) + "<ForceSet>\n<objects>\n" + objects +
               "</objects>\n</ForceSet>\n</OpenSimDocument>\n";
    };
    // Objects start on line 5.
    EXPECT_EQ(errorOf(set("<PointActuator name=\"FX\"><body>pelvis</body></PointActuator>\n")),
              "set.xml:5: <PointActuator name=\"FX\">: a force-set file here holds CoordinateActuators only (a "
              "PointActuator is not read; write a pelvis residual as a CoordinateActuator on the pelvis coordinate)");
    EXPECT_EQ(errorOf(set("<CoordinateActuator name=\"a\">\n<coordinate>q</coordinate>\n"
                          "<min_control>2</min_control><max_control>1</max_control></CoordinateActuator>\n")),
              "set.xml:5: <CoordinateActuator name=\"a\">: min_control 2.000000 is above max_control 1.000000");
    const std::string zero =
        errorOf(set("<CoordinateActuator name=\"a\">\n<coordinate>q</coordinate>\n"
                    "<optimal_force>0</optimal_force></CoordinateActuator>\n"));
    EXPECT_EQ(zero.rfind("set.xml:", 0), 0u) << zero;
    EXPECT_NE(zero.find("<CoordinateActuator name=\"a\">: <optimal_force> must be positive"), std::string::npos)
        << zero;
    EXPECT_EQ(errorOf(set("<CoordinateActuator name=\"a\"><optimal_force>1</optimal_force></CoordinateActuator>\n")),
              "set.xml:5: <CoordinateActuator name=\"a\">: <coordinate> names no coordinate");
    EXPECT_EQ(errorOf(set("<CoordinateActuator name=\"a\"><coordinate>q</coordinate></CoordinateActuator>\n"
                          "<CoordinateActuator name=\"a\"><coordinate>r</coordinate></CoordinateActuator>\n")),
              "set.xml:6: <CoordinateActuator name=\"a\">: a second actuator named 'a' (line 5)");
    EXPECT_EQ(errorOf(set("<CoordinateActuator name=\"a\"><coordinate>q</coordinate><gain>2</gain>"
                          "</CoordinateActuator>\n"))
                  .rfind("set.xml:5: ", 0),
              0u);
    EXPECT_EQ(errorOf("<ExternalLoads/>"),
              "set.xml: not a force-set file (no <ForceSet>, nor an <OpenSimDocument> holding one)");
}

TEST(OsimActuators, OverlayStaticOptimizationSection) {
    const std::string path = kModels + "/../overlays/arm26_fatigue.yaml";
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    // Line 1 of the composed overlay; the force-set file resolves from the overlay's folder.
    const OverlayModel o = parseOverlay(
        "static_optimization: {opensim: true, activation_exponent: 3, actuators: so.xml, reserves: 2}\n" + text.str(),
        path);
    ASSERT_TRUE(o.staticOptimization);
    EXPECT_TRUE(o.staticOptimization->opensim);
    EXPECT_EQ(o.staticOptimization->activationExponent, 3.0);
    EXPECT_EQ(o.staticOptimization->reserves, 2.0);
    EXPECT_EQ(o.staticOptimization->actuatorsFile,
              std::filesystem::path(kModels + "/../overlays/so.xml").lexically_normal().string());
    const auto error = [&](const std::string& line) {
        try {
            parseOverlay(line + "\n" + text.str(), path);
        } catch (const fsim::model::ModelError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error("static_optimization: {activation_exponent: 3}"),
              path + ":1: static_optimization.activation_exponent: goes with `opensim: true` (OpenSim's sum a^p)");
    EXPECT_EQ(error("static_optimization: {opensim: true, activation_exponent: 1.5}"),
              path + ":1: static_optimization.activation_exponent: must be >= 2 (the optimizer needs a C2 cost)");
    EXPECT_EQ(error("static_optimization: {reserves: 0}"),
              path + ":1: static_optimization.reserves: a reserve's optimal force must be positive");
    EXPECT_EQ(
        error("static_optimization: {reserve: 1}").rfind(path + ":1: static_optimization.reserve: unknown key", 0), 0u);
}
