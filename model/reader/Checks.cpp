// Load-time checks that need more than one field: drivers inside their coordinate's range,
// activations inside [0, 1], and which joints the muscles span.
#include "model/reader/Sections.h"

#include <algorithm>
#include <optional>
#include <sstream>
#include <utility>

namespace fsim::model::reader {

namespace {

constexpr double kRangeTolerance = 1e-9;  ///< [rad] of round-off allowed at a range's ends

std::string tenDigits(double v) {
    std::ostringstream os;
    os.precision(10);
    os << v;
    return os.str();
}

/// What the messages of one driver-in-range check say and where they point.
struct RangeCheck {
    const Source& src;
    const CoordinateRange& range;
    const YAML::Node& angleNode;
    const std::string& angleField;
    std::string who;        ///< "the elbow angle", "the shoulder_1 angle"
    std::string rangeText;  ///< "range_deg [0, 150] of joint 'elbow'"
    ValueUnit unit;         ///< deg for a rotational coordinate, plain (m) for a translational one
    std::string word;       ///< " deg" or " m"

    std::string show(double v) const { return tenDigits(v / unit.scale); }
    std::string key(const char* base) const { return std::string(base) + unit.suffix; }

    bool outside(double v) const { return v > range.hi + kRangeTolerance || v < range.lo - kRangeTolerance; }
};

void checkConstant(const RangeCheck& c, const TimeFunction& f) {
    if (c.outside(f.getConstantValue()))
        c.src.fail(c.angleNode[c.key("value")], child(c.angleField, c.key("value")),
                   c.who + " is " + c.show(f.getConstantValue()) + c.word + " at all times, outside " + c.rangeText);
}

/// Over its whole swing (a run may go past end_time: `ida --until-failure`, `--duration`),
/// reporting the first time at or after t0 the swing leaves the range.
void checkSinusoid(const RangeCheck& c, const TimeFunction& f, double t0) {
    // The field to blame: the mean when it is outside on its own, else the amplitude.
    const std::string key = c.outside(f.getMean()) ? c.key("mean") : c.key("amplitude");
    const YAML::Node kn = c.angleNode[key];
    const int line = kn.IsDefined() ? lineOf(kn) : lineOf(c.angleNode);
    const std::string field = kn.IsDefined() ? child(c.angleField, key) : c.angleField;
    if (f.getFrequency() == 0.0 || f.getAmplitude() == 0.0) {
        const double v = f.evaluate(t0);
        if (c.outside(v))
            c.src.fail(line, field, c.who + " is " + c.show(v) + c.word + " at all times, outside " + c.rangeText);
        return;
    }
    // Two periods hold both extremes whatever the phase (one would, but for round-off at its end).
    const TimeFunction::Range swing = f.range(t0, t0 + 2.0 / f.getFrequency());
    std::optional<std::pair<double, double>> hit;  // (time, value)
    if (swing.max > c.range.hi + kRangeTolerance) hit = std::make_pair(swing.tMax, swing.max);
    if (swing.min < c.range.lo - kRangeTolerance && (!hit || swing.tMin < hit->first))
        hit = std::make_pair(swing.tMin, swing.min);
    if (hit)
        c.src.fail(line, field,
                   c.who + " reaches " + c.show(hit->second) + c.word + " at t = " + tenDigits(hit->first) +
                       " s, outside " + c.rangeText + " (the sinusoid " + c.show(f.getMean()) + " +- " +
                       c.show(std::fabs(f.getAmplitude())) + c.word + " swings over [" + c.show(swing.min) + ", " +
                       c.show(swing.max) + "] deg)");
}

/// Over its whole table: every knot first (a knot outside is the mistake to point at, even if the
/// curve leaves the range a little earlier on its way there), then each piece between knots (a
/// natural cubic spline overshoots its knots) at its exact extremes.
void checkSpline(const RangeCheck& c, const TimeFunction& f) {
    const YAML::Node vn = c.angleNode[c.key("values")];
    const std::string vf = child(c.angleField, c.key("values"));
    const std::vector<double>& t = f.getTimes();
    const std::vector<double>& v = f.getValues();
    for (std::size_t i = 0; i < t.size(); ++i)
        if (c.outside(v[i]))
            c.src.fail(vn[i], item(vf, i),
                       c.who + " reaches " + c.show(v[i]) + c.word + " at t = " + tenDigits(t[i]) + " s (knot " +
                           std::to_string(i) + "), outside " + c.rangeText);
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        const TimeFunction::Range piece = f.range(t[i], t[i + 1]);
        const double above = piece.max - c.range.hi, below = c.range.lo - piece.min;
        const bool up = above >= below;
        if (std::max(above, below) > kRangeTolerance)
            c.src.fail(vn, vf,
                       c.who + " reaches " + c.show(up ? piece.max : piece.min) + c.word +
                           " at t = " + tenDigits(up ? piece.tMax : piece.tMin) + " s, between knots " +
                           std::to_string(i) + " and " + std::to_string(i + 1) + " (t = " + tenDigits(t[i]) + " and " +
                           tenDigits(t[i + 1]) + " s; the cubic spline overshoots its knots), outside " + c.rangeText);
    }
}

}  // namespace

void checkDriverInRange(const Reader& r, const Driver& d, const Joint& j, const CoordinateRange& range,
                        const YAML::Node& angleNode, const std::string& angleField) {
    const int nq = j.coordinateCount();
    const bool named = static_cast<int>(j.coordinateNames.size()) == nq;
    const bool linear = j.motion.at(static_cast<std::size_t>(d.coordinate)) == MotionType::Translational;
    const ValueUnit unit = linear ? kPlain : kAngleDeg;
    const std::string coordinate = named     ? j.coordinateNames[static_cast<std::size_t>(d.coordinate)]
                                   : nq == 1 ? j.name
                                             : j.name + "_" + std::to_string(d.coordinate);
    const std::string rangeKey =
        named ? "coordinates[" + std::to_string(d.coordinate) + "]." + (linear ? "range_m" : "range_deg")
              : std::string("range_deg") + (nq == 1 ? "" : "[" + std::to_string(d.coordinate) + "]");
    const RangeCheck c{r.src,
                       range,
                       angleNode,
                       angleField,
                       "the " + coordinate + (linear ? " displacement" : " angle"),
                       rangeKey + " [" + tenDigits(range.lo / unit.scale) + ", " + tenDigits(range.hi / unit.scale) +
                           "] of joint '" + j.name + "'",
                       unit,
                       linear ? " m" : " deg"};
    switch (d.angle.getType()) {
        case TimeFunction::Type::Constant:
            return checkConstant(c, d.angle);
        case TimeFunction::Type::Sinusoid:
            return checkSinusoid(c, d.angle, r.model.analysis.startTime);
        case TimeFunction::Type::Spline:
            return checkSpline(c, d.angle);
        case TimeFunction::Type::Piecewise:
            return;  // no model file writes one (motion files do, checked against the motion's own span)
    }
}

void checkActivationInUnitRange(const Reader& r, const TimeFunction& activation, const YAML::Node& node,
                                const std::string& field) {
    const Analysis& a = r.model.analysis;
    const TimeFunction::Range range = activation.range(a.startTime, a.endTime);
    if (range.min < -1e-12 || range.max > 1.0 + 1e-12)
        r.src.fail(node, field,
                   "activation must stay within [0, 1] over the analysis time span, but it ranges "
                   "over [" +
                       fmt(range.min) + ", " + fmt(range.max) + "]");
}

bool spannedByMuscle(const ModelDescription& model, int jointIndex) {
    for (const Muscle& mu : model.muscles)
        for (std::size_t k = 0; k + 1 < mu.path.size(); ++k) {
            const std::vector<int> js = model.treePathJoints(mu.path[k].bodyIndex, mu.path[k + 1].bodyIndex);
            if (std::find(js.begin(), js.end(), jointIndex) != js.end()) return true;
        }
    return false;
}

}  // namespace fsim::model::reader
