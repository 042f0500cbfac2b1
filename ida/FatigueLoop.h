#pragma once
/// @file FatigueLoop.h
/// A fatigue-aware frame loop around StaticOptimizer (paper Sec. 2.5), still formulation-free:
/// the caller builds each frame's problem in a callback from the muscles' current residual
/// capacities.
///
/// Frame k is at time t_k = t0 + k dt. For each frame:
///  1. builder(k, t_k, RC, problem) fills A, b, bounds and weights, using RC_m = M_A + M_R of
///     each muscle (Eq. 21) to scale its available force F^f_CE = RC F^_CE (Eq. 22), e.g. the
///     activation column of A is -chi^T * RC and the sigma^3 weight is (RC F^_CE / PCSA)^3;
///  2. the optimizer solves it;
///  3. if solved, each muscle's FatigueState advances over [t_k, t_k + dt] with the frame's
///     target load held constant. The target load is TL = F_CE / F^_CE (demanded contractile
///     force over the current *unfatigued* maximum). With F_CE = a RC F^_CE (Eq. 7, 22) this is
///     TL = a * RC. (a is clamped into [0, 1] first, removing only Ipopt's bound round-off.)
/// The loop stops at the first frame that is not solved (by default).
///
/// ### Endurance time
/// When the loop stops at an infeasible frame k that follows a solved frame k-1, the failure
/// instant t_f in (t_{k-1}, t_k] is located on the same assumptions the run makes between frames:
/// at a time t in that interval the muscles' fatigue state is the exact solution of Eq. 26 from
/// frame k-1's state with frame k-1's target loads held (FatigueModel::advance over t - t_{k-1}),
/// and the demanded load is the builder's frame problem at t (the motion, loads and residual
/// capacities at t). t_f is the exact capacity boundary, found by bisection (beyond it at t_k,
/// before it at t_{k-1}) to kFailureTimeTolerance * dt: a probe lies beyond it when its least
/// residual r* = min max_j |(A x - b)_j| over the bounds (LeastResidual.h, exact: verified by an
/// active-set solve) exceeds SolverOptions::constraintTolerance (1e-8), i.e. when even the
/// least-squares point misses A x = b by more than the optimizer's own tolerance. That is decided for the frame at t
/// alone, whatever the optimizer made of it: a verified solution x within the bounds with
/// sqrt(m) max_j |(A x - b)_j| <= the tolerance proves r* within it (no further solve); so a
/// probe first tries the active-set fast path alone, then (no verified answer) its verified r*
/// decides without the full solve, and only when r* does not verify is the frame solved in full
/// and decided by its status as below. So warm
/// and cold optimizers locate the same t_f: frames between t_f and the Infeasible threshold
/// (r* up to SolverOptions::infeasibilityThreshold) are neither solvable nor called
/// Infeasible, and which of them a solver happened to solve no longer matters. When r* does not
/// verify, the probe's status decides (Solved before, Infeasible beyond); a Failed one ends the
/// bisection (t_f is then the earliest time known beyond). So the endurance
/// time follows the continuous fatigue state instead of stepping by dt: it converges as the frame
/// rate grows. After the bisection the builder is called once more at (t_k, frame k's residual
/// capacities), so the caller's state is that of frame k again. An infeasible first frame has
/// t_f = t_0 (nothing before it).

#include "ida/StaticOptimizer.h"
#include "muscle/FatigueModel.h"

#include <functional>
#include <limits>
#include <vector>

namespace fsim::ida {

class FatigueLoop {
public:
    /// Fill `problem` for frame `frame` at time `time`; residualCapacity[m] is muscle m's RC.
    using Builder =
        std::function<void(int frame, double time, const std::vector<double>& residualCapacity, FrameProblem& problem)>;
    /// Called after every frame with the result and the states *after* the frame's advance (the
    /// states are unchanged when the frame was not solved). Return false to stop the loop.
    using Observer =
        std::function<bool(int frame, double time, const FrameResult& result, const std::vector<FatigueState>& states)>;

    struct Summary {
        int framesRun = 0;     ///< frames attempted
        int framesSolved = 0;  ///< frames solved
        FrameStatus lastStatus = FrameStatus::Solved;
        const char* lastIpoptStatus = "Not_Solved";
        int lastIterations = 0;              ///< Ipopt iterations of the last frame
        double lastConstraintViolation = 0;  ///< max |A x - b| of the last frame (units of b)
        double lastFrameTime = std::numeric_limits<double>::quiet_NaN();  ///< [s]
        /// The located failure instant t_f (see "Endurance time" above) [s]; NaN if every frame
        /// was feasible.
        double enduranceTime = std::numeric_limits<double>::quiet_NaN();
        int firstInfeasibleFrame = -1;
        /// Time of the first infeasible frame, t_k [s]; NaN if every frame was feasible.
        double firstInfeasibleTime = std::numeric_limits<double>::quiet_NaN();
        double lastSolvedTime = std::numeric_limits<double>::quiet_NaN();
        int failedFrames = 0;   ///< frames with FrameStatus::Failed
        int failureProbes = 0;  ///< solves spent locating t_f
        /// Probes solved in full (their least residual did not verify at first) that the
        /// optimizer did not solve but whose verified least residual is within the constraint
        /// tolerance (counted before the boundary; see "Endurance time").
        int unsolvedFeasibleProbes = 0;
        bool stoppedByObserver = false;  ///< the observer returned false
    };

    /// Bisection tolerance of the failure instant, relative to dt.
    static constexpr double kFailureTimeTolerance = 1e-6;

    /// @param activationVariables index in x of each muscle's activation
    /// @param models each muscle's fatigue model (same order)
    /// Throws std::invalid_argument on size mismatch or an index out of range.
    FatigueLoop(StaticOptimizer& optimizer, std::vector<int> activationVariables, std::vector<FatigueModel> models);

    /// Run up to numFrames frames from t0 with step dt > 0. With stopOnInfeasible false an
    /// infeasible frame does not stop the loop: the muscles then advance with the activations
    /// of the least-residual point (what they can do at most), and the loop continues. A Failed
    /// frame always stops it (its x is not a trustworthy load history). The failure instant is
    /// located only when the loop stops at the infeasible frame (stopOnInfeasible).
    Summary run(double t0, double dt, int numFrames, const Builder& builder, const Observer& observer = Observer(),
                bool stopOnInfeasible = true);
    /// The same at given frame times (strictly increasing, at least one): after frame k the
    /// states advance by times[k+1] - times[k], after the last frame by the gap before it (or 0
    /// for a single frame). Throws std::invalid_argument on times that do not increase.
    Summary run(const std::vector<double>& times, const Builder& builder, const Observer& observer = Observer(),
                bool stopOnInfeasible = true);

    const std::vector<FatigueState>& states() const { return states_; }
    void setStates(const std::vector<FatigueState>& s);
    /// The frame problem the loop hands to the builder (persists across frames and runs, so the
    /// builder may fill constant entries once).
    FrameProblem& problem() { return problem_; }

private:
    /// Bisection for t_f in (tSolved, tInfeasible] (see "Endurance time"); leaves states_,
    /// rc_ and the builder as they were for the infeasible frame.
    /// The frame loop; frame k at timeAt(k), its advance stepAfter(k).
    template <class TimeAt, class StepAfter>
    Summary runFrames(int numFrames, const TimeAt& timeAt, const StepAfter& stepAfter, const Builder& builder,
                      const Observer& observer, bool stopOnInfeasible);
    double locateFailure(int frame, double tSolved, double tInfeasible, const Builder& builder, Summary& S);
    /// Which side of the boundary a probe with result r (for problem_) lies on: -1 before, +1
    /// beyond, 0 undecided (see "Endurance time").
    int probeSide(const FrameResult& r, Summary& S);
    /// Whether r is a verified solution whose residual bounds r* within the constraint tolerance.
    bool provesFeasible(const FrameResult& r) const;
    /// The same decision for problem_ without the full solve where possible: a fast-path answer
    /// (StaticOptimizer::solveFastPathOnly), else the verified least residual, else
    /// probeSide(solve()).
    int probeSideCheaply(Summary& S);

    StaticOptimizer& opt_;
    std::vector<int> act_;
    std::vector<FatigueModel> models_;
    std::vector<FatigueState> states_;
    std::vector<double> rc_;
    std::vector<FatigueState> solvedStates_;  ///< states at the start of the last solved frame
    std::vector<double> solvedTL_;            ///< that frame's target loads
    std::vector<FatigueState> keptStates_;    ///< scratch of locateFailure
    FrameProblem problem_;
};

}  // namespace fsim::ida
