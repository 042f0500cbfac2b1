// TimeFunction: constant, sinusoid and natural cubic spline values against closed forms,
// derivatives against central finite differences, ranges against dense sampling.
#include "core/TimeFunction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using fsim::core::TimeFunction;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Central finite difference of order `order - 1` of f, to compare with order `order`.
/// Step 1e-5: truncation h^2/6 f''' ~ 1e-10 |f'''|, round-off ~1e-16 |f| / h ~ 1e-11.
double finiteDifference(const TimeFunction& f, double t, int order) {
    const double h = 1e-5;
    return (f.evaluate(t + h, order - 1) - f.evaluate(t - h, order - 1)) / (2 * h);
}

/// A spline that overshoots its knots between them (knots 0, 1, -1, 0.5, 2).
TimeFunction wavySpline() { return TimeFunction::spline({0, 0.5, 1.5, 2.0, 3.0}, {0, 1, -1, 0.5, 2}); }
}  // namespace

TEST(TimeFunction, ConstantHasZeroDerivatives) {
    const TimeFunction f = TimeFunction::constant(1.25);
    EXPECT_EQ(f.evaluate(-3.0), 1.25);
    EXPECT_EQ(f.evaluate(7.0, 1), 0.0);
    EXPECT_EQ(f.evaluate(7.0, 2), 0.0);
    const TimeFunction::Range r = f.range(0, 10);
    EXPECT_EQ(r.min, 1.25);
    EXPECT_EQ(r.max, 1.25);
    EXPECT_EQ(TimeFunction().evaluate(3.0), 0.0);  // the default is the constant 0
}

TEST(TimeFunction, SinusoidValuesAndDerivatives) {
    const TimeFunction f = TimeFunction::sinusoid(0.5, 0.2, 0.25, kPi / 6);
    const double w = 2 * kPi * 0.25;
    for (double t : {0.0, 0.3, 1.7, 5.2}) {
        EXPECT_NEAR(f.evaluate(t), 0.5 + 0.2 * std::sin(w * t + kPi / 6), 1e-15);
        EXPECT_NEAR(f.evaluate(t, 1), finiteDifference(f, t, 1), 1e-8);
        EXPECT_NEAR(f.evaluate(t, 2), finiteDifference(f, t, 2), 1e-8);
    }
}

TEST(TimeFunction, SinusoidRangeIsExact) {
    const TimeFunction f = TimeFunction::sinusoid(1.0, 0.5, 1.0, 0.0);
    // Over a full period: mean +- amplitude, first reached at t = 0.25 and 0.75 s.
    TimeFunction::Range r = f.range(0, 2);
    EXPECT_DOUBLE_EQ(r.min, 0.5);
    EXPECT_DOUBLE_EQ(r.max, 1.5);
    EXPECT_NEAR(r.tMax, 0.25, 1e-15);
    EXPECT_NEAR(r.tMin, 0.75, 1e-15);
    // Over [0, 0.1] s the sine only rises: endpoints.
    r = f.range(0, 0.1);
    EXPECT_NEAR(r.min, 1.0, 1e-15);
    EXPECT_NEAR(r.max, 1.0 + 0.5 * std::sin(2 * kPi * 0.1), 1e-15);
    // Over [0.1, 0.4] s the maximum at t = 0.25 is inside.
    r = f.range(0.1, 0.4);
    EXPECT_NEAR(r.max, 1.5, 1e-15);
    // A negative amplitude swaps where the extremes are: the maximum is at t = 0.75 s.
    r = TimeFunction::sinusoid(1.0, -0.5, 1.0, 0.0).range(0.5, 1.0);
    EXPECT_DOUBLE_EQ(r.max, 1.5);
    EXPECT_NEAR(r.tMax, 0.75, 1e-15);
}

TEST(TimeFunction, SplineThroughLineIsTheLine) {
    const TimeFunction f = TimeFunction::spline({0, 1, 3, 4}, {2, 4, 8, 10});
    for (double t : {-1.0, 0.0, 0.5, 2.0, 3.9, 6.0}) {
        EXPECT_NEAR(f.evaluate(t), 2 + 2 * t, 1e-12) << t;
        EXPECT_NEAR(f.evaluate(t, 1), 2.0, 1e-12) << t;
        EXPECT_NEAR(f.evaluate(t, 2), 0.0, 1e-12) << t;
    }
}

// Three knots (0, 0), (1, 1), (2, 0): the system of TimeFunction.h is 2 (1 + 1) M_1 =
// 6 (-1 - 1), so M_1 = -3, and f(0.5) = 0.5 + (1/8 - 1/2)(-3)/6 = 0.6875.
TEST(TimeFunction, SplineMatchesItsClosedForm) {
    const TimeFunction f = TimeFunction::spline({0, 1, 2}, {0, 1, 0});
    ASSERT_EQ(f.getSecondDerivatives().size(), 3u);
    EXPECT_NEAR(f.getSecondDerivatives()[0], 0.0, 1e-15);
    EXPECT_NEAR(f.getSecondDerivatives()[1], -3.0, 1e-15);
    EXPECT_NEAR(f.getSecondDerivatives()[2], 0.0, 1e-15);
    EXPECT_NEAR(f.evaluate(0.5), 0.6875, 1e-15);
    EXPECT_NEAR(f.evaluate(1.5), 0.6875, 1e-15);
    EXPECT_NEAR(f.evaluate(1.0, 2), -3.0, 1e-15);
}

TEST(TimeFunction, SplineInterpolatesIsC2AndNatural) {
    const std::vector<double> ts{0, 0.5, 1.5, 2.0, 3.0}, ys{0, 1, -1, 0.5, 2};
    const TimeFunction f = TimeFunction::spline(ts, ys);
    for (std::size_t i = 0; i < ts.size(); ++i) EXPECT_NEAR(f.evaluate(ts[i]), ys[i], 1e-12);
    // Natural ends.
    EXPECT_NEAR(f.evaluate(0.0, 2), 0.0, 1e-12);
    EXPECT_NEAR(f.evaluate(3.0, 2), 0.0, 1e-12);
    // Continuity of f, f' and f'' across interior knots and at the ends (where the tangent lines
    // take over).
    for (double knot : ts) {
        const double e = 1e-9;
        EXPECT_NEAR(f.evaluate(knot - e), f.evaluate(knot + e), 1e-8) << knot;
        EXPECT_NEAR(f.evaluate(knot - e, 1), f.evaluate(knot + e, 1), 1e-6) << knot;
        EXPECT_NEAR(f.evaluate(knot - e, 2), f.evaluate(knot + e, 2), 1e-6) << knot;
    }
    // Derivatives agree with finite differences inside the intervals and beyond the ends.
    for (double t : {0.2, 0.9, 1.7, 2.6, -0.5, 3.5}) {
        EXPECT_NEAR(f.evaluate(t, 1), finiteDifference(f, t, 1), 1e-6) << t;
        EXPECT_NEAR(f.evaluate(t, 2), finiteDifference(f, t, 2), 1e-5) << t;
    }
    // Range covers the knots and overshoot between them.
    const TimeFunction::Range r = f.range(0, 3);
    EXPECT_LE(r.min, -1.0);
    EXPECT_GE(r.max, 2.0);
}

// value/derivative/secondDerivative and the three-at-once evaluate agree with evaluate(t, order),
// and with central differences (tolerance 1e-7 / 1e-6: see finiteDifference).
TEST(TimeFunction, DerivativesMatchCentralDifferences) {
    const std::vector<TimeFunction> fs{TimeFunction::constant(-0.7), TimeFunction::sinusoid(0.5, 0.3, 2.0, 0.25),
                                       TimeFunction::sinusoid(-1.0, -0.4, 0.3, -1.0),
                                       TimeFunction::spline({0, 0.5, 1.2, 2.0, 3.0}, {0, 1.0, 0.4, -0.3, 0.2}),
                                       wavySpline()};
    for (const TimeFunction& f : fs)
        for (double t : {-0.4, 0.05, 0.7, 1.3, 2.5, 3.5}) {
            double v, vd, vdd;
            f.evaluate(t, v, vd, vdd);
            EXPECT_EQ(v, f.value(t));
            EXPECT_EQ(vd, f.derivative(t));
            EXPECT_EQ(vdd, f.secondDerivative(t));
            EXPECT_EQ(v, f.evaluate(t, 0));
            EXPECT_NEAR(vd, finiteDifference(f, t, 1), 1e-7) << t;
            EXPECT_NEAR(vdd, finiteDifference(f, t, 2), 1e-6) << t;
        }
    EXPECT_THROW(fs[1].evaluate(0.0, 3), std::invalid_argument);
    EXPECT_THROW(fs[1].evaluate(0.0, -1), std::invalid_argument);
}

// The exact range contains every one of 200001 samples and is attained: f(tMin) = min and
// f(tMax) = max to 1e-12, tMin and tMax inside the interval. Containment is allowed 1e-14 of
// round-off: a stationary point is found to ~1e-16 s, where f is flat, but evaluating f near it
// rounds differently from evaluating at it by a few ulps of O(1) values. The samples also come
// within 1e-6 of the extremes (spacing <= 3e-5 s, |f''| < 100: the gap is <= |f''| dt^2 / 8), so
// the range is not wider than f.
TEST(TimeFunction, RangeIsExactAgainstDenseSampling) {
    struct Case {
        TimeFunction f;
        double t0, t1;
    };
    const std::vector<Case> cases{{wavySpline(), 0, 3},
                                  {wavySpline(), 0.7, 1.2},
                                  {wavySpline(), -1.0, 4.0},
                                  {wavySpline(), 1.6, 1.9},
                                  {wavySpline(), 3.5, 4.0},
                                  {wavySpline(), 2.9, 0.3},
                                  {TimeFunction::spline({0, 1, 2.7, 3}, {0, 2.6, 2.6, 0}), 0, 3},
                                  {TimeFunction::spline({0, 1}, {1, -1}), -0.5, 0.5},
                                  {TimeFunction::sinusoid(0.2, 0.7, 0.4, 1.1), 0.3, 0.9},
                                  {TimeFunction::sinusoid(0.2, -0.7, 0.4, 1.1), 0.0, 6.0},
                                  {TimeFunction::sinusoid(-0.1, 0.3, 3.0, -2.0), 1.0, 1.05},
                                  {TimeFunction::sinusoid(1.0, 0.5, 1.0, 0.0), 0.25, 0.25},
                                  {TimeFunction::constant(4.0), -1, 1}};
    for (std::size_t c = 0; c < cases.size(); ++c) {
        const TimeFunction& f = cases[c].f;
        const double a = std::min(cases[c].t0, cases[c].t1), b = std::max(cases[c].t0, cases[c].t1);
        const TimeFunction::Range r = f.range(cases[c].t0, cases[c].t1);
        const std::string what = "case " + std::to_string(c);
        EXPECT_NEAR(f.evaluate(r.tMin), r.min, 1e-12) << what;
        EXPECT_NEAR(f.evaluate(r.tMax), r.max, 1e-12) << what;
        EXPECT_GE(r.tMin, a) << what;
        EXPECT_LE(r.tMin, b) << what;
        EXPECT_GE(r.tMax, a) << what;
        EXPECT_LE(r.tMax, b) << what;
        constexpr int kSamples = 200000;
        double lo = f.evaluate(a), hi = lo;
        for (int k = 0; k <= kSamples; ++k) {
            const double v = f.evaluate(a + (b - a) * k / kSamples);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        EXPECT_GE(lo, r.min - 1e-14) << what;
        EXPECT_LE(hi, r.max + 1e-14) << what;
        EXPECT_LE(lo, r.min + 1e-6) << what;
        EXPECT_GE(hi, r.max - 1e-6) << what;
    }
}

// The overshoot of a spline is found between knots: knots 0, 150, 150, 0 at t = 0, 1, 2, 3 s
// (h = 1) give 4 M_1 + M_2 = -900 and M_1 + 4 M_2 = -900, so M_1 = M_2 = -180, and the middle
// piece peaks at t = 1.5 s with 150 + 2 (1/8 - 1/2)(-180)/6 = 172.5.
TEST(TimeFunction, SplineRangeFindsThePeakBetweenKnots) {
    const TimeFunction f = TimeFunction::spline({0, 1, 2, 3}, {0, 150, 150, 0});
    EXPECT_NEAR(f.getSecondDerivatives()[1], -180.0, 1e-12);
    const TimeFunction::Range r = f.range(0, 3);
    EXPECT_NEAR(r.max, 172.5, 1e-12);
    EXPECT_NEAR(r.tMax, 1.5, 1e-12);
    EXPECT_EQ(r.min, 0.0);
}

TEST(TimeFunction, ScaledMultipliesEveryValue) {
    for (const TimeFunction& f :
         {TimeFunction::constant(2.0), TimeFunction::sinusoid(0.5, 0.3, 2.0, 0.25), wavySpline()}) {
        const TimeFunction g = f.scaled(-2.5);
        EXPECT_EQ(g.getType(), f.getType());
        for (double t : {-0.3, 0.4, 1.1, 2.9, 3.3})
            for (int order = 0; order <= 2; ++order)
                EXPECT_NEAR(g.evaluate(t, order), -2.5 * f.evaluate(t, order), 1e-12) << t;
    }
}

TEST(TimeFunction, SplineRejectsBadTables) {
    EXPECT_THROW(TimeFunction::spline({0}, {1}), std::invalid_argument);
    EXPECT_THROW(TimeFunction::spline({0, 1}, {1}), std::invalid_argument);
    EXPECT_THROW(TimeFunction::spline({0, 1, 1}, {1, 2, 3}), std::invalid_argument);
    EXPECT_THROW(TimeFunction::spline({0, 0}, {1, 2}), std::invalid_argument);
    try {
        TimeFunction::spline({0, 1, 1}, {1, 2, 3});
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "spline times must be strictly increasing (times[2] <= times[1])");
    }
}

// Two pieces of p(t) = t^4 - 2 t^2 (breaks -2, 0.5, 2), each written about its own break: the
// function is p itself, its range on [-2, 2] is [-1, 8] (at t = -1 or 1, and at the ends), and
// beyond the breaks it continues as the Taylor parabola of p at the end break.
TEST(TimeFunction, PiecewisePolynomialIsThePolynomialItHolds) {
    auto p = [](double t, int order) {
        if (order == 0) return t * t * t * t - 2 * t * t;
        if (order == 1) return 4 * t * t * t - 4 * t;
        return 12 * t * t - 4;
    };
    // Coefficients of p about a: p(a + x) = sum_k p^(k)(a)/k! x^k.
    auto about = [&](double a) { return std::vector<double>{p(a, 0), p(a, 1), p(a, 2) / 2, 4 * a, 1.0}; };
    std::vector<double> c = about(-2.0), c2 = about(0.5);
    c.insert(c.end(), c2.begin(), c2.end());
    const TimeFunction f = TimeFunction::piecewise({-2.0, 0.5, 2.0}, 4, c);
    EXPECT_EQ(f.getType(), TimeFunction::Type::Piecewise);
    for (double t : {-2.0, -1.3, -0.2, 0.5, 0.9, 1.7, 2.0})
        for (int order = 0; order <= 2; ++order) EXPECT_NEAR(f.evaluate(t, order), p(t, order), 1e-12) << t;
    const TimeFunction::Range r = f.range(-2.0, 2.0);
    EXPECT_NEAR(r.min, -1.0, 1e-14);
    EXPECT_NEAR(std::fabs(r.tMin), 1.0, 1e-7);  // a minimum is flat: its time is known to sqrt(eps)
    EXPECT_NEAR(r.max, 8.0, 1e-14);
    const TimeFunction::Range inner = f.range(0.1, 0.8);  // p falls on [0.1, 0.8]: the ends
    EXPECT_NEAR(inner.max, p(0.1, 0), 1e-14);
    EXPECT_NEAR(inner.min, p(0.8, 0), 1e-14);
    for (double b : {-2.0, 2.0})
        for (double dt : {0.1, 0.7}) {
            const double t = b + (b < 0 ? -dt : dt), x = t - b;
            EXPECT_NEAR(f.value(t), p(b, 0) + p(b, 1) * x + 0.5 * p(b, 2) * x * x, 1e-12);
            EXPECT_NEAR(f.secondDerivative(t), p(b, 2), 1e-12);
        }
    // Beyond the left break the parabola 8 - 24 x + 22 x^2 (x = t + 2 < 0) only rises.
    EXPECT_NEAR(f.range(-3.0, -2.0).max, f.value(-3.0), 1e-12);
    const TimeFunction g = f.scaled(-0.5);
    EXPECT_NEAR(g.value(1.2), -0.5 * p(1.2, 0), 1e-12);
    EXPECT_THROW(TimeFunction::piecewise({0.0, 1.0}, 4, {1, 2, 3}), std::invalid_argument);
    EXPECT_THROW(TimeFunction::piecewise({0.0, 0.0}, 0, {1}), std::invalid_argument);
}
