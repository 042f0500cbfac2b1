#include "natural_coords/Kinematics.h"

#include "natural_coords/Constraints.h"

#include <cmath>
#include <sstream>

namespace fsim::nc {

void prepareMinimumNorm(Data& D) {
    if (D.minNormValid && D.minNormT == D.t && D.minNormQ == D.q &&
        D.minNormUsedRegularization == D.minNormRegularization)
        return;
    // eps = 1e-8 (1 + max diag G) by default (Data::minNormRegularization), diag G_cc = sum_r (dPhi_r/dq_c)^2.
    D.wn1.setZero();
    for (int r = 0; r < D.m; ++r)
        for (int k = 0; k < 2; ++k) {
            const int b = D.rowBody[r][k];
            if (b >= 0) D.wn1.segment<12>(12 * b) += D.jac.row(r).segment<12>(12 * k).transpose().cwiseAbs2();
        }
    const double eps = D.minNormRegularization * (1.0 + D.wn1.maxCoeff());
    D.minNormA.assemble(D.jac, 1.0, false, eps);
    D.minNormA.factorize();
    D.minNormValid = true;
    D.minNormT = D.t;
    D.minNormQ = D.q;
    D.minNormUsedRegularization = D.minNormRegularization;
}

int minimumNormCorrection(Data& D, const VecX& rhs, VecX& x, int maxSteps) {
    // A factorisation made at another (t, q) serves a refined solve when the caller allows it
    // (Data::minNormReuse): it is refreshed as soon as a step shrinks the residual less than
    // tenfold. A single-step correction always takes a current one.
    bool stale =
        D.minNormReuse && maxSteps > 1 && D.minNormValid && D.minNormUsedRegularization == D.minNormRegularization;
    if (stale) stale = !(D.minNormT == D.t && D.minNormQ == D.q);
    else prepareMinimumNorm(D);
    // r = rhs - Phi_q x; x += (eps I + G)^{-1} Phi_q^T r, repeated until r stops shrinking.
    const double scale = 1.0 + rhs.lpNorm<Eigen::Infinity>();
    double prev = INFINITY;
    int k = 0;
    for (; k < maxSteps; ++k) {
        applyJacobian(D, x, D.wm1);
        D.wm1 = rhs - D.wm1;
        const double res = D.wm1.lpNorm<Eigen::Infinity>();
        if (res <= 1e-15 * scale) break;
        // Above 1e-13 of the right-hand side a slow step is the old metric's; below, round-off.
        if (stale && res > 0.1 * prev && res > 1e-13 * scale) {
            prepareMinimumNorm(D);
            stale = false;
        } else if (res > 0.5 * prev) {
            break;
        }
        prev = res;
        applyJacobianTranspose(D, D.wm1, D.wn1);
        D.minNormA.solve(D.wn1, D.wn2);
        x += D.wn2;
    }
    return k;
}

int assemblePositions(const Model& model, Data& D, double t, const KinematicsOptions& opt) {
    D.t = t;
    double res = 0;
    for (int it = 0; it <= opt.maxIterations; ++it) {
        evaluateConstraints(model, D);
        res = D.phi.lpNorm<Eigen::Infinity>();
        if (res <= opt.tolerance) {
            D.iterations = it;
            return it;
        }
        if (!std::isfinite(res) || it == opt.maxIterations) break;
        D.wn3.setZero();
        D.wm2 = -D.phi;
        minimumNormCorrection(D, D.wm2, D.wn3, opt.correctionSteps);
        D.q += D.wn3;
    }
    int worst = 0;
    D.phi.cwiseAbs().maxCoeff(&worst);
    std::ostringstream s;
    s << "natural_coords: cannot assemble the model at t = " << t << " s: after " << opt.maxIterations
      << " Newton-Raphson iterations |Phi|_inf = " << res << " (tolerance " << opt.tolerance
      << "), largest in constraint '" << model.rows()[worst].label << "' = " << D.phi[worst];
    throw AssemblyError(s.str(), res);
}

void solveVelocities(const Model& model, Data& D) {
    evaluateConstraints(model, D);
    D.wm2 = -D.phit;
    minimumNormCorrection(D, D.wm2, D.qd);
}

void solveAccelerations(const Model& model, Data& D) {
    evaluateConstraints(model, D);  // gamma depends on qd
    D.wm2 = D.gamma;
    minimumNormCorrection(D, D.wm2, D.qdd);
}

void predictState(Data& D, double tNew) {
    const double dt = tNew - D.t;
    D.q += dt * D.qd + (0.5 * dt * dt) * D.qdd;
    D.qd += dt * D.qdd;
}

int solveKinematics(const Model& model, Data& D, double t, const KinematicsOptions& opt) {
    const int it = assemblePositions(model, D, t, opt);
    solveVelocities(model, D);
    solveAccelerations(model, D);
    return it;
}

double positionViolation(const Model& model, Data& D) {
    evaluateConstraints(model, D);
    return D.phi.lpNorm<Eigen::Infinity>();
}

double velocityViolation(const Model& model, Data& D) {
    evaluateConstraints(model, D);
    applyJacobian(D, D.qd, D.wm1);
    return (D.wm1 + D.phit).lpNorm<Eigen::Infinity>();
}

}  // namespace fsim::nc
