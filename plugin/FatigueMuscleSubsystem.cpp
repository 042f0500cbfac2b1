#include "plugin/FatigueMuscleSubsystem.h"

#include <Simbody.h>
#include <simbody/internal/ForceSubsystemGuts.h>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fsim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The auto-update discrete variable of one muscle: committed fatigue state and its time.
struct FatigueRecord {
    FatigueState M;
    double tCommit = kNaN;  // NaN: not committed yet, no time has elapsed
};

/// Position-stage cache, flattened over all path points (offsets in MuscleDef::firstPoint).
struct PositionCache {
    std::vector<SimTK::Vec3> p_GP;    // point locations in Ground
    std::vector<SimTK::Vec3> p_BP_G;  // body origin to point, expressed in Ground
    std::vector<SimTK::Vec3> e_G;     // segment unit vectors (point i -> i+1; last per path unused)
    std::vector<double> length;       // per muscle
};

struct VelocityCache {
    std::vector<double> speed;               // per muscle
    std::vector<MuscleForceState> forceState;
};

struct DynamicsCache {
    std::vector<double> activation, targetLoad, contractileForce, tension;
    std::vector<FatigueState> fatigue;  // M(t)
};

struct MuscleDef {
    HillMuscle hill;
    FatigueModel fatigue;
    FatigueState initialFatigue;
    MusclePath path;
    double defaultActivation = 0;
    std::shared_ptr<const SimTK::Function> activationFn;
    int firstPoint = 0;
    int numPoints = 0;
};

std::string muscleMessage(const std::string& name, const std::string& what) {
    return "FatigueMuscleSubsystem: muscle '" + name + "': " + what;
}

template <class T>
const T& getValue(const SimTK::AbstractValue& v) {
    return SimTK::Value<T>::downcast(v).get();
}
template <class T>
T& updValue(SimTK::AbstractValue& v) {
    return SimTK::Value<T>::updDowncast(v).upd();
}

}  // namespace

//==============================================================================
//                                  GUTS
//==============================================================================
class FatigueMuscleSubsystem::Guts : public SimTK::ForceSubsystem::Guts {
public:
    Guts() : SimTK::ForceSubsystem::Guts("FatigueMuscleSubsystem", "0.1.0") {}

    Guts* cloneImpl() const override { return new Guts(*this); }

    // ------------------------------------------------------------ topology
    int addMuscle(const MuscleParameters& mp, const MusclePath& path, const FatigueParameters& fp,
                  const FatigueState& initial) {
        const std::string& name = mp.name;
        if (subsystemTopologyHasBeenRealized())
            throw std::logic_error(muscleMessage(
                name, "cannot be added after realizeTopology() (add all muscles first)"));
        if (findMuscleIndex(name) >= 0)
            throw std::invalid_argument(muscleMessage(name, "a muscle of this name exists already"));
        if (path.getNumPoints() < 2) {
            std::ostringstream os;
            os << "path has " << path.getNumPoints()
               << " point(s); it needs at least two (origin and insertion)";
            throw std::invalid_argument(muscleMessage(name, os.str()));
        }
        const SimTK::MultibodySystem& mbs = getMultibodySystem();
        const SimTK::SimbodyMatterSubsystem& matter = mbs.getMatterSubsystem();
        for (int i = 0; i < path.getNumPoints(); ++i) {
            const SimTK::MobilizedBody& b = path.getBodies()[i];
            bool ok = !b.isEmptyHandle() && b.isInSubsystem() &&
                      b.getMatterSubsystem().isInSystem() &&
                      &b.getMatterSubsystem().getSystem() == &mbs &&
                      b.getMobilizedBodyIndex() < matter.getNumBodies();
            if (!ok) {
                std::ostringstream os;
                os << "path point " << i << " is on a body that is not in this subsystem's "
                   << "MultibodySystem";
                throw std::invalid_argument(muscleMessage(name, os.str()));
            }
        }
        FatigueModel::validateState(initial, name);
        MuscleDef def{HillMuscle(mp), FatigueModel(fp, name), initial, path, 0.0, nullptr, 0, 0};
        def.firstPoint = int(pointBody_.size());
        def.numPoints = path.getNumPoints();
        for (const MusclePathPoint& p : path.getPoints()) {
            pointBody_.push_back(p.body);
            pointStation_.push_back(p.p_BS);
        }
        muscles_.push_back(std::move(def));
        invalidateSubsystemTopologyCache();
        return int(muscles_.size()) - 1;
    }

    void setActivationFunction(int m, SimTK::Function* fn) {
        std::shared_ptr<const SimTK::Function> owned(fn);
        MuscleDef& d = updDef(m);
        requireBeforeTopology(d, "setActivationFunction");
        if (!fn) throw std::invalid_argument(muscleMessage(d.hill.getName(), "null activation function"));
        if (fn->getArgumentSize() != 1)
            throw std::invalid_argument(muscleMessage(
                d.hill.getName(), "the activation function must take one argument (time)"));
        d.activationFn = std::move(owned);
        invalidateSubsystemTopologyCache();
    }

    void setDefaultActivation(int m, double a) {
        MuscleDef& d = updDef(m);
        requireBeforeTopology(d, "setDefaultActivation");
        checkActivation(d, a);
        d.defaultActivation = a;
        invalidateSubsystemTopologyCache();
    }

    int findMuscleIndex(const std::string& name) const {
        for (int i = 0; i < int(muscles_.size()); ++i)
            if (muscles_[i].hill.getName() == name) return i;
        return -1;
    }

    const MuscleDef& getDef(int m) const {
        if (m < 0 || m >= int(muscles_.size())) {
            std::ostringstream os;
            os << "FatigueMuscleSubsystem: muscle index " << m << " out of range (there are "
               << muscles_.size() << " muscles)";
            throw std::out_of_range(os.str());
        }
        return muscles_[m];
    }
    MuscleDef& updDef(int m) { return const_cast<MuscleDef&>(getDef(m)); }
    int getNumMuscles() const { return int(muscles_.size()); }

    // ------------------------------------------------------------ state access
    void setActivation(SimTK::State& s, int m, double a) const {
        const MuscleDef& d = getDef(m);
        if (d.activationFn)
            throw std::logic_error(muscleMessage(
                d.hill.getName(), "activation is a function of time; it cannot be set in the State"));
        checkActivation(d, a);
        // With Dynamics realized, first commit the fatigue reached under the old activation at
        // the state's time, so that the new activation acts from exactly this time on.
        if (getStage(s) >= SimTK::Stage::Dynamics) {
            const FatigueRecord reached{getDynamicsCache(s).fatigue[m], s.getTime()};
            updValue<FatigueRecord>(updDiscreteVariable(s, fatigueDV_[m])) = reached;
        }
        updValue<double>(updDiscreteVariable(s, activationDV_[m])) = a;
    }

    double getActivation(const SimTK::State& s, int m) const {
        const MuscleDef& d = getDef(m);
        if (d.activationFn) return getActivationAt(d, s.getTime());
        return getValue<double>(getDiscreteVariable(s, activationDV_[m]));
    }

    static double getActivationAt(const MuscleDef& d, double t) {
        const double a = d.activationFn->calcValue(SimTK::Vector(1, t));
        checkActivation(d, a, "activation function at t = " + std::to_string(t));
        return a;
    }

    // a and RC lie in [0, 1]; this only removes round-off.
    static double clampUnit(double x) { return x < 0 ? 0 : (x > 1 ? 1 : x); }

    const FatigueRecord& getRecord(const SimTK::State& s, int m) const {
        getDef(m);
        return getValue<FatigueRecord>(getDiscreteVariable(s, fatigueDV_[m]));
    }

    void setFatigueState(SimTK::State& s, int m, const FatigueState& M) const {
        const MuscleDef& d = getDef(m);
        FatigueModel::validateState(M, d.hill.getName());
        FatigueRecord& r = updValue<FatigueRecord>(updDiscreteVariable(s, fatigueDV_[m]));
        r.M = M;
        r.tCommit = kNaN;
    }

    // ------------------------------------------------------------ caches
    const PositionCache& getPositionCache(const SimTK::State& s) const {
        return getValue<PositionCache>(getCacheEntry(s, positionCX_));
    }
    const VelocityCache& getVelocityCache(const SimTK::State& s) const {
        return getValue<VelocityCache>(getCacheEntry(s, velocityCX_));
    }
    const DynamicsCache& getDynamicsCache(const SimTK::State& s) const {
        return getValue<DynamicsCache>(getCacheEntry(s, dynamicsCX_));
    }

    double calcMomentArm(const SimTK::State& s, int m, const SimTK::MobilizedBody& mobod,
                         SimTK::MobilizerUIndex which) const {
        const MuscleDef& d = getDef(m);
        const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
        if (mobod.isEmptyHandle() || !mobod.isInSubsystem() ||
            &mobod.getMatterSubsystem().getSystem() != &getMultibodySystem())
            throw std::invalid_argument(muscleMessage(
                d.hill.getName(), "calcMomentArm: the mobilized body is not in this system"));
        if (which < 0 || which >= mobod.getNumU(s))
            throw std::invalid_argument(muscleMessage(
                d.hill.getName(), "calcMomentArm: mobility index out of range for this mobilizer"));
        const PositionCache& pc = getPositionCache(s);
        // Unit tension: the generalized force it produces on u_j is -dL'/du_j = the moment arm.
        SimTK::Vector_<SimTK::SpatialVec> F_G(matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
        for (int i = 0; i < d.numPoints; ++i) {
            const int k = d.firstPoint + i;
            const SimTK::Vec3 f_G = path_geometry::calcPointForce(&pc.e_G[d.firstPoint], d.numPoints, i, 1.0);
            F_G[pointBody_[k]] += SimTK::SpatialVec(pc.p_BP_G[k] % f_G, f_G);
        }
        SimTK::Vector f;
        matter.multiplyBySystemJacobianTranspose(s, F_G, f);
        return f[mobod.getFirstUIndex(s) + which];
    }

    double calcPassiveEnergy(const SimTK::State& s) const {
        const PositionCache& pc = getPositionCache(s);
        double e = 0;
        for (int m = 0; m < int(muscles_.size()); ++m)
            e += muscles_[m].hill.calcPassiveEnergy(pc.length[m]);
        return e;
    }

    // ------------------------------------------------------------ realize
    int realizeSubsystemTopologyImpl(SimTK::State& s) const override {
        const int nm = int(muscles_.size());
        const int np = int(pointBody_.size());
        activationDV_.assign(nm, SimTK::DiscreteVariableIndex());
        fatigueDV_.assign(nm, SimTK::DiscreteVariableIndex());
        for (int m = 0; m < nm; ++m) {
            activationDV_[m] = allocateDiscreteVariable(
                s, SimTK::Stage::Dynamics, new SimTK::Value<double>(muscles_[m].defaultActivation));
            FatigueRecord r;
            r.M = muscles_[m].initialFatigue;
            fatigueDV_[m] = allocateAutoUpdateDiscreteVariable(
                s, SimTK::Stage::Dynamics, new SimTK::Value<FatigueRecord>(r), SimTK::Stage::Dynamics);
        }
        PositionCache pc;
        pc.p_GP.resize(np);
        pc.p_BP_G.resize(np);
        pc.e_G.resize(np);
        pc.length.resize(nm);
        positionCX_ = allocateCacheEntry(s, SimTK::Stage::Position, new SimTK::Value<PositionCache>(pc));
        VelocityCache vc;
        vc.speed.resize(nm);
        vc.forceState.resize(nm);
        velocityCX_ = allocateCacheEntry(s, SimTK::Stage::Velocity, new SimTK::Value<VelocityCache>(vc));
        DynamicsCache dc;
        dc.activation.resize(nm);
        dc.targetLoad.resize(nm);
        dc.contractileForce.resize(nm);
        dc.tension.resize(nm);
        dc.fatigue.resize(nm);
        dynamicsCX_ = allocateCacheEntry(s, SimTK::Stage::Dynamics, new SimTK::Value<DynamicsCache>(dc));
        return 0;
    }

    int realizeSubsystemPositionImpl(const SimTK::State& s) const override {
        const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
        PositionCache& pc = updValue<PositionCache>(updCacheEntry(s, positionCX_));
        const int np = int(pointBody_.size());
        for (int k = 0; k < np; ++k) {
            const SimTK::Transform& X_GB = matter.getMobilizedBody(pointBody_[k]).getBodyTransform(s);
            pc.p_BP_G[k] = X_GB.R() * pointStation_[k];
            pc.p_GP[k] = X_GB.p() + pc.p_BP_G[k];
        }
        for (int m = 0; m < int(muscles_.size()); ++m) {
            const MuscleDef& d = muscles_[m];
            pc.length[m] = path_geometry::calcLengthAndDirections(&pc.p_GP[d.firstPoint], d.numPoints,
                                                                  &pc.e_G[d.firstPoint]);
        }
        markCacheValueRealized(s, positionCX_);
        return 0;
    }

    int realizeSubsystemVelocityImpl(const SimTK::State& s) const override {
        const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
        const PositionCache& pc = getPositionCache(s);
        VelocityCache& vc = updValue<VelocityCache>(updCacheEntry(s, velocityCX_));
        for (int m = 0; m < int(muscles_.size()); ++m) {
            const MuscleDef& d = muscles_[m];
            double speed = 0;
            SimTK::Vec3 v_prev(0);
            for (int i = 0; i < d.numPoints; ++i) {
                const int k = d.firstPoint + i;
                const SimTK::SpatialVec& V_GB = matter.getMobilizedBody(pointBody_[k]).getBodyVelocity(s);
                const SimTK::Vec3 v_GP = V_GB[1] + V_GB[0] % pc.p_BP_G[k];
                if (i > 0) speed += SimTK::dot(pc.e_G[k - 1], v_GP - v_prev);
                v_prev = v_GP;
            }
            vc.speed[m] = speed;
            vc.forceState[m] = d.hill.calcForceState(pc.length[m], speed);
        }
        markCacheValueRealized(s, velocityCX_);
        return 0;
    }

    int realizeSubsystemDynamicsImpl(const SimTK::State& s) const override {
        const SimTK::MultibodySystem& mbs = getMultibodySystem();
        const PositionCache& pc = getPositionCache(s);
        const VelocityCache& vc = getVelocityCache(s);
        DynamicsCache& dc = updValue<DynamicsCache>(updCacheEntry(s, dynamicsCX_));
        SimTK::Vector_<SimTK::SpatialVec>& F_G = mbs.updRigidBodyForces(s, SimTK::Stage::Dynamics);
        const double t = s.getTime();
        for (int m = 0; m < int(muscles_.size()); ++m) {
            const MuscleDef& d = muscles_[m];
            const double a = getActivation(s, m);
            const FatigueRecord& rec = getValue<FatigueRecord>(getDiscreteVariable(s, fatigueDV_[m]));
            const double dt = std::isnan(rec.tCommit) ? 0.0 : t - rec.tCommit;
            if (dt < 0) {
                std::ostringstream os;
                os << "state time " << t << " is earlier than the fatigue commit time "
                   << rec.tCommit << " (reset the fatigue state with setFatigueState)";
                throw std::logic_error(muscleMessage(d.hill.getName(), os.str()));
            }
            // TL over [t_c, t] (see FatigueMuscleSubsystem.h): activation at the step's
            // midpoint, residual capacity at the midpoint by a half-step predictor, so that the
            // fatigue history is second order in the step size.
            FatigueState M = rec.M;
            double TL = clampUnit(a * rec.M.residualCapacity());
            if (dt > 0) {
                const double aMid = d.activationFn ? getActivationAt(d, rec.tCommit + 0.5 * dt) : a;
                const FatigueState Mhalf =
                    d.fatigue.advance(rec.M, clampUnit(aMid * rec.M.residualCapacity()), 0.5 * dt);
                TL = clampUnit(aMid * Mhalf.residualCapacity());
                M = d.fatigue.advance(rec.M, TL, dt);
            }
            const MuscleForceState& fs = vc.forceState[m];
            const double FCE = HillMuscle::calcContractileForce(fs, a, M.residualCapacity());
            const double F = fs.passiveForce + FCE;
            dc.activation[m] = a;
            dc.targetLoad[m] = TL;
            dc.fatigue[m] = M;
            dc.contractileForce[m] = FCE;
            dc.tension[m] = F;

            FatigueRecord& next = updValue<FatigueRecord>(updDiscreteVarUpdateValue(s, fatigueDV_[m]));
            next.M = M;
            next.tCommit = t;
            markDiscreteVarUpdateValueRealized(s, fatigueDV_[m]);

            // Eq. 4-6: point forces along the adjacent segment unit vectors.
            const SimTK::Vec3* e_G = &pc.e_G[d.firstPoint];
            for (int i = 0; i < d.numPoints; ++i) {
                const int k = d.firstPoint + i;
                const SimTK::Vec3 f_G = path_geometry::calcPointForce(e_G, d.numPoints, i, F);
                F_G[pointBody_[k]] += SimTK::SpatialVec(pc.p_BP_G[k] % f_G, f_G);
            }
        }
        markCacheValueRealized(s, dynamicsCX_);
        return 0;
    }

    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
        return calcPassiveEnergy(s);
    }

    int calcDecorativeGeometryAndAppendImpl(
        const SimTK::State& s, SimTK::Stage stage,
        SimTK::Array_<SimTK::DecorativeGeometry>& geometry) const override {
        if (stage != SimTK::Stage::Position) return 0;
        const PositionCache& pc = getPositionCache(s);
        for (const MuscleDef& d : muscles_)
            for (int i = 0; i + 1 < d.numPoints; ++i)
                geometry.push_back(SimTK::DecorativeLine(pc.p_GP[d.firstPoint + i],
                                                         pc.p_GP[d.firstPoint + i + 1])
                                       .setColor(SimTK::Red)
                                       .setLineThickness(3));
        return 0;
    }

private:
    void requireBeforeTopology(const MuscleDef& d, const char* what) const {
        if (subsystemTopologyHasBeenRealized())
            throw std::logic_error(muscleMessage(
                d.hill.getName(), std::string(what) + " must be called before realizeTopology()"));
    }
    static void checkActivation(const MuscleDef& d, double a, const std::string& where = "activation") {
        if (!(a >= 0.0 && a <= 1.0)) {
            std::ostringstream os;
            os << where << " must lie in [0, 1], got " << a;
            throw std::invalid_argument(muscleMessage(d.hill.getName(), os.str()));
        }
    }

    std::vector<MuscleDef> muscles_;
    std::vector<SimTK::MobilizedBodyIndex> pointBody_;  // flattened over all muscles
    std::vector<SimTK::Vec3> pointStation_;

    // Topology-stage indices (mutable: filled in by the const realizeTopology, Simbody style).
    mutable std::vector<SimTK::DiscreteVariableIndex> activationDV_, fatigueDV_;
    mutable SimTK::CacheEntryIndex positionCX_, velocityCX_, dynamicsCX_;
};

//==============================================================================
//                                  HANDLE
//==============================================================================
FatigueMuscleSubsystem::FatigueMuscleSubsystem(SimTK::MultibodySystem& system) {
    adoptSubsystemGuts(new Guts());
    system.addForceSubsystem(*this);
}

const FatigueMuscleSubsystem::Guts& FatigueMuscleSubsystem::getGuts() const {
    return static_cast<const Guts&>(getSubsystemGuts());
}
FatigueMuscleSubsystem::Guts& FatigueMuscleSubsystem::updGuts() {
    return static_cast<Guts&>(updSubsystemGuts());
}

int FatigueMuscleSubsystem::addMuscle(const MuscleParameters& muscle, const MusclePath& path,
                                      const FatigueParameters& fatigue,
                                      const FatigueState& initialFatigue) {
    return updGuts().addMuscle(muscle, path, fatigue, initialFatigue);
}
void FatigueMuscleSubsystem::setActivationFunction(int m, SimTK::Function* fn) {
    updGuts().setActivationFunction(m, fn);
}
void FatigueMuscleSubsystem::setDefaultActivation(int m, double a) {
    updGuts().setDefaultActivation(m, a);
}

int FatigueMuscleSubsystem::getNumMuscles() const { return getGuts().getNumMuscles(); }
const std::string& FatigueMuscleSubsystem::getMuscleName(int m) const {
    return getGuts().getDef(m).hill.getName();
}
int FatigueMuscleSubsystem::findMuscleIndex(const std::string& name) const {
    return getGuts().findMuscleIndex(name);
}
const HillMuscle& FatigueMuscleSubsystem::getHillMuscle(int m) const { return getGuts().getDef(m).hill; }
const FatigueModel& FatigueMuscleSubsystem::getFatigueModel(int m) const {
    return getGuts().getDef(m).fatigue;
}
const MusclePath& FatigueMuscleSubsystem::getPath(int m) const { return getGuts().getDef(m).path; }
bool FatigueMuscleSubsystem::hasActivationFunction(int m) const {
    return bool(getGuts().getDef(m).activationFn);
}

void FatigueMuscleSubsystem::setActivation(SimTK::State& s, int m, double a) const {
    getGuts().setActivation(s, m, a);
}
double FatigueMuscleSubsystem::getActivation(const SimTK::State& s, int m) const {
    return getGuts().getActivation(s, m);
}
void FatigueMuscleSubsystem::setFatigueState(SimTK::State& s, int m, const FatigueState& M) const {
    getGuts().setFatigueState(s, m, M);
}
const FatigueState& FatigueMuscleSubsystem::getCommittedFatigueState(const SimTK::State& s, int m) const {
    return getGuts().getRecord(s, m).M;
}
double FatigueMuscleSubsystem::getFatigueCommitTime(const SimTK::State& s, int m) const {
    return getGuts().getRecord(s, m).tCommit;
}

double FatigueMuscleSubsystem::getPathLength(const SimTK::State& s, int m) const {
    getGuts().getDef(m);
    return getGuts().getPositionCache(s).length[m];
}
double FatigueMuscleSubsystem::getFiberLength(const SimTK::State& s, int m) const {
    return getGuts().getDef(m).hill.calcFiberLength(getPathLength(s, m));
}
double FatigueMuscleSubsystem::calcMomentArm(const SimTK::State& s, int m,
                                             const SimTK::MobilizedBody& mobod,
                                             SimTK::MobilizerUIndex which) const {
    return getGuts().calcMomentArm(s, m, mobod, which);
}
SimTK::Array_<SimTK::Vec3> FatigueMuscleSubsystem::getPathPointLocations(const SimTK::State& s,
                                                                        int m) const {
    const MuscleDef& d = getGuts().getDef(m);
    const PositionCache& pc = getGuts().getPositionCache(s);
    return SimTK::Array_<SimTK::Vec3>(pc.p_GP.begin() + d.firstPoint,
                                      pc.p_GP.begin() + d.firstPoint + d.numPoints);
}

double FatigueMuscleSubsystem::getLengtheningSpeed(const SimTK::State& s, int m) const {
    getGuts().getDef(m);
    return getGuts().getVelocityCache(s).speed[m];
}
double FatigueMuscleSubsystem::getFiberVelocity(const SimTK::State& s, int m) const {
    return getForceState(s, m).fiberVelocity;
}
double FatigueMuscleSubsystem::getPassiveForce(const SimTK::State& s, int m) const {
    return getForceState(s, m).passiveForce;
}
double FatigueMuscleSubsystem::getMaxContractileForce(const SimTK::State& s, int m) const {
    return getForceState(s, m).maxContractileForce;
}
const MuscleForceState& FatigueMuscleSubsystem::getForceState(const SimTK::State& s, int m) const {
    getGuts().getDef(m);
    return getGuts().getVelocityCache(s).forceState[m];
}

double FatigueMuscleSubsystem::getTargetLoad(const SimTK::State& s, int m) const {
    getGuts().getDef(m);
    return getGuts().getDynamicsCache(s).targetLoad[m];
}
const FatigueState& FatigueMuscleSubsystem::getFatigueState(const SimTK::State& s, int m) const {
    getGuts().getDef(m);
    return getGuts().getDynamicsCache(s).fatigue[m];
}
double FatigueMuscleSubsystem::getResidualCapacity(const SimTK::State& s, int m) const {
    return getFatigueState(s, m).residualCapacity();
}
double FatigueMuscleSubsystem::getContractileForce(const SimTK::State& s, int m) const {
    getGuts().getDef(m);
    return getGuts().getDynamicsCache(s).contractileForce[m];
}
double FatigueMuscleSubsystem::getTension(const SimTK::State& s, int m) const {
    getGuts().getDef(m);
    return getGuts().getDynamicsCache(s).tension[m];
}
double FatigueMuscleSubsystem::getStress(const SimTK::State& s, int m) const {
    return getHillMuscle(m).calcStress(getContractileForce(s, m));
}
double FatigueMuscleSubsystem::getPower(const SimTK::State& s, int m) const {
    return -getTension(s, m) * getLengtheningSpeed(s, m);
}
double FatigueMuscleSubsystem::calcPassiveEnergy(const SimTK::State& s) const {
    return getGuts().calcPassiveEnergy(s);
}

}  // namespace fsim
