// The plugin as a user meets it: errors that reach the caller with their exact messages (an
// activation leaving [0, 1] during an integration, unrealized and foreign states, an impossible
// tendon slack length, the once-per-muscle fibre-length warning), Simbody's handle conventions,
// and the optional first-order activation dynamics against its closed-form exponential response.
#include "MessageOf.h"
#include "PluginTestModels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using fsim::FatigueMuscleSubsystem;
using fsim::MuscleIndex;
using fsim::test::PendulumModel;

namespace {

/// a(t) = 0.5 before t = 5 s and 1.2 (outside [0, 1]) from then on.
class LeavesUnitRangeAtFive : public SimTK::Function {
public:
    double calcValue(const SimTK::Vector& x) const override { return x[0] < 5.0 ? 0.5 : 1.2; }
    double calcDerivative(const SimTK::Array_<int>&, const SimTK::Vector&) const override { return 0; }
    int getArgumentSize() const override { return 1; }
    int getMaxDerivativeOrder() const override { return 10; }
};

using fsim::test::messageOf;

}  // namespace

TEST(PluginUsage, ActivationFunctionLeavingUnitRangeDuringIntegrationNamesMuscleTimeAndValue) {
    PendulumModel model(fsim::test::holdingMuscle(), 2.0);
    model.muscles.setActivationFunction(model.muscle, new LeavesUnitRangeAtFive);
    SimTK::State s = model.system.realizeTopology();
    SimTK::RungeKuttaMersonIntegrator integ(model.system);
    SimTK::TimeStepper ts(model.system, integ);
    ts.initialize(s);
    const std::string msg = messageOf<std::runtime_error>([&] { model.muscles.stepTo(ts, 10.0); });
    EXPECT_NE(msg.find("FatigueMuscleSubsystem: muscle 'holder': activation function at t = 5"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find(" s must lie in [0, 1], got 1.2 (the integrator stopped: "), std::string::npos) << msg;
    EXPECT_EQ(
        model.muscles.getLastError().rfind("FatigueMuscleSubsystem: muscle 'holder': activation function at t = 5", 0),
        0u);
}

TEST(PluginUsage, QueriesOnUnrealizedOrForeignStatesNameMethodAndStage) {
    PendulumModel model(fsim::test::holdingMuscle(), 2.0);
    PendulumModel other(fsim::test::holdingMuscle(), 2.0);
    SimTK::State s = model.system.realizeTopology();
    const SimTK::State foreign = other.system.realizeTopology();
    model.system.realize(s, SimTK::Stage::Time);
    EXPECT_EQ(messageOf<std::logic_error>([&] { model.muscles.getTension(s, model.muscle); }),
              "FatigueMuscleSubsystem::getTension: the State is realized only to Stage::Time; getTension "
              "needs Stage::Dynamics (call system.realize(state, SimTK::Stage::Dynamics) first)");
    const std::string foreignMsg =
        "FatigueMuscleSubsystem::getPathLength: the State was not made by this "
        "subsystem's MultibodySystem (use the State its realizeTopology() "
        "returned, or a copy of it)";
    EXPECT_EQ(messageOf<std::logic_error>([&] { model.muscles.getPathLength(SimTK::State(), model.muscle); }),
              foreignMsg);
    EXPECT_EQ(messageOf<std::logic_error>([&] { model.muscles.getPathLength(foreign, model.muscle); }), foreignMsg);
    EXPECT_EQ(messageOf<std::out_of_range>([&] { model.muscles.getPathLength(s, 3); }),
              "FatigueMuscleSubsystem: muscle index 3 out of range (there are 1 muscles)");
}

// The path runs from (0, 0.3, 0) to (0.4, 0, 0) at q = 0: 0.5 m long, shorter than the slack.
TEST(PluginUsage, TendonSlackLongerThanThePathIsAnErrorNamingPathAndSlack) {
    auto mp = fsim::test::holdingMuscle();
    mp.tendonSlackLength = 0.6;
    PendulumModel model(mp, 2.0);
    SimTK::State s = model.system.realizeTopology();
    const std::string msg = messageOf<std::invalid_argument>([&] { model.system.realize(s, SimTK::Stage::Position); });
    EXPECT_EQ(
        msg,
        "FatigueMuscleSubsystem: muscle 'holder': the fibre length along the tendon L - l_s is -0.1 m <= 0 at t = 0 s: "
        "path length 0.5 m, tendon slack length 0.6 m (the tendon slack length must be shorter "
        "than the muscle-tendon path)");
}

TEST(PluginUsage, FibreLengthOutsideTheHillRangeWarnsOncePerMuscle) {
    auto mp = fsim::test::holdingMuscle();
    mp.optimalFiberLength = 2.0;  // l~ = 0.5 m / 2 m = 0.25
    PendulumModel model(mp, 2.0);
    SimTK::State s = model.system.realizeTopology();
    testing::internal::CaptureStderr();
    model.system.realize(s, SimTK::Stage::Position);
    model.link.setOneQ(s, 0, 0.1);
    model.system.realize(s, SimTK::Stage::Position);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(err,
              "FatigueMuscleSubsystem: warning: muscle 'holder': normalized fibre length l~ = 0.25 at "
              "t = 0 s is outside [0.5, 1.7], where the Hill curves describe a muscle (path length 0.5 "
              "m, tendon slack length 0 m); warned once per muscle\n");
}

TEST(PluginUsage, HandleFollowsSimbodyConventions) {
    FatigueMuscleSubsystem empty;
    EXPECT_TRUE(empty.isEmptyHandle());
    PendulumModel model(fsim::test::holdingMuscle(), 2.0);
    const MuscleIndex m = model.muscle;
    EXPECT_TRUE(m.isValid());
    EXPECT_EQ(int(m), 0);
    EXPECT_EQ(&model.muscles.getMultibodySystem(), &model.system);
    const SimTK::Subsystem& asSubsystem = model.system.getSubsystem(model.muscles.getMySubsystemIndex());
    EXPECT_TRUE(FatigueMuscleSubsystem::isInstanceOf(asSubsystem));
    EXPECT_FALSE(FatigueMuscleSubsystem::isInstanceOf(model.forces));
    EXPECT_EQ(&FatigueMuscleSubsystem::downcast(asSubsystem).getMuscleName(m), &model.muscles.getMuscleName(m));
    EXPECT_EQ(messageOf<std::invalid_argument>([&] { FatigueMuscleSubsystem::downcast(model.forces); }),
              "FatigueMuscleSubsystem::downcast: the subsystem is not a FatigueMuscleSubsystem");
    empty = model.muscles;
    EXPECT_FALSE(empty.isEmptyHandle());
    EXPECT_EQ(empty.findMuscleIndex("holder"), m);
}

// Excitation 0 -> 1 at t = 0 from a = 0: a(t) = 1 - e^{-t/0.01}; back to 0 at t = 0.1:
// a(t) = a(0.1) e^{-(t - 0.1)/0.04}. RK-Merson at 1e-9 resolves the exponentials to ~1e-8;
// 1e-6 leaves room. The contractile force rises with a (F_CE = a RC F^_CE), not in a step.
// An Integrator's first stepTo after initialize returns StartOfContinuousInterval without
// advancing, so each report time is stepped to until the integrator is there.
static void stepUntil(SimTK::Integrator& integ, double t) {
    while (integ.getTime() < t) integ.stepTo(t);
}

TEST(PluginUsage, ActivationDynamicsFollowTheClosedFormExponentials) {
    PendulumModel model(fsim::test::holdingMuscle(), 2.0);
    EXPECT_FALSE(model.muscles.hasActivationDynamics(model.muscle));
    model.muscles.setActivationDynamics(model.muscle, true);
    SimTK::State s = model.system.realizeTopology();
    model.muscles.setExcitation(s, model.muscle, 1.0);
    EXPECT_EQ(model.muscles.getActivation(s, model.muscle), 0.0);
    SimTK::RungeKuttaMersonIntegrator integ(model.system);
    integ.setAccuracy(1e-9);
    integ.initialize(s);
    for (double t : {0.005, 0.01, 0.03, 0.1}) {
        stepUntil(integ, t);
        const SimTK::State& si = integ.getState();
        model.system.realize(si, SimTK::Stage::Dynamics);
        EXPECT_NEAR(model.muscles.getActivation(si, model.muscle), 1 - std::exp(-t / 0.01), 1e-6) << t;
        EXPECT_NEAR(model.muscles.getContractileForce(si, model.muscle),
                    model.muscles.getActivation(si, model.muscle) *
                        model.muscles.getResidualCapacity(si, model.muscle) *
                        model.muscles.getMaxContractileForce(si, model.muscle),
                    1e-9);
    }
    const double a1 = model.muscles.getActivation(integ.getState(), model.muscle);
    SimTK::State s1 = integ.getState();
    model.muscles.setExcitation(s1, model.muscle, 0.0);
    integ.reinitialize(SimTK::Stage::Dynamics, false);
    integ.initialize(s1);
    for (double t : {0.12, 0.14, 0.2}) {
        stepUntil(integ, t);
        EXPECT_NEAR(model.muscles.getActivation(integ.getState(), model.muscle), a1 * std::exp(-(t - 0.1) / 0.04), 1e-6)
            << t;
    }
}
