#include "natural_coords/ForwardDynamics.h"

#include "natural_coords/Constraints.h"
#include "natural_coords/Forces.h"
#include "natural_coords/Kinematics.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsim::nc {

namespace {
/// x <- argmin 1/2 (x - x*)^T M (x - x*) s.t. Phi_q x = sign * rhs, starting from x = x*, with
/// A = M + ca Phi_q^T Phi_q factorised. Augmented-Lagrangian iterations in residual form (so
/// round-off of the solve is corrected too):
///   A dx = M (x* - x) - Phi_q^T (mu + ca (Phi_q x - sign rhs)),  x += dx,
///   mu += ca (Phi_q x - sign rhs).
/// The first iteration is the classic single penalty projection. The constraint residual that
/// ends one iteration starts the next (one Jacobian product per iteration, in wm1).
void projectOnto(const Model& model, Data& D, const VecX& Mxstar, const VecX& rhs, double sign, double ca, VecX& x) {
    D.wm2.setZero();  // mu
    applyJacobian(D, x, D.wm1);
    D.wm1 -= sign * rhs;
    for (int k = 0; k < 8; ++k) {
        D.wm1 = D.wm2 + ca * D.wm1;
        applyJacobianTranspose(D, D.wm1, D.wn1);
        multiplyMass(model, x, D.wn2);
        D.wn1 = Mxstar - D.wn2 - D.wn1;
        D.A.solve(D.wn1, D.wn2);
        x += D.wn2;
        applyJacobian(D, x, D.wm1);
        D.wm1 -= sign * rhs;
        D.wm2 += ca * D.wm1;
        const double xs = 1.0 + x.lpNorm<Eigen::Infinity>();
        if (D.wm1.lpNorm<Eigen::Infinity>() <= 1e-14 * xs && D.wn2.lpNorm<Eigen::Infinity>() <= 1e-12 * xs) break;
    }
}

/// Muscle part of the Newton tangent of f = c [M q'' + ... - g]: g_m = F(L, L') G with
/// L' = -G . q', q' = 2/h q - qhat', so -c dg_m/dq ~ (h/2 dF/dL' + h^2/4 dF/dL) G G^T (the
/// change of G with q is left out). Only the positive (stabilising) part of dF/dL is used so
/// that A stays positive definite.
void addMuscleTangent(Data& D, double h) {
    for (int mi = 0; mi < D.nm; ++mi) {
        const double w =
            0.5 * h * std::max(0.0, D.tensionRate[mi]) + 0.25 * h * h * std::max(0.0, D.tensionStiffness[mi]);
        if (w <= 0) continue;
        // The compact blocks (Data.h): bodies ascending, as the system matrix orders them.
        D.A.addRankOne(mi, D.unitTensionBlocks.data() + 12 * D.muscleBodyStart[mi], w);
    }
}

double maxMassDiagonal(const Model& model) {
    double mx = 0;
    for (const Body& b : model.bodies())
        for (int i = 0; i < 4; ++i) mx = std::max(mx, b.mbar[5 * i]);
    return mx;
}
}  // namespace

void computeAccelerations(const Model& model, Data& D, const BaumgarteOptions& opt) {
    evaluateConstraints(model, D);
    computeForces(model, D);
    // gamma_B = gamma - 2 alpha (Phi_q q' + Phi_t) - beta^2 Phi   -> wm2 (without the
    // feedback terms, alpha = beta = 0 as in the error-controlled integrator, gamma_B = gamma:
    // no Jacobian product for a term multiplied by zero).
    if (opt.alpha == 0.0 && opt.beta == 0.0) {
        D.wm2 = D.gamma;
    } else {
        applyJacobian(D, D.qd, D.wm1);
        D.wm2 = D.gamma - 2.0 * opt.alpha * (D.wm1 + D.phit) - opt.beta * opt.beta * D.phi;
    }
    const double a = opt.penalty > 0 ? opt.penalty : 1e6 * maxMassDiagonal(model);
    D.minNormValid = false;
    D.A.assemble(D.jac, a, true, 0.0);
    D.A.factorize();
    const double scale = 1.0 + D.wm2.lpNorm<Eigen::Infinity>();
    // Residual form, warm-started from data.qdd and data.lambda:
    //   A dq'' = g - M q'' - Phi_q^T (lambda + a r_c),  r_c = Phi_q q'' - gamma_B,
    //   q'' += dq'',  lambda += a r_c(new).
    // r_c(new) of one iteration is the r_c the next one starts from: one Jacobian product per
    // iteration, kept in wm1.
    //
    // Stopped when the constraint residual meets the tolerance and q'' is converged to
    // 1e-12 (1 + |q''|_inf): either the update itself is that small, or its contraction
    // theta = |dq''_k| / |dq''_{k-1}| < 1 bounds the error left, theta / (1 - theta) |dq''_k| (the
    // simplified-Newton test of Hairer & Wanner, Solving ODEs II, IV.8). The iteration contracts
    // by ~M / (a sigma_min(Phi_q)^2) ~ 1e-6 each time, so the second update already predicts the
    // error left at ~1e-6 of itself: two iterations from the warm start where testing the update
    // alone took a third (on the elbow arm 2.01 per evaluation instead of 2.99).
    applyJacobian(D, D.qdd, D.wm1);
    D.wm1 -= D.wm2;
    double dqPrev = 0;
    int it = 0;
    for (; it < opt.maxIterations; ++it) {
        D.wm1 = D.lambda + a * D.wm1;
        applyJacobianTranspose(D, D.wm1, D.wn1);
        multiplyMass(model, D.qdd, D.wn2);
        D.wn1 = D.g - D.wn2 - D.wn1;
        D.A.solve(D.wn1, D.wn2);
        D.qdd += D.wn2;
        applyJacobian(D, D.qdd, D.wm1);
        D.wm1 -= D.wm2;  // constraint residual
        D.lambda += a * D.wm1;
        const double dq = D.wn2.lpNorm<Eigen::Infinity>();
        const double tolQdd = 1e-12 * (1.0 + D.qdd.lpNorm<Eigen::Infinity>());
        const bool qddConverged = dq <= tolQdd || (it > 0 && dq < dqPrev && dq * dq <= tolQdd * (dqPrev - dq));
        if (qddConverged && D.wm1.lpNorm<Eigen::Infinity>() <= opt.tolerance * scale) break;
        dqPrev = dq;
    }
    D.iterations = it + 1;
}

void stepBaumgarteRK4(const Model& model, Data& D, double h, const BaumgarteOptions& opt) {
    const double t0 = D.t;
    D.rkQ = D.q;
    D.rkQd = D.qd;
    static const double c[4] = {0.0, 0.5, 0.5, 1.0};
    for (int s = 0; s < 4; ++s) {
        if (s > 0) {
            D.q = D.rkQ + (c[s] * h) * D.rkK[s - 1];
            D.qd = D.rkQd + (c[s] * h) * D.rkKd[s - 1];
        }
        D.t = t0 + c[s] * h;
        computeAccelerations(model, D, opt);
        D.rkK[s] = D.qd;
        D.rkKd[s] = D.qdd;
    }
    D.q = D.rkQ + (h / 6.0) * (D.rkK[0] + 2.0 * D.rkK[1] + 2.0 * D.rkK[2] + D.rkK[3]);
    D.qd = D.rkQd + (h / 6.0) * (D.rkKd[0] + 2.0 * D.rkKd[1] + 2.0 * D.rkKd[2] + D.rkKd[3]);
    D.t = t0 + h;
    computeAccelerations(model, D, opt);
}

int stepAugmentedLagrangian(const Model& model, Data& D, double h, const AugmentedLagrangianOptions& opt) {
    const double c = h * h / 4.0;
    const double alpha = opt.penalty > 0 ? opt.penalty : 1e4 * maxMassDiagonal(model) / c;
    D.qhatd = (2.0 / h) * D.q + D.qd;
    D.qhatdd = (4.0 / (h * h)) * D.q + (4.0 / h) * D.qd + D.qdd;
    D.q += h * D.qd + (0.5 * h * h) * D.qdd;  // predictor
    D.t += h;
    int it = 0;
    double dq = INFINITY, dqPrev = INFINITY;
    for (; it < opt.maxIterations; ++it) {
        D.qd = (2.0 / h) * D.q - D.qhatd;
        D.qdd = (4.0 / (h * h)) * D.q - D.qhatdd;
        evaluateConstraints(model, D);
        computeForces(model, D);
        if (it > 0) D.lambda += alpha * D.phi;
        // f = c [M q'' + Phi_q^T (alpha Phi + lambda) - g]
        multiplyMass(model, D.qdd, D.wn1);
        D.wm1 = alpha * D.phi + D.lambda;
        applyJacobianTranspose(D, D.wm1, D.wn2);
        D.wn1 = c * (D.wn1 + D.wn2 - D.g);
        // Modified Newton: one factorisation per step, refreshed only if convergence is slow.
        if (it == 0 || dq > 0.25 * dqPrev) {
            D.minNormValid = false;
            D.A.assemble(D.jac, c * alpha, true, 0.0);
            addMuscleTangent(D, h);
            D.A.factorize();
        }
        D.A.solve(D.wn1, D.wn2);
        D.q -= D.wn2;
        dqPrev = it == 0 ? INFINITY : dq;
        dq = D.wn2.lpNorm<Eigen::Infinity>();
        if (!std::isfinite(dq) || (it >= 3 && dq > 10.0 * dqPrev)) {
            std::ostringstream s;
            s << "natural_coords: augmented-Lagrangian Newton iteration diverged at t = " << D.t
              << " s (|dq|_inf = " << dq << "); reduce the step h = " << h << " s";
            throw std::runtime_error(s.str());
        }
        if (dq <= opt.tolerance * (1.0 + D.q.lpNorm<Eigen::Infinity>())) break;
    }
    if (it == opt.maxIterations) {
        std::ostringstream s;
        s << "natural_coords: augmented-Lagrangian step did not converge at t = " << D.t << " s: |dq|_inf = " << dq
          << " after " << opt.maxIterations << " iterations (reduce the step h = " << h << " s)";
        throw std::runtime_error(s.str());
    }
    // Final multiplier update and projections at the converged positions.
    D.qd = (2.0 / h) * D.q - D.qhatd;
    D.qdd = (4.0 / (h * h)) * D.q - D.qhatdd;
    evaluateConstraints(model, D);
    D.lambda += alpha * D.phi;
    D.A.assemble(D.jac, c * alpha, true, 0.0);
    D.A.factorize();
    // Velocity projection: min 1/2 (v - v*)^T M (v - v*) s.t. Phi_q v + Phi_t = 0, by
    // augmented-Lagrangian iterations on the factorised A (the first one is the classic
    // single penalty projection; the rest remove its O(M / (c alpha)) residual).
    multiplyMass(model, D.qd, D.wn3);  // M v*
    projectOnto(model, D, D.wn3, D.phit, -1.0, c * alpha, D.qd);
    evaluateConstraints(model, D);      // gamma with the projected velocities
    multiplyMass(model, D.qdd, D.wn3);  // M a*
    projectOnto(model, D, D.wn3, D.gamma, 1.0, c * alpha, D.qdd);
    D.iterations = it + 1;
    return it + 1;
}

namespace {
// Dormand-Prince 5(4): nodes, stage coefficients (row s: a[s][0..s-1]; row 6 = the fifth-order
// weights b), and the error weights b - b* (b* the embedded fourth-order solution).
constexpr double kC[7] = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};
constexpr double kA[7][6] = {{0, 0, 0, 0, 0, 0},
                             {1.0 / 5, 0, 0, 0, 0, 0},
                             {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
                             {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
                             {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
                             {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0},
                             {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
constexpr double kE[7] = {71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
}  // namespace

AdaptiveIntegrator::AdaptiveIntegrator(const Model& model, Data& data, const AdaptiveOptions& opt)
    : model_(model), d_(data), opt_(opt) {
    if (!(opt_.accuracy > 0) || !(opt_.maxStep > 0) || !(opt_.minStep > 0))
        throw std::invalid_argument("natural_coords: AdaptiveIntegrator needs accuracy, maxStep and minStep > 0");
    if (!(opt_.projectionTolerance > 0)) opt_.projectionTolerance = std::min(1e-9, 0.01 * opt_.accuracy);
    exact_.alpha = exact_.beta = 0.0;
    const Eigen::Index n = data.q.size();
    q0_.setZero(n);
    qd0_.setZero(n);
    errQ_.setZero(n);
    errV_.setZero(n);
    dq_.setZero(n);
    zero_.setZero(n);
    mx_.setZero(n);
    for (int s = 0; s < 7; ++s) {
        kq_[s].setZero(n);
        kv_[s].setZero(n);
    }
}

void AdaptiveIntegrator::evaluate(const Prepare& prepare, double t, const VecX& y, VecX& ydot) {
    d_.t = t;
    if (prepare) prepare(d_, t, y, ydot);
    computeAccelerations(model_, d_, exact_);
    ++evaluations_;
}

void AdaptiveIntegrator::project() {
    // With A = M + a Phi_q^T Phi_q factorised by the last evaluation (at this step's end, before
    // the projection; Phi, Phi_q and Phi_t of that state in data): positions by Newton on
    // Phi(q) = 0, each correction the kinetic-metric minimum (projectOnto with x* = 0), then the
    // velocities as in stepAugmentedLagrangian. A is that of a state within the truncation error
    // of the projected one, which projectOnto's residual-form iterations absorb. q'' is left at
    // the unprojected state's (it differs by the order of the correction, far below the step's
    // local error, and only starts the next step).
    const double a = 1e6 * maxMassDiagonal(model_);
    const double phiTarget = 0.01 * opt_.projectionTolerance;
    for (int it = 0; it < 4 && d_.phi.lpNorm<Eigen::Infinity>() > phiTarget; ++it) {
        dq_.setZero();
        projectOnto(model_, d_, zero_, d_.phi, -1.0, a, dq_);
        d_.q += dq_;
        evaluateConstraints(model_, d_);
    }
    multiplyMass(model_, d_.qd, mx_);
    projectOnto(model_, d_, mx_, d_.phit, -1.0, a, d_.qd);
    ++projections_;
}

void AdaptiveIntegrator::initialize(const VecX& y0, const Prepare& prepare) {
    const Eigen::Index m = y0.size();
    y_ = y0;
    y0_.setZero(m);
    ys_.setZero(m);
    errY_.setZero(m);
    for (int s = 0; s < 7; ++s) ky_[s].setZero(m);
    evaluate(prepare, d_.t, y_, ky_[6]);
    // A first step that a fifth-order method meets the accuracy with on a motion of ~1 s time
    // scale; the controller corrects it within a few steps.
    h_ = std::min(opt_.maxStep, 0.05 * std::pow(opt_.accuracy, 0.2));
    initialized_ = true;
}

void AdaptiveIntegrator::advanceTo(double tEnd, const Prepare& prepare, const Accepted& accepted) {
    if (!initialized_) throw std::logic_error("natural_coords: AdaptiveIntegrator::advanceTo before initialize");
    const Eigen::Index n = d_.q.size(), m = y_.size();
    long taken = 0;
    while (d_.t < tEnd - 1e-12 * (1.0 + std::fabs(tEnd))) {
        const double t = d_.t;
        double h = std::min(h_, opt_.maxStep);
        const bool last = t + 1.1 * h >= tEnd;
        if (last) h = tEnd - t;
        // Stage 1 is the derivative at the step start (the last stage of the previous step, or
        // the evaluation after a projection or initialize).
        q0_ = d_.q;
        qd0_ = d_.qd;
        y0_ = y_;
        kq_[0] = d_.qd;
        kv_[0] = d_.qdd;
        ky_[0] = ky_[6];
        for (int s = 1; s < 7; ++s) {
            d_.q = q0_;
            d_.qd = qd0_;
            ys_ = y0_;
            for (int j = 0; j < s; ++j) {
                if (kA[s][j] == 0.0) continue;
                d_.q += (h * kA[s][j]) * kq_[j];
                d_.qd += (h * kA[s][j]) * kv_[j];
                ys_ += (h * kA[s][j]) * ky_[j];
            }
            evaluate(prepare, t + kC[s] * h, ys_, ky_[s]);
            kq_[s] = d_.qd;
            kv_[s] = d_.qdd;
        }
        errQ_.setZero();
        errV_.setZero();
        errY_.setZero();
        for (int j = 0; j < 7; ++j) {
            if (kE[j] == 0.0) continue;
            errQ_ += (h * kE[j]) * kq_[j];
            errV_ += (h * kE[j]) * kv_[j];
            errY_ += (h * kE[j]) * ky_[j];
        }
        double sum = 0;
        for (Eigen::Index i = 0; i < n; ++i) {
            const double wq = opt_.accuracy * (1.0 + std::max(std::fabs(q0_[i]), std::fabs(d_.q[i])));
            const double wv = opt_.accuracy * (1.0 + std::max(std::fabs(qd0_[i]), std::fabs(d_.qd[i])));
            sum += (errQ_[i] / wq) * (errQ_[i] / wq) + (errV_[i] / wv) * (errV_[i] / wv);
        }
        for (Eigen::Index i = 0; i < m; ++i) {
            const double wy = opt_.accuracy * (1.0 + std::max(std::fabs(y0_[i]), std::fabs(ys_[i])));
            sum += (errY_[i] / wy) * (errY_[i] / wy);
        }
        const double err = std::sqrt(sum / static_cast<double>(std::max<Eigen::Index>(2 * n + m, 1)));
        if (!std::isfinite(err) || err > 1.0) {
            ++rejected_;
            d_.q = q0_;
            d_.qd = qd0_;
            d_.qdd = kv_[0];
            d_.t = t;
            ky_[6] = ky_[0];
            h_ = h * (std::isfinite(err) ? std::max(0.2, 0.9 * std::pow(err, -0.2)) : 0.2);
            if (h_ < opt_.minStep) {
                y_ = y0_;
                evaluate(prepare, t, y_, ky_[6]);  // leave data's inputs at the step start
                std::ostringstream s;
                s << "natural_coords: the error-controlled step fell below " << opt_.minStep << " s at t = " << t
                  << " s (accuracy " << opt_.accuracy << ")";
                throw std::runtime_error(s.str());
            }
            continue;
        }
        ++steps_;
        y_ = ys_;  // stage 7 is at the fifth-order solution
        d_.t = last ? tEnd : t + h;
        // Onto the constraints when the step left them by more than the tolerance. The forces
        // are not re-evaluated: the projection moves q and q' by less than the step's local error,
        // and the next step starts from the projected q' with the projected q''.
        // The last stage was evaluated at the step's end: Phi, Phi_q, Phi_t there are in data.
        applyJacobian(d_, d_.qd, d_.wm1);
        d_.wm1 += d_.phit;
        if (d_.phi.lpNorm<Eigen::Infinity>() > opt_.projectionTolerance ||
            d_.wm1.lpNorm<Eigen::Infinity>() > opt_.projectionTolerance)
            project();
        if (accepted) accepted(d_, t, d_.t, y_);
        const double grow = err > 0 ? std::min(5.0, std::max(0.2, 0.9 * std::pow(err, -0.2))) : 5.0;
        h_ = last ? std::max(h_, h * grow) : h * grow;
        if (++taken > opt_.maxSteps) {
            std::ostringstream s;
            s << "natural_coords: more than " << opt_.maxSteps << " steps to reach t = " << tEnd << " s";
            throw std::runtime_error(s.str());
        }
    }
}

DynamicsReport report(const Model& model, Data& D) {
    DynamicsReport r;
    r.time = D.t;
    r.kinetic = kineticEnergy(model, D);
    r.potential = potentialEnergy(model, D);
    r.energy = r.kinetic + r.potential;
    r.positionViolation = positionViolation(model, D);
    r.velocityViolation = velocityViolation(model, D);
    return r;
}

}  // namespace fsim::nc
