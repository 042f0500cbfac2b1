// Forward dynamics of the elbow arm (examples/elbow/elbow.yaml: shoulder and elbow free, the
// passive flexor and the 100 N hand load; drivers ignored) in both formulations, each with its
// own error-controlled integrator (natural: Dormand-Prince 5(4) with projections; Simbody:
// Runge-Kutta-Fehlberg 5(4)), over its first second, at the accuracies the benchmark times.
// The arm swings through large angles, so this compares two independent integrations of a
// sensitive motion, not one code with itself.
#include "formulations/FormulationFactory.h"
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace fsim;
using Trajectory = std::vector<formulations::Sample>;

Trajectory run(const model::ModelDescription& desc, const std::string& name, double accuracy) {
    auto f = formulations::makeFormulation(desc, name);
    formulations::SimulationOptions o;
    o.duration = 1.0;
    o.outputInterval = 0.01;
    o.accuracy = accuracy;
    Trajectory tr;
    f->simulate(o, [&](const formulations::Sample& s) {
        tr.push_back(s);
        return true;
    });
    EXPECT_EQ(tr.size(), 101u) << name;
    return tr;
}

double largestDifference(const Trajectory& a, const Trajectory& b) {
    double d = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        for (std::size_t k = 0; k < std::min(a[i].q.size(), b[i].q.size()); ++k)
            d = std::max(d, std::fabs(a[i].q[k] - b[i].q[k]));
    return d;
}

double largestMotion(const Trajectory& a) {
    double d = 0;
    for (const auto& s : a)
        for (std::size_t k = 0; k < s.q.size(); ++k) d = std::max(d, std::fabs(s.q[k] - a.front().q[k]));
    return d;
}

}  // namespace

// Coordinates over the first second. The accuracy bounds each step's local error; the swing
// amplifies it: measured, against a run 100x tighter, 4.5e-6 (natural) and 9.4e-6 rad (Simbody)
// at 1e-8, 1.4e-4 and 1.1e-4 at 1e-6. Tolerances: the formulations agree within 3e-5 rad at 1e-8
// (measured 1.2e-5) and 5e-4 at 1e-6 (2.3e-4), and their runs at 1e-10 within 3e-7 (9.2e-8):
// both converge to one answer. Each formulation's error shrinks by more than 10 from 1e-6 to 1e-8.
TEST(FdaBothFormulations, ElbowCoordinatesAgreeAtBothAccuracies) {
    const model::ModelDescription desc =
        model::loadModelFile(std::string(FSIM_SOURCE_DIR) + "/examples/elbow/elbow.yaml");
    const Trajectory n6 = run(desc, "natural", 1e-6), s6 = run(desc, "simbody", 1e-6);
    const Trajectory n8 = run(desc, "natural", 1e-8), s8 = run(desc, "simbody", 1e-8);
    const Trajectory n10 = run(desc, "natural", 1e-10), s10 = run(desc, "simbody", 1e-10);
    EXPECT_GT(largestMotion(n10), 1.0);  // it really swings (rad)
    const double d6 = largestDifference(n6, s6), d8 = largestDifference(n8, s8), d10 = largestDifference(n10, s10);
    std::printf("[ measured ] natural vs simbody: %.2e rad at 1e-6, %.2e at 1e-8, %.2e at 1e-10\n", d6, d8, d10);
    EXPECT_LT(d6, 5e-4);
    EXPECT_LT(d8, 3e-5);
    EXPECT_LT(d10, 3e-7);
    const double en6 = largestDifference(n6, n10), en8 = largestDifference(n8, n10);
    const double es6 = largestDifference(s6, s10), es8 = largestDifference(s8, s10);
    std::printf("[ measured ] against 1e-10: natural %.2e (1e-6), %.2e (1e-8); simbody %.2e, %.2e\n", en6, en8, es6,
                es8);
    EXPECT_GT(en6 / en8, 10.0);
    EXPECT_GT(es6 / es8, 10.0);
    // The constraints of the natural coordinates hold at every sample (projected at 1e-9).
    for (const auto& s : n6) EXPECT_LT(s.constraintError, 1e-8) << s.time;
}

// An active, fatiguing flexor (a = 0.3 constant from t = 0), accuracy 1e-8: after 1 s (M_A ~ 0.3,
// M_F ~ 4.3e-3) both formulations' M_A agree within 1e-8 (measured 4.4e-9: the natural formulation
// integrates it with the motion under the step's error control, the plugin in closed form under
// its coupled target load solved to its own tolerance) and M_F, which sets the force, within 1e-10
// (measured 3e-12); the arm's coordinates within 3e-5 rad (measured 8.4e-7).
TEST(FdaBothFormulations, ActiveElbowFatigueAgrees) {
    model::ModelDescription desc = model::loadModelFile(std::string(FSIM_SOURCE_DIR) + "/examples/elbow/elbow.yaml");
    desc.muscles[0].activation = model::TimeFunction::constant(0.3);
    const Trajectory n = run(desc, "natural", 1e-8), s = run(desc, "simbody", 1e-8);
    ASSERT_FALSE(n.empty());
    ASSERT_FALSE(s.empty());
    const FatigueState& a = n.back().muscles[0].fatigue;
    const FatigueState& b = s.back().muscles[0].fatigue;
    std::printf("[ measured ] t = 1 s: natural MA %.12f MF %.12f, simbody MA %.12f MF %.12f; |dq| %.2e rad\n", a.MA,
                a.MF, b.MA, b.MF, largestDifference(n, s));
    EXPECT_GT(a.MA, 0.1);
    EXPECT_NEAR(a.MA, b.MA, 1e-8);
    EXPECT_NEAR(a.MF, b.MF, 1e-10);
    EXPECT_LT(largestDifference(n, s), 3e-5);
}
