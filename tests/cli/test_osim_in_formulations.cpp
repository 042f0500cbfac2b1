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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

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
                        EXPECT_NEAR(r, -st.dL_dq[c], 1e-9) << name << " " << m.muscles[mu].name << " d/d"
                                                           << m.coordinates[c].name << " at " << q[0] << ", " << q[1];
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

namespace {
/// The mapped arm26 (with its wraps) in one formulation at pose q.
double lengthAt(formulations::Formulation& f, const std::vector<double>& q, int muscle) {
    f.setState(0.0, q, {0.0, 0.0});
    return f.calcMuscleLength(muscle);
}
}  // namespace

// With wrapping, in both formulations: the moment arm is -dL/dq by central differences (through
// engagement and release: poses where the wrapping changes within the difference step are skipped,
// and counted), both formulations agree to round-off, and L(q) is continuous where a wrap starts or
// stops touching (the jump across the switch, located by bisection, shrinks with the step).
TEST(OsimInFormulations, Arm26WrappedMomentArmsAreMinusDLdqAndLIsContinuousAtEngagement) {
    const opensim::OsimModel m = opensim::readOsimFile(std::string(FSIM_OSIM_MODELS_DIR) + "/arm26/arm26.osim");
    const opensim::OsimKinematics k(m);
    const model::ModelDescription d = opensim::toModelDescription(m).description;
    auto nat = formulations::makeFormulation(d, "natural");
    auto sim = formulations::makeFormulation(d, "simbody");
    const int nm = static_cast<int>(m.muscles.size());
    double worstFd = 0, worstAgree = 0;
    int checked = 0;
    const int n = 7;
    const double h = 1e-6;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            std::vector<double> q(2);
            for (int c = 0; c < 2; ++c) {
                const auto& r = m.coordinates[c].range;
                q[c] = r[0] + (r[1] - r[0]) * ((c == 0 ? i : j) + 0.37) / n;
            }
            for (int mu = 0; mu < nm; ++mu) {
                const int wrapped = k.calcMusclePath(m.muscles[mu], q).wrappedSegments;
                for (int c = 0; c < 2; ++c) {
                    std::vector<double> qp = q, qm = q;
                    qp[c] += h;
                    qm[c] -= h;
                    if (k.calcMusclePath(m.muscles[mu], qp).wrappedSegments != wrapped ||
                        k.calcMusclePath(m.muscles[mu], qm).wrappedSegments != wrapped)
                        continue;
                    for (formulations::Formulation* f : {nat.get(), sim.get()}) {
                        const double fd = -(lengthAt(*f, qp, mu) - lengthAt(*f, qm, mu)) / (2 * h);
                        f->setState(0.0, q, {0.0, 0.0});
                        const double r = f->calcMomentArm(mu, c);
                        EXPECT_NEAR(r, fd, 1e-8) << m.muscles[mu].name << " d/d" << m.coordinates[c].name;
                        worstFd = std::max(worstFd, std::abs(r - fd));
                    }
                    nat->setState(0.0, q, {0.0, 0.0});
                    sim->setState(0.0, q, {0.0, 0.0});
                    const double dr = std::abs(nat->calcMomentArm(mu, c) - sim->calcMomentArm(mu, c));
                    const double dl = std::abs(nat->calcMuscleLength(mu) - sim->calcMuscleLength(mu));
                    EXPECT_LT(dr, 1e-12) << m.muscles[mu].name;
                    EXPECT_LT(dl, 1e-12) << m.muscles[mu].name;
                    worstAgree = std::max({worstAgree, dr, dl});
                    ++checked;
                }
            }
        }
    EXPECT_GT(checked, n * n * nm);

    // Engagement and release along the elbow at a fixed shoulder angle: every switch of every
    // muscle's wrapping is located to 1e-12 rad, and L on its two sides differs by O(step).
    int switches = 0;
    double worstJump = 0;
    const auto& er = m.coordinates[1].range;
    const int steps = 200;
    for (int mu = 0; mu < nm; ++mu) {
        auto wrapsAt = [&](double e) { return k.calcMusclePath(m.muscles[mu], {0.3, e}).wrappedSegments; };
        for (int s = 0; s < steps; ++s) {
            double a = er[0] + (er[1] - er[0]) * s / steps, b = er[0] + (er[1] - er[0]) * (s + 1) / steps;
            const int wa = wrapsAt(a);
            if (wrapsAt(b) == wa) continue;
            while (b - a > 1e-12) {
                const double c = 0.5 * (a + b);
                (wrapsAt(c) == wa ? a : b) = c;
            }
            ++switches;
            for (formulations::Formulation* f : {nat.get(), sim.get()}) {
                const double jump = std::abs(lengthAt(*f, {0.3, b}, mu) - lengthAt(*f, {0.3, a}, mu));
                EXPECT_LT(jump, 1e-9) << m.muscles[mu].name << " at elbow " << a;
                worstJump = std::max(worstJump, jump);
            }
        }
    }
    EXPECT_GT(switches, 0);
    std::printf(
        "%d wrapped moment arms: largest |r + dL/dq| %.1e m, formulations apart %.1e; %d engagements "
        "and releases, largest jump in L %.1e m\n",
        checked, worstFd, worstAgree, switches, worstJump);
}

// ConditionalPathPoints carried as `active_when`: arm26 with TRIlat's third point made conditional on
// the elbow (active in [0.6, 1.8] rad) and BIClong's fifth on the shoulder ([-0.5, 0.8] rad) has, in
// both formulations, OsimKinematics' lengths at every pose of a sweep (wrapped or not, the point
// in or out), and its moment arms wherever the point does not switch within the difference step.
TEST(OsimInFormulations, Arm26WithConditionalPointsMatchesTheOsimKinematics) {
    opensim::OsimModel m = opensim::readOsimFile(std::string(FSIM_OSIM_MODELS_DIR) + "/arm26/arm26.osim");
    auto makeConditional = [&](const char* muscle, size_t point, const char* coordinate, double lo, double hi) {
        for (auto& mu : m.muscles)
            if (mu.name == muscle) {
                auto& p = mu.path.points.at(point);
                p.kind = opensim::PathPointKind::Conditional;
                p.coordinate = coordinate;
                p.range = {lo, hi};
            }
    };
    makeConditional("TRIlat", 2, "r_elbow_flex", 0.6, 1.8);
    makeConditional("BIClong", 4, "r_shoulder_elev", -0.5, 0.8);
    const opensim::OsimKinematics k(m);
    const model::ModelDescription d = opensim::toModelDescription(m).description;
    ASSERT_TRUE(d.muscles[d.findMuscle("TRIlat")].path[2].isConditional());
    ASSERT_TRUE(d.muscles[d.findMuscle("BIClong")].path[4].isConditional());
    for (const char* name : {"natural", "simbody"}) {
        auto f = formulations::makeFormulation(d, name);
        int compared = 0;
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
                    EXPECT_NEAR(f->calcMuscleLength(static_cast<int>(mu)), st.length, 1e-12)
                        << name << " " << m.muscles[mu].name << " at " << q[0] << ", " << q[1];
                    for (int c = 0; c < 2; ++c)
                        EXPECT_NEAR(f->calcMomentArm(static_cast<int>(mu), c), -st.dL_dq[c], 1e-12)
                            << name << " " << m.muscles[mu].name << " d/d" << m.coordinates[c].name;
                    ++compared;
                }
            }
        EXPECT_EQ(compared, n * n * 6);
    }
}

// MovingPathPoints carried as `moving`: arm26 with BIClong's sixth point moving on the forearm with
// the elbow angle (x, y linear in it, z constant: carried exactly) has, in both formulations,
// OsimKinematics' lengths and moment arms (the point's own motion included) at every pose of a sweep.
TEST(OsimInFormulations, Arm26WithAMovingPointMatchesTheOsimKinematics) {
    opensim::OsimModel m = opensim::readOsimFile(std::string(FSIM_OSIM_MODELS_DIR) + "/arm26/arm26.osim");
    size_t bic = 0;
    for (size_t k = 0; k < m.muscles.size(); ++k)
        if (m.muscles[k].name == "BIClong") bic = k;
    opensim::PathPoint& p = m.muscles[bic].path.points.at(5);
    p.kind = opensim::PathPointKind::Moving;
    p.locationFunctions = {opensim::makeLinear(0.004, p.location[0]), opensim::makeLinear(-0.006, p.location[1]),
                           opensim::makeConstant(p.location[2])};
    p.locationCoordinates = {"r_elbow_flex", "r_elbow_flex", "r_elbow_flex"};
    const opensim::OsimKinematics k(m);
    const opensim::DescriptionMapping mapped = opensim::toModelDescription(m);
    const model::ModelDescription& d = mapped.description;
    ASSERT_TRUE(d.muscles[bic].path[5].isMoving());
    for (const char* name : {"natural", "simbody"}) {
        auto f = formulations::makeFormulation(d, name);
        const int n = 9;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                std::vector<double> q(2);
                for (int c = 0; c < 2; ++c) {
                    const auto& r = m.coordinates[c].range;
                    q[c] = r[0] + (r[1] - r[0]) * ((c == 0 ? i : j) + 0.5) / n;
                }
                f->setState(0.0, q, {0.0, 0.0});
                const opensim::MusclePathState st = k.calcMusclePath(m.muscles[bic], q);
                EXPECT_NEAR(f->calcMuscleLength(static_cast<int>(bic)), st.length, 1e-12) << name;
                for (int c = 0; c < 2; ++c)
                    EXPECT_NEAR(f->calcMomentArm(static_cast<int>(bic), c), -st.dL_dq[c], 1e-12)
                        << name << " d/d" << m.coordinates[c].name << " at " << q[0] << ", " << q[1];
            }
    }
}

// The static-optimization IDA of arm26 with its wraps, a moving point (BIClong's sixth, as above)
// and a conditional one (TRIlat's third, active for elbow angles in [1.0, 1.5] rad, which the
// motion crosses): the natural formulation's generalised forces (the polyline's point loads and a
// moving point's load through the elbow angle) and the Simbody one's moment arms give the same
// activations on every frame.
TEST(OsimInFormulations, Arm26IdaWithWrapsAMovingAndAConditionalPointAgreesInBothFormulations) {
    opensim::OsimModel m = opensim::readOsimFile(std::string(FSIM_OSIM_MODELS_DIR) + "/arm26/arm26.osim");
    for (auto& mu : m.muscles) {
        if (mu.name == "BIClong") {
            opensim::PathPoint& p = mu.path.points.at(5);
            p.kind = opensim::PathPointKind::Moving;
            p.locationFunctions = {opensim::makeLinear(0.004, p.location[0]),
                                   opensim::makeLinear(-0.006, p.location[1]), opensim::makeConstant(p.location[2])};
            p.locationCoordinates = {"r_elbow_flex", "r_elbow_flex", "r_elbow_flex"};
        }
        if (mu.name == "TRIlat") {
            opensim::PathPoint& p = mu.path.points.at(2);
            p.kind = opensim::PathPointKind::Conditional;
            p.coordinate = "r_elbow_flex";
            p.range = {1.0, 1.5};
        }
    }
    model::ModelDescription d = opensim::toModelDescription(m, false, true).description;
    ASSERT_EQ(d.drivers.size(), 2u);
    d.drivers[1].angle = model::TimeFunction::sinusoid(1.2, 0.5, 0.5, 0.0);  // elbow 0.7 .. 1.7 rad
    std::vector<std::vector<double>> act[2];
    const char* names[2] = {"natural", "simbody"};
    for (int k = 0; k < 2; ++k) {
        auto f = formulations::makeFormulation(d, names[k]);
        formulations::IdaOptions o = formulations::IdaOptions::fromAnalysis(d.analysis);
        o.startTime = 0.0;
        o.endTime = 1.0;
        o.frameRate = 20.0;
        f->runStaticOptimization(o, [&](const formulations::IdaFrame& fr) {
            EXPECT_EQ(fr.status, formulations::FrameStatus::Solved) << names[k] << " frame " << fr.index;
            std::vector<double> a;
            for (const auto& mu : fr.muscles) a.push_back(mu.activation);
            act[k].push_back(a);
            return true;
        });
    }
    ASSERT_EQ(act[0].size(), 21u);
    ASSERT_EQ(act[1].size(), 21u);
    double worst = 0, largest = 0;
    for (size_t i = 0; i < act[0].size(); ++i)
        for (size_t mu = 0; mu < act[0][i].size(); ++mu) {
            EXPECT_NEAR(act[0][i][mu], act[1][i][mu], 1e-6) << "frame " << i << " " << d.muscles[mu].parameters.name;
            worst = std::max(worst, std::abs(act[0][i][mu] - act[1][i][mu]));
            largest = std::max(largest, act[0][i][mu]);
        }
    EXPECT_GT(largest, 0.01);
    std::printf(
        "arm26 IDA with wraps, a moving and a conditional point: 21 frames, max |a_nat - a_sim| %.2g "
        "(largest activation %.3f)\n",
        worst, largest);
}

// gait2354's 54 muscles, with their ConditionalPathPoints and SimmSpline MovingPathPoints, carried as
// far as the description's joints allow: each CustomJoint reduced to its one sagittal rotation
// (hips, knees, ankles; the pelvis welded to ground, the back, subtalars and mtps fixed, every
// translation held at its value at zero angle). Both formulations then give OsimKinematics' length
// and moment arms of every muscle of that model at poses that switch the conditional points, within
// the moving points' sampled splines (listed in leftOut): lengths to 1e-9 m, moment arms (the
// splines' slopes) to 1e-5 m.
TEST(OsimInFormulations, Gait2354MusclePathsMapWithTheirConditionalAndMovingPoints) {
    opensim::OsimModel m = opensim::readOsimFile(std::string(FSIM_OSIM_MODELS_DIR) + "/gait2354/subject01.osim");
    // (gait2354's mtp and subtalar coordinates are locked with an empty range: welded here.)
    const std::set<std::string> keep{"hip_flexion_r", "hip_flexion_l", "knee_angle_r",
                                     "knee_angle_l",  "ankle_angle_r", "ankle_angle_l"};
    for (opensim::Joint& j : m.joints) {
        if (j.type != opensim::JointType::Custom) continue;
        for (size_t a = 0; a < j.spatialTransform.size(); ++a) {
            opensim::TransformAxis& ax = j.spatialTransform[a];
            const bool kept = a < 3 && !ax.coordinates.empty() && keep.count(ax.coordinates[0]);
            if (kept) continue;
            ax.function =
                opensim::makeConstant(a < 3 || j.parentBody == m.bodies[0].name ? 0.0 : ax.function->calcValue(0));
            ax.coordinates.clear();
        }
        std::vector<std::string> coords;
        for (const std::string& c : j.coordinates)
            if (keep.count(c)) coords.push_back(c);
        j.coordinates = coords;
    }
    const opensim::OsimKinematics k(m);
    const opensim::DescriptionMapping mapped = opensim::toModelDescription(m);
    const model::ModelDescription& d = mapped.description;
    ASSERT_EQ(d.muscles.size(), 54u);
    int conditional = 0, moving = 0;
    for (const auto& mu : d.muscles)
        for (const auto& p : mu.path) {
            conditional += p.isConditional();
            moving += p.isMoving();
        }
    EXPECT_EQ(conditional, 12);
    EXPECT_EQ(moving, 4);
    std::vector<int> coordinateOf;  // description coordinate -> OsimModel coordinate
    for (const auto& c : formulations::coordinateLayout(d)) {
        const std::string& name = m.joints[static_cast<size_t>(c.joint)].coordinates[static_cast<size_t>(c.coordinate)];
        for (size_t i = 0; i < m.coordinates.size(); ++i)
            if (m.coordinates[i].name == name) coordinateOf.push_back(static_cast<int>(i));
    }
    ASSERT_EQ(coordinateOf.size(), keep.size());
    double worstL = 0, worstR = 0;
    for (const char* name : {"natural", "simbody"}) {
        auto f = formulations::makeFormulation(d, name);
        for (double s : {-0.6, 0.0, 0.5}) {  // hips and knees flexed or not: the conditional points switch
            std::vector<double> q(coordinateOf.size()), qo = k.defaultPose();
            for (size_t c = 0; c < q.size(); ++c) {
                const auto& r = m.coordinates[static_cast<size_t>(coordinateOf[c])].range;
                q[c] = std::clamp(m.coordinates[static_cast<size_t>(coordinateOf[c])].defaultValue + s, r[0], r[1]);
                qo[static_cast<size_t>(coordinateOf[c])] = q[c];
            }
            f->setState(0.0, q, std::vector<double>(q.size(), 0.0));
            for (size_t mu = 0; mu < m.muscles.size(); ++mu) {
                const opensim::MusclePathState st = k.calcMusclePath(m.muscles[mu], qo);
                const double L = f->calcMuscleLength(static_cast<int>(mu));
                EXPECT_NEAR(L, st.length, 1e-9) << name << " " << m.muscles[mu].name << " at " << s;
                worstL = std::max(worstL, std::abs(L - st.length));
                for (size_t c = 0; c < q.size(); ++c) {
                    const double r = f->calcMomentArm(static_cast<int>(mu), static_cast<int>(c));
                    EXPECT_NEAR(r, -st.dL_dq[static_cast<size_t>(coordinateOf[c])], 1e-5)
                        << name << " " << m.muscles[mu].name << " d/d" << m.coordinates[coordinateOf[c]].name;
                    worstR = std::max(worstR, std::abs(r + st.dL_dq[static_cast<size_t>(coordinateOf[c])]));
                }
            }
        }
    }
    std::printf(
        "gait2354 (sagittal joints): 54 muscles, %d conditional and %d moving points; largest |dL| %.1e m, "
        "|dr| %.1e m\n",
        conditional, moving, worstL, worstR);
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
