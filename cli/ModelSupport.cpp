#include "cli/ModelSupport.h"

#include "formulations/FormulationFactory.h"
#include "io/UsageError.h"
#include "model/ModelLoader.h"
#include "opensim/AnyModelFile.h"
#include "opensim/OsimReader.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace fsim::cli {

namespace fs = std::filesystem;

model::ModelDescription loadModelForCommand(const std::string& path) {
    try {
        return opensim::loadAnyModelFile(path);
    } catch (const model::ModelError& e) {
        throw io::UsageError(e.what());
    } catch (const opensim::OsimError& e) {  // also OsimMappingError
        throw io::UsageError(e.what());
    }
}

std::unique_ptr<formulations::Formulation> makeFormulationForCommand(const model::ModelDescription& desc,
                                                                     const std::string& name) {
    try {
        return formulations::makeFormulation(desc, name);
    } catch (const model::ModelError& e) {
        throw io::UsageError(e.what());
    } catch (const std::invalid_argument& e) {
        throw io::UsageError(e.what());
    }
}

std::string prepareOutputFolder(const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw io::UsageError("cannot create output folder '" + dir + "': " + ec.message());
    const fs::path probe = fs::path(dir) / ".fatiguesim-write-test";
    std::FILE* f = std::fopen(probe.c_str(), "w");
    if (!f) throw io::UsageError("cannot write in output folder '" + dir + "': " + std::strerror(errno));
    std::fclose(f);
    fs::remove(probe, ec);
    return dir;
}

namespace {
std::atomic<int> gSignal{0};
extern "C" void onSignal(int sig) { gSignal.store(sig); }
}  // namespace

void installInterruptHandlers() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}
bool interruptRequested() { return gSignal.load() != 0; }
int interruptSignal() { return gSignal.load(); }

namespace {
/// A coordinate's unit: rad, or m for a translational one (planar and custom joints).
bool translational(const model::ModelDescription& d, const formulations::CoordinateRef& q) {
    return d.joints[q.joint].motion[q.coordinate] == model::MotionType::Translational;
}
}  // namespace

std::vector<io::ResultColumn> idaColumns(const model::ModelDescription& desc) {
    std::vector<io::ResultColumn> c{{"time", "s"}};
    for (const auto& q : formulations::coordinateLayout(desc))
        c.push_back({q.label + ".q", translational(desc, q) ? "m" : "rad"});
    for (const auto& m : desc.muscles) {
        const std::string& n = m.parameters.name;
        c.insert(c.end(), {{n + ".activation", "-"},
                           {n + ".force", "N"},
                           {n + ".F_CE", "N"},
                           {n + ".F_PE", "N"},
                           {n + ".stress", "Pa"},
                           {n + ".TL", "-"},
                           {n + ".MA", "-"},
                           {n + ".MR", "-"},
                           {n + ".MF", "-"},
                           {n + ".RC", "-"}});
    }
    for (const auto& a : desc.actuators) {
        const bool linear =
            desc.joints[static_cast<std::size_t>(a.jointIndex)].motion[static_cast<std::size_t>(a.coordinate)] ==
            model::MotionType::Translational;
        c.insert(c.end(), {{a.name + ".control", "-"}, {a.name + ".force", linear ? "N" : "N*m"}});
    }
    for (std::size_t d = 0; d < desc.drivers.size(); ++d) {
        const auto& drv = desc.drivers[d];
        c.push_back({(drv.name.empty() ? drv.joint : drv.name) + ".effort", "N*m"});
    }
    for (const auto& j : desc.joints)
        for (const char* k : {"Fx", "Fy", "Fz"}) c.push_back({j.name + ".reaction_" + k, "N"});
    for (const auto& j : desc.joints)
        for (const char* k : {"Mx", "My", "Mz"}) c.push_back({j.name + ".reaction_" + k, "N*m"});
    c.push_back({"status", "-"});
    c.push_back({"iterations", "-"});
    return c;
}

double statusCode(formulations::FrameStatus status) {
    switch (status) {
        case formulations::FrameStatus::Solved:
            return 0;
        case formulations::FrameStatus::Infeasible:
            return 1;
        case formulations::FrameStatus::Failed:
            return 2;
    }
    return 2;
}

namespace {
/// Appends exactly n values: v's, or NaN where v is short (e.g. a failed frame without reactions).
template <class V>
void appendN(std::vector<double>& row, const V& v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) row.push_back(i < v.size() ? static_cast<double>(v[i]) : formulations::kNaN);
}
}  // namespace

void idaRow(const model::ModelDescription& desc, const formulations::IdaFrame& f, std::vector<double>& row) {
    row.clear();
    // A failed frame (the solver stopped without an answer, e.g. at its iteration limit) has no
    // solution: its row keeps what does not depend on the solver (time, the driven coordinates,
    // F_PE, the fatigue state in effect, status 2, iterations) and writes nan for activation,
    // F_CE, stress, TL, driver efforts and reactions, rather than the solver's unconverged iterate.
    const bool failed = f.status == formulations::FrameStatus::Failed;
    const double nan = formulations::kNaN;
    const std::vector<double> none;
    row.push_back(f.time);
    appendN(row, f.q, static_cast<std::size_t>(desc.coordinateCount()));
    for (std::size_t m = 0; m < desc.muscles.size(); ++m) {
        if (m < f.muscles.size()) {
            const auto& x = f.muscles[m];
            row.insert(row.end(),
                       {failed ? nan : x.activation, failed ? nan : x.force, failed ? nan : x.contractileForce,
                        x.passiveForce, failed ? nan : x.stress, failed ? nan : x.targetLoad, x.fatigue.MA,
                        x.fatigue.MR, x.fatigue.MF, x.residualCapacity()});
        } else {
            row.insert(row.end(), 10, nan);
        }
    }
    for (std::size_t a = 0; a < desc.actuators.size(); ++a) {
        const bool have = !failed && a < f.actuators.size();
        row.insert(row.end(), {have ? f.actuators[a].control : nan, have ? f.actuators[a].force : nan});
    }
    appendN(row, failed ? none : f.driverEfforts, desc.drivers.size());
    const model::Vec3 nan3{nan, nan, nan};
    for (std::size_t j = 0; j < desc.joints.size(); ++j)
        appendN(row, !failed && j < f.reactions.size() ? f.reactions[j].force : nan3, 3);
    for (std::size_t j = 0; j < desc.joints.size(); ++j)
        appendN(row, !failed && j < f.reactions.size() ? f.reactions[j].moment : nan3, 3);
    row.push_back(statusCode(f.status));
    row.push_back(f.iterations);
}

std::vector<io::ResultColumn> simulationColumns(const model::ModelDescription& desc) {
    std::vector<io::ResultColumn> c{{"time", "s"}};
    const auto layout = formulations::coordinateLayout(desc);
    for (const auto& q : layout) c.push_back({q.label + ".q", translational(desc, q) ? "m" : "rad"});
    for (const auto& q : layout) c.push_back({q.label + ".u", translational(desc, q) ? "m/s" : "rad/s"});
    for (const auto& m : desc.muscles) {
        const std::string& n = m.parameters.name;
        c.insert(c.end(), {{n + ".activation", "-"},
                           {n + ".length", "m"},
                           {n + ".F_CE", "N"},
                           {n + ".F_PE", "N"},
                           {n + ".TL", "-"},
                           {n + ".MA", "-"},
                           {n + ".MR", "-"},
                           {n + ".MF", "-"},
                           {n + ".RC", "-"}});
    }
    c.push_back({"energy", "J"});
    c.push_back({"constraint_error", "-"});
    return c;
}

void simulationRow(const model::ModelDescription& desc, const formulations::Sample& s, std::vector<double>& row) {
    const std::size_t nq = static_cast<std::size_t>(desc.coordinateCount());
    row.assign(1, s.time);
    appendN(row, s.q, nq);
    appendN(row, s.u, nq);
    for (std::size_t m = 0; m < desc.muscles.size(); ++m) {
        const formulations::MuscleSample x = m < s.muscles.size() ? s.muscles[m] : formulations::MuscleSample();
        row.insert(row.end(), {x.activation, x.pathLength, x.contractileForce, x.passiveForce, x.targetLoad,
                               x.fatigue.MA, x.fatigue.MR, x.fatigue.MF, x.residualCapacity()});
    }
    row.push_back(s.energy);
    row.push_back(s.constraintError);
}

std::string defaultFormulation(const model::ModelDescription& desc) {
    if (desc.analysis.formulation == model::Formulation::Simbody || !desc.couplers.empty()) return "simbody";
    for (const model::Joint& j : desc.joints)  // only the Simbody formulation has these
        if (j.type == model::JointType::Planar || j.type == model::JointType::Custom) return "simbody";
    return "natural";
}

}  // namespace fsim::cli
