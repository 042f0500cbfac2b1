// "No allocation per frame in the hot loop": count heap allocations around solve().
//
// This executable interposes malloc/calloc/realloc (glibc: symbols defined in the executable
// take precedence over libc's for every library, and __libc_* are the real allocators), so it
// sees operator new, std::vector, Eigen (which uses malloc) and Ipopt alike. It is a separate
// executable so that the interposition touches no other test.
#include "ida/FatigueLoop.h"
#include "ida/StaticOptimizer.h"
#include "tests/ida/JointProblem.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
std::atomic<long> gAllocations{0};
}

extern "C" void* malloc(std::size_t n) {
    gAllocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t m) {
    gAllocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_calloc(n, m);
}
extern "C" void* realloc(void* p, std::size_t n) {
    gAllocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_realloc(p, n);
}

namespace fsim::ida {
namespace {

using test::JointProblem;

JointProblem problem() {
    JointProblem jp;
    jp.joints = 2;
    jp.muscles = 4;
    jp.momentArm = {0.03, 0.0, 0.025, 0.0, 0.02, 0.015, 0.0, 0.04};
    jp.maxForce = {900, 600, 400, 1100};
    jp.passiveForce = {5, 0, 2, 0};
    for (double F : jp.maxForce) jp.pcsa.push_back(F / 0.6e6);
    jp.eps = {1e-3, 1e-3};
    jp.torque = {12, 9};
    return jp;
}

TEST(Allocation, FastPathFramesDoNotAllocate) {
    JointProblem jp = problem();
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    ASSERT_EQ(opt.solve(f).method, SolveMethod::IpoptPolished);  // first frame: Ipopt
    int fast = 0;
    const std::vector<double> rc(jp.muscles, 1.0);
    const long before = gAllocations.load();
    for (int k = 1; k <= 200; ++k) {
        jp.torque[0] = 12 + 3 * std::sin(0.05 * k);
        jp.torque[1] = 9 + 2 * std::cos(0.05 * k);
        jp.fill(rc, f);  // writes into the frame's existing buffers
        fast += opt.solve(f).method == SolveMethod::ActiveSet;
    }
    const long after = gAllocations.load();
    ASSERT_EQ(fast, 200);  // the premise: all frames took the fast path
    EXPECT_EQ(after - before, 0) << "heap allocations in 200 fast-path frames";
}

TEST(Allocation, FatigueLoopFramesDoNotAllocate) {
    JointProblem jp = problem();
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FatigueLoop loop(opt, {2, 3, 4, 5}, std::vector<FatigueModel>(4));
    int k0 = 0;
    auto build = [&](int k, double, const std::vector<double>& rc, FrameProblem& f) {
        jp.torque[0] = 12 + 3 * std::sin(0.05 * (k + k0));
        jp.fill(rc, f);
    };
    loop.run(0.0, 0.01, 2, build);  // the first frame calls Ipopt
    k0 = 2;
    const long before = gAllocations.load();
    const auto summary = loop.run(0.02, 0.01, 300, build);
    const long after = gAllocations.load();
    ASSERT_EQ(summary.framesSolved, 300);
    EXPECT_EQ(after - before, 0) << "heap allocations in 300 fatigue-loop frames";
}

TEST(Allocation, CounterSeesIpoptFrames) {
    // The counter is live: a frame that calls Ipopt allocates (Ipopt builds its algorithm
    // objects in every OptimizeTNLP); that cost is Ipopt's, outside this library's control.
    JointProblem jp = problem();
    ProblemStructure s = jp.structure();
    StaticOptimizer opt(s);
    FrameProblem f = makeFrame(s);
    jp.fill(f);
    const long before = gAllocations.load();
    opt.solve(f);
    EXPECT_GT(gAllocations.load() - before, 100);
}

}  // namespace
}  // namespace fsim::ida
