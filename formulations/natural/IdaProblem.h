#pragma once
/// @file IdaProblem.h
/// The equality constraints A x = b of one natural-coordinate IDA frame, in one of two forms with
/// the same solutions (NaturalIda.cpp builds the rest of the frame: bounds, weights, fatigue).
///
/// - Full (the paper's Eq. 15, 22): x = [lambda (m); a (nm); u (na)],
///     Phi_q^T lambda - chi^T RC a - F_u grad(Phi_d)^T u = g_ext + g_PE - M q''   (n rows).
///   Every constraint multiplier is an unknown: the reactions of every joint and the rigid-body
///   rows' internal forces, which carry no cost. Needed for closed loops and for reaction
///   penalties (a group term on a joint's multipliers).
/// - Joint space (nc::JointSpace): x = [lambda_d (nd, one per driver); a; u]; R^T times the rows
///   above, with R = dq/dtheta the velocity transformation of the driven tree:
///     lambda_d - (R^T chi^T) RC a - F_u u = R^T (g_ext + g_PE - M q'')              (nd rows),
///   R^T Phi_q^T = [0 I] removing every multiplier but the drivers', and an actuator's column
///   becoming -F_u on its driver's row. (R^T chi^T)_jk is the moment arm of muscle k about driver
///   j times F^_CE (in N m): the system Simbody's formulation solves, built in O(bodies). The
///   reactions follow from each subtree's wrench balance once a and u are known.
/// Variables are numbered drivers (or multipliers), activations, actuators in both forms.

#include "ida/StaticOptimizer.h"
#include "natural_coords/Data.h"
#include "natural_coords/Model.h"

#include <memory>
#include <vector>

namespace fsim::formulations::natural {

/// A coordinate actuator of the IDA (IdaActuators.h): it acts as an effort F u on one driver's angle.
struct ActuatorColumn {
    int driver = -1;          ///< nc driver index
    double optimalForce = 0;  ///< F_u [N m]
};

class IdaProblem {
public:
    virtual ~IdaProblem() = default;

    int numVariables() const { return numVariables_; }
    int numEqualities() const { return numEqualities_; }
    /// The structural non-zeros of A, in the order fill() writes FrameProblem::jacobianValues.
    const std::vector<int>& jacobianRows() const { return jr_; }
    const std::vector<int>& jacobianCols() const { return jc_; }
    /// The variable of nc driver k's multiplier (its effort is -x).
    int driverVariable(int k) const { return driverVariable_[static_cast<std::size_t>(k)]; }
    int activationVariable(int muscle) const { return firstActivation_ + muscle; }
    int firstActuator() const { return firstActuator_; }
    /// Whether this is the joint-space form.
    virtual bool jointSpace() const = 0;

    /// A's values and b at the frame in d (kinematics solved, computeForces and M q'' in d.Mqdd
    /// done), with RC per muscle; b leaves g_PE out when noPassive.
    virtual void fill(const nc::Data& d, const std::vector<double>& RC, bool noPassive, ida::FrameProblem& f) = 0;
    /// d.jointReactions and d.driverEfforts of the solution x of the frame last filled.
    virtual void calcReactions(nc::Data& d, const std::vector<double>& x, const std::vector<double>& RC,
                               bool noPassive) = 0;

protected:
    int numVariables_ = 0, numEqualities_ = 0, firstActivation_ = 0, firstActuator_ = 0;
    std::vector<int> jr_, jc_, driverVariable_;
};

std::unique_ptr<IdaProblem> makeFullProblem(const nc::Model& model, const nc::Data& d,
                                            const std::vector<ActuatorColumn>& actuators);
/// Throws std::invalid_argument (nc::JointSpace) when the model is not a fully driven tree.
std::unique_ptr<IdaProblem> makeJointSpaceProblem(const nc::Model& model, const nc::Data& d,
                                                  const std::vector<ActuatorColumn>& actuators);

}  // namespace fsim::formulations::natural
