#pragma once
/// @file StaticOptimizer.h
/// The formulation-free static optimizer of the inverse dynamics analysis (paper Sec. 2.4;
/// docs/design.md "What a frame of the IDA does").
///
/// Per frame it solves
///
///   minimise   f(x) = sum_i w_i |x_i|^{p_i}  +  sum_g W_g || R_g x_{I_g} ||^2          (Eq. 20+)
///   subject to A x = b                                                          (Eq. 15, 16)
///              l <= x <= u                                                      (Eq. 17-19)
///
/// - x is whatever the formulation chooses: in natural coordinates x = [lambda; a] (Eq. 14), in
///   joint space [driver efforts; a]. This library never knows which.
/// - A is sparse with a sparsity pattern fixed when the ProblemStructure is built; its values, b,
///   the bounds and the weights change every frame (FrameProblem).
/// - The separable term covers sum sigma^3 (p = 3, w = (RC F^_CE / PCSA)^3 on each activation),
///   sum a^2, sum a^3 and sum (F/F0)^p. Exponents must be >= 2 so that the cost is twice
///   continuously differentiable (|x|^p with p >= 2 is C2 and convex).
/// - The optional group term W_g ||R_g x_{I_g}||^2 penalises, e.g., the squared magnitude of a
///   joint's reaction force when that force is a linear map R_g of some multipliers (R_g = identity
///   when the multipliers are the force components). Convex, exact Hessian 2 W_g R_g^T R_g.
///
/// Model/Data split: ProblemStructure is the constant model; StaticOptimizer is the workspace
/// (Ipopt application, TNLP, warm-start iterate, result buffers) reused across frames. After the
/// first frame, solve() performs no allocation in this library's code (Ipopt itself allocates
/// inside each solve; that is outside our control).

#include "ida/FrameStatus.h"

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fsim::ida {

/// +infinity for a free bound.
constexpr double kInf = std::numeric_limits<double>::infinity();

/// One weighted quadratic term W ||R x_I||^2 on a group of variables.
struct QuadraticGroup {
    std::string name;            ///< e.g. "elbow reaction"; used in messages only
    std::vector<int> variables;  ///< I: indices into x (distinct)
    /// R, row-major, rows x variables.size(). Empty means the identity (rows = variables.size()).
    std::vector<double> map;
    int rows = 0;  ///< rows of R (ignored when map is empty)
};

/// The constant part of the problem (the "Model"). Validated on construction: throws
/// std::invalid_argument with a message naming the offending entry.
class ProblemStructure {
public:
    /// @param numVariables n, @param numEqualities m (rows of A)
    /// @param jacRows, jacCols the (row, column) of each structural non-zero of A, in the order in
    ///        which FrameProblem::jacobianValues lists the values; duplicates are not allowed.
    /// @param exponents p_i per variable (size n), each >= 2. A variable without a cost term simply
    ///        gets weight 0 in the frame (its exponent is then irrelevant; use 2).
    /// @param groups optional quadratic group terms.
    ProblemStructure(int numVariables, int numEqualities, std::vector<int> jacRows, std::vector<int> jacCols,
                     std::vector<double> exponents, std::vector<QuadraticGroup> groups = {});

    int numVariables() const { return n_; }
    int numEqualities() const { return m_; }
    int numJacobianNonzeros() const { return static_cast<int>(jacRows_.size()); }
    int numGroups() const { return static_cast<int>(groups_.size()); }
    const std::vector<int>& jacobianRows() const { return jacRows_; }
    const std::vector<int>& jacobianCols() const { return jacCols_; }
    const std::vector<double>& exponents() const { return exponents_; }
    const std::vector<QuadraticGroup>& groups() const { return groups_; }

    /// Lower-triangle Hessian pattern: the full diagonal first (entry i is (i, i)), then the
    /// off-diagonal entries that the group terms create.
    int numHessianNonzeros() const { return static_cast<int>(hessRows_.size()); }
    const std::vector<int>& hessianRows() const { return hessRows_; }
    const std::vector<int>& hessianCols() const { return hessCols_; }
    /// For group g, the R^T R contributions: (hessian entry index, coefficient of W_g) pairs.
    struct HessianContribution {
        int entry;
        double coefficient;  ///< 2 (R^T R)_{jk}
    };
    const std::vector<HessianContribution>& groupHessian(int g) const { return groupHess_[g]; }
    /// True when every exponent is 2 (then the Hessian is constant within a frame).
    bool isQuadratic() const { return quadratic_; }

private:
    int n_, m_;
    std::vector<int> jacRows_, jacCols_;
    std::vector<double> exponents_;
    std::vector<QuadraticGroup> groups_;
    std::vector<int> hessRows_, hessCols_;
    std::vector<std::vector<HessianContribution>> groupHess_;
    bool quadratic_ = true;
};

/// The per-frame values (sized for one ProblemStructure by makeFrame(); reuse it every frame).
struct FrameProblem {
    std::vector<double> jacobianValues;  ///< A's values, in the pattern's order
    std::vector<double> rhs;             ///< b (size m)
    std::vector<double> lower, upper;    ///< bounds (size n); +-kInf when free
    std::vector<double> weights;         ///< w_i >= 0 (size n)
    std::vector<double> groupWeights;    ///< W_g >= 0 (size numGroups)
};
/// A FrameProblem of the right sizes: A values 0, b 0, bounds free, weights 0.
FrameProblem makeFrame(const ProblemStructure& s);

/// How a solved frame's answer was obtained (see KktPolisher.h).
enum class SolveMethod {
    Ipopt,          ///< Ipopt's interior-point answer as it is (not verified by the polisher)
    IpoptPolished,  ///< Ipopt, then an active-set Newton solve from its answer, KKT-verified
    ActiveSet,      ///< previous frame's active set, Newton, KKT-verified; Ipopt not called
};
const char* toString(SolveMethod m);

/// The result of one frame. Buffers are owned by the StaticOptimizer and reused.
struct FrameResult {
    FrameStatus status = FrameStatus::Failed;
    /// Ipopt's ApplicationReturnStatus name, e.g. "Solve_Succeeded", "Infeasible_Problem_Detected".
    /// "Not_Called" when the active-set fast path verified the frame without Ipopt.
    const char* ipoptStatus = "Not_Solved";
    SolveMethod method = SolveMethod::Ipopt;
    int newtonIterations = 0;       ///< active-set Newton steps (fast path and polish)
    int iterations = 0;             ///< Ipopt iterations of the main solve
    int feasibilityIterations = 0;  ///< Ipopt iterations of the least-residual problem (0 when not run)
    /// The verified least residual min max_j |(A x - b)_j| over the bounds (units of b): set when
    /// Ipopt did not solve the frame and the least-residual problem's answer passed the KKT test
    /// (LeastResidual.h); NaN otherwise. Infeasible frames have it above
    /// SolverOptions::infeasibilityThreshold; a Failed frame with it at or below the threshold is
    /// one whose demand can be met to within the threshold but whose optimum was not found.
    double leastResidual = std::numeric_limits<double>::quiet_NaN();
    bool warmStarted = false;        ///< whether the solve started from the previous frame
    double objective = 0;            ///< f(x), unscaled
    double constraintViolation = 0;  ///< max_j |(A x - b)_j|, unscaled
    double boundViolation = 0;       ///< max_i max(l_i - x_i, x_i - u_i, 0)
    double solveSeconds = 0;         ///< wall time of solve()
    /// The solution when Solved. When Infeasible: the point within the bounds that minimises
    /// ||A x - b||_2 (constraintViolation is then its residual). Otherwise Ipopt's last iterate.
    /// Solved means a KKT-verified answer, or an Ipopt answer that meets A x = b to
    /// constraintTolerance with x projected into the bounds (with polish off, Solve_Succeeded as
    /// it is), or Solve_Succeeded on a frame whose verified least residual is within that tolerance.
    std::vector<double> x;
    /// Multipliers of A x = b for the unscaled cost (grad f + A^T y = bound multipliers), size m.
    std::vector<double> equalityMultipliers;
};

struct SolverOptions {
    double tolerance = 1e-9;            ///< Ipopt "tol" (scaled NLP error)
    double constraintTolerance = 1e-8;  ///< Ipopt "constr_viol_tol" (unscaled, units of b)
    int maxIterations = 200;            ///< Ipopt "max_iter"
    bool warmStart = true;              ///< start each frame from the previous solved frame
    /// Barrier parameter at a warm start. Small, because the previous solution is near-optimal.
    double warmStartMuInit = 1e-4;
    /// Ipopt "warm_start_bound_push" / "warm_start_mult_bound_push" at a warm start.
    double warmStartBoundPush = 1e-6;
    std::string muStrategy = "monotone";  ///< Ipopt "mu_strategy" of a cold start
    /// "mu_strategy" of a warm start. "adaptive" converges in 2-3 iterations from the previous
    /// frame's iterate (monotone with mu_init 1e-4: 5-8) but stops with activations off by up
    /// to 1e-4 where the solution is degenerate (see README), so monotone is the default.
    std::string warmMuStrategy = "monotone";
    int printLevel = 0;                  ///< Ipopt "print_level"
    std::string linearSolver = "mumps";  ///< Ipopt "linear_solver"
    /// Further Ipopt options (name, value as written), set after the ones above (so they win),
    /// except those set per solve: warm_start_init_point, mu_init, mu_strategy,
    /// fixed_variable_treatment. An unknown name or a value Ipopt rejects throws
    /// std::invalid_argument from the constructor, naming it.
    std::vector<std::pair<std::string, std::string>> ipoptOptions;
    /// When the main solve does not converge, decide whether the frame is infeasible by solving
    /// the least-residual problem min ||A x - b||^2 s.t. l <= x <= u (a convex QP, always
    /// feasible) by Ipopt and an active-set polish (LeastResidual.h). The frame is Infeasible when
    /// its verified least residual exceeds infeasibilityThreshold (when the polish does not
    /// verify: when Ipopt's residual exceeds it by more than 10 sqrt(tolerance), Ipopt's accuracy).
    /// When false, Ipopt's own Infeasible_Problem_Detected is trusted as it is.
    bool confirmInfeasibility = true;
    /// After Ipopt converges, identify the active bounds and solve the resulting equality-
    /// constrained problem by Newton's method; keep the result only if it passes the KKT test.
    /// Removes the interior-point inaccuracy of degenerate frames (KktPolisher.h).
    bool polish = true;
    /// Try the previous verified frame's active set first and skip Ipopt when the result
    /// verifies (needs warmStart). The frame's answer is the same KKT point either way.
    bool activeSetFastPath = true;
    double infeasibilityThreshold = 1e-6;  ///< on max_j |(A x - b)_j|, units of b
    /// Fault injection for tests: the solve() call with this 0-based index skips the
    /// fast path and runs Ipopt cold with max_iter = 0, a real Ipopt failure
    /// (Maximum_Iterations_Exceeded) on a feasible frame, so the frame ends Failed. -1: never.
    long injectIterationLimitAtSolve = -1;
};

class FrameTNLP;

/// The workspace: one Ipopt application and TNLP reused across frames. Not thread-safe; use one
/// per thread. Never throws from solve() for numerical reasons: every outcome is a FrameStatus.
class StaticOptimizer {
public:
    /// Throws std::runtime_error if Ipopt cannot be initialised, std::invalid_argument if it
    /// rejects SolverOptions::linearSolver or one of SolverOptions::ipoptOptions (named).
    explicit StaticOptimizer(const ProblemStructure& structure, const SolverOptions& options = SolverOptions());
    ~StaticOptimizer();
    StaticOptimizer(const StaticOptimizer&) = delete;
    StaticOptimizer& operator=(const StaticOptimizer&) = delete;

    /// Solve one frame. The frame must have been made by makeFrame() for this structure (sizes
    /// are checked: std::invalid_argument on mismatch, a programming error). The returned
    /// reference stays valid until the next solve().
    const FrameResult& solve(const FrameProblem& frame);

    /// The frame by the active-set fast path alone, without Ipopt: Solved as solve() would
    /// report it when the previous verified frame's active set yields a KKT-verified answer;
    /// otherwise Failed with ipoptStatus "Not_Called" and the warm start left as it was (also
    /// when the options turn the fast path off). For questions a verified answer settles
    /// cheaply, such as the feasibility probes of the failure boundary (FatigueLoop).
    const FrameResult& solveFastPathOnly(const FrameProblem& frame);

    /// The least residual min max_j |(A x - b)_j| over the bounds of `frame` (units of b), from
    /// the least-residual problem verified by the active-set polish (LeastResidual.h); NaN when it
    /// does not verify. With warmStart and activeSetFastPath the polish is first started from
    /// the previous call's verified answer (LeastResidual::solveWarm; Ipopt only if that does not
    /// verify). Leaves the frames' warm start and lastResult() as they are.
    double calcLeastResidual(const FrameProblem& frame);

    /// Forget the previous frame: the next solve() starts cold.
    void resetWarmStart();
    /// Start the next cold solve from x0 (size n; projected into the bounds) instead of 0.
    void setInitialGuess(const std::vector<double>& x0);

    const ProblemStructure& structure() const { return structure_; }
    const SolverOptions& options() const { return options_; }
    const FrameResult& lastResult() const { return result_; }

private:
    const FrameResult& solveFrame(const FrameProblem& frame, bool ipoptAllowed);
    struct Impl;
    ProblemStructure structure_;
    SolverOptions options_;
    FrameResult result_;
    long solveCount_ = 0;  ///< solve() calls so far (for injectIterationLimitAtSolve)
    std::unique_ptr<Impl> impl_;
};

}  // namespace fsim::ida
