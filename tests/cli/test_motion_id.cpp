// `fatiguesim id` and `--motion` on `ida`: arm26's inverse-kinematics trial against OpenSim's own
// inverse-dynamics result (OpenSim's tolerance, 1e-2 N m RMS per column) in both formulations; a
// pendulum driven by a measured quadratic against the closed form I_O q'' + m g l sin q; the
// refusals a user meets (a column that names no coordinate, a motion shorter than the analysis).
#include "../hardening/ToolRun.h"
#include "StoFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using hardening::run;

namespace {
using clitest::readSto;
using clitest::Sto;

int column(const Sto& s, const std::string& label) {
    for (std::size_t c = 0; c < s.labels.size(); ++c)
        if (s.labels[c] == label) return static_cast<int>(c);
    return -1;
}

const std::string kData = hardening::sourceDir() + "/tests/motion/data/";
}  // namespace

TEST(MotionId, Arm26MatchesOpenSimsInverseDynamicsInBothFormulations) {
    const Sto reference = readSto(kData + "std_arm26_InverseDynamics.sto");
    ASSERT_EQ(reference.rows.size(), 121u);
    for (const std::string formulation : {"simbody", "natural"}) {
        const auto out = hardening::scratch() / ("arm26_id_" + formulation);
        // arm26_Setup_InverseDynamics.xml: 6 Hz low-pass, 0..1 s (the whole trial), muscles excluded.
        const hardening::ToolRun r =
            run("id " + hardening::sourceDir() + "/opensim/models/arm26/arm26.osim --motion " + kData +
                "arm26_InverseKinematics.mot --lowpass 6 --ignore-unmatched-columns --formulation " + formulation +
                " --out " + out.string());
        ASSERT_EQ(r.status, 0) << r.err;
        const Sto mine = readSto(out / ("id_" + formulation + ".sto"));
        ASSERT_EQ(mine.rows.size(), reference.rows.size());
        for (std::size_t k = 0; k < mine.rows.size(); ++k)
            ASSERT_NEAR(mine.rows[k][0], reference.rows[k][0], 1e-6) << "row " << k;  // the same time stamps
        for (const std::string name : {"r_shoulder_elev_moment", "r_elbow_flex_moment"}) {
            const int a = column(mine, name), b = column(reference, name);
            ASSERT_GT(a, 0) << name;
            ASSERT_GT(b, 0) << name;
            double sum = 0, worst = 0;
            for (std::size_t k = 0; k < mine.rows.size(); ++k) {
                const double d = mine.rows[k][a] - reference.rows[k][b];
                sum += d * d;
                worst = std::max(worst, std::fabs(d));
            }
            const double rms = std::sqrt(sum / mine.rows.size());
            std::printf("arm26 id [%s] %s: RMS %.2e N m, largest %.2e N m against OpenSim\n", formulation.c_str(),
                        name.c_str(), rms, worst);
            EXPECT_LE(rms, 1e-2) << formulation << " " << name;
        }
    }
}

TEST(MotionId, PendulumOnAMeasuredQuadraticIsTheClosedForm) {
    // simple_pendulum.yaml: m = 1 kg, centre of mass 1 m below the hinge, I_G = 0.001 kg m^2, so
    // I_O = 1.001 kg m^2; the hinge moment that makes it follow q(t) is I_O q'' + m g l sin q.
    // The natural quintic spline reproduces a quadratic exactly, so q'' = 2 c2 everywhere.
    const double c0 = 0.2, c1 = 0.5, c2 = 0.3, g = 9.80665;
    std::string text = "pendulum trial\nversion=1\nnRows=101\nnColumns=2\ninDegrees=no\nendheader\ntime\thinge\n";
    for (int k = 0; k <= 100; ++k) {
        const double t = 0.01 * k;
        char row[96];
        std::snprintf(row, sizeof row, "%.17g\t%.17g\n", t, c0 + c1 * t + c2 * t * t);
        text += row;
    }
    const auto dir = hardening::scratch() / "pendulum_id";
    hardening::fs::create_directories(dir);
    hardening::writeFile(dir / "trial.sto", text);
    for (const std::string formulation : {"simbody", "natural"}) {
        const hardening::ToolRun r =
            run("id " + hardening::sourceDir() + "/model/models/simple_pendulum.yaml --motion " +
                (dir / "trial.sto").string() + " --formulation " + formulation + " --out " + dir.string());
        ASSERT_EQ(r.status, 0) << r.err;
        const Sto s = readSto(dir / ("id_" + formulation + ".sto"));
        ASSERT_EQ(s.labels, (std::vector<std::string>{"time", "hinge_moment"}));
        ASSERT_EQ(s.rows.size(), 101u);
        for (const auto& row : s.rows) {
            const double t = row[0], q = c0 + c1 * t + c2 * t * t;
            EXPECT_NEAR(row[1], 1.001 * 2 * c2 + g * std::sin(q), 1e-6) << formulation << " t = " << t;
        }
    }
}

TEST(MotionId, RefusesWhatAUserGetsWrong) {
    const std::string osim = hardening::sourceDir() + "/opensim/models/arm26/arm26.osim";
    const std::string mot = kData + "arm26_InverseKinematics.mot";
    const std::string out = (hardening::scratch() / "motion_refusals").string();
    // The trial's marker columns (r_acromion_tx, ...) are the .osim's markers' and are skipped; a
    // column naming a marker the model lacks is refused.
    hardening::ToolRun r = run("id " + osim + " --motion " + mot + " --out " + out);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("motion: skipped the model's marker locations: r_acromion_tx, r_acromion_ty, r_acromion_tz, "
                         "r_humerus_epicondyle_tx"),
              std::string::npos)
        << r.err;
    const auto renamed = hardening::scratch() / "renamed_marker.mot";
    std::string text = hardening::readFile(mot);
    text.replace(text.find("r_acromion_tx"), 13, "r_acromiom_tx");
    hardening::writeFile(renamed, text);
    r = run("id " + osim + " --motion " + renamed.string() + " --out " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(renamed.string() + ":12: column 'r_acromiom_tx' "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("names no coordinate of model 'arm26' (its coordinates: r_shoulder_elev, r_elbow_flex"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("(--ignore-unmatched-columns)"), std::string::npos) << r.err;
    // The overlay's analysis runs 4 s; the trial lasts 1 s.
    r = run("ida " + hardening::sourceDir() + "/opensim/overlays/arm26_fatigue.yaml --motion " + mot +
            " --ignore-unmatched-columns --out " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(mot + ": the motion covers 0 s to 1 s, but the analysis runs from 0 s to 4 s"),
              std::string::npos)
        << r.err;
    r = run("id " + osim + " --motion " + mot + " --lowpass 61 --ignore-unmatched-columns --out " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("low-pass cutoff 61 Hz: it must lie between 0 and half the sampling rate"), std::string::npos)
        << r.err;
}

TEST(MotionId, IdaFollowsTheTrialInBothFormulations) {
    std::vector<Sto> runs;
    for (const std::string formulation : {"natural", "simbody"}) {
        const auto out = hardening::scratch() / ("arm26_ida_motion_" + formulation);
        const hardening::ToolRun r =
            run("ida " + hardening::sourceDir() + "/opensim/overlays/arm26_fatigue.yaml --motion " + kData +
                "arm26_InverseKinematics.mot --lowpass 6 --ignore-unmatched-columns "
                "--duration 1 --formulation " +
                formulation + " --out " + out.string());
        ASSERT_EQ(r.status, 0) << r.err;
        runs.push_back(readSto(out / ("ida_" + formulation + ".sto")));
        const std::string summary = hardening::readFile(out / "summary.json");
        EXPECT_NE(summary.find("\"lowpass_hz\": 6.0"), std::string::npos) << summary;
        EXPECT_NE(summary.find("arm26_InverseKinematics.mot"), std::string::npos) << summary;
    }
    const int q = column(runs[0], "r_elbow.q");
    ASSERT_GT(q, 0);
    ASSERT_EQ(runs[0].rows.size(), 26u);  // 25 Hz over the trial's 1 s
    // The elbow follows the trial: every 0.2 s (a row of the 120 Hz file) within 0.5 deg of the
    // unfiltered angle.
    const Sto trial = readSto(kData + "arm26_InverseKinematics.mot");
    const int e = column(trial, "r_elbow_flex");
    ASSERT_GT(e, 0);
    for (std::size_t k = 0; k < runs[0].rows.size(); k += 5) {
        const double t = runs[0].rows[k][0];
        const std::size_t row = static_cast<std::size_t>(std::lround(t * 120));
        ASSERT_NEAR(trial.rows[row][0], t, 1e-6);
        EXPECT_NEAR(runs[0].rows[k][q] * 180 / 3.14159265358979323846, trial.rows[row][e], 0.5) << t;
    }
    double worst = 0;
    for (std::size_t c = 0; c < runs[0].labels.size(); ++c)
        if (runs[0].labels[c].find(".activation") != std::string::npos)
            for (std::size_t k = 0; k < runs[0].rows.size(); ++k)
                worst = std::max(worst, std::fabs(runs[0].rows[k][c] - runs[1].rows[k][c]));
    EXPECT_LT(worst, 1e-6);
}

TEST(MotionId, TimeRangeSelectsOpenSimsRows) {
    const Sto reference = readSto(kData + "std_arm26_InverseDynamics.sto");
    const auto out = hardening::scratch() / "arm26_id_range";
    const hardening::ToolRun r = run("id " + hardening::sourceDir() + "/opensim/models/arm26/arm26.osim --motion " +
                                     kData + "arm26_InverseKinematics.mot --lowpass 6 --ignore-unmatched-columns " +
                                     "--time-range 0.25 0.5 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const Sto mine = readSto(out / "id_simbody.sto");
    // The rows from the last at or before 0.25 s (0.2499998 s, row 30) to the last at or before 0.5 s.
    ASSERT_EQ(mine.rows.size(), 31u);
    for (std::size_t k = 0; k < mine.rows.size(); ++k) {
        EXPECT_NEAR(mine.rows[k][0], reference.rows[30 + k][0], 1e-6);
        EXPECT_NEAR(mine.rows[k][2], reference.rows[30 + k][2], 1e-3);
    }
    EXPECT_EQ(run("id " + hardening::sourceDir() + "/opensim/models/arm26/arm26.osim --motion " + kData +
                  "arm26_InverseKinematics.mot --ignore-unmatched-columns --time-range 2 3 --out " + out.string())
                  .status,
              2);
}

TEST(MotionId, SimulateStartsWhereTheMotionStarts) {
    // simulate --motion takes q and q' at the start from the motion's splines; ida --motion drives
    // the coordinates along the same splines: both must begin at the same angles.
    const std::string overlay = hardening::sourceDir() + "/opensim/overlays/arm26_fatigue.yaml";
    const std::string motion =
        " --motion " + kData + "arm26_InverseKinematics.mot --lowpass 6 --ignore-unmatched-columns";
    const auto sim = hardening::scratch() / "arm26_simulate_motion";
    const auto ida = hardening::scratch() / "arm26_ida_motion_start";
    hardening::ToolRun r =
        run("simulate " + overlay + motion + " --duration 0.05 --formulation simbody --out " + sim.string());
    ASSERT_EQ(r.status, 0) << r.err;
    r = run("ida " + overlay + motion + " --duration 0.04 --formulation simbody --out " + ida.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const Sto a = readSto(sim / "simulate_simbody.sto"), b = readSto(ida / "ida_simbody.sto");
    for (const std::string q : {"r_shoulder.q", "r_elbow.q"}) {
        ASSERT_GT(column(a, q), 0) << q;
        EXPECT_NEAR(a.rows[0][column(a, q)], b.rows[0][column(b, q)], 1e-9) << q;
    }
    // The trial starts at 0.899 deg of elbow flexion (the filter moves it by less than 0.5 deg).
    EXPECT_NEAR(a.rows[0][column(a, "r_elbow.q")] * 180 / 3.14159265358979323846, 0.899, 0.5);
}

TEST(MotionId, GcvSmoothingStandsInForTheLowPass) {
    // Without OpenSim's 6 Hz low-pass, interpolating the raw trial passes its measurement noise
    // into q'' (about 1 N m RMS from OpenSim's result); the GCV-smoothed spline removes most of it.
    const Sto reference = readSto(kData + "std_arm26_InverseDynamics.sto");
    auto rmsAgainstOpenSim = [&](const std::string& flags, const std::string& name) {
        const auto out = hardening::scratch() / ("arm26_id_" + name);
        const hardening::ToolRun r =
            run("id " + hardening::sourceDir() + "/opensim/models/arm26/arm26.osim --motion " + kData +
                "arm26_InverseKinematics.mot --ignore-unmatched-columns " + flags + " --out " + out.string());
        EXPECT_EQ(r.status, 0) << r.err;
        const Sto mine = readSto(out / "id_simbody.sto");
        double sum = 0;
        for (std::size_t k = 0; k < mine.rows.size() && k < reference.rows.size(); ++k)
            for (int c : {1, 2}) sum += std::pow(mine.rows[k][c] - reference.rows[k][c], 2);
        return std::sqrt(sum / (2.0 * mine.rows.size()));
    };
    const double raw = rmsAgainstOpenSim("", "raw"), gcv = rmsAgainstOpenSim("--gcv", "gcv");
    std::printf("arm26 id without low-pass: interpolating %.3f N m RMS, GCV-smoothed %.3f N m RMS from OpenSim's\n",
                raw, gcv);
    EXPECT_GT(raw, 0.3);
    EXPECT_LT(gcv, 0.2 * raw);
}

TEST(MotionId, AnOverlayNamesItsMotion) {
    // The overlay's `motion:` section stands for --motion and its flags.
    const auto dir = hardening::scratch() / "arm26_overlay_motion";
    hardening::fs::create_directories(dir);
    const std::string head = "osim: " + hardening::sourceDir() + "/opensim/models/arm26/arm26.osim\ndrop_wraps: true\n";
    hardening::writeFile(dir / "trial.yaml", head + "motion: {file: " + kData +
                                                 "arm26_InverseKinematics.mot, lowpass_hz: 6, "
                                                 "ignore_unmatched_columns: true}\n");
    const hardening::ToolRun r = run("id " + (dir / "trial.yaml").string() + " --out " + dir.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const Sto mine = readSto(dir / "id_simbody.sto"), reference = readSto(kData + "std_arm26_InverseDynamics.sto");
    ASSERT_EQ(mine.rows.size(), reference.rows.size());
    for (std::size_t k = 0; k < mine.rows.size(); ++k) EXPECT_NEAR(mine.rows[k][2], reference.rows[k][2], 1e-2);
    hardening::writeFile(dir / "bad.yaml", head + "motion: {file: x.mot, lowpass: 6}\n");
    const hardening::ToolRun bad = run("id " + (dir / "bad.yaml").string() + " --out " + dir.string());
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("bad.yaml:3: motion.lowpass: unknown key (known: blend_s, file, gcv, "
                           "ignore_unmatched_columns, lowpass_hz, max_repetitions, repeat)"),
              std::string::npos)
        << bad.err;
}
