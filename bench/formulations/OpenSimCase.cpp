// The opensim_ida case of bench_formulations: an OpenSim model (an overlay on an .osim) driven by
// its measured trial, repeated, with fatigue; the reference loop against the fastest method.
#include "bench/formulations/BenchSupport.h"
#include "formulations/Formulation.h"
#include "motion/MotionDrivers.h"
#include "motion/RepeatedMotion.h"
#include "opensim/OsimOverlay.h"
#include "opensim/OsimReader.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace fsim::bench {

json opensimIdaCase(const std::string& overlayPath, int repetitions, const CaseOptions& co) {
    const opensim::OverlayModel overlay = opensim::loadOverlayFile(overlayPath);
    if (!overlay.motion) throw std::runtime_error(overlayPath + ": the OpenSim case needs a `motion:` section");
    model::ModelDescription desc = overlay.description;
    // Columns match the .osim's coordinate names and the description's own labels (as `ida --motion`).
    std::vector<motion::CoordinateName> names;
    for (const opensim::Joint& j : opensim::readOsimFile(overlay.osimFile).joints) {
        const int idx = desc.findJoint(j.name);
        if (idx < 0) continue;
        const int nq = core::coordinateCount(desc.joints[static_cast<std::size_t>(idx)].type);
        for (std::size_t k = 0; k < j.coordinates.size() && static_cast<int>(k) < nq; ++k)
            names.push_back({j.coordinates[k], idx, static_cast<int>(k)});
    }
    for (const formulations::CoordinateRef& c : formulations::coordinateLayout(desc))
        names.push_back({c.label, c.joint, c.coordinate});
    motion::MotionDriverOptions o;
    o.processing.lowpassHz = overlay.motion->lowpassHz;
    o.processing.gcvSmoothing = overlay.motion->gcv;
    o.ignoreUnmatchedColumns = overlay.motion->ignoreUnmatchedColumns;
    const motion::MotionDrivers m = motion::applyMotion(desc, motion::readMotionFile(overlay.motion->file), names, o);
    motion::RepeatOptions ro;
    if (overlay.motion->blendSeconds) ro.blendWindow = *overlay.motion->blendSeconds;
    ro.repetitions = repetitions;
    const motion::RepeatedMotion r =
        motion::repeatMotion(desc, m.motion.dataStart, m.motion.dataEnd, ro, overlay.motion->file);
    desc.analysis.startTime = r.start;
    desc.analysis.endTime = r.end();
    json j = idaCaseOn(fmtDouble("OpenSim arm26, its trial repeated %g times", repetitions), desc, overlayPath, co,
                       /*toFailure=*/false);
    j["repetitions"] = repetitions;
    j["trial_period_s"] = r.period;
    j["blend_window_s"] = r.blendWindow;
    return j;
}

}  // namespace fsim::bench
