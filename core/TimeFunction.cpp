#include "core/TimeFunction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace fsim::core {

namespace {
constexpr double kPi = 3.14159265358979323846;

/// The knot second derivatives M of the natural cubic spline through (t, y): M_0 = M_{n-1} = 0
/// and the tridiagonal system of the file comment for the interior ones, solved by the Thomas
/// algorithm (the system is diagonally dominant, so it needs no pivoting).
std::vector<double> naturalSplineSecondDerivatives(const std::vector<double>& t, const std::vector<double>& y) {
    const std::size_t n = t.size();
    std::vector<double> M(n, 0.0);
    if (n == 2) return M;
    const std::size_t m = n - 2;  // unknowns M_1 .. M_{n-2}
    std::vector<double> diag(m), upper(m), rhs(m);
    for (std::size_t k = 0; k < m; ++k) {
        const std::size_t i = k + 1;
        const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
        diag[k] = 2.0 * (h0 + h1);
        upper[k] = h1;
        rhs[k] = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    }
    for (std::size_t k = 1; k < m; ++k) {
        const double lower = t[k + 1] - t[k];  // h_{i-1} of row k (i = k + 1)
        const double w = lower / diag[k - 1];
        diag[k] -= w * upper[k - 1];
        rhs[k] -= w * rhs[k - 1];
    }
    M[m] = rhs[m - 1] / diag[m - 1];
    for (std::size_t k = m - 1; k-- > 0;) M[k + 1] = (rhs[k] - upper[k] * M[k + 2]) / diag[k];
    return M;
}
}  // namespace

TimeFunction TimeFunction::constant(double value) {
    TimeFunction f;
    f.type_ = Type::Constant;
    f.mean_ = value;
    return f;
}

TimeFunction TimeFunction::sinusoid(double mean, double amplitude, double frequencyHz, double phaseRad) {
    TimeFunction f;
    f.type_ = Type::Sinusoid;
    f.mean_ = mean;
    f.amplitude_ = amplitude;
    f.frequency_ = frequencyHz;
    f.phase_ = phaseRad;
    return f;
}

TimeFunction TimeFunction::spline(std::vector<double> times, std::vector<double> values) {
    const std::size_t n = times.size();
    if (n < 2) throw std::invalid_argument("a spline needs at least 2 knots");
    if (values.size() != n)
        throw std::invalid_argument("a spline needs as many values as times (" + std::to_string(n) + " times, " +
                                    std::to_string(values.size()) + " values)");
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (!(times[i + 1] > times[i]))
            throw std::invalid_argument("spline times must be strictly increasing (times[" + std::to_string(i + 1) +
                                        "] <= times[" + std::to_string(i) + "])");
    TimeFunction f;
    f.type_ = Type::Spline;
    f.secondDerivatives_ = naturalSplineSecondDerivatives(times, values);
    f.times_ = std::move(times);
    f.values_ = std::move(values);
    return f;
}

TimeFunction TimeFunction::scaled(double s) const {
    switch (type_) {
        case Type::Constant:
            return constant(s * mean_);
        case Type::Sinusoid:
            return sinusoid(s * mean_, s * amplitude_, frequency_, phase_);
        case Type::Spline: {
            std::vector<double> v = values_;
            for (double& x : v) x *= s;
            return spline(times_, std::move(v));
        }
        case Type::Piecewise: {
            std::vector<double> c = coefficients_;
            for (double& x : c) x *= s;
            return piecewise(times_, degree_, std::move(c));
        }
    }
    throw std::logic_error("TimeFunction::scaled: unknown type");
}

void TimeFunction::evaluate(double t, double& f, double& fd, double& fdd) const {
    switch (type_) {
        case Type::Constant:
            f = mean_;
            fd = fdd = 0.0;
            return;
        case Type::Sinusoid: {
            const double w = 2.0 * kPi * frequency_;
            const double arg = w * t + phase_;
            const double s = std::sin(arg);
            f = mean_ + amplitude_ * s;
            fd = amplitude_ * w * std::cos(arg);
            fdd = -amplitude_ * w * w * s;
            return;
        }
        case Type::Spline: {
            const std::size_t n = times_.size();
            const std::vector<double>& y = values_;
            const std::vector<double>& M = secondDerivatives_;
            if (t <= times_.front() || t >= times_.back()) {
                // The tangent line at the end knot; its slope from the end piece's cubic.
                const bool right = t >= times_.back();
                const std::size_t a = right ? n - 2 : 0, i = right ? n - 1 : 0;
                const double h = times_[a + 1] - times_[a];
                const double s = (y[a + 1] - y[a]) / h;
                const double slope =
                    right ? s + h / 6.0 * (M[a] + 2.0 * M[a + 1]) : s - h / 6.0 * (2.0 * M[a] + M[a + 1]);
                f = y[i] + slope * (t - times_[i]);
                fd = slope;
                fdd = 0.0;
                return;
            }
            const std::size_t i =
                static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
            const double h = times_[i + 1] - times_[i];
            const double A = (times_[i + 1] - t) / h, B = (t - times_[i]) / h;
            f = A * y[i] + B * y[i + 1] + ((A * A * A - A) * M[i] + (B * B * B - B) * M[i + 1]) * h * h / 6.0;
            fd =
                (y[i + 1] - y[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * M[i] + (3.0 * B * B - 1.0) / 6.0 * h * M[i + 1];
            fdd = A * M[i] + B * M[i + 1];
            return;
        }
        case Type::Piecewise:
            evaluatePiecewise(t, f, fd, fdd);
            return;
    }
    f = fd = fdd = 0.0;
}

double TimeFunction::evaluate(double t, int order) const {
    if (order < 0 || order > 2) throw std::invalid_argument("TimeFunction: order must be 0, 1 or 2");
    double d[3];
    evaluate(t, d[0], d[1], d[2]);
    return d[order];
}

int TimeFunction::stationaryTimes(std::size_t i, double out[2]) const {
    // On piece i, f'(t) = c0 + c1 B + c2 B^2 with B = (t - t_i) / h (differentiate the file
    // comment's cubic; A = 1 - B).
    const double a = times_[i], h = times_[i + 1] - a;
    const double Mi = secondDerivatives_[i], Mj = secondDerivatives_[i + 1];
    const double c0 = (values_[i + 1] - values_[i]) / h - h * Mi / 3.0 - h * Mj / 6.0;
    const double c1 = h * Mi, c2 = h * (Mj - Mi) / 2.0;
    double B[2];
    int nB = 0;
    if (std::fabs(c2) > 1e-300) {
        const double disc = c1 * c1 - 4.0 * c2 * c0;
        if (disc >= 0) {
            // The numerically stable pair of roots: q / c2 and c0 / q.
            const double sq = std::sqrt(disc);
            const double q = -0.5 * (c1 + (c1 >= 0 ? sq : -sq));
            B[nB++] = q / c2;
            if (q != 0.0) B[nB++] = c0 / q;
        }
    } else if (std::fabs(c1) > 1e-300) {
        B[nB++] = -c0 / c1;
    }
    int n = 0;
    for (int k = 0; k < nB; ++k)
        if (B[k] > 0.0 && B[k] < 1.0) out[n++] = a + B[k] * h;
    return n;
}

TimeFunction::Range TimeFunction::range(double t0, double t1) const {
    if (t1 < t0) std::swap(t0, t1);
    Range r;
    r.min = r.max = evaluate(t0);
    r.tMin = r.tMax = t0;
    auto take = [&](double t) {
        const double v = evaluate(t);
        if (v < r.min) r.min = v, r.tMin = t;
        if (v > r.max) r.max = v, r.tMax = t;
    };
    switch (type_) {
        case Type::Constant:
            return r;
        case Type::Sinusoid: {
            take(t1);
            if (amplitude_ == 0.0 || frequency_ == 0.0) return r;
            const double w = 2.0 * kPi * frequency_;
            // The earliest t >= t0 at which the argument w t + phase equals theta (mod 2 pi); the
            // 1e-12 keeps an extreme that falls on t0 itself at t0.
            auto firstTime = [&](double theta) {
                const double k = std::ceil((w * t0 + phase_ - theta) / (2.0 * kPi) - 1e-12);
                return (theta + 2.0 * kPi * k - phase_) / w;
            };
            const double up = amplitude_ > 0 ? kPi / 2 : -kPi / 2;  // argument of the maximum
            const double tTop = firstTime(up), tBottom = firstTime(up + kPi);
            if (tTop <= t1) r.max = mean_ + std::fabs(amplitude_), r.tMax = std::max(tTop, t0);
            if (tBottom <= t1) r.min = mean_ - std::fabs(amplitude_), r.tMin = std::max(tBottom, t0);
            return r;
        }
        case Type::Spline: {
            take(t1);
            const std::size_t n = times_.size();
            for (std::size_t i = 0; i + 1 < n; ++i) {
                if (times_[i + 1] <= t0 || times_[i] >= t1) continue;
                if (times_[i] > t0) take(times_[i]);
                double ts[2];
                const int m = stationaryTimes(i, ts);
                for (int k = 0; k < m; ++k)
                    if (ts[k] > t0 && ts[k] < t1) take(ts[k]);
            }
            return r;
        }
        case Type::Piecewise:
            return piecewiseRange(t0, t1, r);
    }
    return r;
}

}  // namespace fsim::core
