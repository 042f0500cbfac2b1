// The natural IDA's joint-space form (formulations/natural/IdaProblem.h) against the paper's full
// form with every constraint multiplier an unknown (IdaOptions::eliminateReactions = false): the
// same activations, driver efforts and joint reactions frame by frame, and the same endurance
// time, on the elbow (one muscle, until failure), the redundant arm (six muscles, bounded
// drivers, muscles switching on and off) and the full-body tree (92 muscles, spherical joints as
// chains of three revolutes, welds).
#include "formulations/FormulationFactory.h"
#include "model/ModelLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace fsim;
using namespace fsim::formulations;

namespace {

struct IdaRun {
    std::vector<IdaFrame> frames;
    IdaSummary summary;
};

IdaRun run(const model::ModelDescription& desc, IdaOptions o, bool eliminate) {
    o.eliminateReactions = eliminate;
    IdaRun r;
    auto f = makeFormulation(desc, "natural");
    r.summary = f->runStaticOptimization(o, [&](const IdaFrame& fr) {
        r.frames.push_back(fr);
        return true;
    });
    return r;
}

double magnitude(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/// Worst differences between the two runs, frame by frame: activations (absolute), driver
/// efforts and reactions (relative to 1 + the largest magnitude of the frame).
struct Differences {
    double activation = 0, effort = 0, reaction = 0, largestReaction = 0;
};

Differences compare(const IdaRun& a, const IdaRun& b) {
    Differences d;
    EXPECT_EQ(a.frames.size(), b.frames.size());
    for (std::size_t k = 0; k < std::min(a.frames.size(), b.frames.size()); ++k) {
        const IdaFrame &x = a.frames[k], &y = b.frames[k];
        EXPECT_EQ(x.status, y.status) << "frame " << k;
        if (x.status != FrameStatus::Solved || y.status != FrameStatus::Solved) continue;
        for (std::size_t m = 0; m < x.muscles.size(); ++m)
            d.activation = std::max(d.activation, std::fabs(x.muscles[m].activation - y.muscles[m].activation));
        double scale = 1;
        for (double e : x.driverEfforts) scale = std::max(scale, 1 + std::fabs(e));
        for (std::size_t j = 0; j < x.driverEfforts.size(); ++j)
            d.effort = std::max(d.effort, std::fabs(x.driverEfforts[j] - y.driverEfforts[j]) / scale);
        double rscale = 1;
        for (const JointReaction& r : x.reactions) rscale = std::max(rscale, 1 + magnitude(r.force));
        for (std::size_t j = 0; j < x.reactions.size(); ++j) {
            Vec3 df, dm;
            for (int i = 0; i < 3; ++i) {
                df[i] = x.reactions[j].force[i] - y.reactions[j].force[i];
                dm[i] = x.reactions[j].moment[i] - y.reactions[j].moment[i];
            }
            d.reaction = std::max(d.reaction, std::max(magnitude(df), magnitude(dm)) / rscale);
            d.largestReaction = std::max(d.largestReaction, magnitude(x.reactions[j].force));
        }
    }
    return d;
}

/// Prints the differences and checks each against `tolerance`, and that the reactions compared
/// are not trivially small (largest force above `largestAtLeast` N).
void expectAgreement(const char* name, std::size_t frames, const Differences& d, double tolerance,
                     double largestAtLeast) {
    std::printf("%s, %zu frames: max |da| %.3g, efforts %.3g, reactions %.3g (largest %.4g N)\n", name, frames,
                d.activation, d.effort, d.reaction, d.largestReaction);
    EXPECT_LT(d.activation, tolerance) << name;
    EXPECT_LT(d.effort, tolerance) << name;
    EXPECT_LT(d.reaction, tolerance) << name;
    EXPECT_GT(d.largestReaction, largestAtLeast) << name;
}

model::ModelDescription load(const std::string& path) {
    return model::loadModelFile(std::string(FSIM_SOURCE_DIR) + path);
}

}  // namespace

// Both forms are verified by the same KKT test (constraints to 1e-8, stationarity 1e-9), so a
// non-degenerate activation agrees to ~1e-9 and efforts and reactions to ~1e-8 relative; the
// arm's switching frames, where sum sigma^3 is flat at a = 0, are held to the benchmarks' 1e-6.
// The endurance time is located by bisection to 1e-6 of a frame step (2e-8 s at 50 Hz); the
// least residual that decides it is in joint torques in one form and in natural-coordinate
// forces in the other, so it may differ by a few steps: 1e-6 s.
TEST(NaturalJointSpaceIda, ElbowUntilFailureIsTheFullForm) {
    const auto desc = load("/examples/elbow/elbow.yaml");
    const IdaOptions o = IdaOptions::fromAnalysis(desc.analysis);
    const IdaRun js = run(desc, o, true), full = run(desc, o, false);
    ASSERT_EQ(js.summary.status, RunStatus::Infeasible);
    ASSERT_EQ(full.summary.status, RunStatus::Infeasible);
    ASSERT_TRUE(js.summary.enduranceTime && full.summary.enduranceTime);
    EXPECT_NEAR(*js.summary.enduranceTime, *full.summary.enduranceTime, 1e-6);
    std::printf("elbow endurance %.15g / %.15g s\n", *js.summary.enduranceTime, *full.summary.enduranceTime);
    EXPECT_GT(js.frames.size(), 1000u);
    expectAgreement("elbow", js.frames.size(), compare(js, full), 1e-8, 10.0);
}

TEST(NaturalJointSpaceIda, RedundantArmIsTheFullForm) {
    const auto desc = load("/bench/models/arm6.yaml");
    IdaOptions o = IdaOptions::fromAnalysis(desc.analysis);
    o.untilFailure = false;
    o.startTime = 0.0;
    o.endTime = 6.0;
    const IdaRun js = run(desc, o, true), full = run(desc, o, false);
    ASSERT_EQ(js.frames.size(), 301u);
    expectAgreement("arm6", js.frames.size(), compare(js, full), 1e-6, 10.0);
}

TEST(NaturalJointSpaceIda, FullBodyTreeIsTheFullForm) {
    const auto desc = load("/bench/models/full_body.yaml");
    IdaOptions o = IdaOptions::fromAnalysis(desc.analysis);
    o.untilFailure = false;
    o.endTime = o.startTime + 2.0;
    const IdaRun js = run(desc, o, true), full = run(desc, o, false);
    ASSERT_GE(js.frames.size(), 100u);
    expectAgreement("full body", js.frames.size(), compare(js, full), 1e-6, 100.0);
}
