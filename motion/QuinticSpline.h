#pragma once
/// @file QuinticSpline.h
/// The natural quintic spline through a table (t_i, y_i), i = 0..n-1 (n >= 3, t strictly
/// increasing): the function of least integral of (f''')^2 that passes through every point, i.e.
/// Woltring's GCVSPL spline of half-order m = 3 with zero error variance, which OpenSim's
/// inverse-dynamics tool fits to each coordinate (GCVSplineSet of degree 5) and differentiates for
/// q' and q''.
///
/// On [t_i, t_{i+1}] it is the quintic with the knot values y_i, y_{i+1} and the knot first and
/// second derivatives d_i, d_{i+1}, c_i, c_{i+1}: with h = t_{i+1} - t_i and s = t - t_i,
///   f(s) = y_i + d_i s + c_i s^2 / 2 + a3 s^3 + a4 s^4 + a5 s^5,
///   a3 = (20 (y_{i+1} - y_i) - (8 d_{i+1} + 12 d_i) h - (3 c_i - c_{i+1}) h^2) / (2 h^3),
///   a4 = (30 (y_i - y_{i+1}) + (14 d_{i+1} + 16 d_i) h + (3 c_i - 2 c_{i+1}) h^2) / (2 h^4),
///   a5 = (12 (y_{i+1} - y_i) - 6 (d_{i+1} + d_i) h - (c_i - c_{i+1}) h^2) / (2 h^5),
/// so f, f', f'' are continuous by construction. The 2n unknowns d_i, c_i solve the 2n linear
/// equations: f''' and f'''' continuous at the n - 2 interior knots, and the natural end
/// conditions f''' = f'''' = 0 at t_0 and t_{n-1}. The spline is C^4 and reproduces polynomials of
/// degree <= 2 exactly (a natural spline of degree 2m - 1 reproduces those of degree < m).
///
/// Outside [t_0, t_{n-1}] evaluate() continues the end piece's quintic; toTimeFunction() gives a
/// core::TimeFunction of type piecewise (its own continuation: the Taylor parabola at the end,
/// which here keeps f''' continuous as well since f''' = 0 there).

#include "core/TimeFunction.h"

#include <vector>

namespace fsim::motion {

class QuinticSpline {
public:
    /// Throws std::invalid_argument for fewer than 3 points, sizes that differ, times that do
    /// not increase strictly, or a value that is not finite.
    QuinticSpline(std::vector<double> times, const std::vector<double>& values);

    /// d^order f / dt^order at t, order 0..5 (0 above 5).
    double evaluate(double t, int order = 0) const;
    const std::vector<double>& times() const { return times_; }
    /// Piece by piece, 6 coefficients each: f(t_i + s) = sum_k c_k s^k.
    const std::vector<double>& coefficients() const { return coefficients_; }
    /// s f(t) as a core::TimeFunction (type piecewise, degree 5).
    core::TimeFunction toTimeFunction(double s = 1.0) const;

private:
    std::vector<double> times_;
    std::vector<double> coefficients_;
};

}  // namespace fsim::motion
