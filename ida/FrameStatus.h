#pragma once
/// @file FrameStatus.h
/// The outcome of one static-optimization frame (StaticOptimizer::solve), on its own so that
/// layers above can name it without the optimizer's interface.

namespace fsim::ida {

enum class FrameStatus {
    Solved,      ///< a KKT-verified answer, or an Ipopt answer that meets A x = b (FrameResult::x says which)
    Infeasible,  ///< no x satisfies A x = b within the bounds (confirmed, see SolverOptions)
    Failed,      ///< anything else: see FrameResult::ipoptStatus
};
/// "solved" | "infeasible" | "failed" (the words of the result files and summaries).
const char* toString(FrameStatus s);

}  // namespace fsim::ida
