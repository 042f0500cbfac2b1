// The model file's `actuators` section: values as written (controls unbounded by default, .inf
// accepted), a coordinate by joint and index or by name, and every bad entry refused with the
// file, line and field.
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace fsim::model;

namespace {

// Two joints: a hinge and a planar joint with named coordinates. Lines as numbered.
const std::string kModel =
    "bodies:\n"                                                        // 1
    "  - {name: arm, mass: 1.5, inertia: [0.01, 0.01, 0.002]}\n"       // 2
    "  - {name: sled, mass: 2, inertia: [0.01, 0.01, 0.002]}\n"        // 3
    "joints:\n"                                                        // 4
    "  - {name: hinge, type: revolute, parent: ground, child: arm}\n"  // 5
    "  - name: slide\n"                                                // 6
    "    type: planar\n"                                               // 7
    "    parent: arm\n"                                                // 8
    "    child: sled\n"                                                // 9
    "    coordinates:\n"                                               // 10
    "      - {name: rz, motion: rotational}\n"                         // 11
    "      - {name: tx, motion: translational}\n"                      // 12
    "      - {name: ty, motion: translational}\n"                      // 13
    "actuators:\n";                                                    // 14

std::string error(const std::string& entries) {
    try {
        parseModel(kModel + entries, "bad.yaml");
    } catch (const ModelError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(Actuators, ValuesAsWritten) {
    const ModelDescription d = parseModel(kModel +
                                              "  - {joint: hinge, optimal_force: 50}\n"
                                              "  - {name: FX, coordinate: tx, optimal_force: 2, min_control: -.inf, "
                                              "max_control: 3}\n"
                                              "  - {name: R, joint: slide, coordinate: 0, optimal_force: 1, "
                                              "min_control: -0.5, max_control: .inf}\n"
                                              "  - {name: H, coordinate: hinge, optimal_force: 4}\n",
                                          "ok.yaml");
    ASSERT_EQ(d.actuators.size(), 4u);
    EXPECT_EQ(d.actuators[0].name, "hinge_reserve");
    EXPECT_EQ(d.actuators[0].jointIndex, 0);
    EXPECT_EQ(d.actuators[0].optimalForce, 50.0);
    EXPECT_EQ(d.actuators[0].minControl, -HUGE_VAL);
    EXPECT_EQ(d.actuators[0].maxControl, HUGE_VAL);
    EXPECT_EQ(d.actuators[0].line, 15);
    EXPECT_EQ(d.actuators[1].jointIndex, 1);
    EXPECT_EQ(d.actuators[1].coordinate, 1);
    EXPECT_EQ(d.actuators[1].minControl, -HUGE_VAL);
    EXPECT_EQ(d.actuators[1].maxControl, 3.0);
    EXPECT_EQ(d.actuators[2].coordinate, 0);
    EXPECT_EQ(d.actuators[2].minControl, -0.5);
    EXPECT_EQ(d.actuators[2].maxControl, HUGE_VAL);
    EXPECT_EQ(d.actuators[3].jointIndex, 0);
}

TEST(Actuators, BadEntriesAreRefusedWithFileLineAndField) {
    EXPECT_EQ(error("  - {joint: hinge, optimal_force: 0}\n"),
              "bad.yaml:15: actuators[0].optimal_force: must be positive, got 0 N m");
    EXPECT_EQ(error("  - {coordinate: tx, optimal_force: -1}\n"),
              "bad.yaml:15: actuators[0].optimal_force: must be positive, got -1 N");
    EXPECT_EQ(error("  - {joint: hinge}\n"), "bad.yaml:15: actuators[0].optimal_force: required field is missing");
    const std::string unknown = error("  - {coordinate: tz, optimal_force: 1}\n");
    EXPECT_EQ(unknown.rfind("bad.yaml:15: actuators[0].coordinate: no coordinate 'tz'; did you mean", 0), 0u)
        << unknown;
    const std::string unknownInJoint = error("  - {joint: slide, coordinate: tz, optimal_force: 1}\n");
    EXPECT_EQ(unknownInJoint.rfind("bad.yaml:15: actuators[0].coordinate: joint 'slide' has no coordinate 'tz'", 0), 0u)
        << unknownInJoint;
    const std::string joint = error("  - {joint: hinj, optimal_force: 1}\n");
    EXPECT_EQ(joint.rfind("bad.yaml:15: actuators[0].joint: ", 0), 0u) << joint;
    EXPECT_EQ(error("  - {joint: hinge, optimal_force: 1, min_control: 2, max_control: 1}\n")
                  .rfind("bad.yaml:15: actuators[0].min_control: needs min_control <= max_control (got [2, 1])", 0),
              0u);
    EXPECT_EQ(error("  - {joint: hinge, optimal_force: 1, min_control: .inf}\n")
                  .rfind("bad.yaml:15: actuators[0].min_control: needs min_control <= max_control", 0),
              0u);
    EXPECT_EQ(error("  - {joint: hinge, optimal_force: 1}\n  - {joint: hinge, optimal_force: 2}\n"),
              "bad.yaml:16: actuators[1].name: duplicate actuator name 'hinge_reserve' (line 15)");
    const std::string key = error("  - {joint: hinge, optimal_force: 1, gain: 2}\n");
    EXPECT_EQ(key.rfind("bad.yaml:15: actuators[0].gain: ", 0), 0u) << key;
}
