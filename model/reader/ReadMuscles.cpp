// The `muscles` section: Hill parameters and curve set, the via-point path, the fatigue rates
// (a preset or explicit), the initial fatigue state and the activation for forward dynamics.
// Values the muscle library constrains are checked by it, so that its message is tied to the
// field's line.
#include "model/reader/Sections.h"

#include "muscle/FatigueModel.h"
#include "muscle/FatiguePresets.h"
#include "muscle/HillCurves.h"
#include "muscle/HillMuscle.h"

#include <sstream>
#include <stdexcept>

namespace fsim::model::reader {

namespace {

constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

std::string formatNumber(double x) {
    std::ostringstream os;
    os << x;
    return os.str();
}

/// curves: a named set, or {set: NAME (default opensim-thelen2003), KshapeActive, KshapePassive,
/// FmaxMuscleStrain, Af, Flen} (OpenSim's Thelen2003Muscle property names), each overriding the set;
/// with set: degroote2016 the keys are DeGrooteFregly2016Muscle's passive_fiber_strain_at_one_norm_force
/// and active_force_width_scale.
void readCurves(const Source& src, MapReader& m, MuscleParameters& p) {
    const YAML::Node c = m.get("curves");
    if (!c.IsMap()) {
        try {
            p.curves = HillCurveConstants::byName(text(src, c, m.field("curves")));
            HillCurves check(p.curves);
        } catch (const std::invalid_argument& e) {
            src.fail(c, m.field("curves"), e.what());
        }
        return;
    }
    MapReader k(src, c, m.field("curves"));
    HillCurveConstants base = HillCurveConstants::openSimThelen2003();
    if (k.has("set")) {
        const YAML::Node sn = k.get("set");
        try {
            base = HillCurveConstants::byName(text(src, sn, k.field("set")));
        } catch (const std::invalid_argument& e) {
            src.fail(sn, k.field("set"), e.what());
        }
    }
    HillCurveConstants out = base;
    auto constant = [&](const char* key, double HillCurveConstants::*member) {
        if (!k.has(key)) return;
        const YAML::Node v = k.get(key);
        HillCurveConstants probe = base;
        probe.*member = number(src, v, k.field(key));
        probe.name = "muscle '" + p.name + "' curves";
        try {
            HillCurves check(probe);
        } catch (const std::invalid_argument& e) {
            src.fail(v, k.field(key), e.what());
        }
        out.*member = probe.*member;
    };
    if (base.family == HillCurveFamily::DeGroote2016) {
        constant("passive_fiber_strain_at_one_norm_force", &HillCurveConstants::passiveStrainAtF0);
        constant("active_force_width_scale", &HillCurveConstants::activeWidthScale);
    } else {
        constant("KshapeActive", &HillCurveConstants::activeShape);
        constant("KshapePassive", &HillCurveConstants::passiveShape);
        constant("FmaxMuscleStrain", &HillCurveConstants::passiveStrainAtF0);
        constant("Af", &HillCurveConstants::af);
        constant("Flen", &HillCurveConstants::flen);
    }
    k.finish();
    const bool same = out.activeShape == base.activeShape && out.passiveShape == base.passiveShape &&
                      out.passiveStrainAtF0 == base.passiveStrainAtF0 && out.af == base.af && out.flen == base.flen &&
                      out.activeWidthScale == base.activeWidthScale;
    out.name = same ? base.name : "custom";
    p.curves = out;
}

void readHillParameters(const Source& src, MapReader& m, MuscleParameters& p) {
    // Each parameter is checked on its own (the others at values the library accepts).
    auto hill = [&](const char* key, double MuscleParameters::*member, bool required) {
        if (!required && !m.has(key)) return;
        const YAML::Node v = required ? m.need(key) : m.get(key);
        const double x = number(src, v, m.field(key));
        MuscleParameters probe;
        probe.name = p.name;
        probe.maxIsometricForce = 1.0;
        probe.optimalFiberLength = 1.0;
        probe.*member = x;
        try {
            HillMuscle check(probe);
        } catch (const std::invalid_argument& e) {
            src.fail(v, m.field(key), e.what());
        }
        p.*member = x;
    };
    hill("max_isometric_force", &MuscleParameters::maxIsometricForce, true);
    hill("optimal_fiber_length", &MuscleParameters::optimalFiberLength, true);
    hill("tendon_slack_length", &MuscleParameters::tendonSlackLength, false);
    hill("max_contraction_velocity", &MuscleParameters::maxContractionVelocity, false);
    hill("specific_tension", &MuscleParameters::specificTension, false);
    if (m.has("pennation_angle_deg")) {
        const YAML::Node v = m.get("pennation_angle_deg");
        const double deg = number(src, v, m.field("pennation_angle_deg"));
        MuscleParameters probe;
        probe.name = p.name;
        probe.maxIsometricForce = 1.0;
        probe.optimalFiberLength = 1.0;
        probe.pennationAngleAtOptimal = deg * kRadiansPerDegree;
        try {
            HillMuscle check(probe);
        } catch (const std::invalid_argument&) {
            src.fail(v, m.field("pennation_angle_deg"),
                     "muscle '" + p.name +
                         "': the pennation angle at optimal fibre length must lie in [0, 90) deg, got " +
                         formatNumber(deg));
        }
        p.pennationAngleAtOptimal = probe.pennationAngleAtOptimal;
    }
    if (m.has("curves")) readCurves(src, m, p);
    try {
        HillMuscle check(p);
    } catch (const std::invalid_argument& e) {
        src.fail(m.line(), m.path(), e.what());
    }
}

/// `joint` and `coordinate` of a conditional or moving point: a rotational coordinate of a tree
/// joint (revolute or universal: both formulations; planar or custom: the Simbody formulation),
/// by index or, for planar and custom joints, by name. Returns the joint; sets `coordinate`.
int readAngleRef(const Reader& r, MapReader& a, const char* what, int& coordinate) {
    const Source& src = r.src;
    YAML::Node jn;
    std::string jointName;
    const int joint = r.needJoint(a, jn, jointName);
    const Joint& j = r.model.joints[joint];
    if (j.coordinateCount() == 0)
        src.fail(jn, a.field("joint"),
                 std::string("a ") + what + " point follows a joint's angle; '" + jointName + "' is " + j.typeName() +
                     " (no coordinates)");
    for (int c : r.model.graph.closureJoints)
        if (c == joint)
            src.fail(jn, a.field("joint"),
                     "'" + jointName + "' closes a loop; a " + what + " point follows a tree joint's angle");
    coordinate = 0;
    if (a.has("coordinate")) {
        const YAML::Node cn = a.get("coordinate");
        coordinate = coordinateRef(r, j, cn, a.field("coordinate"));
        if (j.motion[static_cast<std::size_t>(coordinate)] != MotionType::Rotational)
            src.fail(cn, a.field("coordinate"),
                     std::string("a ") + what + " point follows an angle; coordinate " + std::to_string(coordinate) +
                         " of '" + jointName + "' is translational");
    }
    return joint;
}

/// moving: {joint, coordinate, x, y, z}: each component a number [m] or {angles_deg, values} (a
/// natural cubic spline of the angle through those knots, values in m).
void readMoving(const Reader& r, const YAML::Node& n, const std::string& field, PathPoint& pt) {
    const Source& src = r.src;
    MapReader a(src, n, field);
    pt.movingJoint = readAngleRef(r, a, "moving", pt.movingCoordinate);
    const char* keys[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        const YAML::Node fn = a.need(keys[k]);
        const std::string ff = a.field(keys[k]);
        if (!fn.IsMap()) {
            const double v = number(src, fn, ff);
            pt.locationFunctions[k] = TimeFunction::constant(v);
            pt.location[k] = v;
            continue;
        }
        MapReader sp(src, fn, ff);
        const YAML::Node an = sp.need("angles_deg"), vn = sp.need("values");
        std::vector<double> angles = numberList(src, an, sp.field("angles_deg"));
        const std::vector<double> values = numberList(src, vn, sp.field("values"));
        sp.finish();
        if (angles.size() != values.size())
            src.fail(vn, sp.field("values"),
                     "expected one value per angle: " + std::to_string(angles.size()) + " angles, " +
                         std::to_string(values.size()) + " values");
        for (double& x : angles) x *= kDeg;
        try {
            pt.locationFunctions[k] = TimeFunction::spline(angles, values);
        } catch (const std::invalid_argument& e) {
            src.fail(an, sp.field("angles_deg"), e.what());
        }
        pt.location[k] = pt.locationFunctions[k].value(0.0);
    }
    a.finish();
}

/// active_when: {joint, coordinate, range_deg}: a tree joint's revolute or universal angle.
void readCondition(const Reader& r, const YAML::Node& n, const std::string& field, PathPoint& pt) {
    const Source& src = r.src;
    MapReader a(src, n, field);
    pt.conditionJoint = readAngleRef(r, a, "conditional", pt.conditionCoordinate);
    const YAML::Node rn = a.need("range_deg");
    const std::vector<double> v = numberList(src, rn, a.field("range_deg"));
    if (v.size() != 2 || !(v[0] < v[1])) src.fail(rn, a.field("range_deg"), "expected [lo, hi] with lo < hi [deg]");
    pt.activeLo = v[0] * kDeg;
    pt.activeHi = v[1] * kDeg;
    a.finish();
}

/// path: >= 2 points {body, location[, active_when]}, no two consecutive fixed points coinciding
/// on one body.
void readPath(const Reader& r, MapReader& m, Muscle& mu) {
    const Source& src = r.src;
    const YAML::Node pn = m.need("path");
    r.sequence(pn, m.field("path"), false);
    if (pn.size() < 2)
        src.fail(pn, m.field("path"),
                 "a path needs at least 2 points (origin and insertion), got " + std::to_string(pn.size()));
    for (std::size_t k = 0; k < pn.size(); ++k) {
        const std::string pp = item(m.field("path"), k);
        MapReader q(src, pn[k], pp);
        PathPoint pt;
        pt.bodyIndex = r.bodyRef(q.need("body"), q.field("body"), true);
        pt.body = pt.bodyIndex == kGround ? "ground" : r.model.bodies[pt.bodyIndex].name;
        if (q.has("moving")) {
            if (q.has("location"))
                src.fail(q.get("location"), q.field("location"),
                         "a moving point's location is given by `moving` (its functions of the angle)");
            readMoving(r, q.get("moving"), q.field("moving"), pt);
        } else {
            pt.location =
                location(src, q.need("location"), q.field("location"), r.bodyPtr(pt.bodyIndex), &pt.pointName);
        }
        if (q.has("active_when")) {
            if (k == 0 || k + 1 == pn.size())
                src.fail(q.get("active_when"), q.field("active_when"),
                         "the origin and the insertion are always part of the path (only via points may be "
                         "conditional)");
            if (q.has("moving"))
                src.fail(q.get("active_when"), q.field("active_when"), "a point is either conditional or moving");
            readCondition(r, q.get("active_when"), q.field("active_when"), pt);
        }
        q.finish();
        if (!mu.path.empty() && !pt.isConditional() && !mu.path.back().isConditional() && !pt.isMoving() &&
            !mu.path.back().isMoving() && mu.path.back().bodyIndex == pt.bodyIndex &&
            norm(minus(mu.path.back().location, pt.location)) < 1e-12)
            src.fail(pn[k], pp,
                     "coincides with the previous path point (a zero-length segment has no "
                     "direction)");
        mu.path.push_back(pt);
    }
}

/// fatigue: {preset: NAME} (default `paper`) with optional overrides, or explicit {F, R, LD, LR}.
void readFatigue(const Source& src, MapReader& m, Muscle& mu) {
    const std::string& who = mu.parameters.name;
    mu.fatiguePreset = "paper";
    mu.fatigue = fatiguePreset("paper");
    if (m.has("fatigue")) {
        MapReader f(src, m.get("fatigue"), m.field("fatigue"));
        if (f.has("preset")) {
            const YAML::Node pr = f.get("preset");
            mu.fatiguePreset = text(src, pr, f.field("preset"));
            try {
                mu.fatigue = fatiguePreset(mu.fatiguePreset);
            } catch (const std::invalid_argument& e) {
                src.fail(pr, f.field("preset"), e.what());
            }
        } else {
            mu.fatiguePreset.clear();
            mu.fatigue = FatigueParameters{};
            f.need("F");
            f.need("R");
        }
        auto rate = [&](const char* key, double FatigueParameters::*member) {
            if (!f.has(key)) return;
            const YAML::Node v = f.get(key);
            const double x = number(src, v, f.field(key));
            FatigueParameters probe;
            probe.*member = x;
            try {
                FatigueModel check(probe, who);
            } catch (const std::invalid_argument& e) {
                src.fail(v, f.field(key), e.what());
            }
            mu.fatigue.*member = x;
        };
        rate("F", &FatigueParameters::F);
        rate("R", &FatigueParameters::R);
        rate("LD", &FatigueParameters::LD);
        rate("LR", &FatigueParameters::LR);
        rate("r", &FatigueParameters::r);
        f.finish();
    }
    try {
        FatigueModel check(mu.fatigue, who);
    } catch (const std::invalid_argument& e) {
        src.fail(m.line(), m.field("fatigue"), e.what());
    }
}

/// initial_state: {MA, MR, MF}, a valid fatigue state.
void readInitialState(const Source& src, MapReader& m, Muscle& mu) {
    const YAML::Node sn = m.get("initial_state");
    MapReader s(src, sn, m.field("initial_state"));
    mu.initialState.MA = number(src, s.need("MA"), s.field("MA"));
    mu.initialState.MR = number(src, s.need("MR"), s.field("MR"));
    mu.initialState.MF = number(src, s.need("MF"), s.field("MF"));
    s.finish();
    try {
        FatigueModel::validateState(mu.initialState, mu.parameters.name);
    } catch (const std::invalid_argument& e) {
        src.fail(sn, m.field("initial_state"), e.what());
    }
}

}  // namespace

void readMuscles(Reader& r, const YAML::Node& n) {
    const Source& src = r.src;
    r.sequence(n, "muscles", false);
    for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string path = item("muscles", i);
        MapReader m(src, n[i], path);
        Muscle mu;
        mu.line = m.line();
        MuscleParameters& p = mu.parameters;
        p.name = name(src, m.need("name"), m.field("name"));
        if (r.model.findMuscle(p.name) >= 0)
            src.fail(m.get("name"), m.field("name"), "duplicate muscle name '" + p.name + "'");
        readHillParameters(src, m, p);
        mu.tendonSlackLine = m.has("tendon_slack_length") ? lineOf(m.get("tendon_slack_length")) : mu.line;
        readPath(r, m, mu);
        if (m.has("wraps")) readMuscleWraps(r, m.get("wraps"), m.field("wraps"), mu);
        readFatigue(src, m, mu);
        if (m.has("initial_state")) readInitialState(src, m, mu);
        if (m.has("activation")) {
            const YAML::Node an = m.get("activation");
            mu.activation = readTimeFunction(r, an, m.field("activation"), kPlain);
            checkActivationInUnitRange(r, mu.activation, an, m.field("activation"));
        }
        if (m.has("min_control")) mu.minControl = number(src, m.get("min_control"), m.field("min_control"));
        if (m.has("max_control")) mu.maxControl = number(src, m.get("max_control"), m.field("max_control"));
        if (!(mu.minControl >= 0 && mu.minControl <= mu.maxControl && mu.maxControl <= 1))
            src.fail(m.has("min_control") ? m.get("min_control") : m.get("max_control"),
                     m.field(m.has("min_control") ? "min_control" : "max_control"),
                     "needs 0 <= min_control <= max_control <= 1");
        m.finish();
        r.model.muscles.push_back(std::move(mu));
    }
}

}  // namespace fsim::model::reader
