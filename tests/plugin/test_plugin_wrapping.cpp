// Wrapped paths in the plugin: a cylinder at a pin against its closed form (L and the moment arm R),
// moment arms against -dL/dq by finite differences through engagement and release, continuity of
// L(q) where a wrap starts and stops touching, and virtual power with wrapping (tangent points
// carry the contact force to the wrap's body).
#include "PluginTestModels.h"

#include <gtest/gtest.h>

#include <cmath>

using fsim::MusclePath;
using fsim::MusclePathWrap;
using fsim::test::makeMuscle;
using fsim::test::TwoLinkModel;

namespace {

MusclePathWrap cylinder(double radius, double length, const SimTK::Transform& X_BW = SimTK::Transform()) {
    MusclePathWrap w;
    w.shape = MusclePathWrap::Shape::Cylinder;
    w.radius = radius;
    w.length = length;
    w.X_BW = X_BW;
    return w;
}

MusclePathWrap ellipsoid(const SimTK::Vec3& dims, const SimTK::Transform& X_BW) {
    MusclePathWrap w;
    w.shape = MusclePathWrap::Shape::Ellipsoid;
    w.dimensions = dims;
    w.X_BW = X_BW;
    return w;
}

/// A biarticular muscle over a cylinder at the elbow (on link 1) and an ellipsoid on ground, out of
/// the plane so that every term of the geometry is exercised.
struct WrappedArm {
    TwoLinkModel model;
    int m = -1;
    SimTK::State s;
    WrappedArm() {
        MusclePath path(model.matter.Ground(), SimTK::Vec3(-0.05, 0.12, 0.02), model.link2,
                        SimTK::Vec3(0.18, 0.01, -0.01));
        path.addViaPoint(model.link1, SimTK::Vec3(0.15, 0.04, 0.005));
        path.addWrap(model.link1,
                     cylinder(0.03, 0.2, SimTK::Transform(SimTK::Rotation(0.1, SimTK::XAxis), SimTK::Vec3(0.3, 0, 0))));
        path.addWrap(model.matter.Ground(),
                     ellipsoid(SimTK::Vec3(0.04, 0.03, 0.05),
                               SimTK::Transform(SimTK::Rotation(0.3, SimTK::ZAxis), SimTK::Vec3(0.03, 0.1, 0.0))));
        auto p = makeMuscle("wrapped", 800, 0.4);
        p.maxContractionVelocity = 20;
        m = model.muscles.addMuscle(p, path);
        s = model.system.realizeTopology();
    }
    double lengthAt(double q1, double q2) {
        model.link1.setOneQ(s, 0, q1);
        model.link2.setOneQ(s, 0, q2);
        model.system.realize(s, SimTK::Stage::Position);
        return model.muscles.getPathLength(s, m);
    }
    int polylinePoints(double q1, double q2) {
        lengthAt(q1, q2);
        return model.muscles.getPathPolyline(s, m).count;
    }
};

}  // namespace

// Ground point (0, d, 0) to link point (r, 0, 0) on a pin about z through a cylinder of radius R on
// the pin's axis: wrapped, L = sqrt(d^2 - R^2) + sqrt(r^2 - R^2) + R (pi/2 - q - acos(R/d) - acos(R/r))
// and the moment arm is R; straight (no contact) L = |P - S|.
TEST(PluginWrapping, CylinderAtThePinHasItsClosedFormLengthAndMomentArmR) {
    TwoLinkModel model;
    const double d = 0.2, r = 0.15, R = 0.02;
    MusclePath path(model.matter.Ground(), SimTK::Vec3(0, d, 0), model.link1, SimTK::Vec3(r, 0, 0));
    path.addWrap(model.matter.Ground(), cylinder(R, 0.1));
    const int m = model.muscles.addMuscle(makeMuscle("extensor", 500, 0.2), path);
    SimTK::State s = model.system.realizeTopology();
    const double qSwitch = SimTK::Pi / 2 - std::acos(R / d) - std::acos(R / r);
    for (double q : {-1.5, -1.0, -0.4, qSwitch - 0.01, qSwitch + 0.01, 0.5}) {
        model.link1.setOneQ(s, 0, q);
        model.link1.setOneU(s, 0, 0.8);
        model.system.realize(s, SimTK::Stage::Velocity);
        const double theta = SimTK::Pi / 2 - q - std::acos(R / d) - std::acos(R / r);
        if (theta > 0) {
            const double L = std::sqrt(d * d - R * R) + std::sqrt(r * r - R * R) + R * theta;
            EXPECT_NEAR(model.muscles.getPathLength(s, m), L, 1e-15) << q;
            EXPECT_NEAR(model.muscles.calcMomentArm(s, m, model.link1), R, 1e-15) << q;
            EXPECT_NEAR(model.muscles.getLengtheningSpeed(s, m), -R * 0.8, 1e-15) << q;
            EXPECT_EQ(model.muscles.getPathPolyline(s, m).count, 4);
        } else {
            const double L = std::sqrt(r * r + d * d - 2 * r * d * std::sin(q));
            EXPECT_NEAR(model.muscles.getPathLength(s, m), L, 1e-15) << q;
            EXPECT_EQ(model.muscles.getPathPolyline(s, m).count, 2);
        }
    }
}

// Central differences, h = 1e-6 (see PluginGeometry's tolerance), at poses whose wrapping does not
// change within the step; the sweep of the elbow passes through engagement and release of both.
TEST(PluginWrapping, MomentArmsMatchFiniteDifferencesThroughEngagementAndRelease) {
    WrappedArm a;
    const double h = 1e-6;
    int checked = 0, bothWrap = 0, fewerWrap = 0;
    for (double q1 : {-0.3, 0.4}) {
        for (int k = 0; k <= 60; ++k) {
            const double q2 = -2.6 + 5.2 * k / 60;
            const int n = a.polylinePoints(q1, q2);
            if (a.polylinePoints(q1 + h, q2) != n || a.polylinePoints(q1 - h, q2) != n ||
                a.polylinePoints(q1, q2 + h) != n || a.polylinePoints(q1, q2 - h) != n)
                continue;
            (n == 7 ? bothWrap : fewerWrap) += 1;  // 3 points and 2 tangent points per wrapping surface
            const double fd1 = -(a.lengthAt(q1 + h, q2) - a.lengthAt(q1 - h, q2)) / (2 * h);
            const double fd2 = -(a.lengthAt(q1, q2 + h) - a.lengthAt(q1, q2 - h)) / (2 * h);
            a.lengthAt(q1, q2);
            EXPECT_NEAR(a.model.muscles.calcMomentArm(a.s, a.m, a.model.link1), fd1, 1e-8) << q1 << " " << q2;
            EXPECT_NEAR(a.model.muscles.calcMomentArm(a.s, a.m, a.model.link2), fd2, 1e-8) << q1 << " " << q2;
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
    EXPECT_GT(bothWrap, 10);
    EXPECT_GT(fewerWrap, 10);
}

// Every switch of the wrapping along the elbow sweep, located to 1e-12 rad by bisection: L on its two
// sides differs by no more than its slope times the interval (moment arms are below 0.1 m).
TEST(PluginWrapping, LengthIsContinuousWhereAWrapStartsOrStopsTouching) {
    WrappedArm a;
    int switches = 0;
    for (int k = 0; k < 400; ++k) {
        double lo = -2.6 + 5.2 * k / 400, hi = -2.6 + 5.2 * (k + 1) / 400;
        const int nLo = a.polylinePoints(0.4, lo);
        if (a.polylinePoints(0.4, hi) == nLo) continue;
        while (hi - lo > 1e-12) {
            const double mid = 0.5 * (lo + hi);
            (a.polylinePoints(0.4, mid) == nLo ? lo : hi) = mid;
        }
        EXPECT_LT(std::abs(a.lengthAt(0.4, hi) - a.lengthAt(0.4, lo)), 1e-12) << "at elbow " << lo;
        ++switches;
    }
    EXPECT_GE(switches, 2);
}

// The power of the forces the subsystem applies (on the links and, at the tangent points, on the
// wrap objects' bodies) equals -F L', at a pose where both surfaces wrap.
TEST(PluginWrapping, VirtualPowerEqualsMinusTensionTimesLengtheningSpeed) {
    WrappedArm a;
    double q2 = 0;
    for (int k = 0; k <= 60; ++k) {
        q2 = -2.6 + 5.2 * k / 60;
        if (a.polylinePoints(0.4, q2) == 7) break;
    }
    ASSERT_EQ(a.polylinePoints(0.4, q2), 7) << "no pose where both surfaces wrap";
    a.model.muscles.setActivation(a.s, a.m, 0.7);
    a.model.link1.setOneU(a.s, 0, 2.0);
    a.model.link2.setOneU(a.s, 0, -3.0);
    a.model.system.realize(a.s, SimTK::Stage::Dynamics);
    const double F = a.model.muscles.getTension(a.s, a.m);
    const double speed = a.model.muscles.getLengtheningSpeed(a.s, a.m);
    ASSERT_GT(F, 10.0);
    ASSERT_GT(std::abs(speed), 0.01);
    const auto& F_G = a.model.system.getRigidBodyForces(a.s, SimTK::Stage::Dynamics);
    double power = 0;
    for (SimTK::MobilizedBodyIndex b(0); b < a.model.matter.getNumBodies(); ++b) {
        const SimTK::SpatialVec& V_GB = a.model.matter.getMobilizedBody(b).getBodyVelocity(a.s);
        power += SimTK::dot(F_G[b][0], V_GB[0]) + SimTK::dot(F_G[b][1], V_GB[1]);
    }
    EXPECT_NEAR(power, -F * speed, 1e-12 * std::abs(F * speed));
    SimTK::Vector f;
    a.model.matter.multiplyBySystemJacobianTranspose(a.s, F_G, f);
    EXPECT_NEAR(f[0], F * a.model.muscles.calcMomentArm(a.s, a.m, a.model.link1), 1e-12 * F);
    EXPECT_NEAR(f[1], F * a.model.muscles.calcMomentArm(a.s, a.m, a.model.link2), 1e-12 * F);
}

namespace {
/// p(q) = a + b sin(q): a moving point's location component.
class SineOf : public fsim::PathPointFunction {
public:
    SineOf(double a, double b) : a_(a), b_(b) {}
    double value(double q) const override { return a_ + b_ * std::sin(q); }
    double derivative(double q) const override { return b_ * std::cos(q); }

private:
    double a_, b_;
};
}  // namespace

// A via point on link 1 moving with the elbow's q: its velocity has the term (dp/dq) u2, and the
// tension's force at it does work on the elbow's mobility too. The moment arms are -dL/dq by
// central differences, and the power of the body forces plus the mobility forces is -F L'.
TEST(PluginWrapping, AMovingPointsMomentArmsAndVirtualPowerIncludeItsOwnMotion) {
    TwoLinkModel model;
    MusclePath path(model.matter.Ground(), SimTK::Vec3(-0.05, 0.1, 0.01), model.link2, SimTK::Vec3(0.15, 0.02, 0));
    path.addViaPoint(model.link1, SimTK::Vec3(0.2, 0.03, 0));
    path.setMoving(1, model.link2, 0,
                   {std::make_shared<SineOf>(0.2, 0.05), std::make_shared<SineOf>(0.03, 0.02),
                    std::make_shared<SineOf>(0.0, 0.01)});
    auto params = makeMuscle("moving", 800, 0.4);
    params.maxContractionVelocity = 20;
    const int m = model.muscles.addMuscle(params, path);
    SimTK::State s = model.system.realizeTopology();
    auto lengthAt = [&](double q1, double q2) {
        model.link1.setOneQ(s, 0, q1);
        model.link2.setOneQ(s, 0, q2);
        model.system.realize(s, SimTK::Stage::Position);
        return model.muscles.getPathLength(s, m);
    };
    const double h = 1e-6;
    for (double q2 : {-0.8, 0.1, 0.9}) {
        const double q1 = 0.3;
        const double fd1 = -(lengthAt(q1 + h, q2) - lengthAt(q1 - h, q2)) / (2 * h);
        const double fd2 = -(lengthAt(q1, q2 + h) - lengthAt(q1, q2 - h)) / (2 * h);
        lengthAt(q1, q2);
        EXPECT_NEAR(model.muscles.calcMomentArm(s, m, model.link1), fd1, 1e-8) << q2;
        EXPECT_NEAR(model.muscles.calcMomentArm(s, m, model.link2), fd2, 1e-8) << q2;

        model.muscles.setActivation(s, m, 0.6);
        model.link1.setOneU(s, 0, 1.5);
        model.link2.setOneU(s, 0, -2.5);
        model.system.realize(s, SimTK::Stage::Dynamics);
        const double F = model.muscles.getTension(s, m), speed = model.muscles.getLengtheningSpeed(s, m);
        ASSERT_GT(F, 10.0);
        const auto& F_G = model.system.getRigidBodyForces(s, SimTK::Stage::Dynamics);
        double power = 0;
        for (SimTK::MobilizedBodyIndex b(0); b < model.matter.getNumBodies(); ++b) {
            const SimTK::SpatialVec& V_GB = model.matter.getMobilizedBody(b).getBodyVelocity(s);
            power += SimTK::dot(F_G[b][0], V_GB[0]) + SimTK::dot(F_G[b][1], V_GB[1]);
        }
        power += ~model.system.getMobilityForces(s, SimTK::Stage::Dynamics) * s.getU();
        EXPECT_NEAR(power, -F * speed, 1e-12 * std::abs(F * speed) + 1e-12) << q2;
        // L' = -sum r_j u_j (the moment arms include the moving point's term).
        EXPECT_NEAR(speed,
                    -(model.muscles.calcMomentArm(s, m, model.link1) * 1.5 +
                      model.muscles.calcMomentArm(s, m, model.link2) * -2.5),
                    1e-13)
            << q2;
        model.link1.setOneU(s, 0, 0.0);
        model.link2.setOneU(s, 0, 0.0);
    }
}
