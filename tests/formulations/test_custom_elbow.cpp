// The elbow model with its revolute elbow written as a custom joint (one rotation about the joint
// frame's z by its coordinate): the Simbody formulation builds it as a function-based mobilizer,
// and every answer equals the revolute model's (a Pin mobilizer): muscle lengths, moment arms,
// inverse dynamics and forward dynamics. The natural formulation refuses it naming the joint, and
// the tendon-slack check runs on the Simbody formulation instead (file, line and field).
#include "formulations/FormulationFactory.h"
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace fsim;

std::string elbowText() {
    std::ifstream in(std::string(FSIM_SOURCE_DIR) + "/examples/elbow/elbow.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << "examples/elbow/elbow.yaml changed: " << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

std::string customElbowText() {
    std::string t =
        replaced(elbowText(), "    type: revolute\n    parent: arm\n", "    type: custom\n    parent: arm\n");
    return replaced(t, "    initial_angle_deg: 90\n    range_deg: [0, 130]",
                    "    coordinates:\n      - {name: elbow_flexion, initial_deg: 90, range_deg: [0, 130]}\n"
                    "    rotations:\n      - {axis: [0, 0, 1], coordinate: elbow_flexion}\n   ");
}

}  // namespace

TEST(CustomElbow, EqualsTheRevoluteElbowInTheSimbodyFormulation) {
    const model::ModelDescription pin = model::parseModel(elbowText(), "elbow.yaml");
    const model::ModelDescription custom = model::parseModel(customElbowText(), "custom_elbow.yaml");
    ASSERT_EQ(custom.joints[custom.findJoint("elbow")].type, model::JointType::Custom);
    auto a = formulations::makeFormulation(pin, "simbody");
    auto b = formulations::makeFormulation(custom, "simbody");
    double worstL = 0, worstR = 0, worstE = 0, worstQ = 0;
    for (double t : {0.0, 0.7, 1.9, 3.3}) {
        a->setDrivenState(t);
        b->setDrivenState(t);
        for (int m = 0; m < static_cast<int>(pin.muscles.size()); ++m) {
            worstL = std::max(worstL, std::abs(a->calcMuscleLength(m) - b->calcMuscleLength(m)));
            for (int c = 0; c < 2; ++c)
                worstR = std::max(worstR, std::abs(a->calcMomentArm(m, c) - b->calcMomentArm(m, c)));
        }
        const std::vector<double> act(pin.muscles.size(), 0.3);
        const auto ia = a->calcInverseDynamics(t, act), ib = b->calcInverseDynamics(t, act);
        for (size_t d = 0; d < ia.driverEfforts.size(); ++d)
            worstE = std::max(worstE, std::abs(ia.driverEfforts[d] - ib.driverEfforts[d]));
    }
    formulations::SimulationOptions o;
    o.duration = 0.5;
    o.outputInterval = 0.05;
    std::vector<std::vector<double>> qa, qb;
    a->simulate(o, [&](const formulations::Sample& s) { return qa.push_back(s.q), true; });
    b->simulate(o, [&](const formulations::Sample& s) { return qb.push_back(s.q), true; });
    ASSERT_EQ(qa.size(), qb.size());
    for (size_t k = 0; k < qa.size(); ++k)
        for (size_t c = 0; c < qa[k].size(); ++c) worstQ = std::max(worstQ, std::abs(qa[k][c] - qb[k][c]));
    EXPECT_GT(std::abs(qa.back()[1] - qa.front()[1]), 0.01);  // the forearm moved
    EXPECT_LT(worstL, 1e-14);
    EXPECT_LT(worstR, 1e-14);
    EXPECT_LT(worstE, 1e-10);
    EXPECT_LT(worstQ, 1e-7);  // two integrations at accuracy 1e-8
}

TEST(CustomElbow, NaturalRefusesAndTheSlackCheckRunsOnSimbody) {
    const model::ModelDescription ok = model::parseModel(customElbowText(), "custom_elbow.yaml");
    try {
        formulations::makeFormulation(ok, "natural");
        FAIL() << "the natural formulation built a custom joint";
    } catch (const formulations::NotSupported& e) {
        EXPECT_NE(std::string(e.what()).find("joint 'elbow' is custom"), std::string::npos) << e.what();
    }
    const std::string bad = replaced(customElbowText(), "tendon_slack_length: 0.0535", "tendon_slack_length: 0.5");
    const model::ModelDescription d = model::parseModel(bad, "custom_elbow_bad.yaml");
    try {
        formulations::makeFormulation(d, "simbody");
        FAIL() << "a 0.5 m tendon on a path of about 0.2 m was accepted";
    } catch (const model::ModelError& e) {
        EXPECT_EQ(e.file(), "custom_elbow_bad.yaml");
        EXPECT_EQ(e.field(), "muscles[0].tendon_slack_length");
        EXPECT_GT(e.line(), 0);
    }
}
