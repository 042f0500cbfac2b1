// The gait2354 part of the opensim_ida case of bench_formulations: OpenSim's gait2354 walking with
// its ground reactions, OpenSim's static-optimization conventions, the overlay's pelvis residuals
// and joint reserves, fatigue evolving; the reference loop against the fastest method.
#include "bench/formulations/BenchSupport.h"
#include "formulations/Formulation.h"
#include "motion/ExternalLoadFunctions.h"
#include "motion/MotionDrivers.h"
#include "motion/MotionFile.h"
#include "opensim/OsimForceSet.h"
#include "opensim/OsimOverlay.h"
#include "opensim/OsimReader.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace fsim::bench {

json opensimGaitCase(const std::string& overlayPath, double frameRate, const CaseOptions& co) {
    const opensim::OverlayModel overlay = opensim::loadOverlayFile(overlayPath);
    if (!overlay.motion || !overlay.externalLoads || !overlay.staticOptimization ||
        overlay.staticOptimization->actuatorsFile.empty())
        throw std::runtime_error(overlayPath +
                                 ": the gait case needs `motion:`, `external_loads:` and `static_optimization:` with "
                                 "an actuators file");
    model::ModelDescription desc = overlay.description;
    std::vector<motion::CoordinateName> names;
    for (const opensim::Joint& j : opensim::readOsimFile(overlay.osimFile).joints) {
        const int idx = desc.findJoint(j.name);
        if (idx < 0) continue;
        const int nq = desc.joints[static_cast<std::size_t>(idx)].coordinateCount();
        for (std::size_t k = 0; k < j.coordinates.size() && static_cast<int>(k) < nq; ++k)
            names.push_back({j.coordinates[k], idx, static_cast<int>(k)});
    }
    motion::MotionDriverOptions o;
    o.processing.lowpassHz = overlay.motion->lowpassHz;
    o.ignoreUnmatchedColumns = overlay.motion->ignoreUnmatchedColumns;
    motion::applyMotion(desc, motion::readMotionFile(overlay.motion->file), names, o);
    motion::ExternalLoadOptions lo;
    lo.lowpassHz = overlay.externalLoads->lowpassHz;
    motion::applyExternalLoads(desc, overlay.externalLoads->file, lo);
    const opensim::ForceSetFile set = opensim::readForceSetFile(overlay.staticOptimization->actuatorsFile);
    for (const opensim::CoordinateActuator& a : set.actuators) {
        model::CoordinateActuator m;
        for (const motion::CoordinateName& n : names)
            if (n.name == a.coordinate) m.jointIndex = n.joint, m.coordinate = n.coordinate;
        if (m.jointIndex < 0) throw std::runtime_error(set.file + ": no coordinate '" + a.coordinate + "'");
        m.name = a.name;
        m.optimalForce = a.optimalForce;
        m.minControl = a.minControl;
        m.maxControl = a.maxControl;
        desc.actuators.push_back(m);
    }
    desc.analysis.frameRate = frameRate;

    CaseOptions simbodyOnly = co;
    simbodyOnly.formulations.clear();
    std::string naturalStatus = "not asked for";
    for (const std::string& f : co.formulations) {
        if (f != "natural") {
            simbodyOnly.formulations.push_back(f);
            continue;
        }
        try {
            formulations::makeFormulation(desc, "natural");
            simbodyOnly.formulations.push_back(f);
            naturalStatus = "run";
        } catch (const std::exception& e) {
            naturalStatus = std::string("refused: ") + e.what();
        }
    }
    json j = idaCaseOn(fmtDouble("OpenSim gait2354, GRF and reserves, %g Hz", frameRate), desc, overlayPath,
                       simbodyOnly, /*toFailure=*/false, [&](formulations::IdaOptions& opt) {
                           // Ipopt to 1e-11: near a bound whose multiplier is small (a flexor at
                           // activation ~0 while reserves share the knee) the interior point leaves
                           // a ~ mu / z ~ 1e-5 at the default 1e-9, which the reference loop keeps
                           // where the polish does not verify; the fastest method's active set gives 0.
                           opt.solver.tolerance = 1e-11;
                           if (overlay.staticOptimization->opensim) opt.opensimStaticOptimization = true;
                           if (overlay.staticOptimization->activationExponent)
                               opt.activationExponent = *overlay.staticOptimization->activationExponent;
                       });
    j["natural_status"] = naturalStatus;
    j["frame_rate_hz"] = frameRate;
    j["actuators"] = desc.actuators.size();
    j["window_s"] = {desc.analysis.startTime, desc.analysis.endTime};
    return j;
}

}  // namespace fsim::bench
