#include "formulations/MuscleGeometryCheck.h"

#include "formulations/natural/NaturalFormulation.h"
#include "model/ModelLoader.h"

#include <algorithm>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace fsim::formulations {

void checkTendonSlackLengths(Formulation& formulation, int samples) {
    const model::ModelDescription& desc = formulation.description();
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
            const double lMT = formulation.calcMuscleLength(static_cast<int>(m));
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

void checkMuscleGeometry(const model::ModelDescription& desc) {
    if (desc.muscles.empty()) return;
    std::unique_ptr<Formulation> f;
    try {
        f = makeNaturalFormulation(desc);
    } catch (const NotSupported&) {  // a model only the Simbody formulation expresses
        f = makeSimbodyFormulation(desc);
    }
    checkTendonSlackLengths(*f);
}

}  // namespace fsim::formulations
