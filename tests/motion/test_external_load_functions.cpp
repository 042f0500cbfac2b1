// An ExternalLoads file as the description's measured loads: the splines pass through the data as
// read, the frames become body indices, a force without a point acts at the body's origin; with a
// load low-pass a 40 Hz ripple on a 1 Hz signal is removed and the 1 Hz signal kept; a load on
// ground or on a body the model lacks is refused with file, line and field.
#include "model/ModelLoader.h"
#include "motion/ExternalLoadFunctions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace fsim;
using namespace fsim::motion;

namespace {
constexpr double kPi = 3.14159265358979323846;

model::ModelDescription shoulderElbow() {
    return model::loadModelFile(std::string(FSIM_SOURCE_DIR) + "/model/models/shoulder_elbow.yaml");
}

double signal(double t) { return std::sin(2 * kPi * t) + 0.5 * std::sin(2 * kPi * 40 * t); }

/// 2 s at 600 Hz: f_x = signal, f_y = 10 t, f_z = -3; point (0.1 t, 0.2, 0); torque (0, 0, t^2).
ExternalLoads handLoads(const std::string& body, bool withPoint = true) {
    ExternalLoads l;
    l.source = "hand.xml";
    l.dataFile = "hand.sto";
    l.data.source = "hand.sto";
    l.data.labels = {"f_x", "f_y", "f_z", "p_x", "p_y", "p_z", "m_x", "m_y", "m_z"};
    l.data.columns.assign(9, {});
    for (int k = 0; k <= 1200; ++k) {
        const double t = k / 600.0;
        l.data.time.push_back(t);
        const double row[9] = {signal(t), 10 * t, -3, 0.1 * t, 0.2, 0, 0, 0, t * t};
        for (int c = 0; c < 9; ++c) l.data.columns[static_cast<std::size_t>(c)].push_back(row[c]);
        l.data.rowLines.push_back(k + 8);
    }
    ExternalForce f;
    f.name = "hand";
    f.line = 4;
    f.appliedToBody = body;
    f.forceExpressedIn = "arm";
    f.pointExpressedIn = "ground";
    f.forceColumns = {0, 1, 2};
    if (withPoint) f.pointColumns = {3, 4, 5};
    f.torqueColumns = {6, 7, 8};
    l.forces = {f};
    return l;
}
}  // namespace

TEST(ExternalLoadFunctions, SplinesThroughTheDataAndFramesAsBodyIndices) {
    const model::ModelDescription d = shoulderElbow();
    const std::vector<model::ExternalLoad> out = toExternalLoads(handLoads("forearm"), d);
    ASSERT_EQ(out.size(), 1u);
    const model::ExternalLoad& l = out[0];
    EXPECT_EQ(l.bodyIndex, d.findBody("forearm"));
    EXPECT_EQ(l.forceFrame, d.findBody("arm"));
    EXPECT_EQ(l.pointFrame, model::kGround);
    EXPECT_TRUE(l.hasForce && l.hasTorque);
    EXPECT_EQ(l.line, 4);
    for (int k : {0, 17, 600, 1200}) {
        const double t = k / 600.0;
        EXPECT_NEAR(l.force[0].value(t), signal(t), 1e-12);
        EXPECT_NEAR(l.force[1].value(t), 10 * t, 1e-12);
        EXPECT_NEAR(l.point[0].value(t), 0.1 * t, 1e-12);
        EXPECT_NEAR(l.torque[2].value(t), t * t, 1e-12);
    }
    // Without a point identifier the force acts at the body's origin (OpenSim's rule).
    const model::ExternalLoad origin = toExternalLoads(handLoads("forearm", false), d)[0];
    EXPECT_EQ(origin.pointFrame, d.findBody("forearm"));
    EXPECT_EQ(origin.point[0].value(0.5), 0.0);
}

TEST(ExternalLoadFunctions, TheLoadLowPassRemovesARippleAndKeepsTheSignal) {
    const model::ModelDescription d = shoulderElbow();
    ExternalLoadOptions o;
    o.lowpassHz = 6.0;
    const model::ExternalLoad l = toExternalLoads(handLoads("forearm"), d, o)[0];
    double worst = 0, raw = 0;
    for (int k = 60; k <= 1140; k += 7) {
        const double t = k / 600.0 + 1.0 / 1200;
        worst = std::max(worst, std::fabs(l.force[0].value(t) - std::sin(2 * kPi * t)));
        raw = std::max(raw, std::fabs(signal(t) - std::sin(2 * kPi * t)));
    }
    EXPECT_GT(raw, 0.4);     // the ripple is there in the data
    EXPECT_LT(worst, 5e-3);  // and gone after the filter (squared gain 1.2e-5 at 40 Hz, 1 - 2e-5 at 1 Hz)
    EXPECT_NEAR(l.force[1].value(1.0), 10.0, 1e-3);  // a ramp passes
}

TEST(ExternalLoadFunctions, RefusesALoadOnGroundOrOnABodyTheModelLacks) {
    const model::ModelDescription d = shoulderElbow();
    try {
        toExternalLoads(handLoads("ground"), d);
        ADD_FAILURE() << "a load on ground accepted";
    } catch (const MotionError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "hand.xml:4: <ExternalForce name=\"hand\">: applied_to_body 'ground': a load must act on a body");
    }
    try {
        toExternalLoads(handLoads("hand"), d);
        ADD_FAILURE() << "an unknown body accepted";
    } catch (const MotionError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "hand.xml:4: <ExternalForce name=\"hand\">: applied_to_body 'hand': the model has no such body");
    }
}
