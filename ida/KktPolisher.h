#pragma once
/// @file KktPolisher.h
/// Active-set Newton solve and KKT verification of one frame (internal to StaticOptimizer;
/// exposed for tests).
///
/// Why: the sum-sigma^3 cost has zero gradient *and* zero curvature at a = 0. Where a muscle
/// is not needed (a* = 0 with a zero bound multiplier: a degenerate solution) an interior-point
/// method approaches a* only like mu^(1/3): Ipopt stops, correctly by its KKT test, with
/// activations off by up to ~1e-5..1e-4 and answers that depend on the starting point. Given a
/// guess of which bounds are active, the problem restricted to the free variables is an
/// equality-constrained convex problem that Newton's method solves to round-off; the result is
/// the optimum if it passes the KKT test:
///   A x = b (to constraintTolerance), l <= x <= u, stationarity on free variables, and
///   bound multipliers of the right sign on active ones (z = df/dx_i + (A^T lambda)_i >= 0 at a
///   lower bound, <= 0 at an upper one).
/// For a convex problem a KKT point is a global minimiser, so a verified result is exact up to
/// the tolerances, whichever way it was found. Wrong guesses are corrected a few times (a free
/// variable that leaves its bounds becomes active; an active one with a wrong-sign multiplier
/// becomes free); if that does not verify, the caller keeps Ipopt's answer.
///
/// The same solve is StaticOptimizer's fast path: from the previous frame's active set and x,
/// a frame usually verifies after 2-4 Newton steps, and Ipopt is not called at all.
///
/// Linear algebra: the (n + m) KKT matrix [H_FF + dI, A_F^T; A_F, -dI], with d = 1e-12 so that
/// redundant rows of A or free variables without cost do not make it singular (1e-18 on the
/// costless variables of a problem with exponents above 2, KluFactor.h); Newton is applied
/// to the unregularised residual, so d changes the path, not the answer (but where the path is
/// flat, as a muscle sliding to a = 0 is, d decides how fast Newton gets there). Two factorisations of
/// the same matrix (LinearAlgebra): dense partial-pivot LU (Eigen::PartialPivLU, preallocated),
/// cheapest for small systems; and sparse LU (SuiteSparse KLU) on a pattern fixed at
/// construction — every Hessian and Jacobian entry of the structure, whichever variables are
/// active (an active variable's row and column are zeroed and its diagonal set to 1 in the
/// values only) — ordered (AMD) once. Each factorisation first tries klu_refactor (the previous
/// pivot sequence, values only, ~2.5x cheaper) and falls back to a full klu_factor when the
/// solve's residual shows the old pivots no longer suit. On chains the KKT matrix is banded, so
/// the sparse cost grows about linearly with the model, where the dense one grows with its
/// cube (measured: N = 64 bodies, 1790 unknowns, 3 ms vs 305 ms per factorisation). KLU
/// measured 1.8x faster than Eigen::SparseLU on these matrices. Auto picks sparse above
/// kSparseAbove unknowns.
///
/// Newton reuses a factorisation while its steps shrink tenfold or more per iteration (chord
/// steps): within a call A and the active set are fixed and only the cost's Hessian moves, and
/// the next frame starts from the last factorisation when its active set is the same (its A
/// differs by one frame of motion). A frame then often needs no factorisation at all; the
/// answer is still Newton's, since every test is on the true residuals.
///
/// On the KLU path an active-set change does not refactorise either: the factorisation of the
/// active set R it was made for is bordered by one row and column per variable whose status
/// differs in the new set S, and the bordered system is solved through its k x k Schur
/// complement (syncBorders; at most kMaxBorders, else a refactorisation). Each changed variable
/// costs one KLU solve once; every later step costs one KLU solve and O(k N). A bordered step
/// that blows up (a nearly singular Schur complement) is redone with a factorisation of S.

#include "ida/StaticOptimizer.h"

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <memory>
#include <vector>

namespace fsim::ida {

class FrameTNLP;

class KktPolisher {
public:
    /// -1: at the lower bound, +1: at the upper bound, 0: free.
    using ActiveSet = std::vector<signed char>;

    struct Settings {
        double constraintTolerance = 1e-8;    ///< on max |A x - b| (units of b)
        double stationarityTolerance = 1e-9;  ///< on the scaled gradient of the Lagrangian
        /// Newton continues after the residual tests pass until its last step moved no free
        /// variable with a cost by more than this (relative to 1 + |x|), or until a Newton
        /// step no longer halves the previous one (round-off): the residual tests alone stop
        /// where the cubic cost is flat (a near 0) with x off by ~sqrt(tolerance).
        double stepTolerance = 1e-10;
        /// A bound multiplier of the wrong sign is accepted only below this (relative to
        /// max(1, max |df/dx|), scaled cost). Newton leaves the multipliers at round-off, so
        /// this is far below stationarityTolerance: where the cost is flat, a multiplier of the
        /// wrong sign of only ~1e-9 already moves activations by ~1e-4 (arm6, a driver bound),
        /// and under w a^3 a muscle held at a = 0 by a wrong-sign z would sit at
        /// a = sqrt(z / 3w): with 1e-12 the chains' fast path left small activations 5e-6 to
        /// 1.5e-4 from a cold Ipopt solve at tol 1e-11 (N = 32 to 128), with 1e-14 within 1e-6 (N <= 64).
        /// Below it, a wrong sign is accepted only at its own round-off (signTolerance).
        double multiplierTolerance = 1e-14;
        /// Newton steps per active set. Where an activation slides to 0 under sum sigma^3 the
        /// steps only halve: frames of the full-body model needed 49-65 steps over 1-3 active
        /// sets. At a limit of 30 four of its 501 frames fell back to Ipopt (~80M instructions
        /// each; with the cold frame 0, 43 % of the optimizer's instructions in the Simbody run).
        /// The KKT test, not this limit, decides what is accepted.
        int maxNewtonIterations = 100;
        int maxActiveSetChanges = 8;
    };
    struct Outcome {
        bool verified = false;
        int newtonIterations = 0;
        int activeSetChanges = 0;
    };

    enum class LinearAlgebra { Auto, Dense, Sparse };
    /// Auto: Dense up to this many KKT unknowns (n + m), Sparse above (measured on the
    /// benchmark chains in joint space: dense is faster at 22 unknowns, N = 4, by 3-4 %; KLU at
    /// 46, N = 8, by 16 % natural and 24 % Simbody per frame).
    static constexpr int kSparseAbove = 30;

    /// `tnlp` supplies the frame, the objective scale and the (tested) derivatives.
    KktPolisher(const ProblemStructure& s, FrameTNLP& tnlp, LinearAlgebra algebra = LinearAlgebra::Auto);
    ~KktPolisher();
    KktPolisher(const KktPolisher&) = delete;
    KktPolisher& operator=(const KktPolisher&) = delete;
    /// The factorisation in use (Auto resolved).
    LinearAlgebra linearAlgebra() const { return algebra_; }
    /// KKT factorisations made since construction (bordered updates are not counted).
    long factorisations() const { return factorisations_; }
    /// Newton steps solved with a bordered factorisation since construction.
    long borderedSteps() const { return borderedSteps_; }

    /// Guess the active set from an interior-point solution: a variable is active at a bound if
    /// its distance to it is below its bound multiplier or below 1e-4 of the bound range (or of
    /// 1 when the range is infinite). Fixed variables (l == u) are always active.
    void identify(const double* x, const double* zL, const double* zU, ActiveSet& active) const;

    /// Solve from x with the given active set (both updated in place): first with
    /// kCostlessRegularization on the costless variables when an exponent exceeds 2, and if that
    /// does not verify again from the same start with kKktRegularization (KluFactor.h); on success `lambda`
    /// holds the equality multipliers (Ipopt's sign: grad f + A^T lambda - zL + zU = 0, scaled
    /// by the TNLP's objective scale) and zL, zU the bound multipliers (scaled). On failure x,
    /// lambda and active hold the last attempt and must not be used.
    Outcome solve(std::vector<double>& x, ActiveSet& active, std::vector<double>& lambda, std::vector<double>& zL,
                  std::vector<double>& zU, const Settings& settings);

private:
    /// solve() with the regularisation lightCostless_ says.
    Outcome solveOnce(std::vector<double>& x, ActiveSet& active, std::vector<double>& lambda, std::vector<double>& zL,
                      std::vector<double>& zU, const Settings& settings);
    enum class NewtonResult { Converged, PrimalInfeasible, SlidingToBound, Failed };
    /// Newton on the free variables. PrimalInfeasible: after a step, A x = b still fails (the
    /// constraints are linear, so one step satisfies them when the active set allows it).
    /// SlidingToBound: the residual tests pass but some variables converge only linearly to a
    /// bound (sliding_ says which); the caller fixes them there.
    NewtonResult newton(std::vector<double>& x, const ActiveSet& active, std::vector<double>& lambda,
                        const Settings& st, int& iterations);
    /// How wrong the sign of active variable i's bound multiplier z_i = df/dx_i + (A^T lambda)_i
    /// is (positive: wrong; 0 for free and fixed variables). g_ and atl_ must be current.
    double wrongSign(int i, const ActiveSet& active) const;
    /// x_i outside [l_i, u_i] by more than round-off (1e-12 relative).
    bool outsideBounds(int i, double xi) const;
    /// The active (non-fixed) variable whose multiplier has the most wrong sign, or -1.
    int worstMultiplier(const ActiveSet& active, double tol) const;
    /// Free variable `worst` (from worstMultiplier) and, on the KLU path, with it every active
    /// variable whose wrong sign exceeds its signTolerance and is within a factor 10 of worst's: there each
    /// active-set change costs a factorisation, and many bounds change in the same frame
    /// (muscles switching on along a chain). g_ and atl_ must be current.
    void releaseBounds(int worst, double tol, ActiveSet& active);
    /// d of free variable i on the KKT diagonal: kKktRegularization, or kCostlessRegularization
    /// for a variable without cost in a problem with an exponent above 2 (KluFactor.h says why).
    double primalRegularization(int i) const;
    /// The wrong sign accepted on active variable i, given the absolute test tol
    /// (Settings::multiplierTolerance scaled; 0 stays 0): the smaller of tol and the round-off of
    /// z_i itself, kMultiplierRoundoff (|g_i| + sum_j |A_ji lambda_j|). What a wrong sign z
    /// moves depends on the curvature behind the bound, not on z alone: a driver held at its
    /// bound by z = 6.4e-16 (scaled, below tol = 1e-14) had a muscle carrying its remainder at
    /// 3e-7 where the optimum is 0 (16-link chains, both formulations), a wrong sign far above
    /// its own round-off (8e-11 of the terms it is summed from in the natural formulation, all
    /// of its one term in the Simbody one). A variable that was released for its sign and came back beyond
    /// its bound (confirmed_) is judged by tol alone: the relaxed problem's optimum lies outside,
    /// so its sign was round-off after all. g_, atl_ and atlAbs_ must be current.
    double signTolerance(int i, double tol) const;
    /// A release for a wrong sign below this many stationarity tolerances (scaled) waits for
    /// one solve of the face at 1e-3 of the tolerance (solveOnce).
    static constexpr double kRefineBelow = 10.0;
    /// Newton leaves a face early when a free variable lies beyond its bound by more than this
    /// many of its last steps (newton). Where a muscle slides to a = 0 under sum sigma^3 the
    /// steps only halve, and the drivers taking over its load drift past their bounds at the
    /// same rate: on the 64-link chains such faces took up to 10 fresh factorisations each to
    /// converge before the driver was fixed at its bound (frames 145-160; 384 factorisations
    /// over the run, 215 with the early exit; 1 step would do by the contraction, 4 leaves
    /// room for variables contracting more slowly than the largest step).
    static constexpr double kLeaveFaceAfter = 4.0;
    void gradient(const std::vector<double>& x);  // g_ = scaled grad f
    void hessian(const std::vector<double>& x);   // hv_ = scaled Hessian values (pattern)

    /// Fill the KKT matrix for this active set (x rows 0..n-1, then the m rows of A) and
    /// factorise it; false if the factorisation failed.
    bool assembleAndFactorize(const ActiveSet& active);
    /// sol_ = K^{-1} rhs_ with the current factorisation (bordered when borders are in use);
    /// false if it failed.
    bool solveSystem();

    // Bordered updates of the KLU factorisation (KktBorders.cpp). The factorised matrix K_R
    // belongs to the active set R = factorActive_; the KKT matrix of another active set S is
    // K_R bordered by one row and column per variable whose status differs:
    //   [K_R  B] [y]   [r ]      B_k = e_i, D_kk = 0             (i free in R, active in S:
    //   [B^T  D] [t] = [r_b]                                       the row forces y_i = 0)
    //                            B_k = column i of K_S, D_kk = H_ii  (i active in R, free in S:
    //                                                              t_k is its step)
    // solved through the Schur complement C = D - B^T K_R^{-1} B (k x k, dense LU):
    // t = C^{-1} (r_b - B^T y0), y = y0 - W t, with y0 = K_R^{-1} r and W = K_R^{-1} B kept
    // per border. An active-set change then costs one KLU solve per changed variable instead
    // of a refactorisation.
    /// Make the borders describe `active` against factorActive_; false when that is not
    /// possible (more than kMaxBorders changes, or a changed variable with off-diagonal
    /// Hessian entries) and a refactorisation is needed.
    bool syncBorders(const ActiveSet& active);
    /// v = K_R^{-1} v with KLU, checking a klu_refactor's accuracy on first use.
    bool kluSolveInPlace(double* v);
    /// LU with partial pivoting of the k x k Schur complement in schur_ (in place).
    bool factorSchur();
    bool borderedSolve();
    void clearBorders();
    /// Border columns at most; a refactorisation is due past this many changed variables.
    static constexpr int kMaxBorders = 48;

    const ProblemStructure& s_;
    FrameTNLP& t_;
    int n_, m_;
    LinearAlgebra algebra_;
    Eigen::VectorXd rhs_, sol_;
    // Dense.
    Eigen::MatrixXd K_;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
    // Sparse: the matrix with its fixed pattern, and where each structural entry's value lives.
    Eigen::SparseMatrix<double> Ks_;
    struct Klu;  ///< KLU's symbolic and numeric objects (KktPolisher.cpp)
    std::unique_ptr<Klu> klu_;
    Eigen::VectorXd check_;                   ///< K sol - rhs after a refactorisation
    std::vector<int> posDiag_;                ///< (i, i), i < n + m
    std::vector<int> posHessLo_, posHessUp_;  ///< Hessian entry e at (a, b) and (b, a); -1 on the diagonal
    std::vector<int> posJacRow_, posJacCol_;  ///< Jacobian entry e at (n + row, col) and (col, n + row)
    std::vector<double> g_, hv_, r_, atl_;
    std::vector<double> atlAbs_;   ///< sum_j |A_ji lambda_j| (the round-off scale of atl_)
    std::vector<char> confirmed_;  ///< active again after a release for its multiplier's sign (this solve)
    std::vector<char> released_;   ///< released for its multiplier's sign in this solve
    /// kCostlessRegularization on free costless variables (else kKktRegularization everywhere).
    bool lightCostless_ = false;
    std::vector<double> xIn_, lambdaIn_;  ///< solve()'s start, for the retry with kKktRegularization
    ActiveSet activeIn_;
    std::vector<double> rAbs_;                  ///< per row: |b_j| + sum |A_e x| (the round-off scale of r_)
    ActiveSet sliding_;                         ///< SlidingToBound: the variables heading to a bound (-1, +1)
    std::vector<double> xStart_, lambdaStart_;  ///< x and lambda where the current active set's Newton began
    /// Variables in a quadratic group; with weight > 0 in the frame also costed (the step test
    /// is on these: variables without cost, e.g. constraint multipliers, only need the
    /// residual tests, and on long chains their steps stall at round-off ~1e-8).
    std::vector<char> costed_;
    bool haveFactor_ = false;  ///< a factorisation (of some earlier frame) is in lu_ / klu_
    ActiveSet factorActive_;   ///< the active set it was made for
    // Borders (Sparse only; see syncBorders).
    std::vector<int> jacColStart_, jacColEntry_;  ///< Jacobian entries by column (CSC index)
    std::vector<char> hessCoupled_;               ///< the variable has off-diagonal Hessian entries
    std::vector<int> hessDiagEntry_;              ///< Hessian entry of (i, i), or -1
    std::vector<int> borderOf_;                   ///< each variable's border, or -1
    int borders_ = 0;                             ///< k
    std::vector<int> borderVar_;                  ///< the variable of each border
    std::vector<char> borderFreed_;               ///< 1: active in R, free in S; 0: the reverse
    std::vector<long> borderStamp_;               ///< solveCalls_ when its column was computed
    std::vector<double> borderValues_;            ///< B_k's Jacobian values (freed), maxColumn_ each
    int maxColumn_ = 0;                           ///< most Jacobian entries in one column
    Eigen::MatrixXd W_;                           ///< N x kMaxBorders: K_R^{-1} B
    Eigen::MatrixXd BtW_;                         ///< kMaxBorders^2: B^T W (the last k x k)
    Eigen::MatrixXd schur_;                       ///< kMaxBorders^2: C, then its LU
    std::vector<int> schurPivot_;
    Eigen::VectorXd y0_, rb_, checkRhs_;
    long factorisations_ = 0, borderedSteps_ = 0;
    long solveCalls_ = 0;    ///< solve() calls so far (a frame's A may change between them)
    long factorStamp_ = -1;  ///< solveCalls_ when the KLU factorisation was made
};

}  // namespace fsim::ida
