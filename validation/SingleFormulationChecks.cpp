// The checks of a model only the Simbody formulation expresses (planar and custom joints,
// coordinate couplers): no second formulation to compare with, so each check compares it with a
// reference computed without it from the description and its own positions.
#include "validation/ModelRunner.h"
#include "validation/ReferenceKinematics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fsim::validation::detail {

namespace {

/// The tree configurations: the initial state, then offsets of 0.6 rad (0.06 m for a translational
/// coordinate) times sines, rates 1.5 rad/s (0.15 m/s) times cosines; coupled coordinates follow.
void configuration(const ModelDescription& d, const std::vector<CoordinateRef>& layout, int k, std::vector<double>& q,
                   std::vector<double>& u) {
    for (std::size_t c = 0; c < layout.size(); ++c) {
        const model::Joint& j = d.joints[static_cast<std::size_t>(layout[c].joint)];
        const std::size_t i = static_cast<std::size_t>(layout[c].coordinate);
        const double s = j.motion[i] == model::MotionType::Translational ? 0.1 : 1.0;
        q[c] = j.initialAngles[i] + (k > 0 ? s * 0.6 * std::sin(1.7 * k + 2.3 * c + 0.5) : 0.0);
        u[c] = k > 0 ? s * 1.5 * std::cos(1.1 * k + 0.9 * c) : j.initialRates[i];
    }
    // On the couplers: q_dep = f(q_ind), u_dep = f'(q_ind) u_ind (couplers do not chain).
    for (const model::CoordinateCoupler& cp : d.couplers) {
        const int dep = findCoordinate(layout, cp.dependentJoint, cp.dependentCoordinate);
        const int ind = findCoordinate(layout, cp.independentJoint, cp.independentCoordinate);
        const std::size_t a = static_cast<std::size_t>(dep), b = static_cast<std::size_t>(ind);
        q[a] = cp.function.evaluate(q[b]);
        u[a] = cp.function.evaluate(q[b], 1) * u[b];
    }
}

Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// Kinetic and gravitational energy of the bodies at the formulation's current state, from the
/// positions and velocities of four points per body (origin and the unit points on its axes):
/// T = sum 1/2 m |v_com|^2 + 1/2 w_B . I w_B, w = 1/2 sum_k r_k x (v_k - v_0); V = -sum m g . p_com.
void energies(const ModelDescription& d, const Formulation& f, double& T, double& V) {
    T = V = 0;
    for (int b = 0; b < static_cast<int>(d.bodies.size()); ++b) {
        const model::Body& body = d.bodies[static_cast<std::size_t>(b)];
        const Vec3 o = f.calcPointLocation(b, {0, 0, 0}), v0 = f.calcPointVelocity(b, {0, 0, 0});
        Vec3 r[3], w{0, 0, 0};
        for (int k = 0; k < 3; ++k) {
            Vec3 e{0, 0, 0};
            e[static_cast<std::size_t>(k)] = 1;
            r[k] = minus(f.calcPointLocation(b, e), o);
            const Vec3 c = cross(r[k], minus(f.calcPointVelocity(b, e), v0));
            for (int x = 0; x < 3; ++x) w[static_cast<std::size_t>(x)] += 0.5 * c[static_cast<std::size_t>(x)];
        }
        const Vec3 wB{dot(r[0], w), dot(r[1], w), dot(r[2], w)};  // R^T w
        const Vec3 vc = f.calcPointVelocity(b, body.centerOfMass), pc = f.calcPointLocation(b, body.centerOfMass);
        double Iw = 0;
        for (std::size_t i = 0; i < 3; ++i)
            for (std::size_t k = 0; k < 3; ++k) Iw += wB[i] * body.inertia[i][k] * wB[k];
        T += 0.5 * body.mass * dot(vc, vc) + 0.5 * Iw;
        V -= body.mass * dot(d.gravity, pc);
    }
}

}  // namespace

template <class Body>
void ModelRunner::single(const std::vector<Spec>& specs, Body&& body) {
    std::string reason;
    bool unavailable = false;
    try {
        std::vector<CheckResult> out = body(specs);
        for (auto& c : out) r_.checks.push_back(std::move(c));
        return;
    } catch (const CallError& e) {
        reason = e.what();
        unavailable = e.unavailable;
    } catch (const std::exception& e) {
        reason = fmt::format("the suite failed: {}", e.what());
    }
    for (const Spec& sp : specs) r_.checks.push_back(unrunCheck(sp, unavailable, reason));
}

bool ModelRunner::simbodyOnlyModel() const {
    if (!d_.couplers.empty()) return true;
    return std::any_of(d_.joints.begin(), d_.joints.end(), [](const model::Joint& j) {
        return j.type == model::JointType::Planar || j.type == model::JointType::Custom;
    });
}

void ModelRunner::simbodyAlone() {
    notApplicable(
        fmt::format("every comparison of the two formulations: {}; the {} formulation is checked against "
                    "references of its own instead (reference.*)",
                    makeError_[1], kFormulationA));
    if (!tree()) {
        notApplicable("reference.*: the references are composed along a tree; the model has closed loops");
        return;
    }
    if (wants("kinematics")) referenceKinematics();
    if (wants("id")) lagrangeInverseDynamics();
}

void ModelRunner::referenceKinematics() {
    const double h = 1e-6;
    std::vector<Spec> specs;
    specs.push_back({"reference.points",
                     "positions of every body's origin, centre of mass and named points and of every muscle path point "
                     "against the description's forward kinematics composed joint by joint without a formulation "
                     "(validation/ReferenceKinematics.h; figures: simbody solid, the reference dashed)",
                     "m", "same coordinates in, two independent compositions of the same transforms: round-off only",
                     1e-9});
    specs.push_back({"reference.point_velocities",
                     fmt::format("velocities of the same points against central differences of the formulation's "
                                 "own positions along the rates (step {:g} s)",
                                 h),
                     "m/s",
                     "the difference's error is h^2/6 |p'''| (~1e-12 m/s) plus round-off 1e-16 m / 1e-6 s; 1e-7 m/s "
                     "leaves room for both",
                     1e-7});
    if (!d_.muscles.empty())
        specs.push_back({"reference.moment_arms",
                         "moment arms r = -dL/dq_k of every muscle about every coordinate against central differences "
                         "of the formulation's path lengths (step 1e-6)",
                         "m", "difference error ~ h^2 L''' ~ 1e-12 m plus round-off; 1e-7 m", 1e-7});
    single(specs, [&](const std::vector<Spec>& sp) {
        Comparison pos("configuration", "configuration", "position [m]"),
            vel("configuration", "configuration", "velocity [m/s]"),
            arm("configuration", "configuration", "moment arm [m]");
        const std::size_t nq = layout_.size();
        const int n = std::max(1, s_.configurations);
        Formulation& f = *f_[0];
        for (int k = 0; k < n; ++k) {
            std::vector<double> q(nq), u(nq);
            configuration(d_, layout_, k, q, u);
            for (Comparison* c : {&pos, &vel, &arm}) c->sample(k);
            const std::vector<RefFrame> ref = referenceBodyFrames(d_, q);
            std::vector<double> qp = q, qm = q;
            for (std::size_t c = 0; c < nq; ++c) {
                qp[c] += h * u[c];
                qm[c] -= h * u[c];
            }
            std::vector<Vec3> plus, less;
            call(0, "setState", [&] { f.setState(t0(), qp, u); });
            for (const PointRef& p : points_) plus.push_back(f.calcPointLocation(p.body, p.p));
            call(0, "setState", [&] { f.setState(t0(), qm, u); });
            for (const PointRef& p : points_) less.push_back(f.calcPointLocation(p.body, p.p));
            call(0, "setState", [&] { f.setState(t0(), q, u); });
            for (std::size_t i = 0; i < points_.size(); ++i) {
                const PointRef& p = points_[i];
                pos.add(p.label, call(0, "calcPointLocation", [&] { return f.calcPointLocation(p.body, p.p); }),
                        referencePoint(ref, p.body, p.p));
                const Vec3 diff = minus(plus[i], less[i]);
                vel.add(p.label, call(0, "calcPointVelocity", [&] { return f.calcPointVelocity(p.body, p.p); }),
                        Vec3{diff[0] / (2 * h), diff[1] / (2 * h), diff[2] / (2 * h)});
            }
            for (int m = 0; m < static_cast<int>(d_.muscles.size()); ++m)
                for (std::size_t c = 0; c < nq; ++c) {
                    const double r = call(0, "calcMomentArm", [&] { return f.calcMomentArm(m, static_cast<int>(c)); });
                    std::vector<double> a = q, b = q;
                    a[c] += h;
                    b[c] -= h;
                    f.setState(t0(), a, u);
                    const double La = f.calcMuscleLength(m);
                    f.setState(t0(), b, u);
                    const double Lb = f.calcMuscleLength(m);
                    f.setState(t0(), q, u);
                    arm.add(d_.muscles[static_cast<std::size_t>(m)].parameters.name + "/" + layout_[c].label, r,
                            -(La - Lb) / (2 * h));
                }
        }
        std::vector<CheckResult> out;
        for (const Spec& s : sp)
            out.push_back(s.name == "reference.points"             ? pos.finish(s)
                          : s.name == "reference.point_velocities" ? vel.finish(s)
                                                                   : arm.finish(s));
        return out;
    });
}

void ModelRunner::lagrangeInverseDynamics() {
    std::vector<bool> driven(layout_.size(), false);
    for (const model::Driver& dr : d_.drivers) {
        const int k = findCoordinate(layout_, dr.jointIndex, dr.coordinate);
        if (k >= 0) driven[static_cast<std::size_t>(k)] = true;
    }
    const bool all = !d_.drivers.empty() && std::all_of(driven.begin(), driven.end(), [](bool x) { return x; });
    if (!all || !d_.loads.empty() || !d_.couplers.empty()) {
        notApplicable(
            "reference.lagrange_efforts: Lagrange's equations stand for the driver efforts when every coordinate is "
            "driven and nothing but gravity and the muscles acts (no loads or couplers)");
        return;
    }
    const std::vector<double> act(d_.muscles.size(), s_.idActivation);
    const double h = 1e-4, dq = 1e-6, du = 1e-3;
    std::vector<Spec> specs;
    specs.push_back({"reference.lagrange_efforts",
                     fmt::format("driver efforts (inverse dynamics) against Lagrange's equations Q_k = d/dt dT/du_k - "
                                 "dT/dq_k + dV/dq_k - sum_m F_m r_mk, T and V summed from the bodies' masses and "
                                 "inertias at the formulation's point positions and velocities, the derivatives by "
                                 "central differences (time {:g} s, q {:g}, u {:g}), F_m = a F^_CE + F_PE of each "
                                 "muscle at activation {} and r_mk its moment arm; {} instants over {} s",
                                 h, dq, du, s_.idActivation, std::max(2, s_.drivenConfigurations), drivenSpan()),
                     "N m",
                     "difference errors ~1e-9 of the efforts (h^2 terms, round-off of T over 1e-6); 1e-6 of "
                     "the largest effort (at least 1e-6)",
                     kNaN});
    single(specs, [&](const std::vector<Spec>& sp) {
        Formulation& f = *f_[0];
        Comparison eff("time [s]", "t", "driver effort [N m]");
        const std::size_t nq = layout_.size();
        const int n = std::max(2, s_.drivenConfigurations);
        auto momenta = [&](double t) {  // dT/du_k at the driven state at t (T is quadratic in u)
            const Sample s = call(0, "setDrivenState", [&] { return f.setDrivenState(t); });
            std::vector<double> p(nq);
            for (std::size_t k = 0; k < nq; ++k) {
                double T[2], V;
                for (int side = 0; side < 2; ++side) {
                    std::vector<double> u = s.u;
                    u[k] += side ? -du : du;
                    f.setState(t, s.q, u);
                    energies(d_, f, T[side], V);
                }
                p[k] = (T[0] - T[1]) / (2 * du);
            }
            return p;
        };
        for (int i = 0; i < n; ++i) {
            const double t = t0() + drivenSpan() * (0.1 + 0.8 * i / (n - 1));
            const std::vector<double> pp = momenta(t + h), pm = momenta(t - h);
            // The muscles' generalized forces at the driven state: F_m r_mk.
            const Sample driven = call(0, "setDrivenState", [&] { return f.setDrivenState(t); });
            std::vector<double> muscleQ(nq, 0.0);
            for (int m = 0; m < static_cast<int>(d_.muscles.size()); ++m) {
                const MuscleSample& ms = driven.muscles[static_cast<std::size_t>(m)];
                const double F = s_.idActivation * ms.maxContractileForce + ms.passiveForce;
                for (std::size_t c = 0; c < nq; ++c)
                    muscleQ[c] += F * call(0, "calcMomentArm", [&] { return f.calcMomentArm(m, static_cast<int>(c)); });
            }
            const InverseDynamicsSample id =
                call(0, "calcInverseDynamics", [&] { return f.calcInverseDynamics(t, act); });
            eff.sample(t);
            for (std::size_t dr = 0; dr < d_.drivers.size(); ++dr) {
                const int k = findCoordinate(layout_, d_.drivers[dr].jointIndex, d_.drivers[dr].coordinate);
                const std::size_t c = static_cast<std::size_t>(k);
                double L[2];
                for (int side = 0; side < 2; ++side) {
                    std::vector<double> q = id.q;
                    q[c] += side ? -dq : dq;
                    f.setState(t, q, id.u);
                    double T, V;
                    energies(d_, f, T, V);
                    L[side] = T - V;
                }
                const double Q = (pp[c] - pm[c]) / (2 * h) - (L[0] - L[1]) / (2 * dq) - muscleQ[c];
                eff.add(d_.drivers[dr].name, id.driverEfforts[dr], Q);
            }
        }
        Spec s = sp[0];
        s.tolerance = relativeTolerance(eff, 1e-6, 1e-6);
        return std::vector<CheckResult>{eff.finish(s)};
    });
}

}  // namespace fsim::validation::detail
