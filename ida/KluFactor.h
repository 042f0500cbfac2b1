#pragma once
/// @file KluFactor.h
/// KktPolisher's SuiteSparse KLU objects (internal to ida/: included by KktPolisher.cpp and
/// KktBorders.cpp only, so that no public header pulls in SuiteSparse).
#include "ida/KktPolisher.h"

#include <suitesparse/klu.h>

#include <limits>

namespace fsim::ida {

/// d of the KKT matrix [H + dI, A^T; A, -dI] (KktPolisher.h).
inline constexpr double kKktRegularization = 1e-12;
/// d on the diagonal of a free variable without cost (a joint reaction, a driver) when some cost
/// exponent exceeds 2. There a muscle sliding to a = 0 has curvature 6 w a -> 0 (scaled cost),
/// and a costless variable that moves by kappa per unit of that activation adds d kappa^2 of
/// curvature along the slide: co-contraction loads a joint reaction by ~2 F0 per unit of a, so
/// with d = 1e-12 and F0 = 1e4 N that is 4e-4, which swamps 6 w a below a ~ 1e-5. Newton (on the
/// unregularised residual, with this matrix) then moved ~1 % per step, and its round-off-floor
/// rule stopped it with two antagonists at 8e-7 instead of 0 (16-link natural chain). At 1e-18
/// the added curvature is 4e-10 there (2.6e-8 on the 128-link chain, whose muscles are 16x
/// stronger). Where every exponent is 2 (the least-residual QP, sum a^2) there is no slide and
/// kKktRegularization stays: there it is what keeps the cost-free x directions in place. The
/// lighter matrices are worse conditioned: on a few natural-chain frames (4 of 201 at N = 4) a
/// KLU step then missed A x = b, which reads as a primal infeasible active set, so a solve that
/// does not verify with it is redone from its start with kKktRegularization (KktPolisher::solve).
inline constexpr double kCostlessRegularization = 1e-18;
/// A wrong-sign bound multiplier z_i = g_i + (A^T lambda)_i is round-off only below this times
/// |g_i| + sum_j |A_ji lambda_j| (1000 eps of the terms it is summed from): see
/// KktPolisher::signTolerance.
inline constexpr double kMultiplierRoundoff = 1e3 * std::numeric_limits<double>::epsilon();

struct KktPolisher::Klu {
    klu_common common;
    klu_symbolic* symbolic = nullptr;
    klu_numeric* numeric = nullptr;
    bool unchecked = false;  ///< the numeric object came from klu_refactor: check the solve
    Klu() { klu_defaults(&common); }
    ~Klu() {
        if (numeric) klu_free_numeric(&numeric, &common);
        if (symbolic) klu_free_symbolic(&symbolic, &common);
    }
    /// Full factorisation with fresh pivoting.
    bool factor(Eigen::SparseMatrix<double>& K) {
        if (numeric) klu_free_numeric(&numeric, &common);
        numeric = klu_factor(K.outerIndexPtr(), K.innerIndexPtr(), K.valuePtr(), symbolic, &common);
        unchecked = false;
        return numeric != nullptr;
    }
    /// The previous pivot sequence with new values (or a full factorisation if there is none).
    bool refactor(Eigen::SparseMatrix<double>& K) {
        if (!numeric) return factor(K);
        if (klu_refactor(K.outerIndexPtr(), K.innerIndexPtr(), K.valuePtr(), symbolic, numeric, &common) != 1)
            return factor(K);
        unchecked = true;
        return true;
    }
};

}  // namespace fsim::ida
