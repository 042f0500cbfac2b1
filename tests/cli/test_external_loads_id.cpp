// `fatiguesim id --external-loads`: gait2354's walking trial with its ground reactions (OpenSim's
// settings: 0.5 to 1.6 s, 6 Hz) leaves the pelvis a residual force far below body weight, against
// about body weight without them; arm26 with a load on the hand gives the same moments in both
// formulations; bad load files are refused with file, line and field.
#include "../hardening/ToolRun.h"
#include "StoFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using hardening::run;

namespace {
using clitest::readSto;
using clitest::Sto;

double rms(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s / static_cast<double>(v.size()));
}
double peak(const std::vector<double>& v) {
    double p = 0;
    for (double x : v) p = std::max(p, std::fabs(x));
    return p;
}

const std::string kData = hardening::sourceDir() + "/tests/motion/data/";
const std::string kGait = kData + "gait2354/";
}  // namespace

// The pelvis's six coordinates carry the residuals: what the motion needs beyond gravity and the
// loads. Without the ground reactions the vertical one carries the whole weight; with them it
// falls to the measurement's inconsistency (tens of N).
namespace {
/// The model's weight [N]: the sum of the .osim's body masses times g.
double weightOf(const std::string& osimPath) {
    double mass = 0;
    const std::string osim = hardening::readFile(osimPath);
    const std::regex massTag("<mass>\\s*([-0-9.eE+]+)\\s*</mass>");
    for (auto it = std::sregex_iterator(osim.begin(), osim.end(), massTag); it != std::sregex_iterator(); ++it)
        mass += std::stod((*it)[1]);
    return mass * 9.80665;
}
}  // namespace

TEST(ExternalLoadsId, Gait2354GroundReactionsTakeTheWeightOffThePelvis) {
    const double weight = weightOf(hardening::sourceDir() + "/opensim/models/gait2354/subject01.osim");
    ASSERT_GT(weight, 500.0);
    Sto runs[2];
    for (int withGrf = 0; withGrf < 2; ++withGrf) {
        const auto out = hardening::scratch() / (withGrf ? "gait_id_grf" : "gait_id_nogrf");
        // subject01_Setup_InverseDynamics.xml: time range 0.5 to 1.6 s, 6 Hz, these external loads.
        const hardening::ToolRun r =
            run("id " + hardening::sourceDir() + "/opensim/overlays/gait2354_skeleton.yaml --motion " + kGait +
                "subject01_walk1_ik.mot --lowpass 6 --time-range 0.5 1.6" +
                (withGrf ? " --external-loads " + kGait + "subject01_walk1_grf.xml" : std::string()) + " --out " +
                out.string());
        ASSERT_EQ(r.status, 0) << r.err;
        runs[withGrf] = readSto(out / "id_simbody.sto");
        ASSERT_EQ(runs[withGrf].rows.size(), 67u);  // the 60 Hz rows from 0.5 s to 1.6 s
        for (const char* c : {"pelvis_tx_force", "pelvis_ty_force", "pelvis_tz_force", "pelvis_tilt_moment",
                              "pelvis_list_moment", "pelvis_rotation_moment"}) {
            const std::vector<double> v = runs[withGrf].column(c);
            std::printf("gait2354 id %s GRF: %-22s RMS %8.2f peak %8.2f\n", withGrf ? "with   " : "without", c, rms(v),
                        peak(v));
        }
    }
    const double without = rms(runs[0].column("pelvis_ty_force")), with = rms(runs[1].column("pelvis_ty_force"));
    std::printf("body weight %.1f N: vertical residual RMS %.1f N without GRF, %.1f N with\n", weight, without, with);
    EXPECT_GT(without, 0.5 * weight);
    EXPECT_LT(with, 0.1 * weight);
    // The horizontal residuals fall too (the ground's friction carries the propulsion and braking).
    EXPECT_LT(rms(runs[1].column("pelvis_tx_force")), rms(runs[0].column("pelvis_tx_force")));
}

// 2D_gait's walking cycle with its reference ground reactions (forces only: the file's points and
// torques are zero, so the forces act at the ground origin and the pelvis tilt residual does not
// fall; the vertical force residual does).
TEST(ExternalLoadsId, Gait2dGroundReactionsTakeTheWeightOffThePelvis) {
    const double weight = weightOf(hardening::sourceDir() + "/opensim/models/gait2d/2D_gait.osim");
    ASSERT_GT(weight, 500.0);
    double vertical[2];
    for (int withGrf = 0; withGrf < 2; ++withGrf) {
        const auto out = hardening::scratch() / (withGrf ? "gait2d_id_grf" : "gait2d_id_nogrf");
        const hardening::ToolRun r =
            run("id " + hardening::sourceDir() + "/opensim/overlays/gait2d_skeleton.yaml --motion " + kData +
                "gait2d/referenceCoordinates.sto" +
                (withGrf ? " --external-loads " + kData + "gait2d/referenceGRF.xml" : std::string()) + " --out " +
                out.string());
        ASSERT_EQ(r.status, 0) << r.err;
        const Sto s = readSto(out / "id_simbody.sto");
        ASSERT_EQ(s.rows.size(), 50u);
        vertical[withGrf] = rms(s.column("pelvis_ty_force"));
    }
    std::printf("2D_gait: body weight %.1f N: vertical residual RMS %.1f N without GRF, %.1f N with\n", weight,
                vertical[0], vertical[1]);
    EXPECT_GT(vertical[0], 0.5 * weight);
    EXPECT_LT(vertical[1], 0.1 * weight);
}

// An overlay's `external_loads:` section stands for --external-loads: the same residuals.
TEST(ExternalLoadsId, AnOverlayNamesItsExternalLoads) {
    const auto dir = hardening::scratch() / "gait_overlay_loads";
    hardening::fs::create_directories(dir);
    hardening::writeFile(dir / "gait.yaml", "osim: " + hardening::sourceDir() +
                                                "/opensim/models/gait2354/subject01.osim\ndrop_muscles: true\n"
                                                "external_loads: {file: " +
                                                kGait + "subject01_walk1_grf.xml}\n");
    const std::string motion = " --motion " + kGait + "subject01_walk1_ik.mot --lowpass 6 --time-range 0.5 1.6";
    hardening::ToolRun r = run("id " + (dir / "gait.yaml").string() + motion + " --out " + (dir / "a").string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("external load 'RightForce' on calcn_r"), std::string::npos) << r.err;
    r = run("id " + hardening::sourceDir() + "/opensim/overlays/gait2354_skeleton.yaml" + motion +
            " --external-loads " + kGait + "subject01_walk1_grf.xml --out " + (dir / "b").string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<double> a = readSto(dir / "a" / "id_simbody.sto").column("pelvis_ty_force");
    const std::vector<double> b = readSto(dir / "b" / "id_simbody.sto").column("pelvis_ty_force");
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-6) << k;
    hardening::writeFile(dir / "bad.yaml", "osim: " + hardening::sourceDir() +
                                               "/opensim/models/gait2354/subject01.osim\ndrop_muscles: true\n"
                                               "external_loads: {lowpass_hz: 6}\n");
    r = run("id " + (dir / "bad.yaml").string() + motion + " --out " + (dir / "c").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("bad.yaml:3: external_loads.file: external loads name their file"), std::string::npos)
        << r.err;
}

namespace {
/// arm26's hand pushed by a force in ground axes at a point moving in the hand's frame, and a couple.
void writeHandLoad(const hardening::fs::path& dir, const std::string& body = "r_ulna_radius_hand",
                   const std::string& forceId = "hand_force_v") {
    hardening::fs::create_directories(dir);
    std::string text =
        "hand load\nversion=1\nnRows=121\nnColumns=10\ninDegrees=no\nendheader\ntime\thand_force_vx\thand_force_vy\t"
        "hand_force_vz\thand_force_px\thand_force_py\thand_force_pz\thand_torque_x\thand_torque_y\thand_torque_z\n";
    for (int k = 0; k <= 120; ++k) {
        const double t = k / 120.0;
        char row[320];
        std::snprintf(row, sizeof row, "%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", t,
                      5 + 3 * std::sin(4 * t), -20 + 5 * t, 2 * std::cos(3 * t), 0.01, -0.25 + 0.05 * t, 0.02, 0.1 * t,
                      -0.2, 0.3 * std::sin(2 * t));
        text += row;
    }
    hardening::writeFile(dir / "hand.sto", text);
    hardening::writeFile(dir / "hand.xml",
                         "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n"
                         "  <ExternalLoads name=\"hand\">\n    <objects>\n      <ExternalForce name=\"HandLoad\">\n"
                         "        <applied_to_body>" +
                             body +
                             "</applied_to_body>\n"
                             "        <force_expressed_in_body>ground</force_expressed_in_body>\n"
                             "        <point_expressed_in_body>r_ulna_radius_hand</point_expressed_in_body>\n"
                             "        <force_identifier>" +
                             forceId +
                             "</force_identifier>\n"
                             "        <point_identifier>hand_force_p</point_identifier>\n"
                             "        <torque_identifier>hand_torque</torque_identifier>\n"
                             "      </ExternalForce>\n    </objects>\n    <datafile>hand.sto</datafile>\n"
                             "  </ExternalLoads>\n</OpenSimDocument>\n");
}
}  // namespace

TEST(ExternalLoadsId, Arm26WithAHandLoadAgreesInBothFormulations) {
    const auto dir = hardening::scratch() / "arm26_hand_load";
    writeHandLoad(dir);
    const std::string base = "id " + hardening::sourceDir() + "/opensim/models/arm26/arm26.osim --motion " + kData +
                             "arm26_InverseKinematics.mot --lowpass 6 --ignore-unmatched-columns";
    Sto loaded[2], bare;
    const char* names[2] = {"simbody", "natural"};
    for (int k = 0; k < 2; ++k) {
        const hardening::ToolRun r = run(base + " --external-loads " + (dir / "hand.xml").string() + " --formulation " +
                                         names[k] + " --out " + (dir / names[k]).string());
        ASSERT_EQ(r.status, 0) << r.err;
        loaded[k] = readSto(dir / names[k] / ("id_" + std::string(names[k]) + ".sto"));
    }
    ASSERT_EQ(run(base + " --out " + (dir / "bare").string()).status, 0);
    bare = readSto(dir / "bare" / "id_simbody.sto");
    ASSERT_EQ(loaded[0].rows.size(), loaded[1].rows.size());
    for (const char* c : {"r_shoulder_elev_moment", "r_elbow_flex_moment"}) {
        const std::vector<double> a = loaded[0].column(c), b = loaded[1].column(c), z = bare.column(c);
        double worst = 0, effect = 0;
        for (std::size_t k = 0; k < a.size(); ++k) {
            worst = std::max(worst, std::fabs(a[k] - b[k]));
            effect = std::max(effect, std::fabs(a[k] - z[k]));
        }
        std::printf("arm26 hand load %s: formulations differ by %.2e N m at most; the load changes it by %.2f N m\n", c,
                    worst, effect);
        EXPECT_LT(worst, 1e-6) << c;
        EXPECT_GT(effect, 1.0) << c;
    }
}

TEST(ExternalLoadsId, BadLoadFilesAreRefusedWithFileLineAndField) {
    const std::string base = "id " + hardening::sourceDir() + "/opensim/models/arm26/arm26.osim --motion " + kData +
                             "arm26_InverseKinematics.mot --ignore-unmatched-columns";
    {
        const auto dir = hardening::scratch() / "bad_load_body";
        writeHandLoad(dir, "r_radius");
        const hardening::ToolRun r =
            run(base + " --external-loads " + (dir / "hand.xml").string() + " --out " + (dir / "out").string());
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(
            r.err.find((dir / "hand.xml").string() +
                       ":5: <ExternalForce name=\"HandLoad\">: applied_to_body 'r_radius': the model has no such body"),
            std::string::npos)
            << r.err;
    }
    {
        const auto dir = hardening::scratch() / "bad_load_column";
        writeHandLoad(dir, "r_ulna_radius_hand", "hand_force_w");
        const hardening::ToolRun r =
            run(base + " --external-loads " + (dir / "hand.xml").string() + " --out " + (dir / "out").string());
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find((dir / "hand.xml").string() + ":5: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("'hand_force_w' matches 0 columns"), std::string::npos) << r.err;
    }
    {
        // The trial is 1 s long; load data covering only half of it are refused.
        const auto dir = hardening::scratch() / "bad_load_span";
        writeHandLoad(dir);
        std::string text = hardening::readFile(dir / "hand.sto");
        text = text.substr(0, text.find("\n0.5")) + "\n";
        text.replace(text.find("nRows=121"), 9, "nRows=60");
        hardening::writeFile(dir / "hand.sto", text);
        const hardening::ToolRun r =
            run(base + " --external-loads " + (dir / "hand.xml").string() + " --out " + (dir / "out").string());
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("not the analysed 0 s to 1 s"), std::string::npos) << r.err;
    }
}
