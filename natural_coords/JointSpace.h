#pragma once
/// @file JointSpace.h
/// The joint-space form of a fully driven tree's equations of motion in natural coordinates.
///
/// Let theta be the driven joint angles (one per driver) and R = dq/dtheta (n x nd) the velocity
/// transformation: column k is the motion of the system when angle k turns at unit rate with the
/// other angles fixed. On a tree that motion is a rigid rotation of the driven joint's child and
/// everything outboard of it (its subtree) about the driven axis a_k through the joint centre p_k
/// (Model.h: revolute z_P; universal angle 1 about x_P, angle 2 about y_C), so for a subtree body
///   dr/dtheta_k = a_k x (r - p_k),   de_i/dtheta_k = a_k x e_i,
/// and R satisfies Phi_q R = [0; I]: zero on the rigid-body and joint rows, the identity on the
/// driver rows (Phi = sin(angle - theta), dPhi/d angle = 1 where the driver holds).
///
/// Multiplying Phi_q^T lambda = Q by R^T therefore eliminates every multiplier but the drivers':
/// lambda_d = R^T Q. For any generalised force Q (12 values per body) the product is a sum of
/// moments, computed in O(bodies) without forming R:
///   (R^T Q)_k = a_k . sum over subtree bodies B of (r_B - p_k) x F_B + sum_i e_i^B x Q_{e_i}^B,
/// with F_B = Q_r^B, i.e. the axis component of the moment about p_k of Q's wrench on the subtree.
/// The static optimizer uses this to pose each frame on the drivers alone (the system Simbody
/// solves), and recovers each joint's reaction from the wrench balance of its subtree
/// (calcReactions).
///
/// Model/Data split as in the rest of natural_coords: the constructor finds the tree (constant);
/// update() reads the frame's axes and centres from a Data; no allocation after construction.

#include "natural_coords/Data.h"
#include "natural_coords/Model.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace fsim::nc {

class JointSpace {
public:
    /// Why `model` has no joint-space form, or "" when it has one: every body must be the child
    /// of exactly one joint, the joints must reach ground without a loop, and every joint must be
    /// a weld or fully driven (revolute with its driver, universal with both).
    static std::string unsupportedReason(const Model& model);

    /// Throws std::invalid_argument with unsupportedReason when it is not "".
    explicit JointSpace(const Model& model);

    int numDrivers() const { return static_cast<int>(driverChild_.size()); }

    /// Reads each driver's axis a_k and centre p_k [m] at data.q. Call once per configuration,
    /// before the products below.
    void update(const Model& model, const Data& data);

    /// out[k] = (R^T Q)_k for an n-vector Q [units of Q times m]; O(bodies).
    void project(const Data& data, const VecX& Q, double* out);

    /// The drivers whose angle changes muscle k's length (ascending): those of the joints between
    /// bodies of its path (Data::muscleBodies, and ground when the path touches it). For every
    /// other driver (R^T Q)_k is zero for the muscle's generalised force, which is internal to the
    /// bodies it acts on.
    const std::vector<int>& muscleDrivers(int muscle) const { return muscleDrivers_[static_cast<std::size_t>(muscle)]; }
    /// out[j] = (R^T Q)_{muscleDrivers(muscle)[j]} for a generalised force given compactly on the
    /// muscle's bodies: 12 values per body at blocks + 12 s for its slots s (Data::chiBlocks or
    /// Data::unitTensionBlocks).
    void projectMuscle(const Data& data, int muscle, const double* blocks, double* out) const;

    /// Joint reactions and driver efforts (Data::jointReactions, Data::driverEfforts) from the
    /// total generalised force Q = Phi_q^T lambda = g - M q'' of the solved frame and the drivers'
    /// multipliers lambdaDriver (size numDrivers): the reaction on joint j's child c is the wrench
    /// of the joint rows, -(W_subtree(c)(Q) - W_c(driver rows of j)), reported at the joint centre
    /// as computeReactions does; the driver torque is -lambda. O(bodies).
    void calcReactions(const Model& model, Data& data, const VecX& Q, const double* lambdaDriver);

    /// R itself (n x nd, dense; allocates): for checks.
    Eigen::MatrixXd calcVelocityTransformation(const Data& data) const;

private:
    using Wrench = std::array<double, 6>;  // force, moment about the ground origin
    void bodyWrench(const Data& data, int body, const double* Q, Wrench& w) const;
    double axisMoment(int driver, const Wrench& w) const;
    /// subtree_[b] = the wrench of Q on body b and everything outboard of it.
    void accumulateSubtrees(const Data& data, const VecX& Q);

    std::vector<int> parentBody_;                 // per body: the parent's body index, kGround at the root
    std::vector<int> parentJoint_;                // per body: the joint whose child it is
    std::vector<int> outwardOrder_;               // bodies, every parent before its children
    std::vector<int> driverChild_;                // per driver: its joint's child body
    std::vector<int> driverJoint_;                // per driver
    std::vector<std::vector<int>> jointDrivers_;  // per joint: its drivers
    std::vector<Vec3d> axis_, centre_;            // per driver, from update()
    std::vector<Wrench> subtree_;                 // per body: workspace of project/calcReactions
    std::vector<std::vector<int>> muscleDrivers_;
    /// Per muscle, per entry of muscleDrivers: the muscle's slots (relative to its first) that lie
    /// in the driver's subtree, flattened: slotStart_[k][j] .. slotStart_[k][j + 1) in slots_[k].
    std::vector<std::vector<int>> slotStart_, slots_;
    mutable std::vector<Wrench> slotWrench_;  // workspace of projectMuscle
};

}  // namespace fsim::nc
