#pragma once
/// @file CoordinateFunction.h
/// A scalar function of one joint coordinate (rad or m in, rad or m out) with its first and second
/// derivatives: the angle or displacement of a custom joint's transform axis, or a coupled
/// coordinate as a function of its independent one (model/ModelDescription.h). The kinds are
/// OpenSim's functions with OpenSim's meaning:
///
/// - constant:  f(x) = value.
/// - linear:    f(x) = slope x + intercept.
/// - polynomial: f(x) = c_0 x^n + c_1 x^(n-1) + ... + c_n (coefficients highest power first).
/// - simm_spline: the interpolating cubic spline through (x_i, y_i) whose third derivative on the
///   first (last) interval equals that of the cubic through the first (last) four points; with
///   three points it is the parabola through them, with two the line.
/// - natural_cubic_spline: the interpolating cubic spline with f'' = 0 at both end points.
///   Both splines continue outside [x_0, x_last] as the straight line with the end slope
///   (f'' = 0 there).
/// - multiplier: f(x) = scale g(x) for an inner function g.
///
/// Splines are solved for their knot second derivatives M_i (a tridiagonal system: the interior
/// continuity rows h_(i-1) M_(i-1) + 2 (h_(i-1) + h_i) M_i + h_i M_(i+1) = 6 (D_i - D_(i-1)),
/// D_i the chord slopes, and one row per end condition).

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsim::core {

class CoordinateFunction {
public:
    enum class Kind { Constant, Linear, Polynomial, SimmSpline, NaturalCubicSpline, Multiplier };

    /// The identity f(x) = x (linear, slope 1, intercept 0).
    CoordinateFunction() : kind_(Kind::Linear), coef_{1.0, 0.0} {}

    static CoordinateFunction constant(double value);
    static CoordinateFunction linear(double slope, double intercept);
    /// At least one coefficient, highest power first (std::invalid_argument otherwise).
    static CoordinateFunction polynomial(std::vector<double> coefficients);
    /// At least two finite points with strictly increasing x (std::invalid_argument otherwise).
    static CoordinateFunction simmSpline(std::vector<double> x, std::vector<double> y);
    static CoordinateFunction naturalCubicSpline(std::vector<double> x, std::vector<double> y);
    static CoordinateFunction multiplier(const CoordinateFunction& inner, double scale);

    /// d^order f / dx^order at x, order 0, 1 or 2 (std::invalid_argument otherwise).
    double evaluate(double x, int order = 0) const;

    Kind kind() const { return kind_; }
    /// True when f does not depend on x (a constant, or a multiplier of one, or a zero scale).
    bool isConstant() const;
    /// True for f(x) = x exactly (linear 1, 0).
    bool isIdentity() const { return kind_ == Kind::Linear && coef_[0] == 1.0 && coef_[1] == 0.0; }
    /// "constant", "linear", "polynomial", "simm_spline", "natural_cubic_spline", "multiplier".
    static const char* toString(Kind k);
    /// One line for people: "simm_spline(5 points, x in [-2.0944, 0.174533])".
    std::string describe() const;

private:
    Kind kind_ = Kind::Linear;
    std::vector<double> coef_;       ///< constant: {value}; linear: {slope, intercept}; polynomial: c_0..c_n
    std::vector<double> x_, y_, m_;  ///< spline knots and second derivatives at them
    double scale_ = 1.0;
    std::shared_ptr<const CoordinateFunction> inner_;

    explicit CoordinateFunction(Kind k) : kind_(k) {}
    static CoordinateFunction spline(Kind kind, std::vector<double> x, std::vector<double> y);
    double evaluateSpline(double x, int order) const;
};

}  // namespace fsim::core
