#pragma once
/// @file Comparison.h
/// The validation suite's machinery, internal to validation/: what one check compares (Spec),
/// pairs of values from the two formulations sample by sample (Comparison), the points compared
/// and the error a formulation call turns into (CallError).

#include "validation/ValidationSuite.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fsim::validation::detail {

using formulations::kNaN;
using model::ModelDescription;
using model::Vec3;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Something a formulation threw while a check was running.
struct CallError : std::runtime_error {
    CallError(const std::string& what, bool unavailable) : std::runtime_error(what), unavailable(unavailable) {}
    bool unavailable;  ///< the formulation lacks the feature / is not in the build
};

inline double wrapAngle(double d) {
    d = std::fmod(d, 2.0 * kPi);
    if (d > kPi) d -= 2.0 * kPi;
    if (d <= -kPi) d += 2.0 * kPi;
    return d;
}

inline std::string fmtX(double x) { return fmt::format("{:.6g}", x); }

/// What one check compares and how strictly. `tolerance` may be set after the data are in (a
/// relative tolerance scaled by the largest value).
struct Spec {
    std::string name, what, units, why;
    double tolerance = 0.0;
    /// The least change (max - min over the run, any component, either formulation) for the
    /// check to be evidence; NaN: none required.
    double minChange = std::numeric_limits<double>::quiet_NaN();
};

/// The result of a check that could not run: not available (NaN error) when the model or the
/// formulation cannot give what it compares, else failed (infinite error), with the reason.
inline CheckResult unrunCheck(const Spec& sp, bool unavailable, const std::string& reason) {
    CheckResult c;
    c.name = sp.name;
    c.what = sp.what;
    c.units = sp.units;
    c.why = sp.why;
    c.tolerance = sp.tolerance;
    c.status = unavailable ? CheckStatus::NotAvailable : CheckStatus::Failed;
    c.maxError = unavailable ? kNaN : kInf;
    c.detail = reason;
    return c;
}

/// Pairs of values from A and B, sample by sample (an instant or a configuration), per labelled
/// component (a scalar or a vector; vector errors are Euclidean distances). `components` names
/// the entries of a vector in the figures' legends (default x, y, z for three).
class Comparison {
public:
    Comparison(std::string xLabel, std::string xName, std::string valueLabel, bool angles = false,
               std::vector<std::string> components = {"x", "y", "z"})
        : xLabel_(std::move(xLabel)),
          xName_(std::move(xName)),
          valueLabel_(std::move(valueLabel)),
          angles_(angles),
          components_(std::move(components)) {}

    void sample(double x) {
        x_.push_back(x);
        sampleError_.push_back(0.0);
    }
    void add(const std::string& label, const std::vector<double>& a, const std::vector<double>& b) {
        if (x_.empty()) sample(0.0);
        const std::size_t k = x_.size() - 1;
        auto it = index_.find(label);
        if (it == index_.end()) {
            it = index_.emplace(label, tracks_.size()).first;
            tracks_.push_back(Track{label, std::max(a.size(), b.size()), {}, {}, 0.0});
        }
        Track& t = tracks_[it->second];
        t.a.resize(x_.size(), std::vector<double>(t.dim, kNaN));
        t.b.resize(x_.size(), std::vector<double>(t.dim, kNaN));
        t.a[k] = a;
        t.b[k] = b;
        for (const std::vector<double>* v : {&a, &b})
            for (std::size_t c = 0; c < v->size(); ++c) {
                const double x = (*v)[c];
                if (!std::isfinite(x)) continue;
                const auto key = std::make_pair(it->second * 2 + (v == &a ? 0 : 1), c);
                auto r = range_.emplace(key, std::make_pair(x, x)).first;
                r->second.first = std::min(r->second.first, x);
                r->second.second = std::max(r->second.second, x);
            }
        double e2 = 0.0;
        bool finite = a.size() == b.size();
        for (std::size_t c = 0; finite && c < a.size(); ++c) {
            if (!std::isfinite(a[c]) || !std::isfinite(b[c])) {
                finite = false;
                break;
            }
            const double d = angles_ ? wrapAngle(a[c] - b[c]) : a[c] - b[c];
            e2 += d * d;
            scale_ = std::max({scale_, std::abs(a[c]), std::abs(b[c])});
        }
        const double e = finite ? std::sqrt(e2) : kInf;
        ++count_;
        t.maxError = std::max(t.maxError, e);
        sampleError_[k] = std::max(sampleError_[k], e);
        if (e > maxError_ || count_ == 1) {
            maxError_ = e;
            where_ = finite ? fmt::format("{} at {} = {}", label, xName_, fmtX(x_[k]))
                            : fmt::format("{} at {} = {}: not a finite number in {}", label, xName_, fmtX(x_[k]),
                                          (a.size() != b.size()) ? "the sizes"
                                          : std::all_of(a.begin(), a.end(), [](double v) { return std::isfinite(v); })
                                              ? kFormulationB
                                              : kFormulationA);
        }
    }
    void add(const std::string& label, double a, double b) {
        add(label, std::vector<double>{a}, std::vector<double>{b});
    }
    void add(const std::string& label, const Vec3& a, const Vec3& b) {
        add(label, std::vector<double>(a.begin(), a.end()), std::vector<double>(b.begin(), b.end()));
    }
    /// A discrepancy that is not a value (sample counts, times): the check fails with it.
    void mismatch(const std::string& what) {
        if (problem_.empty()) problem_ = what;
    }

    /// Largest |value| seen (for relative tolerances).
    double scale() const { return scale_; }
    double maxError() const { return maxError_; }
    int count() const { return count_; }
    /// Largest change (max - min) of one component's finite values, in A or in B.
    double change() const {
        double c = 0.0;
        for (const auto& [key, r] : range_) c = std::max(c, r.second - r.first);
        return c;
    }

    CheckResult finish(const Spec& spec, std::size_t maxSeries = 6) const {
        CheckResult r;
        r.name = spec.name;
        r.what = spec.what;
        r.units = spec.units;
        r.why = spec.why;
        r.tolerance = spec.tolerance;
        r.samples = count_;
        if (count_ == 0) {
            r.status = CheckStatus::Failed;
            r.maxError = kInf;
            r.detail = problem_.empty() ? "nothing was compared" : problem_;
            return r;
        }
        r.maxError = maxError_;
        r.status = (std::isfinite(maxError_) && maxError_ <= spec.tolerance && problem_.empty()) ? CheckStatus::Passed
                                                                                                 : CheckStatus::Failed;
        r.detail = "largest error: " + where_;
        if (!problem_.empty()) r.detail = problem_ + "; " + r.detail;
        if (r.status == CheckStatus::Passed && std::isfinite(spec.minChange) && !(change() >= spec.minChange)) {
            r.status = CheckStatus::NotExercised;
            r.detail = fmt::format(
                           "the compared values changed by at most {:.3g} {} over the run (less than {:g}): "
                           "agreement on values that do not move is no evidence; ",
                           change(), spec.units, spec.minChange) +
                       r.detail;
        }
        // Figure: the component with the largest error first, then the others in order.
        FigureData& f = r.figure;
        f.xLabel = xLabel_;
        f.valueLabel = valueLabel_;
        f.x = x_;
        f.error = sampleError_;
        std::vector<std::size_t> order(tracks_.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::size_t worst = 0;
        for (std::size_t i = 1; i < tracks_.size(); ++i)
            if (tracks_[i].maxError > tracks_[worst].maxError) worst = i;
        if (!order.empty())
            std::rotate(order.begin(), order.begin() + static_cast<long>(worst),
                        order.begin() + static_cast<long>(worst) + 1);
        for (std::size_t i : order) {
            const Track& t = tracks_[i];
            if (!f.series.empty() && f.series.size() + t.dim > maxSeries) break;
            for (std::size_t c = 0; c < t.dim; ++c) {
                FigureSeries s;
                s.label = t.dim == 1
                              ? t.label
                              : t.label + "." + (t.dim == components_.size() ? components_[c] : std::to_string(c));
                for (std::size_t k = 0; k < x_.size(); ++k) {
                    s.a.push_back(k < t.a.size() && c < t.a[k].size() ? t.a[k][c] : kNaN);
                    s.b.push_back(k < t.b.size() && c < t.b[k].size() ? t.b[k][c] : kNaN);
                }
                f.series.push_back(std::move(s));
            }
        }
        return r;
    }

private:
    struct Track {
        std::string label;
        std::size_t dim;
        std::vector<std::vector<double>> a, b;  // per sample
        double maxError;
    };
    std::string xLabel_, xName_, valueLabel_;
    bool angles_;
    std::vector<std::string> components_;
    /// (track * 2 + formulation, component) -> (min, max) of the finite values
    std::map<std::pair<std::size_t, std::size_t>, std::pair<double, double>> range_;
    std::vector<double> x_, sampleError_;
    std::vector<Track> tracks_;
    std::map<std::string, std::size_t> index_;
    double maxError_ = 0.0, scale_ = 0.0;
    int count_ = 0;
    std::string where_, problem_;
};

struct PointRef {
    int body;
    Vec3 p;
    std::string label;
};

/// Every body's origin, centre of mass and named points, and every muscle path point on a body.
inline std::vector<PointRef> pointsOf(const ModelDescription& d) {
    std::vector<PointRef> out;
    for (int b = 0; b < static_cast<int>(d.bodies.size()); ++b) {
        const model::Body& body = d.bodies[static_cast<std::size_t>(b)];
        out.push_back({b, {0, 0, 0}, body.name + ":origin"});
        out.push_back({b, body.centerOfMass, body.name + ":com"});
        for (const auto& p : body.points) out.push_back({b, p.location, body.name + ":" + p.name});
    }
    for (const auto& m : d.muscles)
        for (std::size_t k = 0; k < m.path.size(); ++k) {
            const model::PathPoint& pp = m.path[k];
            if (pp.bodyIndex == model::kGround) continue;  // fixed in ground: nothing to compare
            out.push_back({pp.bodyIndex, pp.location,
                           fmt::format("{}:path[{}]{}", m.parameters.name, k,
                                       pp.pointName.empty() ? "" : "(" + pp.pointName + ")")});
        }
    return out;
}

/// Relative tolerance: `rel` of the largest |value| compared, at least `floor`.
inline double relativeTolerance(const Comparison& c, double rel, double floor) {
    return std::max(floor, rel * c.scale());
}

}  // namespace fsim::validation::detail
