// The error-controlled Dormand-Prince 5(4) integrator (AdaptiveIntegrator) against closed forms:
// a compound pendulum released at rest from 90 degrees is back at 90 degrees, at rest, after one
// period T = 4 sqrt(I_O / (m g l)) K(sin(theta0 / 2)) (complete elliptic integral), its energy is
// conserved, its constraints held; the error shrinks with the accuracy, and the step count grows
// as a fifth-order method's; extra states follow their own closed form.
#include "TestModels.h"
#include "natural_coords/Constraints.h"
#include "natural_coords/Data.h"
#include "natural_coords/ForwardDynamics.h"
#include "natural_coords/Kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace fsim::nc;

namespace {

const double kG = 9.81, kM = 1.2, kL = 0.8, kTheta0 = M_PI / 2;

double ellipticK(double k) {
    double a = 1.0, b = std::sqrt(1.0 - k * k);
    for (int i = 0; i < 30; ++i) {
        const double an = 0.5 * (a + b);
        b = std::sqrt(a * b);
        a = an;
    }
    return M_PI / (2.0 * a);
}

double period() {
    const double IO = test::boxInertia(kM, 0.06, 0.06, 0.06).zz + kM * kL * kL;
    return 4.0 * std::sqrt(IO / (kM * kG * kL)) * ellipticK(std::sin(kTheta0 / 2));
}

struct Outcome {
    double angleError = 0;   ///< |theta(T) - theta0| [rad]
    double kineticAtT = 0;   ///< [J], 0 exactly
    double energyError = 0;  ///< largest |E - E0| over the accepted steps [J]
    double largestPhi = 0;   ///< largest |Phi|_inf after an accepted step
    double extraError = 0;   ///< |y(T) - e^{-2T}|
    long steps = 0, evaluations = 0;
};

/// One period of the pendulum at the given accuracy, with the extra state y' = -2 y, y(0) = 1.
Outcome onePeriod(double accuracy) {
    Model model = test::pendulum(kM, kL, test::boxInertia(kM, 0.06, 0.06, 0.06), kTheta0);
    Data d(model);
    AdaptiveOptions o;
    o.accuracy = accuracy;
    o.maxStep = 1.0;  // the error control alone sets the step
    AdaptiveIntegrator integ(model, d, o);
    const AdaptiveIntegrator::Prepare prepare = [](Data&, double, const VecX& y, VecX& ydot) { ydot = -2.0 * y; };
    integ.initialize(VecX::Ones(1), prepare);
    const double e0 = report(model, d).energy;
    Outcome r;
    integ.advanceTo(period(), prepare, [&](Data& dd, double, double, const VecX&) {
        const DynamicsReport rep = report(model, dd);
        r.energyError = std::max(r.energyError, std::fabs(rep.energy - e0));
        r.largestPhi = std::max(r.largestPhi, rep.positionViolation);
    });
    EXPECT_NEAR(d.t, period(), 1e-15);
    r.angleError = std::fabs(jointAngle(model, d, 0) - kTheta0);
    r.kineticAtT = report(model, d).kinetic;
    r.extraError = std::fabs(integ.extra()[0] - std::exp(-2.0 * period()));
    r.steps = integ.steps();
    r.evaluations = integ.evaluations();
    std::printf(
        "[ measured ] accuracy %.0e: |theta(T) - theta0| %.2e rad, KE(T) %.2e J, |dE| %.2e J, |Phi| %.2e, "
        "|y - e^-2T| %.2e, %ld steps, %ld evaluations\n",
        accuracy, r.angleError, r.kineticAtT, r.energyError, r.largestPhi, r.extraError, r.steps, r.evaluations);
    return r;
}

}  // namespace

// At accuracy 1e-10 one period (2.2 s, swing energy m g l = 9.4 J) ends within 1e-8 rad of the
// start angle and 1e-8 J of rest, the energy stays within 100 x accuracy x m g l = 9.4e-8 J, the
// constraints within the projection tolerance 1e-12 (0.01 accuracy), and the extra state within
// 1e-9 of e^{-2T}.
TEST(NcAdaptiveIntegrator, PendulumReturnsAfterTheEllipticPeriod) {
    const Outcome r = onePeriod(1e-10);
    EXPECT_LT(r.angleError, 1e-8);
    EXPECT_LT(r.kineticAtT, 1e-8);
    EXPECT_LT(r.energyError, 100 * 1e-10 * kM * kG * kL);
    EXPECT_LT(r.largestPhi, 1e-12);
    EXPECT_LT(r.extraError, 1e-9);
}

// The error follows the accuracy: each 100x tighter accuracy cuts the angle error after one
// period by more than 50 (100 expected for a local error proportional to the accuracy; measured
// 96-104), and the angle error stays below 20 x accuracy (measured 7.8-8.3 x), the extra state's
// below 100 x. The step count grows as accuracy^(-1/5) for a fifth-order pair: between 1e-5 and
// 1e-11 (10^6) by 15.8 (a fourth-order pair: 31.6, third-order: 100); measured 13.9, required
// within [10, 25].
TEST(NcAdaptiveIntegrator, ErrorShrinksWithTheAccuracyAsAFifthOrderMethod) {
    const double acc[4] = {1e-5, 1e-7, 1e-9, 1e-11};
    Outcome r[4];
    for (int i = 0; i < 4; ++i) r[i] = onePeriod(acc[i]);
    for (int i = 0; i < 4; ++i) {
        EXPECT_LT(r[i].angleError, 20 * acc[i]) << acc[i];
        EXPECT_LT(r[i].extraError, 100 * acc[i]) << acc[i];
    }
    for (int i = 0; i + 1 < 4; ++i) EXPECT_GT(r[i].angleError / r[i + 1].angleError, 50.0) << acc[i];
    const double ratio = static_cast<double>(r[3].steps) / static_cast<double>(r[0].steps);
    std::printf("[ measured ] steps at 1e-11 / at 1e-5: %.2f\n", ratio);
    EXPECT_GT(ratio, 10.0);
    EXPECT_LT(ratio, 25.0);
}

// Input errors are named.
TEST(NcAdaptiveIntegrator, BadOptionsAndUseBeforeInitializeAreErrors) {
    Model model = test::pendulum(kM, kL, test::boxInertia(kM, 0.06, 0.06, 0.06), kTheta0);
    Data d(model);
    AdaptiveOptions o;
    o.accuracy = 0;
    EXPECT_THROW(AdaptiveIntegrator(model, d, o), std::invalid_argument);
    AdaptiveIntegrator integ(model, d);
    EXPECT_THROW(integ.advanceTo(1.0, {}, {}), std::logic_error);
}
