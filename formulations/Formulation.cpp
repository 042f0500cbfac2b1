#include "formulations/Formulation.h"

namespace fsim::formulations {

const char* toString(RunStatus s) {
    switch (s) {
        case RunStatus::Completed:
            return "completed";
        case RunStatus::Infeasible:
            return "infeasible";
        case RunStatus::Failed:
            return "failed";
    }
    return "unknown";
}

std::vector<CoordinateRef> coordinateLayout(const model::ModelDescription& desc) {
    std::vector<CoordinateRef> layout;
    for (int j = 0; j < static_cast<int>(desc.joints.size()); ++j) {
        const int n = desc.joints[j].coordinateCount();
        for (int c = 0; c < n; ++c) {
            CoordinateRef r;
            r.joint = j;
            r.coordinate = c;
            const model::Joint& J = desc.joints[j];
            r.label = static_cast<int>(J.coordinateNames.size()) == n ? J.coordinateNames[c]
                      : n == 1                                        ? J.name
                                                                      : J.name + "_" + std::to_string(c);
            layout.push_back(r);
        }
    }
    return layout;
}

int findCoordinate(const std::vector<CoordinateRef>& layout, int joint, int coordinate) {
    for (int k = 0; k < static_cast<int>(layout.size()); ++k)
        if (layout[k].joint == joint && layout[k].coordinate == coordinate) return k;
    return -1;
}

IdaOptions IdaOptions::fromAnalysis(const model::Analysis& a) {
    IdaOptions o;
    o.startTime = a.startTime;
    o.endTime = a.endTime;
    o.frameRate = a.frameRate;
    o.cost = a.cost;
    o.costPower = a.costPower;
    o.solver = a.solver;
    o.reactionPenalties = a.reactionPenalties;
    return o;
}

}  // namespace fsim::formulations
