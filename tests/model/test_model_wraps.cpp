// Wrap objects and muscle wraps in the model file: values equal the file (degrees converted, the
// orientation as R = Rx Ry Rz), and each kind of mistake names the file, the line and the field.
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace fsim::model;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void expectError(const std::string& text, int line, const std::string& field, const std::string& contains) {
    try {
        parseModel(text, "bad.yaml");
        ADD_FAILURE() << "no error; expected line " << line << " field " << field;
    } catch (const ModelError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.file(), "bad.yaml");
        EXPECT_EQ(e.line(), line) << what;
        EXPECT_EQ(e.field(), field) << what;
        EXPECT_NE(what.find(contains), std::string::npos) << "message: " << what << "\nexpected: " << contains;
    }
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::logic_error("test bug: '" + from + "' not in text");
    return text.replace(at, from.size(), to);
}

const char* kWrapped =
    "bodies:\n"                                                                       // 1
    "  - {name: arm, mass: 1.5, inertia: [0.01, 0.002, 0.01]}\n"                      // 2
    "  - {name: forearm, mass: 1.2, inertia: [0.008, 0.001, 0.008]}\n"                // 3
    "joints:\n"                                                                       // 4
    "  - {name: shoulder, type: revolute, parent: ground, child: arm}\n"              // 5
    "  - name: elbow\n"                                                               // 6
    "    type: revolute\n"                                                            // 7
    "    parent: arm\n"                                                               // 8
    "    child: forearm\n"                                                            // 9
    "    parent_frame: {location: [0, -0.3, 0], axis: [0, 0, 1]}\n"                   // 10
    "wrap_objects:\n"                                                                 // 11
    "  - name: condyle\n"                                                             // 12
    "    type: cylinder\n"                                                            // 13
    "    body: arm\n"                                                                 // 14
    "    translation: [0, -0.3, 0]\n"                                                 // 15
    "    orientation_deg: [0, 0, 90]\n"                                               // 16
    "    radius: 0.02\n"                                                              // 17
    "    length: 0.1\n"                                                               // 18
    "    quadrant: \"-x\"\n"                                                          // 19
    "  - {name: head, type: ellipsoid, body: arm, dimensions: [0.03, 0.04, 0.05]}\n"  // 20
    "  - {name: ball, type: sphere, body: ground, radius: 0.01}\n"                    // 21
    "muscles:\n"                                                                      // 22
    "  - name: extensor\n"                                                            // 23
    "    max_isometric_force: 1000\n"                                                 // 24
    "    optimal_fiber_length: 0.1\n"                                                 // 25
    "    path:\n"                                                                     // 26
    "      - {body: arm, location: [0.02, -0.1, 0]}\n"                                // 27
    "      - {body: arm, location: [0.02, -0.2, 0]}\n"                                // 28
    "      - {body: forearm, location: [0.02, -0.05, 0]}\n"                           // 29
    "    wraps:\n"                                                                    // 30
    "      - {object: condyle, range: [2, 3]}\n"                                      // 31
    "      - {object: head}\n";                                                       // 32

}  // namespace

TEST(ModelWraps, ValuesAreTheFiles) {
    const ModelDescription d = parseModel(kWrapped, "wrapped.yaml");
    ASSERT_EQ(d.wrapObjects.size(), 3u);
    const WrapObject& c = d.wrapObjects[0];
    EXPECT_EQ(c.type, WrapType::Cylinder);
    EXPECT_EQ(c.bodyIndex, 0);
    EXPECT_EQ(c.line, 12);
    EXPECT_DOUBLE_EQ(c.radius, 0.02);
    EXPECT_DOUBLE_EQ(c.length, 0.1);
    EXPECT_EQ(c.quadrantAxis, 0);
    EXPECT_EQ(c.quadrantSign, -1);
    EXPECT_DOUBLE_EQ(c.translation[1], -0.3);
    // Rz(90 deg): W's x is the body's y, W's y the body's -x.
    EXPECT_NEAR(c.rotation[1][0], 1.0, 1e-15);
    EXPECT_NEAR(c.rotation[0][1], -1.0, 1e-15);
    EXPECT_NEAR(c.rotation[2][2], 1.0, 1e-15);
    EXPECT_NEAR(c.orientation[2], 90 * kDeg, 1e-15);
    EXPECT_EQ(d.wrapObjects[1].type, WrapType::Ellipsoid);
    EXPECT_DOUBLE_EQ(d.wrapObjects[1].dimensions[2], 0.05);
    EXPECT_EQ(d.wrapObjects[1].quadrantAxis, -1);
    EXPECT_EQ(d.wrapObjects[2].bodyIndex, kGround);
    ASSERT_EQ(d.muscles[0].wraps.size(), 2u);
    EXPECT_EQ(d.muscles[0].wraps[0].objectIndex, 0);
    EXPECT_EQ(d.muscles[0].wraps[0].rangeBegin, 2);
    EXPECT_EQ(d.muscles[0].wraps[0].rangeEnd, 3);
    EXPECT_EQ(d.muscles[0].wraps[1].objectIndex, 1);
    EXPECT_EQ(d.muscles[0].wraps[1].rangeBegin, -1);
    EXPECT_EQ(d.muscles[0].wraps[1].rangeEnd, -1);
}

TEST(ModelWraps, MistakesNameFileLineAndField) {
    const std::string t = kWrapped;
    expectError(replaced(t, "body: arm\n", "body: humerus\n"), 14, "wrap_objects[0].body", "unknown body 'humerus'");
    expectError(replaced(t, "radius: 0.02", "radius: 0"), 17, "wrap_objects[0].radius", "must be positive");
    expectError(replaced(t, "radius: 0.02", "radius: -0.02"), 17, "wrap_objects[0].radius", "must be positive");
    expectError(replaced(t, "length: 0.1", "length: 0"), 18, "wrap_objects[0].length", "must be positive");
    expectError(replaced(t, "quadrant: \"-x\"", "quadrant: \"-w\""), 19, "wrap_objects[0].quadrant",
                "unknown quadrant '-w'");
    expectError(replaced(t, "quadrant: \"-x\"", "quadrant: \"+z\""), 19, "wrap_objects[0].quadrant",
                "along the cylinder's own axis");
    expectError(replaced(t, "[0.03, 0.04, 0.05]", "[0.03, 0, 0.05]"), 20, "wrap_objects[1].dimensions",
                "every semi-axis must be positive");
    expectError(replaced(t, "type: cylinder", "type: cone"), 13, "wrap_objects[0].type",
                "unknown wrap object type 'cone'");
    expectError(replaced(t, "name: head", "name: condyle"), 20, "wrap_objects[1].name", "duplicate wrap object");
    expectError(replaced(t, "    length: 0.1\n", ""), 12, "wrap_objects[0].length", "missing");
    expectError(replaced(t, "{object: head}", "{object: heda}"), 32, "muscles[0].wraps[1].object",
                "unknown wrap object 'heda'; did you mean 'head'?");
    expectError(replaced(t, "{object: head}", "{object: condyle}"), 32, "muscles[0].wraps[1].object",
                "already wraps over 'condyle'");
    expectError(replaced(t, "range: [2, 3]", "range: [2, 4]"), 31, "muscles[0].wraps[0].range", "from 1 to 3");
    expectError(replaced(t, "range: [2, 3]", "range: [3, 2]"), 31, "muscles[0].wraps[0].range", "must come before");
    expectError(replaced(t, "range: [2, 3]", "range: [2]"), 31, "muscles[0].wraps[0].range", "[first, last]");
    expectError(replaced(t, "{object: head}", "{object: head, side: left}"), 32, "muscles[0].wraps[1].side", "unknown");
}

namespace {
const char* kConditional =
    "bodies:\n"                                                                   // 1
    "  - {name: arm, mass: 1.5, inertia: [0.01, 0.002, 0.01]}\n"                  // 2
    "  - {name: forearm, mass: 1.2, inertia: [0.008, 0.001, 0.008]}\n"            // 3
    "joints:\n"                                                                   // 4
    "  - {name: shoulder, type: revolute, parent: ground, child: arm}\n"          // 5
    "  - {name: elbow, type: revolute, parent: arm, child: forearm}\n"            // 6
    "  - {name: lid, type: revolute, parent: forearm, child: arm}\n"              // 7
    "muscles:\n"                                                                  // 8
    "  - name: flexor\n"                                                          // 9
    "    max_isometric_force: 1000\n"                                             // 10
    "    optimal_fiber_length: 0.1\n"                                             // 11
    "    path:\n"                                                                 // 12
    "      - {body: arm, location: [0.02, -0.1, 0]}\n"                            // 13
    "      - body: arm\n"                                                         // 14
    "        location: [0.03, -0.2, 0]\n"                                         // 15
    "        active_when: {joint: elbow, coordinate: 0, range_deg: [20, 120]}\n"  // 16
    "      - {body: forearm, location: [0.02, -0.05, 0]}\n";                      // 17
}  // namespace

TEST(ModelConditionalPoints, ValuesAreTheFilesAndMistakesNameFileLineAndField) {
    const std::string t = replaced(kConditional, "  - {name: lid, type: revolute, parent: forearm, child: arm}\n", "");
    const ModelDescription d = parseModel(t, "conditional.yaml");
    const PathPoint& p = d.muscles[0].path[1];
    ASSERT_TRUE(p.isConditional());
    EXPECT_EQ(p.conditionJoint, d.findJoint("elbow"));
    EXPECT_EQ(p.conditionCoordinate, 0);
    EXPECT_NEAR(p.activeLo, 20 * kDeg, 1e-16);
    EXPECT_NEAR(p.activeHi, 120 * kDeg, 1e-16);
    EXPECT_FALSE(d.muscles[0].path[0].isConditional());

    expectError(replaced(t, "joint: elbow, coordinate", "joint: elbw, coordinate"), 15,
                "muscles[0].path[1].active_when.joint", "unknown joint 'elbw'; did you mean 'elbow'?");
    expectError(replaced(t, "coordinate: 0, range", "coordinate: 1, range"), 15,
                "muscles[0].path[1].active_when.coordinate", "has coordinates 0..0, got 1");
    expectError(replaced(t, "[20, 120]", "[120, 20]"), 15, "muscles[0].path[1].active_when.range_deg", "lo < hi");
    expectError(replaced(t, "range_deg: [20, 120]", "rnge_deg: [20, 120]"), 15,
                "muscles[0].path[1].active_when.rnge_deg", "range_deg");
    expectError(
        replaced(t, "      - {body: arm, location: [0.02, -0.1, 0]}\n",
                 "      - {body: arm, location: [0.02, -0.1, 0], active_when: {joint: elbow, range_deg: [0, 1]}}\n"),
        12, "muscles[0].path[0].active_when", "only via points may be conditional");
    // A closure joint (lid closes the loop arm-forearm) has no tree coordinate to follow.
    const std::string loop = replaced(kConditional, "joint: elbow, coordinate", "joint: lid, coordinate");
    expectError(loop, 16, "muscles[0].path[1].active_when.joint", "'lid' closes a loop");
}

TEST(ModelMovingPoints, ValuesAreTheFilesAndMistakesNameFileLineAndField) {
    const std::string base =
        replaced(kConditional, "  - {name: lid, type: revolute, parent: forearm, child: arm}\n", "");
    const std::string t = replaced(
        base,
        "        location: [0.03, -0.2, 0]\n        active_when: {joint: elbow, coordinate: 0, range_deg: [20, 120]}\n",
        "        moving: {joint: elbow, x: {angles_deg: [0, 90, 180], values: [0.03, 0.04, 0.02]}, y: -0.2, z: 0}\n");
    const ModelDescription d = parseModel(t, "moving.yaml");
    const PathPoint& p = d.muscles[0].path[1];
    ASSERT_TRUE(p.isMoving());
    EXPECT_FALSE(p.isConditional());
    EXPECT_EQ(p.movingJoint, d.findJoint("elbow"));
    EXPECT_NEAR(p.locationFunctions[0].value(90 * kDeg), 0.04, 1e-15);  // through its knots
    EXPECT_NEAR(p.locationFunctions[0].value(180 * kDeg), 0.02, 1e-15);
    EXPECT_EQ(p.locationFunctions[1].value(1.0), -0.2);
    EXPECT_NEAR(p.location[0], 0.03, 1e-15);  // the location at angle 0

    expectError(replaced(t, "y: -0.2, z: 0}", "y: -0.2}"), 14, "muscles[0].path[1].moving.z", "missing");
    expectError(replaced(t, "values: [0.03, 0.04, 0.02]", "values: [0.03, 0.04]"), 14,
                "muscles[0].path[1].moving.x.values", "one value per angle");
    expectError(replaced(t, "angles_deg: [0, 90, 180]", "angles_deg: [0, 90, 90]"), 14,
                "muscles[0].path[1].moving.x.angles_deg", "strictly increasing");
    expectError(replaced(t, "moving: {joint: elbow,", "moving: {joint: elbo,"), 14, "muscles[0].path[1].moving.joint",
                "unknown joint 'elbo'");
    expectError(replaced(t, "      - body: arm\n        moving:",
                         "      - body: arm\n        location: [0, 0, 0]\n        moving:"),
                14, "muscles[0].path[1].location", "given by `moving`");
}
