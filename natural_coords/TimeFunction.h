#pragma once
/// @file TimeFunction.h
/// Scalar functions of time with their first two derivatives, used by rheonomic drivers
/// (theta(t) in the paper's Eq. 1, constraints ns+1 .. ns+nr), time-varying point forces and
/// muscle activations. Units are those of the quantity driven (rad for joint angles, N for force
/// components, 1 for activations); t in s.
///
///   constant:   f(t) = c
///   sinusoid:   f(t) = mean + amplitude * sin(2 pi frequency t + phase)   (frequency in Hz,
///               phase in rad)
///   cubic spline through a table (t_i, f_i), i = 0..n-1, n >= 2, t strictly increasing:
///               natural end conditions (f'' = 0 at both ends), and outside [t_0, t_{n-1}] the
///               straight line with the end value and end slope (so f, f' stay continuous).
///
/// Immutable, cheap to evaluate, no allocation on evaluation. No Eigen.

#include <vector>

namespace fsim::nc {

class TimeFunction {
public:
    enum class Kind { Constant, Sinusoid, CubicSpline };

    /// Constant 0.
    TimeFunction() = default;
    static TimeFunction constant(double value);
    static TimeFunction sinusoid(double mean, double amplitude, double frequencyHz, double phaseRad);
    /// Throws std::invalid_argument when the table has fewer than 2 points, the sizes differ or
    /// the times are not strictly increasing.
    static TimeFunction cubicSpline(std::vector<double> times, std::vector<double> values);

    Kind kind() const { return kind_; }
    double value(double t) const;
    double derivative(double t) const;        ///< df/dt
    double secondDerivative(double t) const;  ///< d2f/dt2
    /// f, f', f'' in one call.
    void evaluate(double t, double& f, double& fd, double& fdd) const;

private:
    Kind kind_ = Kind::Constant;
    double a_ = 0, b_ = 0, c_ = 0, d_ = 0;  // constant: a; sinusoid: mean, amplitude, omega, phase
    std::vector<double> t_, y_, m_;         // spline knots, values, second derivatives
};

}  // namespace fsim::nc
