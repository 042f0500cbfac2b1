#include "motion/RepeatedMotion.h"

#include "motion/MotionFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fsim::motion {

namespace {

using core::TimeFunction;

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

/// p(h + u) = sum_j out_j u^j for p(s) = sum_k c_k s^k (both of c.size() coefficients).
std::vector<double> shifted(const double* c, int n, double h) {
    std::vector<double> out(static_cast<std::size_t>(n), 0.0);
    // Horner on polynomials: p(h + u) = c_0 + (h + u)(c_1 + (h + u)(c_2 + ...)).
    for (int k = n - 1; k >= 0; --k) {
        // out <- out * (h + u) + c_k
        for (int j = n - 1; j >= 1; --j)
            out[static_cast<std::size_t>(j)] =
                out[static_cast<std::size_t>(j)] * h + out[static_cast<std::size_t>(j - 1)];
        out[0] = out[0] * h + c[k];
    }
    return out;
}

/// The derivatives 0..2 at s of p(s) = sum_k c_k s^k.
void derivatives(const double* c, int n, double s, double d[3]) {
    d[0] = d[1] = d[2] = 0.0;
    for (int k = n - 1; k >= 0; --k) {
        d[2] = d[2] * s + d[1];
        d[1] = d[1] * s + d[0];
        d[0] = d[0] * s + c[k];
    }
    d[2] *= 2.0;
}

/// The piece of `breaks` holding t: the last i with breaks[i] <= t, clamped to the pieces.
std::size_t pieceOf(const std::vector<double>& breaks, double t) {
    const auto it = std::upper_bound(breaks.begin(), breaks.end(), t);
    const std::size_t i = it == breaks.begin() ? 0 : static_cast<std::size_t>(it - breaks.begin()) - 1;
    return std::min(i, breaks.size() - 2);
}

/// The blend's coefficients c_0..c_5 (RepeatedMotion.h).
void correctionCoefficients(const double D[3], double w, double c[6]) {
    c[0] = D[0];
    c[1] = D[1];
    c[2] = D[2] / 2.0;
    c[3] = -(20.0 * D[0] + 12.0 * D[1] * w + 3.0 * D[2] * w * w) / (2.0 * w * w * w);
    c[4] = (30.0 * D[0] + 16.0 * D[1] * w + 3.0 * D[2] * w * w) / (2.0 * w * w * w * w);
    c[5] = -(12.0 * D[0] + 6.0 * D[1] * w + D[2] * w * w) / (2.0 * w * w * w * w * w);
}

}  // namespace

TimeFunction blendCorrection(const double jump[3], double blendWindow) {
    std::vector<double> c(6);
    correctionCoefficients(jump, blendWindow, c.data());
    return TimeFunction::piecewise({0.0, blendWindow}, 5, c);
}

TimeFunction repeatFunction(const TimeFunction& f, double t0, double t1, double w, int n, double& largestChange,
                            double* jump) {
    largestChange = 0.0;
    if (jump) jump[0] = jump[1] = jump[2] = 0.0;
    if (!(t1 > t0)) throw std::invalid_argument("the trial to repeat must have t1 > t0");
    const double T = t1 - t0;
    if (!(w > 0.0) || w > T * (1.0 + 1e-12))
        throw std::invalid_argument("the blend window must be in (0, " + num(T) + "] s (the trial's length), got " +
                                    num(w) + " s");
    if (n < 1) throw std::invalid_argument("at least one repetition, got " + std::to_string(n));
    if (f.getType() == TimeFunction::Type::Constant) return f;
    if (f.getType() != TimeFunction::Type::Piecewise)
        throw std::invalid_argument("only a constant or a piecewise-polynomial angle (a motion's spline) repeats");
    const std::vector<double>& breaks = f.getTimes();
    const int deg = std::max(f.getDegree(), 5);
    const int nc = deg + 1, fc = f.getDegree() + 1;
    const std::vector<double>& coef = f.getCoefficients();
    const double tol = 1e-9 * std::max(1.0, std::fabs(t0) + T);
    if (t0 < breaks.front() - tol || t1 > breaks.back() + tol)
        throw std::invalid_argument("the trial [" + num(t0) + ", " + num(t1) +
                                    "] s lies outside the function's breaks [" + num(breaks.front()) + ", " +
                                    num(breaks.back()) + "] s");
    // One repetition's pieces: (offset s into the trial, piece of f, shift into that piece).
    struct Piece {
        double s;
        std::size_t piece;
        double h;
    };
    std::vector<Piece> pieces;
    const std::size_t p0 = pieceOf(breaks, t0);
    pieces.push_back({0.0, p0, t0 - breaks[p0]});
    for (std::size_t i = 1; i + 1 < breaks.size(); ++i)
        if (breaks[i] > t0 + tol && breaks[i] < t1 - tol) pieces.push_back({breaks[i] - t0, i, 0.0});
    if (w < T - tol) {
        bool atBreak = false;
        for (const Piece& p : pieces) atBreak = atBreak || std::fabs(p.s - w) <= tol;
        if (!atBreak) {
            const std::size_t pw = pieceOf(breaks, t0 + w);
            pieces.push_back({w, pw, t0 + w - breaks[pw]});
            std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.s < b.s; });
        }
    }
    // The trial's coefficients of each piece, padded to degree deg.
    std::vector<std::vector<double>> trial;
    for (const Piece& p : pieces) {
        std::vector<double> c = shifted(&coef[p.piece * static_cast<std::size_t>(fc)], fc, p.h);
        c.resize(static_cast<std::size_t>(nc), 0.0);
        trial.push_back(std::move(c));
    }
    // The jumps at the seam: q^(j)(t1) - q^(j)(t0), t1 taken on the piece ending there.
    double a[3], b[3];
    f.evaluate(t0, a[0], a[1], a[2]);
    {
        const std::size_t pe = pieceOf(breaks, t1 - tol);
        derivatives(&coef[pe * static_cast<std::size_t>(fc)], fc, t1 - breaks[pe], b);
    }
    double D[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double cc[6];
    correctionCoefficients(D, w, cc);
    std::vector<std::vector<double>> blended = trial;
    for (std::size_t j = 0; j < pieces.size(); ++j) {
        if (pieces[j].s >= w - tol) break;
        const std::vector<double> add = shifted(cc, 6, pieces[j].s);
        for (int k = 0; k < 6; ++k) blended[j][static_cast<std::size_t>(k)] += add[static_cast<std::size_t>(k)];
    }
    const TimeFunction::Range r = blendCorrection(D, w).range(0.0, w);
    largestChange = std::max(std::fabs(r.min), std::fabs(r.max));
    if (jump) std::copy(D, D + 3, jump);

    std::vector<double> outBreaks, outCoef;
    outBreaks.reserve(pieces.size() * static_cast<std::size_t>(n) + 1);
    outCoef.reserve(pieces.size() * static_cast<std::size_t>(n * nc));
    for (int k = 0; k < n; ++k) {
        const double base = t0 + T * k;
        const std::vector<std::vector<double>>& src = k == 0 ? trial : blended;
        for (std::size_t j = 0; j < pieces.size(); ++j) {
            outBreaks.push_back(base + pieces[j].s);
            outCoef.insert(outCoef.end(), src[j].begin(), src[j].end());
        }
    }
    outBreaks.push_back(t0 + T * n);
    return TimeFunction::piecewise(std::move(outBreaks), deg, std::move(outCoef));
}

RepeatedMotion repeatMotion(model::ModelDescription& desc, double t0, double t1, const RepeatOptions& options,
                            const std::string& source) {
    RepeatedMotion out;
    out.start = t0;
    out.period = t1 - t0;
    out.blendWindow = options.blendWindow;
    out.repetitions = options.repetitions;
    for (model::Driver& d : desc.drivers) {
        const bool moves = d.angle.getType() != core::TimeFunction::Type::Constant;
        RepeatedDriver rd;
        rd.driver = d.name;
        try {
            d.angle =
                repeatFunction(d.angle, t0, t1, options.blendWindow, options.repetitions, rd.largestChange, rd.jump);
        } catch (const std::invalid_argument& e) {
            throw MotionError(source + ": repeating the motion: driver '" + d.name + "': " + e.what());
        }
        if (!moves) continue;
        if (rd.largestChange >= out.largestChange) {
            out.largestChange = rd.largestChange;
            out.largestChangeDriver = d.name;
        }
        out.drivers.push_back(rd);
    }
    return out;
}

}  // namespace fsim::motion
