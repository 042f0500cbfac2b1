#pragma once
/// @file SimbodyFormulation.h
/// formulations/Formulation.h implemented with Simbody and the plugin (internal header; users call
/// makeSimbodyFormulation()). Two systems are built from the one description (SimbodyBuilder.h):
///
/// - the FDA system: no driver constraints, muscles follow their activation functions a(t);
///   used by simulate() and setState();
/// - the ID system: drivers as PrescribedMotion constraints, activations as discrete variables;
///   used by setDrivenState(), calcInverseDynamics() and runStaticOptimization().
///
/// calcPointLocation() etc. answer for whichever system was placed last.

#include "formulations/Formulation.h"
#include "formulations/simbody/SimbodyBuilder.h"

#include <memory>
#include <string>
#include <vector>

namespace fsim::formulations::simbody {

class SimbodyFormulation : public Formulation {
public:
    explicit SimbodyFormulation(const model::ModelDescription& desc);

    std::string name() const override { return "simbody"; }
    const model::ModelDescription& description() const override { return desc_; }

    void setState(double t, const std::vector<double>& q, const std::vector<double>& u) override;
    Sample setDrivenState(double t) override;
    Vec3 calcPointLocation(int body, const Vec3& p_B) const override;
    Vec3 calcPointVelocity(int body, const Vec3& p_B) const override;
    double calcMuscleLength(int muscle) const override;
    double calcMuscleLengtheningSpeed(int muscle) const override;
    double calcMomentArm(int muscle, int coordinate) const override;

    void simulate(const SimulationOptions& options, const std::function<bool(const Sample&)>& observer) override;
    InverseDynamicsSample calcInverseDynamics(double t, const std::vector<double>& activations) override;
    IdaSummary runStaticOptimization(const IdaOptions& options,
                                     const std::function<bool(const IdaFrame&)>& observer) override;

    /// For tests: the two systems and their working states.
    const SimbodyModel& fdaModel() const { return *fda_; }
    const SimbodyModel& idModel() const { return *id_; }
    const SimTK::State& currentState() const { return *curState_; }

private:
    // Description coordinates (layout order) from a state at Velocity stage; closure-joint
    // coordinates are computed from the bodies' relative pose.
    void layoutQU(const SimbodyModel& m, const SimTK::State& s, std::vector<double>& q, std::vector<double>& u) const;
    // Description udot (layout order) from a state at Acceleration stage; closure-joint
    // coordinates: revolute (alpha_C - alpha_P) . z, others NaN.
    std::vector<double> layoutUDot(const SimbodyModel& m, const SimTK::State& s) const;
    // Places the ID state on the driven motion at t (Velocity stage, loops assembled).
    void placeDriven(double t);
    // Throws naming the coordinates the drivers leave free (IDA and ID need a fully driven model).
    void requireFullyDriven(const char* what) const;
    // Enables or disables the drivers' PrescribedMotion constraints in the ID state. The static
    // optimization disables them while every mobility is driven once (nothing there reads their
    // multipliers or errors); calcInverseDynamics, which needs them, enables them again, also when
    // an IDA observer calls it in the middle of a run.
    void setDriversEnabled(bool on);
    // Activation and fatigue state of every muscle (an empty activation vector: all zero).
    void setMuscleInputs(const SimbodyModel& m, SimTK::State& s, const std::vector<double>& a,
                         const std::vector<FatigueState>& fatigue) const;
    // Joint reactions at a state realized to Acceleration (Formulation.h convention).
    std::vector<JointReaction> calcReactions(const SimbodyModel& m, const SimTK::State& s) const;
    /// A tree joint's reaction (force, moment on the child at its joint-frame origin) from the
    /// mobilizer reaction atM (per mobilized body), with the moment's components along the
    /// joint's rotation axes removed: Simbody includes the mobility forces (the drivers' efforts)
    /// there; an ideal joint's own reaction is workless.
    JointReaction treeJointReaction(const SimbodyModel& m, const SimTK::State& s, int joint,
                                    const SimTK::Vector_<SimTK::SpatialVec>& atM) const;
    MuscleSample muscleSample(const SimbodyModel& m, const SimTK::State& s, int muscle, bool dynamics) const;
    // The sample of the FDA state s (realized to Dynamics) handed to a simulate() observer.
    Sample fdaSample(const SimTK::State& s) const;
    void checkState(const std::vector<double>& v, const char* what) const;

    model::ModelDescription desc_;
    std::vector<CoordinateRef> layout_;
    std::unique_ptr<SimbodyModel> fda_, id_;
    SimTK::State fdaState_, idState_;
    const SimbodyModel* cur_ = nullptr;
    const SimTK::State* curState_ = nullptr;
    double lastDrivenTime_ = 0.0;
    bool driversDisabled_ = false;               ///< see setDriversEnabled
    mutable unsigned long muscleInputSets_ = 0;  ///< calls of setMuscleInputs so far
    std::string undriven_;                       ///< empty when the drivers determine the motion
};

}  // namespace fsim::formulations::simbody
