#pragma once
/// @file FunctionMobilizers.h
/// The description's planar and custom joints and its coordinate couplers in Simbody.
///
/// - planar -> MobilizedBody::Planar: Rz(q0), then the origin of M at (q1, q2, 0) in F; u = dq/dt.
/// - custom -> MobilizedBody::FunctionBased (u = dq/dt), whose six functions are the joint's
///   rotations (in order, a body-fixed sequence) and translations (along axes of F), each its
///   core::CoordinateFunction of its coordinate (CoordinateFunctionAdapter). Simbody needs three
///   independent rotation axes and three independent translation axes: the axes the joint leaves
///   out are filled with independent ones that carry a constant zero. A custom joint without
///   coordinates is a Weld at its constant transform (Simbody's custom mobilizers need a mobility).
/// - coupler -> Constraint::CoordinateCoupler with g(q_dep, q_ind) = q_dep - f(q_ind) = 0.

#include "model/ModelDescription.h"

#include <Simbody.h>

namespace fsim::formulations::simbody {

/// f(x) of a core::CoordinateFunction as a SimTK::Function of its coordinate (one argument), or
/// of nothing (zero arguments) for a constant axis. Derivatives to order 2, zero above.
class CoordinateFunctionAdapter : public SimTK::Function {
public:
    CoordinateFunctionAdapter(core::CoordinateFunction f, int arguments) : f_(std::move(f)), n_(arguments) {}
    SimTK::Real calcValue(const SimTK::Vector& x) const override { return f_.evaluate(n_ ? x[0] : 0.0, 0); }
    SimTK::Real calcDerivative(const SimTK::Array_<int>& components, const SimTK::Vector& x) const override;
    int getArgumentSize() const override { return n_; }
    int getMaxDerivativeOrder() const override { return 2; }
    SimTK::Function* clone() const override { return new CoordinateFunctionAdapter(f_, n_); }

private:
    core::CoordinateFunction f_;
    int n_;
};

/// The mobilizer of a planar or custom joint (the caller mounts the others).
SimTK::MobilizedBodyIndex addFunctionMobilizer(SimTK::MobilizedBody& parent, const SimTK::Transform& X_PF,
                                               const SimTK::Body& body, const SimTK::Transform& X_BM,
                                               const model::Joint& joint, SimTK::MobilizedBody::Direction dir);

/// The constraint of a coupler; `dependent` and `independent` are the mobilizers of its two joints.
SimTK::ConstraintIndex addCoupler(SimTK::SimbodyMatterSubsystem& matter, const model::CoordinateCoupler& coupler,
                                  SimTK::MobilizedBodyIndex dependent, SimTK::MobilizedBodyIndex independent);

}  // namespace fsim::formulations::simbody
