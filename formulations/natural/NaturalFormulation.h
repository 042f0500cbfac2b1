#pragma once
/// @file NaturalFormulation.h
/// formulations::Formulation in natural coordinates (natural_coords/, ida/). See
/// formulations/natural/README.md for what each method does and its limits.

#include "formulations/Formulation.h"
#include "formulations/natural/NaturalBuilder.h"
#include "natural_coords/Data.h"

#include <memory>
#include <string>
#include <vector>

namespace fsim::formulations::natural {

/// Throws NotSupported, naming the joint (or coupler) and the reason, for a model the natural
/// coordinates cannot express: planar and custom joints, coordinate couplers.
void checkNaturalSupport(const model::ModelDescription& desc);

class NaturalFormulation : public Formulation {
public:
    explicit NaturalFormulation(const model::ModelDescription& desc);

    std::string name() const override { return "natural"; }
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

    /// The natural-coordinate model without drivers (forward dynamics, kinematics) and its state.
    const nc::Model& freeModel() const { return free_.model; }
    const nc::Data& state() const { return *data_; }

private:
    /// Joint coordinates at time t of the driven motion: drivers' values (and rates, second
    /// derivatives), the others the description's initial angles with zero rates.
    void drivenCoordinates(double t, std::vector<double>& q, std::vector<double>& u, std::vector<double>& udot) const;
    /// Throws std::runtime_error unless every degree of freedom is driven by a supported driver.
    void requireFullyDriven();
    /// Places `data` of `model` on the driven motion at t (positions, velocities, accelerations);
    /// closed loops follow the assembly branch of the initial angles continuously in time.
    void solveDriven(const BuildResult& built, nc::Data& data, double t) const;
    /// The driven model (drivers, spherical joints as driven chains), muscles at constant
    /// activations (empty: the description's activation functions).
    BuildResult buildDriven(const std::vector<double>& activations) const;
    /// Joint reactions in description joint order from a driven solve (lambda and Jacobian set).
    void reactions(const BuildResult& built, const nc::Data& d, std::vector<JointReaction>& out) const;
    /// Joint coordinates, rates and accelerations from a solved driven state.
    void readDriven(const nc::Data& data, std::vector<double>& q, std::vector<double>& u,
                    std::vector<double>& udot) const;
    /// The angle-continuity reference for reading a driven state at t: the drivers' own q(t) for
    /// driven coordinates (so far-apart instants read the same as near ones), the last coordinates
    /// read (or the initial values) for the others.
    std::vector<double> drivenReference(double t) const;
    MuscleSample muscleSample(const nc::Data& data, int k, double activation, const FatigueState& s) const;
    Sample makeSample(nc::Data& data, const std::vector<FatigueState>& states);

    model::ModelDescription desc_;
    std::vector<CoordinateRef> layout_;
    BuildResult free_;
    std::unique_ptr<nc::Data> data_;             ///< current state (free model)
    mutable std::unique_ptr<nc::Data> scratch_;  ///< moment arms
    std::vector<double> qRef_;                   ///< last coordinates, for angle continuity
    struct DrivenCache {
        double t;
        nc::VecX q, qd, qdd;
    };
    mutable std::unique_ptr<DrivenCache> drivenCache_;  ///< last driven solve of a closed loop
    std::unique_ptr<BuildResult> kinematics_;           ///< driven model of setDrivenState, built once
    std::unique_ptr<nc::Data> kinematicsData_;          ///< its workspace
    int fullyDriven_ = -1;                              ///< cached requireFullyDriven outcome (-1 unknown)
    std::string notDrivenReason_;
    bool notDrivenUnsupported_ = false;  ///< the reason is a missing feature (NotSupported)
};

}  // namespace fsim::formulations::natural
