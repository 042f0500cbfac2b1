// arm26.osim carried into the model description: the same bodies, elbow and BRA as the hand-written
// elbow.yaml (which copies arm26's numbers), every approximation listed; what the description cannot
// express refused with file, line, element and reason; arm26's wrap objects and PathWraps carried as
// written; gait2354's six-axis pelvis and moving knees carried as custom joints, its muscles with their
// conditional and moving points.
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

TEST(OsimToDescription, Arm26WrapObjectsAndPathWrapsAreCarriedAsWritten) {
    const OsimModel m = readOsimFile(kModels + "/arm26/arm26.osim");
    const DescriptionMapping d = toModelDescription(m);
    const fm::ModelDescription& a = d.description;
    // Every active wrap object some PathWrap names, with its body, frame, dimensions and quadrant.
    ASSERT_EQ(a.wrapObjects.size(), 4u);
    for (const fm::WrapObject& w : a.wrapObjects) {
        const WrapObject* o = m.findWrapObject(w.name);
        ASSERT_NE(o, nullptr) << w.name;
        EXPECT_EQ(w.body, o->body) << w.name;
        EXPECT_EQ(w.type, o->kind == WrapKind::Cylinder ? fm::WrapType::Cylinder
                          : o->kind == WrapKind::Sphere ? fm::WrapType::Sphere
                                                        : fm::WrapType::Ellipsoid);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(w.translation[k], o->offset.translation[k]) << w.name;
            EXPECT_NEAR(w.orientation[k], o->offset.orientation[k], 1e-15) << w.name;
            EXPECT_EQ(w.dimensions[k], o->dimensions[k]) << w.name;
        }
        EXPECT_EQ(w.radius, o->radius) << w.name;
        EXPECT_EQ(w.length, o->length) << w.name;
    }
    // arm26's quadrants: x, z, -y, all.
    const auto quadrant = [&](const char* name) {
        const fm::WrapObject& w = a.wrapObjects[a.findWrapObject(name)];
        return std::make_pair(w.quadrantAxis, w.quadrantSign);
    };
    EXPECT_EQ(quadrant("TRIlongglen"), std::make_pair(0, 1));
    EXPECT_EQ(quadrant("TRIlonghh"), std::make_pair(2, 1));
    EXPECT_EQ(quadrant("BIClonghh"), std::make_pair(1, -1));
    EXPECT_EQ(quadrant("TRI"), std::make_pair(-1, 0));
    // Seven PathWraps, in the file's order, with their ranges.
    int pathWraps = 0;
    for (size_t k = 0; k < m.muscles.size(); ++k) {
        const fm::Muscle& mu = a.muscles[k];
        ASSERT_EQ(mu.wraps.size(), m.muscles[k].path.wraps.size()) << mu.parameters.name;
        for (size_t w = 0; w < mu.wraps.size(); ++w) {
            const PathWrap& pw = m.muscles[k].path.wraps[w];
            EXPECT_EQ(mu.wraps[w].object, pw.wrapObject);
            EXPECT_EQ(mu.wraps[w].rangeBegin, pw.range[0] > 0 ? pw.range[0] : -1);
            EXPECT_EQ(mu.wraps[w].rangeEnd, pw.range[1] > 0 ? pw.range[1] : -1);
            ++pathWraps;
        }
    }
    EXPECT_EQ(pathWraps, 7);
    EXPECT_TRUE(std::none_of(d.leftOut.begin(), d.leftOut.end(),
                             [](const std::string& s) { return s.find("wrap") != std::string::npos; }));
}

TEST(OsimToDescription, TheGaitModelsMapWithAllTheirMusclesAndPathPoints) {
    // Every muscle of the gait models maps, their conditional and moving points following the
    // joints' coordinates (gait2354's custom knees among them).
    for (const auto& [file, muscles] : {std::pair<const char*, int>{"/gait2354/subject01.osim", 54},
                                        std::pair<const char*, int>{"/gait2d/2D_gait.osim", 18}}) {
        const OsimModel gait = readOsimFile(kModels + file);
        const DescriptionMapping d = toModelDescription(gait, MappingOptions{});
        EXPECT_EQ(static_cast<int>(d.description.muscles.size()), muscles) << file;
        int conditional = 0, moving = 0;
        for (const fm::Muscle& mu : d.description.muscles)
            for (const fm::PathPoint& p : mu.path) {
                conditional += p.conditionJoint >= 0;
                moving += p.movingJoint >= 0;
            }
        int osimConditional = 0, osimMoving = 0;
        for (const Muscle& mu : gait.muscles)
            for (const PathPoint& p : mu.path.points) {
                osimConditional += p.kind == PathPointKind::Conditional;
                osimMoving += p.kind == PathPointKind::Moving;
            }
        EXPECT_EQ(conditional, osimConditional) << file;
        EXPECT_EQ(moving, osimMoving) << file;
    }
}

TEST(OsimToDescription, DeGrooteMusclesCarryTheDeGrooteCurves) {
    // 2D_gait's 18 DeGrooteFregly2016Muscles write active_force_width_scale 1 and leave the passive
    // strain at OpenSim's 0.6: the degroote2016 set itself. Their fiber_damping 0.01 is the one
    // property the mapping notes as not modelled.
    const OsimModel gait = readOsimFile(kModels + "/gait2d/2D_gait.osim");
    const DescriptionMapping d = toModelDescription(gait, MappingOptions{});
    ASSERT_EQ(d.description.muscles.size(), 18u);
    for (const fm::Muscle& mu : d.description.muscles) {
        const fsim::HillCurveConstants& c = mu.parameters.curves;
        EXPECT_EQ(c.family, fsim::HillCurveFamily::DeGroote2016) << mu.parameters.name;
        EXPECT_EQ(c.name, "degroote2016") << mu.parameters.name;
        EXPECT_EQ(c.passiveStrainAtF0, 0.6);
        EXPECT_EQ(c.activeWidthScale, 1.0);
    }
    const auto count = [&](const std::string& what) {
        return std::count_if(d.leftOut.begin(), d.leftOut.end(),
                             [&](const std::string& s) { return s.find(what) != std::string::npos; });
    };
    EXPECT_EQ(count("curves"), 0) << ::testing::PrintToString(d.leftOut);
    EXPECT_EQ(count("fiber_damping 0.01 not modelled"), 18) << ::testing::PrintToString(d.leftOut);
    // A muscle with its own passive strain and width scale carries them as explicit constants.
    OsimModel own = gait;
    own.muscles[0].properties["passive_fiber_strain_at_one_norm_force"] = 0.5;
    own.muscles[0].properties["active_force_width_scale"] = 1.25;
    const fsim::HillCurveConstants c =
        toModelDescription(own, MappingOptions{}).description.muscles[0].parameters.curves;
    EXPECT_EQ(c.family, fsim::HillCurveFamily::DeGroote2016);
    EXPECT_EQ(c.passiveStrainAtF0, 0.5);
    EXPECT_EQ(c.activeWidthScale, 1.25);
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

TEST(OsimToDescription, AMovingPathPointWhoseComponentsFollowTwoCoordinatesIsRefusedNamingItsLine) {
    OsimModel m = readOsimFile(kModels + "/arm26/arm26.osim");
    PathPoint& p = m.muscles[0].path.points[1];
    p.kind = PathPointKind::Moving;
    for (int k = 0; k < 3; ++k) {
        p.locationFunctions[k] = makeLinear(0.01, p.location[k]);
        p.locationCoordinates[k] = k == 2 ? "r_shoulder_elev" : "r_elbow_flex";
    }
    EXPECT_EQ(mappingError(m, false), m.file + ":" + std::to_string(p.line) + ": <MovingPathPoint name=\"" + p.name +
                                          "\">: its components follow different coordinates (r_elbow_flex, "
                                          "r_shoulder_elev); the description's moving point follows one");
}

// An .osim run alone holds every coordinate at its default value: gait2354's pelvis translations are
// held in metres (pelvis_ty's default is about 0.95 m, which read as degrees would be 0.017 m).
TEST(OsimToDescription, AGaitModelAloneHoldsEveryCoordinateAtItsDefaultInItsOwnUnit) {
    const OsimModel gait = readOsimFile(kModels + "/gait2354/subject01.osim");
    MappingOptions o;
    o.holdDefaultPose = true;
    const fm::ModelDescription d = toModelDescription(gait, o).description;
    ASSERT_EQ(d.drivers.size(), gait.coordinates.size());
    int translational = 0;
    for (const fm::Driver& dr : d.drivers) {
        const fm::Joint& j = d.joints[static_cast<size_t>(dr.jointIndex)];
        const auto oj =
            std::find_if(gait.joints.begin(), gait.joints.end(), [&](const Joint& g) { return g.name == j.name; });
        ASSERT_NE(oj, gait.joints.end()) << j.name;
        const std::string& name = oj->coordinates.at(static_cast<size_t>(dr.coordinate));
        const Coordinate* c = gait.findCoordinate(name);
        ASSERT_NE(c, nullptr) << name;
        EXPECT_NEAR(dr.angle.value(0.0), c->defaultValue, 1e-12) << name;
        translational += j.motion[static_cast<size_t>(dr.coordinate)] == fm::MotionType::Translational;
    }
    EXPECT_EQ(translational, 3);  // pelvis_tx, pelvis_ty, pelvis_tz
}
