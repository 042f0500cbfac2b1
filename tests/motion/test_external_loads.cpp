// OpenSim's ExternalLoads files: the 2D gait trial's ground reactions (3.x document, version-1 data
// file) with each ExternalForce's body, frames and columns found by OpenSim's prefix rule, the 4.x
// coordinates file of the same trial, and every refusal with FILE:LINE and the element.
#include "motion/ExternalLoads.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace fsim::motion;

namespace {
const std::string kGait = std::string(FSIM_SOURCE_DIR) + "/tests/motion/data/gait2d/";

std::string errorOf(const std::string& xml) {
    // The data file is found beside the .xml: name the .xml inside the gait2d folder.
    try {
        parseExternalLoads(xml, kGait + "test_loads.xml");
    } catch (const MotionError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string loads(const std::string& force, const std::string& datafile = "<datafile>referenceGRF.sto</datafile>") {
    return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<ExternalLoads name=\"x\">\n<objects>\n"
           "<ExternalForce name=\"F\">\n" +
           force + "\n</ExternalForce>\n</objects>\n" + datafile + "\n</ExternalLoads>\n</OpenSimDocument>\n";
}
}  // namespace

TEST(ExternalLoads, ReadsThe2DGaitGroundReactions) {
    const ExternalLoads l = readExternalLoads(kGait + "referenceGRF.xml");
    EXPECT_EQ(l.name, "referenceGRF");
    EXPECT_EQ(l.data.time.size(), 50u);
    ASSERT_EQ(l.forces.size(), 2u);
    const ExternalForce& r = l.forces[0];
    EXPECT_EQ(r.name, "Right_GRF");
    EXPECT_EQ(r.line, 5);
    EXPECT_EQ(r.appliedToBody, "calcn_r");
    EXPECT_EQ(r.forceExpressedIn, "ground");
    EXPECT_EQ(r.pointExpressedIn, "ground");
    ASSERT_TRUE(r.hasForce() && r.hasPoint() && r.hasTorque());
    EXPECT_EQ(l.data.labels[static_cast<std::size_t>(r.forceColumns[0])], "ground_force_r_vx");
    EXPECT_EQ(l.data.labels[static_cast<std::size_t>(r.forceColumns[2])], "ground_force_r_vz");
    EXPECT_EQ(l.data.labels[static_cast<std::size_t>(r.pointColumns[1])], "ground_force_r_py");
    EXPECT_EQ(l.data.labels[static_cast<std::size_t>(r.torqueColumns[0])], "ground_torque_r_x");
    const ExternalForce& left = l.forces[1];
    EXPECT_EQ(left.appliedToBody, "calcn_l");
    // The first row: the left foot carries 519 N vertically.
    EXPECT_NEAR(l.data.columns[static_cast<std::size_t>(left.forceColumns[1])][0], 518.9919061, 1e-9);
    EXPECT_NO_THROW(checkBodies(l, {"pelvis", "calcn_r", "calcn_l"}));
    try {
        checkBodies(l, {"pelvis", "calcn_r"});
        ADD_FAILURE();
    } catch (const MotionError& e) {
        EXPECT_EQ(std::string(e.what()), kGait +
                                             "referenceGRF.xml:13: <ExternalForce name=\"Left_GRF\">: "
                                             "applied_to_body 'calcn_l': the model has no such body");
    }
}

TEST(ExternalLoads, TheTrialsCoordinatesAreA4xStatesFile) {
    const MotionTable t = readMotionFile(kGait + "referenceCoordinates.sto");
    EXPECT_EQ(t.version, 1);
    EXPECT_FALSE(t.inDegrees);
    EXPECT_EQ(t.time.size(), 50u);
    EXPECT_EQ(t.labels[0], "/jointset/groundPelvis/pelvis_tilt/value");
}

TEST(ExternalLoads, RefusesBadFilesWithFileAndLine) {
    const std::string f = kGait + "test_loads.xml";
    EXPECT_EQ(errorOf("<OpenSimDocument/>"), f + ":1: no <ExternalLoads> element: not an OpenSim external loads file");
    EXPECT_EQ(errorOf("<ExternalLoads><objects></ExternalLoads>").rfind(f + ":1: not well-formed XML: ", 0), 0u);
    EXPECT_EQ(errorOf(loads("<applied_to_body>calcn_r</applied_to_body><force_identifier>ground_force_r_v"
                            "</force_identifier>",
                            "")),
              f + ":3: <ExternalLoads name=\"x\">: no <datafile>: the loads need their data file");
    EXPECT_EQ(errorOf(loads("<force_identifier>ground_force_r_v</force_identifier>")),
              f + ":5: <ExternalForce name=\"F\">: no <applied_to_body>");
    EXPECT_EQ(errorOf(loads("<applied_to_body>calcn_r</applied_to_body>")),
              f + ":5: <ExternalForce name=\"F\">: applies neither a force nor a torque");
    EXPECT_EQ(errorOf(loads("<applied_to_body>calcn_r</applied_to_body><force_identifier>ground_force_r_"
                            "</force_identifier>")),
              f + ":5: <ExternalForce name=\"F\">: force_identifier 'ground_force_r_' matches 6 columns of " + kGait +
                  "referenceGRF.sto (ground_force_r_vx, ground_force_r_vy, ground_force_r_vz, ground_force_r_px, "
                  "ground_force_r_py, ground_force_r_pz); an ExternalForce needs exactly 3 (x, y, z)");
    EXPECT_EQ(errorOf(loads("<applied_to_body>calcn_r</applied_to_body><force_identifier>grf_v</force_identifier>")),
              f + ":5: <ExternalForce name=\"F\">: force_identifier 'grf_v' matches 0 columns of " + kGait +
                  "referenceGRF.sto; an ExternalForce needs exactly 3 (x, y, z)");
    EXPECT_EQ(errorOf(loads("<applied_to_body>calcn_r</applied_to_body><torque_identifier>ground_torque_r_"
                            "</torque_identifier><point_identifier>ground_force_r_p</point_identifier>")),
              f + ":5: <ExternalForce name=\"F\">: a point_identifier without a force");
    EXPECT_EQ(errorOf(loads("<applied_to_body>calcn_r</applied_to_body><color>red</color>"))
                  .rfind(f + ":6: <color>: unknown element in <ExternalForce name=\"F\"> (known: appliesForce, ", 0),
              0u);
    EXPECT_EQ(errorOf(loads("<applied_to_body>calcn_r</applied_to_body><force_identifier>ground_force_r_v"
                            "</force_identifier>",
                            "<datafile>missing.sto</datafile>")),
              kGait + "missing.sto: cannot open the motion file");
}
