// Degenerate frames (issue 8), in both formulations: the redundant arm (bench/models/arm6.yaml,
// six muscles, two bounded drivers) switches muscles on and off, and at each switch some
// activations are ~0 where sum sigma^3 has zero gradient and curvature. There the answer moves
// like sqrt(tolerance) with any slack in the KKT test: a driver-bound multiplier of the wrong
// sign by only 2e-9 (once accepted by a 1e-8 dual tolerance) moved TRImed by 9e-5 at frame 10.
// The fast path (previous active set, Newton, KKT test) and the reference (one cold Ipopt solve
// + polish per frame) must give the same activations within the benchmark's 1e-6 over the first
// 6 s (301 frames, switches at frames 10, 90, 210, 290). Measured: 2e-9 natural, 6e-11 Simbody.
#include "validation/FormulationFactory.h"
#include "validation/ModelLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace fsim;
using namespace fsim::validation;

class FastPathReference : public ::testing::TestWithParam<const char*> {};

TEST_P(FastPathReference, SameActivationsOnDegenerateFrames) {
    const auto desc = model::loadModelFile(std::string(FSIM_SOURCE_DIR) + "/bench/models/arm6.yaml");
    auto f = makeFormulation(desc, GetParam());
    IdaOptions o = IdaOptions::fromAnalysis(desc.analysis);
    o.untilFailure = false;
    o.startTime = 0.0;
    o.endTime = 6.0;
    std::vector<std::vector<double>> act[2];
    for (int ref = 0; ref < 2; ++ref) {
        o.referenceSolver = ref == 1;
        f->runStaticOptimization(o, [&](const IdaFrame& fr) {
            EXPECT_EQ(fr.status, "solved") << fr.index;
            if (ref == 1) {
                EXPECT_NE(fr.solverStatus, "Not_Called") << "the reference calls Ipopt every frame";
            }
            std::vector<double> a;
            for (const auto& m : fr.muscles) a.push_back(m.activation);
            act[ref].push_back(a);
            return true;
        });
    }
    ASSERT_EQ(act[0].size(), 301u);
    ASSERT_EQ(act[1].size(), 301u);
    double worst = 0;
    for (size_t k = 0; k < act[0].size(); ++k)
        for (size_t j = 0; j < act[0][k].size(); ++j) {
            EXPECT_NEAR(act[0][k][j], act[1][k][j], 1e-6) << "frame " << k << " muscle " << j;
            worst = std::max(worst, std::fabs(act[0][k][j] - act[1][k][j]));
        }
    std::printf("%s, arm6, 301 frames: max |a_fast - a_reference| = %.3g\n", GetParam(), worst);
}

INSTANTIATE_TEST_SUITE_P(BothFormulations, FastPathReference, ::testing::Values("natural", "simbody"));
