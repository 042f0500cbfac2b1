// A trial repeated with blended seams (motion/RepeatedMotion.h): q, q', q'' continuous at every seam
// (finite differences across the seam against the function's own derivatives), the trial itself
// away from the blend, the blend's closed-form end conditions and its reported size, the refusals.
#include "motion/QuinticSpline.h"
#include "motion/RepeatedMotion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

using fsim::core::TimeFunction;
using fsim::motion::QuinticSpline;

namespace {

/// A trial whose ends differ in q, q' and q'': 0.4 + 1.2 s^2 - 0.5 sin(7 s) sampled at 100 Hz on
/// [0.1, 1.1] with spline support beyond both ends (as a padded motion has).
TimeFunction trial() {
    std::vector<double> t, y;
    for (int i = -10; i <= 130; ++i) {
        const double ti = 0.1 + 0.01 * i;
        t.push_back(ti);
        y.push_back(0.4 + 1.2 * ti * ti - 0.5 * std::sin(7.0 * ti));
    }
    return QuinticSpline(t, y).toTimeFunction();
}

constexpr double kT0 = 0.1, kT1 = 1.1, kW = 0.3;

}  // namespace

TEST(RepeatedMotion, SeamsAreContinuousInValueVelocityAndAcceleration) {
    const TimeFunction f = trial();
    double change = 0, jump[3];
    const TimeFunction r = fsim::motion::repeatFunction(f, kT0, kT1, kW, 4, change, jump);
    // The jumps the blend must absorb are large, so a blend that missed one would fail below.
    EXPECT_GT(std::fabs(jump[0]), 0.5);
    EXPECT_GT(std::fabs(jump[1]), 1.0);
    EXPECT_GT(std::fabs(jump[2]), 5.0);
    for (int k = 1; k < 4; ++k) {
        const double ts = kT0 + k * (kT1 - kT0);
        // The blend is C^2, not C^3: the second difference carries the jump in q''' times h / 6.
        const double h = 1e-5;
        double q, qd, qdd;
        r.evaluate(ts, q, qd, qdd);
        // Value: the limits from both sides.
        EXPECT_NEAR(r.value(ts - 1e-9), r.value(ts + 1e-9), 1e-7) << "seam " << k;
        // Velocity and acceleration: central differences across the seam.
        EXPECT_NEAR((r.value(ts + h) - r.value(ts - h)) / (2 * h), qd, 1e-5) << "seam " << k;
        EXPECT_NEAR((r.value(ts + h) - 2 * q + r.value(ts - h)) / (h * h), qdd, 2e-2) << "seam " << k;
        // And the derivatives' own limits from both sides.
        EXPECT_NEAR(r.derivative(ts - 1e-9), r.derivative(ts + 1e-9), 1e-6) << "seam " << k;
        EXPECT_NEAR(r.secondDerivative(ts - 1e-9), r.secondDerivative(ts + 1e-9), 1e-4) << "seam " << k;
        // The repetition starts where the trial ended.
        EXPECT_NEAR(q, f.value(kT1), 1e-10);
        EXPECT_NEAR(qd, f.derivative(kT1), 1e-8);
        EXPECT_NEAR(qdd, f.secondDerivative(kT1), 1e-6);
    }
    // Finite differences inside the blend agree with the blended function's derivatives too.
    for (double s : {0.05, 0.13, 0.29}) {
        const double t = kT0 + 2 * (kT1 - kT0) + s, h = 1e-5;
        EXPECT_NEAR((r.value(t + h) - r.value(t - h)) / (2 * h), r.derivative(t), 1e-5) << s;
        EXPECT_NEAR((r.derivative(t + h) - r.derivative(t - h)) / (2 * h), r.secondDerivative(t), 1e-4) << s;
    }
}

TEST(RepeatedMotion, EqualsTheTrialAwayFromTheBlend) {
    const TimeFunction f = trial();
    double change = 0;
    const int n = 5;
    const TimeFunction r = fsim::motion::repeatFunction(f, kT0, kT1, kW, n, change);
    const double T = kT1 - kT0;
    for (int k = 0; k < n; ++k)
        for (int i = 0; i <= 200; ++i) {
            const double s = T * i / 200.0;
            if (k > 0 && s < kW) continue;  // the blend
            if (k + 1 == n && i == 200) continue;
            const double t = kT0 + k * T + std::min(s, T - 1e-12);
            double a[3], b[3];
            r.evaluate(t, a[0], a[1], a[2]);
            f.evaluate(kT0 + std::min(s, T - 1e-12), b[0], b[1], b[2]);
            ASSERT_NEAR(a[0], b[0], 1e-9) << "repetition " << k << ", s = " << s;
            ASSERT_NEAR(a[1], b[1], 1e-7) << "repetition " << k << ", s = " << s;
            ASSERT_NEAR(a[2], b[2], 1e-5) << "repetition " << k << ", s = " << s;
        }
    // Inside the blend of a later repetition the difference is the correction c(s), whose largest
    // size is the reported one (sampled, it cannot exceed it and comes close).
    double sampled = 0;
    for (int i = 0; i <= 3000; ++i) {
        const double s = kW * i / 3000.0;
        sampled = std::max(sampled, std::fabs(r.value(kT0 + 3 * T + s) - f.value(kT0 + s)));
    }
    EXPECT_LE(sampled, change + 1e-9);
    EXPECT_GE(sampled, change - 1e-6);
    // Beyond the blend window the repetitions differ from the trial by nothing at all in q.
    EXPECT_NEAR(r.value(kT0 + 3 * T + kW + 1e-6), f.value(kT0 + kW + 1e-6), 1e-9);
}

TEST(RepeatedMotion, BlendIsTheQuinticHermiteOfTheJumps) {
    const double D[3] = {0.7, -2.0, 15.0};
    const double w = 0.25;
    const TimeFunction c = fsim::motion::blendCorrection(D, w);
    double v[3];
    c.evaluate(0.0, v[0], v[1], v[2]);
    EXPECT_NEAR(v[0], D[0], 1e-12);
    EXPECT_NEAR(v[1], D[1], 1e-12);
    EXPECT_NEAR(v[2], D[2], 1e-10);
    c.evaluate(w - 1e-12, v[0], v[1], v[2]);  // the right end of the one piece
    EXPECT_NEAR(v[0], 0.0, 1e-9);
    EXPECT_NEAR(v[1], 0.0, 1e-8);
    EXPECT_NEAR(v[2], 0.0, 1e-6);
    // With only a jump in value the blend is the smoothstep D0 (1 - (10 x^3 - 15 x^4 + 6 x^5)).
    const double D0[3] = {1.5, 0.0, 0.0};
    const TimeFunction s = fsim::motion::blendCorrection(D0, w);
    for (double x : {0.1, 0.5, 0.8}) {
        const double smooth = 10 * std::pow(x, 3) - 15 * std::pow(x, 4) + 6 * std::pow(x, 5);
        EXPECT_NEAR(s.value(x * w), 1.5 * (1 - smooth), 1e-12) << x;
    }
}

TEST(RepeatedMotion, ConstantsStayAndBadOptionsAreRefused) {
    double change = 1;
    const TimeFunction k = fsim::motion::repeatFunction(TimeFunction::constant(0.3), 0, 1, 0.2, 10, change);
    EXPECT_EQ(k.getType(), TimeFunction::Type::Constant);
    EXPECT_DOUBLE_EQ(k.value(7.5), 0.3);
    EXPECT_EQ(change, 0.0);
    const TimeFunction f = trial();
    EXPECT_THROW(fsim::motion::repeatFunction(f, kT0, kT1, 0.0, 3, change), std::invalid_argument);
    EXPECT_THROW(fsim::motion::repeatFunction(f, kT0, kT1, 1.5, 3, change), std::invalid_argument);
    EXPECT_THROW(fsim::motion::repeatFunction(f, kT0, kT1, kW, 0, change), std::invalid_argument);
    EXPECT_THROW(fsim::motion::repeatFunction(f, kT1, kT0, kW, 3, change), std::invalid_argument);
    EXPECT_THROW(fsim::motion::repeatFunction(f, -1.0, kT1, kW, 3, change),
                 std::invalid_argument);  // outside the breaks
    EXPECT_THROW(fsim::motion::repeatFunction(TimeFunction::sinusoid(0, 1, 1, 0), 0, 1, 0.2, 3, change),
                 std::invalid_argument);
    // A blend as long as the trial is allowed: the seams stay continuous.
    const TimeFunction r = fsim::motion::repeatFunction(f, kT0, kT1, kT1 - kT0, 3, change);
    const double ts = kT1;
    EXPECT_NEAR(r.derivative(ts - 1e-9), r.derivative(ts + 1e-9), 1e-6);
}
