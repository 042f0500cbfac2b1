// Natural-coordinate Formulation: inverse dynamics of a driven pendulum against Newton's laws,
// the errors for what it cannot do, and a passive forward simulation against energy
// conservation and the closed-form period.
#include "TestSupport.h"

#include <gtest/gtest.h>

#include "natural_coords/Forces.h"

#include <cstdio>
#include <stdexcept>

using namespace vn_test;
using fsim::formulations::FrameStatus;
using fsim::formulations::makeNaturalFormulation;
using fsim::formulations::RunStatus;

namespace {
ModelDescription drivenPendulum() {
    ModelDescription d = load("simple_pendulum");
    fsim::model::Driver dr;
    dr.name = "swing";
    dr.joint = "hinge";
    dr.jointIndex = 0;
    dr.coordinate = 0;
    dr.angle = fsim::model::TimeFunction::sinusoid(0.3, 0.8, 0.7, 0.4);
    d.drivers.push_back(dr);
    return d;
}
}  // namespace

// Driven compound pendulum (m = 1 kg, COM at l = 1 m, I_G = 0.001 kg m^2 about z):
// effort tau = I_O theta'' + m g l sin(theta), I_O = I_G + m l^2, and the hinge reaction on the
// bob is F = m a_G - m g with a_G = l theta'' (cos, sin) + l theta'^2 (-sin, cos); no reaction
// moment (planar motion of a body with principal axes along the hinge). Tolerance 1e-9
// (N, N m): the minimum-norm multiplier solve is refined to round-off; theta'' of the driven
// motion is the driver's own.
TEST(NaturalDynamics, DrivenPendulumEffortAndReactionFromNewton) {
    const ModelDescription desc = drivenPendulum();
    auto f = makeNaturalFormulation(desc);
    const double m = 1.0, l = 1.0, IO = 0.001 + 1.0, g = 9.80665;
    const auto& th = desc.drivers[0].angle;
    for (double t : {0.0, 0.3, 0.77, 1.5, 2.9}) {
        const auto s = f->calcInverseDynamics(t, {});
        const double q = th.evaluate(t, 0), qd = th.evaluate(t, 1), qdd = th.evaluate(t, 2);
        ASSERT_EQ(s.driverEfforts.size(), 1u);
        EXPECT_NEAR(s.q[0], q, 1e-10);
        EXPECT_NEAR(s.u[0], qd, 1e-10);
        EXPECT_NEAR(s.udot[0], qdd, 1e-12);
        EXPECT_NEAR(s.driverEfforts[0], IO * qdd + m * g * l * std::sin(q), 1e-9) << t;
        const double ax = l * qdd * std::cos(q) - l * qd * qd * std::sin(q);
        const double ay = l * qdd * std::sin(q) + l * qd * qd * std::cos(q);
        ASSERT_EQ(s.reactions.size(), 1u);
        EXPECT_NEAR(s.reactions[0].force[0], m * ax, 1e-9);
        EXPECT_NEAR(s.reactions[0].force[1], m * ay + m * g, 1e-9);
        EXPECT_NEAR(s.reactions[0].force[2], 0.0, 1e-9);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.reactions[0].moment[i], 0.0, 1e-9);
    }
}

// The generic udot (central difference of u along q', plus the exact q'' part) of the four-bar's
// undriven loop angles against a central difference of u over time (h = 1e-4 s: truncation
// h^2 u'''/6 ~ 1e-7 rad/s^2 for this motion; tolerance 1e-5 rad/s^2; same for u vs dq/dt).
TEST(NaturalDynamics, FourBarAccelerationsOfTheLoopAngles) {
    const ModelDescription desc = load("four_bar");
    auto f = makeNaturalFormulation(desc);
    const double t = 0.5, h = 1e-4;
    const auto s = f->calcInverseDynamics(t, {});
    const auto sp = f->calcInverseDynamics(t + h, {});
    const auto sm = f->calcInverseDynamics(t - h, {});
    ASSERT_EQ(s.udot.size(), 4u);
    for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(s.udot[k], (sp.u[k] - sm.u[k]) / (2 * h), 1e-5) << k;
        EXPECT_NEAR(s.u[k], (sp.q[k] - sm.q[k]) / (2 * h), 1e-5) << k;
    }
    EXPECT_GT(std::abs(s.udot[1]), 1.0);  // the coupler really accelerates
    ASSERT_EQ(s.reactions.size(), 4u);
    EXPECT_TRUE(std::isfinite(s.driverEfforts[0]));
}

// What the natural formulation cannot do says so and names the culprit: a passive model has no
// driven motion; undriven spherical and universal coordinates are named.
TEST(NaturalDynamics, UndrivenAndUnsupportedAreClearErrors) {
    auto pend = makeNaturalFormulation(load("simple_pendulum"));
    try {
        pend->calcInverseDynamics(0.0, {});
        FAIL() << "no throw";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("hinge"), std::string::npos) << e.what();
    }
    auto dp = makeNaturalFormulation(load("double_pendulum_3d"));
    try {
        dp->runStaticOptimization(fsim::formulations::IdaOptions{}, {});
        FAIL() << "no throw";
    } catch (const std::runtime_error& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("shoulder_0"), std::string::npos) << w;
        EXPECT_NE(w.find("middle_1"), std::string::npos) << w;
    }
    // Forward dynamics is the only analysis of a passive model; a driven one is fine.
}

// Spherical-joint drivers (shoulder_elbow): the natural formulation drives the three body-fixed
// angles through a chain Rx, Ry, Rz of revolute joints with two 1e-12 kg auxiliary bodies.
// Held static (elbow driver made constant), the efforts are the gradient of the potential
// energy (gravity + passive muscles), effort_k = dV/dq_k, computed here by central differences
// of nc::potentialEnergy on the model *without* the chain (true spherical joint; h = 1e-6 rad,
// round-off ~1e-16 * 10 J / 1e-6 = 1e-9 N m, the auxiliary masses ~1e-11 N m; tolerance
// 1e-7 N m). The ball joint's reaction moment (after removing the drivers') is zero (1e-9).
// Its IDA runs (10 Hz, 2 s): every frame solved, the bounded elbow effort within eps.
TEST(NaturalDynamics, SphericalDriversMatchTheEnergyGradient) {
    ModelDescription desc = load("shoulder_elbow");
    desc.drivers[3].angle = fsim::model::TimeFunction::constant(70 * kPi / 180);
    auto f = makeNaturalFormulation(desc);
    const auto s = f->calcInverseDynamics(0.0, {});
    ASSERT_EQ(s.driverEfforts.size(), 4u);
    fsim::formulations::natural::NaturalFormulation g(desc);
    auto V = [&](const std::vector<double>& q) {
        g.setState(0.0, q, std::vector<double>(q.size(), 0.0));
        fsim::nc::Data d = g.state();
        fsim::nc::computeForces(g.freeModel(), d);
        return fsim::nc::potentialEnergy(g.freeModel(), d);
    };
    for (int k = 0; k < 4; ++k) {
        const double h = 1e-6;
        std::vector<double> qp = s.q, qm = s.q;
        qp[k] += h;
        qm[k] -= h;
        const double fd = (V(qp) - V(qm)) / (2 * h);
        EXPECT_NEAR(s.driverEfforts[k], fd, 1e-7) << k;
        std::printf("shoulder_elbow effort %d: %.9f N m (dV/dq %.9f)\n", k, s.driverEfforts[k], fd);
    }
    std::printf("shoulder reaction moment %.3g %.3g %.3g N m\n", s.reactions[0].moment[0], s.reactions[0].moment[1],
                s.reactions[0].moment[2]);
    EXPECT_GT(std::abs(s.driverEfforts[0]) + std::abs(s.driverEfforts[2]), 0.5);  // not trivially zero
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.reactions[0].moment[i], 0.0, 1e-9);

    auto ida = makeNaturalFormulation(load("shoulder_elbow"));
    fsim::formulations::IdaOptions opt;
    opt.endTime = 2.0;
    opt.frameRate = 10;
    int n = 0;
    const auto sum = ida->runStaticOptimization(opt, [&](const fsim::formulations::IdaFrame& fr) {
        ++n;
        EXPECT_EQ(fr.status, FrameStatus::Solved);
        EXPECT_LE(std::abs(fr.driverEfforts[3]), 1e-3 + 1e-9);
        for (const auto& m : fr.muscles) {
            EXPECT_GE(m.activation, 0.0);
            EXPECT_LE(m.activation, 1.0);
        }
        return true;
    });
    EXPECT_EQ(n, 21);
    EXPECT_EQ(sum.status, RunStatus::Completed);
}

// Passive compound pendulum released from 30 degrees, default accuracy (1e-8, error-controlled
// Dormand-Prince 5(4)): energy conserved (measured 1.7e-13 J of the 0.13 J swing energy;
// tolerance 1e-10 J) and the constraints held (|Phi| < 1e-9); the period equals
// T = 4 sqrt(I_O / (m g l)) K(sin(theta0 / 2)) (the upward zero crossing at 3T/4, interpolated
// linearly between 1 ms samples where theta'' ~ 0, so ~1e-9 s; measured within 1e-6 s with
// the integrator; tolerance 1e-5 s).
TEST(NaturalDynamics, PassivePendulumConservesEnergyAndHasTheEllipticPeriod) {
    const ModelDescription desc = load("simple_pendulum");
    auto f = makeNaturalFormulation(desc);
    fsim::formulations::SimulationOptions opt;
    opt.duration = 3.0;
    opt.outputInterval = 0.001;
    double e0 = std::nan(""), maxDrift = 0, maxPhi = 0, prevQ = 0, prevT = 0;
    std::vector<double> upCrossings;
    int n = 0;
    f->simulate(opt, [&](const fsim::formulations::Sample& s) {
        if (n++ == 0) e0 = s.energy;
        maxDrift = std::max(maxDrift, std::abs(s.energy - e0));
        maxPhi = std::max(maxPhi, s.constraintError);
        if (n > 1 && prevQ < 0 && s.q[0] >= 0)
            upCrossings.push_back(prevT + (s.time - prevT) * (-prevQ) / (s.q[0] - prevQ));
        prevQ = s.q[0];
        prevT = s.time;
        return true;
    });
    EXPECT_EQ(n, 3001);
    EXPECT_LT(maxDrift, 1e-10) << maxDrift;
    EXPECT_LT(maxPhi, 1e-9);
    // K(k) by the arithmetic-geometric mean: K = pi / (2 AGM(1, sqrt(1 - k^2))).
    const double k = std::sin(kPi / 12), IO = 1.001, g = 9.80665;
    double a = 1, b = std::sqrt(1 - k * k);
    for (int i = 0; i < 30; ++i) {
        const double an = 0.5 * (a + b);
        b = std::sqrt(a * b);
        a = an;
    }
    const double T = 4 * std::sqrt(IO / g) * kPi / (2 * a);
    ASSERT_GE(upCrossings.size(), 1u);
    // Released at +30 deg at rest: the first upward zero crossing is at 3T/4.
    EXPECT_NEAR(upCrossings[0], 0.75 * T, 1e-5) << T;
    std::printf("pendulum: energy drift %.3g J, |Phi| %.3g, period %.9f s, 3T/4 at %.9f s (expected %.9f)\n", maxDrift,
                maxPhi, T, upCrossings[0], 0.75 * T);
}

// Forward dynamics with muscles: fatigue advances at TL = a RC (the elbow flexor at a constant
// 0.1 activation loses capacity as a standalone FatigueModel under the coupled load TL = 0.1 RC,
// integrated here with the load held at its midpoint value over 10 us steps (second order: error
// ~1e-16); the simulation's own steps are milliseconds long, so its midpoint rule errs by ~1e-13;
// tolerance 1e-12. Holding TL at the step start instead, as a first-order scheme would, is off by
// 1e-9 to 1e-8 in M_A over these 0.2 s, even with 0.25 ms steps).
TEST(NaturalDynamics, SimulationAdvancesFatigueAtTheTargetLoad) {
    ModelDescription desc = load("elbow");
    desc.muscles[0].activation = fsim::model::TimeFunction::constant(0.1);
    auto f = makeNaturalFormulation(desc);
    fsim::formulations::SimulationOptions opt;
    opt.duration = 0.2;
    opt.outputInterval = 0.05;
    fsim::FatigueModel fm(desc.muscles[0].fatigue);
    fsim::FatigueState ref = desc.muscles[0].initialState;
    int n = 0;
    f->simulate(opt, [&](const fsim::formulations::Sample& s) {
        if (n++ > 0)
            for (int i = 0; i < 5000; ++i) {
                const fsim::FatigueState half = fm.advance(ref, 0.1 * ref.residualCapacity(), 0.5e-5);
                ref = fm.advance(ref, 0.1 * half.residualCapacity(), 1e-5);
            }
        EXPECT_NEAR(s.muscles[0].fatigue.MA, ref.MA, 1e-12);
        EXPECT_NEAR(s.muscles[0].fatigue.MF, ref.MF, 1e-12);
        EXPECT_NEAR(s.muscles[0].targetLoad, 0.1 * ref.residualCapacity(), 1e-12);
        EXPECT_LT(s.constraintError, 1e-9);
        return true;
    });
    EXPECT_EQ(n, 5);
    EXPECT_GT(ref.MA, 0.05);
}

// Point loads F(t) = scale(t) * force: a follower force (body axes) (2, 0, 0) N at the driven
// pendulum's tip stays tangential, torque 2 l scale(t) about +z; a ground-axes force (0, -3, 0) N
// adds -3 l sin(theta) scale(t). Effort = I_O theta'' + m g l sin(theta) - (load torques);
// scale(t) = 1 + 0.5 sin(2 pi 0.3 t). Tolerance 1e-9 N m as for the pendulum above.
TEST(NaturalDynamics, PointLoadsInBodyAndGroundAxesWithScale) {
    ModelDescription desc = drivenPendulum();
    fsim::model::PointLoad a, b;
    a.name = "follower";
    a.body = "bob";
    a.bodyIndex = 0;
    a.point = {0, -1, 0};
    a.force = {2, 0, 0};
    a.frame = fsim::model::LoadFrame::Body;
    a.scale = fsim::model::TimeFunction::sinusoid(1, 0.5, 0.3, 0);
    b = a;
    b.name = "fixed";
    b.force = {0, -3, 0};
    b.frame = fsim::model::LoadFrame::Ground;
    desc.loads = {a, b};
    auto f = makeNaturalFormulation(desc);
    const auto& th = desc.drivers[0].angle;
    for (double t : {0.1, 0.6, 1.7}) {
        const double q = th.evaluate(t, 0), qdd = th.evaluate(t, 2), sc = a.scale.evaluate(t, 0);
        const double expected = 1.001 * qdd + 9.80665 * std::sin(q) - 2 * sc + 3 * sc * std::sin(q);
        EXPECT_NEAR(f->calcInverseDynamics(t, {}).driverEfforts[0], expected, 1e-9) << t;
    }
}

// Passive 3D and closed-loop models (drivers removed): the spherical + universal double pendulum
// with its out-of-plane start and spin, and the four-bar falling under gravity (redundant loop
// constraints), 2 s. The error-controlled integrator (Dormand-Prince 5(4), local error per step
// within the accuracy) keeps the energy error within 2 x accuracy x (m g l/2 summed: 8.8 J and
// 5.4 J) at accuracies 1e-5, 1e-6 and 1e-8 (measured 0.16-0.77 x), and it shrinks with the
// accuracy: from 1e-5 to 1e-8 by more than 100 (1000 expected; measured 1000 and 450). The
// constraints hold (|Phi| < 1e-8 at every output: projected whenever they drift by 1e-9).
TEST(NaturalDynamics, PassiveSpatialAndLoopModelsConserveEnergy) {
    for (const char* name : {"double_pendulum_3d", "four_bar"}) {
        SCOPED_TRACE(name);
        const ModelDescription desc = load(name);
        double scale = 0;
        for (const auto& b : desc.bodies) scale += b.mass * 9.80665 * 0.5;
        const double accuracies[3] = {1e-5, 1e-6, 1e-8};
        double drifts[3] = {0, 0, 0};
        for (int run = 0; run < 3; ++run) {
            auto f = makeNaturalFormulation(desc);
            fsim::formulations::SimulationOptions opt;
            opt.duration = 2.0;
            opt.outputInterval = 0.01;
            opt.accuracy = accuracies[run];
            double e0 = 0, drift = 0, phi = 0, qMove = 0;
            std::vector<double> q0;
            int n = 0;
            f->simulate(opt, [&](const fsim::formulations::Sample& s) {
                if (n++ == 0) {
                    e0 = s.energy;
                    q0 = s.q;
                }
                drift = std::max(drift, std::abs(s.energy - e0));
                phi = std::max(phi, s.constraintError);
                for (std::size_t k = 0; k < s.q.size(); ++k) qMove = std::max(qMove, std::abs(s.q[k] - q0[k]));
                return true;
            });
            EXPECT_EQ(n, 201);
            EXPECT_LT(drift, 2 * opt.accuracy * scale);
            EXPECT_LT(phi, 1e-8);
            EXPECT_GT(qMove, 0.3);  // it really moved
            drifts[run] = drift;
            std::printf(
                "%s (accuracy %.0e): energy drift %.3g J (scale %.3g J), |Phi| %.3g, max angle change %.3f rad\n", name,
                opt.accuracy, drift, scale, phi, qMove);
        }
        EXPECT_GT(drifts[0] / drifts[2], 100.0);
    }
}

// Universal and spherical drivers together: the double pendulum held static by constant
// drivers on all five angles (spherical Rx Ry Rz through the chain, universal Rx Ry through
// natural_coords' own drivers). Efforts = dV/dq_k (central differences of the gravity potential
// on the free model, h = 1e-6 rad; tolerance 1e-7 N m as above): sign and conjugacy of every
// driver convention at once.
TEST(NaturalDynamics, UniversalAndSphericalStaticEffortsAreTheEnergyGradient) {
    ModelDescription desc = load("double_pendulum_3d");
    const std::vector<double> q0{0.5, -0.3, 0.8, -0.6, 1.1};
    const auto layout = fsim::formulations::coordinateLayout(desc);
    for (std::size_t k = 0; k < layout.size(); ++k) {
        fsim::model::Driver dr;
        dr.name = "hold_" + layout[k].label;
        dr.joint = desc.joints[layout[k].joint].name;
        dr.jointIndex = layout[k].joint;
        dr.coordinate = layout[k].coordinate;
        dr.angle = fsim::model::TimeFunction::constant(q0[k]);
        desc.drivers.push_back(dr);
    }
    auto f = makeNaturalFormulation(desc);
    const auto s = f->calcInverseDynamics(0.0, {});
    fsim::formulations::natural::NaturalFormulation g(desc);
    auto V = [&](const std::vector<double>& q) {
        g.setState(0.0, q, std::vector<double>(q.size(), 0.0));
        fsim::nc::Data d = g.state();
        fsim::nc::computeForces(g.freeModel(), d);
        return fsim::nc::potentialEnergy(g.freeModel(), d);
    };
    for (std::size_t k = 0; k < q0.size(); ++k) {
        EXPECT_NEAR(s.q[k], q0[k], 1e-10);
        const double h = 1e-6;
        std::vector<double> qp = q0, qm = q0;
        qp[k] += h;
        qm[k] -= h;
        EXPECT_NEAR(s.driverEfforts[k], (V(qp) - V(qm)) / (2 * h), 1e-7) << layout[k].label;
        EXPECT_GT(std::abs(s.driverEfforts[k]), 1e-3) << layout[k].label;  // every one loaded (>= 5e-3)
        std::printf("double pendulum effort %s: %.9f N m\n", layout[k].label.c_str(), s.driverEfforts[k]);
    }
    // The ball joint transmits no moment of its own.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.reactions[0].moment[i], 0.0, 1e-9);
}

// Every bundled model simulates 1 s at the default accuracy (muscles at their activation
// functions, loads on, drivers off) without blowing up: constraints held (|Phi| < 1e-8), finite
// energy, fatigue states valid (M_A + M_R + M_F = 1 to 1e-12).
TEST(NaturalDynamics, EveryBundledModelSimulates) {
    for (const std::string& name : bundledModels()) {
        SCOPED_TRACE(name);
        auto f = makeNaturalFormulation(load(name));
        fsim::formulations::SimulationOptions opt;
        opt.duration = 1.0;
        opt.outputInterval = 0.1;
        int n = 0;
        double phi = 0;
        f->simulate(opt, [&](const fsim::formulations::Sample& s) {
            ++n;
            phi = std::max(phi, s.constraintError);
            EXPECT_TRUE(std::isfinite(s.energy));
            for (const auto& m : s.muscles) EXPECT_NEAR(m.fatigue.MA + m.fatigue.MR + m.fatigue.MF, 1.0, 1e-12);
            return true;
        });
        EXPECT_EQ(n, 11);
        EXPECT_LT(phi, 1e-8);
    }
}

// A driven angle that winds many turns (q = 0.3 + 7 t rad): a driven state is read on the
// driver's own branch whatever instant was read before, so sampling t = 10 s (q = 70.3 rad) and
// then t = 0 gives 70.3 and 0.3, not values shifted by whole turns towards the previous reading.
TEST(NaturalDynamics, DrivenAnglesFollowTheirDriverAcrossFarApartInstants) {
    ModelDescription desc = drivenPendulum();
    desc.drivers[0].angle = fsim::model::TimeFunction::spline({0.0, 5.0, 10.0}, {0.3, 35.3, 70.3});
    auto f = makeNaturalFormulation(desc);
    EXPECT_NEAR(f->setDrivenState(10.0).q[0], 70.3, 1e-9);
    EXPECT_NEAR(f->setDrivenState(0.0).q[0], 0.3, 1e-9);
    EXPECT_NEAR(f->calcInverseDynamics(10.0, {}).q[0], 70.3, 1e-9);
    EXPECT_NEAR(f->calcInverseDynamics(0.0, {}).q[0], 0.3, 1e-9);
    EXPECT_NEAR(f->calcInverseDynamics(5.0, {}).q[0], 35.3, 1e-9);
}
