#include "ida/KktPolisher.h"

#include "ida/FrameTnlp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsim::ida {

namespace {
constexpr double kRegularization = 1e-12;
// max(m, |v|) that propagates NaN (std::max would drop it).
inline double maxAbs(double m, double v) {
    const double a = std::fabs(v);
    return (a <= m) ? m : a;
}
}  // namespace

KktPolisher::KktPolisher(const ProblemStructure& s, FrameTNLP& tnlp)
    : s_(s),
      t_(tnlp),
      n_(s.numVariables()),
      m_(s.numEqualities()),
      K_(n_ + m_, n_ + m_),
      rhs_(n_ + m_),
      sol_(n_ + m_),
      lu_(n_ + m_),
      g_(n_),
      hv_(s.numHessianNonzeros()),
      r_(m_),
      atl_(n_) {}

void KktPolisher::gradient(const std::vector<double>& x) {
    t_.eval_grad_f(n_, x.data(), true, g_.data());
}

void KktPolisher::hessian(const std::vector<double>& x) {
    t_.eval_h(n_, x.data(), true, 1.0, m_, nullptr, true, s_.numHessianNonzeros(), nullptr,
              nullptr, hv_.data());
}

void KktPolisher::identify(const double* x, const double* zL, const double* zU,
                           ActiveSet& active) const {
    const FrameProblem& f = *t_.frame();
    for (int i = 0; i < n_; ++i) {
        const double l = f.lower[i], u = f.upper[i];
        if (l == u) {
            active[i] = -1;
            continue;
        }
        const double range = (std::isfinite(l) && std::isfinite(u)) ? (u - l) : 1.0;
        const double near = 1e-4 * range;
        const double dl = x[i] - l, du = u - x[i];
        if (std::isfinite(l) && (dl <= near || dl < zL[i]) && dl <= du)
            active[i] = -1;
        else if (std::isfinite(u) && (du <= near || du < zU[i]))
            active[i] = +1;
        else
            active[i] = 0;
    }
}

int KktPolisher::worstMultiplier(const ActiveSet& active, double tol) const {
    const FrameProblem& f = *t_.frame();
    int worst = -1;
    double worstViolation = tol;
    for (int i = 0; i < n_; ++i) {
        if (active[i] == 0 || f.lower[i] == f.upper[i]) continue;
        const double z = g_[i] + atl_[i];
        const double violation = active[i] < 0 ? -z : z;  // a wrong sign is positive
        if (violation > worstViolation) {
            worstViolation = violation;
            worst = i;
        }
    }
    return worst;
}

KktPolisher::NewtonResult KktPolisher::newton(std::vector<double>& x, const ActiveSet& active,
                                              std::vector<double>& lambda, const Settings& st,
                                              int& iterations) {
    const FrameProblem& f = *t_.frame();
    const auto& jr = s_.jacobianRows();
    const auto& jc = s_.jacobianCols();
    const auto& hr = s_.hessianRows();
    const auto& hc = s_.hessianCols();
    const int N = n_ + m_;
    double lastStep = std::numeric_limits<double>::infinity();
    for (int it = 0;; ++it) {
        // Residuals at x: stationarity on free variables, A x - b.
        gradient(x);
        std::fill(atl_.begin(), atl_.end(), 0.0);
        for (int j = 0; j < m_; ++j) r_[j] = -f.rhs[j];
        for (std::size_t e = 0; e < jr.size(); ++e) {
            atl_[jc[e]] += f.jacobianValues[e] * lambda[jr[e]];
            r_[jr[e]] += f.jacobianValues[e] * x[jc[e]];
        }
        double gmax = 0, smax = 0, pmax = 0;
        for (int i = 0; i < n_; ++i) {
            if (active[i] != 0) continue;
            gmax = maxAbs(gmax, g_[i]);
            smax = maxAbs(smax, g_[i] + atl_[i]);
        }
        for (int j = 0; j < m_; ++j) pmax = maxAbs(pmax, r_[j]);
        if (!std::isfinite(smax) || !std::isfinite(pmax)) return NewtonResult::Failed;
        if (it > 0 && pmax > 0.01 * st.constraintTolerance) return NewtonResult::PrimalInfeasible;
        const bool withinTolerance = smax <= st.stationarityTolerance * std::max(1.0, gmax) &&
                                     pmax <= 0.01 * st.constraintTolerance;
        if (withinTolerance && lastStep <= st.stepTolerance) return NewtonResult::Converged;
        if (it >= st.maxNewtonIterations)
            return withinTolerance ? NewtonResult::Converged : NewtonResult::Failed;

        // KKT matrix in delta form for [dx; dlambda].
        hessian(x);
        K_.setZero();
        for (int i = 0; i < n_; ++i) {
            if (active[i] != 0) {
                K_(i, i) = 1.0;
                rhs_[i] = 0.0;
            } else {
                K_(i, i) = kRegularization;
                rhs_[i] = -(g_[i] + atl_[i]);
            }
        }
        for (std::size_t e = 0; e < hr.size(); ++e) {
            const int a = hr[e], b = hc[e];
            if (active[a] != 0 || active[b] != 0) continue;
            K_(a, b) += hv_[e];
            if (a != b) K_(b, a) += hv_[e];
        }
        for (std::size_t e = 0; e < jr.size(); ++e) {
            const int i = jc[e];
            if (active[i] != 0) continue;
            K_(n_ + jr[e], i) += f.jacobianValues[e];
            K_(i, n_ + jr[e]) += f.jacobianValues[e];
        }
        for (int j = 0; j < m_; ++j) {
            K_(n_ + j, n_ + j) = -kRegularization;
            rhs_[n_ + j] = -r_[j];
        }
        lu_.compute(K_);
        sol_.noalias() = lu_.solve(rhs_);
        for (int k = 0; k < N; ++k)
            if (!std::isfinite(sol_[k])) return NewtonResult::Failed;
        lastStep = 0;
        for (int i = 0; i < n_; ++i)
            if (active[i] == 0) {
                x[i] += sol_[i];
                lastStep = maxAbs(lastStep, sol_[i] / (1.0 + std::fabs(x[i])));
            }
        for (int j = 0; j < m_; ++j) lambda[j] += sol_[n_ + j];
        ++iterations;
    }
}

KktPolisher::Outcome KktPolisher::solve(std::vector<double>& x, ActiveSet& active,
                                        std::vector<double>& lambda, std::vector<double>& zL,
                                        std::vector<double>& zU, const Settings& st) {
    const FrameProblem& f = *t_.frame();
    Outcome out;
    // Active sets must be consistent with this frame's bounds.
    for (int i = 0; i < n_; ++i) {
        if (f.lower[i] == f.upper[i]) active[i] = -1;
        if (active[i] < 0 && !std::isfinite(f.lower[i])) active[i] = 0;
        if (active[i] > 0 && !std::isfinite(f.upper[i])) active[i] = 0;
    }
    for (;;) {
        for (int i = 0; i < n_; ++i) {
            if (active[i] < 0) x[i] = f.lower[i];
            if (active[i] > 0) x[i] = f.upper[i];
        }
        const NewtonResult nr = newton(x, active, lambda, st, out.newtonIterations);
        if (nr == NewtonResult::Failed) return out;
        if (nr == NewtonResult::PrimalInfeasible) {
            // Too many bounds active to meet A x = b. The regularised step's multipliers point
            // at the bound that blocks most: release it.
            const int w = worstMultiplier(active, 0.0);
            if (w < 0 || ++out.activeSetChanges > st.maxActiveSetChanges) return out;
            active[w] = 0;
            std::fill(lambda.begin(), lambda.end(), 0.0);  // the blown-up multipliers
            continue;
        }

        // Free variables outside their bounds become active there.
        bool changed = false;
        for (int i = 0; i < n_; ++i) {
            if (active[i] != 0) continue;
            const double l = f.lower[i], u = f.upper[i];
            if (x[i] < l - 1e-12 * (1 + std::fabs(l))) {
                active[i] = -1;
                changed = true;
            } else if (x[i] > u + 1e-12 * (1 + std::fabs(u))) {
                active[i] = +1;
                changed = true;
            } else {
                x[i] = std::min(std::max(x[i], l), u);  // round-off only
            }
        }
        if (changed) {
            if (++out.activeSetChanges > st.maxActiveSetChanges) return out;
            continue;
        }
        // Bound multipliers z_i = df/dx_i + (A^T lambda)_i (g_ and atl_ are at the final x).
        double gmax = 0;
        for (int i = 0; i < n_; ++i) gmax = std::max(gmax, std::fabs(g_[i]));
        const double dualTol = st.multiplierTolerance * std::max(1.0, gmax);
        const int worst = worstMultiplier(active, dualTol);
        if (worst >= 0) {
            active[worst] = 0;  // release the variable that most wants to leave its bound
            if (++out.activeSetChanges > st.maxActiveSetChanges) return out;
            continue;
        }
        double pmax = 0;
        for (int j = 0; j < m_; ++j) pmax = maxAbs(pmax, r_[j]);
        if (!(pmax <= st.constraintTolerance)) return out;
        for (int i = 0; i < n_; ++i) {
            const double z = g_[i] + atl_[i];
            zL[i] = active[i] < 0 ? std::max(z, 0.0) : 0.0;
            zU[i] = active[i] > 0 ? std::max(-z, 0.0) : 0.0;
        }
        out.verified = true;
        return out;
    }
}

}  // namespace fsim::ida
