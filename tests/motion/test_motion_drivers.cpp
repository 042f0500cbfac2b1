// A motion as drivers: columns matched by name and 4.x state path, degrees converted, missing
// coordinates held at their initial value, the drivers' own settings kept, every refusal; and
// OpenSim's processing of the arm26 trial (padding, resampling, the analysed rows).
#include "model/ModelLoader.h"
#include "motion/MotionDrivers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace fsim;
using namespace fsim::motion;

namespace {
constexpr double kPi = 3.14159265358979323846;
const std::string kSource = FSIM_SOURCE_DIR;

model::ModelDescription shoulderElbow() { return model::loadModelFile(kSource + "/model/models/shoulder_elbow.yaml"); }

/// shoulder (3 coordinates, joint 0) and elbow (joint 1) as an OpenSim-like model names them.
std::vector<CoordinateName> names() {
    return {{"shoulder_elev", 0, 0}, {"shoulder_rot", 0, 2}, {"elbow_flex", 1, 0}, {"elbow", 1, 0}};
}

std::string errorOf(model::ModelDescription d, const std::string& text, bool ignore = false) {
    MotionDriverOptions o;
    o.ignoreUnmatchedColumns = ignore;
    try {
        applyMotion(d, parseMotion(text, "m.sto"), names(), o);
    } catch (const MotionError& e) {
        return e.what();
    }
    return "(no error)";
}

/// A version-1 file in degrees: elbow_flex(t) = 30 + 20 t + 10 t^2 deg, shoulder_rot by its 4.x path.
std::string quadraticMotion(const std::string& extra = "", const std::string& extraLabel = "") {
    std::string s =
        "trial\nversion=1\ninDegrees=yes\nendheader\ntime\telbow_flex\t/jointset/shoulder/shoulder_rot/value"
        "\t/jointset/shoulder/shoulder_rot/speed" +
        extraLabel + "\n";
    for (int k = 0; k <= 20; ++k) {
        const double t = 0.05 * k;
        s += std::to_string(t) + "\t" + std::to_string(30 + 20 * t + 10 * t * t) + "\t5\t0" + extra + "\n";
    }
    return s;
}
}  // namespace

TEST(MotionDrivers, MatchesColumnsAndHoldsTheRest) {
    model::ModelDescription d = shoulderElbow();
    const MotionDrivers m = applyMotion(d, parseMotion(quadraticMotion(), "m.sto"), names(), {});
    ASSERT_EQ(d.drivers.size(), 4u);  // shoulder x3, elbow
    const model::Driver& elbow = d.drivers[3];
    EXPECT_EQ(elbow.jointIndex, 1);
    EXPECT_TRUE(elbow.boundedEffort);  // kept from the model file
    EXPECT_DOUBLE_EQ(elbow.eps, 0.001);
    for (double t : {0.0, 0.33, 0.71, 1.0}) {
        EXPECT_NEAR(elbow.angle.value(t), (30 + 20 * t + 10 * t * t) * kPi / 180, 1e-7);
        EXPECT_NEAR(elbow.angle.derivative(t), (20 + 20 * t) * kPi / 180, 1e-5);
        EXPECT_NEAR(elbow.angle.secondDerivative(t), 20 * kPi / 180, 1e-3);
    }
    EXPECT_NEAR(d.drivers[2].angle.value(0.4), 5 * kPi / 180, 1e-12);             // by its 4.x path
    EXPECT_NEAR(d.drivers[0].angle.value(0.4), 10 * kPi / 180, 1e-12);            // held at its initial value
    EXPECT_EQ(d.drivers[1].angle.getType(), core::TimeFunction::Type::Constant);  // 0 deg
    EXPECT_EQ(m.heldAtDefault, (std::vector<std::string>{"shoulder[0]", "shoulder[1]"}));
    EXPECT_EQ(m.ignoredColumns, (std::vector<std::string>{"/jointset/shoulder/shoulder_rot/speed"}));
    EXPECT_EQ(m.frameTimes.size(), 21u);  // no low-pass: the file's rows
    EXPECT_NO_THROW(checkMotionCovers(m, 0.0, 1.0));
    try {
        checkMotionCovers(m, 0.0, 4.0);
        ADD_FAILURE();
    } catch (const MotionError& e) {
        EXPECT_STREQ(e.what(),
                     "m.sto: the motion covers 0 s to 1 s, but the analysis runs from 0 s to 4 s; choose a span "
                     "inside the motion (e.g. --duration 1)");
    }
}

TEST(MotionDrivers, RefusesColumnsThatNameNoCoordinate) {
    EXPECT_EQ(errorOf(shoulderElbow(), quadraticMotion("\t1", "\tmarker_x")),
              "m.sto:5: column 'marker_x' names no coordinate of model 'shoulder_elbow' (its coordinates: "
              "shoulder_elev, shoulder_rot, elbow_flex, elbow); leave such columns out of the file or ignore them "
              "explicitly");
    EXPECT_EQ(errorOf(shoulderElbow(), quadraticMotion("\t1", "\tmarker_x"), true), "(no error)");
    EXPECT_EQ(errorOf(shoulderElbow(), quadraticMotion("\t1", "\telbow")),
              "m.sto:5: columns 'elbow_flex' and 'elbow' both give coordinate elbow");
    EXPECT_EQ(errorOf(shoulderElbow(), "x\nendheader\ntime\tknee\n0\t1\n1\t2\n", true),
              "m.sto:3: no column names a coordinate of model 'shoulder_elbow' (its coordinates: shoulder_elev, "
              "shoulder_rot, elbow_flex, elbow)");
}

// OpenSim's inverse kinematics writes each marker's location as <marker>_tx, _ty, _tz: with the
// model's marker names those columns are skipped (and listed); a column of a marker the model
// does not have, or another suffix, is still refused.
TEST(MotionDrivers, SkipsTheModelsMarkerColumnsOnly) {
    MotionDriverOptions o;
    o.markers = {"wrist"};
    model::ModelDescription d = shoulderElbow();
    const MotionDrivers m = applyMotion(
        d, parseMotion(quadraticMotion("\t1\t2\t3", "\twrist_tx\twrist_ty\twrist_tz"), "m.sto"), names(), o);
    EXPECT_EQ(m.markerColumns, (std::vector<std::string>{"wrist_tx", "wrist_ty", "wrist_tz"}));
    for (const char* label : {"\televow_tx", "\twrist_tw", "\twrist_x"}) {
        model::ModelDescription e = shoulderElbow();
        try {
            applyMotion(e, parseMotion(quadraticMotion("\t1", label), "m.sto"), names(), o);
            ADD_FAILURE() << label << " accepted";
        } catch (const MotionError& x) {
            EXPECT_NE(std::string(x.what()).find(std::string("column '") + (label + 1) + "' names no coordinate"),
                      std::string::npos)
                << x.what();
        }
    }
}

TEST(MotionDrivers, ProcessesTheArm26TrialAsOpenSimsTool) {
    const MotionTable t = readMotionFile(kSource + "/tests/motion/data/arm26_InverseKinematics.mot");
    ProcessingOptions o;
    o.lowpassHz = 6.0;
    const ProcessedMotion p = processMotion(t, o);
    EXPECT_EQ(p.padRows, 60);  // half the 121 rows
    EXPECT_TRUE(p.resampled);  // the printed times step by 0.00833333 and 0.00833334 s
    EXPECT_NEAR(p.step, 0.00833333, 1e-15);
    EXPECT_DOUBLE_EQ(p.table.time.front(), -0.5);
    const auto [first, last] = frameRange(p.table.time, 0.0, 1.0);
    EXPECT_EQ(last - first + 1, 121u);  // OpenSim's result has 121 rows from t = -2e-7 s
    EXPECT_NEAR(p.table.time[first], -2e-7, 1e-12);
    // The low-pass leaves a slow motion nearly as it was: within 0.5 deg of the data.
    for (std::size_t k = 0; k < t.time.size(); k += 10)
        EXPECT_NEAR(p.table.columns[1][first + k], t.columns[1][k], 0.5) << k;
    o.lowpassHz = 61.0;  // above half the 120 Hz sampling rate
    EXPECT_THROW(processMotion(t, o), MotionError);
}
