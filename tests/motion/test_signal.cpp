// The signal steps against closed forms: the Butterworth filter's frequency response (|H|^2 of one
// pass is 1/2 at the cutoff, the Butterworth magnitude elsewhere), the forward-backward filter's
// zero lag and squared magnitude on a sinusoid, reflection padding, the uniform grid.
#include "motion/Signal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

using namespace fsim::motion;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// |H(e^{i w dt})|^2 of one pass, from its coefficients.
double magnitudeSquared(const double b[4], const double a[4], double f, double dt) {
    const std::complex<double> z1 = std::exp(std::complex<double>(0, -2 * kPi * f * dt));  // z^-1
    std::complex<double> num = 0, den = 0, p = 1;
    for (int k = 0; k < 4; ++k, p *= z1) num += b[k] * p, den += a[k] * p;
    return std::norm(num / den);
}
}  // namespace

TEST(Signal, ButterworthResponseIsTheClosedForm) {
    const double dt = 1.0 / 120.0, fc = 6.0;
    double b[4], a[4];
    butterworth3Coefficients(dt, fc, b, a);
    EXPECT_EQ(a[0], 1.0);
    EXPECT_NEAR(magnitudeSquared(b, a, fc, dt), 0.5, 1e-14);  // -3 dB per pass at the cutoff
    EXPECT_NEAR(magnitudeSquared(b, a, 0.0, dt), 1.0, 1e-13);
    EXPECT_NEAR(magnitudeSquared(b, a, 60.0, dt), 0.0, 1e-14);  // the Nyquist frequency: a zero
    for (double f : {1.0, 3.0, 9.0, 15.0, 30.0, 50.0}) {
        const double r = std::tan(kPi * f * dt) / std::tan(kPi * fc * dt);
        EXPECT_NEAR(magnitudeSquared(b, a, f, dt), 1.0 / (1.0 + std::pow(r, 6)), 1e-13) << f;
    }
    EXPECT_THROW(butterworth3Coefficients(dt, 60.0, b, a), std::invalid_argument);
    EXPECT_THROW(butterworth3Coefficients(dt, 0.0, b, a), std::invalid_argument);
}

TEST(Signal, ForwardBackwardHasZeroLagAndSquaredGain) {
    const double dt = 0.005, fc = 6.0;
    for (double f : {2.0, 6.0, 10.0}) {
        std::vector<double> x;
        for (int k = 0; k < 4000; ++k) x.push_back(std::sin(2 * kPi * f * k * dt) + 0.25);
        const std::vector<double> y = lowpassButterworth3(x, dt, fc);
        const double r = std::tan(kPi * f * dt) / std::tan(kPi * fc * dt);
        const double gain = 1.0 / (1.0 + std::pow(r, 6));  // |H|^2: one pass each way
        // Far from both ends the start-up transients have died out.
        for (int k = 1500; k < 2500; k += 37)
            EXPECT_NEAR(y[k], 0.25 + gain * std::sin(2 * kPi * f * k * dt), 1e-9) << f << " " << k;
    }
    EXPECT_THROW(lowpassButterworth3({1, 2, 3}, dt, fc), std::invalid_argument);
}

TEST(Signal, PaddingReflectsAboutTheEnds) {
    const std::vector<double> x{1, 2, 4, 7};
    const std::vector<double> p = padReflected(x, 2);
    const std::vector<double> expected{1 - (4 - 1), 1 - (2 - 1), 1, 2, 4, 7, 7 + (7 - 4), 7 + (7 - 2)};
    EXPECT_EQ(p, expected);
    EXPECT_EQ(padReflected(x, 0), x);
    EXPECT_THROW(padReflected(x, 4), std::invalid_argument);
    const std::vector<double> t = padReflected({0.0, 0.1, 0.2}, 2);  // a uniform grid continues
    for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], -0.2 + 0.1 * k, 1e-15);
}

TEST(Signal, UniformGridIncludesItsEnd) {
    const std::vector<double> g = uniformGrid(-0.5, 1.5, 0.25);
    ASSERT_EQ(g.size(), 9u);
    EXPECT_DOUBLE_EQ(g.back(), 1.5);
}
