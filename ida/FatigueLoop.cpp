#include "ida/FatigueLoop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fsim::ida {

FatigueLoop::FatigueLoop(StaticOptimizer& optimizer, std::vector<int> activationVariables,
                         std::vector<FatigueModel> models)
    : opt_(optimizer),
      act_(std::move(activationVariables)),
      models_(std::move(models)),
      states_(act_.size()),
      rc_(act_.size(), 1.0),
      problem_(makeFrame(optimizer.structure())) {
    if (act_.size() != models_.size())
        throw std::invalid_argument("fsim::ida::FatigueLoop: " + std::to_string(act_.size()) +
                                    " activation indices but " + std::to_string(models_.size()) +
                                    " fatigue models");
    for (int v : act_)
        if (v < 0 || v >= optimizer.structure().numVariables())
            throw std::invalid_argument("fsim::ida::FatigueLoop: activation index " +
                                        std::to_string(v) + " out of range");
}

void FatigueLoop::setStates(const std::vector<FatigueState>& s) {
    if (s.size() != states_.size())
        throw std::invalid_argument("fsim::ida::FatigueLoop::setStates: size mismatch");
    for (std::size_t m = 0; m < s.size(); ++m) FatigueModel::validateState(s[m]);
    states_ = s;
}

FatigueLoop::Summary FatigueLoop::run(double t0, double dt, int numFrames, const Builder& builder,
                                      const Observer& observer, bool stopOnInfeasible) {
    if (!(dt > 0) || !std::isfinite(dt))
        throw std::invalid_argument("fsim::ida::FatigueLoop::run: dt must be positive");
    Summary S;
    for (int k = 0; k < numFrames; ++k) {
        const double t = t0 + k * dt;
        for (std::size_t m = 0; m < states_.size(); ++m) rc_[m] = states_[m].residualCapacity();
        builder(k, t, rc_, problem_);
        const FrameResult& r = opt_.solve(problem_);
        ++S.framesRun;
        S.lastStatus = r.status;
        S.lastIpoptStatus = r.ipoptStatus;
        const bool advance = r.status == FrameStatus::Solved ||
                             (r.status == FrameStatus::Infeasible && !stopOnInfeasible);
        if (r.status == FrameStatus::Solved) {
            ++S.framesSolved;
            S.lastSolvedTime = t;
        } else if (r.status == FrameStatus::Infeasible) {
            if (S.firstInfeasibleFrame < 0) {
                S.firstInfeasibleFrame = k;
                S.enduranceTime = t;
            }
        } else {
            ++S.failedFrames;
        }
        if (advance) {
            for (std::size_t m = 0; m < states_.size(); ++m) {
                // TL = F_CE / F^_CE = a RC (see the file comment); clamp a's bound round-off.
                const double a = std::min(1.0, std::max(0.0, r.x[act_[m]]));
                const double TL = std::min(1.0, std::max(0.0, a * rc_[m]));
                states_[m] = models_[m].advance(states_[m], TL, dt);
            }
        }
        const bool keepGoing = observer ? observer(k, t, r, states_) : true;
        if (!keepGoing) break;
        if (r.status == FrameStatus::Failed) break;
        if (r.status == FrameStatus::Infeasible && stopOnInfeasible) break;
    }
    return S;
}

}  // namespace fsim::ida
