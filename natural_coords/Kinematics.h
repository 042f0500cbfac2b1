#pragma once
/// @file Kinematics.h
/// Kinematic analysis (de Jalon & Bayo Ch. 3): positions by Newton-Raphson on Phi(q, t) = 0
/// from a guess, then velocities from Phi_q q' = -Phi_t and accelerations from
/// Phi_q q'' = gamma (Eq. 3). Every linear step is a minimum-norm (Euclidean) correction of the
/// current iterate, dx = pinv(Phi_q) r, so redundant constraints (a closed four-bar) and
/// systems with free degrees of freedom are both handled: for a fully driven system the result
/// is unique; with free degrees of freedom it is the solution closest to the guess.
/// pinv is applied by iterated Tikhonov regularisation: (eps I + Phi_q^T Phi_q) dx_{k+1} =
/// eps dx_k + Phi_q^T r, which converges to pinv(Phi_q) r (factor eps/(eps + sigma^2) per
/// iteration on each singular value sigma); eps = 1e-8 * (1 + max diag Phi_q^T Phi_q).

#include "natural_coords/Data.h"

#include <stdexcept>
#include <string>

namespace fsim::nc {

/// Thrown when positions cannot be assembled; what() names the time, the iterations, the
/// residual norm and the worst constraint row.
class AssemblyError : public std::runtime_error {
public:
    AssemblyError(const std::string& what, double residual) : std::runtime_error(what), residual_(residual) {}
    /// |Phi|_inf at the last iterate [m or 1].
    double residual() const { return residual_; }

private:
    double residual_;
};

struct KinematicsOptions {
    double tolerance = 1e-11;  ///< on |Phi|_inf [m or 1]
    int maxIterations = 50;
    /// Refinement steps of each Newton-Raphson correction (minimumNormCorrection). Where the
    /// constraints determine q uniquely (a fully driven model, e.g. the IDA) one step is enough:
    /// it is the Newton step up to the regularisation (Data::minNormRegularization, which such a
    /// caller may also lower), and the iteration converges to the
    /// same q. Where they do not (forward dynamics) the refined steps keep the correction
    /// minimum-norm.
    int correctionSteps = 12;
};

/// Newton-Raphson from data.q at time t (sets data.t). Returns the iterations used; throws
/// AssemblyError if |Phi|_inf > tolerance after maxIterations or the iteration diverges.
int assemblePositions(const Model& model, Data& data, double t, const KinematicsOptions& opt = {});
/// data.qd <- the minimum-norm correction of data.qd satisfying Phi_q q' = -Phi_t.
void solveVelocities(const Model& model, Data& data);
/// data.qdd <- the minimum-norm correction of data.qdd satisfying Phi_q q'' = gamma.
void solveAccelerations(const Model& model, Data& data);
/// Second-order Taylor prediction of the state at tNew from the state in data (data.t, q, q',
/// q''): q += dt q' + dt^2/2 q'', q' += dt q''. A good Newton-Raphson guess for the next frame
/// of a frame loop (typically one iteration fewer). Does not change data.t.
void predictState(Data& data, double tNew);
/// The three in sequence at time t. Returns the position iterations.
int solveKinematics(const Model& model, Data& data, double t, const KinematicsOptions& opt = {});

/// Assembles and factorises data.A = eps I + Phi_q^T Phi_q from the current Jacobian, unless it
/// already holds that factorisation for the same (t, q): velocities, accelerations and inverse
/// dynamics at one configuration share one factorisation. The Jacobian must be current
/// (evaluateConstraints at data.t, data.q).
void prepareMinimumNorm(Data& data);
/// x <- x + pinv(Phi_q) (rhs - Phi_q x) (calls prepareMinimumNorm). Returns refinement steps.
int minimumNormCorrection(Data& data, const VecX& rhs, VecX& x, int maxSteps = 12);

/// |Phi|_inf and |Phi_q q' + Phi_t|_inf at the state in data (evaluates the constraints).
double positionViolation(const Model& model, Data& data);
double velocityViolation(const Model& model, Data& data);

}  // namespace fsim::nc
