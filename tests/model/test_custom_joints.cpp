// Planar and custom joints and coordinate couplers in the model file: the values read (units: deg
// for rotational, m for translational coordinates; functions in SI) and every mistake refused with
// the file, line and field.
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsim::model;

namespace {

const char* kCustom = R"(bodies:
  - {name: thigh, mass: 5, inertia: [0.1, 0.02, 0.1]}
  - {name: shank, mass: 3, inertia: [0.05, 0.01, 0.05]}
joints:
  - name: pelvis
    type: planar
    parent: ground
    child: thigh
    coordinates:
      - {name: tilt, initial_deg: 10, range_deg: [-90, 90]}
      - {name: tx, initial_m: 0.2, speed_m_s: 1.5}
      - {name: ty, initial_m: 0.9, range_m: [0.5, 1.5]}
  - name: knee
    type: custom
    parent: thigh
    child: shank
    parent_frame: {location: [0, -0.4, 0]}
    coordinates:
      - {name: flexion, motion: rotational, initial_deg: -30, range_deg: [-120, 10]}
    rotations:
      - {axis: [0, 0, 1], coordinate: flexion}
    translations:
      - {axis: [1, 0, 0], coordinate: flexion, function: {type: simm_spline, x: [-2, -1, 0, 0.2], y: [0.001, 0.003, 0.002, 0.0]}}
      - {axis: [0, 1, 0], function: {type: constant, value: -0.01}}
couplers:
  - name: c
    dependent: {joint: pelvis, coordinate: tx}
    independent: {joint: knee, coordinate: flexion}
    function: {type: multiplier, scale: 2, function: {type: linear, slope: 0.5, intercept: 0.1}}
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

void expectError(const std::string& text, int line, const std::string& field, const std::string& contains) {
    try {
        parseModel(text, "bad.yaml");
        ADD_FAILURE() << "no error; expected line " << line << " field " << field;
    } catch (const ModelError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("bad.yaml:" + std::to_string(line) + ": " + field + ": ", 0), 0u) << what;
        EXPECT_NE(what.find(contains), std::string::npos) << what << "\nexpected to contain: " << contains;
    }
}

}  // namespace

TEST(CustomJoints, ValuesEqualTheFile) {
    const ModelDescription d = parseModel(kCustom, "custom.yaml");
    const Joint& p = d.joints[0];
    EXPECT_EQ(p.type, JointType::Planar);
    EXPECT_EQ(p.coordinateCount(), 3);
    EXPECT_EQ(p.coordinateNames, (std::vector<std::string>{"tilt", "tx", "ty"}));
    EXPECT_EQ(p.motion[1], MotionType::Translational);
    EXPECT_NEAR(p.initialAngles[0], 10 * M_PI / 180, 1e-15);
    EXPECT_EQ(p.initialAngles[1], 0.2);
    EXPECT_EQ(p.initialRates[1], 1.5);
    EXPECT_FALSE(p.ranges[1].has_value());
    EXPECT_EQ(p.ranges[2]->lo, 0.5);
    const Joint& k = d.joints[1];
    EXPECT_EQ(k.type, JointType::Custom);
    EXPECT_EQ(k.coordinateCount(), 1);
    EXPECT_TRUE(k.transform.rotations[0].function.isIdentity());
    EXPECT_EQ(k.transform.translations[0].coordinate, 0);
    EXPECT_NEAR(k.transform.translations[0].function.evaluate(-1.0), 0.003, 1e-15);
    EXPECT_EQ(k.transform.translations[1].coordinate, -1);
    EXPECT_EQ(k.transform.translations[1].function.evaluate(5.0), -0.01);
    EXPECT_EQ(d.coordinateCount(), 4);
    ASSERT_EQ(d.couplers.size(), 1u);
    EXPECT_EQ(d.couplers[0].dependentJoint, 0);
    EXPECT_EQ(d.couplers[0].dependentCoordinate, 1);
    EXPECT_EQ(d.couplers[0].independentJoint, 1);
    EXPECT_NEAR(d.couplers[0].function.evaluate(0.4), 2 * (0.5 * 0.4 + 0.1), 1e-15);
    EXPECT_EQ(d.couplers[0].function.evaluate(0.4, 1), 1.0);
}

TEST(CustomJoints, MistakesNameFileLineAndField) {
    expectError(replaced(kCustom, "{name: tx, initial_m: 0.2", "{name: tx, initial_deg: 0.2"), 11,
                "joints[0].coordinates[1].initial_deg", "a translational coordinate is written in m: use 'initial_m'");
    expectError(replaced(kCustom, "{name: tilt, initial_deg", "{name: tilt, motion: translational, initial_deg"), 10,
                "joints[0].coordinates[0].motion", "coordinate 0 of a planar joint is rotational");
    expectError(replaced(kCustom, "range_m: [0.5, 1.5]", "range_m: [1.5, 0.5]"), 12, "joints[0].coordinates[2].range_m",
                "the lower end of a range must be below its upper end");
    expectError(replaced(kCustom, "{name: flexion, motion: rotational", "{name: tilt, motion: rotational"), 19,
                "joints[1].coordinates[0].name", "coordinate name 'tilt' is already used by joint 'pelvis'");
    expectError(replaced(kCustom, "{axis: [0, 0, 1], coordinate: flexion}", "{axis: [0, 0, 1], coordinate: flexon}"),
                21, "joints[1].rotations[0].coordinate",
                "joint 'knee' has no coordinate 'flexon'; did you mean 'flexion'?");
    expectError(replaced(kCustom, "x: [-2, -1, 0, 0.2]", "x: [-2, -1, -1, 0.2]"), 23,
                "joints[1].translations[0].function.x[2]", "x values must increase strictly");
    expectError(replaced(kCustom, "{type: constant, value: -0.01}", "{type: linear, slope: 1}"), 24,
                "joints[1].translations[1].function", "an axis without a coordinate must have a constant function");
    expectError(
        replaced(
            kCustom,
            "coordinate: flexion, function: {type: simm_spline, x: [-2, -1, 0, 0.2], y: [0.001, 0.003, 0.002, 0.0]}",
            "coordinate: flexion, function: {type: linear, slope: 0, intercept: 0.01}"),
        23, "joints[1].translations[0].function", "a constant function does not follow coordinate 'flexion'");
    expectError(replaced(kCustom, "{type: simm_spline, x:", "{type: spline, x:"), 23,
                "joints[1].translations[0].function.type", "unknown function type 'spline'");
    expectError(replaced(kCustom, "      - {axis: [0, 1, 0], function: {type: constant, value: -0.01}}\n",
                         "      - {axis: [2, 0, 0], function: {type: constant, value: -0.01}}\n"),
                24, "joints[1].translations[1]", "axis is parallel to translations[0]");
    expectError(replaced(kCustom, "range_deg: [-120, 10]}\n", "range_deg: [-120, 10]}\n      - {name: spare}\n"), 13,
                "joints[1].coordinates[1]", "coordinate 'spare' moves no axis");
    expectError(replaced(kCustom, "dependent: {joint: pelvis, coordinate: tx}",
                         "dependent: {joint: knee, coordinate: flexion}"),
                28, "couplers[0].independent", "is the dependent coordinate itself");
    expectError(
        replaced(kCustom, "dependent: {joint: pelvis, coordinate: tx}", "dependent: {joint: pelvis, coordinate: 3}"),
        27, "couplers[0].dependent.coordinate", "joint 'pelvis' has coordinates 0..2, got 3");
    expectError(
        std::string(kCustom) + "drivers:\n  - {joint: pelvis, coordinate: tx, angle: {type: constant, value: 0.1}}\n",
        31, "drivers[0]", "follows coupler 'c'");
    expectError(
        std::string(kCustom) + "drivers:\n  - {joint: pelvis, coordinate: ty, angle: {type: constant, value: 2.0}}\n",
        31, "drivers[0].angle.value",
        "the ty displacement is 2 m at all times, outside coordinates[2].range_m [0.5, 1.5]");
}
