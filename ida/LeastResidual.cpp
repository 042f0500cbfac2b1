#include "ida/LeastResidual.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fsim::ida {

namespace {

// Variables [x; r], rows A x - r = b, cost sum_j 1/2 r_j^2 (weight 1/2, exponent 2 on each r_j;
// the x have weight 0, so the Newton solve's regularisation is their only curvature).
ProblemStructure makeQpStructure(const ProblemStructure& s) {
    const int n = s.numVariables(), m = s.numEqualities();
    std::vector<int> rows = s.jacobianRows(), cols = s.jacobianCols();
    for (int j = 0; j < m; ++j) {
        rows.push_back(j);
        cols.push_back(n + j);
    }
    return ProblemStructure(n + m, m, std::move(rows), std::move(cols), std::vector<double>(n + m, 2.0));
}

}  // namespace

LeastResidual::LeastResidual(const ProblemStructure& s, const SolverOptions& o)
    : n_(s.numVariables()),
      m_(s.numEqualities()),
      qpStructure_(makeQpStructure(s)),
      qp_(makeFrame(qpStructure_)),
      tnlp_(new FrameTNLP(qpStructure_)),
      app_(makeIpoptApplication(o, /*quadratic=*/true)),
      polisher_(qpStructure_, *tnlp_),
      wx_(n_ + m_),
      wLambda_(m_),
      wzL_(n_ + m_),
      wzU_(n_ + m_),
      x_(n_),
      active_(n_ + m_, 0),
      resid_(m_),
      nnzA_(s.numJacobianNonzeros()) {
    const int nnz = nnzA_;
    for (int j = 0; j < m_; ++j) {
        qp_.jacobianValues[nnz + j] = -1.0;
        qp_.weights[n_ + j] = 0.5;
    }
    settings_ = makePolishSettings(o, n_ + m_);
}

void LeastResidual::setFrame(const FrameProblem& frame) {
    std::copy(frame.jacobianValues.begin(), frame.jacobianValues.end(), qp_.jacobianValues.begin());
    std::copy(frame.rhs.begin(), frame.rhs.end(), qp_.rhs.begin());
    std::copy(frame.lower.begin(), frame.lower.end(), qp_.lower.begin());
    std::copy(frame.upper.begin(), frame.upper.end(), qp_.upper.begin());
    tnlp_->setFrame(&qp_);
}

void LeastResidual::keepWarm() {
    warmX_ = wx_;
    warmLambda_ = wLambda_;
    warmActive_ = active_;
    haveWarm_ = true;
}

const LeastResidual::Result& LeastResidual::solveWarm(const FrameProblem& frame) {
    if (!haveWarm_) return solve(frame);
    Result& R = result_;
    R = Result();
    setFrame(frame);
    // Start: the last answer's x within this frame's bounds, r = A x - b (the rows then hold),
    // its multipliers and active bounds.
    std::copy(warmX_.begin(), warmX_.end(), wx_.begin());
    for (int i = 0; i < n_; ++i) wx_[i] = std::min(std::max(wx_[i], qp_.lower[i]), qp_.upper[i]);
    residualOf(wx_.data());
    std::copy(resid_.begin(), resid_.end(), wx_.begin() + n_);
    std::copy(warmLambda_.begin(), warmLambda_.end(), wLambda_.begin());
    std::copy(warmActive_.begin(), warmActive_.end(), active_.begin());
    const KktPolisher::Outcome out = polisher_.solve(wx_, active_, wLambda_, wzL_, wzU_, settings_);
    if (!out.verified) {
        solve(frame);
        R.newtonIterations += out.newtonIterations;
        return R;
    }
    R.newtonIterations = out.newtonIterations;
    R.verified = true;
    std::copy(wx_.begin(), wx_.begin() + n_, x_.begin());
    R.residual = residualOf(x_.data());
    keepWarm();
    return R;
}

const LeastResidual::Result& LeastResidual::solve(const FrameProblem& frame) {
    Result& R = result_;
    R = Result();
    setFrame(frame);
    FrameTNLP& T = *tnlp_;
    T.setColdStart(nullptr);
    T.resetSolveRecord();
    Ipopt::ApplicationReturnStatus st = Ipopt::Internal_Error;
    try {
        st = app_->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp_)));
    } catch (...) {
        st = Ipopt::NonIpopt_Exception_Thrown;
    }
    R.ipoptIterations = T.lastIteration();
    if (!ipoptConverged(st)) return R;
    R.converged = true;
    const std::vector<double>& xi = T.solutionX();
    std::copy(xi.begin(), xi.end(), wx_.begin());
    std::copy(T.solutionLambda().begin(), T.solutionLambda().end(), wLambda_.begin());
    polisher_.identify(xi.data(), T.solutionZL().data(), T.solutionZU().data(), active_);
    const KktPolisher::Outcome out = polisher_.solve(wx_, active_, wLambda_, wzL_, wzU_, settings_);
    R.newtonIterations = out.newtonIterations;
    R.verified = out.verified;
    if (out.verified) keepWarm();
    R.ipoptResidual = residualOf(xi.data());
    const std::vector<double>& xs = out.verified ? wx_ : xi;
    std::copy(xs.begin(), xs.begin() + n_, x_.begin());
    R.residual = residualOf(x_.data());
    return R;
}

double LeastResidual::residualOf(const double* x) {
    // max_j |(A x - b)_j| from the x part alone (A x - r = b holds only to the constraint
    // tolerance, so r is not read): A's entries are the first ones of the QP's pattern.
    const auto& rows = qpStructure_.jacobianRows();
    const auto& cols = qpStructure_.jacobianCols();
    for (int j = 0; j < m_; ++j) resid_[j] = -qp_.rhs[j];
    for (int e = 0; e < nnzA_; ++e) resid_[rows[e]] += qp_.jacobianValues[e] * x[cols[e]];
    double worst = 0;
    for (double v : resid_) worst = std::max(worst, std::fabs(v));
    return worst;
}

}  // namespace fsim::ida
