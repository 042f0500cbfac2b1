#pragma once
/// @file ForwardDynamics.h
/// Forward dynamics (paper Sec. 2.2): the EoM of Eq. 3/10 as an initial-value problem, with two
/// stabilisations.
///
/// ## Index-1 with Baumgarte stabilisation, explicit RK4 (stepBaumgarteRK4)
/// Accelerations from M q'' + Phi_q^T lambda = g, Phi_q q'' = gamma - 2 alpha Phi' - beta^2 Phi
/// (Phi' = Phi_q q' + Phi_t), solved by the index-1 augmented Lagrangian iteration
///   (M + a Phi_q^T Phi_q) q''_{i+1} = g - Phi_q^T lambda_i + a Phi_q^T gamma_B,
///   lambda_{i+1} = lambda_i + a (Phi_q q''_{i+1} - gamma_B),
/// (implemented in residual form, so round-off of the solve is corrected by the next
/// iteration), which converges to the minimum-norm multipliers and tolerates redundant
/// constraints; a = 1e6 * max diag(M) by default. RK4 is explicit: with muscles, whose damping
/// dF/dL' is large, it needs steps below ~1 ms.
///
/// ## Index-3 augmented Lagrangian with mass-orthogonal projections, trapezoidal rule
/// (Bayo & Ledesma 1996; de Jalon & Bayo Ch. 5; stepAugmentedLagrangian). With
///   q'_{n+1} = 2/h q_{n+1} - qhat',   qhat'  = 2/h q_n + q'_n,
///   q''_{n+1} = 4/h^2 q_{n+1} - qhat'', qhat'' = 4/h^2 q_n + 4/h q'_n + q''_n,
/// Newton iterations on f(q) = h^2/4 [M q'' + Phi_q^T (alpha Phi + lambda) - g] = 0 with the
/// approximate tangent A = M + h^2/4 alpha Phi_q^T Phi_q + sum over muscles of
/// (h/2 dF/dL' + h^2/4 max(0, dF/dL)) G G^T (G: unit-tension generalised force; the muscles'
/// damping dF/dL' ~ 5 F0 / (v_max l_opt) makes the iteration diverge for h > ~2 ms without it),
/// factorised once per step at the
/// predictor and refreshed only when an iteration contracts by less than 4 (modified Newton),
/// and lambda_{i+1} = lambda_i + alpha Phi,
/// then projections of the velocities and accelerations, minimising the kinetic metric
/// (1/2 (v - v*)^T M (v - v*) subject to the velocity / acceleration constraints):
///   A q' = M q'* - h^2/4 alpha Phi_q^T Phi_t,   A q'' = M q''* + h^2/4 alpha Phi_q^T gamma
/// (A without the muscle terms), iterated as augmented-Lagrangian updates until the constraint
/// is met to round-off (the single solve leaves an O(M / (h^2/4 alpha)) residual).
/// alpha = 4e4 * max diag(M) / h^2 by default (h^2/4 alpha = 1e4 max diag M).
/// Both report constraint violation and energy (report()).
///
/// ## Error-controlled embedded Runge-Kutta 5(4) with projections (AdaptiveIntegrator)
/// The exact index-1 accelerations (computeAccelerations with alpha = beta = 0) integrated by the
/// Dormand-Prince 5(4) pair (FSAL: six force evaluations per accepted step), together with any
/// extra first-order states y' = f(t, q, q', y) the caller's forces depend on (the muscles'
/// fatigue states). The step is controlled on the local error estimate of (q, q', y), weighted
/// RMS with weights accuracy * (1 + |x_i|): accepted when the norm is <= 1, next step
/// h 0.9 norm^(-1/5) (within [0.2, 5] h). Positions and velocities drift from the constraints by
/// the truncation error; after an accepted step whose |Phi|_inf or |Phi_q q' + Phi_t|_inf
/// exceeds projectionTolerance (default min(1e-9, 0.01 accuracy)) they are projected back in the
/// kinetic metric (Newton on the positions, then the velocities), with the factorisation of the
/// step's last evaluation: no extra force evaluation (the next step starts from the projected q'
/// and the unprojected state's q'', which differ by the order of the correction).

#include "natural_coords/Data.h"

#include <functional>

namespace fsim::nc {

struct BaumgarteOptions {
    double alpha = 10.0;   ///< [1/s]  velocity feedback (Phi'' + 2 alpha Phi' + beta^2 Phi = 0)
    double beta = 10.0;    ///< [1/s]  position feedback
    double penalty = 0.0;  ///< a of the index-1 iteration [kg]; 0: automatic
    int maxIterations = 20;
    double tolerance = 1e-12;  ///< on |Phi_q q'' - gamma_B|_inf relative to (1 + |gamma_B|_inf)
};

struct AugmentedLagrangianOptions {
    double penalty = 0.0;  ///< alpha [kg/s^2]; 0: automatic (see file comment)
    int maxIterations = 30;
    double tolerance = 1e-11;  ///< Newton stops when |dq|_inf <= tolerance (1 + |q|_inf)
};

/// Accelerations and multipliers at the current state (index-1 iteration with the Baumgarte
/// terms of opt; alpha = beta = 0 gives the exact index-1 accelerations). Evaluates
/// constraints and forces. Iterates until |Phi_q q'' - gamma_B|_inf <= tolerance (1 +
/// |gamma_B|_inf) and q'' is converged to 1e-12 (1 + |q''|_inf): the last update is that small,
/// or the contraction theta of the last two updates bounds the error left, theta / (1 - theta)
/// |dq''| (warm-started from data.qdd and data.lambda, two iterations in forward dynamics).
void computeAccelerations(const Model& model, Data& data, const BaumgarteOptions& opt = {});

/// One RK4 step of the Baumgarte-stabilised index-1 EoM; data.t advances by h. Leaves qdd and
/// lambda at the new state.
void stepBaumgarteRK4(const Model& model, Data& data, double h, const BaumgarteOptions& opt = {});

/// One trapezoidal index-3 augmented-Lagrangian step with projections; data.t advances by h.
/// The state must be consistent (q, q' assembled, q'' from computeAccelerations) on the first
/// call. Throws std::runtime_error naming the time and the residual if Newton does not converge.
/// Returns the Newton iterations.
int stepAugmentedLagrangian(const Model& model, Data& data, double h, const AugmentedLagrangianOptions& opt = {});

struct AdaptiveOptions {
    double accuracy = 1e-8;            ///< relative local error per step (see file comment)
    double maxStep = 0.05;             ///< [s]
    double minStep = 1e-10;            ///< [s] below it advanceTo throws
    double projectionTolerance = 0.0;  ///< on |Phi|_inf and the velocity violation; 0: 0.01 accuracy
    int maxSteps = 100000000;          ///< per advanceTo call
};

/// Dormand-Prince 5(4) integrator of the index-1 EoM and extra states (file comment). Holds its
/// stage storage, so stepping allocates nothing.
class AdaptiveIntegrator {
public:
    /// Called before every force evaluation with its time and extra states y: sets the inputs of
    /// the forces that depend on them in data (e.g. residual capacities) and writes y' to ydot
    /// (sized like y). May be empty when there are no extra states.
    using Prepare = std::function<void(Data&, double t, const VecX& y, VecX& ydot)>;
    /// Called after every accepted step [t0, t1], the state at t1 (projected) in data and extra().
    using Accepted = std::function<void(Data&, double t0, double t1, const VecX& y)>;

    AdaptiveIntegrator(const Model& model, Data& data, const AdaptiveOptions& opt = {});
    /// Starts from the state in data (q, q' consistent) and the extra states y0: evaluates the
    /// derivatives at data.t.
    void initialize(const VecX& y0, const Prepare& prepare);
    /// Advances data.t to exactly tEnd with error-controlled steps (the last one shortened).
    /// Throws std::runtime_error naming the time when the step falls below minStep.
    void advanceTo(double tEnd, const Prepare& prepare, const Accepted& accepted);
    const VecX& extra() const { return y_; }

    long steps() const { return steps_; }
    long rejected() const { return rejected_; }
    long evaluations() const { return evaluations_; }
    long projections() const { return projections_; }

private:
    void evaluate(const Prepare& prepare, double t, const VecX& y, VecX& ydot);
    void project();
    const Model& model_;
    Data& d_;
    AdaptiveOptions opt_;
    BaumgarteOptions exact_;
    double h_ = 0;  ///< proposed next step
    bool initialized_ = false;
    VecX q0_, qd0_, kq_[7], kv_[7], errQ_, errV_;
    VecX y_, y0_, ys_, ky_[7], errY_, dq_, zero_, mx_;
    long steps_ = 0, rejected_ = 0, evaluations_ = 0, projections_ = 0;
};

struct DynamicsReport {
    double time = 0;
    double kinetic = 0, potential = 0, energy = 0;  ///< [J]
    double positionViolation = 0;                   ///< |Phi|_inf [m or 1]
    double velocityViolation = 0;                   ///< |Phi_q q' + Phi_t|_inf [m/s or 1/s]
};
DynamicsReport report(const Model& model, Data& data);

}  // namespace fsim::nc
