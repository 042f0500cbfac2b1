// TimeFunction's piecewise polynomials (TimeFunction.h, type `piecewise`): construction,
// evaluation and the exact range.
#include "core/TimeFunction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace fsim::core {

namespace {

/// p(x) = sum_k c[k] x^k by Horner's rule.
double horner(const double* c, int degree, double x) {
    double v = c[degree];
    for (int k = degree - 1; k >= 0; --k) v = v * x + c[k];
    return v;
}

/// The real roots of p (coefficients c[0..degree]) strictly inside (lo, hi), ascending. The roots
/// of p' split (lo, hi) into pieces on which p is monotone; a piece whose ends differ in sign holds
/// exactly one root, found by bisection until the interval cannot shrink.
void rootsInside(const std::vector<double>& c, double lo, double hi, std::vector<double>& out) {
    int degree = static_cast<int>(c.size()) - 1;
    while (degree > 0 && c[degree] == 0.0) --degree;
    if (degree <= 0) return;
    if (degree == 1) {
        const double x = -c[0] / c[1];
        if (x > lo && x < hi) out.push_back(x);
        return;
    }
    std::vector<double> d(degree);
    for (int k = 1; k <= degree; ++k) d[k - 1] = k * c[k];
    std::vector<double> marks{lo};
    rootsInside(d, lo, hi, marks);
    marks.push_back(hi);
    for (std::size_t j = 0; j + 1 < marks.size(); ++j) {
        double a = marks[j], b = marks[j + 1];
        const double pa = horner(c.data(), degree, a), pb = horner(c.data(), degree, b);
        if (pb == 0.0 && j + 2 < marks.size()) {
            out.push_back(b);  // a double root at a stationary point of p
            continue;
        }
        if ((pa < 0.0) == (pb < 0.0) || pa == 0.0) continue;
        const bool rising = pa < 0.0;
        for (int it = 0; it < 200; ++it) {
            const double m = 0.5 * (a + b);
            if (m <= a || m >= b) break;
            const double pm = horner(c.data(), degree, m);
            if (pm == 0.0) {
                a = b = m;
                break;
            }
            ((pm < 0.0) == rising ? a : b) = m;
        }
        const double x = 0.5 * (a + b);
        if (x > lo && x < hi) out.push_back(x);
    }
}

}  // namespace

TimeFunction TimeFunction::piecewise(std::vector<double> breaks, int degree, std::vector<double> coefficients) {
    const std::size_t n = breaks.size();
    if (n < 2) throw std::invalid_argument("a piecewise polynomial needs at least 2 breaks");
    if (degree < 0 || degree > 9)
        throw std::invalid_argument("a piecewise polynomial's degree must be 0..9, got " + std::to_string(degree));
    const std::size_t expected = (n - 1) * static_cast<std::size_t>(degree + 1);
    if (coefficients.size() != expected)
        throw std::invalid_argument("a piecewise polynomial of degree " + std::to_string(degree) + " on " +
                                    std::to_string(n) + " breaks needs " + std::to_string(expected) +
                                    " coefficients, got " + std::to_string(coefficients.size()));
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (!(breaks[i + 1] > breaks[i]))
            throw std::invalid_argument("piecewise breaks must be strictly increasing (breaks[" +
                                        std::to_string(i + 1) + "] <= breaks[" + std::to_string(i) + "])");
    for (std::size_t k = 0; k < coefficients.size(); ++k)
        if (!std::isfinite(coefficients[k]))
            throw std::invalid_argument("piecewise coefficient " + std::to_string(k) + " is not finite");
    TimeFunction f;
    f.type_ = Type::Piecewise;
    f.times_ = std::move(breaks);
    f.degree_ = degree;
    f.coefficients_ = std::move(coefficients);
    return f;
}

void TimeFunction::evaluatePiecewise(double t, double& f, double& fd, double& fdd) const {
    const std::size_t n = times_.size();
    const int m = degree_ + 1;
    // The piece and the point at which to take f, f', f''; beyond the breaks, the end break.
    std::size_t i;
    double x;
    bool outside = false;
    double beyond = 0.0;  // t minus the end break, outside
    if (t < times_.front()) {
        i = 0, x = 0.0, outside = true, beyond = t - times_.front();
    } else if (t > times_.back()) {
        i = n - 2, x = times_[n - 1] - times_[n - 2], outside = true, beyond = t - times_.back();
    } else {
        i = std::min<std::size_t>(
            static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1, n - 2);
        x = t - times_[i];
    }
    const double* c = coefficients_.data() + i * static_cast<std::size_t>(m);
    double v = 0.0, d1 = 0.0, d2 = 0.0;
    for (int k = degree_; k >= 0; --k) {
        d2 = d2 * x + 2.0 * d1;
        d1 = d1 * x + v;
        v = v * x + c[k];
    }
    if (outside) {
        f = v + d1 * beyond + 0.5 * d2 * beyond * beyond;
        fd = d1 + d2 * beyond;
        fdd = d2;
        return;
    }
    f = v, fd = d1, fdd = d2;
}

TimeFunction::Range TimeFunction::piecewiseRange(double t0, double t1, Range r) const {
    auto take = [&](double t) {
        const double v = evaluate(t);
        if (v < r.min) r.min = v, r.tMin = t;
        if (v > r.max) r.max = v, r.tMax = t;
    };
    take(t1);
    const std::size_t n = times_.size();
    // Beyond the breaks: the vertex of the Taylor parabola.
    for (int side = 0; side < 2; ++side) {
        const double tb = side == 0 ? times_.front() : times_.back();
        double f, fd, fdd;
        evaluatePiecewise(tb, f, fd, fdd);
        if (fdd == 0.0) continue;
        const double tv = tb - fd / fdd;
        if ((side == 0 ? tv < tb : tv > tb) && tv > t0 && tv < t1) take(tv);
    }
    const int m = degree_ + 1;
    std::vector<double> d(static_cast<std::size_t>(std::max(degree_, 1)), 0.0), roots;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double a = times_[i], b = times_[i + 1];
        if (b <= t0 || a >= t1) continue;
        if (a > t0) take(a);
        const double* c = coefficients_.data() + i * static_cast<std::size_t>(m);
        for (int k = 1; k <= degree_; ++k) d[k - 1] = k * c[k];
        roots.clear();
        if (degree_ >= 1) rootsInside(d, std::max(a, t0) - a, std::min(b, t1) - a, roots);
        for (double x : roots) take(a + x);
    }
    return r;
}

}  // namespace fsim::core
