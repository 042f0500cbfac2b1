#pragma once
/// @file FatigueMuscleSubsystemGuts.h
/// The implementation side of FatigueMuscleSubsystem (Simbody's handle/Guts pattern): the muscle
/// definitions, the state variables and caches each muscle owns, and the realize methods.
/// Users include FatigueMuscleSubsystem.h only.
#include "plugin/FatigueCoupling.h"
#include "plugin/FatigueMuscleSubsystem.h"
#include "plugin/MuscleWrapping.h"

#include <simbody/internal/ForceSubsystemGuts.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace fsim {

namespace plugin_detail {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The value held in a Simbody AbstractValue of type T (a discrete variable or a cache entry).
/// A static_cast: the subsystem allocates every one of its values with its type, and Simbody's
/// Value<T>::downcast (a dynamic_cast) cost a fifth of a forward-dynamics step.
template <class T>
const T& getValue(const SimTK::AbstractValue& v) {
    return static_cast<const SimTK::Value<T>&>(v).get();
}
template <class T>
T& updValue(SimTK::AbstractValue& v) {
    return static_cast<SimTK::Value<T>&>(v).upd();
}

/// The auto-update discrete variable of one muscle: committed fatigue state, its time, and the
/// activation at that time (the start of the straight line used with activation dynamics).
struct FatigueRecord {
    FatigueState M;
    double tCommit = kNaN;  // NaN: not committed yet, no time has elapsed
    double aCommit = 0;
};

/// Position-stage cache, flattened over all path points (offsets in MuscleDef::firstPoint).
struct PositionCache {
    std::vector<SimTK::Vec3> p_GP;    // point locations in Ground
    std::vector<SimTK::Vec3> p_BP_G;  // body origin to point, expressed in Ground
    std::vector<SimTK::Vec3> e_G;     // segment unit vectors (point i -> i+1; last per path unused)
    std::vector<double> length;       // per muscle
    // The path as the forces see it (MusclePath.h): points and tangent points, flattened with
    // room MuscleDef::maxEff per muscle (offsets MuscleDef::firstEff), effCount used per muscle.
    std::vector<SimTK::Vec3> dp_G;  // per point: R_GB dp_BS/dq of a moving point, else 0
    std::vector<int> pointU;        // per point: the system u a moving point follows, else -1
    std::vector<SimTK::MobilizedBodyIndex> effBody;
    std::vector<SimTK::Vec3> effP_GP, effP_BP_G, effE_G, effDp_G;
    std::vector<int> effU;
    std::vector<int> effCount;
    std::vector<MuscleWrapWork> wrapWork;  // per muscle (empty for a muscle without wraps)
    // X_GB of each body a path point or wrap surface is on (indexed by MobilizedBodyIndex; the
    // others unset), read from the matter once per realization instead of once per point.
    std::vector<SimTK::Transform> X_GB;
};

struct VelocityCache {
    std::vector<double> speed;  // per muscle
    std::vector<MuscleForceState> forceState;
    std::vector<SimTK::SpatialVec> V_GB;  // per body, as PositionCache::X_GB
};

struct DynamicsCache {
    std::vector<double> activation, excitation, targetLoad, contractileForce, tension;
    std::vector<FatigueState> fatigue;  // M(t)
    std::vector<int> fatiguePieces;
};

struct MuscleDef {
    HillMuscle hill;
    FatigueModel fatigue;
    FatigueState initialFatigue;
    MusclePath path;
    double defaultActivation = 0;
    std::shared_ptr<const SimTK::Function> activationFn;
    bool activationDynamics = false;
    double tauActivation = 0.01, tauDeactivation = 0.04;  // [s]
    int firstPoint = 0;
    int numPoints = 0;
    bool generalPath = false;  // wraps, conditional or moving points: the polyline of MuscleWrapping.h
    int firstEff = 0;          // polyline slots (points + 2 per wrap) in the position cache
    int maxEff = 0;
    MuscleWrapWork wrapWork{};  // the prototype copied into each State's cache
};

}  // namespace plugin_detail

class FatigueMuscleSubsystem::Guts : public SimTK::ForceSubsystem::Guts {
public:
    using MuscleDef = plugin_detail::MuscleDef;
    using FatigueRecord = plugin_detail::FatigueRecord;
    using PositionCache = plugin_detail::PositionCache;
    using VelocityCache = plugin_detail::VelocityCache;
    using DynamicsCache = plugin_detail::DynamicsCache;

    Guts();
    Guts* cloneImpl() const override;

    // topology
    MuscleIndex addMuscle(const MuscleParameters& mp, const MusclePath& path, const FatigueParameters& fp,
                          const FatigueState& initial);
    void setActivationFunction(int m, SimTK::Function* fn);
    void setDefaultActivation(int m, double a);
    void setActivationDynamics(int m, bool on, double tauAct, double tauDeact);
    int findMuscleIndex(const std::string& name) const;
    int getNumMuscles() const { return int(muscles_.size()); }
    /// The muscle's definition; std::out_of_range naming `method` unless 0 <= m < getNumMuscles().
    const MuscleDef& getDef(int m, const char* method = nullptr) const;
    MuscleDef& updDef(int m, const char* method);

    /// Throws std::logic_error naming `method` unless the state was made by this subsystem's
    /// system (its realizeTopology(), or a copy) and is realized at least to `stage`.
    void checkState(const SimTK::State& s, SimTK::Stage stage, const char* method) const;

    // state access
    void setActivation(SimTK::State& s, int m, double a) const;
    void setExcitation(SimTK::State& s, int m, double u) const;
    double getActivation(const SimTK::State& s, int m) const;
    double getExcitation(const SimTK::State& s, int m) const;
    const FatigueRecord& getRecord(const SimTK::State& s, int m) const;
    void setFatigueState(SimTK::State& s, int m, const FatigueState& M) const;

    double getFatigueAccuracy() const { return fatigueAccuracy_; }
    void setFatigueAccuracy(double tol) const;
    const std::string& getLastError() const { return lastError_; }
    void clearLastError() const { lastError_.clear(); }

    // caches
    const PositionCache& getPositionCache(const SimTK::State& s) const;
    const VelocityCache& getVelocityCache(const SimTK::State& s) const;
    const DynamicsCache& getDynamicsCache(const SimTK::State& s) const;

    double calcMomentArm(const SimTK::State& s, int m, const SimTK::MobilizedBody& mobod,
                         SimTK::MobilizerUIndex which) const;
    double calcPassiveEnergy(const SimTK::State& s) const;
    /// Eq. 4-6 for muscle m at tension T: adds its point forces to F_G (per body) and a moving
    /// point's share to the mobility forces (FatigueMuscleSubsystem::addInPathForces).
    void addInPathForces(const PositionCache& pc, int m, double T, SimTK::Vector_<SimTK::SpatialVec>& F_G,
                         SimTK::Vector& mobilityForces) const;

    // realize
    int realizeSubsystemTopologyImpl(SimTK::State& s) const override;
    int realizeSubsystemPositionImpl(const SimTK::State& s) const override;
    int realizeSubsystemVelocityImpl(const SimTK::State& s) const override;
    int realizeSubsystemDynamicsImpl(const SimTK::State& s) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override { return calcPassiveEnergy(s); }
    int calcDecorativeGeometryAndAppendImpl(const SimTK::State& s, SimTK::Stage stage,
                                            SimTK::Array_<SimTK::DecorativeGeometry>& geometry) const override;

    /// Records `message` as the last error (getLastError()) and throws it as `Exception`.
    template <class Exception>
    [[noreturn]] void fail(const std::string& message) const {
        lastError_ = message;
        throw Exception(message);
    }
    /// "FatigueMuscleSubsystem: muscle 'name': what".
    static std::string muscleMessage(const std::string& name, const std::string& what);

    /// The muscle's activation (or, with activation dynamics, excitation) function at t, checked
    /// against [0, 1] (the error names the muscle, the time and the value).
    double calcInputAt(const MuscleDef& d, double t) const;

private:
    void requireBeforeTopology(const MuscleDef& d, const char* what) const;
    void checkUnit(const MuscleDef& d, double a, const std::string& what) const;
    void checkFiberLength(const SimTK::State& s, int m, double L) const;

    std::vector<MuscleDef> muscles_;
    std::vector<SimTK::MobilizedBodyIndex> pointBody_;  // flattened over all muscles
    std::vector<SimTK::Vec3> pointStation_;
    std::vector<MusclePathPoint> pointDefs_;  // flattened like pointBody_: conditions, moving points
    int totalEff_ = 0;
    mutable std::vector<SimTK::MobilizedBodyIndex> pathBodies_;  // distinct bodies of points and wraps
    // The system and its matter subsystem, looked up once per topology instead of by two
    // dynamic_casts in every realize call (null in a clone until its topology is realized).
    mutable const SimTK::MultibodySystem* system_ = nullptr;
    mutable const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;
    mutable bool movingPoints_ = false;       // a path point moves with a coordinate (mobility forces)
    mutable SimTK::Vector noMobilityForces_;  // passed to addInPathForces when none can arise
    const SimTK::MultibodySystem& mbs() const { return system_ ? *system_ : getMultibodySystem(); }
    const SimTK::SimbodyMatterSubsystem& matter() const { return matter_ ? *matter_ : mbs().getMatterSubsystem(); }

    // Topology-stage indices (mutable: filled in by the const realizeTopology, Simbody style).
    mutable std::vector<SimTK::DiscreteVariableIndex> inputDV_, fatigueDV_;
    mutable std::vector<int> zOfMuscle_;            // index into this subsystem's z, or -1
    mutable SimTK::DiscreteVariableIndex ownerDV_;  // holds ownerId_: which system made the State
    mutable long long ownerId_ = 0;
    mutable SimTK::CacheEntryIndex positionCX_, velocityCX_, dynamicsCX_;
    mutable std::vector<char> lengthWarned_;
    mutable double fatigueAccuracy_ = 1e-8;
    mutable std::string lastError_;
};

}  // namespace fsim
