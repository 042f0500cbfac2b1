#include "muscle/HillCurves.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsim {

HillCurveConstants HillCurveConstants::openSimThelen2003() { return {"opensim-thelen2003", 0.45, 5.0, 0.6, 0.25, 1.4}; }

HillCurveConstants HillCurveConstants::thelen2003() { return {"thelen2003", 0.45, 5.0, 0.6, 0.25, 1.8}; }

HillCurveConstants HillCurveConstants::deGroote2016() {
    return {"degroote2016", 0.0, 4.0, 0.6, 0.0, 0.0, HillCurveFamily::DeGroote2016, 1.0};
}

HillCurveConstants HillCurveConstants::byName(const std::string& name) {
    if (name == "opensim-thelen2003") return openSimThelen2003();
    if (name == "thelen2003") return thelen2003();
    if (name == "degroote2016") return deGroote2016();
    throw std::invalid_argument("unknown Hill curve set '" + name +
                                "' (known: opensim-thelen2003, thelen2003, degroote2016)");
}

namespace {
double gaussianLike(double x, double b1, double b2, double b3, double b4) {
    const double u = x - b2, w = b3 + b4 * x;
    return b1 * std::exp(-0.5 * u * u / (w * w));
}

// d/dx of gaussianLike: g * (-u / w^2 + b4 u^2 / w^3).
double gaussianLikeDerivative(double x, double b1, double b2, double b3, double b4) {
    const double u = x - b2, w = b3 + b4 * x;
    return gaussianLike(x, b1, b2, b3, b4) * (-u / (w * w) + b4 * u * u / (w * w * w));
}

DeGroote2016Coefficients makeDeGroote() {
    // The paper's supplement rounds these to three decimals; these are the same fit at the
    // precision of the authors' published code.
    DeGroote2016Coefficients k{{0.0, 0.433004984392647, 0.1},
                               {1.055033428970575, 0.716775413397760, 1.0},
                               {0.162384573599574, -0.029947116970696, 0.5 * std::sqrt(0.5)},
                               {0.063303448465465, 0.200356847296188, 0.0},
                               0.0,
                               -8.149,
                               -0.374,
                               0.0,
                               0.2};
    // fL(1) = 1: b11 g1(1)/b11 = 1 - g2(1) - g3(1).
    const double rest =
        gaussianLike(1.0, k.b1[1], k.b2[1], k.b3[1], k.b4[1]) + gaussianLike(1.0, k.b1[2], k.b2[2], k.b3[2], k.b4[2]);
    k.b1[0] = (1.0 - rest) / gaussianLike(1.0, 1.0, k.b2[0], k.b3[0], k.b4[0]);
    // fV(0) = d1 asinh(d3) + d4 = 1 and fV(-1) = d1 asinh(d3 - d2) + d4 = 0.
    k.d1 = 1.0 / (std::asinh(k.d3) - std::asinh(k.d3 - k.d2));
    k.d4 = 1.0 - k.d1 * std::asinh(k.d3);
    return k;
}
}  // namespace

const DeGroote2016Coefficients& DeGroote2016Coefficients::get() {
    static const DeGroote2016Coefficients k = makeDeGroote();
    return k;
}

namespace {
void requirePositive(const char* what, double v, const std::string& set) {
    if (!(v > 0.0) || !std::isfinite(v)) {
        std::ostringstream os;
        os << "Hill curve set '" << set << "': " << what << " must be a positive number, got " << v;
        throw std::invalid_argument(os.str());
    }
}
}  // namespace

HillCurves::HillCurves(const HillCurveConstants& c) : c_(c), deGroote_(c.family == HillCurveFamily::DeGroote2016) {
    requirePositive("passiveShape (kPE)", c.passiveShape, c.name);
    requirePositive("passiveStrainAtF0 (e0)", c.passiveStrainAtF0, c.name);
    if (deGroote_) {
        if (!(c.activeWidthScale >= 1.0) || !std::isfinite(c.activeWidthScale)) {
            std::ostringstream os;
            os << "Hill curve set '" << c.name
               << "': activeWidthScale (active_force_width_scale) must be at least 1, got " << c.activeWidthScale;
            throw std::invalid_argument(os.str());
        }
        expKpeMinus1_ = std::exp(c.passiveShape);  // unused by this family's passive curve
        passiveOffset_ =
            std::exp(c.passiveShape * (DeGroote2016Coefficients::get().minFiberLength - 1.0) / c.passiveStrainAtF0);
        kLen_ = 0.0;
        return;
    }
    requirePositive("activeShape (gamma)", c.activeShape, c.name);
    requirePositive("af (Af)", c.af, c.name);
    if (!(c.flen > 1.0) || !std::isfinite(c.flen)) {
        std::ostringstream os;
        os << "Hill curve set '" << c.name << "': flen (Flen) must be greater than 1, got " << c.flen;
        throw std::invalid_argument(os.str());
    }
    expKpeMinus1_ = std::expm1(c.passiveShape);
    kLen_ = (2.0 + 2.0 / c.af) / (c.flen - 1.0);
}

double HillCurves::activeForceLength(double l) const {
    if (deGroote_) {
        const DeGroote2016Coefficients& k = DeGroote2016Coefficients::get();
        const double x = (l - 1.0) / c_.activeWidthScale + 1.0;
        double f = 0.0;
        for (int i = 0; i < 3; ++i) f += gaussianLike(x, k.b1[i], k.b2[i], k.b3[i], k.b4[i]);
        return f;
    }
    const double x = l - 1.0;
    return std::exp(-x * x / c_.activeShape);
}

double HillCurves::activeForceLengthDerivative(double l) const {
    if (deGroote_) {
        const DeGroote2016Coefficients& k = DeGroote2016Coefficients::get();
        const double x = (l - 1.0) / c_.activeWidthScale + 1.0;
        double d = 0.0;
        for (int i = 0; i < 3; ++i) d += gaussianLikeDerivative(x, k.b1[i], k.b2[i], k.b3[i], k.b4[i]);
        return d / c_.activeWidthScale;
    }
    const double x = l - 1.0;
    return -2.0 * x / c_.activeShape * std::exp(-x * x / c_.activeShape);
}

double HillCurves::passiveForceLength(double l) const {
    if (deGroote_) {
        if (l <= DeGroote2016Coefficients::get().minFiberLength) return 0.0;
        return (std::exp(c_.passiveShape * (l - 1.0) / c_.passiveStrainAtF0) - passiveOffset_) /
               (std::exp(c_.passiveShape) - passiveOffset_);
    }
    if (l <= 1.0) return 0.0;
    return std::expm1(c_.passiveShape * (l - 1.0) / c_.passiveStrainAtF0) / expKpeMinus1_;
}

double HillCurves::passiveForceLengthDerivative(double l) const {
    if (deGroote_) {
        if (l < DeGroote2016Coefficients::get().minFiberLength) return 0.0;
        const double k = c_.passiveShape / c_.passiveStrainAtF0;
        return k * std::exp(k * (l - 1.0)) / (std::exp(c_.passiveShape) - passiveOffset_);
    }
    if (l < 1.0) return 0.0;
    const double k = c_.passiveShape / c_.passiveStrainAtF0;
    return k * std::exp(k * (l - 1.0)) / expKpeMinus1_;
}

double HillCurves::passiveEnergy(double l) const {
    if (deGroote_) {
        const double lmin = DeGroote2016Coefficients::get().minFiberLength;
        if (l <= lmin) return 0.0;
        // Integral of (exp(k (y - 1)) - o) / (exp(kPE) - o) dy from lmin to l, with k = kPE / e0.
        const double k = c_.passiveShape / c_.passiveStrainAtF0;
        return ((std::exp(k * (l - 1.0)) - passiveOffset_) / k - passiveOffset_ * (l - lmin)) /
               (std::exp(c_.passiveShape) - passiveOffset_);
    }
    if (l <= 1.0) return 0.0;
    // Integral of (exp(k x) - 1) / (exp(kPE) - 1) dx from 0 to x = l - 1, with k = kPE / e0.
    const double k = c_.passiveShape / c_.passiveStrainAtF0;
    const double x = l - 1.0;
    return (std::expm1(k * x) / k - x) / expKpeMinus1_;
}

double HillCurves::forceVelocity(double v) const {
    if (v < -1.0) return 0.0;
    if (deGroote_) {
        const DeGroote2016Coefficients& k = DeGroote2016Coefficients::get();
        return k.d1 * std::asinh(k.d2 * v + k.d3) + k.d4;
    }
    if (v <= 0.0) return (1.0 + v) / (1.0 - v / c_.af);
    return (1.0 + kLen_ * c_.flen * v) / (1.0 + kLen_ * v);
}

double HillCurves::forceVelocityDerivative(double v) const {
    if (v < -1.0) return 0.0;
    if (deGroote_) {
        const DeGroote2016Coefficients& k = DeGroote2016Coefficients::get();
        const double u = k.d2 * v + k.d3;
        return k.d1 * k.d2 / std::sqrt(u * u + 1.0);
    }
    if (v < 0.0) {
        const double d = 1.0 - v / c_.af;
        return (1.0 + 1.0 / c_.af) / (d * d);
    }
    const double d = 1.0 + kLen_ * v;
    return kLen_ * (c_.flen - 1.0) / (d * d);
}

}  // namespace fsim
