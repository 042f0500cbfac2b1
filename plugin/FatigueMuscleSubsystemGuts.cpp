#include "plugin/FatigueMuscleSubsystemGuts.h"

#include "fatiguesim/Version.h"

#include <Simbody.h>

#include <atomic>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fsim {

using namespace plugin_detail;

namespace {

// a and RC lie in [0, 1]; this only removes round-off (and an integrator's overshoot of the
// activation state by its error tolerance).
double clampUnit(double x) { return x < 0 ? 0 : (x > 1 ? 1 : x); }

/// The range of normalized fibre length l~ = l / l_opt over which the Hill curves describe a
/// muscle (outside it the active force-length curve is a numerical tail; warned once per muscle).
constexpr double kMinNormFiberLength = 0.5, kMaxNormFiberLength = 1.7;

std::atomic<long long> nextOwnerId{1};

/// a(tau) over a step from an activation function of time, checked against [0, 1].
class FunctionActivation : public StepActivation {
public:
    FunctionActivation(const FatigueMuscleSubsystem::Guts& g, const MuscleDef& d) : g_(g), d_(d) {}
    double calcValue(double tau) const override { return g_.calcInputAt(d_, tau); }

private:
    const FatigueMuscleSubsystem::Guts& g_;
    const MuscleDef& d_;
};

/// a(tau) constant over the step (activation in the State).
class ConstantActivation : public StepActivation {
public:
    explicit ConstantActivation(double a) : a_(a) {}
    double calcValue(double) const override { return a_; }

private:
    double a_;
};

/// a(tau) on the straight line from (t0, a0) to (t1, a1) (activation dynamics).
class LinearActivation : public StepActivation {
public:
    LinearActivation(double t0, double a0, double t1, double a1) : t0_(t0), a0_(a0), t1_(t1), a1_(a1) {}
    double calcValue(double tau) const override {
        if (!(t1_ > t0_)) return a1_;
        return clampUnit(a0_ + (a1_ - a0_) * (tau - t0_) / (t1_ - t0_));
    }

private:
    double t0_, a0_, t1_, a1_;
};

}  // namespace

FatigueMuscleSubsystem::Guts::Guts() : SimTK::ForceSubsystem::Guts("FatigueMuscleSubsystem", FSIM_VERSION) {}

FatigueMuscleSubsystem::Guts* FatigueMuscleSubsystem::Guts::cloneImpl() const {
    Guts* g = new Guts(*this);
    g->system_ = nullptr;  // the clone belongs to another system: found again at its topology
    g->matter_ = nullptr;
    return g;
}

std::string FatigueMuscleSubsystem::Guts::muscleMessage(const std::string& name, const std::string& what) {
    return "FatigueMuscleSubsystem: muscle '" + name + "': " + what;
}

// ---------------------------------------------------------------- realize
int FatigueMuscleSubsystem::Guts::realizeSubsystemTopologyImpl(SimTK::State& s) const {
    const int nm = int(muscles_.size());
    const int np = int(pointBody_.size());
    system_ = &getMultibodySystem();
    matter_ = &system_->getMatterSubsystem();
    movingPoints_ = false;
    for (const MusclePathPoint& p : pointDefs_) movingPoints_ = movingPoints_ || p.movingQ >= 0;
    ownerId_ = nextOwnerId++;
    ownerDV_ = allocateDiscreteVariable(s, SimTK::Stage::Instance, new SimTK::Value<long long>(ownerId_));
    inputDV_.assign(nm, SimTK::DiscreteVariableIndex());
    fatigueDV_.assign(nm, SimTK::DiscreteVariableIndex());
    zOfMuscle_.assign(nm, -1);
    lengthWarned_.assign(nm, 0);
    int nz = 0;
    for (int m = 0; m < nm; ++m)
        if (muscles_[m].activationDynamics) zOfMuscle_[m] = nz++;
    if (nz > 0) {
        SimTK::Vector z0(nz);
        for (int m = 0; m < nm; ++m)
            if (zOfMuscle_[m] >= 0) z0[zOfMuscle_[m]] = muscles_[m].defaultActivation;
        allocateZ(s, z0);
    }
    for (int m = 0; m < nm; ++m) {
        inputDV_[m] = allocateDiscreteVariable(s, SimTK::Stage::Dynamics,
                                               new SimTK::Value<double>(muscles_[m].defaultActivation));
        FatigueRecord r;
        r.M = muscles_[m].initialFatigue;
        r.aCommit = muscles_[m].defaultActivation;
        fatigueDV_[m] = allocateAutoUpdateDiscreteVariable(s, SimTK::Stage::Dynamics,
                                                           new SimTK::Value<FatigueRecord>(r), SimTK::Stage::Dynamics);
    }
    PositionCache pc;
    pc.p_GP.resize(np);
    pc.p_BP_G.resize(np);
    pc.e_G.resize(np);
    pc.length.resize(nm);
    pc.effBody.resize(totalEff_);
    pc.effP_GP.resize(totalEff_);
    pc.effP_BP_G.resize(totalEff_);
    pc.effE_G.resize(totalEff_);
    pc.effDp_G.assign(totalEff_, SimTK::Vec3(0));
    pc.effU.assign(totalEff_, -1);
    pc.dp_G.assign(np, SimTK::Vec3(0));
    pc.pointU.assign(np, -1);
    pc.effCount.assign(nm, 0);
    for (const MuscleDef& d : muscles_) pc.wrapWork.push_back(d.wrapWork);
    // The bodies whose pose and velocity the paths read (points and wrap surfaces).
    const int nb = matter_->getNumBodies();
    std::vector<char> onPath(nb, 0);
    for (SimTK::MobilizedBodyIndex b : pointBody_) onPath[b] = 1;
    for (const MuscleDef& d : muscles_)
        for (const MusclePathWrap& w : d.path.getWraps()) onPath[w.body] = 1;
    pathBodies_.clear();
    for (int b = 0; b < nb; ++b)
        if (onPath[b]) pathBodies_.push_back(SimTK::MobilizedBodyIndex(b));
    pc.X_GB.assign(nb, SimTK::Transform());
    positionCX_ = allocateCacheEntry(s, SimTK::Stage::Position, new SimTK::Value<PositionCache>(pc));
    VelocityCache vc;
    vc.speed.resize(nm);
    vc.forceState.resize(nm);
    vc.V_GB.assign(nb, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    velocityCX_ = allocateCacheEntry(s, SimTK::Stage::Velocity, new SimTK::Value<VelocityCache>(vc));
    DynamicsCache dc;
    for (auto* v : {&dc.activation, &dc.excitation, &dc.targetLoad, &dc.contractileForce, &dc.tension}) v->resize(nm);
    dc.fatigue.resize(nm);
    dc.fatiguePieces.resize(nm);
    dynamicsCX_ = allocateCacheEntry(s, SimTK::Stage::Dynamics, new SimTK::Value<DynamicsCache>(dc));
    return 0;
}

void FatigueMuscleSubsystem::Guts::checkFiberLength(const SimTK::State& s, int m, double L) const {
    const MuscleDef& d = muscles_[m];
    const double ls = d.hill.getParameters().tendonSlackLength;
    const double x = d.hill.calcFiberLengthAlongTendon(L);
    if (!(x > 0)) {
        std::ostringstream os;
        os << "the fibre length along the tendon L - l_s is " << x << " m <= 0 at t = " << s.getTime()
           << " s: path length " << L << " m, tendon slack length " << ls
           << " m (the tendon slack length must be shorter than the muscle-tendon path)";
        fail<std::invalid_argument>(muscleMessage(d.hill.getName(), os.str()));
    }
    const double lNorm = d.hill.calcFiberLength(L) / d.hill.getParameters().optimalFiberLength;
    if ((lNorm < kMinNormFiberLength || lNorm > kMaxNormFiberLength) && !lengthWarned_[m]) {
        lengthWarned_[m] = 1;
        std::cerr << "FatigueMuscleSubsystem: warning: muscle '" << d.hill.getName()
                  << "': normalized fibre length l~ = " << lNorm << " at t = " << s.getTime() << " s is outside ["
                  << kMinNormFiberLength << ", " << kMaxNormFiberLength
                  << "], where the Hill curves describe a muscle (path length " << L << " m, tendon slack length " << ls
                  << " m); warned once per muscle\n";
    }
}

int FatigueMuscleSubsystem::Guts::realizeSubsystemPositionImpl(const SimTK::State& s) const {
    const SimTK::SimbodyMatterSubsystem& matter = this->matter();
    PositionCache& pc = updValue<PositionCache>(updCacheEntry(s, positionCX_));
    const int np = int(pointBody_.size());
    for (SimTK::MobilizedBodyIndex b : pathBodies_) pc.X_GB[b] = matter.getMobilizedBody(b).getBodyTransform(s);
    for (int k = 0; k < np; ++k) {
        const SimTK::Transform& X_GB = pc.X_GB[pointBody_[k]];
        const MusclePathPoint& pd = pointDefs_[k];
        if (pd.movingQ < 0) {
            pc.p_BP_G[k] = X_GB.R() * pointStation_[k];
        } else {
            const SimTK::MobilizedBody& mb = matter.getMobilizedBody(pd.movingMobod);
            const double q = mb.getOneQ(s, SimTK::MobilizerQIndex(pd.movingQ));
            SimTK::Vec3 station, dstation;
            for (int c = 0; c < 3; ++c) {
                station[c] = pd.location[c]->value(q);
                dstation[c] = pd.location[c]->derivative(q);
            }
            pc.p_BP_G[k] = X_GB.R() * station;
            pc.dp_G[k] = X_GB.R() * dstation;
            pc.pointU[k] = mb.getFirstUIndex(s) + pd.movingQ;
        }
        pc.p_GP[k] = X_GB.p() + pc.p_BP_G[k];
    }
    for (int m = 0; m < int(muscles_.size()); ++m) {
        const MuscleDef& d = muscles_[m];
        pc.length[m] =
            path_geometry::calcLengthAndDirections(&pc.p_GP[d.firstPoint], d.numPoints, &pc.e_G[d.firstPoint]);
        if (!d.generalPath) {
            for (int i = 0; i < d.numPoints; ++i) {
                pc.effBody[d.firstEff + i] = pointBody_[d.firstPoint + i];
                pc.effP_GP[d.firstEff + i] = pc.p_GP[d.firstPoint + i];
                pc.effP_BP_G[d.firstEff + i] = pc.p_BP_G[d.firstPoint + i];
                pc.effE_G[d.firstEff + i] = pc.e_G[d.firstPoint + i];
            }
            pc.effCount[m] = d.numPoints;
        } else {
            try {
                pc.length[m] = plugin_detail::calcWrappedPath(
                    pc.wrapWork[m], matter, s, &pc.p_GP[d.firstPoint], &pointBody_[d.firstPoint],
                    &pc.p_BP_G[d.firstPoint], &pc.dp_G[d.firstPoint], &pc.pointU[d.firstPoint], d.numPoints,
                    &pc.effBody[d.firstEff], &pc.effP_GP[d.firstEff], &pc.effP_BP_G[d.firstEff], &pc.effE_G[d.firstEff],
                    &pc.effDp_G[d.firstEff], &pc.effU[d.firstEff], pc.effCount[m]);
            } catch (const std::runtime_error& e) {
                fail<std::runtime_error>(muscleMessage(d.hill.getName(), e.what()));
            }
        }
        checkFiberLength(s, m, pc.length[m]);
    }
    markCacheValueRealized(s, positionCX_);
    return 0;
}

int FatigueMuscleSubsystem::Guts::realizeSubsystemVelocityImpl(const SimTK::State& s) const {
    const SimTK::SimbodyMatterSubsystem& matter = this->matter();
    const PositionCache& pc = getPositionCache(s);
    VelocityCache& vc = updValue<VelocityCache>(updCacheEntry(s, velocityCX_));
    for (SimTK::MobilizedBodyIndex b : pathBodies_) vc.V_GB[b] = matter.getMobilizedBody(b).getBodyVelocity(s);
    for (int m = 0; m < int(muscles_.size()); ++m) {
        const MuscleDef& d = muscles_[m];
        double speed = 0;
        SimTK::Vec3 v_prev(0);
        for (int i = 0; i < pc.effCount[m]; ++i) {
            const int k = d.firstEff + i;
            const SimTK::SpatialVec& V_GB = vc.V_GB[pc.effBody[k]];
            SimTK::Vec3 v_GP = V_GB[1] + V_GB[0] % pc.effP_BP_G[k];
            if (pc.effU[k] >= 0) v_GP += pc.effDp_G[k] * s.getU()[pc.effU[k]];
            if (i > 0) speed += SimTK::dot(pc.effE_G[k - 1], v_GP - v_prev);
            v_prev = v_GP;
        }
        vc.speed[m] = speed;
        vc.forceState[m] = d.hill.calcForceState(pc.length[m], speed);
    }
    markCacheValueRealized(s, velocityCX_);
    return 0;
}

int FatigueMuscleSubsystem::Guts::realizeSubsystemDynamicsImpl(const SimTK::State& s) const {
    const SimTK::MultibodySystem& mbs = this->mbs();
    const PositionCache& pc = getPositionCache(s);
    const VelocityCache& vc = getVelocityCache(s);
    DynamicsCache& dc = updValue<DynamicsCache>(updCacheEntry(s, dynamicsCX_));
    SimTK::Vector_<SimTK::SpatialVec>& F_G = mbs.updRigidBodyForces(s, SimTK::Stage::Dynamics);
    // Only a moving path point adds a mobility force (addInPathForces); without one the
    // system's mobility forces are not touched.
    SimTK::Vector& mobilityForces =
        movingPoints_ ? mbs.updMobilityForces(s, SimTK::Stage::Dynamics) : noMobilityForces_;
    const double t = s.getTime();
    for (int m = 0; m < int(muscles_.size()); ++m) {
        const MuscleDef& d = muscles_[m];
        const double input = d.activationFn ? calcInputAt(d, t) : getValue<double>(getDiscreteVariable(s, inputDV_[m]));
        const int iz = zOfMuscle_[m];
        const double a = iz >= 0 ? clampUnit(getZ(s)[iz]) : input;
        const FatigueRecord& rec = getValue<FatigueRecord>(getDiscreteVariable(s, fatigueDV_[m]));
        const double tc = std::isnan(rec.tCommit) ? t : rec.tCommit;
        const double dt = t - tc;
        if (dt < 0) {
            std::ostringstream os;
            os << "state time " << t << " is earlier than the fatigue commit time " << rec.tCommit
               << " (reset the fatigue state with setFatigueState)";
            fail<std::logic_error>(muscleMessage(d.hill.getName(), os.str()));
        }
        // The fatigue state at t from the commit, TL = a RC solved to the fatigue accuracy
        // (FatigueCoupling.h), with a(tau) over the step from its source.
        CoupledStep step;
        if (iz >= 0) {
            step = advanceCoupled(d.fatigue, rec.M, tc, dt, LinearActivation(tc, rec.aCommit, t, a), fatigueAccuracy_);
        } else if (d.activationFn) {
            step = advanceCoupled(d.fatigue, rec.M, tc, dt, FunctionActivation(*this, d), fatigueAccuracy_);
        } else if (a == 0.0 && dt > 0) {
            // At rest TL = a RC = 0 whatever RC is: TL is constant over the step, so one
            // FatigueModel::advance is exact (the coupled pieces would reproduce it to round-off).
            step.M = d.fatigue.advance(rec.M, 0.0, dt);
            step.targetLoad = 0.0;
            step.pieces = 1;
        } else {
            step = advanceCoupled(d.fatigue, rec.M, tc, dt, ConstantActivation(a), fatigueAccuracy_);
        }
        if (dt == 0) step.targetLoad = clampUnit(a * rec.M.residualCapacity());
        const MuscleForceState& fs = vc.forceState[m];
        const double FCE = HillMuscle::calcContractileForce(fs, a, step.M.residualCapacity());
        const double F = fs.passiveForce + FCE;
        dc.activation[m] = a;
        dc.excitation[m] = input;
        dc.targetLoad[m] = step.targetLoad;
        dc.fatigue[m] = step.M;
        dc.fatiguePieces[m] = step.pieces;
        dc.contractileForce[m] = FCE;
        dc.tension[m] = F;

        // Activation dynamics (first order): da/dt = (u - a) / tau, tau = tau_act while u > a,
        // tau_deact otherwise.
        if (iz >= 0) {
            const double tau = input > a ? d.tauActivation : d.tauDeactivation;
            updZDot(s)[iz] = (input - a) / tau;
        }

        FatigueRecord& next = updValue<FatigueRecord>(updDiscreteVarUpdateValue(s, fatigueDV_[m]));
        next.M = step.M;
        next.tCommit = t;
        next.aCommit = a;
        markDiscreteVarUpdateValueRealized(s, fatigueDV_[m]);

        // Eq. 4-6: point forces along the adjacent segment unit vectors.
        addInPathForces(pc, m, F, F_G, mobilityForces);
    }
    markCacheValueRealized(s, dynamicsCX_);
    return 0;
}

void FatigueMuscleSubsystem::Guts::addInPathForces(const PositionCache& pc, int m, double T,
                                                   SimTK::Vector_<SimTK::SpatialVec>& F_G,
                                                   SimTK::Vector& mobilityForces) const {
    const MuscleDef& d = muscles_[m];
    const SimTK::Vec3* e_G = &pc.effE_G[d.firstEff];
    const int ne = pc.effCount[m];
    for (int i = 0; i < ne; ++i) {
        const int k = d.firstEff + i;
        const SimTK::Vec3 f_G = path_geometry::calcPointForce(e_G, ne, i, T);
        F_G[pc.effBody[k]] += SimTK::SpatialVec(pc.effP_BP_G[k] % f_G, f_G);
        if (pc.effU[k] >= 0) mobilityForces[pc.effU[k]] += SimTK::dot(f_G, pc.effDp_G[k]);
    }
}

int FatigueMuscleSubsystem::Guts::calcDecorativeGeometryAndAppendImpl(
    const SimTK::State& s, SimTK::Stage stage, SimTK::Array_<SimTK::DecorativeGeometry>& geometry) const {
    if (stage != SimTK::Stage::Position) return 0;
    const PositionCache& pc = getPositionCache(s);
    for (int m = 0; m < int(muscles_.size()); ++m)
        for (int i = 0, k = muscles_[m].firstEff; i + 1 < pc.effCount[m]; ++i, ++k)
            geometry.push_back(
                SimTK::DecorativeLine(pc.effP_GP[k], pc.effP_GP[k + 1]).setColor(SimTK::Red).setLineThickness(3));
    return 0;
}

double FatigueMuscleSubsystem::Guts::calcInputAt(const MuscleDef& d, double t) const {
    // Called several times per realize (the fatigue coupling samples a(tau) inside a step): one
    // argument vector per thread instead of an allocation per call, the message built only for
    // a value outside [0, 1].
    thread_local SimTK::Vector arg(1);
    arg[0] = t;
    const double a = d.activationFn->calcValue(arg);
    if (!(a >= 0.0 && a <= 1.0)) {
        std::ostringstream os;
        os << (d.activationDynamics ? "excitation" : "activation") << " function at t = " << t << " s";
        checkUnit(d, a, os.str());
    }
    return a;
}

void FatigueMuscleSubsystem::Guts::checkUnit(const MuscleDef& d, double a, const std::string& what) const {
    if (!(a >= 0.0 && a <= 1.0)) {
        std::ostringstream os;
        os << what << " must lie in [0, 1], got " << a;
        fail<std::invalid_argument>(muscleMessage(d.hill.getName(), os.str()));
    }
}

}  // namespace fsim
