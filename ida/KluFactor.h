#pragma once
/// @file KluFactor.h
/// KktPolisher's SuiteSparse KLU objects (internal to ida/: included by KktPolisher.cpp and
/// KktBorders.cpp only, so that no public header pulls in SuiteSparse).
#include "ida/KktPolisher.h"

#include <suitesparse/klu.h>

namespace fsim::ida {

/// d of the KKT matrix [H + dI, A^T; A, -dI] (KktPolisher.h).
inline constexpr double kKktRegularization = 1e-12;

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
