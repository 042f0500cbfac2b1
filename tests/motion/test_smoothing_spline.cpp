// The natural quintic smoothing spline: lambda = 0 interpolates; a quadratic is left as it is at any
// lambda (the penalty's null space); a very large lambda gives the least-squares quadratic (normal
// equations); GCV on a noisy sinusoid finds the noise variance and a better q'' than interpolation.
#include "motion/QuinticSpline.h"
#include "motion/SmoothingSpline.h"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

using namespace fsim::motion;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<double> unevenTimes(int n) {
    std::vector<double> t;
    for (int k = 0; k < n; ++k) t.push_back(0.01 * k + 0.002 * std::sin(1.7 * k));
    return t;
}
}  // namespace

TEST(SmoothingSpline, ZeroLambdaInterpolatesAndQuadraticsStay) {
    const std::vector<double> t = unevenTimes(40);
    std::vector<double> y, quad;
    for (double x : t) y.push_back(std::cos(7 * x) + 0.3 * x), quad.push_back(1 - 2 * x + 5 * x * x);
    const SmoothingFit a = smoothQuintic(t, y, 0.0);
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(a.fitted[i], y[i], 1e-10);
    EXPECT_NEAR(a.degreesOfFreedom, 40.0, 1e-8);
    const SmoothingFit q = smoothQuintic(t, quad, 1.0);
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(q.fitted[i], quad[i], 1e-9);
}

TEST(SmoothingSpline, HugeLambdaIsTheLeastSquaresQuadratic) {
    const std::vector<double> t = unevenTimes(30);
    std::vector<double> y;
    for (double x : t) y.push_back(std::sin(9 * x) + x * x * x);
    Eigen::MatrixXd X(30, 3);
    Eigen::VectorXd Y(30);
    for (int i = 0; i < 30; ++i) X(i, 0) = 1, X(i, 1) = t[i], X(i, 2) = t[i] * t[i], Y[i] = y[i];
    const Eigen::VectorXd beta = (X.transpose() * X).ldlt().solve(X.transpose() * Y);
    const SmoothingFit f = smoothQuintic(t, y, 1e25);
    for (int i = 0; i < 30; ++i) EXPECT_NEAR(f.fitted[i], (X.row(i) * beta)(0), 1e-6) << i;
    EXPECT_NEAR(f.degreesOfFreedom, 3.0, 1e-6);
}

TEST(SmoothingSpline, GcvFindsTheNoiseAndImprovesTheAcceleration) {
    // A 1 Hz motion of amplitude 1 sampled at 100 Hz with noise of standard deviation 0.002.
    const double sigma = 0.002, w = 2 * kPi;
    std::mt19937 rng(12345);
    std::normal_distribution<double> noise(0.0, sigma);
    std::vector<double> t, y;
    for (int k = 0; k < 300; ++k) t.push_back(0.01 * k), y.push_back(std::sin(w * t.back()) + noise(rng));
    const SmoothingFit f = smoothQuinticGcv(t, y);
    EXPECT_GT(f.variance, 0.5 * sigma * sigma);
    EXPECT_LT(f.variance, 2.0 * sigma * sigma);
    EXPECT_GT(f.degreesOfFreedom, 3.0);
    EXPECT_LT(f.degreesOfFreedom, 100.0);
    const QuinticSpline smooth(t, f.fitted), raw(t, y);
    double e2s = 0, e2r = 0, e0 = 0;
    int m = 0;
    for (double x = 0.5; x <= 2.5; x += 0.0037, ++m) {
        const double a = -w * w * std::sin(w * x);
        e2s += std::pow(smooth.evaluate(x, 2) - a, 2);
        e2r += std::pow(raw.evaluate(x, 2) - a, 2);
        e0 += std::pow(smooth.evaluate(x, 0) - std::sin(w * x), 2);
    }
    EXPECT_LT(std::sqrt(e0 / m), sigma);                      // closer to the truth than the data are
    EXPECT_LT(std::sqrt(e2s / m), 0.1 * std::sqrt(e2r / m));  // q'' ten times better than interpolation
    EXPECT_LT(std::sqrt(e2s / m), 0.05 * w * w);
}

TEST(SmoothingSpline, RefusesBadInput) {
    EXPECT_THROW(smoothQuintic({0, 1, 2}, {0, 1, 2}, 1.0), std::invalid_argument);
    EXPECT_THROW(smoothQuintic({0, 1, 2, 3}, {0, 1, 2, 3}, -1.0), std::invalid_argument);
    EXPECT_THROW(smoothQuintic({0, 1, 2, 3}, {0, NAN, 2, 3}, 1.0), std::invalid_argument);
}
