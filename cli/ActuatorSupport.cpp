#include "cli/ActuatorSupport.h"

#include "cli/MotionSupport.h"
#include "formulations/Formulation.h"
#include "io/UsageError.h"
#include "opensim/OsimForceSet.h"
#include "opensim/OsimOverlay.h"
#include "opensim/OsimReader.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace fsim::cli {

namespace {

bool nameTaken(const model::ModelDescription& desc, const std::string& name) {
    for (const model::Muscle& m : desc.muscles)
        if (m.parameters.name == name) return true;
    for (const model::CoordinateActuator& a : desc.actuators)
        if (a.name == name) return true;
    return false;
}

}  // namespace

StaticOptimizationArgs effectiveStaticOptimizationArgs(const std::string& modelPath,
                                                       const StaticOptimizationArgs& commandLine) {
    const std::optional<opensim::OverlayModel> overlay = readOverlayForCommand(modelPath);
    if (!overlay || !overlay->staticOptimization) return commandLine;
    const std::optional<opensim::OverlayStaticOptimization>& so = overlay->staticOptimization;
    StaticOptimizationArgs a = commandLine;
    a.opensimSo = commandLine.opensimSo || so->opensim;
    if (!a.activationExponent && a.opensimSo) a.activationExponent = so->activationExponent;
    if (a.actuatorsFile.empty()) a.actuatorsFile = so->actuatorsFile;
    if (!a.reserves) a.reserves = so->reserves;
    return a;
}

void applyActuatorsForCommand(model::ModelDescription& desc, const std::string& modelPath,
                              const StaticOptimizationArgs& args, bool quiet) {
    const std::vector<motion::CoordinateName> names = coordinateNamesForModel(modelPath, desc);
    const std::size_t before = desc.actuators.size();
    if (!args.actuatorsFile.empty()) {
        opensim::ForceSetFile set;
        try {
            set = opensim::readForceSetFile(args.actuatorsFile);
        } catch (const opensim::OsimError& e) {
            throw io::UsageError(e.what());
        }
        for (const opensim::CoordinateActuator& a : set.actuators) {
            const std::string at = fmt::format("{}:{}: <CoordinateActuator name=\"{}\">: ", set.file, a.line, a.name);
            model::CoordinateActuator m;
            for (const motion::CoordinateName& n : names)
                if (n.name == a.coordinate) m.jointIndex = n.joint, m.coordinate = n.coordinate;
            if (m.jointIndex < 0) {
                std::string known;
                for (const motion::CoordinateName& n : names) known += (known.empty() ? "" : ", ") + n.name;
                throw io::UsageError(at + "coordinate '" + a.coordinate + "' is not a coordinate of model '" +
                                     desc.name + "' (its coordinates: " + known + ")");
            }
            if (nameTaken(desc, a.name))
                throw io::UsageError(at + "the model already has a muscle or an actuator named '" + a.name + "'");
            for (const model::CoordinateActuator& o : desc.actuators)
                if (o.jointIndex == m.jointIndex && o.coordinate == m.coordinate)
                    throw io::UsageError(at + "coordinate '" + a.coordinate + "' already has actuator '" + o.name +
                                         "'");
            m.name = a.name;
            m.optimalForce = a.optimalForce;
            m.minControl = a.minControl;
            m.maxControl = a.maxControl;
            m.line = a.line;
            desc.actuators.push_back(m);
        }
    }
    if (args.reserves) {
        if (!(*args.reserves > 0) || !std::isfinite(*args.reserves))
            throw io::UsageError(fmt::format("--reserves must be a positive optimal force, got {}", *args.reserves));
        const std::vector<std::string> outNames = coordinateOutputNames(modelPath, desc);
        const std::vector<formulations::CoordinateRef> layout = formulations::coordinateLayout(desc);
        for (const model::Driver& d : desc.drivers) {
            bool has = false;
            for (const model::CoordinateActuator& a : desc.actuators)
                has = has || (a.jointIndex == d.jointIndex && a.coordinate == d.coordinate);
            if (has) continue;
            const int c = formulations::findCoordinate(layout, d.jointIndex, d.coordinate);
            model::CoordinateActuator r;
            r.name = outNames[static_cast<std::size_t>(c)] + "_reserve";
            if (nameTaken(desc, r.name))
                throw io::UsageError("--reserves: the model already has a muscle or an actuator named '" + r.name +
                                     "'");
            r.jointIndex = d.jointIndex;
            r.coordinate = d.coordinate;
            r.optimalForce = *args.reserves;
            desc.actuators.push_back(r);
        }
    }
    if (!quiet && desc.actuators.size() > before)
        std::fprintf(
            stderr, "actuators: %zu added (%s%s%s), %zu in all\n", desc.actuators.size() - before,
            args.actuatorsFile.c_str(), !args.actuatorsFile.empty() && args.reserves ? ", " : "",
            args.reserves ? fmt::format("reserves of {} on the other driven coordinates", *args.reserves).c_str() : "",
            desc.actuators.size());
}

}  // namespace fsim::cli
