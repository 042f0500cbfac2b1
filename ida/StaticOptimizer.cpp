#include "ida/StaticOptimizer.h"

#include "ida/FrameTnlp.h"
#include "ida/KktPolisher.h"
#include "ida/LeastResidual.h"

#include <IpIpoptApplication.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fsim::ida {

const char* toString(FrameStatus s) {
    switch (s) {
        case FrameStatus::Solved:
            return "solved";
        case FrameStatus::Infeasible:
            return "infeasible";
        case FrameStatus::Failed:
            return "failed";
    }
    return "unknown";
}

const char* toString(SolveMethod m) {
    switch (m) {
        case SolveMethod::Ipopt:
            return "ipopt";
        case SolveMethod::IpoptPolished:
            return "ipopt+polish";
        case SolveMethod::ActiveSet:
            return "active-set";
    }
    return "unknown";
}

// ---------------------------------------------------------------------------------------------
// StaticOptimizer

namespace {

const char* statusName(Ipopt::ApplicationReturnStatus s) {
    using namespace Ipopt;
    switch (s) {
        case Solve_Succeeded:
            return "Solve_Succeeded";
        case Solved_To_Acceptable_Level:
            return "Solved_To_Acceptable_Level";
        case Infeasible_Problem_Detected:
            return "Infeasible_Problem_Detected";
        case Search_Direction_Becomes_Too_Small:
            return "Search_Direction_Becomes_Too_Small";
        case Diverging_Iterates:
            return "Diverging_Iterates";
        case User_Requested_Stop:
            return "User_Requested_Stop";
        case Feasible_Point_Found:
            return "Feasible_Point_Found";
        case Maximum_Iterations_Exceeded:
            return "Maximum_Iterations_Exceeded";
        case Restoration_Failed:
            return "Restoration_Failed";
        case Error_In_Step_Computation:
            return "Error_In_Step_Computation";
        case Maximum_CpuTime_Exceeded:
            return "Maximum_CpuTime_Exceeded";
        case Not_Enough_Degrees_Of_Freedom:
            return "Not_Enough_Degrees_Of_Freedom";
        case Invalid_Problem_Definition:
            return "Invalid_Problem_Definition";
        case Invalid_Option:
            return "Invalid_Option";
        case Invalid_Number_Detected:
            return "Invalid_Number_Detected";
        case Unrecoverable_Exception:
            return "Unrecoverable_Exception";
        case NonIpopt_Exception_Thrown:
            return "NonIpopt_Exception_Thrown";
        case Insufficient_Memory:
            return "Insufficient_Memory";
        case Internal_Error:
            return "Internal_Error";
    }
    return "Unknown_Ipopt_Status";
}

}  // namespace

bool ipoptConverged(Ipopt::ApplicationReturnStatus s) {
    return s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level;
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> makeIpoptApplication(const SolverOptions& o, bool quadratic) {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(/*create_console_out=*/o.printLevel > 0);
    auto opt = app->Options();
    bool ok = true;
    ok &= opt->SetIntegerValue("print_level", o.printLevel);
    ok &= opt->SetStringValue("sb", "yes");  // no banner
    // MUMPS's workspace over its own estimate: Ipopt's default 1000 % makes every factorisation of
    // these small KKT systems allocate and free ~2 MB (fresh pages each time: a quarter of a cold
    // frame's system time, and most of it under AddressSanitizer). The answer does not depend on it
    // (elbow run to failure byte-identical), and when MUMPS reports too little memory (INFO(1) = -8
    // or -9) Ipopt doubles the percentage and refactorises.
    ok &= opt->SetIntegerValue("mumps_mem_percent", 5);
    ok &= opt->SetNumericValue("tol", o.tolerance);
    ok &= opt->SetNumericValue("constr_viol_tol", o.constraintTolerance);
    ok &= opt->SetIntegerValue("max_iter", o.maxIterations);
    ok &= opt->SetStringValue("mu_strategy", o.muStrategy);
    ok &= opt->SetStringValue("hessian_approximation", "exact");
    ok &= opt->SetStringValue("jac_c_constant", "yes");  // A is constant within a frame
    ok &= opt->SetStringValue("hessian_constant", quadratic ? "yes" : "no");
    ok &= opt->SetNumericValue("warm_start_bound_push", o.warmStartBoundPush);
    ok &= opt->SetNumericValue("warm_start_bound_frac", o.warmStartBoundPush);
    ok &= opt->SetNumericValue("warm_start_slack_bound_push", o.warmStartBoundPush);
    ok &= opt->SetNumericValue("warm_start_slack_bound_frac", o.warmStartBoundPush);
    ok &= opt->SetNumericValue("warm_start_mult_bound_push", o.warmStartBoundPush);
    if (!ok) throw std::runtime_error("fsim::ida::StaticOptimizer: an Ipopt option was rejected");
    if (!opt->SetStringValue("linear_solver", o.linearSolver))
        throw std::invalid_argument("fsim::ida::StaticOptimizer: Ipopt rejected linear_solver '" + o.linearSolver +
                                    "' (this Ipopt has mumps)");
    // The user's options, after ours so that they win: the value's type is tried as written
    // (integer, then real, then keyword), since Ipopt rejects a value of the wrong type.
    for (const auto& [name, value] : o.ipoptOptions) {
        char* end = nullptr;
        const long iv = std::strtol(value.c_str(), &end, 10);
        const bool isInt = !value.empty() && *end == '\0';
        const double dv = std::strtod(value.c_str(), &end);
        const bool isReal = !value.empty() && *end == '\0';
        bool set = false;
        if (isInt) set = opt->SetIntegerValue(name, static_cast<Ipopt::Index>(iv));
        if (!set && isReal) set = opt->SetNumericValue(name, dv);
        if (!set) set = opt->SetStringValue(name, value);
        if (!set)
            throw std::invalid_argument("fsim::ida::StaticOptimizer: Ipopt rejected option '" + name + "' = '" + value +
                                        "' (unknown name, or a value of the wrong type or range)");
    }
    if (app->Initialize("") != Ipopt::Solve_Succeeded)
        throw std::runtime_error("fsim::ida::StaticOptimizer: Ipopt initialisation failed");
    return app;
}

namespace {

/// How far (in units of sqrt(tol), units of b) Ipopt's least residual may lie above the true one
/// when the polish does not verify it: measured 1.03-1.06 sqrt(tol) for r* from 0 to 1.5e-6, less
/// above (tests/ida/test_least_residual.cpp); 10 leaves a margin.
constexpr double kIpoptResidualAccuracy = 10.0;

}  // namespace

KktPolisher::Settings makePolishSettings(const SolverOptions& o, int n) {
    KktPolisher::Settings ps;
    ps.constraintTolerance = o.constraintTolerance;
    ps.stationarityTolerance = o.tolerance;
    // Large models change more bounds per frame (muscles switching on and off along a chain);
    // each change costs one factorisation, far less than the Ipopt solve a failure falls back to.
    ps.maxActiveSetChanges = 8 + n / 8;
    return ps;
}

struct StaticOptimizer::Impl {
    Impl(const ProblemStructure& s, const SolverOptions& o)
        : tnlp(new FrameTNLP(s)),
          app(makeIpoptApplication(o, s.isQuadratic())),
          leastResidual(s, o),
          x0(s.numVariables(), 0.0),
          polisher(s, *tnlp),
          wx(s.numVariables()),
          wLambda(s.numEqualities()),
          wzL(s.numVariables()),
          wzU(s.numVariables()),
          px(s.numVariables()),
          pLambda(s.numEqualities()),
          wActive(s.numVariables(), 0),
          pActive(s.numVariables(), 0) {}

    /// Set the options that differ between cold and warm starts, only when the mode changes.
    void setMode(bool warm, const SolverOptions& o) {
        if (warmMode == warm && modeSet) return;
        auto opt = app->Options();
        opt->SetStringValue("warm_start_init_point", warm ? "yes" : "no");
        opt->SetNumericValue("mu_init", warm ? o.warmStartMuInit : 0.1);
        opt->SetStringValue("mu_strategy", warm ? o.warmMuStrategy : o.muStrategy);
        warmMode = warm;
        modeSet = true;
    }

    /// Ipopt removes fixed variables (l == u) by default. If that leaves no more free variables
    /// than equalities, Ipopt treats the problem as square: it solves A x = b for *a* feasible
    /// point and ignores the cost ("Optimal Solution Found" after ~1 iteration). With redundant
    /// rows (closed loops) that point is not the optimum. Keeping the fixed variables as
    /// variables with relaxed bounds avoids the square mode; it is only used when needed.
    void setFixedTreatment(bool keepAsVariables) {
        if (fixedSet && keepFixed == keepAsVariables) return;
        app->Options()->SetStringValue("fixed_variable_treatment", keepAsVariables ? "relax_bounds" : "make_parameter");
        keepFixed = keepAsVariables;
        fixedSet = true;
    }
    bool keepFixed = false, fixedSet = false;

    Ipopt::SmartPtr<FrameTNLP> tnlp;
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
    LeastResidual leastResidual;  ///< the feasibility decision of frames Ipopt did not solve
    std::vector<double> x0;
    bool haveX0 = false;

    // Active-set polish / fast path. w*: work buffers; p*: the last verified frame.
    KktPolisher polisher;
    std::vector<double> wx, wLambda, wzL, wzU, px, pLambda;
    KktPolisher::ActiveSet wActive, pActive;
    double pScale = 1.0;
    bool haveActive = false;

    /// Keep the verified work solution as the next frame's starting point; unless told to keep
    /// Ipopt's own (interior) iterate, it also becomes Ipopt's warm-start iterate.
    void accept(FrameTNLP& T, bool keepIpoptIterate = false) {
        std::copy(wx.begin(), wx.end(), px.begin());
        std::copy(wLambda.begin(), wLambda.end(), pLambda.begin());
        std::copy(wActive.begin(), wActive.end(), pActive.begin());
        pScale = T.objectiveScale();
        haveActive = true;
        if (!keepIpoptIterate) T.setIterate(wx, wzL, wzU, wLambda);
    }

    bool warmMode = false, modeSet = false;

    // The steps of StaticOptimizer::solve, in order (each fills R as far as it gets).
    /// Non-finite data: a Failed frame with NaN results, nothing solved.
    void failNonFinite(FrameResult& R);
    /// Step 1: the previous frame's active set, Newton, KKT test; no Ipopt call. True when
    /// the answer verified (R is then complete but for finish()).
    bool fastPath(const KktPolisher::Settings& ps, FrameResult& R);
    /// Step 2: Ipopt, warm from its last iterate when there is one (and not injected); a
    /// crossed bound skips the call (Infeasible_Problem_Detected). R gets Ipopt's x, lambda,
    /// status and iterations.
    Ipopt::ApplicationReturnStatus ipopt(const FrameProblem& frame, const SolverOptions& o, bool inject, bool crossed,
                                         FrameResult& R);
    /// Step 3 (Ipopt converged): polish Ipopt's answer on its active set when o.polish; an
    /// unverified answer to a square system (n <= m) is Failed, not Solved.
    void polish(const SolverOptions& o, const KktPolisher::Settings& ps, int n, int m, FrameResult& R);
    /// Step 4 (Ipopt did not converge, or step 3b refused its answer): Infeasible or Failed,
    /// decided by the least-residual problem (LeastResidual.h) when o.confirmInfeasibility.
    void classifyUnsolved(const FrameProblem& frame, const SolverOptions& o, Ipopt::ApplicationReturnStatus st,
                          bool crossed, FrameResult& R);
    /// Step 3b (Ipopt's answer, not verified by the polish): it stays Solved only if it meets
    /// A x = b to the constraint tolerance within the bounds; otherwise the frame is decided by
    /// the least-residual problem as one Ipopt did not solve.
    void checkUnpolished(const FrameProblem& frame, const SolverOptions& o, Ipopt::ApplicationReturnStatus st,
                         FrameResult& R);
};

StaticOptimizer::StaticOptimizer(const ProblemStructure& structure, const SolverOptions& options)
    : structure_(structure), options_(options) {
    impl_ = std::make_unique<Impl>(structure_, options_);
    result_.x.assign(structure_.numVariables(), 0.0);
    result_.equalityMultipliers.assign(structure_.numEqualities(), 0.0);
}

StaticOptimizer::~StaticOptimizer() = default;

void StaticOptimizer::resetWarmStart() {
    impl_->tnlp->clearWarmIterate();
    impl_->haveActive = false;
}

void StaticOptimizer::setInitialGuess(const std::vector<double>& x0) {
    if (static_cast<int>(x0.size()) != structure_.numVariables())
        throw std::invalid_argument("fsim::ida::StaticOptimizer::setInitialGuess: size mismatch");
    impl_->x0 = x0;
    impl_->haveX0 = true;
}

namespace {

void checkSizes(const ProblemStructure& s, const FrameProblem& f) {
    auto bad = [](const char* what, std::size_t got, int want) {
        std::ostringstream os;
        os << "fsim::ida::StaticOptimizer::solve: FrameProblem::" << what << " has " << got
           << " entries, the structure needs " << want << " (use makeFrame)";
        throw std::invalid_argument(os.str());
    };
    if (f.jacobianValues.size() != static_cast<std::size_t>(s.numJacobianNonzeros()))
        bad("jacobianValues", f.jacobianValues.size(), s.numJacobianNonzeros());
    if (f.rhs.size() != static_cast<std::size_t>(s.numEqualities())) bad("rhs", f.rhs.size(), s.numEqualities());
    if (f.lower.size() != static_cast<std::size_t>(s.numVariables())) bad("lower", f.lower.size(), s.numVariables());
    if (f.upper.size() != static_cast<std::size_t>(s.numVariables())) bad("upper", f.upper.size(), s.numVariables());
    if (f.weights.size() != static_cast<std::size_t>(s.numVariables()))
        bad("weights", f.weights.size(), s.numVariables());
    if (f.groupWeights.size() != static_cast<std::size_t>(s.numGroups()))
        bad("groupWeights", f.groupWeights.size(), s.numGroups());
    // A negative weight would make the cost non-convex: a contract violation, not a frame
    // outcome.
    auto badWeight = [](const char* what, std::size_t i, double w) {
        std::ostringstream os;
        os << "fsim::ida::StaticOptimizer::solve: FrameProblem::" << what << "[" << i << "] = " << w
           << " must be a finite number >= 0";
        throw std::invalid_argument(os.str());
    };
    for (std::size_t i = 0; i < f.weights.size(); ++i)
        if (!(f.weights[i] >= 0) || !std::isfinite(f.weights[i])) badWeight("weights", i, f.weights[i]);
    for (std::size_t g = 0; g < f.groupWeights.size(); ++g)
        if (!(f.groupWeights[g] >= 0) || !std::isfinite(f.groupWeights[g]))
            badWeight("groupWeights", g, f.groupWeights[g]);
}

Ipopt::ApplicationReturnStatus runIpopt(Ipopt::IpoptApplication& app, const Ipopt::SmartPtr<FrameTNLP>& tnlp) {
    // Measured: ReOptimizeTNLP (reusing the algorithm objects) saved nothing here, so each
    // frame is a fresh OptimizeTNLP on the same application and TNLP.
    try {
        return app.OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
    } catch (...) {
        return Ipopt::NonIpopt_Exception_Thrown;
    }
}

}  // namespace

double StaticOptimizer::calcLeastResidual(const FrameProblem& frame) {
    checkSizes(structure_, frame);
    // Warm (from the last verified answer, without Ipopt when that verifies) unless the options
    // ask for cold solves: the benchmarks' reference keeps one cold solve per question.
    const bool warm = options_.warmStart && options_.activeSetFastPath;
    const LeastResidual::Result& L = warm ? impl_->leastResidual.solveWarm(frame) : impl_->leastResidual.solve(frame);
    return L.verified ? L.residual : std::numeric_limits<double>::quiet_NaN();
}

void StaticOptimizer::Impl::failNonFinite(FrameResult& R) {
    tnlp->clearWarmIterate();
    haveActive = false;
    R.status = FrameStatus::Failed;
    R.method = SolveMethod::Ipopt;
    R.ipoptStatus = "Invalid_Number_In_Frame";
    R.warmStarted = false;
    std::fill(R.x.begin(), R.x.end(), std::numeric_limits<double>::quiet_NaN());
    std::fill(R.equalityMultipliers.begin(), R.equalityMultipliers.end(), std::numeric_limits<double>::quiet_NaN());
}

bool StaticOptimizer::Impl::fastPath(const KktPolisher::Settings& ps, FrameResult& R) {
    FrameTNLP& T = *tnlp;
    std::copy(px.begin(), px.end(), wx.begin());
    std::copy(pActive.begin(), pActive.end(), wActive.begin());
    const double r = T.objectiveScale() / pScale;  // multipliers scale with the cost
    for (std::size_t j = 0; j < wLambda.size(); ++j) wLambda[j] = pLambda[j] * r;
    const auto out = polisher.solve(wx, wActive, wLambda, wzL, wzU, ps);
    R.newtonIterations += out.newtonIterations;
    if (!out.verified) return false;
    accept(T);
    R.status = FrameStatus::Solved;
    R.method = SolveMethod::ActiveSet;
    R.ipoptStatus = "Not_Called";
    R.warmStarted = true;
    std::copy(wx.begin(), wx.end(), R.x.begin());
    std::copy(wLambda.begin(), wLambda.end(), R.equalityMultipliers.begin());
    return true;
}

Ipopt::ApplicationReturnStatus StaticOptimizer::Impl::ipopt(const FrameProblem& frame, const SolverOptions& o,
                                                            bool inject, bool crossed, FrameResult& R) {
    FrameTNLP& T = *tnlp;
    const int n = static_cast<int>(wx.size()), m = static_cast<int>(wLambda.size());
    const bool warm = !inject && o.warmStart && T.hasWarmIterate();
    if (warm) {
        T.setWarmStart();
    } else {
        T.setColdStart(haveX0 ? x0.data() : nullptr);
    }
    setMode(warm, o);
    int nFree = 0;
    for (int i = 0; i < n; ++i) nFree += frame.lower[i] < frame.upper[i];
    setFixedTreatment(nFree <= m && nFree < n);
    T.resetSolveRecord();
    R.warmStarted = warm;
    R.method = SolveMethod::Ipopt;

    // The injected solve gets max_iter 0; afterwards the value in force before (maxIterations,
    // or the user's own max_iter from ipoptOptions) comes back.
    Ipopt::Index maxIter = o.maxIterations;
    if (inject) {
        app->Options()->GetIntegerValue("max_iter", maxIter, "");
        app->Options()->SetIntegerValue("max_iter", 0);
    }
    const Ipopt::ApplicationReturnStatus st = crossed ? Ipopt::Infeasible_Problem_Detected : runIpopt(*app, tnlp);
    if (inject) app->Options()->SetIntegerValue("max_iter", maxIter);
    R.ipoptStatus = crossed ? "Crossed_Bounds" : statusName(st);
    R.iterations = T.lastIteration();
    std::copy(T.solutionX().begin(), T.solutionX().end(), R.x.begin());
    std::copy(T.solutionLambda().begin(), T.solutionLambda().end(), R.equalityMultipliers.begin());
    return st;
}

void StaticOptimizer::Impl::polish(const SolverOptions& o, const KktPolisher::Settings& ps, int n, int m,
                                   FrameResult& R) {
    FrameTNLP& T = *tnlp;
    R.status = FrameStatus::Solved;
    haveActive = false;
    if (o.polish) {
        std::copy(T.solutionX().begin(), T.solutionX().end(), wx.begin());
        std::copy(T.solutionLambda().begin(), T.solutionLambda().end(), wLambda.begin());
        polisher.identify(T.solutionX().data(), T.solutionZL().data(), T.solutionZU().data(), wActive);
        const auto out = polisher.solve(wx, wActive, wLambda, wzL, wzU, ps);
        R.newtonIterations += out.newtonIterations;
        if (out.verified) {
            accept(T, /*keepIpoptIterate=*/true);
            R.method = SolveMethod::IpoptPolished;
            std::copy(wx.begin(), wx.end(), R.x.begin());
            std::copy(wLambda.begin(), wLambda.end(), R.equalityMultipliers.begin());
        }
    }
    // n <= m: Ipopt solved it as a square system, ignoring the cost (see setFixedTreatment).
    // That is the optimum only if the feasible point is unique, which only the KKT test can
    // tell here; an unverified answer is not reported as solved.
    if (n <= m && R.method == SolveMethod::Ipopt) {
        R.status = FrameStatus::Failed;
        R.ipoptStatus = "Square_Problem_Unverified";
        T.clearWarmIterate();
    }
}

void StaticOptimizer::Impl::classifyUnsolved(const FrameProblem& frame, const SolverOptions& o,
                                             Ipopt::ApplicationReturnStatus st, bool crossed, FrameResult& R) {
    FrameTNLP& T = *tnlp;
    T.clearWarmIterate();  // the next frame starts cold
    haveActive = false;
    R.status = FrameStatus::Failed;
    const bool ipoptSaysInfeasible = st == Ipopt::Infeasible_Problem_Detected;
    if (crossed) {
        R.status = FrameStatus::Infeasible;
        return;
    }
    if (!o.confirmInfeasibility) {
        if (ipoptSaysInfeasible) R.status = FrameStatus::Infeasible;
        return;
    }
    // The least-residual problem (LeastResidual.h): Ipopt, then the active-set polish that
    // makes its residual exact. Only a verified residual above the threshold, or Ipopt's own
    // (an upper bound, accurate to ~sqrt(tol)) above it by more than that accuracy, is
    // Infeasible; a verified residual at or below the threshold leaves the frame Failed with
    // leastResidual set (the demand is met to within the threshold, the optimum was not found).
    const LeastResidual::Result& L = leastResidual.solve(frame);
    R.feasibilityIterations = L.ipoptIterations;
    R.newtonIterations += L.newtonIterations;
    if (L.verified) R.leastResidual = L.residual;
    const bool infeasible = L.verified
                                ? L.residual > o.infeasibilityThreshold
                                : L.converged && L.ipoptResidual > o.infeasibilityThreshold +
                                                                       kIpoptResidualAccuracy * std::sqrt(o.tolerance);
    if (infeasible) {
        R.status = FrameStatus::Infeasible;
        std::copy(leastResidual.x().begin(), leastResidual.x().end(), R.x.begin());
    }
}

void StaticOptimizer::Impl::checkUnpolished(const FrameProblem& frame, const SolverOptions& o,
                                            Ipopt::ApplicationReturnStatus st, FrameResult& R) {
    FrameTNLP& T = *tnlp;
    const int n = static_cast<int>(wx.size());
    // Ipopt's Solve_Succeeded meets A x = b only to ~1e-8 |b| per row, not to 1e-8, and with
    // its bounds relaxed by bound_relax_factor (1e-8 relative); Solved_To_Acceptable_Level stops
    // at acceptable_constr_viol_tol (1e-2). Within ~1e-5 of the failure boundary both gave
    // "solved" frames that no point within the bounds solves (seen: acceptable answers missing
    // A x = b by 1e-5 on arm6; a frame 5e-7 beyond capacity "solved" with a residual of 5e-7).
    // So an unverified answer must meet A x = b to the constraint tolerance with its x projected
    // into the bounds. Without the polish (o.polish false: Ipopt's answers as they are) this
    // applies to acceptable answers only.
    const bool succeeded = st == Ipopt::Solve_Succeeded;
    if (succeeded && !o.polish) return;
    for (int i = 0; i < n; ++i) wx[i] = std::min(std::max(R.x[i], frame.lower[i]), frame.upper[i]);
    if (T.evalConstraintViolation(wx.data()) <= o.constraintTolerance) return;
    if (!o.confirmInfeasibility) {
        R.status = FrameStatus::Failed;  // nothing to decide with: not a solution
        return;
    }
    classifyUnsolved(frame, o, st, /*crossed=*/false, R);
    // A Solve_Succeeded answer on a verifiably feasible frame (least residual within the
    // constraint tolerance) stays as Ipopt gave it, just outside the bounds by their relaxation;
    // the next frame starts cold.
    if (succeeded && R.status == FrameStatus::Failed && R.leastResidual <= o.constraintTolerance)
        R.status = FrameStatus::Solved;
}

// One frame: screen the data, then fast path -> Ipopt -> polish, or classify what Ipopt could
// not solve; finish() reports the cost, residuals and time of whatever x the steps left.
const FrameResult& StaticOptimizer::solve(const FrameProblem& frame) { return solveFrame(frame, true); }

const FrameResult& StaticOptimizer::solveFastPathOnly(const FrameProblem& frame) { return solveFrame(frame, false); }

const FrameResult& StaticOptimizer::solveFrame(const FrameProblem& frame, bool ipoptAllowed) {
    const auto t0 = std::chrono::steady_clock::now();
    checkSizes(structure_, frame);
    Impl& I = *impl_;
    FrameTNLP& T = *I.tnlp;
    FrameResult& R = result_;
    const int n = structure_.numVariables(), m = structure_.numEqualities();

    // Non-finite data (a NaN from the formulation) is a failed frame, reported, not solved.
    bool finite = true;
    for (double v : frame.jacobianValues) finite = finite && std::isfinite(v);
    for (double v : frame.rhs) finite = finite && std::isfinite(v);
    for (int i = 0; i < n; ++i)
        finite = finite && !std::isnan(frame.lower[i]) && !std::isnan(frame.upper[i]) && frame.lower[i] != kInf &&
                 frame.upper[i] != -kInf;
    // Bounds must be ordered; a crossed bound is an infeasible frame, not an Ipopt error.
    bool crossed = false;
    for (int i = 0; i < n; ++i)
        if (!(frame.lower[i] <= frame.upper[i])) crossed = true;

    T.setFrame(&frame);
    R.feasibilityIterations = 0;
    R.leastResidual = std::numeric_limits<double>::quiet_NaN();
    R.newtonIterations = 0;
    R.iterations = 0;

    auto finish = [&]() -> const FrameResult& {
        const double s = T.objectiveScale();
        for (int j = 0; j < m; ++j) R.equalityMultipliers[j] /= s;  // to the unscaled cost
        R.objective = T.evalCost(R.x.data());
        R.constraintViolation = T.evalConstraintViolation(R.x.data());
        R.boundViolation = T.evalBoundViolation(R.x.data());
        R.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return R;
    };
    const KktPolisher::Settings ps = makePolishSettings(options_, n);

    // Fault injection (SolverOptions::injectIterationLimitAtSolve): this solve is Ipopt, cold,
    // with no iteration allowed. Every solve() call counts, a frame with non-finite data too.
    const bool inject = ipoptAllowed && solveCount_++ == options_.injectIterationLimitAtSolve;

    if (!finite) {
        I.failNonFinite(R);
        return finish();
    }
    if (!inject && !crossed && options_.warmStart && options_.activeSetFastPath && I.haveActive && I.fastPath(ps, R))
        return finish();
    if (!ipoptAllowed) {  // solveFastPathOnly: not decided here; the warm start stays as it was
        R.status = FrameStatus::Failed;
        R.method = SolveMethod::ActiveSet;
        R.ipoptStatus = "Not_Called";
        R.warmStarted = false;
        return finish();
    }
    const Ipopt::ApplicationReturnStatus st = I.ipopt(frame, options_, inject, crossed, R);
    if (ipoptConverged(st) && !crossed) {
        I.polish(options_, ps, n, m, R);
        if (R.status == FrameStatus::Solved && R.method == SolveMethod::Ipopt)
            I.checkUnpolished(frame, options_, st, R);
    } else {
        I.classifyUnsolved(frame, options_, st, crossed, R);
    }
    return finish();
}

}  // namespace fsim::ida
