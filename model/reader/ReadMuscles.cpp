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
/// FmaxMuscleStrain, Af, Flen} (OpenSim's Thelen2003Muscle property names), each overriding the set.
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
    constant("KshapeActive", &HillCurveConstants::activeShape);
    constant("KshapePassive", &HillCurveConstants::passiveShape);
    constant("FmaxMuscleStrain", &HillCurveConstants::passiveStrainAtF0);
    constant("Af", &HillCurveConstants::af);
    constant("Flen", &HillCurveConstants::flen);
    k.finish();
    const bool same = out.activeShape == base.activeShape && out.passiveShape == base.passiveShape &&
                      out.passiveStrainAtF0 == base.passiveStrainAtF0 && out.af == base.af && out.flen == base.flen;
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

/// path: >= 2 points {body, location}, no two consecutive points coinciding on one body.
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
        pt.location = location(src, q.need("location"), q.field("location"), r.bodyPtr(pt.bodyIndex), &pt.pointName);
        q.finish();
        if (!mu.path.empty() && mu.path.back().bodyIndex == pt.bodyIndex &&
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
        readFatigue(src, m, mu);
        if (m.has("initial_state")) readInitialState(src, m, mu);
        if (m.has("activation")) {
            const YAML::Node an = m.get("activation");
            mu.activation = readTimeFunction(r, an, m.field("activation"), kPlain);
            checkActivationInUnitRange(r, mu.activation, an, m.field("activation"));
        }
        m.finish();
        r.model.muscles.push_back(std::move(mu));
    }
}

}  // namespace fsim::model::reader
