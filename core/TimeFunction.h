#pragma once
/// @file TimeFunction.h
/// A scalar function of time f(t) with its first two derivatives and its exact range: what drives
/// a joint angle (the rheonomic constraints theta(t) of the paper's Eq. 1), scales a point load, or
/// sets a muscle's activation for forward dynamics. Its unit is the unit of the quantity it drives
/// (rad for a joint angle, 1 for a load scale or an activation); t is in s.
///
///   constant:  f(t) = c
///   sinusoid:  f(t) = mean + amplitude sin(2 pi frequency t + phase)   (frequency [Hz] >= 0,
///              phase [rad])
///   spline:    the natural cubic spline through a table (t_i, f_i), i = 0..n-1, n >= 2, t_i
///              strictly increasing: on [t_i, t_{i+1}], with h = t_{i+1} - t_i, A = (t_{i+1} - t)/h,
///              B = 1 - A and the knot second derivatives M_i,
///                f(t) = A f_i + B f_{i+1} + ((A^3 - A) M_i + (B^3 - B) M_{i+1}) h^2 / 6,
///              with M_0 = M_{n-1} = 0 (natural end conditions) and the M_i solving the
///              tridiagonal system
///                h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
///                  = 6 ((f_{i+1} - f_i)/h_i - (f_i - f_{i-1})/h_{i-1}).
///              Outside [t_0, t_{n-1}] f continues as the straight line tangent at the end knot, so
///              f, f' stay continuous and f'' (zero at the ends) too.
///   piecewise: a piecewise polynomial on breaks t_0 < ... < t_{n-1} (n >= 2): on [t_i, t_{i+1}]
///              f(t) = sum_k c_{i,k} (t - t_i)^k, k = 0..degree (the coefficients are given, e.g.
///              a quintic spline's from motion/QuinticSpline.h). Outside [t_0, t_{n-1}] f
///              continues as its second-order Taylor polynomial at the end break (value, slope and
///              curvature of the end piece there), so f, f', f'' stay continuous.
///
/// Immutable: everything (the spline's second derivatives included) is computed when the function
/// is made; evaluating never allocates.

#include <cstddef>
#include <vector>

namespace fsim::core {

class TimeFunction {
public:
    enum class Type { Constant, Sinusoid, Spline, Piecewise };

    /// The smallest and the largest value on an interval and the times at which they are taken
    /// (the earliest such time for a sinusoid, one of them for a spline).
    struct Range {
        double min = 0.0;
        double max = 0.0;
        double tMin = 0.0;  ///< [s]
        double tMax = 0.0;  ///< [s]
    };

    /// The constant 0.
    TimeFunction() = default;
    static TimeFunction constant(double value);
    static TimeFunction sinusoid(double mean, double amplitude, double frequencyHz, double phaseRad);
    /// Throws std::invalid_argument when the table has fewer than 2 knots, the sizes differ or
    /// the times do not increase strictly.
    static TimeFunction spline(std::vector<double> times, std::vector<double> values);
    /// A piecewise polynomial: `coefficients` holds (breaks.size() - 1) * (degree + 1) numbers,
    /// piece by piece, c_{i,0} first (unit of f per s^k). Throws std::invalid_argument when there
    /// are fewer than 2 breaks, they do not increase strictly, the degree is negative or above 9,
    /// the number of coefficients is not that, or one is not finite.
    static TimeFunction piecewise(std::vector<double> breaks, int degree, std::vector<double> coefficients);

    /// s f(t): the same type with its values (constant, mean and amplitude, spline values)
    /// multiplied by s.
    TimeFunction scaled(double s) const;

    Type getType() const { return type_; }
    /// Constant: c.
    double getConstantValue() const { return mean_; }
    /// Sinusoid: mean, amplitude, frequency [Hz] and phase [rad].
    double getMean() const { return mean_; }
    double getAmplitude() const { return amplitude_; }
    double getFrequency() const { return frequency_; }
    double getPhase() const { return phase_; }
    /// Spline: knot times [s], knot values and knot second derivatives (unit of f per s^2).
    const std::vector<double>& getTimes() const { return times_; }
    const std::vector<double>& getValues() const { return values_; }
    const std::vector<double>& getSecondDerivatives() const { return secondDerivatives_; }
    /// Piecewise: breaks [s] (getTimes()), the degree and the coefficients (piece by piece).
    int getDegree() const { return degree_; }
    const std::vector<double>& getCoefficients() const { return coefficients_; }

    /// f(t), f'(t) or f''(t) for order 0, 1, 2 (unit of f per s^order); throws
    /// std::invalid_argument for any other order.
    double evaluate(double t, int order = 0) const;
    /// f(t), f'(t) and f''(t) in one call.
    void evaluate(double t, double& f, double& fd, double& fdd) const;
    /// Shorthands for evaluate(t, 0), evaluate(t, 1), evaluate(t, 2).
    double value(double t) const { return evaluate(t, 0); }
    double derivative(double t) const { return evaluate(t, 1); }
    double secondDerivative(double t) const { return evaluate(t, 2); }

    /// The exact smallest and largest value of f on [t0, t1] (the ends are swapped if t1 < t0):
    /// - constant: c;
    /// - sinusoid: mean -+ |amplitude| exactly when the interval holds a time where the sine's
    ///   argument is an odd multiple of pi/2 (the earliest such time is reported), else the
    ///   values at the ends;
    /// - spline: the largest and smallest of the values at t0, t1, the knots inside, and the
    ///   stationary points inside each cubic piece (the real roots in the piece of f', a
    ///   quadratic in B); beyond the table f is a straight line, so its ends suffice there;
    /// - piecewise: the same with the real roots of f' in each piece (isolated between the roots of
    ///   its own derivatives and refined by bisection to the last bit), and beyond the breaks the
    ///   vertex of the Taylor parabola when it lies in the interval.
    Range range(double t0, double t1) const;

private:
    /// Spline only: the stationary points of piece i (roots of f' strictly inside it) [s].
    int stationaryTimes(std::size_t piece, double out[2]) const;
    /// Piecewise only: f, f', f'' at t.
    void evaluatePiecewise(double t, double& f, double& fd, double& fdd) const;
    Range piecewiseRange(double t0, double t1, Range r) const;

    Type type_ = Type::Constant;
    double mean_ = 0.0;  // constant: c; sinusoid: mean
    double amplitude_ = 0.0;
    double frequency_ = 0.0;  // [Hz]
    double phase_ = 0.0;      // [rad]
    std::vector<double> times_, values_, secondDerivatives_;
    int degree_ = 0;                    // piecewise
    std::vector<double> coefficients_;  // piecewise, piece by piece
};

}  // namespace fsim::core
