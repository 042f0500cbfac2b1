// `fatiguesim ida --opensim-so` with coordinate actuators (runs the built tool): arm26 with
// `--reserves` in both formulations (activations and reserve controls agree; the reserve and
// control columns after the muscles; summary.json's RMS and peak force of each actuator, checked
// against the table), a force-set file with a coordinate the model lacks or a PointActuator refused
// with its file, line and element, and the gait2354 overlay's window from the command line.
#include "../hardening/ToolRun.h"
#include "StoFile.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using hardening::run;

namespace {

const std::string kData = hardening::sourceDir() + "/tests/motion/data/";
const std::string kOsim = hardening::sourceDir() + "/opensim/models/arm26/arm26.osim";
const std::vector<std::string> kMuscles = {"TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"};
const std::vector<std::string> kReserves = {"r_shoulder_elev_reserve", "r_elbow_flex_reserve"};

hardening::fs::path runArm26(const std::string& formulation, const std::string& extra) {
    const auto out = hardening::scratch() / ("arm26_reserves_" + formulation);
    const hardening::ToolRun r = run("ida " + kOsim + " --motion " + kData +
                                     "arm26_InverseKinematics.mot --lowpass 6 --ignore-unmatched-columns --opensim-so "
                                     "--formulation " +
                                     formulation + " " + extra + " --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return out;
}

std::string writeFile(const std::string& name, const std::string& text) {
    const auto p = hardening::scratch() / name;
    std::ofstream(p) << text;
    return p.string();
}

}  // namespace

TEST(ReservesIda, Arm26BothFormulationsAgreeWithReserves) {
    // A reserve of 1 N m is dear (its cost u^2 = tau^2): the muscles still carry the elbow.
    const auto natDir = runArm26("natural", "--reserves 1"), simDir = runArm26("simbody", "--reserves 1");
    const clitest::Sto nat = clitest::readSto(natDir / "ida_natural.sto"),
                       sim = clitest::readSto(simDir / "ida_simbody.sto");
    ASSERT_EQ(nat.rows.size(), 121u);
    ASSERT_EQ(sim.rows.size(), nat.rows.size());
    // The actuator columns come after every muscle's.
    const auto at = [&](const std::string& l) {
        return std::find(sim.labels.begin(), sim.labels.end(), l) - sim.labels.begin();
    };
    for (const std::string& a : kReserves) EXPECT_GT(at(a + ".control"), at("BRA.RC")) << a;
    double worst = 0, largestReserve = 0;
    for (const std::string& l : {std::string("BRA.activation"), std::string("TRIlong.activation"),
                                 kReserves[0] + ".control", kReserves[1] + ".control"}) {
        const std::vector<double> a = nat.column(l), b = sim.column(l);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t k = 0; k < a.size(); ++k) {
            EXPECT_NEAR(a[k], b[k], 1e-6) << l << " row " << k;
            worst = std::max(worst, std::fabs(a[k] - b[k]));
        }
    }
    const std::vector<double> elbow = sim.column(kReserves[1] + ".force");
    for (double v : elbow) largestReserve = std::max(largestReserve, std::fabs(v));
    EXPECT_GT(largestReserve, 1e-4) << "the reserve takes part";
    // summary.json: RMS and peak of the table's force column.
    const nlohmann::json s = nlohmann::json::parse(hardening::readFile(simDir / "summary.json"));
    const nlohmann::json& e = s.at("actuators").at(kReserves[1]);
    double sq = 0, peak = 0;
    for (double v : elbow) {
        sq += v * v;
        if (std::fabs(v) > std::fabs(peak)) peak = v;
    }
    EXPECT_NEAR(e.at("rms_force").get<double>(), std::sqrt(sq / elbow.size()), 1e-6 * (1 + largestReserve));
    EXPECT_NEAR(e.at("peak_force").get<double>(), peak, 1e-6 * (1 + largestReserve));
    EXPECT_EQ(e.at("unit"), "N*m");
    std::printf("arm26 --reserves 1: natural vs Simbody within %.2e; largest elbow reserve %.4f N m\n", worst,
                largestReserve);
}

TEST(ReservesIda, BadForceSetFilesAreRefusedWithFileLineAndElement) {
    const std::string head = "<OpenSimDocument Version=\"40000\">\n<ForceSet>\n<objects>\n";  // lines 1-3
    const std::string tail = "</objects>\n</ForceSet>\n</OpenSimDocument>\n";
    const std::string unknown = writeFile("unknown.xml", head +
                                                             "<CoordinateActuator name=\"knee\">\n"  // line 4
                                                             "<coordinate>knee_angle_r</coordinate>\n"
                                                             "</CoordinateActuator>\n" +
                                                             tail);
    hardening::ToolRun r = run("ida " + kOsim + " --motion " + kData +
                               "arm26_InverseKinematics.mot --ignore-unmatched-columns --opensim-so --actuators " +
                               unknown + " --out " + (hardening::scratch() / "bad_fs1").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(unknown + ":4: <CoordinateActuator name=\"knee\">: coordinate 'knee_angle_r' is not a "
                                   "coordinate of model"),
              std::string::npos)
        << r.err;
    const std::string point =
        writeFile("point.xml", head + "<PointActuator name=\"FX\">\n<body>r_humerus</body>\n</PointActuator>\n" + tail);
    r = run("ida " + kOsim + " --motion " + kData +
            "arm26_InverseKinematics.mot --ignore-unmatched-columns --opensim-so --actuators " + point + " --out " +
            (hardening::scratch() / "bad_fs2").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(point + ":4: <PointActuator name=\"FX\">: a force-set file here holds CoordinateActuators"),
              std::string::npos)
        << r.err;
    r = run("ida " + kOsim + " --motion " + kData +
            "arm26_InverseKinematics.mot --ignore-unmatched-columns --reserves 0 " + "--out " +
            (hardening::scratch() / "bad_fs3").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--reserves must be a positive optimal force"), std::string::npos) << r.err;
}

TEST(ReservesIda, Gait2354OverlayWindowFromTheCommandLine) {
    const auto out = hardening::scratch() / "gait2354_so";
    const hardening::ToolRun r = run("ida " + hardening::sourceDir() +
                                     "/examples/gait2354_so/gait2354_so.yaml --end-time 0.6 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json s = nlohmann::json::parse(hardening::readFile(out / "summary.json"));
    EXPECT_EQ(s.at("status"), "completed");
    EXPECT_EQ(s.at("frames"), 7);  // the motion's rows from 0.5 to 0.6 s (60 Hz)
    EXPECT_EQ(s.at("actuators").size(), 23u);
    EXPECT_EQ(s.at("actuators").at("FY").at("unit"), "N");
    EXPECT_GT(std::fabs(s.at("actuators").at("FY").at("peak_force").get<double>()), 1.0);
}
