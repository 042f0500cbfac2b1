#pragma once
/// @file SmoothingSpline.h
/// The natural quintic smoothing spline of Woltring's GCVSPL (half-order m = 3): of all functions,
/// the one that minimises
///   S(f) = sum_i (y_i - f(t_i))^2 + lambda * integral (f''')^2 dt,
/// which is the natural quintic spline (QuinticSpline.h) through its own fitted values f_i. With
/// Omega the matrix of the penalty as a quadratic form in the knot values (integral (f''')^2 =
/// f^T Omega f for the interpolating natural spline through f), the fitted values are
///   f = (I + lambda Omega)^-1 y = A(lambda) y,
/// computed through the eigen-decomposition Omega = U diag(w) U^T. lambda is either given, or
/// chosen by generalised cross-validation: the minimum over lambda of
///   GCV(lambda) = n |(I - A) y|^2 / tr(I - A)^2,
/// whose variance estimate is |(I - A) y|^2 / tr(I - A). lambda = 0 is the interpolating spline;
/// lambda -> infinity the least-squares quadratic (Omega's null space).
///
/// Dense: Omega is n x n, so tables of at most 3000 points.

#include <vector>

namespace fsim::motion {

struct SmoothingFit {
    std::vector<double> fitted;     ///< f_i, the smoothing spline at the t_i
    double lambda = 0.0;            ///< [unit of t^5]
    double gcv = 0.0;               ///< GCV(lambda)
    double degreesOfFreedom = 0.0;  ///< tr A(lambda)
    double variance = 0.0;          ///< |(I - A) y|^2 / tr(I - A): the noise variance it implies
};

/// Throws std::invalid_argument for fewer than 4 points or more than 3000, times not strictly
/// increasing, a value that is not finite, or lambda < 0.
SmoothingFit smoothQuintic(const std::vector<double>& times, const std::vector<double>& values, double lambda);
/// lambda chosen by GCV (a grid over 40 decades around the data's scale, then golden section).
SmoothingFit smoothQuinticGcv(const std::vector<double>& times, const std::vector<double>& values);

}  // namespace fsim::motion
