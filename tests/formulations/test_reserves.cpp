// Coordinate actuators (reserves) in both formulations' static optimization, on the one-muscle
// elbow (model/models/elbow.yaml) with a reserve of optimal force F on the elbow. Under OpenSim's
// conventions the frame solves
//   min a^p + u^p   s.t.   k a + F u = T,   k = r RC F^_CE,   T = tau0 + r F_PE
// (tau0 the elbow effort of the motion with the muscle at activation 0, r the moment arm), up to
// the elbow driver's slack eps. The KKT conditions p a^(p-1) = lambda k, p u^(p-1) = lambda F give,
// for T > 0, u / a = (F / k)^(1/(p-1)) and a = T / (k + F (F/k)^(1/(p-1))): for p = 2,
// a = T k / (k^2 + F^2), u = T F / (k^2 + F^2). With the control bounded, u = max_control and
// a = (T - F max_control) / k where the unbounded u would exceed it. Under the paper's default
// cost sum sigma^3 (passive force kept, T = tau0) the terms are w_m a^3 + w_r u^3 with
// w_m = (RC F^_CE / PCSA)^3 and w_r = sigma_max^3 (IdaActuators.h), so (u / a)^2 = w_m F / (w_r k).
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

constexpr double kEps = 1e-9;      // N m: the elbow driver's slack, tight for the closed form
constexpr double kReserve = 10.0;  // N m: comparable with k (about 15 N m here), so the split is even

model::ModelDescription elbowWithReserve(double maxControl) {
    model::ModelDescription desc = model::loadModelFile(std::string(FSIM_SOURCE_DIR) + "/model/models/elbow.yaml");
    model::Driver& elbow = desc.drivers.at(1);
    EXPECT_EQ(elbow.joint, "elbow");
    elbow.eps = kEps;
    elbow.angle = model::TimeFunction::sinusoid(70.0 * M_PI / 180, 50.0 * M_PI / 180, 0.25, 0.0);
    model::CoordinateActuator a;
    a.name = "elbow_reserve";
    a.jointIndex = desc.findJoint("elbow");
    a.coordinate = 0;
    a.optimalForce = kReserve;
    a.maxControl = maxControl;
    a.minControl = -maxControl;
    desc.actuators.push_back(a);
    return desc;
}

struct Split {
    double a, u;
};

/// The closed form above (T > 0), with the control bound `umax` applied; wRatio = w_m / w_r.
Split expected(double T, double k, double p, double umax, double wRatio) {
    if (T <= 0) return {0.0, std::max(-umax, T / kReserve)};
    const double rho = std::pow(wRatio * kReserve / k, 1.0 / (p - 1));
    Split s{T / (k + kReserve * rho), 0};
    s.u = rho * s.a;
    if (s.u > umax) s = {(T - kReserve * umax) / k, umax};
    return s;
}

/// Runs frames `times` and checks each against expected(); returns how many had the bound active.
/// p = 0: the paper's default cost sum sigma^3 instead of OpenSim's sum a^p.
int checkFrames(Formulation& f, double p, double umax, const std::vector<double>& times) {
    IdaOptions o = IdaOptions::fromAnalysis(f.description().analysis);
    o.untilFailure = false;
    o.frameTimes = times;
    const bool sigma3 = p == 0;
    o.opensimStaticOptimization = !sigma3;
    o.cost = model::Cost::Sigma3;
    if (sigma3) p = 3;
    o.activationExponent = p;
    o.solver.tolerance = 1e-11;  // tighter than the default 1e-8, so the comparison is with the closed form
    const int elbow = 1;         // coordinateLayout: shoulder, elbow
    int active = 0, frames = 0;
    double worst = 0;
    f.runStaticOptimization(o, [&](const IdaFrame& fr) {
        ++frames;
        EXPECT_EQ(fr.status, FrameStatus::Solved) << fr.time;
        const MuscleSample& m = fr.muscles.at(0);
        EXPECT_EQ(fr.actuators.size(), 1u);
        const double tau0 = f.calcInverseDynamics(fr.time, {0.0}).driverEfforts.at(elbow);
        f.setDrivenState(fr.time);
        const double r = f.calcMomentArm(0, elbow);
        const double k = r * m.residualCapacity() * m.maxContractileForce;
        const double T = tau0 + (sigma3 ? 0.0 : r * m.passiveForce);
        // w_m / w_r = (RC F^ / PCSA)^3 / sigma^3 = (RC F^ / F0)^3, PCSA = F0 / sigma (one muscle).
        const double F0 = f.description().muscles.at(0).parameters.maxIsometricForce;
        const double wRatio = sigma3 ? std::pow(m.residualCapacity() * m.maxContractileForce / F0, 3) : 1.0;
        const Split s = expected(T, k, p, umax, wRatio);
        EXPECT_LT(s.a, 1.0) << "the closed form assumes the activation below its bound";
        if (s.u == umax) ++active;
        // The slack eps moves T by at most eps: a by eps / k, u by eps / F; 1e-8 for Ipopt's and the
        // polisher's tolerance on a problem of unit scale.
        EXPECT_NEAR(m.activation, s.a, kEps / std::fabs(k) + 1e-8) << f.name() << " p " << p << " t " << fr.time;
        EXPECT_NEAR(fr.actuators[0].control, s.u, kEps / kReserve + 1e-8) << f.name() << " p " << p << " t " << fr.time;
        EXPECT_NEAR(fr.actuators[0].force, kReserve * fr.actuators[0].control, 1e-12);
        worst = std::max({worst, std::fabs(m.activation - s.a), std::fabs(fr.actuators[0].control - s.u)});
        return true;
    });
    EXPECT_EQ(frames, static_cast<int>(times.size()));
    std::printf(
        "%s %s p = %g, max_control %g: muscle/reserve split within %.2e of the KKT closed form, %d frames "
        "with the bound active\n",
        f.name().c_str(), sigma3 ? "sum sigma^p," : "OpenSim sum a^p,", p, umax, worst, active);
    return active;
}

const std::vector<double> kTimes = {0.0, 0.4, 0.9, 1.3, 2.0, 2.6, 3.1, 3.7};

}  // namespace

class Reserves : public ::testing::TestWithParam<const char*> {};

TEST_P(Reserves, MuscleAndReserveSplitAsTheKktConditionsSay) {
    auto f = makeFormulation(elbowWithReserve(HUGE_VAL), GetParam());
    for (double p : {2.0, 4.0}) EXPECT_EQ(checkFrames(*f, p, HUGE_VAL, kTimes), 0);
    EXPECT_EQ(checkFrames(*f, 0.0, HUGE_VAL, kTimes), 0);  // sum sigma^3, the paper's default
}

TEST_P(Reserves, ReserveAtItsControlBound) {
    const double umax = 0.12;  // 1.2 N m: below what the reserve takes unbounded on most frames
    auto f = makeFormulation(elbowWithReserve(umax), GetParam());
    EXPECT_GE(checkFrames(*f, 2.0, umax, kTimes), 3);
}

TEST_P(Reserves, ActuatedDriverIsBoundedByItsEps) {
    // The shoulder: no muscle spans it, so its driver is free; a reserve on it takes the whole
    // shoulder moment and the driver only its slack eps.
    model::ModelDescription desc = elbowWithReserve(HUGE_VAL);
    ASSERT_FALSE(desc.drivers.at(0).boundedEffort);
    model::CoordinateActuator s;
    s.name = "shoulder_reserve";
    s.jointIndex = desc.drivers.at(0).jointIndex;
    s.optimalForce = 100;
    desc.actuators.push_back(s);
    auto f = makeFormulation(desc, GetParam());
    IdaOptions o = IdaOptions::fromAnalysis(desc.analysis);
    o.untilFailure = false;
    o.frameTimes = {0.0, 1.0, 2.0};
    o.opensimStaticOptimization = true;
    f->runStaticOptimization(o, [&](const IdaFrame& fr) {
        EXPECT_EQ(fr.status, FrameStatus::Solved);
        const double id = f->calcInverseDynamics(fr.time, {fr.muscles[0].activation}).driverEfforts.at(0);
        EXPECT_LE(std::fabs(fr.driverEfforts.at(0)), desc.drivers[0].eps + 1e-12);
        // tau_ID (with the solved activation) = reserve + driver effort.
        EXPECT_NEAR(fr.actuators.at(1).force + fr.driverEfforts.at(0), id, 1e-7) << fr.time;
        EXPECT_GT(std::fabs(id), 100 * desc.drivers[0].eps) << "the check means something";
        return true;
    });
}

INSTANTIATE_TEST_SUITE_P(Formulations, Reserves, ::testing::Values("natural", "simbody"));
