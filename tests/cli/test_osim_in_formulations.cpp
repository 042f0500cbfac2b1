// arm26.osim mapped into the model description (wraps dropped) and built by each formulation: at
// every pose of a sweep over both coordinate ranges, each muscle whose path the .osim's kinematics
// finds clear of every wrap object has the same muscle-tendon length and moment arms in the natural
// and Simbody formulations as in OsimKinematics (three independent codes: OpenSim's conventions
// read from the file, the description's joint frames in each formulation).
#include "formulations/FormulationFactory.h"
#include "muscle/HillMuscle.h"
#include "opensim/OsimKinematics.h"
#include "opensim/OsimOverlay.h"
#include "opensim/OsimReader.h"
#include "opensim/OsimToDescription.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace fsim;

TEST(OsimInFormulations, Arm26LengthsAndMomentArmsMatchTheOsimKinematicsWhereNoWrapEngages) {
    const opensim::OsimModel m = opensim::readOsimFile(std::string(FSIM_OSIM_MODELS_DIR) + "/arm26/arm26.osim");
    const opensim::OsimKinematics k(m);
    const model::ModelDescription d = opensim::toModelDescription(m, true).description;
    ASSERT_EQ(formulations::coordinateLayout(d).size(), m.coordinates.size());
    for (const char* name : {"natural", "simbody"}) {
        auto f = formulations::makeFormulation(d, name);
        int compared = 0;
        double worstL = 0, worstR = 0;
        const int n = 9;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                std::vector<double> q(2);
                for (int c = 0; c < 2; ++c) {
                    const auto& r = m.coordinates[c].range;
                    q[c] = r[0] + (r[1] - r[0]) * ((c == 0 ? i : j) + 0.5) / n;
                }
                f->setState(0.0, q, {0.0, 0.0});
                for (size_t mu = 0; mu < m.muscles.size(); ++mu) {
                    const opensim::MusclePathState st = k.calcMusclePath(m.muscles[mu], q);
                    if (st.wrappedSegments > 0) continue;
                    const double L = f->calcMuscleLength(static_cast<int>(mu));
                    EXPECT_NEAR(L, st.length, 1e-9)
                        << name << " " << m.muscles[mu].name << " at " << q[0] << ", " << q[1];
                    worstL = std::max(worstL, std::abs(L - st.length));
                    for (int c = 0; c < 2; ++c) {
                        const double r = f->calcMomentArm(static_cast<int>(mu), c);
                        EXPECT_NEAR(r, -st.dL_dq[c], 1e-9)
                            << name << " " << m.muscles[mu].name << " d/d" << m.coordinates[c].name;
                        worstR = std::max(worstR, std::abs(r + st.dL_dq[c]));
                    }
                    ++compared;
                }
            }
        EXPECT_GT(compared, 81);  // more than one muscle per pose on average runs clear of the wraps
        std::printf("%s: %d muscle paths clear of wraps, largest |dL| %.1e m, largest |dr| %.1e m\n", name, compared,
                    worstL, worstR);
    }
}

namespace {

/// The arm26 overlay with its hand load pushing up, so that the pennated triceps hold it.
model::ModelDescription arm26Extending(bool withPennation) {
    model::ModelDescription d =
        opensim::loadOverlayFile(std::string(FSIM_SOURCE_ROOT) + "/opensim/overlays/arm26_fatigue.yaml").description;
    d.loads.at(0).force[1] = 20.0;  // N, up
    if (!withPennation)
        for (model::Muscle& mu : d.muscles) mu.parameters.pennationAngleAtOptimal = 0.0;
    return d;
}

std::vector<formulations::IdaFrame> staticOptimization(const model::ModelDescription& d, const char* name) {
    auto f = formulations::makeFormulation(d, name);
    formulations::IdaOptions o = formulations::IdaOptions::fromAnalysis(d.analysis);
    o.endTime = 1.0;
    std::vector<formulations::IdaFrame> frames;
    const formulations::IdaSummary s = f->runStaticOptimization(o, [&](const formulations::IdaFrame& fr) {
        frames.push_back(fr);
        return true;
    });
    EXPECT_EQ(s.status, formulations::RunStatus::Completed) << s.reason;
    return frames;
}

}  // namespace

// Both formulations solve the same static optimization with arm26's pennated triceps; each muscle's
// forces are the fixed-width pennation closed form (written out here) at the formulation's own path
// length and speed; and pennation changes the answer (so the agreement is not of unpennated muscles).
TEST(OsimInFormulations, Arm26WithPennationSameActivationsInBothFormulations) {
    const model::ModelDescription d = arm26Extending(true);
    const auto nat = staticOptimization(d, "natural"), sim = staticOptimization(d, "simbody");
    ASSERT_EQ(nat.size(), sim.size());
    ASSERT_GT(nat.size(), 20u);
    const int tri = d.findMuscle("TRIlong");
    ASSERT_GT(d.muscles[static_cast<size_t>(tri)].parameters.pennationAngleAtOptimal, 0.2);
    double worst = 0, worstForce = 0, triMax = 0;
    for (size_t k = 0; k < nat.size(); ++k) {
        ASSERT_EQ(nat[k].muscles.size(), d.muscles.size());
        for (size_t m = 0; m < d.muscles.size(); ++m) {
            const double diff = std::abs(nat[k].muscles[m].activation - sim[k].muscles[m].activation);
            EXPECT_LT(diff, 1e-6) << d.muscles[m].parameters.name << " frame " << k;
            worst = std::max(worst, diff);
            for (const auto* fr : {&nat[k], &sim[k]}) {
                const formulations::MuscleSample& s = fr->muscles[m];
                const fsim::MuscleParameters& p = d.muscles[m].parameters;
                const fsim::HillCurves c(p.curves);
                const double x = s.pathLength - p.tendonSlackLength,
                             h = p.optimalFiberLength * std::sin(p.pennationAngleAtOptimal);
                const double l = std::sqrt(x * x + h * h), cosA = x / l;
                const double vn = s.lengtheningSpeed * cosA / (p.maxContractionVelocity * p.optimalFiberLength);
                const double Fce =
                    p.maxIsometricForce * c.activeForceLength(l / p.optimalFiberLength) * c.forceVelocity(vn) * cosA;
                const double Fpe = p.maxIsometricForce * c.passiveForceLength(l / p.optimalFiberLength) * cosA;
                EXPECT_NEAR(s.maxContractileForce, Fce, 1e-9 * p.maxIsometricForce) << p.name;
                EXPECT_NEAR(s.passiveForce, Fpe, 1e-9 * p.maxIsometricForce) << p.name;
                worstForce = std::max(worstForce, std::abs(s.maxContractileForce - Fce));
            }
        }
        triMax = std::max(triMax, nat[k].muscles[static_cast<size_t>(tri)].activation);
    }
    EXPECT_GT(triMax, 0.02);  // the triceps do the work
    const auto flat = staticOptimization(arm26Extending(false), "natural");
    double changed = 0;
    for (size_t k = 0; k < nat.size(); ++k)
        changed = std::max(changed, std::abs(flat[k].muscles[static_cast<size_t>(tri)].activation -
                                             nat[k].muscles[static_cast<size_t>(tri)].activation));
    EXPECT_GT(changed, 1e-3);
    std::printf(
        "arm26 with pennation, %zu frames: largest natural/Simbody activation difference %.1e, "
        "largest F^_CE off the closed form %.1e N, TRIlong peak activation %.3f (%.1e from unpennated)\n",
        nat.size(), worst, worstForce, triMax, changed);
}
