#pragma once
/// @file LeastResidual.h
/// The feasibility decision of a frame the optimizer could not solve (internal to
/// StaticOptimizer; exposed for tests).
///
/// The least-residual problem of a frame (A, b, l, u) is the convex QP
///
///   minimise   1/2 ||r||^2          over (x, r)
///   subject to A x - r = b,   l <= x <= u,
///
/// always feasible; its r* is unique (the cost is strictly convex in r) and r* = 0 exactly when
/// the frame has a point with A x = b within the bounds. The frame is infeasible when
/// max_j |r*_j| exceeds SolverOptions::infeasibilityThreshold (units of b).
///
/// Ipopt alone cannot tell that near the threshold. At its answer the active bound multipliers
/// are z ~ |r| (the gradient of 1/2 |r|^2), and the interior-point iterate keeps a distance of
/// about mu / z from each active bound; Ipopt stops at mu ~ tol, so its residual r_I satisfies
/// r_I - r* ~ tol / r_I, i.e. r_I is ~sqrt(tol) even when r* is 0 (measured: 2-4e-5 at tol 1e-9,
/// above a 1e-6 threshold). So Ipopt's answer is polished exactly as the optimum is
/// (KktPolisher.h): the active bounds are identified from it and the problem on the free
/// variables is solved by Newton's method (one step: it is quadratic), the KKT matrix carrying
/// the polisher's tiny regularisation d = 1e-12 for the x directions that have no cost. A
/// polished answer that passes the KKT test is a global minimiser, and its residual is r* to the
/// test's tolerances (constraints to SolverOptions::constraintTolerance, stationarity to
/// SolverOptions::tolerance): that is the verified least residual. When the polish does not
/// verify, only Ipopt's residual is known, an upper bound of r* (any point within the bounds
/// has a residual >= r*) that is accurate to ~sqrt(tol).

#include "ida/FrameTnlp.h"
#include "ida/KktPolisher.h"
#include "ida/StaticOptimizer.h"

#include <IpIpoptApplication.hpp>

#include <limits>
#include <vector>

namespace fsim::ida {

/// An initialised Ipopt application with the optimizer's options (tolerances, iteration limit,
/// linear solver, the user's Ipopt options); `quadratic` sets hessian_constant. Throws as the
/// StaticOptimizer constructor does (defined in StaticOptimizer.cpp).
Ipopt::SmartPtr<Ipopt::IpoptApplication> makeIpoptApplication(const SolverOptions& o, bool quadratic);
/// Solve_Succeeded or Solved_To_Acceptable_Level (defined in StaticOptimizer.cpp).
bool ipoptConverged(Ipopt::ApplicationReturnStatus s);
/// The KKT test of the active-set solves (fast path, polish, least residual) for n variables:
/// the optimizer's constraint and stationarity tolerances, and 8 + n / 8 active-set changes
/// (large models change more bounds per frame; each change costs one factorisation, far less
/// than the Ipopt solve a failure falls back to). Defined in StaticOptimizer.cpp.
KktPolisher::Settings makePolishSettings(const SolverOptions& o, int n);

class LeastResidual {
public:
    struct Result {
        bool converged = false;  ///< Ipopt converged on the least-residual problem
        bool verified = false;   ///< the polished answer passed the KKT test
        /// max_j |(A x - b)_j| at Ipopt's answer (units of b); NaN when Ipopt did not converge.
        double ipoptResidual = std::numeric_limits<double>::quiet_NaN();
        /// max_j |(A x - b)_j| at x(): the least residual when verified, else Ipopt's residual.
        double residual = std::numeric_limits<double>::quiet_NaN();
        int ipoptIterations = 0;
        int newtonIterations = 0;
    };

    /// @param s the frame structure (A's pattern; n variables, m rows)
    /// @param o the optimizer's options: Ipopt's (an application of its own) and the KKT test's
    ///        tolerances (constraintTolerance, tolerance)
    LeastResidual(const ProblemStructure& s, const SolverOptions& o);
    LeastResidual(const LeastResidual&) = delete;
    LeastResidual& operator=(const LeastResidual&) = delete;

    /// Solve the least-residual problem of `frame` (made by makeFrame for s), cold.
    const Result& solve(const FrameProblem& frame);
    /// The same answer, first tried without Ipopt: the polish started from the last verified
    /// answer (its x, active bounds and multipliers; r = A x - b of this frame). A verified
    /// result is the QP's global minimiser whatever the start, so r* is the cold solve's to the
    /// KKT test's tolerances; when it does not verify (or there is no earlier answer) this is
    /// solve(frame). For sequences of nearby frames: the failure-time bisection's probes.
    const Result& solveWarm(const FrameProblem& frame);
    const Result& result() const { return result_; }
    /// The x part (size n) of the answer: polished when verified, Ipopt's otherwise.
    const std::vector<double>& x() const { return x_; }

private:
    int n_, m_;
    ProblemStructure qpStructure_;  ///< variables [x; r], rows A x - r = b, cost 1/2 sum r^2
    FrameProblem qp_;
    Ipopt::SmartPtr<FrameTNLP> tnlp_;
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
    KktPolisher polisher_;
    KktPolisher::Settings settings_;  ///< the KKT test of the polish
    // Work buffers of the polish (size n + m, m) and the answer's x part.
    std::vector<double> wx_, wLambda_, wzL_, wzU_, x_;
    KktPolisher::ActiveSet active_;
    std::vector<double> resid_;  ///< A x - b
    int nnzA_;                   ///< A's entries (the first of the QP's pattern)
    Result result_;
    /// The last verified answer ([x; r], multipliers, active set), solveWarm's start.
    bool haveWarm_ = false;
    std::vector<double> warmX_, warmLambda_;
    KktPolisher::ActiveSet warmActive_;

    /// Copy the frame's A, b and bounds into the QP.
    void setFrame(const FrameProblem& frame);
    /// Keep a verified answer in wx_, wLambda_, active_ as the next warm start.
    void keepWarm();

    /// max_j |(A x - b)_j| for the x part x (size n) and the frame last solved.
    double residualOf(const double* x);
};

}  // namespace fsim::ida
