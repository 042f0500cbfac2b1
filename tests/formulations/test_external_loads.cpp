// Measured external loads (model::ExternalLoad: a force at a moving point and a free torque) in
// both formulations' inverse dynamics: a driven pendulum against the closed form, a force at the
// centre of mass that cancels gravity exactly, and on a spatial double pendulum the virtual-power
// balance sum_k (tau_k - tau0_k) u_k = -(F . v_P + T . w) with the two formulations agreeing.
#include "formulations/Formulation.h"
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

using fsim::formulations::makeNaturalFormulation;
using fsim::formulations::makeSimbodyFormulation;
using fsim::model::ExternalLoad;
using fsim::model::ModelDescription;
using fsim::model::TimeFunction;
using Vec3 = fsim::model::Vec3;

namespace {
constexpr double kG = 9.80665;

ModelDescription load(const std::string& name) {
    return fsim::model::loadModelFile(std::string(FSIM_SOURCE_DIR) + "/model/models/" + name + ".yaml");
}

/// Every coordinate of `desc` driven by its own sinusoid, efforts free.
ModelDescription driven(ModelDescription d) {
    d.drivers.clear();
    int n = 0;
    for (std::size_t j = 0; j < d.joints.size(); ++j)
        for (int k = 0; k < d.joints[j].coordinateCount(); ++k, ++n) {
            fsim::model::Driver dr;
            dr.name = d.joints[j].name + std::to_string(k);
            dr.joint = d.joints[j].name;
            dr.jointIndex = static_cast<int>(j);
            dr.coordinate = k;
            dr.angle = TimeFunction::sinusoid(0.2 + 0.1 * n, 0.6 - 0.05 * n, 0.4 + 0.15 * n, 0.3 * n);
            d.drivers.push_back(dr);
        }
    return d;
}

std::array<TimeFunction, 3> sinusoids(double mean, double amp, double hz) {
    return {TimeFunction::sinusoid(mean, amp, hz, 0.1), TimeFunction::sinusoid(-mean, 0.7 * amp, 1.3 * hz, 1.1),
            TimeFunction::sinusoid(0.5 * mean, 0.4 * amp, 0.8 * hz, 2.3)};
}
Vec3 at(const std::array<TimeFunction, 3>& f, double t) { return {f[0].value(t), f[1].value(t), f[2].value(t)}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

using Maker = std::unique_ptr<fsim::formulations::Formulation> (*)(const ModelDescription&);
const std::array<std::pair<const char*, Maker>, 2> kFormulations{
    {{"simbody", &makeSimbodyFormulation}, {"natural", &makeNaturalFormulation}}};
}  // namespace

// simple_pendulum.yaml: m = 1 kg, centre of mass l = 1 m below the hinge (z axis through the
// ground origin), I_O = 1.001 kg m^2. A force F(t) in ground axes at a point P(t) given in ground
// (it moves over the body) and a couple T(t): the hinge moment is
// tau = I_O q'' + m g l sin q - (P x F)_z - T_z, whatever body point lies under P.
TEST(ExternalLoads, PendulumWithAMovingPointForceAndATorqueIsTheClosedForm) {
    ModelDescription desc = driven(load("simple_pendulum"));
    ExternalLoad L;
    L.name = "push";
    L.body = "bob";
    L.bodyIndex = 0;
    L.hasForce = L.hasTorque = true;
    L.force = sinusoids(3.0, 2.0, 0.9);
    L.point = {TimeFunction::sinusoid(0.3, 0.2, 0.5, 0), TimeFunction::sinusoid(-0.7, 0.2, 0.7, 1),
               TimeFunction::sinusoid(0.05, 0.02, 0.3, 0)};
    L.torque = sinusoids(1.5, 0.5, 1.1);
    desc.externalLoads = {L};
    for (const auto& [name, make] : kFormulations) {
        auto f = make(desc);
        const TimeFunction& th = desc.drivers[0].angle;
        for (double t : {0.0, 0.35, 0.9, 1.7}) {
            const double q = th.value(t), qdd = th.secondDerivative(t);
            const double expected =
                1.001 * qdd + kG * std::sin(q) - cross(at(L.point, t), at(L.force, t))[2] - at(L.torque, t)[2];
            EXPECT_NEAR(f->calcInverseDynamics(t, {}).driverEfforts[0], expected, 1e-9) << name << " t = " << t;
        }
    }
}

// A force m g upwards at the centre of mass (point given in the body's frame) cancels gravity:
// tau = I_O q'' exactly. A follower force (2, 0, 0) N in body axes at the tip (0, -1, 0) adds the
// constant moment +2 N m (the tangential push), so tau = I_O q'' - 2.
TEST(ExternalLoads, ForceAtTheCentreOfMassCancelsGravityAndAFollowerForceIsTangential) {
    const ModelDescription base = driven(load("simple_pendulum"));
    ExternalLoad up;
    up.name = "antigravity";
    up.body = "bob";
    up.bodyIndex = 0;
    up.hasForce = true;
    up.force = {TimeFunction::constant(0), TimeFunction::constant(kG), TimeFunction::constant(0)};
    up.pointFrame = 0;
    up.point = {TimeFunction::constant(0), TimeFunction::constant(-1), TimeFunction::constant(0)};
    ExternalLoad follower = up;
    follower.name = "follower";
    follower.forceFrame = 0;
    follower.force = {TimeFunction::constant(2), TimeFunction::constant(0), TimeFunction::constant(0)};
    for (const auto& [name, make] : kFormulations) {
        ModelDescription d = base;
        d.externalLoads = {up};
        auto f = make(d);
        d.externalLoads = {up, follower};
        auto g = make(d);
        for (double t : {0.1, 0.8, 1.4}) {
            const double qdd = base.drivers[0].angle.secondDerivative(t);
            EXPECT_NEAR(f->calcInverseDynamics(t, {}).driverEfforts[0], 1.001 * qdd, 1e-9) << name << " t = " << t;
            EXPECT_NEAR(g->calcInverseDynamics(t, {}).driverEfforts[0], 1.001 * qdd - 2, 1e-9) << name << " t = " << t;
        }
    }
}

// double_pendulum_3d.yaml (spherical + universal, 5 coordinates, all driven): on `lower` a force
// given in `upper`'s axes at a point moving in `lower`'s frame, and a couple in `upper`'s axes.
// The efforts' change times the rates is minus the load's power: sum_k dtau_k u_k =
// -(F . v_P + T . w_lower), with v_P the velocity of lower's material point at P, R_upper's columns
// from point locations, and w_lower = 1/2 sum_i a_i x a_i' (a_i lower's axes, a_i' from point
// velocities). Both formulations give the same efforts.
TEST(ExternalLoads, VirtualPowerOnASpatialDoublePendulumAndTheFormulationsAgree) {
    const ModelDescription base = driven(load("double_pendulum_3d"));
    ModelDescription loaded = base;
    ExternalLoad L;
    L.name = "hand";
    L.body = "lower";
    L.bodyIndex = base.findBody("lower");
    L.forceFrame = base.findBody("upper");
    L.pointFrame = L.bodyIndex;
    L.hasForce = L.hasTorque = true;
    L.force = sinusoids(4.0, 3.0, 0.7);
    L.point = {TimeFunction::sinusoid(0.02, 0.03, 0.6, 0), TimeFunction::sinusoid(-0.3, 0.1, 0.5, 0),
               TimeFunction::sinusoid(0.01, 0.02, 0.9, 0)};
    L.torque = sinusoids(0.8, 0.6, 1.2);
    loaded.externalLoads = {L};
    std::vector<std::vector<double>> efforts[2];
    int which = 0;
    for (const auto& [name, make] : kFormulations) {
        auto f0 = make(base);
        auto f = make(loaded);
        for (double t : {0.2, 0.75, 1.3}) {
            const auto s0 = f0->calcInverseDynamics(t, {});
            const auto s = f->calcInverseDynamics(t, {});
            efforts[which].push_back(s.driverEfforts);
            double lhs = 0;
            for (std::size_t k = 0; k < s.u.size(); ++k) lhs += (s.driverEfforts[k] - s0.driverEfforts[k]) * s.u[k];
            const int up = L.forceFrame, lo = L.bodyIndex;
            const Vec3 o = f->calcPointLocation(up, {0, 0, 0});
            const Vec3 fB = at(L.force, t), tB = at(L.torque, t);
            Vec3 F{0, 0, 0}, T{0, 0, 0}, w{0, 0, 0};
            const Vec3 ol = f->calcPointLocation(lo, {0, 0, 0}), vl = f->calcPointVelocity(lo, {0, 0, 0});
            for (int i = 0; i < 3; ++i) {
                Vec3 e{0, 0, 0};
                e[static_cast<std::size_t>(i)] = 1;
                const Vec3 a = sub(f->calcPointLocation(up, e), o);  // upper's axis i in ground
                for (int c = 0; c < 3; ++c) F[c] += a[c] * fB[i], T[c] += a[c] * tB[i];
                const Vec3 b = sub(f->calcPointLocation(lo, e), ol), bd = sub(f->calcPointVelocity(lo, e), vl);
                const Vec3 bxbd = cross(b, bd);
                for (int c = 0; c < 3; ++c) w[c] += 0.5 * bxbd[c];
            }
            const Vec3 vP = f->calcPointVelocity(lo, at(L.point, t));
            EXPECT_NEAR(lhs, -(dot(F, vP) + dot(T, w)), 1e-8) << name << " t = " << t;
            EXPECT_GT(std::fabs(lhs), 0.1) << name << " t = " << t;  // the load does work
        }
        ++which;
    }
    for (std::size_t r = 0; r < efforts[0].size(); ++r)
        for (std::size_t k = 0; k < efforts[0][r].size(); ++k)
            EXPECT_NEAR(efforts[0][r][k], efforts[1][r][k], 1e-8) << "frame " << r << " coordinate " << k;
}
