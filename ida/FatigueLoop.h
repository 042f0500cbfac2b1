#pragma once
/// @file FatigueLoop.h
/// A fatigue-aware frame loop around StaticOptimizer (paper Sec. 2.5, DESIGN.md "The static
/// optimizer"), still formulation-free: the caller builds each frame's problem in a callback from
/// the muscles' current residual capacities.
///
/// Frame k is at time t_k = t0 + k dt. For each frame:
///  1. builder(k, t_k, RC, problem) fills A, b, bounds and weights, using RC_m = M_A + M_R of
///     each muscle (Eq. 21) to scale its available force F^f_CE = RC F^_CE (Eq. 22), e.g. the
///     activation column of A is -chi^T * RC and the sigma^3 weight is (RC F^_CE / PCSA)^3;
///  2. the optimizer solves it;
///  3. if solved, each muscle's FatigueState advances over [t_k, t_k + dt] with the frame's
///     target load held constant. DESIGN.md defines TL = F_CE / F^_CE (demanded contractile force
///     over the current *unfatigued* maximum). With F_CE = a RC F^_CE (Eq. 7, 22) this is
///     TL = a * RC. (a is clamped into [0, 1] first, removing only Ipopt's bound round-off.)
/// The loop stops at the first frame that is not solved (by default); if that frame is
/// infeasible its time is the endurance time (the motion can no longer be performed).

#include "ida/StaticOptimizer.h"
#include "muscle/FatigueModel.h"

#include <functional>
#include <vector>

namespace fsim::ida {

class FatigueLoop {
public:
    /// Fill `problem` for frame `frame` at time `time`; residualCapacity[m] is muscle m's RC.
    using Builder = std::function<void(int frame, double time,
                                       const std::vector<double>& residualCapacity,
                                       FrameProblem& problem)>;
    /// Called after every frame with the result and the states *after* the frame's advance (the
    /// states are unchanged when the frame was not solved). Return false to stop the loop.
    using Observer = std::function<bool(int frame, double time, const FrameResult& result,
                                        const std::vector<FatigueState>& states)>;

    struct Summary {
        int framesRun = 0;     ///< frames attempted
        int framesSolved = 0;  ///< frames solved
        FrameStatus lastStatus = FrameStatus::Solved;
        const char* lastIpoptStatus = "Not_Solved";
        /// Time of the first infeasible frame; NaN if every frame was feasible.
        double enduranceTime = std::numeric_limits<double>::quiet_NaN();
        int firstInfeasibleFrame = -1;
        double lastSolvedTime = std::numeric_limits<double>::quiet_NaN();
        int failedFrames = 0;  ///< frames with FrameStatus::Failed
    };

    /// @param activationVariables index in x of each muscle's activation
    /// @param models each muscle's fatigue model (same order)
    /// Throws std::invalid_argument on size mismatch or an index out of range.
    FatigueLoop(StaticOptimizer& optimizer, std::vector<int> activationVariables,
                std::vector<FatigueModel> models);

    /// Run up to numFrames frames from t0 with step dt > 0. With stopOnInfeasible false an
    /// infeasible frame does not stop the loop: the muscles then advance with the activations
    /// of the least-residual point (what they can do at most), and the loop continues. A Failed
    /// frame always stops it (its x is not a trustworthy load history).
    Summary run(double t0, double dt, int numFrames, const Builder& builder,
                const Observer& observer = Observer(), bool stopOnInfeasible = true);

    const std::vector<FatigueState>& states() const { return states_; }
    void setStates(const std::vector<FatigueState>& s);
    /// The frame problem the loop hands to the builder (persists across frames and runs, so the
    /// builder may fill constant entries once).
    FrameProblem& problem() { return problem_; }

private:
    StaticOptimizer& opt_;
    std::vector<int> act_;
    std::vector<FatigueModel> models_;
    std::vector<FatigueState> states_;
    std::vector<double> rc_;
    FrameProblem problem_;
};

}  // namespace fsim::ida
