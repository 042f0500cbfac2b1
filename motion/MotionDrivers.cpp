#include "motion/MotionDrivers.h"

#include "motion/QuinticSpline.h"
#include "motion/SmoothingSpline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

namespace fsim::motion {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

std::string coordinateText(const model::ModelDescription& d, int joint, int coordinate) {
    const model::Joint& j = d.joints[static_cast<std::size_t>(joint)];
    return j.coordinateCount() == 1 ? j.name : j.name + "[" + std::to_string(coordinate) + "]";
}

bool spannedByMuscle(const model::ModelDescription& d, int joint) {
    for (const model::Muscle& mu : d.muscles)
        for (std::size_t k = 0; k + 1 < mu.path.size(); ++k) {
            const std::vector<int> js = d.treePathJoints(mu.path[k].bodyIndex, mu.path[k + 1].bodyIndex);
            if (std::find(js.begin(), js.end(), joint) != js.end()) return true;
        }
    return false;
}

/// The coordinate name a column label gives: the label itself, or COORDINATE of a 4.x state path
/// /.../COORDINATE/value; `speed` is set for a /.../COORDINATE/speed path.
std::string columnCoordinate(const std::string& label, bool& speed) {
    speed = false;
    if (label.empty() || label[0] != '/') return label;
    std::vector<std::string> parts;
    std::size_t a = 1;
    while (a <= label.size()) {
        const std::size_t b = label.find('/', a);
        parts.push_back(label.substr(a, b == std::string::npos ? std::string::npos : b - a));
        if (b == std::string::npos) break;
        a = b + 1;
    }
    if (parts.size() >= 2 && parts.back() == "value") return parts[parts.size() - 2];
    if (parts.size() >= 2 && parts.back() == "speed") {
        speed = true;
        return parts[parts.size() - 2];
    }
    return label;
}
}  // namespace

MotionDrivers applyMotion(model::ModelDescription& desc, const MotionTable& table,
                          const std::vector<CoordinateName>& names, const MotionDriverOptions& options) {
    MotionDrivers out;
    const std::string where = table.source + ":" + std::to_string(table.labelLine) + ": ";
    std::map<std::string, std::pair<int, int>> byName;
    for (const CoordinateName& n : names) byName.emplace(n.name, std::make_pair(n.joint, n.coordinate));
    std::map<std::pair<int, int>, int> columnOf;  // coordinate -> column
    std::vector<std::string> unmatched;
    for (std::size_t c = 0; c < table.labels.size(); ++c) {
        bool speed = false;
        const std::string name = columnCoordinate(table.labels[c], speed);
        const auto it = byName.find(name);
        if (speed && it != byName.end()) {
            out.ignoredColumns.push_back(table.labels[c]);
            continue;
        }
        if (it == byName.end()) {
            const std::string& l = table.labels[c];
            const std::size_t n = l.size();
            const bool marker =
                n > 3 && l.compare(n - 3, 2, "_t") == 0 && (l[n - 1] == 'x' || l[n - 1] == 'y' || l[n - 1] == 'z') &&
                std::find(options.markers.begin(), options.markers.end(), l.substr(0, n - 3)) != options.markers.end();
            (marker ? out.markerColumns : unmatched).push_back(l);
            continue;
        }
        const auto [prev, fresh] = columnOf.emplace(it->second, static_cast<int>(c));
        if (!fresh)
            throw MotionError(where + "columns '" + table.labels[static_cast<std::size_t>(prev->second)] + "' and '" +
                              table.labels[c] + "' both give coordinate " +
                              coordinateText(desc, it->second.first, it->second.second));
    }
    std::string known;
    for (const CoordinateName& n : names) known += (known.empty() ? "" : ", ") + n.name;
    if (!unmatched.empty() && !options.ignoreUnmatchedColumns) {
        std::string list;
        for (const std::string& u : unmatched) list += (list.empty() ? "'" : ", '") + u + "'";
        throw MotionError(where + "column" + (unmatched.size() > 1 ? "s " : " ") + list + " name" +
                          (unmatched.size() > 1 ? "" : "s") + " no coordinate of model '" + desc.name +
                          "' (its coordinates: " + known +
                          "); leave such columns out of the file or ignore them explicitly");
    }
    out.ignoredColumns.insert(out.ignoredColumns.end(), unmatched.begin(), unmatched.end());
    if (columnOf.empty())
        throw MotionError(where + "no column names a coordinate of model '" + desc.name +
                          "' (its coordinates: " + known + ")");

    out.motion = processMotion(table, options.processing);
    const MotionTable& t = out.motion.table;
    const double toRad = table.inDegrees ? kPi / 180.0 : 1.0;
    std::vector<model::Driver> drivers;
    for (std::size_t j = 0; j < desc.joints.size(); ++j) {
        const model::Joint& joint = desc.joints[j];
        const int nq = joint.coordinateCount();
        for (int k = 0; k < nq; ++k) {
            model::Driver d;
            bool had = false;
            for (const model::Driver& old : desc.drivers)
                if (old.jointIndex == static_cast<int>(j) && old.coordinate == k) d = old, had = true;
            if (!had) {
                d.name = nq == 1 ? joint.name : joint.name + "_" + std::to_string(k);
                d.joint = joint.name;
                d.jointIndex = static_cast<int>(j);
                d.coordinate = k;
                d.spannedByMuscle = spannedByMuscle(desc, static_cast<int>(j));
                d.boundedEffort = d.spannedByMuscle;
                d.eps = 1e-3;
                d.line = 0;
            }
            const auto col = columnOf.find({static_cast<int>(j), k});
            if (col == columnOf.end()) {
                const double q0 = k < static_cast<int>(joint.initialAngles.size()) ? joint.initialAngles[k] : 0.0;
                d.angle = core::TimeFunction::constant(q0);
                out.heldAtDefault.push_back(coordinateText(desc, static_cast<int>(j), k));
            } else {
                const std::vector<double>& v = t.columns[static_cast<std::size_t>(col->second)];
                try {
                    const std::vector<double> knots =
                        options.processing.gcvSmoothing ? smoothQuinticGcv(t.time, v).fitted : v;
                    // A translational coordinate (a planar or custom joint's) is in metres whatever the
                    // file says of its angles.
                    const bool rotational = k >= static_cast<int>(joint.motion.size()) ||
                                            joint.motion[static_cast<std::size_t>(k)] == model::MotionType::Rotational;
                    d.angle = QuinticSpline(t.time, knots).toTimeFunction(rotational ? toRad : 1.0);
                } catch (const std::invalid_argument& e) {
                    throw MotionError(where + table.labels[static_cast<std::size_t>(col->second)] + ": " + e.what());
                }
                out.matched.push_back(table.labels[static_cast<std::size_t>(col->second)] + " -> " +
                                      coordinateText(desc, static_cast<int>(j), k));
            }
            drivers.push_back(std::move(d));
        }
    }
    desc.drivers = std::move(drivers);
    const auto [first, last] = frameRange(t.time, out.motion.dataStart, out.motion.dataEnd);
    out.frameTimes.assign(t.time.begin() + static_cast<long>(first), t.time.begin() + static_cast<long>(last) + 1);
    return out;
}

void checkMotionCovers(const MotionDrivers& m, double t0, double t1) {
    const double a = m.motion.dataStart, b = m.motion.dataEnd;
    if (t0 < a - 1e-9 || t1 > b + 1e-9)
        throw MotionError(m.motion.table.source + ": the motion covers " + num(a) + " s to " + num(b) +
                          " s, but the analysis runs from " + num(t0) + " s to " + num(t1) +
                          " s; choose a span inside the motion (e.g. --duration " + num(b - t0) + ")");
}

}  // namespace fsim::motion
