#pragma once
/// @file OsimFunction.h
/// OpenSim's scalar functions of one variable as they appear in .osim files (joint transform
/// axes, moving path points, coupler constraints), evaluable with their first and second
/// derivatives. Each evaluates exactly as OpenSim's class of the same name:
///
/// - Constant: f(x) = value.
/// - LinearFunction: `coefficients` = (slope, intercept), f(x) = slope x + intercept.
/// - PolynomialFunction: `coefficients` = (c_0, ..., c_n), highest power first,
///   f(x) = c_0 x^n + c_1 x^(n-1) + ... + c_n.
/// - SimmSpline: the cubic spline through (x_i, y_i) whose third derivative on the first and last
///   interval equals that of the cubic through the first and last four points (Forsythe, Malcolm
///   and Moler's end conditions; 3 points give the parabola, 2 the line). Outside [x_0, x_n-1]
///   it continues as the straight line with the end slope (f'' = 0 there).
/// - NaturalCubicSpline: the cubic spline with f'' = 0 at both ends, continued outside the same way.
/// - MultiplierFunction: f(x) = scale g(x) for its inner function g.
///
/// Units are those of the quantity described (rad or m of a coordinate in, rad or m out).

#include <memory>
#include <string>
#include <vector>

namespace fsim::opensim {

class OsimFunction;
using FunctionPtr = std::shared_ptr<const OsimFunction>;

/// A function's parameters as written: Constant {value} and LinearFunction {slope, intercept} and
/// PolynomialFunction (highest power first) in `coefficients`; splines in `x`, `y`;
/// MultiplierFunction in `scale` and `inner`.
struct FunctionParameters {
    std::vector<double> coefficients, x, y;
    double scale = 1.0;
    FunctionPtr inner;
};

class OsimFunction {
public:
    virtual ~OsimFunction() = default;
    /// OpenSim's class name ("SimmSpline", ...).
    virtual std::string getTypeName() const = 0;
    virtual double calcValue(double x) const = 0;
    /// d^order f / dx^order for order 1 or 2; other orders throw std::invalid_argument.
    virtual double calcDerivative(double x, int order) const = 0;
    /// One line for people: "SimmSpline(5 points, x in [-2.09, 0.17])", "Constant(0.02)".
    virtual std::string describe() const = 0;
    /// Equality of type and every parameter (used to compare the two file layouts).
    virtual bool equals(const OsimFunction& other) const = 0;
    virtual FunctionParameters parameters() const = 0;
};

FunctionPtr makeConstant(double value);
FunctionPtr makeLinear(double slope, double intercept);
/// coefficients highest power first; at least one.
FunctionPtr makePolynomial(std::vector<double> coefficients);
/// Both spline kinds need >= 2 points with strictly increasing x (std::invalid_argument otherwise).
FunctionPtr makeSimmSpline(std::vector<double> x, std::vector<double> y);
FunctionPtr makeNaturalCubicSpline(std::vector<double> x, std::vector<double> y);
FunctionPtr makeMultiplier(FunctionPtr inner, double scale);

/// True when both are null or both equal (OsimFunction::equals).
bool sameFunction(const FunctionPtr& a, const FunctionPtr& b);

}  // namespace fsim::opensim
