#include "ida/KktPolisher.h"

#include "ida/FrameTnlp.h"
#include "ida/KluFactor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fsim::ida {

namespace {
constexpr double kRegularization = kKktRegularization;
// max(m, |v|) that propagates NaN (std::max would drop it).
inline double maxAbs(double m, double v) {
    const double a = std::fabs(v);
    return (a <= m) ? m : a;
}
}  // namespace

KktPolisher::~KktPolisher() = default;

KktPolisher::KktPolisher(const ProblemStructure& s, FrameTNLP& tnlp, LinearAlgebra algebra)
    : s_(s),
      t_(tnlp),
      n_(s.numVariables()),
      m_(s.numEqualities()),
      algebra_(algebra != LinearAlgebra::Auto ? algebra
               : n_ + m_ > kSparseAbove       ? LinearAlgebra::Sparse
                                              : LinearAlgebra::Dense),
      rhs_(n_ + m_),
      sol_(n_ + m_),
      g_(n_),
      hv_(s.numHessianNonzeros()),
      r_(m_),
      atl_(n_),
      atlAbs_(n_),
      confirmed_(n_, 0),
      released_(n_, 0),
      xIn_(n_),
      lambdaIn_(m_),
      activeIn_(n_, 0),
      rAbs_(m_),
      sliding_(n_, 0),
      xStart_(n_),
      lambdaStart_(m_),
      costed_(n_, 0),
      factorActive_(n_, 0) {
    for (const QuadraticGroup& g : s.groups())
        for (int v : g.variables) costed_[v] = 1;
    const int N = n_ + m_;
    if (algebra_ == LinearAlgebra::Dense) {
        K_.resize(N, N);
        lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(N);
        return;
    }
    // The fixed pattern: the whole diagonal, both triangles of the Hessian's off-diagonal
    // entries, A and A^T.
    const auto& hr = s_.hessianRows();
    const auto& hc = s_.hessianCols();
    const auto& jr = s_.jacobianRows();
    const auto& jc = s_.jacobianCols();
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(N + 2 * hr.size() + 2 * jr.size());
    for (int i = 0; i < N; ++i) t.emplace_back(i, i, 1.0);
    for (std::size_t e = 0; e < hr.size(); ++e)
        if (hr[e] != hc[e]) {
            t.emplace_back(hr[e], hc[e], 1.0);
            t.emplace_back(hc[e], hr[e], 1.0);
        }
    for (std::size_t e = 0; e < jr.size(); ++e) {
        t.emplace_back(n_ + jr[e], jc[e], 1.0);
        t.emplace_back(jc[e], n_ + jr[e], 1.0);
    }
    Ks_.resize(N, N);
    Ks_.setFromTriplets(t.begin(), t.end());
    Ks_.makeCompressed();
    const double* base = Ks_.valuePtr();
    auto pos = [&](int r, int c) { return static_cast<int>(&Ks_.coeffRef(r, c) - base); };
    posDiag_.resize(N);
    for (int i = 0; i < N; ++i) posDiag_[i] = pos(i, i);
    posHessLo_.assign(hr.size(), -1);
    posHessUp_.assign(hr.size(), -1);
    for (std::size_t e = 0; e < hr.size(); ++e)
        if (hr[e] != hc[e]) {
            posHessLo_[e] = pos(hr[e], hc[e]);
            posHessUp_[e] = pos(hc[e], hr[e]);
        }
    posJacRow_.resize(jr.size());
    posJacCol_.resize(jr.size());
    for (std::size_t e = 0; e < jr.size(); ++e) {
        posJacRow_[e] = pos(n_ + jr[e], jc[e]);
        posJacCol_[e] = pos(jc[e], n_ + jr[e]);
    }
    check_.resize(N);
    // Borders (KktBorders.cpp): the Jacobian by column, which variables the Hessian couples.
    jacColStart_.assign(n_ + 1, 0);
    for (int c : jc) ++jacColStart_[c + 1];
    for (int i = 0; i < n_; ++i) {
        maxColumn_ = std::max(maxColumn_, jacColStart_[i + 1]);
        jacColStart_[i + 1] += jacColStart_[i];
    }
    jacColEntry_.resize(jc.size());
    {
        std::vector<int> next(jacColStart_.begin(), jacColStart_.end() - 1);
        for (std::size_t e = 0; e < jc.size(); ++e) jacColEntry_[next[jc[e]]++] = static_cast<int>(e);
    }
    hessCoupled_.assign(n_, 0);
    hessDiagEntry_.assign(n_, -1);
    for (std::size_t e = 0; e < hr.size(); ++e) {
        if (hr[e] == hc[e]) hessDiagEntry_[hr[e]] = static_cast<int>(e);
        else hessCoupled_[hr[e]] = hessCoupled_[hc[e]] = 1;
    }
    borderOf_.assign(n_, -1);
    borderVar_.assign(kMaxBorders, -1);
    borderFreed_.assign(kMaxBorders, 0);
    borderStamp_.assign(kMaxBorders, -1);
    borderValues_.assign(std::size_t(kMaxBorders) * std::size_t(std::max(maxColumn_, 1)), 0.0);
    W_.setZero(N, kMaxBorders);
    BtW_.setZero(kMaxBorders, kMaxBorders);
    schur_.setZero(kMaxBorders, kMaxBorders);
    schurPivot_.assign(kMaxBorders, 0);
    y0_.setZero(N);
    rb_.setZero(kMaxBorders);
    checkRhs_.setZero(N);
    klu_ = std::make_unique<Klu>();
    klu_->symbolic = klu_analyze(N, Ks_.outerIndexPtr(), Ks_.innerIndexPtr(), &klu_->common);
    if (!klu_->symbolic) throw std::runtime_error("fsim::ida::KktPolisher: KLU could not order the KKT pattern");
}

double KktPolisher::primalRegularization(int i) const {
    const FrameProblem& f = *t_.frame();
    return lightCostless_ && !costed_[i] && !(f.weights[i] > 0) ? kCostlessRegularization : kRegularization;
}

bool KktPolisher::solveSystem() {
    if (algebra_ == LinearAlgebra::Dense) {
        sol_.noalias() = lu_.solve(rhs_);
        return true;
    }
    if (borders_ > 0) return borderedSolve();
    sol_ = rhs_;
    return kluSolveInPlace(sol_.data());
}

bool KktPolisher::assembleAndFactorize(const ActiveSet& active) {
    const FrameProblem& f = *t_.frame();
    const auto& jr = s_.jacobianRows();
    const auto& jc = s_.jacobianCols();
    const auto& hr = s_.hessianRows();
    const auto& hc = s_.hessianCols();
    if (algebra_ == LinearAlgebra::Dense) {
        K_.setZero();
        for (int i = 0; i < n_; ++i) K_(i, i) = active[i] != 0 ? 1.0 : primalRegularization(i);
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
        for (int j = 0; j < m_; ++j) K_(n_ + j, n_ + j) = -kRegularization;
        lu_.compute(K_);
        return true;
    }
    double* v = Ks_.valuePtr();
    std::fill(v, v + Ks_.nonZeros(), 0.0);
    for (int i = 0; i < n_; ++i) v[posDiag_[i]] = active[i] != 0 ? 1.0 : primalRegularization(i);
    for (std::size_t e = 0; e < hr.size(); ++e) {
        const int a = hr[e], b = hc[e];
        if (active[a] != 0 || active[b] != 0) continue;
        if (a == b) {
            v[posDiag_[a]] += hv_[e];
        } else {
            v[posHessLo_[e]] += hv_[e];
            v[posHessUp_[e]] += hv_[e];
        }
    }
    for (std::size_t e = 0; e < jr.size(); ++e) {
        if (active[jc[e]] != 0) continue;
        v[posJacRow_[e]] = f.jacobianValues[e];
        v[posJacCol_[e]] = f.jacobianValues[e];
    }
    for (int j = 0; j < m_; ++j) v[posDiag_[n_ + j]] = -kRegularization;
    return klu_->refactor(Ks_);
}

void KktPolisher::gradient(const std::vector<double>& x) { t_.eval_grad_f(n_, x.data(), true, g_.data()); }

void KktPolisher::hessian(const std::vector<double>& x) {
    t_.eval_h(n_, x.data(), true, 1.0, m_, nullptr, true, s_.numHessianNonzeros(), nullptr, nullptr, hv_.data());
}

void KktPolisher::identify(const double* x, const double* zL, const double* zU, ActiveSet& active) const {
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
        if (std::isfinite(l) && (dl <= near || dl < zL[i]) && dl <= du) active[i] = -1;
        else if (std::isfinite(u) && (du <= near || du < zU[i])) active[i] = +1;
        else active[i] = 0;
    }
}

double KktPolisher::wrongSign(int i, const ActiveSet& active) const {
    const FrameProblem& f = *t_.frame();
    if (active[i] == 0 || f.lower[i] == f.upper[i]) return 0.0;
    const double z = g_[i] + atl_[i];
    return active[i] < 0 ? -z : z;
}

bool KktPolisher::outsideBounds(int i, double xi) const {
    const FrameProblem& f = *t_.frame();
    return xi < f.lower[i] - 1e-12 * (1 + std::fabs(f.lower[i])) ||
           xi > f.upper[i] + 1e-12 * (1 + std::fabs(f.upper[i]));
}

double KktPolisher::signTolerance(int i, double tol) const {
    if (tol <= 0 || confirmed_[i]) return tol;
    return std::min(tol, kMultiplierRoundoff * (std::fabs(g_[i]) + atlAbs_[i]));
}

int KktPolisher::worstMultiplier(const ActiveSet& active, double tol) const {
    int worst = -1;
    double worstViolation = 0;
    for (int i = 0; i < n_; ++i) {
        const double violation = wrongSign(i, active);
        if (violation > signTolerance(i, tol) && violation > worstViolation) {
            worstViolation = violation;
            worst = i;
        }
    }
    return worst;
}

void KktPolisher::releaseBounds(int worst, double tol, ActiveSet& active) {
    const double worstViolation = wrongSign(worst, active);
    active[worst] = 0;
    if (tol > 0) released_[worst] = 1;
    if (algebra_ != LinearAlgebra::Sparse) return;
    for (int i = 0; i < n_; ++i) {
        const double violation = wrongSign(i, active);
        if (violation > signTolerance(i, tol) && violation >= 0.1 * worstViolation) {
            active[i] = 0;
            if (tol > 0) released_[i] = 1;
        }
    }
}

KktPolisher::NewtonResult KktPolisher::newton(std::vector<double>& x, const ActiveSet& active,
                                              std::vector<double>& lambda, const Settings& st, int& iterations) {
    const FrameProblem& f = *t_.frame();
    const auto& jr = s_.jacobianRows();
    const auto& jc = s_.jacobianCols();
    const auto& exponents = s_.exponents();
    const int N = n_ + m_;
    double lastStep = std::numeric_limits<double>::infinity();
    double prevStep = std::numeric_limits<double>::infinity();
    // A factorisation left by the previous call (usually the previous frame) with the same
    // active set is used for the first steps: a chord step with last frame's A and Hessian.
    // Its steps do not meet A x = b exactly, so the infeasibility test waits for a step with
    // this frame's own factorisation (exactA).
    // On the KLU path a factorisation made for another active set serves too, bordered by the
    // variables whose status changed (syncBorders); its A rows are exact when it and every
    // newly free variable's border were made in this solve() call.
    bool factored = haveFactor_ && (algebra_ == LinearAlgebra::Sparse ? syncBorders(active) : factorActive_ == active);
    bool exactA = factored && algebra_ == LinearAlgebra::Sparse && factorStamp_ == solveCalls_;
    for (int b = 0; exactA && b < borders_; ++b) exactA = !borderFreed_[b] || borderStamp_[b] == solveCalls_;
    bool lastWasNewton = false, prevWasNewton = false, lastBordered = false;
    for (int it = 0;; ++it) {
        // Residuals at x: stationarity on free variables, A x - b.
        gradient(x);
        std::fill(atl_.begin(), atl_.end(), 0.0);
        std::fill(atlAbs_.begin(), atlAbs_.end(), 0.0);
        for (int j = 0; j < m_; ++j) {
            r_[j] = -f.rhs[j];
            rAbs_[j] = std::fabs(f.rhs[j]);
        }
        for (std::size_t e = 0; e < jr.size(); ++e) {
            atl_[jc[e]] += f.jacobianValues[e] * lambda[jr[e]];
            atlAbs_[jc[e]] += std::fabs(f.jacobianValues[e] * lambda[jr[e]]);
            const double t = f.jacobianValues[e] * x[jc[e]];
            r_[jr[e]] += t;
            rAbs_[jr[e]] += std::fabs(t);
        }
        // The inner test on A x = b: 0.01 of the acceptance tolerance, but not below the
        // round-off of evaluating A x - b (45 eps of the largest row's sum |b| + sum |A x|):
        // on the 128-link natural chain (forces ~1e5) round-off alone exceeded 1e-10, so no step
        // met the inner test and exact steps were taken for infeasibility.
        double rowScale = 0;
        for (int j = 0; j < m_; ++j) rowScale = std::max(rowScale, rAbs_[j]);
        const double innerTol = std::max(0.01 * st.constraintTolerance, 1e-14 * rowScale);
        double gmax = 0, smax = 0, pmax = 0;
        for (int i = 0; i < n_; ++i) {
            if (active[i] != 0) continue;
            gmax = maxAbs(gmax, g_[i]);
            smax = maxAbs(smax, g_[i] + atl_[i]);
        }
        for (int j = 0; j < m_; ++j) pmax = maxAbs(pmax, r_[j]);
        if (!std::isfinite(smax) || !std::isfinite(pmax)) return NewtonResult::Failed;
        // After a bordered step, A x = b can miss by the Schur complement's round-off: only a
        // step with a factorisation of this active set's own matrix proves infeasibility.
        bool forceFactor = false;
        if (it > 0 && exactA && pmax > innerTol) {
            if (!lastBordered) return NewtonResult::PrimalInfeasible;
            forceFactor = true;
        }
        const bool withinTolerance = smax <= st.stationarityTolerance * std::max(1.0, gmax) && pmax <= innerTol;
        if (withinTolerance && lastStep <= st.stepTolerance) return NewtonResult::Converged;
        // A free variable beyond its bound by more than kLeaveFaceAfter of its own last step,
        // while the steps contract at least twofold (what is left of its path is then at most
        // that step), is still beyond it when this face has converged: hand back to solve(),
        // which fixes it at the bound, instead of converging a face that is to be left anyway.
        if (it > 1 && pmax <= innerTol && lastStep <= 0.5 * prevStep)
            for (int i = 0; i < n_; ++i) {
                if (active[i] != 0) continue;
                const double beyond = std::max(f.lower[i] - x[i], x[i] - f.upper[i]);
                if (beyond > 0 && beyond > kLeaveFaceAfter * std::fabs(sol_[i])) return NewtonResult::Converged;
            }
        if (withinTolerance && it > 0 && lastWasNewton) {
            // Where the cost is flat at a bound (a -> 0 under sum sigma^3), Newton only halves
            // the distance each step (x' = x/2 for w x^3): a variable whose last step covered
            // about half the way to its bound or more is heading there; fix it at the bound
            // (the KKT test then decides). Only variables whose own cost term w |x|^p (p > 2)
            // is flat at that bound (the bound is x = 0): a costless variable moving towards a
            // bound is carried there by the others (e.g. a driver taking over the load of
            // muscles that are switching off) and must stay free.
            // First, a free variable already outside its bounds means a wrong active set of
            // another kind (e.g. drivers asked to carry what the muscles are dropping): hand
            // back to solve(), which fixes it at its bound, before anything is called sliding.
            for (int i = 0; i < n_; ++i)
                if (active[i] == 0 && outsideBounds(i, x[i])) return NewtonResult::Converged;
            bool any = false;
            for (int i = 0; i < n_; ++i) {
                sliding_[i] = 0;
                if (active[i] != 0 || !(f.weights[i] > 0) || !(exponents[i] > 2)) continue;
                const double dx = sol_[i];
                if (std::fabs(dx) <= st.stepTolerance * (1.0 + std::fabs(x[i]))) continue;
                if (dx < 0 && f.lower[i] == 0.0 && x[i] <= 1.05 * -dx) sliding_[i] = -1;
                if (dx > 0 && f.upper[i] == 0.0 && -x[i] <= 1.05 * dx) sliding_[i] = +1;
                any = any || sliding_[i] != 0;
            }
            if (any) return NewtonResult::SlidingToBound;
            // Round-off floor: a fresh Newton step that did not shrink the fresh Newton step
            // before it. (After a chord step the comparison says nothing: a chord step made with
            // another matrix can be shorter than the exact step that follows; taking that as the
            // floor accepted answers whose last step was ~1e-6, e.g. an activation 1e-6 off on
            // the full-body model.)
            if (it > 1 && prevWasNewton && !(lastStep < 0.9 * prevStep)) return NewtonResult::Converged;
        }
        if (it >= st.maxNewtonIterations) return withinTolerance ? NewtonResult::Converged : NewtonResult::Failed;

        // KKT matrix in delta form for [dx; dlambda]. Within one call A and the active set are
        // fixed and only the Hessian moves, so a factorisation is reused (a chord step) while
        // the steps shrink fast enough (see below); otherwise it is rebuilt at the
        // current x (a Newton step). With this frame's factorisation the A rows are exact, so
        // A x = b holds after one step.
        for (int i = 0; i < n_; ++i) rhs_[i] = active[i] != 0 ? 0.0 : -(g_[i] + atl_[i]);
        for (int j = 0; j < m_; ++j) rhs_[n_ + j] = -r_[j];
        // Dense: tenfold per step. Sparse: a factorisation costs ~10 solves (KLU, N = 64 chain:
        // 650 us vs 60 us), so slower chord steps (up to 0.5 contraction) still beat one.
        prevWasNewton = lastWasNewton;
        lastWasNewton =
            forceFactor || !factored || !(lastStep <= (algebra_ == LinearAlgebra::Sparse ? 0.5 : 0.1) * prevStep);
        auto refactor = [&] {
            hessian(x);
            haveFactor_ = false;
            if (algebra_ == LinearAlgebra::Sparse) clearBorders();
            ++factorisations_;
            if (!assembleAndFactorize(active)) return false;
            factored = exactA = haveFactor_ = true;
            factorActive_ = active;
            factorStamp_ = solveCalls_;
            return true;
        };
        if (lastWasNewton) {
            if (!refactor()) return NewtonResult::Failed;
        } else if (borders_ > 0) {
            hessian(x);  // the newly free variables' curvature (the border's D) is current
        }
        const bool bordered = borders_ > 0;
        lastBordered = bordered;
        bool solved = solveSystem();
        if (solved && bordered) {
            // A bordered step that would move a variable by more than 1e4 (1 + |x|) comes from
            // a nearly singular Schur complement (an active set with too many bounds, where the
            // KKT matrix is only held regular by d): the Schur complement amplifies K_R's
            // round-off far beyond what a factorisation of K_S gives, so take that instead
            // (its blown-up step is what tells which bound to release).
            for (int i = 0; i < n_ && solved; ++i)
                solved = active[i] != 0 || std::fabs(sol_[i]) <= 1e4 * (1.0 + std::fabs(x[i]));
        }
        if (!solved) {
            // A bordered solve can fail where the KKT matrix itself is fine (a singular Schur
            // complement of an intermediate active set): retry with a factorisation of its own.
            if (lastWasNewton || !refactor() || !solveSystem()) return NewtonResult::Failed;
            lastWasNewton = true;
            lastBordered = false;
        }
        for (int k = 0; k < N; ++k)
            if (!std::isfinite(sol_[k])) return NewtonResult::Failed;
        prevStep = lastStep;
        lastStep = 0;
        for (int i = 0; i < n_; ++i)
            if (active[i] == 0) {
                x[i] += sol_[i];
                if (costed_[i] || f.weights[i] > 0) lastStep = maxAbs(lastStep, sol_[i] / (1.0 + std::fabs(x[i])));
            }
        for (int j = 0; j < m_; ++j) lambda[j] += sol_[n_ + j];
        ++iterations;
    }
}

KktPolisher::Outcome KktPolisher::solve(std::vector<double>& x, ActiveSet& active, std::vector<double>& lambda,
                                        std::vector<double>& zL, std::vector<double>& zU, const Settings& st) {
    lightCostless_ = !s_.isQuadratic();
    if (!lightCostless_) return solveOnce(x, active, lambda, zL, zU, st);
    std::copy(x.begin(), x.end(), xIn_.begin());
    std::copy(active.begin(), active.end(), activeIn_.begin());
    std::copy(lambda.begin(), lambda.end(), lambdaIn_.begin());
    Outcome out = solveOnce(x, active, lambda, zL, zU, st);
    if (out.verified) return out;
    // Not verified with kCostlessRegularization (its matrices are far less well conditioned:
    // a step can miss A x = b and read as a primal infeasible active set): from the same start
    // with kKktRegularization on every free variable, and a factorisation of its own.
    lightCostless_ = false;
    haveFactor_ = false;
    if (algebra_ == LinearAlgebra::Sparse) clearBorders();
    std::copy(xIn_.begin(), xIn_.end(), x.begin());
    std::copy(activeIn_.begin(), activeIn_.end(), active.begin());
    std::copy(lambdaIn_.begin(), lambdaIn_.end(), lambda.begin());
    const Outcome again = solveOnce(x, active, lambda, zL, zU, st);
    out.verified = again.verified;
    out.newtonIterations += again.newtonIterations;
    out.activeSetChanges += again.activeSetChanges;
    return out;
}

KktPolisher::Outcome KktPolisher::solveOnce(std::vector<double>& x, ActiveSet& active, std::vector<double>& lambda,
                                            std::vector<double>& zL, std::vector<double>& zU, const Settings& st) {
    const FrameProblem& f = *t_.frame();
    Outcome out;
    ++solveCalls_;
    std::fill(confirmed_.begin(), confirmed_.end(), 0);
    std::fill(released_.begin(), released_.end(), 0);
    // Active sets must be consistent with this frame's bounds.
    for (int i = 0; i < n_; ++i) {
        if (f.lower[i] == f.upper[i]) active[i] = -1;
        if (active[i] < 0 && !std::isfinite(f.lower[i])) active[i] = 0;
        if (active[i] > 0 && !std::isfinite(f.upper[i])) active[i] = 0;
    }
    bool refined = false;    // this active set's face was solved with `tight`
    bool tightFace = false;  // the faces after a release for a small sign are solved so too
    Settings tight = st;     // the face solve before trusting a small wrong sign
    tight.stationarityTolerance = 1e-3 * st.stationarityTolerance;
    for (;;) {
        for (int i = 0; i < n_; ++i) {
            if (active[i] < 0) x[i] = f.lower[i];
            if (active[i] > 0) x[i] = f.upper[i];
        }
        std::copy(x.begin(), x.end(), xStart_.begin());
        std::copy(lambda.begin(), lambda.end(), lambdaStart_.begin());
        const NewtonResult nr = newton(x, active, lambda, tightFace ? tight : st, out.newtonIterations);
        if (nr == NewtonResult::Failed) return out;
        if (nr == NewtonResult::SlidingToBound) {
            refined = false;
            for (int i = 0; i < n_; ++i)
                if (sliding_[i] != 0) active[i] = sliding_[i];
            if (++out.activeSetChanges > st.maxActiveSetChanges) return out;
            continue;
        }
        if (nr == NewtonResult::PrimalInfeasible) {
            // Too many bounds active to meet A x = b. The regularised step's multipliers point
            // at the bound that blocks most: release it.
            refined = false;
            const int w = worstMultiplier(active, 0.0);
            if (w < 0 || ++out.activeSetChanges > st.maxActiveSetChanges) return out;
            // With the others near it on the KLU path: where many muscles saturate at once
            // (a = 1 on the 128-link chain) bounds released one per Newton run each ended in a
            // factorisation proving the set still infeasible (25 in a row in one frame).
            releaseBounds(w, 0.0, active);
            // The blown-up step left x and lambda far off (activations of ~30 were seen, which
            // Newton then halved back over ~20 refactorisations under sum sigma^3): restart
            // from where this active set started.
            std::copy(xStart_.begin(), xStart_.end(), x.begin());
            std::copy(lambdaStart_.begin(), lambdaStart_.end(), lambda.begin());
            continue;
        }

        // Free variables outside their bounds become active there.
        bool changed = false;
        for (int i = 0; i < n_; ++i) {
            if (active[i] != 0) continue;
            const double l = f.lower[i], u = f.upper[i];
            if (outsideBounds(i, x[i])) {
                active[i] = x[i] < l ? -1 : +1;
                changed = true;
                // Released for a wrong-sign multiplier and back beyond the bound: the relaxed
                // problem's optimum lies outside, so the sign was round-off after all.
                if (released_[i]) confirmed_[i] = 1;
            } else {
                x[i] = std::min(std::max(x[i], l), u);  // round-off only
            }
        }
        if (changed) {
            refined = false;
            if (++out.activeSetChanges > st.maxActiveSetChanges) return out;
            continue;
        }
        // Bound multipliers z_i = df/dx_i + (A^T lambda)_i (g_ and atl_ are at the final x).
        double gmax = 0;
        for (int i = 0; i < n_; ++i) gmax = std::max(gmax, std::fabs(g_[i]));
        const double dualTol = st.multiplierTolerance * std::max(1.0, gmax);
        const int worst = worstMultiplier(active, dualTol);
        if (worst >= 0 && !refined &&
            wrongSign(worst, active) <= kRefineBelow * st.stationarityTolerance * std::max(1.0, gmax)) {
            // A wrong sign within a few stationarity tolerances can be the face solve's own
            // error: the free variables' stationarity slack times the distance to the face beyond
            // is of the same size (an 8-link chain: 3.5e-9 and 8.6e-9, scaled, on two muscles at
            // a = 0 whose release took Newton straight back below 0, cycling to the change limit).
            // Solve this face 1000x tighter once before trusting the sign.
            refined = true;
            if (newton(x, active, lambda, tight, out.newtonIterations) == NewtonResult::Failed) return out;
            continue;
        }
        if (worst >= 0) {
            tightFace = refined;  // the face beyond a small sign: the same accuracy
            refined = false;
            releaseBounds(worst, dualTol, active);  // the variable that most wants to leave its bound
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
