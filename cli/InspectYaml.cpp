// `fatiguesim inspect MODEL.yaml [--json]`: a project model file as loaded, with each muscle's path
// length and moment arms from a formulation placed at the initial angles.
#include "cli/Inspect.h"
#include "cli/ModelSupport.h"
#include "formulations/FormulationFactory.h"
#include "io/UsageError.h"
#include "opensim/OsimOverlay.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fsim::cli {

namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / 3.14159265358979323846;

std::string vec(const model::Vec3& v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v[0], v[1], v[2]); }

std::string bodyName(const model::ModelDescription& d, int i) {
    return i == model::kGround ? "ground" : d.bodies[i].name;
}

struct Pose {
    std::vector<formulations::CoordinateRef> layout;
    std::vector<double> q;
    std::vector<double> length;                  ///< per muscle, m
    std::vector<std::vector<double>> momentArm;  ///< [muscle][coordinate], m
};

Pose calcPose(const model::ModelDescription& d, const std::string& formulation) {
    Pose p;
    p.layout = formulations::coordinateLayout(d);
    for (const auto& c : p.layout) p.q.push_back(d.joints[c.joint].initialAngles[c.coordinate]);
    auto f = formulations::makeFormulation(d, formulation);
    f->setState(d.analysis.startTime, p.q, std::vector<double>(p.q.size(), 0.0));
    for (size_t m = 0; m < d.muscles.size(); ++m) {
        p.length.push_back(f->calcMuscleLength(static_cast<int>(m)));
        p.momentArm.emplace_back();
        for (size_t c = 0; c < p.layout.size(); ++c)
            p.momentArm.back().push_back(f->calcMomentArm(static_cast<int>(m), static_cast<int>(c)));
    }
    return p;
}

/// deg for a rotational coordinate, m for a translational one.
std::string rangeText(const std::optional<model::CoordinateRange>& r, bool linear) {
    const double k = linear ? 1.0 : kDeg;
    return r ? fmt::format("range [{:.4g}, {:.4g}] {}", r->lo * k, r->hi * k, linear ? "m" : "deg") : "no range";
}

json toJson(const model::ModelDescription& d, const Pose& p, const std::string& formulation) {
    json j = {{"model", d.name}, {"file", d.sourceName}, {"gravity_m_per_s2", d.gravity}};
    for (const auto& b : d.bodies)
        j["bodies"].push_back({{"name", b.name},
                               {"mass_kg", b.mass},
                               {"mass_center_m", b.centerOfMass},
                               {"inertia_kg_m2", b.inertia},
                               {"line", b.line}});
    for (const auto& jt : d.joints)
        j["joints"].push_back({{"name", jt.name},
                               {"type", jt.typeName()},
                               {"parent", jt.parent},
                               {"child", jt.child},
                               {"line", jt.line}});
    for (size_t c = 0; c < p.layout.size(); ++c) {
        const auto& r = d.joints[p.layout[c].joint].ranges[p.layout[c].coordinate];
        const bool linear =
            d.joints[p.layout[c].joint].motion[p.layout[c].coordinate] == model::MotionType::Translational;
        const char* unit = linear ? "m" : "rad";  // a translational coordinate's values are lengths
        json x = {{"name", p.layout[c].label},
                  {"joint", d.joints[p.layout[c].joint].name},
                  {"motion", linear ? "translational" : "rotational"},
                  {std::string("initial_") + unit, p.q[c]}};
        x[std::string("range_") + unit] = r ? json::array({r->lo, r->hi}) : json(nullptr);
        j["coordinates"].push_back(x);
    }
    for (size_t m = 0; m < d.muscles.size(); ++m) {
        const auto& mu = d.muscles[m];
        const auto& mp = mu.parameters;
        json x = {{"name", mp.name},
                  {"F0_N", mp.maxIsometricForce},
                  {"l_opt_m", mp.optimalFiberLength},
                  {"l_s_m", mp.tendonSlackLength},
                  {"pennation_at_optimal_rad", mp.pennationAngleAtOptimal},
                  {"curve_set", mp.curves.name},
                  {"line", mu.line}};
        x["fatigue"] = {{"F_per_s", mu.fatigue.F},
                        {"R_per_s", mu.fatigue.R},
                        {"LD_per_s", mu.fatigue.LD},
                        {"LR_per_s", mu.fatigue.LR},
                        {"preset", mu.fatiguePreset}};
        x["initial_state"] = {{"MA", mu.initialState.MA}, {"MR", mu.initialState.MR}, {"MF", mu.initialState.MF}};
        for (const auto& pt : mu.path) {
            json jp = {{"body", pt.body}, {"location_m", pt.location}, {"point", pt.pointName}};
            if (pt.isConditional())
                jp["active_when"] = {{"joint", d.joints[static_cast<std::size_t>(pt.conditionJoint)].name},
                                     {"coordinate", pt.conditionCoordinate},
                                     {"range_deg", {pt.activeLo * kDeg, pt.activeHi * kDeg}}};
            x["path"]["points"].push_back(jp);
        }
        x["path"]["wraps"] = json::array();
        for (const auto& w : mu.wraps) {
            const model::WrapObject& o = d.wrapObjects[static_cast<std::size_t>(w.objectIndex)];
            x["path"]["wraps"].push_back({{"wrap_object", o.name},
                                          {"type", model::toString(o.type)},
                                          {"body", o.body},
                                          {"range", {w.rangeBegin, w.rangeEnd}}});
        }
        json arms = json::object();
        for (size_t c = 0; c < p.layout.size(); ++c)
            if (std::abs(p.momentArm[m][c]) > 1e-9) arms[p.layout[c].label] = p.momentArm[m][c];
        x["default_pose"] = {{"muscle_tendon_length_m", p.length[m]}, {"moment_arms", arms}};
        j["muscles"].push_back(x);
    }
    j["default_pose"] = {{"formulation", formulation}, {"moment_arm_units", "m per rad"}};
    return j;
}

void printText(const model::ModelDescription& d, const Pose& p, const std::string& formulation) {
    fmt::print("model {} ({}), gravity {} m/s^2\n", d.name, d.sourceName, vec(d.gravity));
    fmt::print("\nbodies ({}):\n", d.bodies.size());
    for (const auto& b : d.bodies)
        fmt::print("  {:<22} mass {:.6g} kg, mass centre {} m\n", b.name, b.mass, vec(b.centerOfMass));
    fmt::print("\njoints ({}):\n", d.joints.size());
    for (const auto& j : d.joints)
        fmt::print("  {:<22} {:<10} {} -> {}\n", j.name, j.typeName(), bodyName(d, j.parentIndex),
                   bodyName(d, j.childIndex));
    fmt::print("\ncoordinates ({}):\n", p.layout.size());
    for (size_t c = 0; c < p.layout.size(); ++c) {
        const model::Joint& j = d.joints[p.layout[c].joint];
        const bool linear = j.motion[p.layout[c].coordinate] == model::MotionType::Translational;
        fmt::print("  {:<22} initial {:.4g} {}, {}\n", p.layout[c].label, p.q[c] * (linear ? 1.0 : kDeg),
                   linear ? "m" : "deg", rangeText(j.ranges[p.layout[c].coordinate], linear));
    }
    fmt::print("\nmuscles ({}):\n", d.muscles.size());
    for (size_t m = 0; m < d.muscles.size(); ++m) {
        const auto& mp = d.muscles[m].parameters;
        fmt::print("  {:<22} F0 {:.6g} N, l_opt {:.4g} m, l_s {:.4g} m, pennation {:.4g} deg, curves {}\n", mp.name,
                   mp.maxIsometricForce, mp.optimalFiberLength, mp.tendonSlackLength,
                   mp.pennationAngleAtOptimal * 180.0 / 3.14159265358979323846, mp.curves.name);
        const auto& mu = d.muscles[m];
        fmt::print(
            "      fatigue: F {:.6g}, R {:.6g}, L_D {:.6g}, L_R {:.6g} per s{}; initial (MA, MR, MF) ({:.4g}, {:.4g}, "
            "{:.4g})\n",
            mu.fatigue.F, mu.fatigue.R, mu.fatigue.LD, mu.fatigue.LR,
            mu.fatiguePreset.empty() ? "" : " (preset " + mu.fatiguePreset + ")", mu.initialState.MA,
            mu.initialState.MR, mu.initialState.MF);
        for (size_t i = 0; i < d.muscles[m].path.size(); ++i) {
            const model::PathPoint& pt = d.muscles[m].path[i];
            fmt::print("      point {}: on {} at {}{}\n", i + 1, pt.body, vec(pt.location),
                       pt.isConditional() ? fmt::format(" (while {} coordinate {} is in [{:.4g}, {:.4g}] deg)",
                                                        d.joints[static_cast<std::size_t>(pt.conditionJoint)].name,
                                                        pt.conditionCoordinate, pt.activeLo * kDeg, pt.activeHi * kDeg)
                                          : "");
        }
        for (const auto& w : d.muscles[m].wraps) {
            const model::WrapObject& o = d.wrapObjects[static_cast<std::size_t>(w.objectIndex)];
            fmt::print(
                "      wraps over {} ({} on {}{})\n", o.name, model::toString(o.type), o.body,
                w.rangeBegin < 0 && w.rangeEnd < 0 ? "" : fmt::format(", points {} to {}", w.rangeBegin, w.rangeEnd));
        }
        std::string arms;
        for (size_t c = 0; c < p.layout.size(); ++c)
            if (std::abs(p.momentArm[m][c]) > 1e-9)
                arms += fmt::format("{}{} {:.5f} m", arms.empty() ? "" : ", ", p.layout[c].label, p.momentArm[m][c]);
        fmt::print("      default pose: muscle-tendon length {:.5f} m; moment arms: {}\n", p.length[m],
                   arms.empty() ? "none" : arms);
    }
    fmt::print("\nlengths and moment arms from the {} formulation at the initial angles\n", formulation);
}

}  // namespace

int inspectYaml(const std::string& file, bool asJson) {
    const model::ModelDescription d = loadModelForCommand(file);
    // An overlay: what the mapping of its .osim left out (the description loaded without error, so
    // reading the overlay again cannot fail).
    std::vector<std::string> leftOut;
    std::string osim;
    {
        std::ifstream in(file);
        std::ostringstream text;
        text << in.rdbuf();
        if (opensim::isOverlay(text.str())) {
            const opensim::OverlayModel o = opensim::parseOverlay(text.str(), file);
            leftOut = o.leftOut;
            osim = o.osimFile;
        }
    }
    const std::string formulation = defaultFormulation(d);
    const Pose p = calcPose(d, formulation);
    if (asJson) {
        json j = toJson(d, p, formulation);
        if (!osim.empty()) j["osim"] = {{"file", osim}, {"left_out", leftOut}};
        std::cout << j.dump(2) << "\n";
    } else {
        printText(d, p, formulation);
        if (!osim.empty()) {
            fmt::print("\nfrom {}; left out of it ({}):\n", osim, leftOut.size());
            for (const std::string& s : leftOut) fmt::print("  {}\n", s);
        }
    }
    return io::kExitOk;
}

}  // namespace fsim::cli
