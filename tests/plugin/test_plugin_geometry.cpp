// Path geometry of the plugin: length, lengthening speed and moment arms against hand-computed
// geometry and finite differences; virtual power; zero net load from a path on one body.
#include "PluginTestModels.h"

#include <gtest/gtest.h>

#include <cmath>

using fsim::FatigueMuscleSubsystem;
using fsim::MusclePath;
using fsim::test::makeMuscle;
using fsim::test::TwoLinkModel;

namespace {

double pathLengthAt(const SimTK::MultibodySystem& sys, const FatigueMuscleSubsystem& muscles, SimTK::State& s, int m,
                    const SimTK::Vector& q) {
    s.updQ() = q;
    sys.realize(s, SimTK::Stage::Position);
    return muscles.getPathLength(s, m);
}

}  // namespace

// One-joint muscle from Ground (0, d, 0) to station (r, 0, 0) on a pin about z:
//   L = sqrt(r^2 + d^2 - 2 r d sin q),  L' = -r d cos q u / L,  moment arm = r d cos q / L.
TEST(PluginGeometry, OneJointLengthSpeedAndMomentArmMatchHandGeometry) {
    TwoLinkModel model;
    const double r = 0.1, d = 0.2;
    const int m = model.muscles.addMuscle(
        makeMuscle("flexor", 500, 0.2),
        MusclePath(model.matter.Ground(), SimTK::Vec3(0, d, 0), model.link1, SimTK::Vec3(r, 0, 0)));
    SimTK::State s = model.system.realizeTopology();
    for (double q : {-0.7, 0.0, 0.4, 1.1, 2.5}) {
        const double u = 1.3;
        model.link1.setOneQ(s, 0, q);
        model.link1.setOneU(s, 0, u);
        model.link2.setOneQ(s, 0, 0.9);
        model.link2.setOneU(s, 0, -2.0);  // must not matter: the muscle does not cross joint 2
        model.system.realize(s, SimTK::Stage::Velocity);
        const double L = std::sqrt(r * r + d * d - 2 * r * d * std::sin(q));
        EXPECT_NEAR(model.muscles.getPathLength(s, m), L, 1e-15) << "q = " << q;
        EXPECT_NEAR(model.muscles.getFiberLength(s, m), L, 1e-15);
        EXPECT_NEAR(model.muscles.getLengtheningSpeed(s, m), -r * d * std::cos(q) * u / L, 1e-14) << "q = " << q;
        EXPECT_NEAR(model.muscles.calcMomentArm(s, m, model.link1), r * d * std::cos(q) / L, 1e-15);
        EXPECT_EQ(model.muscles.calcMomentArm(s, m, model.link2), 0.0);
        const auto p_GP = model.muscles.getPathPointLocations(s, m);
        ASSERT_EQ(p_GP.size(), 2u);
        EXPECT_NEAR((p_GP[1] - SimTK::Vec3(r * std::cos(q), r * std::sin(q), 0)).norm(), 0, 1e-15);
    }
}

// Tendon slack length: fiber length = L - l_s, and a muscle with two segments from hand geometry.
TEST(PluginGeometry, ViaPointPathLengthIsSumOfSegments) {
    TwoLinkModel model;
    MusclePath path(model.matter.Ground(), SimTK::Vec3(0, 0.1, 0), model.link2, SimTK::Vec3(0.1, 0, 0));
    path.addViaPoint(model.link1, SimTK::Vec3(0.3, 0.05, 0));
    const int m = model.muscles.addMuscle(makeMuscle("m", 100, 0.2, 0.05), path);
    SimTK::State s = model.system.realizeTopology();
    model.link1.setOneQ(s, 0, 0.3);
    model.link2.setOneQ(s, 0, 0.5);
    model.system.realize(s, SimTK::Stage::Position);
    const SimTK::Vec3 O(0, 0.1, 0);
    const SimTK::Vec3 V(0.3 * std::cos(0.3) - 0.05 * std::sin(0.3), 0.3 * std::sin(0.3) + 0.05 * std::cos(0.3), 0);
    const SimTK::Vec3 I =
        SimTK::Vec3(0.3 * std::cos(0.3), 0.3 * std::sin(0.3), 0) + 0.1 * SimTK::Vec3(std::cos(0.8), std::sin(0.8), 0);
    const double L = (V - O).norm() + (I - V).norm();
    EXPECT_NEAR(model.muscles.getPathLength(s, m), L, 1e-15);
    EXPECT_NEAR(model.muscles.getFiberLength(s, m), L - 0.05, 1e-15);
}

// Moment arms against -dL/dq by central differences (h = 1e-6: truncation ~ h^2 L''' ~ 1e-13,
// round-off ~ 1e-16 / h = 1e-10, so 1e-8 m is a safe tolerance and far below the moment arms).
TEST(PluginGeometry, MomentArmsMatchFiniteDifferencesOneJointAndBiarticular) {
    TwoLinkModel model;
    MusclePath oneJoint(model.matter.Ground(), SimTK::Vec3(-0.05, 0.1, 0.01), model.link1, SimTK::Vec3(0.2, -0.02, 0));
    oneJoint.addViaPoint(model.matter.Ground(), SimTK::Vec3(0.05, 0.08, 0.0));
    MusclePath biarticular(model.matter.Ground(), SimTK::Vec3(0.0, 0.05, 0.02), model.link2,
                           SimTK::Vec3(0.08, 0.02, 0));
    biarticular.addViaPoint(model.link1, SimTK::Vec3(0.15, 0.04, 0));
    biarticular.addViaPoint(model.link1, SimTK::Vec3(0.28, 0.03, -0.01));
    const int m1 = model.muscles.addMuscle(makeMuscle("one_joint", 300, 0.2), oneJoint);
    const int m2 = model.muscles.addMuscle(makeMuscle("biarticular", 300, 0.4), biarticular);
    SimTK::State s = model.system.realizeTopology();
    const SimTK::MobilizedBody* joints[2] = {&model.link1, &model.link2};
    const double h = 1e-6;
    for (const auto& q0 : {SimTK::Vec2(0.3, 0.5), SimTK::Vec2(-0.4, 1.2), SimTK::Vec2(1.0, -0.3)}) {
        for (int m : {m1, m2}) {
            for (int j = 0; j < 2; ++j) {
                SimTK::Vector q(2);
                q[0] = q0[0];
                q[1] = q0[1];
                SimTK::Vector qp = q, qm = q;
                qp[j] += h;
                qm[j] -= h;
                const double Lp = pathLengthAt(model.system, model.muscles, s, m, qp);
                const double Lm = pathLengthAt(model.system, model.muscles, s, m, qm);
                pathLengthAt(model.system, model.muscles, s, m, q);
                const double fd = -(Lp - Lm) / (2 * h);
                const double r = model.muscles.calcMomentArm(s, m, *joints[j]);
                EXPECT_NEAR(r, fd, 1e-8) << model.muscles.getMuscleName(m) << " joint " << j + 1;
                if (m == m1 && j == 1) {
                    EXPECT_EQ(r, 0.0);
                } else {
                    EXPECT_GT(std::abs(r), 1e-3) << "moment arm too small to test";
                }
            }
        }
    }
}

// A 3D chain (gimbal + pin): L' against the central difference of L along q(t) = q + t qdot, and
// the moment arms about the three gimbal mobilities against -dL/dq.
TEST(PluginGeometry, SpeedAndMomentArmsMatchFiniteDifferencesIn3D) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    FatigueMuscleSubsystem muscles(system);
    const SimTK::Body::Rigid body(fsim::test::massAt(1.0, SimTK::Vec3(0, -0.15, 0), 0.01));
    SimTK::MobilizedBody::Gimbal shoulder(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    SimTK::MobilizedBody::Pin elbow(shoulder,
                                    SimTK::Transform(SimTK::Rotation(0.3, SimTK::XAxis), SimTK::Vec3(0, -0.3, 0)), body,
                                    SimTK::Transform());
    MusclePath path(matter.Ground(), SimTK::Vec3(0.05, 0.1, 0.03), elbow, SimTK::Vec3(0.02, -0.1, 0.01));
    path.addViaPoint(shoulder, SimTK::Vec3(0.03, -0.1, 0.02));
    path.addViaPoint(shoulder, SimTK::Vec3(0.025, -0.28, 0.0));
    const int m = muscles.addMuscle(makeMuscle("deltoid_like", 400, 0.3), path);
    SimTK::State s = system.realizeTopology();
    const SimTK::Vector q0 = SimTK::Vector(SimTK::Vec4(0.2, -0.4, 0.7, 0.9));
    const SimTK::Vector u0 = SimTK::Vector(SimTK::Vec4(0.8, -1.1, 0.5, 2.0));
    s.updQ() = q0;
    s.updU() = u0;
    system.realize(s, SimTK::Stage::Velocity);
    const double speed = muscles.getLengtheningSpeed(s, m);
    SimTK::Vector qdot;
    matter.multiplyByN(s, false, u0, qdot);
    const double h = 1e-6;
    SimTK::State sf = s;
    const double Lp = pathLengthAt(system, muscles, sf, m, q0 + h * qdot);
    const double Lm = pathLengthAt(system, muscles, sf, m, q0 - h * qdot);
    EXPECT_NEAR(speed, (Lp - Lm) / (2 * h), 1e-8);
    EXPECT_GT(std::abs(speed), 0.01);
    for (int j = 0; j < 3; ++j) {
        SimTK::Vector qp = q0, qm = q0;
        qp[j] += h;
        qm[j] -= h;
        const double fd =
            -(pathLengthAt(system, muscles, sf, m, qp) - pathLengthAt(system, muscles, sf, m, qm)) / (2 * h);
        const double r = muscles.calcMomentArm(s, m, shoulder, SimTK::MobilizerUIndex(j));
        EXPECT_NEAR(r, fd, 1e-8) << "gimbal mobility " << j;
    }
}

// The power of the applied point forces equals -F L' (and equals the power of the generalized
// forces J^T F_G . u), for a biarticular muscle with via points, in a general state.
TEST(PluginGeometry, VirtualPowerEqualsMinusTensionTimesLengtheningSpeed) {
    TwoLinkModel model;
    MusclePath path(model.matter.Ground(), SimTK::Vec3(0.0, 0.05, 0.02), model.link2, SimTK::Vec3(0.08, 0.02, 0));
    path.addViaPoint(model.link1, SimTK::Vec3(0.15, 0.04, 0));
    path.addViaPoint(model.link1, SimTK::Vec3(0.28, 0.03, -0.01));
    auto params = makeMuscle("biarticular", 800, 0.3);
    params.maxContractionVelocity = 20;
    const int m = model.muscles.addMuscle(params, path);
    SimTK::State s = model.system.realizeTopology();
    model.muscles.setActivation(s, m, 0.7);
    model.link1.setOneQ(s, 0, 0.4);
    model.link2.setOneQ(s, 0, 0.9);
    model.link1.setOneU(s, 0, 2.0);
    model.link2.setOneU(s, 0, 3.0);
    model.system.realize(s, SimTK::Stage::Dynamics);
    const double F = model.muscles.getTension(s, m);
    const double speed = model.muscles.getLengtheningSpeed(s, m);
    ASSERT_GT(F, 100.0);
    ASSERT_GT(std::abs(speed), 0.05);
    const auto& F_G = model.system.getRigidBodyForces(s, SimTK::Stage::Dynamics);
    double power = 0;
    for (SimTK::MobilizedBodyIndex b(0); b < model.matter.getNumBodies(); ++b) {
        const SimTK::SpatialVec& V_GB = model.matter.getMobilizedBody(b).getBodyVelocity(s);
        power += SimTK::dot(F_G[b][0], V_GB[0]) + SimTK::dot(F_G[b][1], V_GB[1]);
    }
    EXPECT_NEAR(power, -F * speed, 1e-12 * std::abs(F * speed));
    EXPECT_NEAR(model.muscles.getPower(s, m), -F * speed, 1e-12 * std::abs(F * speed));
    SimTK::Vector f;
    model.matter.multiplyBySystemJacobianTranspose(s, F_G, f);
    EXPECT_NEAR(~f * s.getU(), -F * speed, 1e-12 * std::abs(F * speed));
    // Generalized force on each joint = F * moment arm.
    EXPECT_NEAR(f[0], F * model.muscles.calcMomentArm(s, m, model.link1), 1e-12 * F);
    EXPECT_NEAR(f[1], F * model.muscles.calcMomentArm(s, m, model.link2), 1e-12 * F);
}

// addInPathForces at tension T, Position stage only: the generalized force J^T F_G + (moving
// points' share) is T times -dL/dq by central differences (h = 1e-6, tolerance as above: 1e-8 m
// times T), and a second call adds the same again (it adds in, it does not overwrite).
TEST(PluginGeometry, AddInPathForcesGivesTensionTimesFiniteDifferenceMomentArms) {
    TwoLinkModel model;
    MusclePath path(model.matter.Ground(), SimTK::Vec3(0.0, 0.05, 0.02), model.link2, SimTK::Vec3(0.08, 0.02, 0));
    path.addViaPoint(model.link1, SimTK::Vec3(0.15, 0.04, 0));
    const int m = model.muscles.addMuscle(makeMuscle("biarticular", 800, 0.3), path);
    SimTK::State s = model.system.realizeTopology();
    SimTK::Vector q(2);
    q[0] = 0.4;
    q[1] = 0.9;
    s.updQ() = q;
    model.system.realize(s, SimTK::Stage::Position);
    const double T = 250.0;
    const int nb = model.matter.getNumBodies();
    SimTK::Vector_<SimTK::SpatialVec> F_G(nb, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    SimTK::Vector mobility(s.getNU(), 0.0);
    model.muscles.addInPathForces(s, m, T, F_G, mobility);
    SimTK::Vector f;
    model.matter.multiplyBySystemJacobianTranspose(s, F_G, f);
    f += mobility;
    const double h = 1e-6;
    for (int i = 0; i < 2; ++i) {
        SimTK::Vector qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const double dLdq = (pathLengthAt(model.system, model.muscles, s, m, qp) -
                             pathLengthAt(model.system, model.muscles, s, m, qm)) /
                            (2 * h);
        EXPECT_NEAR(f[i], -T * dLdq, 1e-8 * T) << "mobility " << i;
        EXPECT_GT(std::abs(dLdq), 1e-3) << "the muscle must cross joint " << i;
    }
    s.updQ() = q;
    model.system.realize(s, SimTK::Stage::Position);
    SimTK::Vector_<SimTK::SpatialVec> twice = F_G;
    model.muscles.addInPathForces(s, m, T, twice, mobility);
    for (int b = 0; b < nb; ++b) EXPECT_NEAR((twice[b][1] - 2 * F_G[b][1]).norm(), 0.0, 1e-12 * T);  // round-off
    SimTK::Vector_<SimTK::SpatialVec> wrongSize(nb - 1);
    EXPECT_THROW(model.muscles.addInPathForces(s, m, T, wrongSize, mobility), std::invalid_argument);
}

// A path whose points all lie on one (free) body is internal: zero net force and moment on it.
TEST(PluginGeometry, PathOnOneBodyExertsNoNetForceOrMoment) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    FatigueMuscleSubsystem muscles(system);
    const SimTK::Body::Rigid body(fsim::test::massAt(2.0, SimTK::Vec3(0), 0.02));
    SimTK::MobilizedBody::Free free(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    MusclePath path(free, SimTK::Vec3(0.1, 0, 0), free, SimTK::Vec3(-0.1, 0.05, 0.02));
    path.addViaPoint(free, SimTK::Vec3(0.0, 0.2, 0.0));
    path.addViaPoint(free, SimTK::Vec3(-0.05, 0.1, 0.1));
    const int m = muscles.addMuscle(makeMuscle("internal", 1000, 0.3), path);
    SimTK::State s = system.realizeTopology();
    muscles.setActivation(s, m, 1.0);
    free.setQToFitTransform(s, SimTK::Transform(SimTK::Rotation(SimTK::BodyRotationSequence, 0.3, SimTK::XAxis, -0.5,
                                                                SimTK::YAxis, 1.1, SimTK::ZAxis),
                                                SimTK::Vec3(0.4, -0.2, 0.3)));
    free.setUToFitVelocity(s, SimTK::SpatialVec(SimTK::Vec3(0.5, -1, 2), SimTK::Vec3(0.3, 0.2, -0.1)));
    system.realize(s, SimTK::Stage::Dynamics);
    const double F = muscles.getTension(s, m);
    ASSERT_GT(F, 100.0);
    const SimTK::SpatialVec& F_B = system.getRigidBodyForces(s, SimTK::Stage::Dynamics)[free.getMobilizedBodyIndex()];
    EXPECT_LT(F_B[1].norm(), 1e-13 * F);                  // net force
    EXPECT_LT(F_B[0].norm(), 1e-13 * F * 0.3);            // net moment about the body origin
    EXPECT_NEAR(muscles.getPower(s, m), 0.0, 1e-12 * F);  // rigid body: L' = 0
}

// Path lines for the visualizer (no display needed to generate them): one red line per segment,
// between the Ground locations of consecutive path points.
TEST(PluginGeometry, DecorativeGeometryHasOneLinePerSegment) {
    TwoLinkModel model;
    MusclePath path(model.matter.Ground(), SimTK::Vec3(0, 0.1, 0), model.link2, SimTK::Vec3(0.1, 0, 0));
    path.addViaPoint(model.link1, SimTK::Vec3(0.3, 0.05, 0));
    model.muscles.addMuscle(makeMuscle("drawn", 100, 0.2), path);
    SimTK::State s = model.system.realizeTopology();
    model.link1.setOneQ(s, 0, 0.3);
    model.system.realize(s, SimTK::Stage::Position);
    SimTK::Array_<SimTK::DecorativeGeometry> geometry;
    model.system.calcDecorativeGeometryAndAppend(s, SimTK::Stage::Position, geometry);
    const auto p_GP = model.muscles.getPathPointLocations(s, 0);
    // Bodies carry no decorations here, so everything drawn is the muscle's.
    ASSERT_EQ(geometry.size(), 2u);
    for (int i = 0; i < 2; ++i) {
        const auto& line = static_cast<const SimTK::DecorativeLine&>(geometry[i]);
        EXPECT_EQ(line.getColor(), SimTK::Red);
        EXPECT_NEAR((line.getPoint1() - p_GP[i]).norm(), 0, 1e-15);
        EXPECT_NEAR((line.getPoint2() - p_GP[i + 1]).norm(), 0, 1e-15);
    }
}
