#include "natural_coords/TimeFunction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fsim::nc {

TimeFunction TimeFunction::constant(double value) {
    TimeFunction f;
    f.kind_ = Kind::Constant;
    f.a_ = value;
    return f;
}

TimeFunction TimeFunction::sinusoid(double mean, double amplitude, double frequencyHz, double phaseRad) {
    TimeFunction f;
    f.kind_ = Kind::Sinusoid;
    f.a_ = mean;
    f.b_ = amplitude;
    f.c_ = 2.0 * M_PI * frequencyHz;
    f.d_ = phaseRad;
    return f;
}

TimeFunction TimeFunction::cubicSpline(std::vector<double> times, std::vector<double> values) {
    const std::size_t n = times.size();
    if (n < 2 || values.size() != n)
        throw std::invalid_argument("TimeFunction::cubicSpline: need at least 2 points and as many values as times (got " +
                                    std::to_string(n) + " times, " + std::to_string(values.size()) + " values)");
    for (std::size_t i = 1; i < n; ++i)
        if (!(times[i] > times[i - 1]))
            throw std::invalid_argument("TimeFunction::cubicSpline: times must increase strictly (t[" +
                                        std::to_string(i) + "] = " + std::to_string(times[i]) + ")");
    TimeFunction f;
    f.kind_ = Kind::CubicSpline;
    f.t_ = std::move(times);
    f.y_ = std::move(values);
    // Natural spline: solve the tridiagonal system for the knot second derivatives m_i,
    // h_{i-1} m_{i-1} + 2 (h_{i-1} + h_i) m_i + h_i m_{i+1} = 6 (s_i - s_{i-1}), m_0 = m_{n-1} = 0.
    f.m_.assign(n, 0.0);
    if (n > 2) {
        std::vector<double> diag(n, 0.0), rhs(n, 0.0), up(n, 0.0);
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double h0 = f.t_[i] - f.t_[i - 1], h1 = f.t_[i + 1] - f.t_[i];
            diag[i] = 2.0 * (h0 + h1);
            up[i] = h1;
            rhs[i] = 6.0 * ((f.y_[i + 1] - f.y_[i]) / h1 - (f.y_[i] - f.y_[i - 1]) / h0);
        }
        // Thomas algorithm on rows 1..n-2 (sub-diagonal of row i is h_{i-1}).
        for (std::size_t i = 2; i + 1 < n; ++i) {
            const double lower = f.t_[i] - f.t_[i - 1];
            const double w = lower / diag[i - 1];
            diag[i] -= w * up[i - 1];
            rhs[i] -= w * rhs[i - 1];
        }
        for (std::size_t i = n - 2; i >= 1; --i) {
            f.m_[i] = (rhs[i] - up[i] * f.m_[i + 1]) / diag[i];
            if (i == 1) break;
        }
    }
    return f;
}

void TimeFunction::evaluate(double t, double& v, double& vd, double& vdd) const {
    switch (kind_) {
    case Kind::Constant:
        v = a_;
        vd = vdd = 0.0;
        return;
    case Kind::Sinusoid: {
        const double arg = c_ * t + d_;
        const double s = std::sin(arg), c = std::cos(arg);
        v = a_ + b_ * s;
        vd = b_ * c_ * c;
        vdd = -b_ * c_ * c_ * s;
        return;
    }
    case Kind::CubicSpline: {
        const std::size_t n = t_.size();
        // Segment i covers [t_i, t_{i+1}].
        std::size_t i;
        if (t <= t_.front()) i = 0;
        else if (t >= t_.back()) i = n - 2;
        else i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
        const double h = t_[i + 1] - t_[i];
        auto slopeAt = [&](double tt, double& val, double& d1, double& d2) {
            const double A = (t_[i + 1] - tt) / h, B = (tt - t_[i]) / h;
            val = A * y_[i] + B * y_[i + 1] + ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * h * h / 6.0;
            d1 = (y_[i + 1] - y_[i]) / h - (3 * A * A - 1) / 6.0 * h * m_[i] + (3 * B * B - 1) / 6.0 * h * m_[i + 1];
            d2 = A * m_[i] + B * m_[i + 1];
        };
        if (t < t_.front() || t > t_.back()) {
            const double te = t < t_.front() ? t_.front() : t_.back();
            double ve, de, dde;
            slopeAt(te, ve, de, dde);
            v = ve + de * (t - te);
            vd = de;
            vdd = 0.0;
            return;
        }
        slopeAt(t, v, vd, vdd);
        return;
    }
    }
    v = vd = vdd = 0.0;
}

double TimeFunction::value(double t) const {
    double v, vd, vdd;
    evaluate(t, v, vd, vdd);
    return v;
}
double TimeFunction::derivative(double t) const {
    double v, vd, vdd;
    evaluate(t, v, vd, vdd);
    return vd;
}
double TimeFunction::secondDerivative(double t) const {
    double v, vd, vdd;
    evaluate(t, v, vd, vdd);
    return vdd;
}

}  // namespace fsim::nc
