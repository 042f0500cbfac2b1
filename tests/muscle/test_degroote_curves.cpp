// De Groote et al. (2016) curves against the published constants that define them, their key
// points and finite differences.
#include "muscle/HillCurves.h"
#include "muscle/HillMuscle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using fsim::DeGroote2016Coefficients;
using fsim::HillCurveConstants;
using fsim::HillCurveFamily;
using fsim::HillCurves;

namespace {

// Central differences as in test_hill_curves.cpp: h = 1e-6 on order-1 curves whose third
// derivatives stay below ~1e3 on the ranges sampled; truncation ~1e-10, round-off ~1e-10.
constexpr double kH = 1e-6;
constexpr double kFdTol = 1e-6;

template <class F>
double centralDiff(F f, double x) {
    return (f(x + kH) - f(x - kH)) / (2 * kH);
}

HillCurves deGroote(double e0 = 0.6, double scale = 1.0) {
    HillCurveConstants c = HillCurveConstants::deGroote2016();
    c.passiveStrainAtF0 = e0;
    c.activeWidthScale = scale;
    return HillCurves(c);
}

TEST(DeGroote2016Curves, CoefficientsReproduceThePublishedThreeDecimalValues) {
    // The paper's supplement: b11..b43, d1..d4 rounded to three decimals.
    const DeGroote2016Coefficients& k = DeGroote2016Coefficients::get();
    const double b1[3] = {0.815, 0.433, 0.100}, b2[3] = {1.055, 0.717, 1.000}, b3[3] = {0.162, -0.030, 0.354},
                 b4[3] = {0.063, 0.200, 0.000};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(k.b1[i], b1[i], 5e-4) << "b1" << i + 1;
        EXPECT_NEAR(k.b2[i], b2[i], 5e-4) << "b2" << i + 1;
        EXPECT_NEAR(k.b3[i], b3[i], 5e-4) << "b3" << i + 1;
        EXPECT_NEAR(k.b4[i], b4[i], 5e-4) << "b4" << i + 1;
    }
    EXPECT_EQ(k.d2, -8.149);
    EXPECT_EQ(k.d3, -0.374);
    // d1 and d4 are solved for fV(0) = 1, fV(-1) = 0; the published -0.318 and 0.886 are a fit
    // that misses those points by about 0.01, so they agree to that.
    EXPECT_NEAR(k.d1, -0.318, 5e-3);
    EXPECT_NEAR(k.d4, 0.886, 5e-3);
    // OpenSim's DeGrooteFregly2016Muscle solves the same three conditions; its values.
    EXPECT_NEAR(k.b1[0], 0.8150671134243542, 1e-14);
    EXPECT_NEAR(k.d1, -0.3211346127989808, 1e-14);
    EXPECT_NEAR(k.d4, 0.8825327733249912, 1e-14);
    // The published rounded constants themselves miss fV(-1) = 0 by the fit's error only.
    EXPECT_NEAR(-0.318 * std::asinh(8.149 - 0.374) + 0.886, 0.0, 0.02);
    EXPECT_EQ(HillCurveConstants::deGroote2016().passiveShape, 4.0);
    EXPECT_EQ(HillCurveConstants::deGroote2016().passiveStrainAtF0, 0.6);
    EXPECT_EQ(HillCurveConstants::byName("degroote2016").family, HillCurveFamily::DeGroote2016);
}

TEST(DeGroote2016Curves, ActiveForceLengthPeaksAtOneAndIsTheSumOfThreeGaussians) {
    const HillCurves c = deGroote();
    EXPECT_NEAR(c.activeForceLength(1.0), 1.0, 1e-15);
    // With the published rounded constants fL(1) is 1 within the fit (about 1e-3).
    auto term = [](double x, double b1, double b2, double b3, double b4) {
        return b1 * std::exp(-0.5 * (x - b2) * (x - b2) / ((b3 + b4 * x) * (b3 + b4 * x)));
    };
    const double published = term(1.0, 0.815, 1.055, 0.162, 0.063) + term(1.0, 0.433, 0.717, -0.030, 0.200) +
                             term(1.0, 0.100, 1.000, 0.354, 0.000);
    EXPECT_NEAR(published, 1.0, 2e-3);
    for (double l = 0.4; l <= 1.6; l += 0.05) {
        EXPECT_NEAR(c.activeForceLength(l),
                    term(l, 0.815, 1.055, 0.162, 0.063) + term(l, 0.433, 0.717, -0.030, 0.200) +
                        term(l, 0.100, 1.000, 0.354, 0.000),
                    5e-3)
            << l;
        EXPECT_GT(c.activeForceLength(l), 0.0);
        EXPECT_LT(c.activeForceLength(l), 1.0 + 1e-3) << l;
    }
    // The width scale s stretches the curve about l~ = 1: fL_s(l~) = fL_1((l~ - 1)/s + 1).
    const HillCurves wide = deGroote(0.6, 2.0);
    for (double l = 0.2; l <= 1.8; l += 0.1) EXPECT_EQ(wide.activeForceLength(l), c.activeForceLength((l - 1) / 2 + 1));
}

TEST(DeGroote2016Curves, PassiveForceIsZeroAtMinimumLengthAndOneAtItsStrain) {
    for (double e0 : {0.6, 0.5, 0.8}) {
        const HillCurves c = deGroote(e0);
        EXPECT_EQ(c.passiveForceLength(0.2), 0.0);
        EXPECT_EQ(c.passiveForceLength(0.1), 0.0);
        EXPECT_NEAR(c.passiveForceLength(1.0 + e0), 1.0, 1e-14) << e0;
        // Closed form: (exp(4 (l - 1)/e0) - exp(-3.2/e0)) / (exp(4) - exp(-3.2/e0)).
        const double o = std::exp(-3.2 / e0);
        EXPECT_NEAR(c.passiveForceLength(1.0), (1.0 - o) / (std::exp(4.0) - o), 1e-15);
    }
}

TEST(DeGroote2016Curves, ForceVelocityPassesThroughItsKeyPoints) {
    const HillCurves c = deGroote();
    EXPECT_NEAR(c.forceVelocity(0.0), 1.0, 1e-15);
    EXPECT_NEAR(c.forceVelocity(-1.0), 0.0, 1e-15);
    EXPECT_EQ(c.forceVelocity(-1.5), 0.0);
    // OpenSim's documented range on [-1, 1]: [0, 1.794].
    EXPECT_NEAR(c.forceVelocity(1.0), 1.794, 1e-3);
    // Inverse-sinh form: v~ = (sinh((fV - d4) / d1) - d3) / d2.
    const DeGroote2016Coefficients& k = DeGroote2016Coefficients::get();
    for (double v = -1.0; v <= 1.0; v += 0.05) {
        const double f = c.forceVelocity(v);
        EXPECT_NEAR((std::sinh((f - k.d4) / k.d1) - k.d3) / k.d2, v, 1e-12) << v;
        EXPECT_GT(c.forceVelocityDerivative(v), 0.0) << v;
    }
}

TEST(DeGroote2016Curves, DerivativesMatchFiniteDifferences) {
    for (double scale : {1.0, 1.5}) {
        const HillCurves c = deGroote(0.6, scale);
        for (double l = 0.3; l <= 1.8; l += 0.0137) {
            EXPECT_NEAR(c.activeForceLengthDerivative(l),
                        centralDiff([&](double x) { return c.activeForceLength(x); }, l), kFdTol)
                << l;
            EXPECT_NEAR(c.passiveForceLengthDerivative(l),
                        centralDiff([&](double x) { return c.passiveForceLength(x); }, l), kFdTol * 10)
                << l;
            EXPECT_NEAR(c.passiveForceLength(l), centralDiff([&](double x) { return c.passiveEnergy(x); }, l), kFdTol)
                << l;
        }
    }
    const HillCurves c = deGroote();
    for (double v = -0.99; v <= 1.0; v += 0.0137)
        EXPECT_NEAR(c.forceVelocityDerivative(v), centralDiff([&](double x) { return c.forceVelocity(x); }, v), kFdTol)
            << v;
    EXPECT_EQ(c.passiveEnergy(0.2), 0.0);
}

TEST(DeGroote2016Curves, BadConstantsAreRefusedByName) {
    HillCurveConstants k = HillCurveConstants::deGroote2016();
    k.activeWidthScale = 0.5;
    try {
        HillCurves c(k);
        FAIL() << "accepted active_force_width_scale 0.5";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("active_force_width_scale"), std::string::npos) << e.what();
    }
    k = HillCurveConstants::deGroote2016();
    k.passiveStrainAtF0 = 0.0;
    EXPECT_THROW(HillCurves c(k), std::invalid_argument);
}

TEST(DeGroote2016Curves, AMuscleWithTheSetUsesItsCurves) {
    fsim::MuscleParameters p;
    p.maxIsometricForce = 1000;
    p.optimalFiberLength = 0.1;
    p.tendonSlackLength = 0.2;
    p.curves = HillCurveConstants::deGroote2016();
    const fsim::HillMuscle m(p);
    const HillCurves c = deGroote();
    const fsim::MuscleForceState s = m.calcForceState(0.31, -0.2);
    EXPECT_NEAR(s.activeForceLength, c.activeForceLength(1.1), 1e-14);
    EXPECT_NEAR(s.forceVelocity, c.forceVelocity(-0.2), 1e-14);
    EXPECT_NEAR(s.passiveForce, 1000 * c.passiveForceLength(1.1), 1e-10);
}

}  // namespace
