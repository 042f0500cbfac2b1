// The natural quintic spline against an independent construction of the same function: the
// natural spline of degree 5 through (x_i, y_i) is also f(x) = a0 + a1 x + a2 x^2 + sum c_i
// |x - x_i|^5 with sum c_i = sum c_i x_i = sum c_i x_i^2 = 0 (a dense linear system). Also:
// interpolation, C^4 at the knots, the natural end conditions f''' = f'''' = 0, exact
// reproduction of a quadratic, the order-6 accuracy on a smooth function.
#include "motion/QuinticSpline.h"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cmath>
#include <vector>

using fsim::motion::QuinticSpline;

namespace {
/// d^order/dx^order of the representation above.
struct Polyharmonic {
    std::vector<double> x;
    Eigen::VectorXd coef;  // c_0..c_{n-1}, a0, a1, a2
    Polyharmonic(const std::vector<double>& xs, const std::vector<double>& ys) : x(xs) {
        const int n = static_cast<int>(xs.size());
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 3, n + 3);
        Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 3);
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j) A(i, j) = std::pow(std::fabs(xs[i] - xs[j]), 5);
            for (int k = 0; k < 3; ++k) A(i, n + k) = A(n + k, i) = std::pow(xs[i], k);
            b[i] = ys[i];
        }
        coef = A.fullPivLu().solve(b);
    }
    double eval(double t, int order) const {
        const int n = static_cast<int>(x.size());
        double v = 0;
        for (int i = 0; i < n; ++i) {
            const double d = t - x[i], s = d < 0 ? -1.0 : 1.0, a = std::fabs(d);
            const double terms[4] = {std::pow(a, 5), 5 * s * std::pow(a, 4), 20 * std::pow(a, 3), 60 * s * a * a};
            v += coef[i] * terms[order];
        }
        const double a0 = coef[n], a1 = coef[n + 1], a2 = coef[n + 2];
        const double poly[4] = {a0 + a1 * t + a2 * t * t, a1 + 2 * a2 * t, 2 * a2, 0.0};
        return v + poly[order];
    }
};

const std::vector<double> kX{0.0, 0.13, 0.3, 0.41, 0.62, 0.7, 0.88, 1.0};
const std::vector<double> kY{0.2, -0.1, 0.4, 0.35, -0.2, 0.05, 0.3, -0.15};
}  // namespace

TEST(QuinticSpline, IsTheNaturalSplineOfDegreeFive) {
    const QuinticSpline s(kX, kY);
    const Polyharmonic p(kX, kY);
    for (double t = 0.0; t <= 1.0; t += 0.0137)
        for (int order = 0; order <= 3; ++order)
            EXPECT_NEAR(s.evaluate(t, order), p.eval(t, order), 1e-8 * std::pow(10.0, order)) << t << " " << order;
}

TEST(QuinticSpline, InterpolatesIsC4AndNaturalAtTheEnds) {
    const QuinticSpline s(kX, kY);
    for (std::size_t i = 0; i < kX.size(); ++i) EXPECT_NEAR(s.evaluate(kX[i]), kY[i], 1e-13);
    const double e = 1e-9;
    for (std::size_t i = 1; i + 1 < kX.size(); ++i)
        for (int order = 0; order <= 4; ++order) {
            const double scale = 1.0 + std::fabs(s.evaluate(kX[i], order));
            EXPECT_NEAR(s.evaluate(kX[i] - e, order), s.evaluate(kX[i] + e, order), 1e-6 * scale)
                << "knot " << i << " order " << order;
        }
    for (double end : {kX.front(), kX.back()}) {
        const double scale = 1.0 + std::fabs(s.evaluate(0.5, 3));
        EXPECT_NEAR(s.evaluate(end, 3), 0.0, 1e-9 * scale);
        EXPECT_NEAR(s.evaluate(end, 4), 0.0, 1e-8 * scale);
    }
}

TEST(QuinticSpline, ReproducesAQuadraticExactly) {
    std::vector<double> x, y;
    for (int k = 0; k < 30; ++k) {
        const double t = 0.4 + 0.0083 * k + 1e-4 * std::sin(k);  // uneven steps
        x.push_back(t);
        y.push_back(0.2 - 1.5 * t + 3.0 * t * t);
    }
    const QuinticSpline s(x, y);
    for (double t = x.front(); t <= x.back(); t += 0.0011) {
        EXPECT_NEAR(s.evaluate(t, 0), 0.2 - 1.5 * t + 3.0 * t * t, 1e-12);
        EXPECT_NEAR(s.evaluate(t, 1), -1.5 + 6.0 * t, 1e-9);
        EXPECT_NEAR(s.evaluate(t, 2), 6.0, 1e-6);
    }
    const fsim::core::TimeFunction f = s.toTimeFunction(2.0);
    EXPECT_NEAR(f.value(0.5), 2.0 * (0.2 - 1.5 * 0.5 + 0.75), 1e-12);
    EXPECT_NEAR(f.secondDerivative(0.5), 12.0, 2e-6);
}

TEST(QuinticSpline, IsSixthOrderAccurateInsideOnSmoothData) {
    // sin(6 pi t) sampled at 120 Hz, as a 3 Hz joint motion: inside (away from the natural ends)
    // the error is O(h^6) in f and about h^4 in f''.
    std::vector<double> x, y;
    const double w = 6 * 3.14159265358979323846;
    for (int k = 0; k <= 240; ++k) x.push_back(k / 120.0), y.push_back(std::sin(w * k / 120.0));
    const QuinticSpline s(x, y);
    for (double t = 0.5; t <= 1.5; t += 0.00731) {
        EXPECT_NEAR(s.evaluate(t, 0), std::sin(w * t), 1e-7);
        EXPECT_NEAR(s.evaluate(t, 1), w * std::cos(w * t), 1e-4);
        EXPECT_NEAR(s.evaluate(t, 2), -w * w * std::sin(w * t), 3e-2);  // relative 1e-4 of w^2
    }
}

TEST(QuinticSpline, RefusesBadTables) {
    EXPECT_THROW(QuinticSpline({0, 1}, {0, 1}), std::invalid_argument);
    EXPECT_THROW(QuinticSpline({0, 1, 1}, {0, 1, 2}), std::invalid_argument);
    EXPECT_THROW(QuinticSpline({0, 1, 2}, {0, NAN, 2}), std::invalid_argument);
}
