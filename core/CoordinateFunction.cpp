// Functions of one coordinate: constant, linear, polynomial, the two cubic splines, multiplier.
#include "core/CoordinateFunction.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fsim::core {

namespace {

void checkOrder(int order) {
    if (order < 0 || order > 2) throw std::invalid_argument("derivative order must be 0, 1 or 2");
}

/// Third divided difference f[x_a, x_a+1, x_a+2, x_a+3].
double thirdDividedDifference(const std::vector<double>& x, const std::vector<double>& y, size_t a) {
    double d[4];
    for (int i = 0; i < 4; ++i) d[i] = y[a + i];
    for (int level = 1; level < 4; ++level)
        for (int i = 0; i + level < 4; ++i) d[i] = (d[i + 1] - d[i]) / (x[a + i + level] - x[a + i]);
    return d[0];
}

}  // namespace

const char* CoordinateFunction::toString(Kind k) {
    switch (k) {
        case Kind::Constant:
            return "constant";
        case Kind::Linear:
            return "linear";
        case Kind::Polynomial:
            return "polynomial";
        case Kind::SimmSpline:
            return "simm_spline";
        case Kind::NaturalCubicSpline:
            return "natural_cubic_spline";
        case Kind::Multiplier:
            return "multiplier";
    }
    return "?";
}

CoordinateFunction CoordinateFunction::constant(double value) {
    CoordinateFunction f(Kind::Constant);
    f.coef_ = {value};
    return f;
}

CoordinateFunction CoordinateFunction::linear(double slope, double intercept) {
    CoordinateFunction f(Kind::Linear);
    f.coef_ = {slope, intercept};
    return f;
}

CoordinateFunction CoordinateFunction::polynomial(std::vector<double> coefficients) {
    if (coefficients.empty()) throw std::invalid_argument("polynomial: needs at least one coefficient");
    CoordinateFunction f(Kind::Polynomial);
    f.coef_ = std::move(coefficients);
    return f;
}

CoordinateFunction CoordinateFunction::simmSpline(std::vector<double> x, std::vector<double> y) {
    return spline(Kind::SimmSpline, std::move(x), std::move(y));
}

CoordinateFunction CoordinateFunction::naturalCubicSpline(std::vector<double> x, std::vector<double> y) {
    return spline(Kind::NaturalCubicSpline, std::move(x), std::move(y));
}

CoordinateFunction CoordinateFunction::multiplier(const CoordinateFunction& inner, double scale) {
    CoordinateFunction f(Kind::Multiplier);
    f.scale_ = scale;
    f.inner_ = std::make_shared<const CoordinateFunction>(inner);
    return f;
}

CoordinateFunction CoordinateFunction::spline(Kind kind, std::vector<double> x, std::vector<double> y) {
    const char* what = toString(kind);
    if (x.size() != y.size()) throw std::invalid_argument(std::string(what) + ": x and y differ in length");
    const size_t n = x.size();
    if (n < 2) throw std::invalid_argument(std::string(what) + ": needs at least two points");
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw std::invalid_argument(std::string(what) + ": a point is not finite");
        if (i > 0 && !(x[i] > x[i - 1])) throw std::invalid_argument(std::string(what) + ": x must increase strictly");
    }
    CoordinateFunction f(kind);
    f.m_.assign(n, 0.0);
    if (n > 2) {
        std::vector<double> h(n - 1), D(n - 1);
        for (size_t i = 0; i + 1 < n; ++i) {
            h[i] = x[i + 1] - x[i];
            D[i] = (y[i + 1] - y[i]) / h[i];
        }
        // Tridiagonal rows: sub[i] M_(i-1) + diag[i] M_i + sup[i] M_(i+1) = rhs[i].
        std::vector<double> sub(n, 0), diag(n, 0), sup(n, 0), rhs(n, 0);
        for (size_t i = 1; i + 1 < n; ++i) {
            sub[i] = h[i - 1];
            diag[i] = 2 * (h[i - 1] + h[i]);
            sup[i] = h[i];
            rhs[i] = 6 * (D[i] - D[i - 1]);
        }
        if (kind == Kind::NaturalCubicSpline) {
            diag[0] = diag[n - 1] = 1;  // M_0 = M_last = 0
        } else {
            // f''' on the end intervals: (M_1 - M_0) / h_0 = 6 f[x_0..x_3] (zero for three points,
            // the parabola), the same at the other end.
            const double t0 = n >= 4 ? 6 * thirdDividedDifference(x, y, 0) : 0.0;
            const double t1 = n >= 4 ? 6 * thirdDividedDifference(x, y, n - 4) : 0.0;
            diag[0] = -1;
            sup[0] = 1;
            rhs[0] = h[0] * t0;
            sub[n - 1] = -1;
            diag[n - 1] = 1;
            rhs[n - 1] = h[n - 2] * t1;
        }
        // Thomas algorithm (the pivots stay away from zero for both end conditions).
        for (size_t i = 1; i < n; ++i) {
            const double w = sub[i] / diag[i - 1];
            diag[i] -= w * sup[i - 1];
            rhs[i] -= w * rhs[i - 1];
        }
        f.m_[n - 1] = rhs[n - 1] / diag[n - 1];
        for (size_t i = n - 1; i-- > 0;) f.m_[i] = (rhs[i] - sup[i] * f.m_[i + 1]) / diag[i];
    }
    f.x_ = std::move(x);
    f.y_ = std::move(y);
    return f;
}

double CoordinateFunction::evaluateSpline(double x, int order) const {
    const size_t n = x_.size();
    // Value and slope at an end knot, for the straight continuation.
    auto inside = [&](size_t k, double dx, int ord) {
        const double h = x_[k + 1] - x_[k];
        const double a = m_[k], b = m_[k + 1];
        const double slope = (y_[k + 1] - y_[k]) / h - h * (2 * a + b) / 6;
        const double c3 = (b - a) / (6 * h);
        if (ord == 0) return y_[k] + dx * (slope + dx * (a / 2 + dx * c3));
        if (ord == 1) return slope + dx * (a + 3 * dx * c3);
        return a + 6 * dx * c3;
    };
    if (x < x_[0]) {
        const double s = inside(0, 0.0, 1);
        return order == 0 ? y_[0] + (x - x_[0]) * s : order == 1 ? s : 0.0;
    }
    if (x > x_[n - 1]) {
        const double s = inside(n - 2, x_[n - 1] - x_[n - 2], 1);
        return order == 0 ? y_[n - 1] + (x - x_[n - 1]) * s : order == 1 ? s : 0.0;
    }
    const auto it = std::upper_bound(x_.begin(), x_.end(), x);
    const size_t k = std::min<size_t>(static_cast<size_t>(it - x_.begin()) - 1, n - 2);
    return inside(k, x - x_[k], order);
}

double CoordinateFunction::evaluate(double x, int order) const {
    checkOrder(order);
    switch (kind_) {
        case Kind::Constant:
            return order == 0 ? coef_[0] : 0.0;
        case Kind::Linear:
            return order == 0 ? coef_[0] * x + coef_[1] : order == 1 ? coef_[0] : 0.0;
        case Kind::Polynomial: {
            const int deg = static_cast<int>(coef_.size()) - 1;
            double v = 0;
            for (int i = 0; i <= deg - order; ++i) {
                const int p = deg - i;  // power of coef_[i]
                const double k = order == 0 ? 1.0 : order == 1 ? p : p * (p - 1.0);
                v = v * x + k * coef_[static_cast<size_t>(i)];
            }
            return v;
        }
        case Kind::SimmSpline:
        case Kind::NaturalCubicSpline:
            return evaluateSpline(x, order);
        case Kind::Multiplier:
            return scale_ * inner_->evaluate(x, order);
    }
    return 0.0;
}

bool CoordinateFunction::isConstant() const {
    switch (kind_) {
        case Kind::Constant:
            return true;
        case Kind::Linear:
            return coef_[0] == 0.0;
        case Kind::Polynomial:
            for (size_t i = 0; i + 1 < coef_.size(); ++i)
                if (coef_[i] != 0.0) return false;
            return true;
        case Kind::SimmSpline:
        case Kind::NaturalCubicSpline:
            return std::all_of(y_.begin(), y_.end(), [&](double v) { return v == y_[0]; });
        case Kind::Multiplier:
            return scale_ == 0.0 || inner_->isConstant();
    }
    return false;
}

std::string CoordinateFunction::describe() const {
    std::ostringstream s;
    s.precision(6);
    s << toString(kind_);
    switch (kind_) {
        case Kind::Constant:
            s << "(" << coef_[0] << ")";
            break;
        case Kind::Linear:
            s << "(" << coef_[0] << " x + " << coef_[1] << ")";
            break;
        case Kind::Polynomial:
            s << "(degree " << coef_.size() - 1 << ")";
            break;
        case Kind::SimmSpline:
        case Kind::NaturalCubicSpline:
            s << "(" << x_.size() << " points, x in [" << x_.front() << ", " << x_.back() << "])";
            break;
        case Kind::Multiplier:
            s << "(" << scale_ << " * " << inner_->describe() << ")";
            break;
    }
    return s.str();
}

}  // namespace fsim::core
