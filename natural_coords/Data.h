#pragma once
/// @file Data.h
/// The reusable workspace of one Model (Pinocchio's Model/Data split): state, constraint
/// values and Jacobian, forces, analysis results and every scratch vector/matrix the analyses
/// need, all sized once here so that the step/frame loops do not allocate. A Data belongs to
/// one Model: construct it after the model is complete (it captures the sizes and the pattern).
/// The initial q is Model::initialGuess(); qd, qdd, lambda start at zero.
///
/// Layout of the constraint Jacobian Phi_q (m x n, Eq. 3): row r touches at most two bodies;
/// `jac(r, 0..11)` is dPhi_r/dq of body `rowBody[r][0]`, `jac(r, 12..23)` that of `rowBody[r][1]`
/// (-1 when absent). Use applyJacobian / applyJacobianTranspose / assembleJacobian (Constraints.h)
/// rather than the raw layout.

#include "natural_coords/LinearAlgebra.h"
#include "natural_coords/Model.h"
#include "natural_coords/PathWrapping.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace fsim::nc {

using VecX = Eigen::VectorXd;
using Vec3d = Eigen::Vector3d;

/// Reaction of a joint on its child body, exerted by the parent, in ground axes: force [N] and
/// moment [N*m] about the joint centre `point` [m]. Excludes the joint's driver torque.
struct JointReaction {
    Vec3d force = Vec3d::Zero();
    Vec3d moment = Vec3d::Zero();
    Vec3d point = Vec3d::Zero();
};

/// Effort of a driver on the child body of its joint: torque [N*m] about `axis` (unit, ground
/// axes, right-hand rule) = -lambda of the driver row.
struct DriverEffort {
    double torque = 0;
    Vec3d axis = Vec3d::Zero();
};

class Data {
public:
    explicit Data(const Model& model);

    int n = 0, m = 0, nm = 0;

    // ---- state ----
    double t = 0;
    VecX q, qd, qdd;  ///< [12 nb]
    VecX lambda;      ///< constraint multipliers [m], units of (force) / (unit of Phi_r)

    // ---- constraints (Constraints.h) ----
    VecX phi, phit, gamma;  ///< Phi, dPhi/dt, acceleration right-hand side (Eq. 3)
    JacobianRows jac;
    std::vector<std::array<int, 2>> rowBody;

    // ---- forces (Forces.h) ----
    VecX gExt;                    ///< gravity + point forces [N, N*m per unit vector coordinate]
    VecX gPE;                     ///< passive muscle forces, sum F_PE unitTension (Eq. 13)
    VecX g;                       ///< total applied: gExt + sum (F_PE + a RC F^_CE) unitTension (Eq. 9)
    Eigen::MatrixXd unitTension;  ///< [nm x n] generalised force of 1 N muscle tension (Eq. 5-6)
    Eigen::MatrixXd chi;          ///< [nm x n] rows g^_CE = F^_CE unitTension (Eq. 13)
    /// The same two rows per muscle, compact: only the 12 coordinates of each body on the
    /// muscle's path are non-zero, so computeForces writes only those (O(path) per muscle; the
    /// dense rows above are zero elsewhere from construction on and never touched there).
    /// Muscle k's bodies are muscleBodies[muscleBodyStart[k] .. muscleBodyStart[k + 1]) (distinct,
    /// ascending, ground left out); slot s = muscleBodyStart[k] + j holds that body's 12 values at
    /// unitTensionBlocks / chiBlocks [12 s .. 12 s + 11]. Read them with muscleGradient /
    /// muscleUnitTension (Forces.h).
    std::vector<int> muscleBodyStart;  ///< [nm + 1]
    std::vector<int> muscleBodies;
    VecX unitTensionBlocks, chiBlocks;  ///< [12 muscleBodies.size()]
    /// Per path point of every muscle (flattened in muscle order, pathPointStart[k] the first of
    /// muscle k): its slot in the blocks above, -1 for a point on ground.
    std::vector<int> pathPointStart, pathPointSlot;
    VecX pathLength, pathSpeed;  ///< [m], [m/s] per muscle
    VecX activation;             ///< per muscle, as used by the last computeForces
    VecX residualCapacity;       ///< RC per muscle (Eq. 21-22), 1 unless the caller sets it
    VecX tension;                ///< F per muscle [N]
    VecX tensionRate;            ///< dF/dL' per muscle [N s/m] (>= 0; the muscle's damping)
    VecX tensionStiffness;       ///< dF/dL per muscle [N/m]
    std::vector<MuscleForceState> muscleState;

    // ---- inverse dynamics (InverseDynamics.h) ----
    VecX Mqdd;                                  ///< M q''
    std::vector<JointReaction> jointReactions;  ///< per joint
    std::vector<DriverEffort> driverEfforts;    ///< per driver
    double idaResidual = 0;                     ///< |Phi_q^T lambda - (g - M q'')|_inf [N or N*m]

    // ---- diagnostics of the last analysis ----
    int iterations = 0;

    // ---- workspace (no allocation in loops) ----
    SystemMatrix A;  ///< D + c Phi_q^T Phi_q, block Cholesky (LinearAlgebra.h)
    /// eps I + Phi_q^T Phi_q for the minimum-norm solves (kinematics, inverse dynamics): the
    /// same matrix without the muscle blocks, which only the forward dynamics' rank-one terms
    /// fill; on a tree with muscles over several joints those blocks and their fill-in made
    /// most of the factorisation (full-body model: 28.6e6 instructions per IDA frame).
    SystemMatrix minNormA;
    /// minNormA holds eps I + Phi_q^T Phi_q factorised at (minNormT, minNormQ) (see prepareMinimumNorm).
    bool minNormValid = false;
    double minNormT = 0;
    /// eps = minNormRegularization (1 + max diag Phi_q^T Phi_q) in the minimum-norm solves. Each
    /// refinement step shrinks the residual by about eps / sigma_min(Phi_q)^2; sigma_min falls
    /// with the length of a chain (at N = 64 planar links one step gains only ~1e-2 with 1e-8,
    /// six steps per solve), so a caller whose Phi_q has full column rank (a fully driven model:
    /// q, q', q'' unique, e.g. the IDA) may lower it; the converged answers are the same. Keep the
    /// default where Phi_q^T Phi_q is singular (forward dynamics: eps sets the minimum norm).
    double minNormRegularization = 1e-8;
    double minNormUsedRegularization = 0;  ///< the value A was factorised with
    /// Let a refined minimum-norm solve (minimumNormCorrection with more than one step) iterate
    /// with the factorisation of an earlier (t, q), refreshed once a step shrinks the residual
    /// less than tenfold. Only where Phi_q has full column rank (fully driven: q', q'' unique,
    /// so the iteration's fixed point does not depend on the metric it was made with); the IDA's
    /// velocities and accelerations then reuse the factorisation of the frame's position
    /// correction, one factorisation per frame instead of two.
    bool minNormReuse = false;
    VecX minNormQ;
    VecX wn1, wn2, wn3, wn4, wn5;         ///< n-sized scratch
    VecX wm1, wm2;                        ///< m-sized scratch
    VecX rkQ, rkQd, rkK[4], rkKd[4];      ///< RK4 stages
    VecX qhatd, qhatdd;                   ///< trapezoidal-rule predictors
    std::vector<Vec3d> pathPos, pathVel;  ///< muscle path points
    /// Per muscle: the wrapping workspace (PathWrapping.h; empty for a muscle without wraps), and the
    /// path points' positions for the queries on a const Data (musclePathLength, potentialEnergy):
    /// scratch, so mutable, sized once.
    mutable std::vector<MuscleWrapWork> wrapWork;
    mutable std::vector<Vec3d> queryPos;
};

}  // namespace fsim::nc
