// arm26.osim mapped into the model description (wraps dropped) and built by each formulation: at
// every pose of a sweep over both coordinate ranges, each muscle whose path the .osim's kinematics
// finds clear of every wrap object has the same muscle-tendon length and moment arms in the natural
// and Simbody formulations as in OsimKinematics (three independent codes: OpenSim's conventions
// read from the file, the description's joint frames in each formulation).
#include "formulations/FormulationFactory.h"
#include "opensim/OsimKinematics.h"
#include "opensim/OsimReader.h"
#include "opensim/OsimToDescription.h"

#include <gtest/gtest.h>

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

// The same with arm26's wrap objects mapped: every muscle at every pose of the sweep, wrapped or not,
// has OsimKinematics' length and moment arms in both formulations; the sweep passes through wrap
// engagement and release (both counts are checked).
TEST(OsimInFormulations, Arm26WithWrapsMatchesTheOsimKinematicsEverywhere) {
    const opensim::OsimModel m = opensim::readOsimFile(std::string(FSIM_OSIM_MODELS_DIR) + "/arm26/arm26.osim");
    const opensim::OsimKinematics k(m);
    const model::ModelDescription d = opensim::toModelDescription(m).description;
    ASSERT_FALSE(d.wrapObjects.empty());
    for (const char* name : {"natural", "simbody"}) {
        auto f = formulations::makeFormulation(d, name);
        int wrapped = 0, clear = 0;
        double worstL = 0, worstR = 0;
        const int n = 13;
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
                    (st.wrappedSegments > 0 ? wrapped : clear) += 1;
                    const double L = f->calcMuscleLength(static_cast<int>(mu));
                    EXPECT_NEAR(L, st.length, 1e-9)
                        << name << " " << m.muscles[mu].name << " at " << q[0] << ", " << q[1];
                    worstL = std::max(worstL, std::abs(L - st.length));
                    for (int c = 0; c < 2; ++c) {
                        const double r = f->calcMomentArm(static_cast<int>(mu), c);
                        EXPECT_NEAR(r, -st.dL_dq[c], 1e-9)
                            << name << " " << m.muscles[mu].name << " d/d" << m.coordinates[c].name << " at " << q[0]
                            << ", " << q[1];
                        worstR = std::max(worstR, std::abs(r + st.dL_dq[c]));
                    }
                }
            }
        EXPECT_GT(wrapped, 0);
        EXPECT_GT(clear, 0);
        std::printf("%s: %d wrapped and %d clear muscle paths, largest |dL| %.1e m, largest |dr| %.1e m\n", name,
                    wrapped, clear, worstL, worstR);
    }
}
