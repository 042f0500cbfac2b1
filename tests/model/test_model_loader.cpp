// Model-file loader: every bundled model loads; values equal the file (units converted as
// documented); every kind of mistake gives a ModelError naming the file, the line and the field.
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

using namespace fsim::model;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string modelPath(const std::string& file) { return std::string(FSIM_MODELS_DIR) + "/" + file; }

/// Parses `text` as "bad.yaml" and checks the error names that file, `line` and `field`, and that
/// the message contains `contains`.
void expectError(const std::string& text, int line, const std::string& field, const std::string& contains) {
    try {
        parseModel(text, "bad.yaml");
        ADD_FAILURE() << "no error; expected line " << line << " field " << field;
    } catch (const ModelError& e) {
        const std::string what = e.what();
        const std::string prefix = "bad.yaml:" + std::to_string(line) + ": " + (field.empty() ? "" : field + ": ");
        EXPECT_EQ(what.rfind(prefix, 0), 0u) << "message: " << what << "\nexpected prefix: " << prefix;
        EXPECT_EQ(e.file(), "bad.yaml");
        EXPECT_EQ(e.line(), line) << what;
        EXPECT_EQ(e.field(), field) << what;
        EXPECT_NE(what.find(contains), std::string::npos)
            << "message: " << what << "\nexpected to contain: " << contains;
    }
}

// A minimal valid model; the bad inputs below are variations of it (line numbers matter).
const char* kMinimal =
    "bodies:\n"                           // 1
    "  - name: arm\n"                     // 2
    "    mass: 1.5\n"                     // 3
    "    inertia: [0.01, 0.01, 0.002]\n"  // 4
    "joints:\n"                           // 5
    "  - name: hinge\n"                   // 6
    "    type: revolute\n"                // 7
    "    parent: ground\n"                // 8
    "    child: arm\n";                   // 9

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::logic_error("test bug: '" + from + "' not in text");
    return text.replace(at, from.size(), to);
}

// Two bodies, one muscle: lines as numbered.
const char* kWithMuscle =
    "bodies:\n"                                                           // 1
    "  - name: arm\n"                                                     // 2
    "    mass: 1.5\n"                                                     // 3
    "    inertia: [0.01, 0.002, 0.01]\n"                                  // 4
    "  - name: forearm\n"                                                 // 5
    "    mass: 1.2\n"                                                     // 6
    "    inertia: [0.008, 0.001, 0.008]\n"                                // 7
    "    points: {insertion: [0, -0.02, 0]}\n"                            // 8
    "joints:\n"                                                           // 9
    "  - {name: shoulder, type: revolute, parent: ground, child: arm}\n"  // 10
    "  - name: elbow\n"                                                   // 11
    "    type: revolute\n"                                                // 12
    "    parent: arm\n"                                                   // 13
    "    child: forearm\n"                                                // 14
    "    parent_frame: {location: [0, -0.3, 0], axis: [0, 0, 1]}\n"       // 15
    "muscles:\n"                                                          // 16
    "  - name: flexor\n"                                                  // 17
    "    max_isometric_force: 1000\n"                                     // 18
    "    optimal_fiber_length: 0.1\n"                                     // 19
    "    path:\n"                                                         // 20
    "      - {body: arm, location: [0, -0.15, 0]}\n"                      // 21
    "      - {body: forearm, location: insertion}\n"                      // 22
    "    fatigue: {preset: paper}\n"                                      // 23
    "drivers:\n"                                                          // 24
    "  - joint: elbow\n"                                                  // 25
    "    angle: {type: constant, value_deg: 90}\n";                       // 26

}  // namespace

// ---------------------------------------------------------------------------------------------
// Bundled models

TEST(BundledModels, EveryModelLoads) {
    const std::set<std::string> expected{"example.yaml", "simple_pendulum.yaml", "double_pendulum_3d.yaml",
                                         "elbow.yaml",   "shoulder_elbow.yaml",  "four_bar.yaml"};
    std::set<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(FSIM_MODELS_DIR)) {
        if (entry.path().extension() != ".yaml") continue;
        const std::string file = entry.path().filename().string();
        found.insert(file);
        SCOPED_TRACE(file);
        ModelDescription m;
        ASSERT_NO_THROW(m = loadModelFile(entry.path().string())) << [&] {
            try {
                loadModelFile(entry.path().string());
            } catch (const std::exception& e) {
                return std::string(e.what());
            }
            return std::string();
        }();
        EXPECT_FALSE(m.name.empty());
        EXPECT_FALSE(m.bodies.empty());
        EXPECT_EQ(m.graph.inboardJoint.size(), m.bodies.size());
        EXPECT_EQ(m.graph.treeJoints.size(), m.bodies.size());  // one inboard joint per body
        EXPECT_EQ(m.graph.treeJoints.size() + m.graph.closureJoints.size(), m.joints.size());
    }
    for (const std::string& f : expected) EXPECT_TRUE(found.count(f)) << f << " is missing";
}

TEST(BundledModels, TopologyIsReported) {
    const ModelDescription fb = loadModelFile(modelPath("four_bar.yaml"));
    ASSERT_EQ(fb.graph.closureJoints.size(), 1u);
    EXPECT_EQ(fb.joints[static_cast<std::size_t>(fb.graph.closureJoints[0])].name, "coupler_rocker");
    EXPECT_FALSE(fb.graph.isTree());
    EXPECT_EQ(fb.graph.describe(fb.joints), "tree of 3 joints rooted at ground plus 1 closure joint (coupler_rocker)");

    const ModelDescription el = loadModelFile(modelPath("elbow.yaml"));
    EXPECT_TRUE(el.graph.isTree());
    EXPECT_EQ(el.graph.describe(el.joints), "tree of 3 joints rooted at ground");
    // Tree order: a body's inboard joint comes before its children's.
    EXPECT_EQ(el.joints[static_cast<std::size_t>(el.graph.treeJoints[0])].name, "torso_fixed");
    EXPECT_EQ(el.joints[static_cast<std::size_t>(el.graph.treeJoints[2])].name, "elbow");
}

TEST(BundledModels, ElbowModelMatchesThePaperSetup) {
    const ModelDescription m = loadModelFile(modelPath("elbow.yaml"));
    ASSERT_EQ(m.bodies.size(), 3u);
    ASSERT_EQ(m.muscles.size(), 1u);
    const Muscle& mu = m.muscles[0];
    EXPECT_EQ(mu.fatiguePreset, "paper");
    EXPECT_DOUBLE_EQ(mu.fatigue.F, 0.016);
    EXPECT_DOUBLE_EQ(mu.fatigue.R, 0.0024);
    EXPECT_DOUBLE_EQ(mu.fatigue.LD, 10.0);
    EXPECT_DOUBLE_EQ(mu.fatigue.LR, 10.0);
    EXPECT_DOUBLE_EQ(mu.initialState.MR, 1.0);
    // The hand load: 100 N down at 30 cm from the elbow on the forearm.
    ASSERT_EQ(m.loads.size(), 1u);
    EXPECT_EQ(m.loads[0].body, "forearm");
    EXPECT_DOUBLE_EQ(m.loads[0].point[1], -0.30);
    EXPECT_DOUBLE_EQ(m.loads[0].force[1], -100.0);
    EXPECT_EQ(m.loads[0].frame, LoadFrame::Ground);
    // Drivers: shoulder free, elbow bounded (the flexor spans only the elbow).
    ASSERT_EQ(m.drivers.size(), 2u);
    EXPECT_EQ(m.drivers[0].joint, "shoulder");
    EXPECT_FALSE(m.drivers[0].spannedByMuscle);
    EXPECT_FALSE(m.drivers[0].boundedEffort);
    EXPECT_EQ(m.drivers[1].joint, "elbow");
    EXPECT_TRUE(m.drivers[1].spannedByMuscle);
    EXPECT_TRUE(m.drivers[1].boundedEffort);
    EXPECT_NEAR(m.drivers[1].angle.evaluate(1.0), 120 * kDeg, 1e-12);  // quarter period: peak
    // arm26's ranges of motion (range_deg), in radians; the drivers (0 and 60..120 deg) respect them.
    const Joint& shoulder = m.joints[static_cast<std::size_t>(m.findJoint("shoulder"))];
    const Joint& elbow = m.joints[static_cast<std::size_t>(m.findJoint("elbow"))];
    ASSERT_EQ(shoulder.ranges.size(), 1u);
    ASSERT_TRUE(shoulder.ranges[0] && elbow.ranges.size() == 1 && elbow.ranges[0]);
    EXPECT_NEAR(shoulder.ranges[0]->lo, -90 * kDeg, 1e-15);
    EXPECT_NEAR(shoulder.ranges[0]->hi, 180 * kDeg, 1e-15);
    EXPECT_EQ(elbow.ranges[0]->lo, 0.0);
    EXPECT_NEAR(elbow.ranges[0]->hi, 130 * kDeg, 1e-15);
    EXPECT_TRUE(m.joints[static_cast<std::size_t>(m.findJoint("torso_fixed"))].ranges.empty());
}

TEST(BundledModels, BiarticularMuscleSpansShoulderAndElbow) {
    const ModelDescription m = loadModelFile(modelPath("shoulder_elbow.yaml"));
    const Joint& sh = m.joints[static_cast<std::size_t>(m.findJoint("shoulder"))];
    EXPECT_EQ(sh.type, JointType::Spherical);
    ASSERT_EQ(sh.initialAngles.size(), 3u);
    EXPECT_NEAR(sh.initialAngles[0], 10 * kDeg, 1e-15);
    EXPECT_NEAR(sh.initialAngles[2], 20 * kDeg, 1e-15);
    const Muscle& bic = m.muscles[static_cast<std::size_t>(m.findMuscle("BIClong"))];
    EXPECT_EQ(bic.path.size(), 9u);
    EXPECT_EQ(bic.path.front().bodyIndex, kGround);
    EXPECT_EQ(bic.path.back().body, "forearm");
    for (const Driver& d : m.drivers) EXPECT_TRUE(d.spannedByMuscle) << d.name;
    EXPECT_EQ(m.drivers[0].name, "shoulder_0");
    EXPECT_EQ(m.drivers[3].name, "elbow");
    const std::vector<int> js = m.treePathJoints(m.findBody("forearm"), m.findBody("arm"));
    ASSERT_EQ(js.size(), 1u);
    EXPECT_EQ(m.joints[static_cast<std::size_t>(js[0])].name, "elbow");
    const std::vector<int> toGround = m.treePathJoints(kGround, m.findBody("forearm"));
    ASSERT_EQ(toGround.size(), 2u);
    EXPECT_EQ(m.joints[static_cast<std::size_t>(toGround[0])].name, "elbow");
    EXPECT_EQ(m.joints[static_cast<std::size_t>(toGround[1])].name, "shoulder");
    EXPECT_TRUE(m.treePathJoints(m.findBody("arm"), m.findBody("arm")).empty());
}

TEST(BundledModels, DoublePendulumHasFullInertiaAndUniversalJoint) {
    const ModelDescription m = loadModelFile(modelPath("double_pendulum_3d.yaml"));
    const Body& lower = m.bodies[static_cast<std::size_t>(m.findBody("lower"))];
    EXPECT_DOUBLE_EQ(lower.inertia[0][1], 0.00045);
    EXPECT_DOUBLE_EQ(lower.inertia[1][0], 0.00045);
    EXPECT_DOUBLE_EQ(lower.inertia[1][2], 0.0002);
    EXPECT_DOUBLE_EQ(lower.inertia[0][2], 0.0);
    const Joint& mid = m.joints[static_cast<std::size_t>(m.findJoint("middle"))];
    EXPECT_EQ(mid.type, JointType::Universal);
    EXPECT_DOUBLE_EQ(mid.inParent.location[1], -0.5);  // from the named point "bottom"
    ASSERT_EQ(mid.initialAngles.size(), 2u);
    EXPECT_NEAR(mid.initialAngles[1], 15 * kDeg, 1e-15);
    const Joint& top = m.joints[static_cast<std::size_t>(m.findJoint("shoulder"))];
    EXPECT_NEAR(top.initialRates[1], 90 * kDeg, 1e-15);
    EXPECT_EQ(top.initialRates[2], 0.0);
}

TEST(BundledModels, FourBarSplineDriverIsConstantSpeed) {
    const ModelDescription m = loadModelFile(modelPath("four_bar.yaml"));
    ASSERT_EQ(m.drivers.size(), 1u);
    const TimeFunction& f = m.drivers[0].angle;
    EXPECT_EQ(f.getType(), TimeFunction::Type::Spline);
    EXPECT_FALSE(m.drivers[0].boundedEffort);
    for (double t : {0.0, 0.7, 3.3}) {
        EXPECT_NEAR(f.evaluate(t), (90 + 180 * t) * kDeg, 1e-12);
        EXPECT_NEAR(f.evaluate(t, 1), 180 * kDeg, 1e-12);
    }
}

// ---------------------------------------------------------------------------------------------
// Values equal the file, units converted as documented (example.yaml)

TEST(ExampleModel, ValuesEqualTheFile) {
    const ModelDescription m = loadModelFile(modelPath("example.yaml"));
    EXPECT_EQ(m.name, "example_arm");
    EXPECT_EQ(m.sourceName, modelPath("example.yaml"));
    EXPECT_NE(m.description.find("Torso fixed to ground"), std::string::npos);
    EXPECT_EQ(m.gravity, (Vec3{0, -9.80665, 0}));

    // Bodies: three inertia forms.
    ASSERT_EQ(m.bodies.size(), 4u);
    const Body& torso = m.bodies[0];
    EXPECT_EQ(torso.name, "torso");
    EXPECT_DOUBLE_EQ(torso.mass, 20.0);
    EXPECT_EQ(torso.centerOfMass, (Vec3{0, -0.2, 0}));
    EXPECT_DOUBLE_EQ(torso.inertia[1][1], 0.15);
    EXPECT_DOUBLE_EQ(torso.inertia[0][1], 0.0);
    ASSERT_NE(torso.findPoint("shoulder"), nullptr);
    EXPECT_EQ(torso.findPoint("shoulder")->location, (Vec3{-0.017545, -0.007, 0.17}));
    const Body& arm = m.bodies[1];
    EXPECT_DOUBLE_EQ(arm.mass, 1.864572);
    EXPECT_DOUBLE_EQ(arm.inertia[2][2], 0.013193);
    const Body& forearm = m.bodies[2];
    EXPECT_DOUBLE_EQ(forearm.inertia[1][2], 0.0001);
    EXPECT_DOUBLE_EQ(forearm.inertia[2][1], 0.0001);
    EXPECT_DOUBLE_EQ(forearm.inertia[2][2], 0.0072);
    EXPECT_EQ(forearm.points.size(), 2u);
    EXPECT_GT(forearm.line, 0);

    // Joints.
    ASSERT_EQ(m.joints.size(), 4u);
    EXPECT_EQ(m.joints[0].type, JointType::Weld);  // `type: fixed` is a weld to ground
    EXPECT_EQ(m.joints[0].parent, "ground");
    EXPECT_EQ(m.joints[0].parentIndex, kGround);
    const Joint& sh = m.joints[1];
    EXPECT_EQ(sh.type, JointType::Revolute);
    EXPECT_EQ(sh.parentIndex, 0);
    EXPECT_EQ(sh.childIndex, 1);
    EXPECT_EQ(sh.inParent.location, (Vec3{-0.017545, -0.007, 0.17}));  // named point resolved
    const double n = std::sqrt(0.05889802 * 0.05889802 + 0.0023 * 0.0023 + 0.99826136 * 0.99826136);
    EXPECT_NEAR(sh.inParent.axis[0], -0.05889802 / n, 1e-15);  // normalised
    EXPECT_NEAR(sh.inParent.axis[2], 0.99826136 / n, 1e-15);
    const double refDotAxis = sh.inParent.reference[0] * sh.inParent.axis[0] +
                              sh.inParent.reference[1] * sh.inParent.axis[1] +
                              sh.inParent.reference[2] * sh.inParent.axis[2];
    EXPECT_NEAR(refDotAxis, 0.0, 1e-15);
    ASSERT_EQ(sh.initialAngles.size(), 1u);
    EXPECT_NEAR(sh.initialAngles[0], 10 * kDeg, 1e-15);  // degrees -> radians
    EXPECT_EQ(sh.initialRates[0], 0.0);
    const Joint& el = m.joints[2];
    EXPECT_NEAR(el.initialAngles[0], kPi / 2, 1e-15);
    {  // Default reference: body x made orthogonal to the axis.
        const Vec3& a = el.inChild.axis;
        Vec3 r{1 - a[0] * a[0], -a[0] * a[1], -a[0] * a[2]};
        const double len = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(el.inChild.reference[k], r[k] / len, 1e-15);
    }
    EXPECT_EQ(m.joints[3].type, JointType::Weld);
    EXPECT_TRUE(m.joints[3].initialAngles.empty());
    EXPECT_EQ(m.joints[3].inParent.location, (Vec3{0, -0.25, 0}));
    EXPECT_EQ(m.coordinateCount(), 2);

    // Drivers.
    ASSERT_EQ(m.drivers.size(), 2u);
    const Driver& d0 = m.drivers[0];
    EXPECT_EQ(d0.name, "shoulder_hold");
    EXPECT_EQ(d0.jointIndex, 1);
    EXPECT_EQ(d0.coordinate, 0);
    EXPECT_EQ(d0.angle.getType(), TimeFunction::Type::Spline);
    EXPECT_EQ(d0.angle.getTimes(), (std::vector<double>{0, 20, 40, 60}));
    ASSERT_EQ(d0.angle.getValues().size(), 4u);
    EXPECT_NEAR(d0.angle.getValues()[1], 15 * kDeg, 1e-15);
    EXPECT_NEAR(d0.angle.evaluate(20.0), 15 * kDeg, 1e-14);
    EXPECT_FALSE(d0.boundedEffort);
    EXPECT_FALSE(d0.spannedByMuscle);
    const Driver& d1 = m.drivers[1];
    EXPECT_EQ(d1.name, "elbow");
    EXPECT_EQ(d1.angle.getType(), TimeFunction::Type::Sinusoid);
    EXPECT_NEAR(d1.angle.getMean(), kPi / 2, 1e-15);
    EXPECT_NEAR(d1.angle.getAmplitude(), kPi / 6, 1e-15);
    EXPECT_DOUBLE_EQ(d1.angle.getFrequency(), 0.25);  // Hz, not converted
    EXPECT_EQ(d1.angle.getPhase(), 0.0);
    EXPECT_TRUE(d1.boundedEffort);
    EXPECT_TRUE(d1.spannedByMuscle);
    EXPECT_DOUBLE_EQ(d1.eps, 0.001);

    // Loads.
    ASSERT_EQ(m.loads.size(), 2u);
    EXPECT_EQ(m.loads[0].name, "hand_load");
    EXPECT_EQ(m.loads[0].bodyIndex, 3);
    EXPECT_EQ(m.loads[0].point, (Vec3{0, -0.05, 0}));
    EXPECT_EQ(m.loads[0].force, (Vec3{0, -50, 0}));
    EXPECT_EQ(m.loads[0].frame, LoadFrame::Ground);
    EXPECT_EQ(m.loads[0].scale.getType(), TimeFunction::Type::Constant);
    EXPECT_EQ(m.loads[0].scale.getConstantValue(), 1.0);
    EXPECT_EQ(m.loads[1].frame, LoadFrame::Body);
    EXPECT_EQ(m.loads[1].scale.getType(), TimeFunction::Type::Sinusoid);
    EXPECT_DOUBLE_EQ(m.loads[1].scale.getAmplitude(), 0.5);  // dimensionless: not converted
    EXPECT_NEAR(m.loads[1].scale.evaluate(0.25), 1.5, 1e-15);

    // Muscles.
    ASSERT_EQ(m.muscles.size(), 2u);
    const Muscle& a = m.muscles[0];
    EXPECT_EQ(a.parameters.name, "flexor_group");
    EXPECT_DOUBLE_EQ(a.parameters.maxIsometricForce, 1500);
    EXPECT_DOUBLE_EQ(a.parameters.optimalFiberLength, 0.0858);
    EXPECT_DOUBLE_EQ(a.parameters.tendonSlackLength, 0.0535);
    EXPECT_DOUBLE_EQ(a.parameters.maxContractionVelocity, 10);
    EXPECT_DOUBLE_EQ(a.parameters.specificTension, 600000);
    EXPECT_EQ(a.parameters.curves.name, "opensim-thelen2003");
    ASSERT_EQ(a.path.size(), 2u);
    EXPECT_EQ(a.path[0].pointName, "flexor_origin");
    EXPECT_EQ(a.path[0].location, (Vec3{0.0068, -0.1739, -0.0036}));
    EXPECT_EQ(a.path[1].bodyIndex, 2);
    EXPECT_EQ(a.fatiguePreset, "paper");
    EXPECT_DOUBLE_EQ(a.fatigue.F, 0.016);  // from the preset
    EXPECT_DOUBLE_EQ(a.fatigue.LR, 8.0);   // overridden
    EXPECT_DOUBLE_EQ(a.activation.getConstantValue(), 0.1);
    const Muscle& b = m.muscles[1];
    EXPECT_EQ(b.parameters.curves.name, "thelen2003");
    EXPECT_DOUBLE_EQ(b.parameters.curves.flen, 1.8);
    EXPECT_EQ(b.path.size(), 3u);
    EXPECT_EQ(b.path[1].pointName, "");
    EXPECT_EQ(b.fatiguePreset, "");
    EXPECT_DOUBLE_EQ(b.fatigue.F, 0.00912);
    EXPECT_DOUBLE_EQ(b.fatigue.R, 0.00094);
    EXPECT_DOUBLE_EQ(b.initialState.MR, 0.9);
    EXPECT_DOUBLE_EQ(b.initialState.MF, 0.1);
    EXPECT_EQ(b.activation.getType(), TimeFunction::Type::Sinusoid);
    EXPECT_NEAR(b.activation.evaluate(0.5), 0.15 + 0.05 * std::sin(kPi / 2), 1e-15);
    // Defaults where the file says nothing.
    EXPECT_DOUBLE_EQ(b.parameters.maxContractionVelocity, 10.0);
    EXPECT_DOUBLE_EQ(b.parameters.specificTension, 0.6e6);

    // Analysis.
    const Analysis& an = m.analysis;
    EXPECT_EQ(an.startTime, 0.0);
    EXPECT_EQ(an.endTime, 60.0);
    EXPECT_EQ(an.frameRate, 50.0);
    EXPECT_EQ(an.formulation, Formulation::Natural);
    EXPECT_EQ(an.cost, Cost::ForceP);
    EXPECT_EQ(an.costPower, 2.0);
    EXPECT_EQ(an.solver.tolerance, 1e-8);
    EXPECT_EQ(an.solver.maxIterations, 3000);
    EXPECT_EQ(an.solver.printLevel, 0);
    EXPECT_EQ(an.solver.linearSolver, "mumps");
    ASSERT_EQ(an.solver.extra.size(), 2u);
    EXPECT_EQ(an.solver.extra[0], (std::pair<std::string, std::string>{"mu_strategy", "adaptive"}));
}

TEST(Loader, DefaultsOfAMinimalModel) {
    const ModelDescription m = parseModel(kMinimal, "dir/minimal.yaml");
    EXPECT_EQ(m.name, "minimal");
    EXPECT_EQ(m.gravity, (Vec3{0, -9.80665, 0}));
    EXPECT_EQ(m.bodies[0].centerOfMass, (Vec3{0, 0, 0}));
    EXPECT_EQ(m.joints[0].inParent.axis, (Vec3{0, 0, 1}));
    EXPECT_EQ(m.joints[0].initialAngles, std::vector<double>{0.0});
    ASSERT_EQ(m.joints[0].ranges.size(), 1u);  // one entry per coordinate, no range by default
    EXPECT_FALSE(m.joints[0].ranges[0].has_value());
    EXPECT_EQ(m.analysis.formulation, Formulation::Natural);
    EXPECT_EQ(m.analysis.cost, Cost::Sigma3);
    EXPECT_TRUE(m.drivers.empty());
    EXPECT_TRUE(m.muscles.empty());
}

TEST(Loader, DefaultFatigueIsThePaperPresetAtRest) {
    const ModelDescription m = parseModel(kWithMuscle, "ok.yaml");
    const Muscle& mu = m.muscles[0];
    EXPECT_EQ(mu.path[1].pointName, "insertion");
    EXPECT_DOUBLE_EQ(mu.fatigue.F, 0.016);
    EXPECT_EQ(mu.initialState.MA, 0.0);
    EXPECT_EQ(mu.initialState.MR, 1.0);
    EXPECT_TRUE(m.drivers[0].boundedEffort);  // default: spanned by the muscle
    EXPECT_DOUBLE_EQ(m.drivers[0].eps, 1e-3);
    EXPECT_NEAR(m.drivers[0].angle.getConstantValue(), kPi / 2, 1e-15);
}

TEST(Loader, PennationAndExplicitCurveConstants) {
    const std::string text = replaced(kWithMuscle, "    fatigue: {preset: paper}\n",
                                      "    fatigue: {preset: paper}\n"
                                      "    pennation_angle_deg: 12\n"
                                      "    curves: {set: thelen2003, KshapeActive: 0.5, Af: 0.3}\n");
    const ModelDescription m = parseModel(text, "ok.yaml");
    const fsim::MuscleParameters& p = m.muscles[0].parameters;
    EXPECT_NEAR(p.pennationAngleAtOptimal, 12 * kDeg, 1e-15);
    EXPECT_EQ(p.curves.name, "custom");
    EXPECT_EQ(p.curves.activeShape, 0.5);
    EXPECT_EQ(p.curves.af, 0.3);
    EXPECT_EQ(p.curves.flen, 1.8);  // from the thelen2003 set
    EXPECT_EQ(p.curves.passiveShape, 5.0);
    // A map that changes nothing keeps the set's name; no pennation by default.
    const ModelDescription d = parseModel(replaced(kWithMuscle, "    fatigue: {preset: paper}\n",
                                                   "    fatigue: {preset: paper}\n    curves: {Flen: 1.4}\n"),
                                          "ok.yaml");
    EXPECT_EQ(d.muscles[0].parameters.curves.name, "opensim-thelen2003");
    EXPECT_EQ(d.muscles[0].parameters.pennationAngleAtOptimal, 0.0);
}

TEST(Loader, DeGrooteCurveSetByNameAndWithItsOwnConstants) {
    const auto with = [](const std::string& curves) {
        return replaced(kWithMuscle, "    fatigue: {preset: paper}\n",
                        "    fatigue: {preset: paper}\n    curves: " + curves + "\n");
    };
    const fsim::HillCurveConstants named = parseModel(with("degroote2016"), "ok.yaml").muscles[0].parameters.curves;
    EXPECT_EQ(named.family, fsim::HillCurveFamily::DeGroote2016);
    EXPECT_EQ(named.name, "degroote2016");
    EXPECT_EQ(named.passiveStrainAtF0, 0.6);
    const fsim::HillCurveConstants own =
        parseModel(
            with("{set: degroote2016, passive_fiber_strain_at_one_norm_force: 0.5, active_force_width_scale: 1.5}"),
            "ok.yaml")
            .muscles[0]
            .parameters.curves;
    EXPECT_EQ(own.family, fsim::HillCurveFamily::DeGroote2016);
    EXPECT_EQ(own.name, "custom");
    EXPECT_EQ(own.passiveStrainAtF0, 0.5);
    EXPECT_EQ(own.activeWidthScale, 1.5);
    // A Thelen constant does not belong to the De Groote set, nor the other way round; a width
    // scale below 1 is refused at its own line.
    expectError(with("{set: degroote2016, Af: 0.3}"), 24, "muscles[0].curves.Af", "unknown key 'Af'");
    expectError(with("{active_force_width_scale: 2}"), 24, "muscles[0].curves.active_force_width_scale", "unknown key");
    expectError(with("{set: degroote2016, active_force_width_scale: 0.5}"), 24,
                "muscles[0].curves.active_force_width_scale", "at least 1");
}

// ---------------------------------------------------------------------------------------------
// Bad inputs: file, line and field in every message

TEST(Loader, JointWrittenChildToParentIsReportedReversed) {
    // The arm hangs from ground; the elbow joint is written with the forearm as parent.
    const std::string text =
        "bodies:\n"
        "  - {name: arm, mass: 1, inertia: [1, 1, 1]}\n"
        "  - {name: forearm, mass: 1, inertia: [1, 1, 1]}\n"
        "joints:\n"
        "  - {name: elbow, type: revolute, parent: forearm, child: arm}\n"
        "  - {name: shoulder, type: revolute, parent: ground, child: arm}\n";
    const ModelDescription m = parseModel(text, "rev.yaml");
    EXPECT_TRUE(m.graph.isTree());
    ASSERT_EQ(m.graph.treeJoints, (std::vector<int>{1, 0}));  // shoulder first, then elbow
    EXPECT_FALSE(m.graph.reversedInTree(1, m.joints));
    EXPECT_TRUE(m.graph.reversedInTree(0, m.joints));
    EXPECT_EQ(m.graph.inboardBody[1], 0);  // forearm hangs from the arm
    const ModelDescription fb = loadModelFile(modelPath("four_bar.yaml"));
    for (int k = 0; k < 4; ++k) EXPECT_FALSE(fb.graph.reversedInTree(k, fb.joints)) << k;
}

TEST(LoaderErrors, UnknownKey) {
    expectError(replaced(kMinimal, "    mass: 1.5\n", "    mass: 1.5\n    colour: red\n"), 4, "bodies[0].colour",
                "unknown key 'colour'");
    // A misspelt required key is reported as the typo, with a suggestion.
    expectError(replaced(kMinimal, "    mass: 1.5\n", "    mas: 1.5\n"), 3, "bodies[0].mas", "did you mean 'mass'?");
    expectError(std::string(kMinimal) + "gravty: [0, -9.81, 0]\n", 10, "gravty", "did you mean 'gravity'?");
    // A misspelt section is reported before anything that depends on it.
    expectError(replaced(kWithMuscle, "muscles:\n", "muscels:\n"), 16, "muscels", "did you mean 'muscles'?");
}

TEST(LoaderErrors, DuplicateKey) {
    expectError(replaced(kMinimal, "    mass: 1.5\n", "    mass: 1.5\n    mass: 2\n"), 4, "bodies[0].mass",
                "duplicate key");
}

TEST(LoaderErrors, WrongType) {
    expectError(replaced(kMinimal, "mass: 1.5", "mass: heavy"), 3, "bodies[0].mass", "expected a number, got 'heavy'");
    expectError(replaced(kMinimal, "mass: 1.5", "mass: \"1.5\""), 3, "bodies[0].mass", "expected a number");
    expectError(replaced(kMinimal, "mass: 1.5", "mass: [1.5]"), 3, "bodies[0].mass", "expected a number, got a list");
    expectError(replaced(kMinimal, "inertia: [0.01, 0.01, 0.002]", "inertia: [0.01, x, 0.002]"), 4,
                "bodies[0].inertia[1]", "expected a number");
    expectError(std::string(kMinimal) + "gravity: [0, -9.81]\n", 10, "gravity", "expected a list of 3 numbers");
    expectError("bodies: {name: arm}\njoints: []\n", 1, "bodies", "expected a list");
}

TEST(LoaderErrors, MissingRequiredField) {
    expectError(replaced(kMinimal, "    child: arm\n", ""), 6, "joints[0].child", "required field is missing");
    expectError(replaced(kMinimal, "    mass: 1.5\n", ""), 2, "bodies[0].mass", "required field is missing");
    expectError("bodies:\n  - {name: a, mass: 1, inertia: [1, 1, 1]}\n", 1, "joints", "required field is missing");
}

TEST(LoaderErrors, NaNAndInfinity) {
    expectError(replaced(kMinimal, "mass: 1.5", "mass: .nan"), 3, "bodies[0].mass", "must be a finite number");
    expectError(replaced(kMinimal, "inertia: [0.01, 0.01, 0.002]", "inertia: [0.01, .inf, 0.002]"), 4,
                "bodies[0].inertia[1]", "must be a finite number");
    expectError(replaced(kMinimal, "mass: 1.5", "mass: nan"), 3, "bodies[0].mass", "finite");
}

TEST(LoaderErrors, MassNotPositive) {
    expectError(replaced(kMinimal, "mass: 1.5", "mass: 0"), 3, "bodies[0].mass", "must be positive, got 0 kg");
    expectError(replaced(kMinimal, "mass: 1.5", "mass: -2"), 3, "bodies[0].mass", "must be positive");
}

TEST(LoaderErrors, InertiaNotPositiveDefinite) {
    // Products larger than the moments: eigenvalues 0.01 +- 0.02 (one negative).
    expectError(replaced(kMinimal, "inertia: [0.01, 0.01, 0.002]", "inertia: [0.01, 0.01, 0.01, 0.02, 0, 0]"), 4,
                "bodies[0].inertia", "not positive-definite");
    expectError(replaced(kMinimal, "inertia: [0.01, 0.01, 0.002]", "inertia: [0.01, 0.01, 0]"), 4, "bodies[0].inertia",
                "not positive-definite");
    expectError(
        replaced(kMinimal, "inertia: [0.01, 0.01, 0.002]", "inertia: [[0.01, 0.001, 0], [0, 0.01, 0], [0, 0, 0.002]]"),
        4, "bodies[0].inertia", "not symmetric");
}

TEST(LoaderErrors, InertiaViolatesTriangleInequality) {
    expectError(replaced(kMinimal, "inertia: [0.01, 0.01, 0.002]", "inertia: [0.01, 0.01, 0.05]"), 4,
                "bodies[0].inertia", "triangle inequality");
    // Equality is an infinitely thin plate: refused too (its second moments are singular).
    expectError(replaced(kMinimal, "inertia: [0.01, 0.01, 0.002]", "inertia: [0.01, 0.01, 0.02]"), 4,
                "bodies[0].inertia", "triangle inequality");
    EXPECT_NO_THROW(
        parseModel(replaced(kMinimal, "inertia: [0.01, 0.01, 0.002]", "inertia: [0.01, 0.01, 0.0199]"), "ok.yaml"));
    // The check is on principal moments: a rotated version of the same bad tensor also fails.
    // Principal (0.01, 0.01, 0.05) rotated 45 degrees about z: Ixx = Iyy = 0.01, Ixy = 0 ->
    // rotate about x instead: Iyy = Izz = 0.03, Iyz = 0.02.
    expectError(replaced(kMinimal, "inertia: [0.01, 0.01, 0.002]", "inertia: [0.01, 0.03, 0.03, 0, 0, 0.02]"), 4,
                "bodies[0].inertia", "triangle inequality");
}

TEST(LoaderErrors, UnknownBodyInPath) {
    expectError(replaced(kWithMuscle, "{body: forearm, location: insertion}", "{body: forearn, location: insertion}"),
                22, "muscles[0].path[1].body", "unknown body 'forearn'; did you mean 'forearm'?");
    expectError(replaced(kWithMuscle, "location: insertion}", "location: insertio}"), 22, "muscles[0].path[1].location",
                "has no point 'insertio'");
    expectError(replaced(kWithMuscle, "    child: forearm\n", "    child: hand\n"), 14, "joints[1].child",
                "unknown body 'hand'");
}

TEST(LoaderErrors, UnknownPreset) {
    expectError(replaced(kWithMuscle, "fatigue: {preset: paper}", "fatigue: {preset: sholder}"), 23,
                "muscles[0].fatigue.preset", "unknown fatigue preset 'sholder'");
}

TEST(LoaderErrors, ZeroAxis) {
    expectError(replaced(kWithMuscle, "axis: [0, 0, 1]}", "axis: [0, 0, 0]}"), 15, "joints[1].parent_frame.axis",
                "non-zero");
}

TEST(LoaderErrors, JointGraphDisconnected) {
    // forearm has no joint: the graph does not reach it.
    const std::string text =
        "bodies:\n"
        "  - {name: arm, mass: 1, inertia: [1, 1, 1]}\n"
        "  - name: forearm\n"
        "    mass: 1\n"
        "    inertia: [1, 1, 1]\n"
        "joints:\n"
        "  - {name: shoulder, type: revolute, parent: ground, child: arm}\n";
    expectError(text, 3, "bodies[1]", "not connected to ground");
    // Two bodies joined to each other but not to ground.
    const std::string island =
        "bodies:\n"
        "  - {name: a, mass: 1, inertia: [1, 1, 1]}\n"
        "  - {name: b, mass: 1, inertia: [1, 1, 1]}\n"
        "joints:\n"
        "  - {name: ab, type: revolute, parent: a, child: b}\n";
    expectError(island, 2, "bodies[0]", "not connected to ground");
}

TEST(LoaderErrors, MuscleParametersCheckedByTheMuscleLibrary) {
    expectError(replaced(kWithMuscle, "max_isometric_force: 1000", "max_isometric_force: -5"), 18,
                "muscles[0].max_isometric_force", "maxIsometricForce (F0) must be positive");
    expectError(
        replaced(kWithMuscle, "    fatigue: {preset: paper}\n", "    fatigue: {preset: paper}\n    curves: hill1938\n"),
        24, "muscles[0].curves", "unknown Hill curve set 'hill1938'");
    expectError(replaced(kWithMuscle, "    fatigue: {preset: paper}\n",
                         "    fatigue: {preset: paper}\n    pennation_angle_deg: 90\n"),
                24, "muscles[0].pennation_angle_deg", "muscle 'flexor'");
    expectError(replaced(kWithMuscle, "    fatigue: {preset: paper}\n",
                         "    fatigue: {preset: paper}\n    pennation_angle_deg: -3\n"),
                24, "muscles[0].pennation_angle_deg", "[0, 90) deg");
    expectError(replaced(kWithMuscle, "    fatigue: {preset: paper}\n",
                         "    fatigue: {preset: paper}\n    curves:\n      Af: 0.25\n      Flen: 0.9\n"),
                26, "muscles[0].curves.Flen", "greater than 1");
    expectError(replaced(kWithMuscle, "    fatigue: {preset: paper}\n",
                         "    fatigue: {preset: paper}\n    curves: {KshapeActiv: 0.4}\n"),
                24, "muscles[0].curves.KshapeActiv", "KshapeActive");
    expectError(replaced(kWithMuscle, "    fatigue: {preset: paper}\n",
                         "    fatigue: {preset: paper}\n    curves: {set: hill1938}\n"),
                24, "muscles[0].curves.set", "unknown Hill curve set 'hill1938'");
    expectError(replaced(kWithMuscle, "fatigue: {preset: paper}", "fatigue: {F: 0.01, R: -1}"), 23,
                "muscles[0].fatigue.R", "muscle 'flexor'");
    expectError(replaced(kWithMuscle, "fatigue: {preset: paper}", "fatigue: {F: 0.01}"), 23, "muscles[0].fatigue.R",
                "required field is missing");
    expectError(
        replaced(kWithMuscle, "    fatigue: {preset: paper}\n", "    initial_state: {MA: 0.2, MR: 0.9, MF: 0}\n"), 23,
        "muscles[0].initial_state", "must be 1");
}

TEST(LoaderErrors, PathProblems) {
    expectError(replaced(kWithMuscle, "      - {body: forearm, location: insertion}\n", ""), 21, "muscles[0].path",
                "at least 2 points");
    expectError(replaced(kWithMuscle, "{body: forearm, location: insertion}", "{body: arm, location: [0, -0.15, 0]}"),
                22, "muscles[0].path[1]", "coincides with the previous path point");
}

TEST(LoaderErrors, JointProblems) {
    expectError(replaced(kWithMuscle, "type: revolute\n    parent: arm", "type: fixed\n    parent: arm"), 13,
                "joints[1].parent", "use type 'weld'");
    expectError(replaced(kWithMuscle, "    child: forearm\n", "    child: arm\n"), 14, "joints[1].child", "same body");
    expectError(replaced(kWithMuscle, "type: revolute\n    parent: arm", "type: hinge\n    parent: arm"), 12,
                "joints[1].type", "unknown joint type 'hinge'");
    expectError(replaced(kWithMuscle, "    child: forearm\n", "    child: forearm\n    initial_angle_deg: [1, 2]\n"),
                15, "joints[1].initial_angle_deg", "needs 1 angles");
    expectError(replaced(kWithMuscle, "axis: [0, 0, 1]}", "axis: [0, 0, 1], reference: [0, 1, 1]}"), 15,
                "joints[1].parent_frame.reference", "perpendicular");
    expectError(replaced(kMinimal, "  - name: arm\n", "  - name: ground\n"), 2, "bodies[0].name", "reserved");
}

TEST(LoaderErrors, DriverProblems) {
    expectError(replaced(kWithMuscle, "  - joint: elbow\n", "  - joint: elbo\n"), 25, "drivers[0].joint",
                "unknown joint 'elbo'");
    expectError(std::string(kWithMuscle) + "    coordinate: 1\n", 27, "drivers[0].coordinate", "coordinates 0..0");
    expectError(std::string(kWithMuscle) +
                    "  - joint: shoulder\n"
                    "    angle: {type: constant, value_deg: 0}\n    bounded_effort: true\n",
                29, "drivers[1].bounded_effort", "no muscle spans joint 'shoulder'");
    expectError(std::string(kWithMuscle) +
                    "  - joint: shoulder\n"
                    "    angle: {type: constant, value_deg: 0}\n    eps: 0.1\n",
                29, "drivers[1].eps", "only to a driver with bounded_effort: true");
    expectError(std::string(kWithMuscle) + "  - joint: elbow\n    angle: {type: constant, value_deg: 0}\n", 27,
                "drivers[1]", "already driven");
    expectError(replaced(kWithMuscle, "{type: constant, value_deg: 90}", "{type: constant, value: 90}"), 26,
                "drivers[0].angle.value", "did you mean 'value_deg'?");
    expectError(
        replaced(kWithMuscle, "{type: constant, value_deg: 90}", "{type: spline, times: [0, 0.5], values_deg: [0, 1]}"),
        26, "drivers[0].angle.times", "must cover the analysis time span");
    expectError(replaced(kWithMuscle, "{type: constant, value_deg: 90}",
                         "{type: spline, times: [0, 2, 1], values_deg: [0, 1, 2]}"),
                26, "drivers[0].angle.times", "strictly increasing");
    expectError(replaced(kWithMuscle, "{type: constant, value_deg: 90}", "{type: ramp, value_deg: 90}"), 26,
                "drivers[0].angle.type", "unknown time function type 'ramp'");
}

TEST(LoaderErrors, LoadProblems) {
    const std::string base = std::string(kMinimal) + "loads:\n  - name: push\n";  // lines 10, 11
    expectError(base + "    body: ground\n    point: [0, 0, 0]\n    force: [1, 0, 0]\n", 12, "loads[0].body",
                "must be a body, not ground");
    expectError(base + "    body: arm\n    point: tip\n    force: [1, 0, 0]\n", 13, "loads[0].point",
                "body 'arm' has no point 'tip'");
    expectError(base +
                    "    body: arm\n    point: [0, 0, 0]\n    force: [1, 0, 0]\n"
                    "    expressed_in: world\n",
                15, "loads[0].expressed_in", "unknown frame 'world'");
    expectError(base + "    body: arm\n    point: [0, 0, 0]\n", 11, "loads[0].force", "required field is missing");
    expectError(base +
                    "    body: arm\n    point: [0, 0, 0]\n    force: [1, 0, 0]\n"
                    "    scale: {type: spline, times: [0, 0.5], values: [1, 2]}\n",
                15, "loads[0].scale.times", "must cover the analysis time span [0, 1] s");
}

TEST(LoaderErrors, ActivationOutOfRange) {
    expectError(replaced(kWithMuscle, "    fatigue: {preset: paper}\n",
                         "    activation: {type: sinusoid, mean: 0.5, amplitude: 0.7, frequency: 1}\n"),
                23, "muscles[0].activation", "within [0, 1]");
}

TEST(LoaderErrors, AnalysisProblems) {
    expectError(std::string(kMinimal) + "analysis:\n  start_time: 5\n  end_time: 2\n", 12, "analysis.end_time",
                "later than start_time");
    expectError(std::string(kMinimal) + "analysis:\n  formulation: opensim\n", 11, "analysis.formulation",
                "unknown formulation 'opensim'");
    expectError(std::string(kMinimal) + "analysis:\n  cost_power: 3\n", 11, "analysis.cost_power",
                "only to cost: force_p");
    expectError(std::string(kMinimal) + "analysis:\n  solver: {max_iterations: 2.5}\n", 11,
                "analysis.solver.max_iterations", "expected an integer");
    expectError(std::string(kMinimal) + "analysis:\n  frame_rate: 0\n", 11, "analysis.frame_rate", "must be positive");
}

TEST(LoaderErrors, SyntaxErrorAndEmptyFile) {
    expectError("bodies: [\n  - name: x\n", 2, "", "YAML syntax error");
    expectError("", 1, "", "empty");
    expectError("- a\n- b\n", 1, "", "expected a mapping");
}

TEST(LoaderErrors, FilesAreNamedAsGiven) {
    const std::string dir = ::testing::TempDir();
    const std::string path = dir + "/fsim_typo_model.yaml";
    {
        std::ofstream out(path);
        out << replaced(kMinimal, "    mass: 1.5\n", "    mass: 0\n");
    }
    try {
        loadModelFile(path);
        ADD_FAILURE() << "no error";
    } catch (const ModelError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ":3: bodies[0].mass: ", 0), 0u) << e.what();
    }
    std::remove(path.c_str());
    try {
        loadModelFile(dir + "/does_not_exist.yaml");
        ADD_FAILURE() << "no error";
    } catch (const ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("does_not_exist.yaml: cannot open"), std::string::npos) << e.what();
    }
}
