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
      solvedStates_(act_.size()),
      solvedTL_(act_.size(), 0.0),
      keptStates_(act_.size()),
      problem_(makeFrame(optimizer.structure())) {
    if (act_.size() != models_.size())
        throw std::invalid_argument("fsim::ida::FatigueLoop: " + std::to_string(act_.size()) +
                                    " activation indices but " + std::to_string(models_.size()) + " fatigue models");
    for (int v : act_)
        if (v < 0 || v >= optimizer.structure().numVariables())
            throw std::invalid_argument("fsim::ida::FatigueLoop: activation index " + std::to_string(v) +
                                        " out of range");
}

void FatigueLoop::setStates(const std::vector<FatigueState>& s) {
    if (s.size() != states_.size()) throw std::invalid_argument("fsim::ida::FatigueLoop::setStates: size mismatch");
    for (std::size_t m = 0; m < s.size(); ++m) FatigueModel::validateState(s[m]);
    states_ = s;
}

FatigueLoop::Summary FatigueLoop::run(double t0, double dt, int numFrames, const Builder& builder,
                                      const Observer& observer, bool stopOnInfeasible) {
    if (!(dt > 0) || !std::isfinite(dt))
        throw std::invalid_argument("fsim::ida::FatigueLoop::run: dt must be positive");
    return runFrames(
        numFrames, [&](int k) { return t0 + k * dt; }, [&](int) { return dt; }, builder, observer, stopOnInfeasible);
}

FatigueLoop::Summary FatigueLoop::run(const std::vector<double>& times, const Builder& builder,
                                      const Observer& observer, bool stopOnInfeasible) {
    if (times.empty()) throw std::invalid_argument("fsim::ida::FatigueLoop::run: no frame times");
    for (std::size_t k = 0; k < times.size(); ++k)
        if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1])))
            throw std::invalid_argument(
                "fsim::ida::FatigueLoop::run: frame times must be finite and increasing (frame " + std::to_string(k) +
                ")");
    const int n = static_cast<int>(times.size());
    auto stepAfter = [&](int k) {
        if (k + 1 < n) return times[k + 1] - times[k];
        return n > 1 ? times[k] - times[k - 1] : 0.0;
    };
    return runFrames(
        n, [&](int k) { return times[k]; }, stepAfter, builder, observer, stopOnInfeasible);
}

template <class TimeAt, class StepAfter>
FatigueLoop::Summary FatigueLoop::runFrames(int numFrames, const TimeAt& timeAt, const StepAfter& stepAfter,
                                            const Builder& builder, const Observer& observer, bool stopOnInfeasible) {
    Summary S;
    int lastSolvedFrame = -1;
    for (int k = 0; k < numFrames; ++k) {
        const double t = timeAt(k);
        const double dt = stepAfter(k);
        for (std::size_t m = 0; m < states_.size(); ++m) rc_[m] = states_[m].residualCapacity();
        builder(k, t, rc_, problem_);
        const FrameResult& r = opt_.solve(problem_);
        ++S.framesRun;
        S.lastStatus = r.status;
        S.lastIpoptStatus = r.ipoptStatus;
        S.lastIterations = r.iterations;
        S.lastConstraintViolation = r.constraintViolation;
        S.lastFrameTime = t;
        const bool advance =
            r.status == FrameStatus::Solved || (r.status == FrameStatus::Infeasible && !stopOnInfeasible);
        if (r.status == FrameStatus::Solved) {
            ++S.framesSolved;
            S.lastSolvedTime = t;
            lastSolvedFrame = k;
        } else if (r.status == FrameStatus::Infeasible) {
            if (S.firstInfeasibleFrame < 0) {
                S.firstInfeasibleFrame = k;
                S.firstInfeasibleTime = t;
                S.enduranceTime = t;
            }
        } else {
            ++S.failedFrames;
        }
        if (advance) {
            if (r.status == FrameStatus::Solved) solvedStates_ = states_;
            for (std::size_t m = 0; m < states_.size(); ++m) {
                // TL = F_CE / F^_CE = a RC (see the file comment); clamp a's bound round-off.
                const double a = std::min(1.0, std::max(0.0, r.x[act_[m]]));
                const double TL = std::min(1.0, std::max(0.0, a * rc_[m]));
                if (r.status == FrameStatus::Solved) solvedTL_[m] = TL;
                states_[m] = models_[m].advance(states_[m], TL, dt);
            }
        }
        const bool keepGoing = observer ? observer(k, t, r, states_) : true;
        if (!keepGoing) S.stoppedByObserver = true;
        const bool stopsHere = r.status == FrameStatus::Infeasible && stopOnInfeasible;
        if (stopsHere && lastSolvedFrame == k - 1 && k > 0)
            S.enduranceTime = locateFailure(k, timeAt(k - 1), t, builder, S);
        if (!keepGoing || r.status == FrameStatus::Failed || stopsHere) break;
    }
    return S;
}

bool FatigueLoop::provesFeasible(const FrameResult& r) const {
    // A verified solution x within the bounds proves r* <= ||A x - b||_2 <= sqrt(m) max_j
    // |(A x - b)_j|: where that bound is within the tolerance no least-residual solve is needed.
    const double sqrtM = std::sqrt(static_cast<double>(opt_.structure().numEqualities()));
    return r.status == FrameStatus::Solved && r.method != SolveMethod::Ipopt &&
           sqrtM * r.constraintViolation <= opt_.options().constraintTolerance;
}

int FatigueLoop::probeSide(const FrameResult& r, Summary& S) {
    // The side is that of the least residual r* = min max_j |(A x - b)_j| over the bounds: beyond
    // the boundary when r* > the constraint tolerance. Unless a verified solution proves it
    // within (provesFeasible), r* is computed (exact, verified), unless the frame's own solve did
    // (Infeasible or Failed frames).
    const double tol = opt_.options().constraintTolerance;
    if (provesFeasible(r)) return -1;
    const FrameStatus status = r.status;
    const double leastResidual = std::isnan(r.leastResidual) ? opt_.calcLeastResidual(problem_) : r.leastResidual;
    if (!std::isnan(leastResidual)) {
        if (status != FrameStatus::Solved && leastResidual <= tol) ++S.unsolvedFeasibleProbes;
        return leastResidual > tol ? +1 : -1;
    }
    // Not verified: the frame's status decides, a Failed frame nothing.
    if (status == FrameStatus::Solved) return -1;
    return status == FrameStatus::Infeasible ? +1 : 0;
}

int FatigueLoop::probeSideCheaply(Summary& S) {
    // A probe asks only which side of the boundary it lies on, so the full solve (whose Ipopt
    // run on an infeasible frame is most of the cost: restoration, then the least-residual
    // solve anyway) is not needed: a fast-path answer within the tolerance proves feasibility,
    // otherwise the verified least residual decides, and the full solve only when that does not
    // verify. The same decision as probeSide's, r* <= constraintTolerance.
    if (provesFeasible(opt_.solveFastPathOnly(problem_))) return -1;
    const double leastResidual = opt_.calcLeastResidual(problem_);
    if (!std::isnan(leastResidual)) return leastResidual > opt_.options().constraintTolerance ? +1 : -1;
    return probeSide(opt_.solve(problem_), S);
}

double FatigueLoop::locateFailure(int frame, double tSolved, double tInfeasible, const Builder& builder, Summary& S) {
    keptStates_ = states_;
    const double tol = kFailureTimeTolerance * (tInfeasible - tSolved);
    double lo = tSolved, hi = tInfeasible;
    // Each probe halves the bracket: log2(1 / kFailureTimeTolerance) = 20 probes; the bound
    // only guards against a NaN time.
    for (int probe = 0; probe < 64 && hi - lo > tol; ++probe) {
        const double t = 0.5 * (lo + hi);
        for (std::size_t m = 0; m < states_.size(); ++m) {
            states_[m] = models_[m].advance(solvedStates_[m], solvedTL_[m], t - tSolved);
            rc_[m] = states_[m].residualCapacity();
        }
        builder(frame, t, rc_, problem_);
        ++S.failureProbes;
        const int side = probeSideCheaply(S);
        if (side == 0) break;  // undecided: keep the earliest time known beyond the boundary
        (side < 0 ? lo : hi) = t;
    }
    states_ = keptStates_;
    for (std::size_t m = 0; m < states_.size(); ++m) rc_[m] = states_[m].residualCapacity();
    builder(frame, tInfeasible, rc_, problem_);
    return hi;
}

}  // namespace fsim::ida
