#include "plugin/FatigueMuscleSubsystem.h"
#include "plugin/FatigueMuscleSubsystemGuts.h"

#include <Simbody.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fsim {

using namespace plugin_detail;

//==============================================================================
//                         GUTS: topology and state access
//==============================================================================
MuscleIndex FatigueMuscleSubsystem::Guts::addMuscle(const MuscleParameters& mp, const MusclePath& path,
                                                    const FatigueParameters& fp, const FatigueState& initial) {
    const std::string& name = mp.name;
    if (subsystemTopologyHasBeenRealized())
        throw std::logic_error(muscleMessage(name, "cannot be added after realizeTopology() (add all muscles first)"));
    if (findMuscleIndex(name) >= 0)
        throw std::invalid_argument(muscleMessage(name, "a muscle of this name exists already"));
    if (path.getNumPoints() < 2) {
        std::ostringstream os;
        os << "path has " << path.getNumPoints() << " point(s); it needs at least two (origin and insertion)";
        throw std::invalid_argument(muscleMessage(name, os.str()));
    }
    const SimTK::MultibodySystem& mbs = getMultibodySystem();
    const SimTK::SimbodyMatterSubsystem& matter = mbs.getMatterSubsystem();
    for (int i = 0; i < path.getNumPoints(); ++i) {
        const SimTK::MobilizedBody& b = path.getBodies()[i];
        const bool ok = !b.isEmptyHandle() && b.isInSubsystem() && b.getMatterSubsystem().isInSystem() &&
                        &b.getMatterSubsystem().getSystem() == &mbs &&
                        b.getMobilizedBodyIndex() < matter.getNumBodies();
        if (!ok) {
            std::ostringstream os;
            os << "path point " << i << " is on a body that is not in this subsystem's MultibodySystem";
            throw std::invalid_argument(muscleMessage(name, os.str()));
        }
    }
    for (int i = 0; i < path.getNumWraps(); ++i) {
        const SimTK::MobilizedBody& b = path.getWrapBodies()[i];
        const bool ok = !b.isEmptyHandle() && b.isInSubsystem() && b.getMatterSubsystem().isInSystem() &&
                        &b.getMatterSubsystem().getSystem() == &mbs &&
                        b.getMobilizedBodyIndex() < matter.getNumBodies();
        if (!ok) {
            std::ostringstream os;
            os << "wrap " << i << " is on a body that is not in this subsystem's MultibodySystem";
            throw std::invalid_argument(muscleMessage(name, os.str()));
        }
    }
    for (const MusclePathPoint& p : path.getPoints())
        if ((p.conditionQ >= 0 && !(p.conditionMobod.isValid() && p.conditionMobod < matter.getNumBodies())) ||
            (p.movingQ >= 0 && !(p.movingMobod.isValid() && p.movingMobod < matter.getNumBodies())))
            throw std::invalid_argument(
                muscleMessage(name, "a conditional or moving point follows a mobilizer that is not in this system"));
    plugin_detail::MuscleWrapWork work;
    try {
        work = plugin_detail::makeMuscleWrapWork(path);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(muscleMessage(name, e.what()));
    }
    FatigueModel::validateState(initial, name);
    MuscleDef def{HillMuscle(mp), FatigueModel(fp, name), initial, path, 0.0, nullptr};
    def.firstPoint = int(pointBody_.size());
    def.numPoints = path.getNumPoints();
    def.generalPath = path.getNumWraps() > 0 || path.hasConditions() || path.hasMovingPoints();
    def.firstEff = totalEff_;
    def.maxEff = def.numPoints + 2 * path.getNumWraps();
    def.wrapWork = std::move(work);
    totalEff_ += def.maxEff;
    for (const MusclePathPoint& p : path.getPoints()) {
        pointBody_.push_back(p.body);
        pointStation_.push_back(p.p_BS);
        pointDefs_.push_back(p);
    }
    muscles_.push_back(std::move(def));
    invalidateSubsystemTopologyCache();
    return MuscleIndex(int(muscles_.size()) - 1);
}

void FatigueMuscleSubsystem::Guts::setActivationFunction(int m, SimTK::Function* fn) {
    std::shared_ptr<const SimTK::Function> owned(fn);
    MuscleDef& d = updDef(m, "setActivationFunction");
    requireBeforeTopology(d, "setActivationFunction");
    if (!fn) throw std::invalid_argument(muscleMessage(d.hill.getName(), "null activation function"));
    if (fn->getArgumentSize() != 1)
        throw std::invalid_argument(
            muscleMessage(d.hill.getName(), "the activation function must take one argument (time)"));
    d.activationFn = std::move(owned);
    invalidateSubsystemTopologyCache();
}

void FatigueMuscleSubsystem::Guts::setDefaultActivation(int m, double a) {
    MuscleDef& d = updDef(m, "setDefaultActivation");
    requireBeforeTopology(d, "setDefaultActivation");
    checkUnit(d, a, "activation");
    d.defaultActivation = a;
    invalidateSubsystemTopologyCache();
}

void FatigueMuscleSubsystem::Guts::setActivationDynamics(int m, bool on, double tauAct, double tauDeact) {
    MuscleDef& d = updDef(m, "setActivationDynamics");
    requireBeforeTopology(d, "setActivationDynamics");
    if (!(tauAct > 0) || !(tauDeact > 0) || !std::isfinite(tauAct) || !std::isfinite(tauDeact)) {
        std::ostringstream os;
        os << "activation time constants must be positive, got tau_act = " << tauAct << " s, tau_deact = " << tauDeact
           << " s";
        throw std::invalid_argument(muscleMessage(d.hill.getName(), os.str()));
    }
    d.activationDynamics = on;
    d.tauActivation = tauAct;
    d.tauDeactivation = tauDeact;
    invalidateSubsystemTopologyCache();
}

int FatigueMuscleSubsystem::Guts::findMuscleIndex(const std::string& name) const {
    for (int i = 0; i < int(muscles_.size()); ++i)
        if (muscles_[i].hill.getName() == name) return i;
    return -1;
}

const MuscleDef& FatigueMuscleSubsystem::Guts::getDef(int m, const char* method) const {
    if (m < 0 || m >= int(muscles_.size())) {
        std::ostringstream os;
        os << "FatigueMuscleSubsystem" << (method ? "::" : "") << (method ? method : "") << ": muscle index " << m
           << " out of range (there are " << muscles_.size() << " muscles)";
        throw std::out_of_range(os.str());
    }
    return muscles_[m];
}
MuscleDef& FatigueMuscleSubsystem::Guts::updDef(int m, const char* method) {
    return const_cast<MuscleDef&>(getDef(m, method));
}

void FatigueMuscleSubsystem::Guts::checkState(const SimTK::State& s, SimTK::Stage stage, const char* method) const {
    const SimTK::SubsystemIndex me = getMySubsystemIndex();
    const bool own = subsystemTopologyHasBeenRealized() && s.getNumSubsystems() > me &&
                     s.getSubsystemStage(me) >= SimTK::Stage::Topology && s.getSubsystemName(me) == getName() &&
                     getValue<long long>(getDiscreteVariable(s, ownerDV_)) == ownerId_;
    if (!own)
        throw std::logic_error(std::string("FatigueMuscleSubsystem::") + method +
                               ": the State was not made by this subsystem's MultibodySystem (use "
                               "the State its realizeTopology() returned, or a copy of it)");
    if (getStage(s) < stage) {
        std::ostringstream os;
        os << "FatigueMuscleSubsystem::" << method << ": the State is realized only to Stage::" << getStage(s).getName()
           << "; " << method << " needs Stage::" << stage.getName()
           << " (call system.realize(state, SimTK::Stage::" << stage.getName() << ") first)";
        throw std::logic_error(os.str());
    }
}

void FatigueMuscleSubsystem::Guts::setActivation(SimTK::State& s, int m, double a) const {
    const MuscleDef& d = getDef(m, "setActivation");
    checkState(s, SimTK::Stage::Topology, "setActivation");
    if (d.activationFn && !d.activationDynamics)
        throw std::logic_error(
            muscleMessage(d.hill.getName(), "activation is a function of time; it cannot be set in the State"));
    checkUnit(d, a, "activation");
    // With Dynamics realized, first commit the fatigue reached under the old activation at the
    // state's time, so that the new activation acts from exactly this time on.
    // (Read the cache before updDiscreteVariable invalidates it.)
    FatigueRecord next = getValue<FatigueRecord>(getDiscreteVariable(s, fatigueDV_[m]));
    if (getStage(s) >= SimTK::Stage::Dynamics) {
        next.M = getDynamicsCache(s).fatigue[m];
        next.tCommit = s.getTime();
    }
    next.aCommit = a;
    updValue<FatigueRecord>(updDiscreteVariable(s, fatigueDV_[m])) = next;
    if (zOfMuscle_[m] >= 0) updZ(s)[zOfMuscle_[m]] = a;
    else updValue<double>(updDiscreteVariable(s, inputDV_[m])) = a;
}

void FatigueMuscleSubsystem::Guts::setExcitation(SimTK::State& s, int m, double u) const {
    const MuscleDef& d = getDef(m, "setExcitation");
    checkState(s, SimTK::Stage::Topology, "setExcitation");
    if (!d.activationDynamics) {
        setActivation(s, m, u);
        return;
    }
    if (d.activationFn)
        throw std::logic_error(
            muscleMessage(d.hill.getName(), "excitation is a function of time; it cannot be set in the State"));
    checkUnit(d, u, "excitation");
    if (getStage(s) >= SimTK::Stage::Dynamics) {
        FatigueRecord next = getValue<FatigueRecord>(getDiscreteVariable(s, fatigueDV_[m]));
        next.M = getDynamicsCache(s).fatigue[m];
        next.tCommit = s.getTime();
        next.aCommit = getDynamicsCache(s).activation[m];
        updValue<FatigueRecord>(updDiscreteVariable(s, fatigueDV_[m])) = next;
    }
    updValue<double>(updDiscreteVariable(s, inputDV_[m])) = u;
}

double FatigueMuscleSubsystem::Guts::getActivation(const SimTK::State& s, int m) const {
    const MuscleDef& d = getDef(m, "getActivation");
    if (zOfMuscle_.size() == muscles_.size() && zOfMuscle_[m] >= 0) {
        checkState(s, SimTK::Stage::Model, "getActivation");
        return getZ(s)[zOfMuscle_[m]];
    }
    if (d.activationFn) {
        checkState(s, SimTK::Stage::Time, "getActivation");
        return calcInputAt(d, s.getTime());
    }
    checkState(s, SimTK::Stage::Model, "getActivation");
    return getValue<double>(getDiscreteVariable(s, inputDV_[m]));
}

double FatigueMuscleSubsystem::Guts::getExcitation(const SimTK::State& s, int m) const {
    const MuscleDef& d = getDef(m, "getExcitation");
    if (!d.activationDynamics) return getActivation(s, m);
    if (d.activationFn) {
        checkState(s, SimTK::Stage::Time, "getExcitation");
        return calcInputAt(d, s.getTime());
    }
    checkState(s, SimTK::Stage::Model, "getExcitation");
    return getValue<double>(getDiscreteVariable(s, inputDV_[m]));
}

const FatigueRecord& FatigueMuscleSubsystem::Guts::getRecord(const SimTK::State& s, int m) const {
    getDef(m, "getCommittedFatigueState");
    checkState(s, SimTK::Stage::Model, "getCommittedFatigueState");
    return getValue<FatigueRecord>(getDiscreteVariable(s, fatigueDV_[m]));
}

void FatigueMuscleSubsystem::Guts::setFatigueState(SimTK::State& s, int m, const FatigueState& M) const {
    const MuscleDef& d = getDef(m, "setFatigueState");
    checkState(s, SimTK::Stage::Topology, "setFatigueState");
    FatigueModel::validateState(M, d.hill.getName());
    FatigueRecord& r = updValue<FatigueRecord>(updDiscreteVariable(s, fatigueDV_[m]));
    r.M = M;
    r.tCommit = kNaN;
}

void FatigueMuscleSubsystem::Guts::setFatigueAccuracy(double tol) const {
    if (!(tol > 0) || !std::isfinite(tol)) {
        std::ostringstream os;
        os << "FatigueMuscleSubsystem::setFatigueAccuracy: the accuracy must be positive, got " << tol;
        throw std::invalid_argument(os.str());
    }
    fatigueAccuracy_ = tol;
}

const PositionCache& FatigueMuscleSubsystem::Guts::getPositionCache(const SimTK::State& s) const {
    return getValue<PositionCache>(getCacheEntry(s, positionCX_));
}
const VelocityCache& FatigueMuscleSubsystem::Guts::getVelocityCache(const SimTK::State& s) const {
    return getValue<VelocityCache>(getCacheEntry(s, velocityCX_));
}
const DynamicsCache& FatigueMuscleSubsystem::Guts::getDynamicsCache(const SimTK::State& s) const {
    return getValue<DynamicsCache>(getCacheEntry(s, dynamicsCX_));
}

double FatigueMuscleSubsystem::Guts::calcMomentArm(const SimTK::State& s, int m, const SimTK::MobilizedBody& mobod,
                                                   SimTK::MobilizerUIndex which) const {
    const MuscleDef& d = getDef(m, "calcMomentArm");
    checkState(s, SimTK::Stage::Position, "calcMomentArm");
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    if (mobod.isEmptyHandle() || !mobod.isInSubsystem() ||
        &mobod.getMatterSubsystem().getSystem() != &getMultibodySystem())
        throw std::invalid_argument(
            muscleMessage(d.hill.getName(), "calcMomentArm: the mobilized body is not in this system"));
    if (which < 0 || which >= mobod.getNumU(s))
        throw std::invalid_argument(
            muscleMessage(d.hill.getName(), "calcMomentArm: mobility index out of range for this mobilizer"));
    const PositionCache& pc = getPositionCache(s);
    // Unit tension: the generalized force it produces on u_j is -dL'/du_j = the moment arm.
    SimTK::Vector_<SimTK::SpatialVec> F_G(matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    const int ne = pc.effCount[m];
    double moving = 0;  // a moving point's force on the mobility it follows
    const int u = mobod.getFirstUIndex(s) + which;
    for (int i = 0; i < ne; ++i) {
        const int k = d.firstEff + i;
        const SimTK::Vec3 f_G = path_geometry::calcPointForce(&pc.effE_G[d.firstEff], ne, i, 1.0);
        F_G[pc.effBody[k]] += SimTK::SpatialVec(pc.effP_BP_G[k] % f_G, f_G);
        if (pc.effU[k] == u) moving += SimTK::dot(f_G, pc.effDp_G[k]);
    }
    SimTK::Vector f;
    matter.multiplyBySystemJacobianTranspose(s, F_G, f);
    f[u] += moving;
    return f[mobod.getFirstUIndex(s) + which];
}

double FatigueMuscleSubsystem::Guts::calcPassiveEnergy(const SimTK::State& s) const {
    checkState(s, SimTK::Stage::Position, "calcPassiveEnergy");
    const PositionCache& pc = getPositionCache(s);
    double e = 0;
    for (int m = 0; m < int(muscles_.size()); ++m) e += muscles_[m].hill.calcPassiveEnergy(pc.length[m]);
    return e;
}

void FatigueMuscleSubsystem::Guts::requireBeforeTopology(const MuscleDef& d, const char* what) const {
    if (subsystemTopologyHasBeenRealized())
        throw std::logic_error(
            muscleMessage(d.hill.getName(), std::string(what) + " must be called before realizeTopology()"));
}

//==============================================================================
//                                  HANDLE
//==============================================================================
FatigueMuscleSubsystem::FatigueMuscleSubsystem(SimTK::MultibodySystem& system) {
    adoptSubsystemGuts(new Guts());
    system.addForceSubsystem(*this);
}

bool FatigueMuscleSubsystem::isInstanceOf(const SimTK::Subsystem& s) {
    return !s.isEmptyHandle() && dynamic_cast<const Guts*>(&s.getSubsystemGuts()) != nullptr;
}
const FatigueMuscleSubsystem& FatigueMuscleSubsystem::downcast(const SimTK::Subsystem& s) {
    if (!isInstanceOf(s))
        throw std::invalid_argument("FatigueMuscleSubsystem::downcast: the subsystem is not a FatigueMuscleSubsystem");
    return static_cast<const FatigueMuscleSubsystem&>(s);
}
FatigueMuscleSubsystem& FatigueMuscleSubsystem::updDowncast(SimTK::Subsystem& s) {
    return const_cast<FatigueMuscleSubsystem&>(downcast(s));
}
const SimTK::MultibodySystem& FatigueMuscleSubsystem::getMultibodySystem() const {
    return SimTK::MultibodySystem::downcast(getSystem());
}

const FatigueMuscleSubsystem::Guts& FatigueMuscleSubsystem::getGuts() const {
    return static_cast<const Guts&>(getSubsystemGuts());
}
FatigueMuscleSubsystem::Guts& FatigueMuscleSubsystem::updGuts() { return static_cast<Guts&>(updSubsystemGuts()); }

MuscleIndex FatigueMuscleSubsystem::index(int m) const {
    getGuts().getDef(m);
    return MuscleIndex(m);
}

MuscleIndex FatigueMuscleSubsystem::addMuscle(const MuscleParameters& muscle, const MusclePath& path,
                                              const FatigueParameters& fatigue, const FatigueState& initialFatigue) {
    return updGuts().addMuscle(muscle, path, fatigue, initialFatigue);
}
void FatigueMuscleSubsystem::setActivationFunction(MuscleIndex m, SimTK::Function* fn) {
    updGuts().setActivationFunction(m, fn);
}
void FatigueMuscleSubsystem::setDefaultActivation(MuscleIndex m, double a) { updGuts().setDefaultActivation(m, a); }
void FatigueMuscleSubsystem::setActivationDynamics(MuscleIndex m, bool on, double tauAct, double tauDeact) {
    updGuts().setActivationDynamics(m, on, tauAct, tauDeact);
}

int FatigueMuscleSubsystem::getNumMuscles() const { return getGuts().getNumMuscles(); }
const std::string& FatigueMuscleSubsystem::getMuscleName(MuscleIndex m) const {
    return getGuts().getDef(m, "getMuscleName").hill.getName();
}
MuscleIndex FatigueMuscleSubsystem::findMuscleIndex(const std::string& name) const {
    const int m = getGuts().findMuscleIndex(name);
    return m < 0 ? MuscleIndex() : MuscleIndex(m);
}
const HillMuscle& FatigueMuscleSubsystem::getHillMuscle(MuscleIndex m) const {
    return getGuts().getDef(m, "getHillMuscle").hill;
}
const FatigueModel& FatigueMuscleSubsystem::getFatigueModel(MuscleIndex m) const {
    return getGuts().getDef(m, "getFatigueModel").fatigue;
}
const MusclePath& FatigueMuscleSubsystem::getPath(MuscleIndex m) const { return getGuts().getDef(m, "getPath").path; }
bool FatigueMuscleSubsystem::hasActivationFunction(MuscleIndex m) const {
    return bool(getGuts().getDef(m, "hasActivationFunction").activationFn);
}
bool FatigueMuscleSubsystem::hasActivationDynamics(MuscleIndex m) const {
    return getGuts().getDef(m, "hasActivationDynamics").activationDynamics;
}

void FatigueMuscleSubsystem::setFatigueAccuracy(double accuracy) const { getGuts().setFatigueAccuracy(accuracy); }
double FatigueMuscleSubsystem::getFatigueAccuracy() const { return getGuts().getFatigueAccuracy(); }
const std::string& FatigueMuscleSubsystem::getLastError() const { return getGuts().getLastError(); }
void FatigueMuscleSubsystem::clearLastError() const { getGuts().clearLastError(); }

void FatigueMuscleSubsystem::stepTo(SimTK::TimeStepper& ts, double time) const {
    setFatigueAccuracy(ts.getIntegrator().getAccuracyInUse());
    clearLastError();
    try {
        ts.stepTo(time);
    } catch (const std::exception& e) {
        if (getLastError().empty()) throw;
        throw std::runtime_error(getLastError() + " (the integrator stopped: " + e.what() + ")");
    }
}

void FatigueMuscleSubsystem::setActivation(SimTK::State& s, MuscleIndex m, double a) const {
    getGuts().setActivation(s, m, a);
}
double FatigueMuscleSubsystem::getActivation(const SimTK::State& s, MuscleIndex m) const {
    return getGuts().getActivation(s, m);
}
void FatigueMuscleSubsystem::setExcitation(SimTK::State& s, MuscleIndex m, double u) const {
    getGuts().setExcitation(s, m, u);
}
double FatigueMuscleSubsystem::getExcitation(const SimTK::State& s, MuscleIndex m) const {
    return getGuts().getExcitation(s, m);
}
void FatigueMuscleSubsystem::setFatigueState(SimTK::State& s, MuscleIndex m, const FatigueState& M) const {
    getGuts().setFatigueState(s, m, M);
}
const FatigueState& FatigueMuscleSubsystem::getCommittedFatigueState(const SimTK::State& s, MuscleIndex m) const {
    return getGuts().getRecord(s, m).M;
}
double FatigueMuscleSubsystem::getFatigueCommitTime(const SimTK::State& s, MuscleIndex m) const {
    return getGuts().getRecord(s, m).tCommit;
}

// Each query: the muscle index, then the State (made by this system, realized far enough).
#define FSIM_CHECKED(stage, method) \
    const Guts& g = getGuts();      \
    g.getDef(m, method);            \
    g.checkState(s, SimTK::Stage::stage, method)

double FatigueMuscleSubsystem::getPathLength(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Position, "getPathLength");
    return g.getPositionCache(s).length[m];
}
double FatigueMuscleSubsystem::getFiberLength(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Position, "getFiberLength");
    return g.getDef(m).hill.calcFiberLength(g.getPositionCache(s).length[m]);
}
double FatigueMuscleSubsystem::calcMomentArm(const SimTK::State& s, MuscleIndex m, const SimTK::MobilizedBody& mobod,
                                             SimTK::MobilizerUIndex which) const {
    return getGuts().calcMomentArm(s, m, mobod, which);
}
SimTK::Array_<SimTK::Vec3> FatigueMuscleSubsystem::getPathPointLocations(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Position, "getPathPointLocations");
    const MuscleDef& d = g.getDef(m);
    const PositionCache& pc = g.getPositionCache(s);
    return SimTK::Array_<SimTK::Vec3>(pc.p_GP.begin() + d.firstPoint, pc.p_GP.begin() + d.firstPoint + d.numPoints);
}

FatigueMuscleSubsystem::PathPolyline FatigueMuscleSubsystem::getPathPolyline(const SimTK::State& s,
                                                                             MuscleIndex m) const {
    FSIM_CHECKED(Position, "getPathPolyline");
    const MuscleDef& d = g.getDef(m);
    const PositionCache& pc = g.getPositionCache(s);
    return PathPolyline{pc.effCount[m],         &pc.effBody[d.firstEff], &pc.effP_GP[d.firstEff],
                        &pc.effE_G[d.firstEff], &pc.effDp_G[d.firstEff], &pc.effU[d.firstEff]};
}

void FatigueMuscleSubsystem::addInPathForces(const SimTK::State& s, MuscleIndex m, double tension,
                                             SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                             SimTK::Vector& mobilityForces) const {
    FSIM_CHECKED(Position, "addInPathForces");
    const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
    if (bodyForces.size() != matter.getNumBodies() || mobilityForces.size() != s.getNU()) {
        std::ostringstream os;
        os << "addInPathForces: bodyForces has " << bodyForces.size() << " entries and mobilityForces "
           << mobilityForces.size() << "; the system has " << matter.getNumBodies() << " bodies and " << s.getNU()
           << " mobilities";
        throw std::invalid_argument(g.muscleMessage(getMuscleName(m), os.str()));
    }
    g.addInPathForces(g.getPositionCache(s), m, tension, bodyForces, mobilityForces);
}

double FatigueMuscleSubsystem::getLengtheningSpeed(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Velocity, "getLengtheningSpeed");
    return g.getVelocityCache(s).speed[m];
}
double FatigueMuscleSubsystem::getFiberVelocity(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Velocity, "getFiberVelocity");
    return g.getVelocityCache(s).forceState[m].fiberVelocity;
}
double FatigueMuscleSubsystem::getPassiveForce(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Velocity, "getPassiveForce");
    return g.getVelocityCache(s).forceState[m].passiveForce;
}
double FatigueMuscleSubsystem::getMaxContractileForce(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Velocity, "getMaxContractileForce");
    return g.getVelocityCache(s).forceState[m].maxContractileForce;
}
const MuscleForceState& FatigueMuscleSubsystem::getForceState(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Velocity, "getForceState");
    return g.getVelocityCache(s).forceState[m];
}

double FatigueMuscleSubsystem::getTargetLoad(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Dynamics, "getTargetLoad");
    return g.getDynamicsCache(s).targetLoad[m];
}
const FatigueState& FatigueMuscleSubsystem::getFatigueState(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Dynamics, "getFatigueState");
    return g.getDynamicsCache(s).fatigue[m];
}
double FatigueMuscleSubsystem::getResidualCapacity(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Dynamics, "getResidualCapacity");
    return g.getDynamicsCache(s).fatigue[m].residualCapacity();
}
double FatigueMuscleSubsystem::getContractileForce(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Dynamics, "getContractileForce");
    return g.getDynamicsCache(s).contractileForce[m];
}
double FatigueMuscleSubsystem::getTension(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Dynamics, "getTension");
    return g.getDynamicsCache(s).tension[m];
}
double FatigueMuscleSubsystem::getStress(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Dynamics, "getStress");
    return g.getDef(m).hill.calcStress(g.getDynamicsCache(s).contractileForce[m]);
}
double FatigueMuscleSubsystem::getPower(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Dynamics, "getPower");
    return -g.getDynamicsCache(s).tension[m] * g.getVelocityCache(s).speed[m];
}
int FatigueMuscleSubsystem::getNumFatiguePieces(const SimTK::State& s, MuscleIndex m) const {
    FSIM_CHECKED(Dynamics, "getNumFatiguePieces");
    return g.getDynamicsCache(s).fatiguePieces[m];
}
#undef FSIM_CHECKED

double FatigueMuscleSubsystem::calcPassiveEnergy(const SimTK::State& s) const { return getGuts().calcPassiveEnergy(s); }

}  // namespace fsim
