// The Storage/motion reader: OpenSim's arm26 inverse-kinematics file (SIMM-style header), a
// version-1 file with 4.x column paths, OpenSim's degrees rule, and every refusal with FILE:LINE.
#include "motion/MotionFile.h"

#include <gtest/gtest.h>

#include <string>

using namespace fsim::motion;

namespace {
const std::string kData = std::string(FSIM_SOURCE_DIR) + "/tests/motion/data/";

std::string errorOf(const std::string& text, const std::string& path) {
    try {
        parseMotion(text, path);
    } catch (const MotionError& e) {
        return e.what();
    }
    return "(no error)";
}

const std::string kVersion1 =
    "states\nversion=1\nnRows=3\nnColumns=3\ninDegrees=no\nendheader\n"
    "time\t/jointset/r_elbow/r_elbow_flex/value\t/jointset/r_elbow/r_elbow_flex/speed\n"
    "0\t0.5\t0\n0.01\t0.51\t1\n0.02\t0.53\t2\n";
}  // namespace

TEST(MotionFile, ReadsOpenSimsArm26InverseKinematics) {
    const MotionTable t = readMotionFile(kData + "arm26_InverseKinematics.mot");
    EXPECT_EQ(t.name, "inverse kinematics");
    EXPECT_EQ(t.version, 0);
    EXPECT_TRUE(t.inDegrees);  // a version-0 .mot: SIMM's degrees
    ASSERT_EQ(t.labels.size(), 11u);
    EXPECT_EQ(t.labels[0], "r_shoulder_elev");
    EXPECT_EQ(t.labels[1], "r_elbow_flex");
    ASSERT_EQ(t.time.size(), 121u);
    EXPECT_DOUBLE_EQ(t.time.front(), 0.0);
    EXPECT_DOUBLE_EQ(t.time.back(), 1.0);
    EXPECT_DOUBLE_EQ(t.columns[1][0], 0.89932091);
    EXPECT_DOUBLE_EQ(t.columns[0][1], -0.34635835);
    EXPECT_EQ(t.labelLine, 12);
    EXPECT_EQ(t.rowLines.front(), 13);
    EXPECT_EQ(t.findColumn("r_elbow_flex"), 1);
    EXPECT_EQ(t.findColumn("r_elbow"), -1);
}

TEST(MotionFile, ReadsVersion1WithStatePaths) {
    const MotionTable t = parseMotion(kVersion1, "states.sto");
    EXPECT_EQ(t.version, 1);
    EXPECT_FALSE(t.inDegrees);
    ASSERT_EQ(t.labels.size(), 2u);
    EXPECT_EQ(t.labels[0], "/jointset/r_elbow/r_elbow_flex/value");
    EXPECT_DOUBLE_EQ(t.columns[0][2], 0.53);
}

TEST(MotionFile, DegreesAsOpenSimDecides) {
    const std::string body = "endheader\ntime q\n0 1\n1 2\n";
    EXPECT_FALSE(parseMotion("x\n" + body, "a.sto").inDegrees);               // says nothing: radians
    EXPECT_TRUE(parseMotion("x\n" + body, "a.mot").inDegrees);                // version-0 .mot
    EXPECT_TRUE(parseMotion("x\ninDegrees=no\n" + body, "a.MOT").inDegrees);  // SIMM rule wins
    EXPECT_TRUE(parseMotion("x\ninDegrees=yes\n" + body, "a.sto").inDegrees);
    EXPECT_TRUE(parseMotion("x\nAngles are in degrees.\n" + body, "a.sto").inDegrees);
    EXPECT_FALSE(parseMotion("x\nversion=1\ninDegrees=no\n" + body, "a.mot").inDegrees);
    EXPECT_FALSE(parseMotion("x\nversion=1\n" + body, "a.mot").inDegrees);
}

TEST(MotionFile, RefusesBadFilesWithFileAndLine) {
    EXPECT_EQ(errorOf("x\nendheader\ntime q\n0 1\n0.1 nan\n", "m.sto"), "m.sto:5: q: nan (every value must be finite)");
    EXPECT_EQ(errorOf("x\nendheader\ntime q\n0 1\n0.1 abc\n", "m.sto"), "m.sto:5: q: 'abc' is not a number");
    EXPECT_EQ(errorOf("x\nendheader\ntime q\n0 1\n0 2\n", "m.sto"),
              "m.sto:5: time 0 does not increase (the previous row, line 4, is at 0.000000 s)");
    EXPECT_EQ(errorOf("x\nendheader\ntime q r\n0 1 2\n0.1 2\n", "m.sto"),
              "m.sto:5: this row has 2 fields, the label row (line 3) 3");
    EXPECT_EQ(errorOf("x\nnRows=3\nendheader\ntime q\n0 1\n0.1 2\n", "m.sto"),
              "m.sto:2: nRows=3 but the file has 2 data rows");
    EXPECT_EQ(errorOf("x\nnColumns=3\nendheader\ntime q\n0 1\n0.1 2\n", "m.sto"),
              "m.sto:2: nColumns=3 but the label row (line 4) has 2 columns");
    EXPECT_EQ(errorOf("x\ntime q\n0 1\n", "m.sto"),
              "m.sto:3: no 'endheader' line: not an OpenSim Storage or motion file");
    EXPECT_EQ(errorOf("x\nendheader\nframe q\n0 1\n1 2\n", "m.sto"),
              "m.sto:3: the first column must be 'time', got 'frame'");
    EXPECT_EQ(errorOf("x\nendheader\ntime q\n0 1\n", "m.sto"),
              "m.sto:4: a motion needs at least 2 rows, the file has 1");
    EXPECT_EQ(errorOf("x\ninDegrees=maybe\nendheader\ntime q\n0 1\n1 1\n", "m.sto"),
              "m.sto:2: inDegrees: expected yes or no, got 'maybe'");
    EXPECT_THROW(readMotionFile(kData + "no_such_file.mot"), MotionError);
    try {
        readMotionFile(kData);
        ADD_FAILURE();
    } catch (const MotionError& e) {
        EXPECT_EQ(std::string(e.what()), kData + ": a folder, not a motion file");
    }
}

TEST(MotionFile, ReadsTheGait2354WalkingTrial) {
    // An OpenSim IK result of the 3.x era: no version, `Angles are in degrees.`, 23 coordinates.
    const MotionTable t = readMotionFile(kData + "gait2354/subject01_walk1_ik.mot");
    EXPECT_EQ(t.name, "Coordinates");
    EXPECT_TRUE(t.inDegrees);
    ASSERT_EQ(t.labels.size(), 23u);
    EXPECT_EQ(t.labels[9], "knee_angle_r");
    ASSERT_EQ(t.time.size(), 211u);
    EXPECT_DOUBLE_EQ(t.time.front(), 0.5);
    EXPECT_DOUBLE_EQ(t.columns[9][0], -17.89026917);
    // The same header in a .sto: degrees because it says so.
    const std::string sto =
        "Coordinates\nnRows=2\nnColumns=2\n\nAngles are in degrees.\n\nendheader\ntime\tq\n0\t1\n1\t2\n";
    EXPECT_TRUE(parseMotion(sto, "c.sto").inDegrees);
    EXPECT_EQ(errorOf("", "empty.sto"), "empty.sto:1: no 'endheader' line: not an OpenSim Storage or motion file");
}
