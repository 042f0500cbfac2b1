#pragma once
/// @file HillCurves.h
/// Dimensionless Hill-type muscle curves (paper Sec. 2.2, Eq. 7): two families, the Thelen (2003)
/// shapes (below) and De Groote et al. (2016) (further below), chosen by HillCurveConstants::family.
///
/// Normalised quantities: fiber length l~ = l / l_opt, fiber velocity v~ = l' / (v_max l_opt)
/// (positive when lengthening, so shortening at maximum speed is v~ = -1).
///
///   active force-length   fL(l~)  = exp(-(l~ - 1)^2 / gamma)                       (Thelen Eq. 3)
///   passive force-length  fPE(l~) = (exp(kPE (l~ - 1) / e0) - 1) / (exp(kPE) - 1)  for l~ > 1,
///                                   0 otherwise (tension only)                      (Thelen Eq. 2)
///   force-velocity        fV(v~)  = (1 + v~) / (1 - v~ / Af)                for -1 <= v~ <= 0,
///                                   0                                        for v~ < -1,
///                                   (1 + k Flen v~) / (1 + k v~),  k = (2 + 2/Af) / (Flen - 1)
///                                                                            for v~ > 0
/// The force-velocity branches are Thelen's Eq. 6 solved for the force at full activation on the
/// optimal length (a fL = 1), which is what a rigid-tendon model without activation dynamics needs:
/// fV(0) = 1, fV(-1) = 0, fV -> Flen for fast lengthening; the slope at v~ = 0 is 1 + 1/Af from the
/// shortening side and 2 + 2/Af from the lengthening side (Thelen's choice, not a bug).
///
/// De Groote, Kinney, Rao & Fregly (2016), "Evaluation of direct collocation optimal control
/// problem formulations for solving the muscle redundancy problem", Ann Biomed Eng 44:2922
/// (supplement), as OpenSim's DeGrooteFregly2016Muscle evaluates them:
///
///   active force-length   fL(l~)  = sum_{i=1..3} g_i(x),  x = (l~ - 1) / s + 1,
///                                   g_i(x) = b1i exp(-(x - b2i)^2 / (2 (b3i + b4i x)^2))
///                                   (s: active_force_width_scale >= 1 widens the curve)
///   passive force-length  fPE(l~) = (exp(kPE (l~ - 1) / e0) - o) / (exp(kPE) - o),
///                                   o = exp(kPE (0.2 - 1) / e0)   for l~ >= 0.2, 0 below
///   force-velocity        fV(v~)  = d1 asinh(d2 v~ + d3) + d4   for v~ >= -1, 0 below
///
/// The passive curve is zero at l~ = 0.2 (OpenSim's minimum fibre length; the paper's own form
/// is zero at l~ = 1 and negative below) and 1 at l~ = 1 + e0. b11, d1 and d4 are not the
/// rounded published values but solved here from the published others so that fL(1) = 1,
/// fV(0) = 1 and fV(-1) = 0 hold exactly (DeGroote2016Coefficients; OpenSim makes the same
/// choice). The passive energy of this family is integrated from l~ = 0.2.
///
/// No Simbody, no Eigen: this header is shared by both formulations.

#include <string>

namespace fsim {

/// Which closed forms a curve set uses.
enum class HillCurveFamily { Thelen2003, DeGroote2016 };

/// The fixed coefficients of the De Groote et al. (2016) curves. b*[i] are term i + 1 of the
/// active force-length sum (b1[0] = b11 solved for fL(1) = 1); d2, d3 as published, d1 and d4
/// solved for fV(0) = 1 and fV(-1) = 0.
struct DeGroote2016Coefficients {
    double b1[3], b2[3], b3[3], b4[3];
    double d1, d2, d3, d4;
    double minFiberLength;  ///< l~ at which the passive curve is zero (0.2).
    static const DeGroote2016Coefficients& get();
};

/// The constants of one curve set. All are dimensionless.
struct HillCurveConstants {
    std::string name;          ///< Shown in reports.
    double activeShape;        ///< gamma: width of the Gaussian force-length curve.
    double passiveShape;       ///< kPE: exponential shape factor of the passive curve.
    double passiveStrainAtF0;  ///< e0: fiber strain at which the passive force equals F0.
    double af;                 ///< Af: force-velocity shape factor (shortening curvature).
    double flen;               ///< Flen: asymptotic force of fast lengthening, in units of F0.
    HillCurveFamily family = HillCurveFamily::Thelen2003;
    /// s: De Groote's active_force_width_scale (>= 1). Unused by the Thelen family, as gamma, Af
    /// and Flen are unused by the De Groote family (which shares kPE and e0).
    double activeWidthScale = 1.0;

    /// OpenSim 4's Thelen2003Muscle defaults: gamma 0.45, kPE 5, e0 0.6, Af 0.25, Flen 1.4.
    /// The project's default set (docs/physics.md).
    static HillCurveConstants openSimThelen2003();
    /// Thelen (2003, J Biomech Eng 125:70) Table 1, young adults: as OpenSim's but Flen 1.8.
    static HillCurveConstants thelen2003();
    /// De Groote et al. (2016) with OpenSim's DeGrooteFregly2016Muscle defaults: kPE 4, e0 0.6, s 1.
    static HillCurveConstants deGroote2016();
    /// Look up a set by name ("opensim-thelen2003", "thelen2003" or "degroote2016"); throws std::invalid_argument
    /// naming the unknown set and the known ones.
    static HillCurveConstants byName(const std::string& name);
};

/// The curves of one constant set, with their derivatives. Constructing validates the constants:
/// gamma, kPE, e0, Af > 0 and Flen > 1 (Thelen), kPE, e0 > 0 and s >= 1 (De Groote), otherwise
/// std::invalid_argument naming the constant.
class HillCurves {
public:
    explicit HillCurves(const HillCurveConstants& c = HillCurveConstants::openSimThelen2003());

    const HillCurveConstants& getConstants() const { return c_; }

    /// fL(l~), dimensionless, peak 1 at l~ = 1.
    double activeForceLength(double lNorm) const;
    /// dfL/dl~.
    double activeForceLengthDerivative(double lNorm) const;

    /// fPE(l~), dimensionless; 1 at l~ = 1 + e0; 0 for l~ <= 1 (Thelen), l~ <= 0.2 (De Groote).
    double passiveForceLength(double lNorm) const;
    /// dfPE/dl~ (0 below the curve's zero; the right-hand value there).
    double passiveForceLengthDerivative(double lNorm) const;
    /// Integral of fPE from its zero (1 Thelen, 0.2 De Groote) to l~ (dimensionless energy;
    /// multiply by F0 l_opt for joules).
    double passiveEnergy(double lNorm) const;

    /// fV(v~), dimensionless; 1 at v~ = 0.
    double forceVelocity(double vNorm) const;
    /// dfV/dv~ (the lengthening-side value at v~ = 0).
    double forceVelocityDerivative(double vNorm) const;

private:
    HillCurveConstants c_;
    double expKpeMinus1_;  // exp(kPE) - 1
    double kLen_;          // (2 + 2/Af) / (Flen - 1)
    bool deGroote_;
    double passiveOffset_ = 0;  // De Groote: exp(kPE (0.2 - 1) / e0)
};

}  // namespace fsim
