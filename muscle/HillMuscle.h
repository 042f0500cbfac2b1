#pragma once
/// @file HillMuscle.h
/// A rigid-tendon Hill-type muscle without activation dynamics (paper Sec. 2.2):
///
///   F = F_PE(l~) + a * RC * F^_CE,   F^_CE = F0 * fL(l~) * fV(v~)        (Eq. 7, Eq. 22)
///
/// with l~ = l / l_opt and v~ = l' / (v_max l_opt). Stress for the static-optimization cost
/// (Eq. 20) is sigma = F_CE / PCSA with PCSA = F0 / specific tension.
///
/// Pennation (fixed width, as OpenSim's Thelen2003Muscle), with alpha0 the pennation angle at the
/// optimal fibre length and a rigid tendon:
///
///   h = l_opt sin alpha0                     (the muscle's width, constant)
///   x = L - l_s                              (the fibre's projection on the tendon, must be > 0)
///   l = sqrt(x^2 + h^2),  cos alpha = x / l  (fibre length and pennation angle)
///   l' = L' cos alpha                        (fibre velocity)
///   F_along_tendon = F_fibre cos alpha
///
/// so that at x = l_opt cos alpha0 the fibre is at l_opt. alpha0 = 0 gives l = x, cos alpha = 1:
/// the unpennated muscle, bit for bit.
///
/// Which direction each MuscleForceState field is in: fiberLength, fiberVelocity and the
/// normalised values are the fibre's own; passiveForce and maxContractileForce are ALONG THE
/// TENDON (the fibre's force times cos alpha), because every consumer (path forces, the
/// generalized forces, inverse dynamics, the static optimizer, reports) applies them along the
/// path: F = F_PE + a RC F^_CE is the tension the path carries. The stress is that tendon-direction
/// contractile force over the PCSA. The passive energy is F0 l_opt times the integral of fPE dl~
/// from the passive curve's zero to the fibre's l~ (dl = cos alpha dL, so its L-derivative is the tendon-direction F_PE).
///
/// Units: SI throughout (N, m, m/s, Pa, J). No Simbody, no Eigen.

#include "muscle/HillCurves.h"

#include <string>

namespace fsim {

/// The parameters of one muscle. Validated when a HillMuscle is constructed.
struct MuscleParameters {
    std::string name = "muscle";
    double maxIsometricForce = 0.0;        ///< F0 [N], > 0.
    double optimalFiberLength = 0.0;       ///< l_opt [m], > 0.
    double tendonSlackLength = 0.0;        ///< l_s [m], >= 0 (0: the path is all fiber).
    double maxContractionVelocity = 10.0;  ///< v_max [optimal fiber lengths per second], > 0.
    double specificTension = 0.6e6;        ///< [Pa], > 0. 0.6 MPa is a common upper-limb value.
    double pennationAngleAtOptimal = 0.0;  ///< alpha0 [rad], in [0, pi/2): 0 is an unpennated muscle.
    HillCurveConstants curves = HillCurveConstants::openSimThelen2003();
};

/// Everything about a muscle's force that depends on its path length and speed alone.
struct MuscleForceState {
    double fiberLength = 0;          ///< l [m], along the fibre
    double fiberVelocity = 0;        ///< l' = L' cos alpha [m/s], lengthening positive
    double cosPennation = 1;         ///< cos alpha = (L - l_s) / l (1 without pennation)
    double normFiberLength = 0;      ///< l~
    double normFiberVelocity = 0;    ///< v~
    double activeForceLength = 0;    ///< fL(l~)
    double forceVelocity = 0;        ///< fV(v~)
    double passiveForce = 0;         ///< F_PE = F0 fPE cos alpha [N], along the tendon
    double maxContractileForce = 0;  ///< F^_CE = F0 fL fV cos alpha [N], along the tendon (unfatigued, a = 1)
};

/// Derivatives of the tendon-direction tension F = F_PE + a RC F^_CE (for implicit integrators).
struct MuscleTensionDerivatives {
    double dLength = 0;  ///< dF/dL [N/m] at fixed L'
    double dSpeed = 0;   ///< dF/dL' [N s/m] at fixed L
};

/// One muscle's physics. Immutable after construction; cheap to copy.
class HillMuscle {
public:
    /// Throws std::invalid_argument naming the muscle, the parameter and the value when F0,
    /// l_opt, v_max or the specific tension is not positive, l_s is negative, or alpha0 is outside
    /// [0, pi/2).
    explicit HillMuscle(const MuscleParameters& p);

    const MuscleParameters& getParameters() const { return p_; }
    const HillCurves& getCurves() const { return curves_; }
    const std::string& getName() const { return p_.name; }

    /// x = L - l_s [m]: the fibre's projection on the tendon (the fibre length without pennation).
    /// A rigid-tendon muscle needs x > 0.
    double calcFiberLengthAlongTendon(double pathLength) const { return pathLength - p_.tendonSlackLength; }
    /// l = sqrt(x^2 + h^2) [m] (x without pennation).
    double calcFiberLength(double pathLength) const;
    /// h = l_opt sin alpha0 [m], the fixed width of a pennated muscle.
    double getWidth() const { return width_; }

    /// Length- and speed-dependent quantities for path length L [m] and lengthening speed L' [m/s].
    MuscleForceState calcForceState(double pathLength, double pathSpeed) const;

    /// dF/dL and dF/dL' of F = F_PE + aRC F^_CE at the state s of (L, L'), aRC = a RC:
    ///   g = fPE + aRC fL fV,  F = F0 g cos alpha,  dl/dL = cos alpha,  d(cos alpha)/dL = sin^2 alpha / l,
    ///   dF/dL  = F0 [cos^2 alpha (fPE' + aRC fL' fV) / l_opt
    ///                + aRC fL fV' cos alpha L' sin^2 alpha / (l v_max l_opt) + g sin^2 alpha / l],
    ///   dF/dL' = aRC F0 fL fV' cos^2 alpha / (v_max l_opt).
    MuscleTensionDerivatives calcTensionDerivatives(const MuscleForceState& s, double pathSpeed, double aRC) const;

    /// Contractile force F_CE = a RC F^_CE [N] (Eq. 7 with Eq. 22).
    static double calcContractileForce(const MuscleForceState& s, double activation, double residualCapacity) {
        return activation * residualCapacity * s.maxContractileForce;
    }
    /// Tension F = F_PE + F_CE [N].
    static double calcTension(const MuscleForceState& s, double activation, double residualCapacity) {
        return s.passiveForce + calcContractileForce(s, activation, residualCapacity);
    }

    /// Physiological cross-sectional area PCSA = F0 / specific tension [m^2].
    double getPCSA() const { return p_.maxIsometricForce / p_.specificTension; }
    /// Stress sigma = F_CE / PCSA [Pa] (the quantity of the cost Eq. 20).
    double calcStress(double contractileForce) const { return contractileForce / getPCSA(); }

    /// Energy stored in the passive element at path length L [J]:
    /// integral of F_PE dl from the passive curve's zero to l = F0 l_opt * integral of fPE dl~.
    double calcPassiveEnergy(double pathLength) const;

private:
    MuscleParameters p_;
    HillCurves curves_;
    double width_ = 0;  // h = l_opt sin alpha0
};

}  // namespace fsim
