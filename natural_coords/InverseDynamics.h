#pragma once
/// @file InverseDynamics.h
/// Inverse dynamics (paper Sec. 2.3): with the motion (q, q', q'') known, the first branch of
/// Eq. 10 gives Phi_q^T lambda = g - M q'' (n equations, m unknowns). The multipliers are the
/// minimum-norm solution lambda = pinv(Phi_q^T) (g - M q'') (unique when no constraint is
/// redundant); it is computed as lambda = Phi_q y with (eps I + Phi_q^T Phi_q) iterated to
/// Phi_q^T Phi_q y = g - M q'' (iterated Tikhonov; lambda does not depend on which y).
/// g includes muscle tensions F_PE + a RC F^_CE with a = each muscle's activation(t) (0 by
/// default: passive only). The static optimizer needs the split form of Eq. 12 instead: see
/// FramePieces.
///
/// From lambda (constraint force on the system: -Phi_q^T lambda):
/// - joint reaction on the child: Q = -sum over the joint's rows (dPhi_r/dq_child)^T lambda_r,
///   reduced to a wrench: force F = Q_r, moment about the body origin sum_k e_k x Q_{e_k}, moved
///   to the joint centre; ground axes, N and N*m (JointReaction).
/// - driver effort: torque tau = -lambda_driver [N*m] about the driven axis, acting on the child
///   (DriverEffort).

#include "natural_coords/Data.h"

#include <Eigen/SparseCore>

namespace fsim::nc {

/// lambda, jointReactions, driverEfforts, Mqdd and idaResidual from data.t, q, qd, qdd
/// (call solveKinematics first for a driven model). Evaluates constraints and forces.
void inverseDynamics(const Model& model, Data& data);

/// Reactions and driver efforts from data.lambda and the current Jacobian (also used after
/// forward dynamics).
void computeReactions(const Model& model, Data& data);

/// The unit axis [ground axes] a driver's angle turns about, right-handed: revolute z_P,
/// universal angle 0 x_P, angle 1 y_C (Model.h); its effort is a torque about it.
Vec3d driverAxis(const Model& model, const Data& data, int driver);

/// Wrench (force, moment about `point`) equivalent to a generalised force Q on one body.
void wrenchFromGeneralisedForce(const Data& data, int body, const double* Q, const Vec3d& point, Vec3d& force,
                                Vec3d& moment);

/// What the static optimizer needs per frame (Eq. 12-16):
///   [Phi_q^T  -chi^T] [lambda; a] = gExt + gPE - M q''.
/// The fatigued form multiplies chi row m by RC_m (Eq. 22).
struct FramePieces {
    Eigen::SparseMatrix<double> PhiqT;  ///< n x m
    Eigen::MatrixXd chi;                ///< nm x n
    Eigen::VectorXd gPE, Mqdd, gExt;    ///< n
    std::vector<int> driverRows;        ///< row of each driver in lambda (for Eq. 17)
};
/// Evaluates constraints and forces at the state in data and returns the pieces (allocates).
FramePieces framePieces(const Model& model, Data& data);

}  // namespace fsim::nc
