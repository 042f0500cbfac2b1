// Fixed-width pennation (HillMuscle.h): closed forms at the optimal length, the unpennated limit
// bit for bit, the tension's derivatives and the passive energy against finite differences.
#include "muscle/HillMuscle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

const double kDeg = std::acos(-1.0) / 180.0;

fsim::MuscleParameters pennated(double alpha0Deg) {
    fsim::MuscleParameters p;
    p.name = "TRIlat";
    p.maxIsometricForce = 624.3;  // N, OpenSim arm26 TRIlat
    p.optimalFiberLength = 0.1138;
    p.tendonSlackLength = 0.098;
    p.maxContractionVelocity = 10.0;
    p.pennationAngleAtOptimal = alpha0Deg * kDeg;
    return p;
}

TEST(Pennation, AtOptimalLengthTheTendonCarriesF0CosAlpha0) {
    for (double deg : {5.0, 9.0, 30.0, 60.0}) {
        const fsim::MuscleParameters p = pennated(deg);
        const fsim::HillMuscle m(p);
        const double a0 = p.pennationAngleAtOptimal;
        const double L = p.tendonSlackLength + p.optimalFiberLength * std::cos(a0);
        EXPECT_NEAR(m.getWidth(), p.optimalFiberLength * std::sin(a0), 1e-17);
        const fsim::MuscleForceState s = m.calcForceState(L, 0.0);
        EXPECT_NEAR(s.fiberLength, p.optimalFiberLength, 1e-15) << deg;
        EXPECT_NEAR(s.cosPennation, std::cos(a0), 1e-14) << deg;
        EXPECT_NEAR(s.passiveForce, 0.0, 1e-9) << deg;
        // Full activation, no fatigue, zero speed: F = F0 cos alpha0 + passive (0 at l_opt).
        EXPECT_NEAR(fsim::HillMuscle::calcTension(s, 1.0, 1.0), p.maxIsometricForce * std::cos(a0), 1e-9) << deg;
    }
}

TEST(Pennation, StretchedFibreClosedForm) {
    const fsim::MuscleParameters p = pennated(30.0);
    const fsim::HillMuscle m(p);
    const fsim::HillCurves c;
    const double x = 0.13, Ld = -0.4;  // fibre projection on the tendon, path speed
    const double h = p.optimalFiberLength * 0.5;
    const double l = std::sqrt(x * x + h * h), cosA = x / l;
    const auto s = m.calcForceState(p.tendonSlackLength + x, Ld);
    EXPECT_NEAR(s.fiberLength, l, 1e-15);
    EXPECT_NEAR(s.fiberVelocity, Ld * cosA, 1e-15);
    const double ln = l / p.optimalFiberLength, vn = Ld * cosA / (10.0 * p.optimalFiberLength);
    ASSERT_GT(c.passiveForceLength(ln), 0.01);  // the passive term must matter here
    EXPECT_NEAR(s.passiveForce, p.maxIsometricForce * c.passiveForceLength(ln) * cosA, 1e-9);
    EXPECT_NEAR(s.maxContractileForce, p.maxIsometricForce * c.activeForceLength(ln) * c.forceVelocity(vn) * cosA,
                1e-9);
}

TEST(Pennation, ZeroAngleIsTheUnpennatedMuscleBitForBit) {
    const fsim::HillMuscle m(pennated(0.0));
    const fsim::HillCurves c;
    const double F0 = 624.3, lopt = 0.1138;
    for (double L : {0.15, 0.2, 0.25, 0.31}) {
        for (double Ld : {-0.9, -0.1, 0.0, 0.3}) {
            const auto s = m.calcForceState(L, Ld);
            const double l = L - 0.098;
            EXPECT_EQ(s.fiberLength, l);
            EXPECT_EQ(s.fiberVelocity, Ld);
            EXPECT_EQ(s.cosPennation, 1.0);
            EXPECT_EQ(s.passiveForce, F0 * c.passiveForceLength(l / lopt));
            EXPECT_EQ(s.maxContractileForce, F0 * c.activeForceLength(l / lopt) * c.forceVelocity(Ld / (10.0 * lopt)));
            const auto d = m.calcTensionDerivatives(s, Ld, 0.7);
            EXPECT_EQ(d.dLength, F0 *
                                     (c.passiveForceLengthDerivative(l / lopt) +
                                      0.7 * c.activeForceLengthDerivative(l / lopt) * s.forceVelocity) /
                                     lopt);
        }
    }
}

TEST(Pennation, TensionDerivativesMatchFiniteDifferences) {
    for (double deg : {0.0, 12.0, 45.0}) {
        const fsim::HillMuscle m(pennated(deg));
        const double aRC = 0.63;
        auto F = [&](double L, double Ld) { return fsim::HillMuscle::calcTension(m.calcForceState(L, Ld), aRC, 1.0); };
        for (double L : {0.19, 0.22, 0.26}) {        // l~ from below 1 to well stretched
            for (double Ld : {-0.35, -0.05, 0.2}) {  // away from the fV kink at 0
                const auto d = m.calcTensionDerivatives(m.calcForceState(L, Ld), Ld, aRC);
                const double hL = 1e-6, hV = 1e-6;
                const double fdL = (F(L + hL, Ld) - F(L - hL, Ld)) / (2 * hL);
                const double fdV = (F(L, Ld + hV) - F(L, Ld - hV)) / (2 * hV);
                EXPECT_NEAR(d.dLength, fdL, 1e-5 * (1 + std::abs(fdL))) << deg << " " << L << " " << Ld;
                EXPECT_NEAR(d.dSpeed, fdV, 1e-5 * (1 + std::abs(fdV))) << deg << " " << L << " " << Ld;
            }
        }
    }
}

TEST(Pennation, PassiveEnergyDerivativeIsTheTendonDirectionPassiveForce) {
    const fsim::HillMuscle m(pennated(30.0));
    for (double L : {0.21, 0.24, 0.27}) {
        const double h = 1e-6;
        const double dE = (m.calcPassiveEnergy(L + h) - m.calcPassiveEnergy(L - h)) / (2 * h);
        const double Fpe = m.calcForceState(L, 0.0).passiveForce;
        ASSERT_GT(Fpe, 1.0);
        EXPECT_NEAR(dE, Fpe, 1e-6 * Fpe) << L;
    }
}

TEST(Pennation, AngleOutsideZeroToNinetyDegreesIsRefusedNamingTheMuscle) {
    for (double deg : {-1.0, 90.0, 120.0, std::nan("")}) {
        try {
            fsim::HillMuscle m(pennated(deg));
            ADD_FAILURE() << deg << ": no error";
        } catch (const std::invalid_argument& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find("TRIlat"), std::string::npos) << msg;
            EXPECT_NE(msg.find("pennationAngleAtOptimal"), std::string::npos) << msg;
        }
    }
}

}  // namespace
