// gait2354 and 2D_gait (skeletons) in the Simbody formulation against the independent forward
// kinematics of opensim/OsimKinematics: body poses at many coordinate values (the pelvis's three
// rotations in their order, the knees' spline translations, 2D_gait's planar joint), velocities
// against finite differences of positions and against OsimKinematics' Jacobians, inverse dynamics
// fed back as generalized forces into forward dynamics; a coordinate coupler held in a hand-written
// model; core::CoordinateFunction against opensim::OsimFunction.
#include "core/CoordinateFunction.h"
#include "formulations/FormulationFactory.h"
#include "formulations/simbody/SimbodyBuilder.h"
#include "model/ModelLoader.h"
#include "opensim/OsimKinematics.h"
#include "opensim/OsimReader.h"
#include "opensim/OsimToDescription.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <sstream>

using namespace fsim::opensim;
namespace fm = fsim::model;
namespace ff = fsim::formulations;
using fsim::core::CoordinateFunction;

namespace {
const std::string kModels = FSIM_OSIM_MODELS_DIR;

DescriptionMapping skeleton(const OsimModel& m) {
    MappingOptions o;
    o.dropMuscles = true;
    return toModelDescription(m, o);
}

/// Index in the OsimModel's coordinates of each coordinate of the description's layout.
std::vector<int> osimIndexOfLayout(const OsimModel& m, const fm::ModelDescription& d) {
    std::vector<int> out;
    for (const ff::CoordinateRef& r : ff::coordinateLayout(d)) {
        const fm::Joint& j = d.joints[r.joint];
        const Joint* oj = nullptr;
        for (const Joint& x : m.joints)
            if (x.name == j.name) oj = &x;
        EXPECT_NE(oj, nullptr) << j.name;
        const std::string& cname = oj->coordinates.at(r.coordinate);
        int k = -1;
        for (size_t i = 0; i < m.coordinates.size(); ++i)
            if (m.coordinates[i].name == cname) k = static_cast<int>(i);
        out.push_back(k);
    }
    return out;
}

/// A pose inside each coordinate's range (its middle +- 45 % of its half width), varied with k.
std::vector<double> poseInRange(const fm::ModelDescription& d, int k) {
    std::vector<double> q;
    int i = 0;
    for (const ff::CoordinateRef& r : ff::coordinateLayout(d)) {
        const auto& range = d.joints[r.joint].ranges[r.coordinate];
        const double lo = range ? range->lo : -1.0, hi = range ? range->hi : 1.0;
        const double mid = 0.5 * (lo + hi), half = std::min(0.5 * (hi - lo), 1.5);
        q.push_back(mid + 0.45 * half * std::sin(1.3 * k + 0.7 * i + 0.2));
        ++i;
    }
    return q;
}

double maxPoseError(const OsimModel& m, const fm::ModelDescription& d, ff::Formulation& f, const std::vector<double>& q,
                    const std::vector<int>& idx) {
    OsimKinematics kin(m);
    std::vector<double> qo(m.coordinates.size(), 0.0);
    for (size_t i = 0; i < q.size(); ++i) qo[idx[i]] = q[i];
    const BodyKinematics bk = kin.calcBodies(qo);
    f.setState(0.0, q, std::vector<double>(q.size(), 0.0));
    double err = 0;
    for (size_t b = 0; b < d.bodies.size(); ++b) {
        int ob = -1;
        for (size_t i = 0; i < m.bodies.size(); ++i)
            if (m.bodies[i].name == d.bodies[b].name) ob = static_cast<int>(i);
        EXPECT_GE(ob, 0);
        const fm::Vec3 o = f.calcPointLocation(static_cast<int>(b), {0, 0, 0});
        for (int k = 0; k < 3; ++k) err = std::max(err, std::abs(o[k] - bk.frames[ob].p_GB[k]));
        for (int c = 0; c < 3; ++c) {  // the body axes: unit points minus the origin
            fm::Vec3 e{0, 0, 0};
            e[c] = 1;
            const fm::Vec3 p = f.calcPointLocation(static_cast<int>(b), e);
            for (int k = 0; k < 3; ++k) err = std::max(err, std::abs(p[k] - o[k] - bk.frames[ob].R_GB(k, c)));
        }
    }
    return err;
}

void checkPoses(const std::string& file, int minimumCustomOrPlanar) {
    const OsimModel m = readOsimFile(kModels + file);
    const DescriptionMapping map = skeleton(m);
    const fm::ModelDescription& d = map.description;
    int special = 0;
    for (const fm::Joint& j : d.joints)
        special += (j.type == fm::JointType::Custom || j.type == fm::JointType::Planar) ? 1 : 0;
    EXPECT_GE(special, minimumCustomOrPlanar);
    auto f = ff::makeSimbodyFormulation(d);
    const std::vector<int> idx = osimIndexOfLayout(m, d);
    double worst = 0;
    for (int k = 0; k < 40; ++k) worst = std::max(worst, maxPoseError(m, d, *f, poseInRange(d, k), idx));
    EXPECT_LT(worst, 1e-12) << file;
}

}  // namespace

TEST(CoordinateFunction, EqualsOpenSimsFunctionsWithTheirDerivatives) {
    const std::vector<double> x{-2.0, -1.2, -0.5, 0.1, 0.4, 1.3};
    const std::vector<double> y{0.01, -0.03, 0.02, 0.05, 0.04, -0.02};
    struct Pair {
        CoordinateFunction mine;
        FunctionPtr theirs;
    };
    std::vector<Pair> pairs{{CoordinateFunction::constant(0.3), makeConstant(0.3)},
                            {CoordinateFunction::linear(-1.5, 0.2), makeLinear(-1.5, 0.2)},
                            {CoordinateFunction::polynomial({0.5, -1, 2, 0.1}), makePolynomial({0.5, -1, 2, 0.1})},
                            {CoordinateFunction::simmSpline(x, y), makeSimmSpline(x, y)},
                            {CoordinateFunction::naturalCubicSpline(x, y), makeNaturalCubicSpline(x, y)},
                            {CoordinateFunction::multiplier(CoordinateFunction::simmSpline(x, y), -2.5),
                             makeMultiplier(makeSimmSpline(x, y), -2.5)}};
    for (size_t n : {2u, 3u, 4u, 5u}) {  // the short tables: line, parabola, the end conditions on few points
        const std::vector<double> xs(x.begin(), x.begin() + n), ys(y.begin(), y.begin() + n);
        pairs.push_back({CoordinateFunction::simmSpline(xs, ys), makeSimmSpline(xs, ys)});
        pairs.push_back({CoordinateFunction::naturalCubicSpline(xs, ys), makeNaturalCubicSpline(xs, ys)});
    }
    for (const Pair& p : pairs)
        for (double t = -2.6; t <= 1.9; t += 0.0137) {
            EXPECT_NEAR(p.mine.evaluate(t), p.theirs->calcValue(t), 1e-13) << p.theirs->describe() << " at " << t;
            EXPECT_NEAR(p.mine.evaluate(t, 1), p.theirs->calcDerivative(t, 1), 1e-11) << p.theirs->describe();
            EXPECT_NEAR(p.mine.evaluate(t, 2), p.theirs->calcDerivative(t, 2), 1e-9) << p.theirs->describe();
            // Each derivative is the finite difference of the one below (central, h = 1e-6).
            const double h = 1e-6;
            EXPECT_NEAR(p.mine.evaluate(t, 1), (p.mine.evaluate(t + h) - p.mine.evaluate(t - h)) / (2 * h), 1e-7);
        }
    // The splines interpolate, and the three-point SimmSpline is the parabola through its points.
    const CoordinateFunction s = CoordinateFunction::simmSpline(x, y);
    for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(s.evaluate(x[i]), y[i], 1e-15);
    const CoordinateFunction par = CoordinateFunction::simmSpline({0, 1, 3}, {1, 2, 10});  // 1 + x^2
    EXPECT_NEAR(par.evaluate(2.0), 5.0, 1e-14);
    EXPECT_NEAR(par.evaluate(0.5, 2), 2.0, 1e-14);
}

TEST(OsimJointsInSimbody, Gait2354BodyPosesEqualOpenSimKinematics) {
    // ground_pelvis: three rotations (tilt about z, list about x, rotation about y, in that order)
    // and three translations; the knees: a rotation and two SimmSpline translations of the angle.
    checkPoses("/gait2354/subject01.osim", 6);
}

TEST(OsimJointsInSimbody, Gait2dBodyPosesEqualOpenSimKinematics) {
    checkPoses("/gait2d/2D_gait.osim", 1);  // the planar pelvis
}

TEST(OsimJointsInSimbody, VelocitiesAreFiniteDifferencesOfPositionsAndOpenSimsJacobians) {
    for (const char* file : {"/gait2354/subject01.osim", "/gait2d/2D_gait.osim"}) {
        const OsimModel m = readOsimFile(kModels + file);
        const fm::ModelDescription d = skeleton(m).description;
        auto f = ff::makeSimbodyFormulation(d);
        const std::vector<int> idx = osimIndexOfLayout(m, d);
        OsimKinematics kin(m);
        double worstFd = 0, worstJ = 0;
        for (int k = 0; k < 6; ++k) {
            const std::vector<double> q = poseInRange(d, k);
            std::vector<double> u(q.size());
            for (size_t i = 0; i < u.size(); ++i) u[i] = 1.1 * std::cos(0.9 * k + 1.7 * i);
            const double h = 1e-6;
            std::vector<double> qp = q, qm = q, qo(m.coordinates.size(), 0.0);
            for (size_t i = 0; i < q.size(); ++i) {
                qp[i] += h * u[i];
                qm[i] -= h * u[i];
                qo[idx[i]] = q[i];
            }
            const BodyKinematics bk = kin.calcBodies(qo);
            for (int b = 0; b < static_cast<int>(d.bodies.size()); ++b) {
                const fm::Vec3 p{0.03, -0.05, 0.02};
                f->setState(0, qp, u);
                const fm::Vec3 a = f->calcPointLocation(b, p);
                f->setState(0, qm, u);
                const fm::Vec3 c = f->calcPointLocation(b, p);
                f->setState(0, q, u);
                const fm::Vec3 v = f->calcPointVelocity(b, p), o = f->calcPointLocation(b, p);
                int ob = 0;
                for (size_t i = 0; i < m.bodies.size(); ++i)
                    if (m.bodies[i].name == d.bodies[b].name) ob = static_cast<int>(i);
                Eigen::Vector3d vj = Eigen::Vector3d::Zero();
                const Eigen::Vector3d r = Eigen::Vector3d(o[0], o[1], o[2]) - bk.frames[ob].p_GB;
                for (size_t i = 0; i < q.size(); ++i) vj += u[i] * (bk.vel[ob][idx[i]] + bk.omega[ob][idx[i]].cross(r));
                for (int x = 0; x < 3; ++x) {
                    worstFd = std::max(worstFd, std::abs(v[x] - (a[x] - c[x]) / (2 * h)));
                    worstJ = std::max(worstJ, std::abs(v[x] - vj[x]));
                }
            }
        }
        EXPECT_LT(worstFd, 1e-7) << file;
        EXPECT_LT(worstJ, 1e-12) << file;
    }
}

TEST(OsimJointsInSimbody, InverseDynamicsFedBackAsForcesReproducesTheAccelerations) {
    for (const char* file : {"/gait2354/subject01.osim", "/gait2d/2D_gait.osim"}) {
        const OsimModel m = readOsimFile(kModels + file);
        const DescriptionMapping map = skeleton(m);
        // Every coordinate driven by a sinusoid (translations in m, rotations in deg).
        std::ostringstream y;
        y << map.modelText << "analysis: {start_time: 0, end_time: 1, formulation: simbody}\ndrivers:\n";
        const std::vector<ff::CoordinateRef> layout = ff::coordinateLayout(map.description);
        int i = 0;
        for (const ff::CoordinateRef& r : layout) {
            const fm::Joint& j = map.description.joints[r.joint];
            const bool lin = j.motion[r.coordinate] == fm::MotionType::Translational;
            const auto& range = j.ranges[r.coordinate];
            const double mid = range ? 0.5 * (range->lo + range->hi) : 0.0;
            const double sc = lin ? 1.0 : 180.0 / M_PI;
            y << "  - {joint: " << j.name << ", coordinate: " << r.coordinate << ", bounded_effort: false, angle: "
              << "{type: sinusoid, mean" << (lin ? "" : "_deg") << ": " << (mid + (lin ? 0.01 : 0.05)) * sc
              << ", amplitude" << (lin ? "" : "_deg") << ": " << (lin ? 0.02 : 0.2) * sc
              << ", frequency: " << 0.7 + 0.1 * (i % 5) << ", phase_deg: " << 17 * i << "}}\n";
            ++i;
        }
        const fm::ModelDescription d = fm::parseModel(y.str(), std::string(file) + " (driven)");
        auto f = ff::makeFormulation(d, "simbody");
        auto fd = fsim::formulations::simbody::buildSimbodyModel(d, {});
        double worst = 0, scale = 0;
        for (double t : {0.1, 0.37, 0.8}) {
            const ff::InverseDynamicsSample id = f->calcInverseDynamics(t, {});
            SimTK::State s = fd->state;
            for (size_t k = 0; k < layout.size(); ++k) {
                s.updQ()[fd->coordinates[k].qIndex] = id.q[k];
                s.updU()[fd->coordinates[k].uIndex] = id.u[k];
            }
            fd->system.realize(s, SimTK::Stage::Dynamics);
            SimTK::Vector tau = fd->system.getMobilityForces(s, SimTK::Stage::Dynamics);
            for (size_t dr = 0; dr < d.drivers.size(); ++dr) {
                const int k = ff::findCoordinate(layout, d.drivers[dr].jointIndex, d.drivers[dr].coordinate);
                tau[fd->coordinates[k].uIndex] += id.driverEfforts[dr];
            }
            SimTK::Vector udot;
            SimTK::Vector_<SimTK::SpatialVec> A_GB;
            fd->matter.calcAccelerationIgnoringConstraints(
                s, tau, fd->system.getRigidBodyForces(s, SimTK::Stage::Dynamics), udot, A_GB);
            for (size_t k = 0; k < layout.size(); ++k) {
                worst = std::max(worst, std::abs(udot[fd->coordinates[k].uIndex] - id.udot[k]));
                scale = std::max(scale, std::abs(id.udot[k]));
                // and the prescribed acceleration is the driver's second derivative
                const int dr = static_cast<int>(k);
                EXPECT_NEAR(id.udot[k], d.drivers[dr].angle.evaluate(t, 2), 1e-9);
            }
        }
        EXPECT_GT(scale, 0.1);
        EXPECT_LT(worst, 1e-8) << file;
    }
}

TEST(OsimJointsInSimbody, ACouplerHoldsWhileTheModelMoves) {
    // A slider whose displacement follows a pendulum's angle by a SimmSpline: the pendulum swings
    // freely and the slider's q and u stay on q_s = f(q_p), u_s = f'(q_p) u_p.
    const std::string text = R"(
name: coupled
bodies:
  - {name: arm, mass: 1.0, center_of_mass: [0, -0.3, 0], inertia: [0.01, 0.002, 0.01, 0, 0, 0]}
  - {name: slider, mass: 0.5, center_of_mass: [0, 0, 0], inertia: [0.001, 0.001, 0.001, 0, 0, 0]}
joints:
  - {name: pendulum, type: revolute, parent: ground, child: arm, initial_angle_deg: 30}
  - name: rail
    type: custom
    parent: arm
    child: slider
    parent_frame: {location: [0, -0.4, 0]}
    coordinates:
      - {name: s, motion: translational, initial_m: 0.0}
    translations:
      - {axis: [1, 0, 0], coordinate: s}
couplers:
  - name: rail_follows_pendulum
    dependent: {joint: rail, coordinate: s}
    independent: {joint: pendulum, coordinate: 0}
    function: {type: simm_spline, x: [-1, -0.3, 0.2, 0.6, 1.2], y: [-0.05, 0.0, 0.02, 0.06, 0.05]}
)";
    const fm::ModelDescription d = fm::parseModel(text, "coupled.yaml");
    ASSERT_EQ(d.couplers.size(), 1u);
    const CoordinateFunction& g = d.couplers[0].function;
    EXPECT_THROW(ff::makeFormulation(d, "natural"), ff::NotSupported);
    auto f = ff::makeFormulation(d, "simbody");
    f->setState(0, {0.3, 0.5}, {1.0, 0.0});  // inconsistent: projected onto the coupler
    ff::SimulationOptions o;
    o.duration = 1.0;
    o.outputInterval = 0.05;
    double worstQ = 0, worstU = 0, swing = 0;
    f->simulate(o, [&](const ff::Sample& s) {
        worstQ = std::max(worstQ, std::abs(s.q[1] - g.evaluate(s.q[0])));
        worstU = std::max(worstU, std::abs(s.u[1] - g.evaluate(s.q[0], 1) * s.u[0]));
        swing = std::max(swing, std::abs(s.q[0] - 30 * M_PI / 180));
        return true;
    });
    EXPECT_GT(swing, 0.3);  // it moved
    EXPECT_LT(worstQ, 1e-6);
    EXPECT_LT(worstU, 1e-6);
}

TEST(OsimJointsInSimbody, TheNaturalFormulationRefusesNamingTheJoint) {
    const fm::ModelDescription d = skeleton(readOsimFile(kModels + "/gait2354/subject01.osim")).description;
    try {
        ff::makeFormulation(d, "natural");
        ADD_FAILURE() << "no NotSupported";
    } catch (const ff::NotSupported& e) {
        EXPECT_NE(std::string(e.what()).find("joint 'ground_pelvis' is custom"), std::string::npos) << e.what();
    }
    const fm::ModelDescription p = skeleton(readOsimFile(kModels + "/gait2d/2D_gait.osim")).description;
    EXPECT_THROW(ff::makeFormulation(p, "natural"), ff::NotSupported);
    EXPECT_NO_THROW(ff::makeFormulation(p, "simbody"));
}
