#pragma once
// Closed-form solution of Eq. 23-26 for a load held from rest, written independently of the
// library (used as the reference by the fatigue and xia tests).
#include "muscle/FatigueModel.h"

#include <cmath>

namespace fsim::test {

/// M_F(t) from rest under a held load while RC > TL ("recruit" branch), by variation of constants:
/// M_A = M_A* (1 - e^{-kt}), k = L_D + F, M_A* = L_D TL / k;
/// M_F = F M_A* [ (1 - e^{-Rt}) / R - (e^{-kt} - e^{-Rt}) / (R - k) ].
inline double MFfromRest(const FatigueParameters& p, double TL, double t) {
    const double k = p.LD + p.F, MAs = p.LD * TL / k;
    return p.F * MAs * ((1 - std::exp(-p.R * t)) / p.R - (std::exp(-k * t) - std::exp(-p.R * t)) / (p.R - k));
}

/// Endurance time from rest: 1 - M_F(t) = TL, solved by bisection on the closed form.
inline double closedFormEndurance(const FatigueParameters& p, double TL) {
    double lo = 0, hi = 1e5;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (1 - MFfromRest(p, TL, mid) < TL ? hi : lo) = mid;
    }
    return hi;
}

}  // namespace fsim::test
