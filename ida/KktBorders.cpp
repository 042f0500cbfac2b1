// Bordered updates of KktPolisher's KLU factorisation: an active-set change costs one KLU solve
// per changed variable and a small dense Schur complement, not a refactorisation of the whole
// KKT matrix (KktPolisher.h, syncBorders).
#include "ida/FrameTnlp.h"
#include "ida/KluFactor.h"

#include <algorithm>
#include <cmath>

namespace fsim::ida {

void KktPolisher::clearBorders() {
    for (int b = 0; b < borders_; ++b) borderOf_[borderVar_[b]] = -1;
    borders_ = 0;
}

bool KktPolisher::kluSolveInPlace(double* v) {
    const int N = n_ + m_;
    Eigen::Map<Eigen::VectorXd> x(v, N);
    if (!klu_->unchecked) return klu_solve(klu_->symbolic, klu_->numeric, N, 1, v, &klu_->common) == 1;
    // A refactorisation with stale pivots can be inaccurate: compare its residual with the
    // right-hand side and redo the factorisation with pivoting if it is not small. 1e-6: fresh
    // factorisations of these KKT matrices (d = 1e-12 on the diagonal) leave ~1e-7 relative;
    // Newton on the true residual absorbs that, not a pivot breakdown.
    checkRhs_ = x;
    if (klu_solve(klu_->symbolic, klu_->numeric, N, 1, v, &klu_->common) != 1) return false;
    check_.noalias() = Ks_ * x;
    check_ -= checkRhs_;
    if (!(check_.lpNorm<Eigen::Infinity>() <= 1e-6 * checkRhs_.lpNorm<Eigen::Infinity>())) {
        if (!klu_->factor(Ks_)) return false;
        x = checkRhs_;
        if (klu_solve(klu_->symbolic, klu_->numeric, N, 1, v, &klu_->common) != 1) return false;
    }
    klu_->unchecked = false;
    return true;
}

bool KktPolisher::syncBorders(const ActiveSet& active) {
    // Which variables differ between R (the factorised set) and S? Only free vs active matters:
    // an active variable's row and column in K are the same at either bound.
    int changed = 0;
    for (int i = 0; i < n_; ++i)
        if ((active[i] != 0) != (factorActive_[i] != 0)) {
            if (hessCoupled_[i] || ++changed > kMaxBorders) {
                clearBorders();
                return false;
            }
        }
    // Keep the borders that still describe a change (their W columns stay valid: K_R and their
    // B columns are unchanged), in order; drop the others.
    const FrameProblem& f = *t_.frame();
    int k = 0;
    bool moved = false;
    for (int b = 0; b < borders_; ++b) {
        const int i = borderVar_[b];
        const bool differs = (active[i] != 0) != (factorActive_[i] != 0);
        borderOf_[i] = -1;
        if (!differs) {
            moved = true;
            continue;
        }
        if (k != b) {
            W_.col(k) = W_.col(b);
            borderVar_[k] = i;
            borderFreed_[k] = borderFreed_[b];
            borderStamp_[k] = borderStamp_[b];
            std::copy_n(borderValues_.begin() + std::ptrdiff_t(b) * maxColumn_, maxColumn_,
                        borderValues_.begin() + std::ptrdiff_t(k) * maxColumn_);
        }
        borderOf_[i] = k++;
    }
    const int kept = k;
    // New borders: B_k = e_i (i newly active) or column i of K_S (i newly free: its Jacobian
    // entries; its Hessian diagonal goes into D), and W_k = K_R^{-1} B_k.
    for (int i = 0; i < n_; ++i) {
        if ((active[i] != 0) == (factorActive_[i] != 0) || borderOf_[i] >= 0) continue;
        auto w = W_.col(k);
        w.setZero();
        const bool freed = active[i] == 0;
        if (freed) {
            double* vals = borderValues_.data() + std::ptrdiff_t(k) * maxColumn_;
            for (int t = jacColStart_[i]; t < jacColStart_[i + 1]; ++t) {
                const int e = jacColEntry_[t];
                vals[t - jacColStart_[i]] = f.jacobianValues[e];
                w[n_ + s_.jacobianRows()[e]] += f.jacobianValues[e];
            }
        } else {
            w[i] = 1.0;
        }
        if (w.lpNorm<Eigen::Infinity>() > 0 && !kluSolveInPlace(w.data())) {
            borders_ = k;
            clearBorders();
            return false;
        }
        borderVar_[k] = i;
        borderFreed_[k] = freed;
        borderStamp_[k] = solveCalls_;
        borderOf_[i] = k++;
    }
    // B^T W: the kept block is unchanged unless borders were dropped (rows and columns moved).
    const auto& jr = s_.jacobianRows();
    auto btw = [&](int a, int b) {
        const int i = borderVar_[a];
        if (!borderFreed_[a]) return W_(i, b);
        const double* vals = borderValues_.data() + std::ptrdiff_t(a) * maxColumn_;
        double sum = 0;
        for (int t = jacColStart_[i]; t < jacColStart_[i + 1]; ++t)
            sum += vals[t - jacColStart_[i]] * W_(n_ + jr[jacColEntry_[t]], b);
        return sum;
    };
    const int from = moved ? 0 : kept;
    for (int a = 0; a < k; ++a)
        for (int b = (a < from ? from : 0); b < k; ++b) BtW_(a, b) = btw(a, b);
    borders_ = k;
    return true;
}

bool KktPolisher::factorSchur() {
    const int k = borders_;
    for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b) {
            double d = 0;
            if (a == b && borderFreed_[a]) {
                const int e = hessDiagEntry_[borderVar_[a]];
                d = primalRegularization(borderVar_[a]) + (e >= 0 ? hv_[e] : 0.0);
            }
            schur_(a, b) = d - BtW_(a, b);
        }
    for (int c = 0; c < k; ++c) {
        int p = c;
        double best = std::fabs(schur_(c, c));
        for (int r = c + 1; r < k; ++r)
            if (std::fabs(schur_(r, c)) > best) {
                best = std::fabs(schur_(r, c));
                p = r;
            }
        if (!(best > 0) || !std::isfinite(best)) return false;
        schurPivot_[c] = p;
        if (p != c)
            for (int cc = 0; cc < k; ++cc) std::swap(schur_(p, cc), schur_(c, cc));
        const double piv = schur_(c, c);
        for (int r = c + 1; r < k; ++r) {
            const double l = schur_(r, c) /= piv;
            if (l != 0)
                for (int cc = c + 1; cc < k; ++cc) schur_(r, cc) -= l * schur_(c, cc);
        }
    }
    return true;
}

bool KktPolisher::borderedSolve() {
    const int k = borders_;
    ++borderedSteps_;
    const auto& jr = s_.jacobianRows();
    // y0 = K_R^{-1} r, where a newly free variable's own row of K_R is the identity (r_i = 0)
    // and its right-hand side goes to the border.
    y0_ = rhs_;
    for (int a = 0; a < k; ++a) {
        const int i = borderVar_[a];
        rb_[a] = borderFreed_[a] ? rhs_[i] : 0.0;
        y0_[i] = 0.0;
    }
    if (!kluSolveInPlace(y0_.data())) return false;
    for (int a = 0; a < k; ++a) {
        const int i = borderVar_[a];
        if (!borderFreed_[a]) {
            rb_[a] -= y0_[i];
            continue;
        }
        const double* vals = borderValues_.data() + std::ptrdiff_t(a) * maxColumn_;
        for (int t = jacColStart_[i]; t < jacColStart_[i + 1]; ++t)
            rb_[a] -= vals[t - jacColStart_[i]] * y0_[n_ + jr[jacColEntry_[t]]];
    }
    if (!factorSchur()) return false;
    // t = C^{-1} rb: the pivots, then L (unit lower) and U.
    for (int c = 0; c < k; ++c)
        if (schurPivot_[c] != c) std::swap(rb_[c], rb_[schurPivot_[c]]);
    for (int r = 1; r < k; ++r)
        for (int c = 0; c < r; ++c) rb_[r] -= schur_(r, c) * rb_[c];
    for (int r = k - 1; r >= 0; --r) {
        for (int c = r + 1; c < k; ++c) rb_[r] -= schur_(r, c) * rb_[c];
        rb_[r] /= schur_(r, r);
    }
    sol_ = y0_;
    sol_.noalias() -= W_.leftCols(k) * rb_.head(k);
    for (int a = 0; a < k; ++a) sol_[borderVar_[a]] = borderFreed_[a] ? rb_[a] : 0.0;
    return true;
}

}  // namespace fsim::ida
