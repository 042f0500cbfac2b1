// `fatiguesim inspect`: every muscle and coordinate of each bundled OpenSim model is listed (text and
// JSON, against the reader's model), the printed moment arms are -dL/dq by finite differences of the
// kinematics' lengths, the project's elbow.yaml (arm26's BRA on arm26's elbow) gives the length the
// .osim gives at the same angle, and bad files exit with status 2 and the reader's file:line message.
#include "../hardening/ToolRun.h"
#include "opensim/OsimKinematics.h"
#include "opensim/OsimReader.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using hardening::run;
namespace os = fsim::opensim;

namespace {
const std::string kModels = hardening::sourceDir() + "/opensim/models";

double lengthAt(const os::OsimKinematics& k, const os::Muscle& mu, std::vector<double> q, size_t c, double h) {
    q[c] += h;
    k.applyCouplers(q);
    return k.calcMusclePath(mu, q).length;
}
}  // namespace

TEST(InspectCommand, ListsEveryMuscleAndCoordinateOfTheBundledModelsWithTheirMomentArms) {
    for (const char* rel : {"/arm26/arm26.osim", "/gait2354/subject01.osim", "/gait2d/2D_gait.osim"}) {
        const std::string file = kModels + rel;
        const os::OsimModel m = os::readOsimFile(file);
        const hardening::ToolRun text = run("inspect " + file);
        ASSERT_EQ(text.status, 0) << text.err;
        for (const auto& c : m.coordinates) EXPECT_NE(text.out.find("  " + c.name + " "), std::string::npos) << c.name;
        for (const auto& mu : m.muscles) EXPECT_NE(text.out.find("  " + mu.name + " "), std::string::npos) << mu.name;
        const auto lines = std::count(text.out.begin(), text.out.end(), '\n');
        EXPECT_GT(lines, static_cast<long>(m.muscles.size() + m.coordinates.size()));
        size_t poseLines = 0;
        for (size_t at = 0; (at = text.out.find("default pose: muscle-tendon length", at)) != std::string::npos; ++at)
            ++poseLines;
        EXPECT_EQ(poseLines, m.muscles.size()) << rel;

        const hardening::ToolRun js = run("inspect --json " + file);
        ASSERT_EQ(js.status, 0) << js.err;
        const nlohmann::json j = nlohmann::json::parse(js.out);
        ASSERT_EQ(j["muscles"].size(), m.muscles.size());
        ASSERT_EQ(j["coordinates"].size(), m.coordinates.size());
        const os::OsimKinematics k(m);
        const std::vector<double> q = k.defaultPose();
        for (size_t i = 0; i < m.muscles.size(); ++i) {
            const nlohmann::json& mu = j["muscles"][i];
            EXPECT_EQ(mu["name"], m.muscles[i].name);
            EXPECT_EQ(mu["F0_N"].get<double>(), m.muscles[i].maxIsometricForce);
            EXPECT_EQ(mu["path"]["points"].size(), m.muscles[i].path.points.size());
            ASSERT_TRUE(mu["default_pose"].contains("muscle_tendon_length_m")) << mu["default_pose"].dump();
            // Every independent coordinate: the printed r (absent when |r| <= 1e-9) is -dL/dq.
            for (size_t c = 0; c < q.size(); ++c) {
                if (k.isDependent(static_cast<int>(c))) continue;
                const std::string& cn = m.coordinates[c].name;
                const double r = mu["default_pose"]["moment_arms"].value(cn, 0.0);
                const double h = 1e-6;
                const double fd = -(lengthAt(k, m.muscles[i], q, c, h) - lengthAt(k, m.muscles[i], q, c, -h)) / (2 * h);
                EXPECT_NEAR(r, fd, 1e-6) << rel << " " << m.muscles[i].name << " " << cn;
            }
        }
        for (size_t i = 0; i < m.coordinates.size(); ++i) {
            EXPECT_EQ(j["coordinates"][i]["range"][1].get<double>(), m.coordinates[i].range[1]);
            EXPECT_EQ(j["default_pose"]["coordinates"][m.coordinates[i].name].get<double>(),
                      m.coordinates[i].defaultValue);
        }
    }
}

TEST(InspectCommand, TheElbowYamlAndArm26GiveTheSameBrachialisLengthAtNinetyDegrees) {
    // elbow.yaml carries arm26's elbow axis and location and BRA's two points; its initial elbow
    // angle is 90 deg. The .osim's kinematics at the same angle (BRA clear of its wrap cylinder
    // there) must give the same length and elbow moment arm as the formulation behind the YAML.
    const hardening::ToolRun js = run("inspect --json " + hardening::sourceDir() + "/model/models/elbow.yaml");
    ASSERT_EQ(js.status, 0) << js.err;
    const nlohmann::json j = nlohmann::json::parse(js.out);
    ASSERT_EQ(j["muscles"].size(), 1u);
    ASSERT_EQ(j["coordinates"].size(), 2u);
    EXPECT_NEAR(j["coordinates"][1]["initial_rad"].get<double>(), M_PI / 2, 1e-12);

    const os::OsimModel m = os::readOsimFile(kModels + "/arm26/arm26.osim");
    const os::OsimKinematics k(m);
    std::vector<double> q = k.defaultPose();
    q[1] = M_PI / 2;
    const os::Muscle& bra = m.muscles[5];
    ASSERT_EQ(bra.name, "BRA");
    const os::MusclePathState st = k.calcMusclePath(bra, q);
    ASSERT_EQ(st.wrappedSegments, 0);
    const nlohmann::json& pose = j["muscles"][0]["default_pose"];
    EXPECT_NEAR(pose["muscle_tendon_length_m"].get<double>(), st.length, 1e-9);
    EXPECT_NEAR(pose["moment_arms"]["elbow"].get<double>(), -st.dL_dq[1], 1e-9);
}

TEST(InspectCommand, RefusesACorruptedModelWithFileLineAndElement) {
    std::string t = hardening::readFile(kModels + "/arm26/arm26.osim");
    t.replace(t.find("<mass>1.864572</mass>"), 21, "<mass>nan</mass>");
    const auto path = hardening::scratch() / "arm26_nan_mass.osim";
    hardening::writeFile(path, t);
    const int line =
        1 + static_cast<int>(std::count(t.begin(), t.begin() + static_cast<long>(t.find("<mass>nan")), '\n'));
    const hardening::ToolRun r = run("inspect " + path.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "fatiguesim: error: " + path.string() + ":" + std::to_string(line) +
                         ": <Body name=\"r_humerus\">: <mass> 'nan' is not a finite number\n");
    const hardening::ToolRun y = run("inspect model.txt");
    EXPECT_EQ(y.status, 2);
    EXPECT_EQ(y.err, "fatiguesim: error: model.txt: inspect reads OpenSim models (.osim) and model files (.yaml)\n");
}

TEST(InspectCommand, AnOverlayShowsItsFatigueAndWhatItsOsimLeftOut) {
    const std::string overlay = hardening::sourceDir() + "/opensim/overlays/arm26_fatigue.yaml";
    const hardening::ToolRun js = run("inspect --json " + overlay);
    ASSERT_EQ(js.status, 0) << js.err;
    const nlohmann::json j = nlohmann::json::parse(js.out);
    ASSERT_EQ(j["muscles"].size(), 6u);
    for (const auto& mu : j["muscles"]) {
        const bool bra = mu["name"] == "BRA";
        EXPECT_EQ(mu["fatigue"]["preset"], bra ? "paper" : "elbow");
        EXPECT_EQ(mu["fatigue"]["F_per_s"].get<double>(), bra ? 0.016 : 0.00912);  // paper Table 1; Frey-Law elbow
    }
    // arm26's wraps are carried, not left out: TRIlong wraps over TRI, TRIlonghh and TRIlongglen.
    const auto& left = j["osim"]["left_out"];
    EXPECT_EQ(std::count_if(
                  left.begin(), left.end(),
                  [](const nlohmann::json& s) { return s.get<std::string>().find("wrap over") != std::string::npos; }),
              0);
    const auto& tri = j["muscles"][0];
    ASSERT_EQ(tri["name"], "TRIlong");
    ASSERT_EQ(tri["path"]["wraps"].size(), 3u);
    EXPECT_EQ(tri["path"]["wraps"][0]["wrap_object"], "TRI");
    EXPECT_EQ(tri["path"]["wraps"][0]["type"], "cylinder");
    const hardening::ToolRun text = run("inspect " + overlay);
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_NE(text.out.find("wraps over TRIlonghh (ellipsoid on r_humerus)"), std::string::npos) << text.out;
    // Pennation and the Thelen constants are carried over, not left out.
    EXPECT_EQ(text.out.find("pennation 12 deg dropped"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("pennation 12 deg, curves custom"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("pennation 0 deg, curves custom"), std::string::npos) << text.out;
}
