#include "muscle/HillMuscle.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsim {

namespace {
[[noreturn]] void badParameter(const std::string& muscle, const char* field, double v, const char* rule) {
    std::ostringstream os;
    os << "muscle '" << muscle << "': " << field << " must be " << rule << ", got " << v;
    throw std::invalid_argument(os.str());
}
void requirePositive(const std::string& muscle, const char* field, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) badParameter(muscle, field, v, "positive");
}
}  // namespace

HillMuscle::HillMuscle(const MuscleParameters& p) : p_(p), curves_(p.curves) {
    requirePositive(p.name, "maxIsometricForce (F0)", p.maxIsometricForce);
    requirePositive(p.name, "optimalFiberLength", p.optimalFiberLength);
    requirePositive(p.name, "maxContractionVelocity", p.maxContractionVelocity);
    requirePositive(p.name, "specificTension", p.specificTension);
    if (!(p.tendonSlackLength >= 0.0) || !std::isfinite(p.tendonSlackLength))
        badParameter(p.name, "tendonSlackLength", p.tendonSlackLength, "zero or positive");
    const double a0 = p.pennationAngleAtOptimal;
    if (!(a0 >= 0.0 && a0 < 2.0 * std::atan(1.0)))
        badParameter(p.name, "pennationAngleAtOptimal (alpha0, rad)", a0, "in [0, pi/2) (0 to below 90 deg)");
    width_ = a0 == 0.0 ? 0.0 : p.optimalFiberLength * std::sin(a0);
}

double HillMuscle::calcFiberLength(double pathLength) const {
    const double x = calcFiberLengthAlongTendon(pathLength);
    return width_ == 0.0 ? x : std::sqrt(x * x + width_ * width_);
}

MuscleForceState HillMuscle::calcForceState(double pathLength, double pathSpeed) const {
    MuscleForceState s;
    s.fiberLength = calcFiberLength(pathLength);
    // Rigid tendon: the fibre takes the path's speed projected on the fibre.
    if (width_ == 0.0) {
        s.fiberVelocity = pathSpeed;
    } else {
        s.cosPennation = calcFiberLengthAlongTendon(pathLength) / s.fiberLength;
        s.fiberVelocity = pathSpeed * s.cosPennation;
    }
    s.normFiberLength = s.fiberLength / p_.optimalFiberLength;
    s.normFiberVelocity = s.fiberVelocity / (p_.maxContractionVelocity * p_.optimalFiberLength);
    s.activeForceLength = curves_.activeForceLength(s.normFiberLength);
    s.forceVelocity = curves_.forceVelocity(s.normFiberVelocity);
    s.passiveForce = p_.maxIsometricForce * curves_.passiveForceLength(s.normFiberLength);
    s.maxContractileForce = p_.maxIsometricForce * s.activeForceLength * s.forceVelocity;
    if (width_ != 0.0) {
        s.passiveForce *= s.cosPennation;
        s.maxContractileForce *= s.cosPennation;
    }
    return s;
}

MuscleTensionDerivatives HillMuscle::calcTensionDerivatives(const MuscleForceState& s, double pathSpeed,
                                                            double aRC) const {
    const double F0 = p_.maxIsometricForce, lopt = p_.optimalFiberLength, vmax = p_.maxContractionVelocity;
    const double dfPE = curves_.passiveForceLengthDerivative(s.normFiberLength);
    const double dfL = curves_.activeForceLengthDerivative(s.normFiberLength);
    const double dfV = curves_.forceVelocityDerivative(s.normFiberVelocity);
    MuscleTensionDerivatives d;
    if (width_ == 0.0) {
        d.dSpeed = aRC * F0 * s.activeForceLength * dfV / (vmax * lopt);
        d.dLength = F0 * (dfPE + aRC * dfL * s.forceVelocity) / lopt;
        return d;
    }
    const double c = s.cosPennation, l = s.fiberLength;
    const double sin2 = (width_ / l) * (width_ / l);
    const double g = curves_.passiveForceLength(s.normFiberLength) + aRC * s.activeForceLength * s.forceVelocity;
    d.dSpeed = aRC * F0 * s.activeForceLength * dfV * c * c / (vmax * lopt);
    d.dLength = F0 * (c * c * (dfPE + aRC * dfL * s.forceVelocity) / lopt +
                      aRC * s.activeForceLength * dfV * c * pathSpeed * sin2 / (l * vmax * lopt) + g * sin2 / l);
    return d;
}

double HillMuscle::calcPassiveEnergy(double pathLength) const {
    const double lNorm = calcFiberLength(pathLength) / p_.optimalFiberLength;
    return p_.maxIsometricForce * p_.optimalFiberLength * curves_.passiveEnergy(lNorm);
}

}  // namespace fsim
