#include "motion/Signal.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fsim::motion {

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Product of two polynomials in z^-1 (coefficient k multiplies z^-k).
std::vector<double> times(const std::vector<double>& p, const std::vector<double>& q) {
    std::vector<double> r(p.size() + q.size() - 1, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
    return r;
}
std::vector<double> plus(const std::vector<double>& p, const std::vector<double>& q) {
    std::vector<double> r(std::max(p.size(), q.size()), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) r[i] += p[i];
    for (std::size_t i = 0; i < q.size(); ++i) r[i] += q[i];
    return r;
}
std::vector<double> scaled(std::vector<double> p, double s) {
    for (double& v : p) v *= s;
    return p;
}

void pass(const std::vector<double>& x, std::vector<double>& y, const double b[4], const double a[4]) {
    const std::size_t n = x.size();
    y.assign(n, 0.0);
    for (std::size_t k = 0; k < 3; ++k) y[k] = x[k];
    for (std::size_t k = 3; k < n; ++k)
        y[k] = b[0] * x[k] + b[1] * x[k - 1] + b[2] * x[k - 2] + b[3] * x[k - 3] - a[1] * y[k - 1] - a[2] * y[k - 2] -
               a[3] * y[k - 3];
}
}  // namespace

std::vector<double> padReflected(const std::vector<double>& x, int p) {
    const int n = static_cast<int>(x.size());
    if (p < 0 || p > n - 1)
        throw std::invalid_argument("padding of " + std::to_string(p) +
                                    " points needs 0..n-1 = " + std::to_string(n - 1));
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(n + 2 * p));
    for (int k = p; k >= 1; --k) out.push_back(2.0 * x[0] - x[k]);
    out.insert(out.end(), x.begin(), x.end());
    for (int k = 1; k <= p; ++k) out.push_back(2.0 * x[n - 1] - x[n - 1 - k]);
    return out;
}

void butterworth3Coefficients(double dt, double fc, double b[4], double a[4]) {
    if (!(dt > 0) || !(fc > 0) || !(fc < 0.5 / dt))
        throw std::invalid_argument("a low-pass cutoff must lie between 0 and half the sampling rate (" +
                                    std::to_string(0.5 / dt) + " Hz), got " + std::to_string(fc) + " Hz");
    // s/w = (1/W) (1 - z^-1) / (1 + z^-1) with W = tan(pi fc dt); multiplying H's numerator and
    // denominator by W^3 (1 + z^-1)^3 leaves polynomials in z^-1:
    //   H = W^3 v^3 / ((u + W v) (u^2 + W u v + W^2 v^2)),  u = 1 - z^-1, v = 1 + z^-1.
    const double W = std::tan(kPi * fc * dt);
    const std::vector<double> u{1.0, -1.0}, v{1.0, 1.0};
    const std::vector<double> first = plus(u, scaled(v, W));
    const std::vector<double> second = plus(plus(times(u, u), scaled(times(u, v), W)), scaled(times(v, v), W * W));
    const std::vector<double> den = times(first, second);
    const std::vector<double> num = scaled(times(times(v, v), v), W * W * W);
    for (int k = 0; k < 4; ++k) {
        b[k] = num[static_cast<std::size_t>(k)] / den[0];
        a[k] = den[static_cast<std::size_t>(k)] / den[0];
    }
}

std::vector<double> lowpassButterworth3(const std::vector<double>& x, double dt, double fc) {
    double b[4], a[4];
    butterworth3Coefficients(dt, fc, b, a);
    if (x.size() < 4)
        throw std::invalid_argument("a low-pass filter needs at least 4 samples, got " + std::to_string(x.size()));
    std::vector<double> forward, reversed(x.size()), back;
    pass(x, forward, b, a);
    for (std::size_t k = 0; k < x.size(); ++k) reversed[k] = forward[x.size() - 1 - k];
    pass(reversed, back, b, a);
    std::vector<double> out(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) out[k] = back[x.size() - 1 - k];
    return out;
}

std::vector<double> uniformGrid(double t0, double t1, double dt) {
    std::vector<double> g;
    for (long k = 0;; ++k) {
        const double t = t0 + static_cast<double>(k) * dt;
        if (t > t1 + 1e-9 * dt) break;
        g.push_back(t);
    }
    return g;
}

}  // namespace fsim::motion
