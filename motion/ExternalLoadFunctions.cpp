#include "motion/ExternalLoadFunctions.h"

#include "motion/Processing.h"

#include <stdexcept>
#include <string>

namespace fsim::motion {

std::vector<model::ExternalLoad> toExternalLoads(const ExternalLoads& loads, const model::ModelDescription& desc,
                                                 const ExternalLoadOptions& options) {
    std::vector<std::string> bodies;
    for (const model::Body& b : desc.bodies) bodies.push_back(b.name);
    checkBodies(loads, bodies);

    const MotionTable* table = &loads.data;
    ProcessedMotion processed;
    if (options.lowpassHz) {
        ProcessingOptions po;
        po.lowpassHz = options.lowpassHz;
        processed = processMotion(loads.data, po);
        table = &processed.table;
    }
    const auto functions = [&](const std::array<int, 3>& cols) {
        std::array<core::TimeFunction, 3> f;
        for (int k = 0; k < 3; ++k)
            f[static_cast<std::size_t>(k)] =
                core::TimeFunction::spline(table->time, table->columns[static_cast<std::size_t>(cols[k])]);
        return f;
    };

    std::vector<model::ExternalLoad> out;
    for (const ExternalForce& e : loads.forces) {
        if (!e.appliesForce) continue;
        const std::string where =
            loads.source + ":" + std::to_string(e.line) + ": <ExternalForce name=\"" + e.name + "\">: ";
        model::ExternalLoad l;
        l.name = e.name;
        l.body = e.appliedToBody;
        l.bodyIndex = desc.findBody(e.appliedToBody);
        if (l.bodyIndex < 0) throw MotionError(where + "applied_to_body 'ground': a load must act on a body");
        l.forceFrame = desc.findBody(e.forceExpressedIn);
        l.pointFrame = desc.findBody(e.pointExpressedIn);
        l.hasForce = e.hasForce();
        l.hasTorque = e.hasTorque();
        try {
            if (l.hasForce) l.force = functions(e.forceColumns);
            if (e.hasPoint()) {
                l.point = functions(e.pointColumns);
            } else if (l.hasForce) {
                // Without a point identifier OpenSim applies the force at the body's origin.
                l.pointFrame = l.bodyIndex;
            }
            if (l.hasTorque) l.torque = functions(e.torqueColumns);
        } catch (const std::invalid_argument& x) {
            throw MotionError(where + loads.dataFile + ": " + x.what());
        }
        l.source = loads.source;
        l.line = e.line;
        out.push_back(std::move(l));
    }
    return out;
}

std::size_t applyExternalLoads(model::ModelDescription& desc, const std::string& path,
                               const ExternalLoadOptions& options) {
    std::vector<model::ExternalLoad> loads = toExternalLoads(readExternalLoads(path), desc, options);
    for (model::ExternalLoad& l : loads) desc.externalLoads.push_back(std::move(l));
    return loads.size();
}

}  // namespace fsim::motion
