// arm26.osim carried into the model description: the same bodies, elbow and BRA as the hand-written
// elbow.yaml (which copies arm26's numbers), every approximation listed; what the description cannot
// express (arm26's wraps unless dropped, the gait models' conditional path points) refused with file,
// line, element and reason; gait2354's six-axis pelvis and moving knees carried as custom joints.
#include "model/ModelLoader.h"
#include "opensim/OsimReader.h"
#include "opensim/OsimToDescription.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace fsim::opensim;
namespace fm = fsim::model;

namespace {
const std::string kModels = FSIM_OSIM_MODELS_DIR;

std::string mappingError(const OsimModel& m, bool dropWraps) {
    try {
        toModelDescription(m, dropWraps);
    } catch (const OsimMappingError& e) {
        return e.what();
    }
    return "(mapped without error)";
}

void expectNear(const fm::Vec3& a, const fm::Vec3& b, double tol, const std::string& what) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol) << what << "[" << k << "]";
}
}  // namespace

TEST(OsimToDescription, Arm26WithWrapsDroppedMatchesTheHandWrittenElbowModel) {
    const OsimModel m = readOsimFile(kModels + "/arm26/arm26.osim");
    const DescriptionMapping d = toModelDescription(m, true);
    const fm::ModelDescription& a = d.description;
    ASSERT_EQ(a.bodies.size(), 2u);
    ASSERT_EQ(a.joints.size(), 2u);
    ASSERT_EQ(a.muscles.size(), 6u);
    EXPECT_EQ(a.coordinateCount(), 2);
    EXPECT_EQ(a.joints[0].type, fm::JointType::Revolute);
    EXPECT_EQ(a.joints[1].type, fm::JointType::Revolute);

    const fm::ModelDescription e = fm::loadModelFile(std::string(FSIM_MODEL_FILES_DIR) + "/elbow.yaml");
    const fm::Joint& je = e.joints[e.findJoint("elbow")];
    const fm::Joint& ja = a.joints[a.findJoint("r_elbow")];
    expectNear(ja.inParent.location, e.bodies[e.findBody("arm")].findPoint("elbow_center")->location, 1e-15,
               "elbow centre");
    expectNear(ja.inParent.axis, je.inParent.axis, 1e-8, "elbow axis");
    expectNear(ja.inChild.axis, je.inChild.axis, 1e-8, "elbow axis in the forearm");
    EXPECT_NEAR(ja.ranges[0]->hi, je.ranges[0]->hi, 1e-8);
    const fm::Body& arm = a.bodies[a.findBody("r_humerus")];
    EXPECT_EQ(arm.mass, e.bodies[e.findBody("arm")].mass);
    EXPECT_EQ(arm.inertia[1][1], e.bodies[e.findBody("arm")].inertia[1][1]);
    const fm::Muscle& bra = a.muscles[a.findMuscle("BRA")];
    const fm::Muscle& flexor = e.muscles[0];
    ASSERT_EQ(bra.path.size(), 2u);
    for (int i = 0; i < 2; ++i) expectNear(bra.path[i].location, flexor.path[i].location, 1e-15, "BRA point");
    EXPECT_EQ(bra.parameters.optimalFiberLength, flexor.parameters.optimalFiberLength);
    EXPECT_EQ(bra.parameters.tendonSlackLength, flexor.parameters.tendonSlackLength);
    EXPECT_EQ(bra.parameters.maxIsometricForce, 987.26);

    // Seven PathWraps dropped; pennation and arm26's own Thelen constants carried exactly.
    const auto count = [&](const std::string& what) {
        return std::count_if(d.leftOut.begin(), d.leftOut.end(),
                             [&](const std::string& s) { return s.find(what) != std::string::npos; });
    };
    EXPECT_EQ(count("wrap over"), 7);
    EXPECT_EQ(count("pennation"), 0);
    EXPECT_EQ(count("Thelen constants"), 0);
    EXPECT_EQ(d.leftOut.size(), 7u) << ::testing::PrintToString(d.leftOut);
    for (const fsim::opensim::Muscle& om : m.muscles) {
        const fm::Muscle& mu = a.muscles[a.findMuscle(om.name)];
        EXPECT_NEAR(mu.parameters.pennationAngleAtOptimal, om.pennationAngleAtOptimal, 1e-15) << om.name;
        // arm26.osim writes KshapeActive 0.5, KshapePassive 4, FmaxMuscleStrain 0.6, Af 0.3, Flen 1.8.
        const fsim::HillCurveConstants& c = mu.parameters.curves;
        EXPECT_EQ(c.name, "custom") << om.name;
        EXPECT_EQ(c.activeShape, 0.5);
        EXPECT_EQ(c.passiveShape, 4.0);
        EXPECT_EQ(c.passiveStrainAtF0, 0.6);
        EXPECT_EQ(c.af, 0.3);
        EXPECT_EQ(c.flen, 1.8);
    }
    EXPECT_NEAR(a.muscles[a.findMuscle("TRIlong")].parameters.pennationAngleAtOptimal, 0.20943951, 1e-15);
    EXPECT_EQ(a.muscles[a.findMuscle("BRA")].parameters.pennationAngleAtOptimal, 0.0);
}

TEST(OsimToDescription, RefusesWhatTheDescriptionCannotExpress) {
    const OsimModel arm = readOsimFile(kModels + "/arm26/arm26.osim");
    EXPECT_EQ(mappingError(arm, false),
              arm.file + ":" + std::to_string(arm.muscles[0].line) +
                  ": <Thelen2003Muscle name=\"TRIlong\">: wraps over TRI; the model description has no wrap objects");
    // The gait models' muscles have conditional points (their skeletons map: MappingOptions::dropMuscles).
    for (const char* file : {"/gait2354/subject01.osim", "/gait2d/2D_gait.osim"}) {
        const OsimModel gait = readOsimFile(kModels + file);
        const std::string err = mappingError(gait, true);
        EXPECT_NE(err.find(": <ConditionalPathPoint name=\""), std::string::npos) << err;
        EXPECT_NE(err.find("\">: the model description's path points are fixed on their body"), std::string::npos)
            << err;
    }
}

TEST(OsimToDescription, TheMovingKneeIsACustomJointWithTheSplinesOfTheKneeAngle) {
    const OsimModel gait = readOsimFile(kModels + "/gait2354/subject01.osim");
    MappingOptions o;
    o.dropMuscles = true;
    const DescriptionMapping d = toModelDescription(gait, o);
    const fm::Joint& knee = d.description.joints[d.description.findJoint("knee_r")];
    ASSERT_EQ(knee.type, fm::JointType::Custom);
    ASSERT_EQ(knee.coordinateNames, std::vector<std::string>{"knee_angle_r"});
    EXPECT_EQ(knee.motion[0], fm::MotionType::Rotational);
    ASSERT_EQ(knee.transform.rotations.size(), 1u);
    ASSERT_EQ(knee.transform.translations.size(), 2u);  // the constant-zero z translation left out
    const Joint* ok = nullptr;
    for (const Joint& j : gait.joints)
        if (j.name == "knee_r") ok = &j;
    ASSERT_NE(ok, nullptr);
    for (int a = 0; a < 2; ++a) {
        const fm::TransformAxis& t = knee.transform.translations[a];
        EXPECT_EQ(t.coordinate, 0);
        EXPECT_EQ(fsim::core::CoordinateFunction::toString(t.function.kind()), std::string("simm_spline"));
        for (double x = -2.2; x < 0.3; x += 0.05)
            EXPECT_NEAR(t.function.evaluate(x), ok->spatialTransform[3 + a].function->calcValue(x), 1e-15);
    }
    EXPECT_NEAR(knee.ranges[0]->lo, gait.findCoordinate("knee_angle_r")->range[0], 1e-15);
    // The pelvis: three rotations in the file's order (z, x, y), three translations of its own.
    const fm::Joint& pelvis = d.description.joints[0];
    ASSERT_EQ(pelvis.type, fm::JointType::Custom);
    ASSERT_EQ(pelvis.transform.rotations.size(), 3u);
    EXPECT_EQ(pelvis.transform.rotations[0].axis, (fm::Vec3{0, 0, 1}));
    EXPECT_EQ(pelvis.transform.rotations[1].axis, (fm::Vec3{1, 0, 0}));
    EXPECT_EQ(pelvis.motion[3], fm::MotionType::Translational);
    EXPECT_EQ(pelvis.coordinateNames[4], "pelvis_ty");
    EXPECT_NEAR(pelvis.initialAngles[4], gait.findCoordinate("pelvis_ty")->defaultValue, 1e-15);
    EXPECT_EQ(std::count(d.leftOut.begin(), d.leftOut.end(), "54 muscles dropped (skeleton only)"), 1);
}
