// Forward simulations with the plugin: energy conservation of a passive muscle, the fatigue
// history against the standalone FatigueModel::advance, its (in)sensitivity to the integrator
// accuracy, and the force reduction by exactly RC.
#include "PluginTestModels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using fsim::FatigueMuscleSubsystem;
using fsim::FatigueState;
using fsim::MusclePath;
using fsim::test::makeMuscle;

namespace {

/// a(t) = 0.5 + 0.3 sin(0.3 t): a smoothly varying activation in [0.2, 0.8].
class SineActivation : public SimTK::Function {
public:
    double calcValue(const SimTK::Vector& x) const override { return value(x[0]); }
    double calcDerivative(const SimTK::Array_<int>& derivComponents,
                          const SimTK::Vector& x) const override {
        const int n = int(derivComponents.size());
        if (n == 0) return value(x[0]);
        // d^n/dt^n 0.3 sin(0.3 t) = 0.3 * 0.3^n * sin(0.3 t + n pi / 2)
        return 0.3 * std::pow(0.3, n) * std::sin(0.3 * x[0] + n * SimTK::Pi / 2);
    }
    int getArgumentSize() const override { return 1; }
    int getMaxDerivativeOrder() const override { return 10; }
    static double value(double t) { return 0.5 + 0.3 * std::sin(0.3 * t); }
};

/// A pendulum (pin about z at the Ground origin, link along +x, 1 kg at 0.4 m) in gravity, with
/// one muscle from Ground (0, 0.3, 0) to the link at (0.4, 0, 0), and optional joint damping.
struct PendulumModel {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    FatigueMuscleSubsystem muscles{system};
    SimTK::MobilizedBody::Pin link;
    int muscle = -1;

    PendulumModel(const fsim::MuscleParameters& mp, double damping) {
        SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, 9.81);
        const SimTK::Body::Rigid body(fsim::test::massAt(1.0, SimTK::Vec3(0.4, 0, 0), 0.005));
        link = SimTK::MobilizedBody::Pin(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
        if (damping > 0) SimTK::Force::MobilityLinearDamper(forces, link, SimTK::MobilizerUIndex(0), damping);
        muscle = muscles.addMuscle(mp, MusclePath(matter.Ground(), SimTK::Vec3(0, 0.3, 0), link,
                                                  SimTK::Vec3(0.4, 0, 0)));
    }
};

fsim::MuscleParameters holdingMuscle() {
    auto p = makeMuscle("holder", 120, 0.5);
    return p;
}

struct FatigueSample {
    double t;
    FatigueState M;
};

/// Simulate the pendulum held by a muscle under the sine activation to tEnd, returning the
/// fatigue state at the given report times.
std::vector<FatigueSample> simulateFatigue(double accuracy, const std::vector<double>& reportTimes) {
    PendulumModel model(holdingMuscle(), 2.0);
    model.muscles.setActivationFunction(model.muscle, new SineActivation);
    SimTK::State s = model.system.realizeTopology();
    SimTK::RungeKuttaMersonIntegrator integ(model.system);
    integ.setAccuracy(accuracy);
    integ.initialize(s);
    std::vector<FatigueSample> out;
    for (double t : reportTimes) {
        while (integ.getTime() < t) integ.stepTo(t);
        const SimTK::State& si = integ.getState();
        model.system.realize(si, SimTK::Stage::Dynamics);
        out.push_back({si.getTime(), model.muscles.getFatigueState(si, model.muscle)});
    }
    return out;
}

}  // namespace

// A passive muscle (a = 0) on a swinging pendulum: total energy = kinetic + gravity + passive
// elastic energy is conserved. With RK-Merson at accuracy 1e-9 the observed drift over 10 s is
// ~1e-8 J (local errors ~1e-9 of the state per step, a few thousand steps); 1e-6 J is a safe bound,
// while the passive energy itself swings by more than 0.1 J, so omitting calcPotentialEnergy or a
// wrong passive force (non-conservative pair) fails by 5 orders of magnitude.
TEST(PluginDynamics, PassiveMuscleOnPendulumConservesEnergy) {
    auto mp = makeMuscle("passive", 30, 0.45);
    PendulumModel model(mp, 0.0);
    SimTK::State s = model.system.realizeTopology();
    model.link.setOneQ(s, 0, 0.0);
    SimTK::RungeKuttaMersonIntegrator integ(model.system);
    integ.setAccuracy(1e-9);
    integ.initialize(s);
    model.system.realize(integ.getState(), SimTK::Stage::Dynamics);
    const double E0 = model.system.calcEnergy(integ.getState());
    double maxDrift = 0, minPassive = 1e300, maxPassive = -1e300;
    for (int k = 1; k <= 200; ++k) {
        while (integ.getTime() < 0.05 * k) integ.stepTo(0.05 * k);
        const SimTK::State& si = integ.getState();
        model.system.realize(si, SimTK::Stage::Dynamics);
        maxDrift = std::max(maxDrift, std::abs(model.system.calcEnergy(si) - E0));
        const double Ep = model.muscles.calcPassiveEnergy(si);
        EXPECT_NEAR(Ep, model.muscles.getHillMuscle(model.muscle).calcPassiveEnergy(
                            model.muscles.getPathLength(si, model.muscle)), 1e-15);
        EXPECT_EQ(model.muscles.getContractileForce(si, model.muscle), 0.0);
        minPassive = std::min(minPassive, Ep);
        maxPassive = std::max(maxPassive, Ep);
    }
    RecordProperty("energy_drift_J", std::to_string(maxDrift));
    std::printf("passive energy range %.4f J, max energy drift %.3e J\n", maxPassive - minPassive, maxDrift);
    EXPECT_GT(maxPassive - minPassive, 0.1) << "the test needs the passive element to matter";
    EXPECT_LT(maxDrift, 1e-6);
}

// Along a forward simulation, the plugin's fatigue state at the end of every internal step equals
// a standalone FatigueModel::advance fed, step by step, with the target load the plugin documents
// (FatigueMuscleSubsystem.h): TL_k = a_m RC(advance(M_{k-1}, a_m RC(M_{k-1}), h/2)) held over
// [t_{k-1}, t_k], a_m = a(t_{k-1} + h/2), h = t_k - t_{k-1}. The reference is built here from the
// activation function and the step times alone, not read back from the plugin.
TEST(PluginDynamics, FatigueHistoryEqualsStandaloneAdvance) {
    PendulumModel model(holdingMuscle(), 2.0);
    model.muscles.setActivationFunction(model.muscle, new SineActivation);
    SimTK::State s = model.system.realizeTopology();
    SimTK::RungeKuttaMersonIntegrator integ(model.system);
    integ.setAccuracy(1e-4);
    integ.setReturnEveryInternalStep(true);
    integ.initialize(s);
    const fsim::FatigueModel standalone(fsim::FatigueParameters{});
    FatigueState Mref;  // rest
    double tPrev = integ.getTime();
    EXPECT_EQ(model.muscles.getFatigueCommitTime(integ.getState(), model.muscle), tPrev)
        << "initialize() commits the initial fatigue state";
    int steps = 0;
    double maxErr = 0;
    while (integ.getTime() < 60.0) {
        integ.stepTo(60.0);
        const SimTK::State& si = integ.getState();
        const double t = si.getTime();
        model.system.realize(si, SimTK::Stage::Dynamics);
        const double dt = t - tPrev;
        const double aMid = SineActivation::value(tPrev + 0.5 * dt);
        const double TL = aMid * standalone.advance(Mref, aMid * Mref.residualCapacity(), 0.5 * dt)
                                     .residualCapacity();
        // The step committed at its start: (M_{k-1}, t_{k-1}).
        ASSERT_EQ(model.muscles.getFatigueCommitTime(si, model.muscle), tPrev) << "step " << steps;
        ASSERT_NEAR(model.muscles.getCommittedFatigueState(si, model.muscle).MF, Mref.MF, 1e-13);
        Mref = standalone.advance(Mref, TL, dt);
        const FatigueState& M = model.muscles.getFatigueState(si, model.muscle);
        EXPECT_NEAR(model.muscles.getTargetLoad(si, model.muscle), TL, 1e-14);
        maxErr = std::max({maxErr, std::abs(M.MA - Mref.MA), std::abs(M.MR - Mref.MR),
                           std::abs(M.MF - Mref.MF)});
        EXPECT_NEAR(M.MA + M.MR + M.MF, 1.0, 1e-14);
        tPrev = t;
        ++steps;
    }
    std::printf("%d internal steps, max |M - M_ref| = %.2e, final RC = %.4f\n", steps, maxErr,
                Mref.residualCapacity());
    EXPECT_LT(maxErr, 1e-13);
    EXPECT_GT(steps, 100);
    EXPECT_LT(Mref.residualCapacity(), 0.8) << "the muscle must fatigue for the test to mean much";
}

// Tightening the integrator accuracy tenfold (1e-3 -> 1e-4) changes the residual capacity history
// (M_F) by less than 5e-5, and both stay within 5e-5 of a fine standalone solution of the
// continuous problem (TL(t) = a(t) RC(t), dt = 1 ms); observed: ~1.6e-5 and ~1.2e-5 (printed).
// The step-size dependence is that of the midpoint rule for TL (second order in h, see
// FatigueMuscleSubsystem.h).
TEST(PluginDynamics, FatigueHistoryBarelyChangesWithTighterAccuracy) {
    std::vector<double> times;
    for (int k = 1; k <= 12; ++k) times.push_back(5.0 * k);
    const auto coarse = simulateFatigue(1e-3, times);
    const auto fine = simulateFatigue(1e-4, times);
    // Standalone fine reference.
    const fsim::FatigueModel model(fsim::FatigueParameters{});
    FatigueState M;
    const double dt = 1e-3;
    std::vector<FatigueState> ref;
    double t = 0;
    for (double tr : times) {
        while (t < tr - 1e-9) {
            const double TL = SineActivation::value(t + 0.5 * dt) * M.residualCapacity();
            M = model.advance(M, TL, dt);
            t += dt;
        }
        ref.push_back(M);
    }
    // RC = 1 - M_F is what scales the force; M_A and M_R separately only feed M_F.
    double dAccMF = 0, dRefMF = 0, dAccMA = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        ASSERT_NEAR(coarse[i].t, times[i], 1e-12);
        dAccMF = std::max(dAccMF, std::abs(coarse[i].M.MF - fine[i].M.MF));
        dRefMF = std::max({dRefMF, std::abs(coarse[i].M.MF - ref[i].MF), std::abs(fine[i].M.MF - ref[i].MF)});
        dAccMA = std::max({dAccMA, std::abs(coarse[i].M.MA - fine[i].M.MA), std::abs(fine[i].M.MA - ref[i].MA)});
    }
    std::printf("max |dM_F|: accuracy 1e-3 vs 1e-4 %.2e, vs fine reference %.2e; max |dM_A| %.2e; "
                "RC(60) = %.4f\n", dAccMF, dRefMF, dAccMA, fine.back().M.residualCapacity());
    EXPECT_LT(dAccMF, 5e-5);
    EXPECT_LT(dRefMF, 5e-5);
    // M_A relaxes to TL with time constant 1/(L_D + F) ~ 0.1 s, while TL is held over steps of
    // ~0.3 s during which a(t) changes by up to 0.09/s * 0.3 s: M_A between commits can be off by
    // about half that change (limit the step size if M_A itself matters to you).
    EXPECT_LT(dAccMA, 2e-2);
    EXPECT_LT(fine.back().M.residualCapacity(), 0.8);
}

// An isometric muscle (Ground to a welded body) under constant activation: at every report time
// F_CE = a RC F^_CE with F^_CE that of an unfatigued standalone HillMuscle, so F_CE(t) / F_CE(0) =
// RC(t) exactly, and the force applied to the body is the tension along the path.
TEST(PluginDynamics, FatiguingMuscleLosesForceByExactlyRC) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    FatigueMuscleSubsystem muscles(system);
    const SimTK::Body::Rigid body(fsim::test::massAt(1.0, SimTK::Vec3(0), 0.01));
    SimTK::MobilizedBody::Weld weld(matter.Ground(), SimTK::Transform(SimTK::Vec3(0.3, -0.1, 0)), body,
                                    SimTK::Transform());
    SimTK::MobilizedBody::Pin spinner(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    const auto mp = makeMuscle("isometric", 500, 0.3);
    const int m = muscles.addMuscle(mp, MusclePath(matter.Ground(), SimTK::Vec3(0), weld, SimTK::Vec3(0)));
    SimTK::State s = system.realizeTopology();
    const double a = 0.8;
    muscles.setActivation(s, m, a);
    spinner.setOneU(s, 0, 1.0);
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setMaximumStepSize(0.5);
    integ.initialize(s);
    system.realize(integ.getState(), SimTK::Stage::Dynamics);
    const double L = std::sqrt(0.3 * 0.3 + 0.1 * 0.1);
    const fsim::HillMuscle fresh(mp);
    const auto fs = fresh.calcForceState(L, 0.0);
    const double F0 = muscles.getContractileForce(integ.getState(), m);
    EXPECT_NEAR(F0, a * fs.maxContractileForce, 1e-12 * F0);
    const SimTK::Vec3 e_G = SimTK::Vec3(0.3, -0.1, 0) / L;  // origin -> insertion
    double rcEnd = 1;
    for (int k = 1; k <= 20; ++k) {
        while (integ.getTime() < 5.0 * k) integ.stepTo(5.0 * k);
        const SimTK::State& si = integ.getState();
        system.realize(si, SimTK::Stage::Dynamics);
        const double RC = muscles.getResidualCapacity(si, m);
        const double FCE = muscles.getContractileForce(si, m);
        EXPECT_NEAR(FCE / F0, RC, 1e-14) << "t = " << si.getTime();
        EXPECT_NEAR(muscles.getTension(si, m), fs.passiveForce + a * RC * fs.maxContractileForce, 1e-11);
        EXPECT_NEAR(muscles.getStress(si, m), FCE / fresh.getPCSA(), 1e-6);
        const SimTK::SpatialVec& F_B = system.getRigidBodyForces(si, SimTK::Stage::Dynamics)[weld.getMobilizedBodyIndex()];
        EXPECT_NEAR((F_B[1] + muscles.getTension(si, m) * e_G).norm(), 0.0, 1e-11);
        rcEnd = RC;
    }
    std::printf("RC after 100 s at a = 0.8: %.4f\n", rcEnd);
    EXPECT_LT(rcEnd, 0.7) << "the muscle must fatigue for the test to mean much";
}

// Changing the activation between steps on a state realized to Dynamics commits the fatigue
// reached so far, so the history equals the standalone advance split exactly at the switch.
TEST(PluginDynamics, ActivationChangeMidSimulationSplitsTheFatigueHistoryExactly) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    FatigueMuscleSubsystem muscles(system);
    const SimTK::Body::Rigid body(fsim::test::massAt(1.0, SimTK::Vec3(0), 0.01));
    SimTK::MobilizedBody::Pin spinner(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    const int m = muscles.addMuscle(makeMuscle("switched", 500, 0.3),
                                    MusclePath(matter.Ground(), SimTK::Vec3(0), matter.Ground(), SimTK::Vec3(0.3, 0, 0)));
    SimTK::State s = system.realizeTopology();
    muscles.setActivation(s, m, 0.9);
    spinner.setOneU(s, 0, 1.0);
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setMaximumStepSize(0.7);
    integ.initialize(s);
    while (integ.getTime() < 20.0) integ.stepTo(20.0);
    SimTK::State s20 = integ.getState();
    system.realize(s20, SimTK::Stage::Dynamics);
    const FatigueState M20 = muscles.getFatigueState(s20, m);
    muscles.setActivation(s20, m, 0.2);
    EXPECT_EQ(muscles.getFatigueCommitTime(s20, m), 20.0);
    EXPECT_EQ(muscles.getCommittedFatigueState(s20, m).MF, M20.MF);
    integ.initialize(s20);
    while (integ.getTime() < 40.0) integ.stepTo(40.0);
    system.realize(integ.getState(), SimTK::Stage::Dynamics);
    // Constant activation and an isometric muscle: the only step dependence left is the RC
    // predictor inside TL (second order, tiny); compare with 1 ms standalone steps.
    const fsim::FatigueModel standalone(fsim::FatigueParameters{});
    FatigueState M;
    for (int k = 0; k < 40000; ++k) {
        const double a = k < 20000 ? 0.9 : 0.2;
        const double TLp = a * M.residualCapacity();
        const double TL = a * standalone.advance(M, TLp, 0.5e-3).residualCapacity();
        M = standalone.advance(M, TL, 1e-3);
    }
    const FatigueState& Ms = muscles.getFatigueState(integ.getState(), m);
    std::printf("M_F(40) plugin %.8f standalone %.8f\n", Ms.MF, M.MF);
    EXPECT_NEAR(Ms.MF, M.MF, 2e-5);
    EXPECT_NEAR(Ms.MA, M.MA, 2e-4);
    EXPECT_GT(M20.MF, 0.15);
}
