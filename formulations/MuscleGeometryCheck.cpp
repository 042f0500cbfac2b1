#include "formulations/MuscleGeometryCheck.h"

#include "formulations/natural/NaturalFormulation.h"
#include "model/ModelLoader.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsim::formulations {

namespace {

/// The check on the lengths `length(m)` of the formulation placed on the drivers' motion.
void checkSlack(Formulation& formulation, const model::ModelDescription& desc, int samples,
                const std::function<double(int)>& length) {
    const std::size_t nMuscles = desc.muscles.size();
    if (nMuscles == 0) return;
    const double t0 = desc.analysis.startTime, t1 = desc.analysis.endTime;
    const int n = std::max(samples, 2);
    std::vector<double> shortest(nMuscles, std::numeric_limits<double>::infinity());
    std::vector<double> whenShortest(nMuscles, t0);
    for (int k = 0; k < n; ++k) {
        const double t = k + 1 == n ? t1 : t0 + (t1 - t0) * k / (n - 1);
        formulation.setDrivenState(t);
        for (std::size_t m = 0; m < nMuscles; ++m) {
            const double lMT = length(static_cast<int>(m));
            if (lMT < shortest[m]) {
                shortest[m] = lMT;
                whenShortest[m] = t;
            }
        }
    }
    formulation.setDrivenState(t0);
    for (std::size_t m = 0; m < nMuscles; ++m) {
        const model::Muscle& mu = desc.muscles[m];
        const double ls = mu.parameters.tendonSlackLength;
        if (shortest[m] - ls > 0.0) continue;
        std::ostringstream msg;
        msg.precision(6);
        msg << "muscle '" << mu.parameters.name << "': tendon slack length " << ls
            << " m is not shorter than its muscle-tendon length " << shortest[m]
            << " m (the shortest on the drivers' motion, at t = " << whenShortest[m]
            << " s), so the fibre would have no length (l_MT - l_s = " << shortest[m] - ls
            << " m); the tendon slack length must be below " << shortest[m] << " m";
        throw model::ModelError(desc.sourceName, mu.tendonSlackLine > 0 ? mu.tendonSlackLine : mu.line,
                                "muscles[" + std::to_string(m) + "].tendon_slack_length", msg.str());
    }
}

}  // namespace

void checkTendonSlackLengths(Formulation& formulation, int samples) {
    checkSlack(formulation, formulation.description(), samples, [&](int m) { return formulation.calcMuscleLength(m); });
}

void checkStraightPathSlackLengths(Formulation& skeleton, const model::ModelDescription& desc, int samples) {
    checkSlack(skeleton, desc, samples, [&](int m) {
        const auto& path = desc.muscles[static_cast<std::size_t>(m)].path;
        double L = 0;
        for (std::size_t k = 0; k + 1 < path.size(); ++k) {
            const Vec3 a = skeleton.calcPointLocation(path[k].bodyIndex, path[k].location);
            const Vec3 b = skeleton.calcPointLocation(path[k + 1].bodyIndex, path[k + 1].location);
            L += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                           (a[2] - b[2]) * (a[2] - b[2]));
        }
        return L;
    });
}

std::unique_ptr<Formulation> makeCheckedSimbodyFormulation(const model::ModelDescription& desc) {
    try {
        std::unique_ptr<Formulation> f = makeSimbodyFormulation(desc);
        checkTendonSlackLengths(*f);
        return f;
    } catch (const std::invalid_argument&) {
        // The plugin refuses a muscle without fibre length when the system is realised, without the
        // model file's line: measure the straight paths on the skeleton (no longer than any path
        // through the same points) and report the muscle with its file, line and field.
        model::ModelDescription skeleton = desc;
        skeleton.muscles.clear();
        std::unique_ptr<Formulation> s = makeSimbodyFormulation(skeleton);
        checkStraightPathSlackLengths(*s, desc, 201);
        throw;
    }
}

void checkMuscleGeometry(const model::ModelDescription& desc) {
    if (desc.muscles.empty()) return;
    std::unique_ptr<Formulation> f;
    try {
        f = makeNaturalFormulation(desc);
    } catch (const NotSupported&) {  // a model only the Simbody formulation expresses
        makeCheckedSimbodyFormulation(desc);
        return;
    }
    checkTendonSlackLengths(*f);
}

}  // namespace fsim::formulations
