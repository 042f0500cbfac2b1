// gait2354 (54 muscles) on its walking trial with its ground reactions, OpenSim's static-
// optimization conventions and the pelvis residuals and joint reserves of
// examples/gait2354_so/gait2354_so_actuators.xml, in the Simbody formulation (the natural one refuses
// the custom joints), over 0.5 to 0.6 s of OpenSim's window (7 frames at the motion's time
// stamps; the whole window runs as `fatiguesim ida examples/gait2354_so/gait2354_so.yaml`). Without
// the actuators frame 0 is infeasible. With them every frame is solved and:
//   - on every coordinate c the equation of motion holds with independently computed terms:
//       sum_m r_mc F_m + u_c F_opt,c + tau_d,c = tau0_c + sum_m r_mc F_PE,m     to 1e-6 N m (N)
//     r from the plugin's calcMomentArm (-dL/dq), tau0 Simbody's inverse dynamics with the
//     muscles at activation 0 (passive forces acting), F_m = F_CE the solved muscle force, tau_d
//     the driver's slack (|tau_d| <= eps = 1e-3, the actuated coordinate's bound);
//   - the vertical pelvis residual FY is well below body weight (72.6 kg: 712 N);
//   - the activations lie within the muscles' [min_control, max_control].
#include "formulations/FormulationFactory.h"
#include "motion/ExternalLoadFunctions.h"
#include "motion/MotionDrivers.h"
#include "motion/MotionFile.h"
#include "opensim/OsimForceSet.h"
#include "opensim/OsimReader.h"
#include "opensim/OsimToDescription.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace fsim;

namespace {

const std::string kRoot = FSIM_SOURCE_ROOT;
const std::string kData = kRoot + "/tests/motion/data/gait2354/";

struct GaitCase {
    model::ModelDescription desc;
    std::vector<double> frameTimes;
    double bodyWeight = 0;
};

GaitCase gaitSetup(bool withActuators) {
    GaitCase s;
    const opensim::OsimModel osim = opensim::readOsimFile(kRoot + "/opensim/models/gait2354/subject01.osim");
    s.desc = opensim::toModelDescription(osim, opensim::MappingOptions{}).description;
    std::vector<motion::CoordinateName> names;
    for (const opensim::Joint& j : osim.joints)
        for (std::size_t k = 0; k < j.coordinates.size(); ++k)
            names.push_back({j.coordinates[k], s.desc.findJoint(j.name), static_cast<int>(k)});
    motion::MotionDriverOptions mo;
    mo.processing.lowpassHz = 6.0;  // OpenSim's setup for this trial
    const motion::MotionDrivers md =
        motion::applyMotion(s.desc, motion::readMotionFile(kData + "subject01_walk1_ik.mot"), names, mo);
    const auto [first, last] = motion::frameRange(md.motion.table.time, 0.5, 0.6);
    s.frameTimes.assign(md.motion.table.time.begin() + static_cast<long>(first),
                        md.motion.table.time.begin() + static_cast<long>(last) + 1);
    s.desc.analysis.startTime = s.frameTimes.front();
    s.desc.analysis.endTime = s.frameTimes.back();
    motion::applyExternalLoads(s.desc, kData + "subject01_walk1_grf.xml");
    if (withActuators) {
        const opensim::ForceSetFile set =
            opensim::readForceSetFile(kRoot + "/examples/gait2354_so/gait2354_so_actuators.xml");
        for (const opensim::CoordinateActuator& a : set.actuators) {
            model::CoordinateActuator m;
            for (const motion::CoordinateName& n : names)
                if (n.name == a.coordinate) m.jointIndex = n.joint, m.coordinate = n.coordinate;
            EXPECT_GE(m.jointIndex, 0) << a.coordinate;
            m.name = a.name;
            m.optimalForce = a.optimalForce;
            m.minControl = a.minControl;
            m.maxControl = a.maxControl;
            s.desc.actuators.push_back(m);
        }
        EXPECT_EQ(s.desc.actuators.size(), 23u);  // 6 residuals, 17 reserves: every coordinate
    }
    for (const model::Body& b : s.desc.bodies) s.bodyWeight += b.mass * 9.80665;
    return s;
}

formulations::IdaOptions soOptions(const GaitCase& s) {
    formulations::IdaOptions o = formulations::IdaOptions::fromAnalysis(s.desc.analysis);
    o.opensimStaticOptimization = true;
    o.frameTimes = s.frameTimes;
    return o;
}

}  // namespace

TEST(Gait2354Reserves, WithoutActuatorsTheFirstFrameIsInfeasible) {
    const GaitCase s = gaitSetup(false);
    auto f = formulations::makeFormulation(s.desc, "simbody");
    const formulations::IdaSummary r = f->runStaticOptimization(soOptions(s), {});
    EXPECT_EQ(r.status, formulations::RunStatus::Infeasible);
    EXPECT_EQ(r.firstInfeasibleFrame, 0);
}

TEST(Gait2354Reserves, EveryFrameSolvedAndTheEquationsOfMotionBalance) {
    const GaitCase s = gaitSetup(true);
    auto f = formulations::makeFormulation(s.desc, "simbody");
    std::vector<formulations::IdaFrame> frames;
    const formulations::IdaSummary r = f->runStaticOptimization(soOptions(s), [&](const formulations::IdaFrame& fr) {
        frames.push_back(fr);
        return true;
    });
    EXPECT_EQ(r.status, formulations::RunStatus::Completed) << r.reason;
    ASSERT_EQ(frames.size(), s.frameTimes.size());

    const model::ModelDescription& d = s.desc;
    const std::vector<formulations::CoordinateRef> layout = formulations::coordinateLayout(d);
    const int nc = static_cast<int>(layout.size()), nm = static_cast<int>(d.muscles.size());
    int fy = -1;
    for (std::size_t a = 0; a < d.actuators.size(); ++a)
        if (d.actuators[a].name == "FY") fy = static_cast<int>(a);
    ASSERT_GE(fy, 0);
    double worst = 0, peakFY = 0, peakA = 0;
    for (const formulations::IdaFrame& fr : frames) {
        ASSERT_EQ(fr.status, formulations::FrameStatus::Solved) << fr.time;
        std::vector<double> tau(static_cast<std::size_t>(nc), 0.0);  // sum of every term, per coordinate
        const formulations::InverseDynamicsSample id0 = f->calcInverseDynamics(fr.time, {});
        for (std::size_t k = 0; k < d.drivers.size(); ++k) {
            const int c = formulations::findCoordinate(layout, d.drivers[k].jointIndex, d.drivers[k].coordinate);
            tau[static_cast<std::size_t>(c)] += id0.driverEfforts[k] - fr.driverEfforts[k];
            EXPECT_LE(std::fabs(fr.driverEfforts[k]), d.drivers[k].eps + 1e-9) << d.drivers[k].name;
        }
        for (std::size_t a = 0; a < d.actuators.size(); ++a)
            tau[static_cast<std::size_t>(formulations::findCoordinate(
                layout, d.actuators[a].jointIndex, d.actuators[a].coordinate))] -= fr.actuators[a].force;
        f->setDrivenState(fr.time);
        for (int m = 0; m < nm; ++m) {
            const formulations::MuscleSample& ms = fr.muscles[static_cast<std::size_t>(m)];
            EXPECT_GE(ms.activation, d.muscles[static_cast<std::size_t>(m)].minControl - 1e-9);
            EXPECT_LE(ms.activation, d.muscles[static_cast<std::size_t>(m)].maxControl + 1e-9);
            peakA = std::max(peakA, ms.activation);
            for (int c = 0; c < nc; ++c) {
                const double rr = f->calcMomentArm(m, c);
                tau[static_cast<std::size_t>(c)] += rr * (ms.passiveForce - ms.force);
            }
        }
        for (int c = 0; c < nc; ++c) {
            EXPECT_NEAR(tau[static_cast<std::size_t>(c)], 0.0, 1e-6) << layout[c].label << " t = " << fr.time;
            worst = std::max(worst, std::fabs(tau[static_cast<std::size_t>(c)]));
        }
        peakFY = std::max(peakFY, std::fabs(fr.actuators[static_cast<std::size_t>(fy)].force));
    }
    // The residual is what a user checks: at most a fraction of body weight (here ~90 N).
    EXPECT_LT(peakFY, 0.25 * s.bodyWeight);
    EXPECT_GT(peakFY, 1.0) << "the check means something: the trial does not balance exactly";
    std::printf(
        "gait2354 %zu frames: equations of motion within %.2e N m; peak |FY| %.1f N (body weight %.0f N), "
        "largest activation %.3f\n",
        frames.size(), worst, peakFY, s.bodyWeight, peakA);
}
