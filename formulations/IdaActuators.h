#pragma once
/// @file IdaActuators.h
/// The description's coordinate actuators (model::CoordinateActuator: reserves, residuals) as
/// unknowns of the static optimization, the same way in both formulations.
///
/// Actuator k is one more unknown x = u_k, its control [-], after the muscles' activations. It
/// enters the equation of motion of its coordinate q_c exactly as that coordinate's driver effort
/// does, scaled by its optimal force: a generalised force tau_k = F_opt,k u_k [N m, or N on a
/// translational coordinate] along q_c. Bounds: [min_control, max_control] (either may be
/// infinite), in every cost.
///
/// A driver on an actuated coordinate has its effort bounded, |tau_d| <= eps (model::Driver::eps,
/// 1e-3 N m by default), whatever its bounded_effort says: the actuator carries that coordinate's
/// load, as in OpenSim, where a coordinate has no force besides its actuators' (a pelvis driver
/// no muscle spans is otherwise free and would take the residual at no cost).
///
/// Cost term w |u_k|^p, p the activations' exponent (activationCostExponent, CostWeight.h):
///   - OpenSim's conventions (--opensim-so, sum a^p over all actuators): w = 1, as OpenSim's
///     StaticOptimization treats a CoordinateActuator like a muscle;
///   - a2, a3, force_p: w = 1 (u is already force over its scale, as a or F / F0 is);
///   - sigma3 (sum of stress cubed, Pa^3): w = sigma_max^3, sigma_max the largest specific
///     tension F0 / PCSA of the model's muscles (0.6 MPa without muscles): a reserve at control u
///     costs what the strongest-per-area muscle costs at activation u, so the reserves do not take
///     the load for free.

#include "formulations/Formulation.h"
#include "model/ModelDescription.h"

#include <string>
#include <vector>

namespace fsim::formulations {

class IdaActuators {
public:
    struct Column {
        std::string name;
        int layoutIndex = -1;  ///< coordinateLayout() index of the actuated coordinate
        int joint = -1, coordinate = 0;
        double optimalForce = 1.0;  ///< F_opt [N m or N]
        double lower = 0.0, upper = 0.0;
    };

    /// Throws std::runtime_error naming the actuator when its coordinate is not in the layout.
    IdaActuators(const model::ModelDescription& desc, const IdaOptions& options);

    int size() const { return static_cast<int>(columns_.size()); }
    /// Whether an actuator acts on coordinate `coordinate` of joint `joint`.
    bool actuates(int joint, int coordinate) const;
    /// Whether driver d's effort is bounded by its eps in the static optimization: its own
    /// bounded_effort, or an actuator on its coordinate (see above).
    bool boundedDriver(const model::Driver& d) const { return d.boundedEffort || actuates(d.jointIndex, d.coordinate); }
    const std::vector<Column>& columns() const { return columns_; }
    double exponent() const { return exponent_; }
    double weight() const { return weight_; }

    /// Bounds and cost weights of the unknowns x[first .. first + size()) (frame problem arrays of
    /// the optimizer's size n).
    void setBounds(double* lower, double* upper, double* weights, int first) const;
    /// Exponents of the same unknowns.
    void setExponents(std::vector<double>& exponents, int first) const;
    /// frame.actuators from the solution x (control u, force F_opt u).
    void appendSamples(const double* x, int first, IdaFrame& frame) const;

private:
    std::vector<Column> columns_;
    double exponent_ = 2.0, weight_ = 1.0;
};

}  // namespace fsim::formulations
