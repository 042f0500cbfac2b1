// OpenSim's static-optimization conventions (IdaOptions::opensimStaticOptimization) in both
// formulations, on the one-muscle elbow (model/models/elbow.yaml, the elbow driver bounded to
// +-eps): each frame's activation has the closed form of one muscle on one joint,
//   with the conventions   a = (tau0 + r F_PE) / (r RC F^_CE),   F^_CE = F0 fL fV cos(alpha),
//   the paper's default    a =  tau0           / (r RC F^_CE),
// tau0 the elbow effort the motion needs with the muscle at activation 0 (passive force acting),
// r the moment arm; both within the driver's slack eps / (r RC F^_CE). The frames are at the
// times asked for, unevenly spaced.
#include "formulations/FormulationFactory.h"
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace fsim;
using namespace fsim::formulations;

namespace {

struct Frame {
    double t, a, Fhat, FPE, RC, force, FCE;
};

std::vector<Frame> run(Formulation& f, IdaOptions o) {
    std::vector<Frame> out;
    f.runStaticOptimization(o, [&](const IdaFrame& fr) {
        EXPECT_EQ(fr.status, FrameStatus::Solved) << fr.time;
        const MuscleSample& m = fr.muscles.at(0);
        out.push_back({fr.time, m.activation, m.maxContractileForce, m.passiveForce, m.residualCapacity(), m.force,
                       m.contractileForce});
        return true;
    });
    return out;
}

}  // namespace

class OpensimSo : public ::testing::TestWithParam<const char*> {};

TEST_P(OpensimSo, OneMuscleClosedFormWithoutThePassiveForce) {
    model::ModelDescription desc = model::loadModelFile(std::string(FSIM_SOURCE_DIR) + "/model/models/elbow.yaml");
    // The elbow from 10 to 130 deg, the flexor stretched at the extended end.
    model::Driver& elbowDriver = desc.drivers.at(1);
    ASSERT_EQ(elbowDriver.joint, "elbow");
    elbowDriver.eps = 1e-6;  // N m: a tight slack for the closed form
    const double eps = elbowDriver.eps;
    // Longer fibres (a shorter tendon): the passive force acts over much of the range.
    desc.muscles.at(0).parameters.tendonSlackLength -= 0.015;
    elbowDriver.angle = model::TimeFunction::sinusoid(70.0 * M_PI / 180, 60.0 * M_PI / 180, 0.25, 0.0);
    desc.loads.at(0).force = {0, -20, 0};  // a hand load the flexor can hold over the whole range
    auto f = makeFormulation(desc, GetParam());
    IdaOptions o = IdaOptions::fromAnalysis(desc.analysis);
    o.untilFailure = false;
    o.frameTimes = {0.0, 0.3, 0.35, 1.0, 1.7, 2.2, 2.9, 3.0, 3.95};
    o.opensimStaticOptimization = true;
    const std::vector<Frame> so = run(*f, o);
    o.opensimStaticOptimization = false;
    o.cost = model::Cost::A2;  // the same cost, only the passive term differs
    const std::vector<Frame> paper = run(*f, o);
    ASSERT_EQ(so.size(), o.frameTimes.size());
    ASSERT_EQ(paper.size(), o.frameTimes.size());

    const int elbow = 1;  // coordinateLayout: shoulder, elbow
    double largestPassive = 0, worst = 0;
    for (std::size_t k = 0; k < so.size(); ++k) {
        const double t = o.frameTimes[k];
        EXPECT_DOUBLE_EQ(so[k].t, t);
        EXPECT_DOUBLE_EQ(paper[k].t, t);
        const double tau0 = f->calcInverseDynamics(t, {0.0}).driverEfforts.at(elbow);
        f->setDrivenState(t);
        const double r = f->calcMomentArm(0, elbow);
        for (const auto* x : {&so[k], &paper[k]}) {
            const bool conventions = x == &so[k];
            const double capacity = r * x->RC * x->Fhat;
            const double expected = std::clamp((tau0 + (conventions ? r * x->FPE : 0.0)) / capacity, 0.0, 1.0);
            EXPECT_NEAR(x->a, expected, eps / std::fabs(capacity) + 1e-9)
                << GetParam() << " t = " << t << (conventions ? " opensim-so" : " paper");
            EXPECT_NEAR(x->force, x->FCE + (conventions ? 0.0 : x->FPE), 1e-9 * (1 + x->FPE));
            worst = std::max(worst, std::fabs(x->a - expected) * std::fabs(capacity));
        }
        largestPassive = std::max(largestPassive, std::fabs(r) * so[k].FPE);
    }
    // The check means something: the passive term r F_PE that tells the two apart is far larger
    // than the slack eps both answers are checked to.
    EXPECT_GT(largestPassive, 20 * eps);
    std::printf("%s: one-muscle closed form within %.2e N m (eps %.0e N m); largest r F_PE %.3f N m\n", GetParam(),
                worst, eps, largestPassive);
}

TEST_P(OpensimSo, ActivationBoundsAreTheMuscleControls) {
    model::ModelDescription desc = model::loadModelFile(std::string(FSIM_SOURCE_DIR) + "/model/models/elbow.yaml");
    desc.muscles.at(0).minControl = 0.6;
    desc.drivers.at(1).boundedEffort = false;  // the elbow driver takes up what 0.6 over-does
    auto f = makeFormulation(desc, GetParam());
    IdaOptions o = IdaOptions::fromAnalysis(desc.analysis);
    o.untilFailure = false;
    o.frameTimes = {0.0, 1.0, 2.0};
    o.opensimStaticOptimization = true;
    int frames = 0;
    f->runStaticOptimization(o, [&](const IdaFrame& fr) {
        ++frames;
        // With a free elbow effort the cheapest activation is the lowest allowed: min_control.
        EXPECT_EQ(fr.status, FrameStatus::Solved);
        EXPECT_NEAR(fr.muscles[0].activation, 0.6, 1e-8) << fr.time;
        return true;
    });
    EXPECT_EQ(frames, 3);
}

INSTANTIATE_TEST_SUITE_P(Formulations, OpensimSo, ::testing::Values("natural", "simbody"));
