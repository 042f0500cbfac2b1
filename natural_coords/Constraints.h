#pragma once
/// @file Constraints.h
/// Evaluation of the constraint vector Phi(q, t) (Eq. 1), its Jacobian Phi_q (analytic),
/// Phi_t and the acceleration right-hand side gamma of Phi_q q'' = gamma (Eq. 3):
///   gamma = -(Phi_q q')_q q' - 2 Phi_qt q' - Phi_tt.
/// The primitive rows (Model.h, ConstraintRow) and their formulas, with a = sum_i a_i e^A_i the
/// global direction of a body-fixed direction (a constant on ground):
/// - PointComponent k:  Phi = (r_A + sum a_i e^A_i)_k - (r_B + sum b_i e^B_i)_k      [m]
///   linear; Phi_t = 0; gamma = 0.
/// - Dot:  Phi = a . b - value                                                       [1]
///   dPhi/de^A_i = a_i b, dPhi/de^B_i = b_i a; gamma = -2 a' . b'.
/// - Driver:  w = s cos(theta) - c sin(theta),  Phi = u . w = sin(angle - theta)      [1]
///   dPhi/de^A_i = u_i w, dPhi/de^B_i = (s_i cos - c_i sin) u,
///   Phi_t = -theta' u . (s sin + c cos),
///   gamma = -[2 u' . w' + u . (-2 theta' (s' sin + c' cos) - theta'' (s sin + c cos)
///              - theta'^2 (s cos - c sin))],  w' = s' cos - c' sin - theta' (s sin + c cos).
/// Everything reads Data::t, q, qd and writes Data::phi, jac, phit, gamma; no allocation.

#include "natural_coords/Data.h"

#include <Eigen/SparseCore>

namespace fsim::nc {

/// Phi, Phi_q, Phi_t and gamma at (data.t, data.q, data.qd).
void evaluateConstraints(const Model& model, Data& data);

/// out = Phi_q v (m) and out = Phi_q^T y (n), from the last evaluateConstraints.
void applyJacobian(const Data& data, const VecX& v, VecX& out);
void applyJacobianTranspose(const Data& data, const VecX& y, VecX& out);
/// Phi_q as an explicit sparse matrix (allocates; for reporting and the static optimizer).
Eigen::SparseMatrix<double> assembleJacobian(const Data& data);

/// Phi_q of constraint row r with respect to the 12 coordinates of `body`; nullptr if the row
/// does not involve it.
const double* rowGradient(const Data& data, int row, int body);

/// Joint angle `coordinate` of joint j [rad] from the configuration (see Model.h), in (-pi, pi];
/// 0 for spherical and weld joints (no angles defined).
double jointAngle(const Model& model, const Data& data, int joint, int coordinate = 0);
/// The gradient of that angle with respect to the natural coordinates of the joint's parent and
/// child bodies (12 values each; left untouched for ground), and its rate d angle/dt from data.qd.
/// Revolute and universal joints only (std::invalid_argument otherwise).
double jointAngleGradient(const Model& model, const Data& data, int joint, int coordinate, double* gParent,
                          double* gChild);

/// Global position [m] of a body point (body kGround: the point itself), and its velocity.
Vec3d pointPosition(const Data& data, int body, const Vec3& p);
Vec3d pointVelocity(const Data& data, int body, const Vec3& p);
/// Global direction of a body-fixed direction.
Vec3d direction(const Data& data, int body, const Vec3& d);

}  // namespace fsim::nc
