#include "formulations/natural/NaturalFormulation.h"

#include "formulations/natural/JointKinematics.h"
#include "natural_coords/Constraints.h"
#include "natural_coords/Forces.h"
#include "natural_coords/ForwardDynamics.h"
#include "natural_coords/InverseDynamics.h"
#include "natural_coords/Kinematics.h"

#include <Eigen/Dense>
#include <Eigen/SparseQR>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsim::formulations::natural {

void checkNaturalSupport(const model::ModelDescription& desc) {
    for (const model::Joint& j : desc.joints) {
        if (j.type == model::JointType::Planar)
            throw NotSupported("joint '" + j.name +
                               "' is planar: the natural-coordinate formulation has no translating joints "
                               "(use the Simbody formulation)");
        if (j.type == model::JointType::Custom)
            throw NotSupported("joint '" + j.name +
                               "' is custom (axes moved by functions of its coordinates): the natural-coordinate "
                               "formulation expresses weld, revolute, universal and spherical joints only "
                               "(use the Simbody formulation)");
    }
    if (!desc.couplers.empty())
        throw NotSupported("coupler '" + desc.couplers[0].name +
                           "': the natural-coordinate formulation has no coordinate couplers "
                           "(use the Simbody formulation)");
}

namespace {
Vec3 toVec3(const nc::Vec3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace

NaturalFormulation::NaturalFormulation(const model::ModelDescription& desc)
    : desc_(desc), layout_(coordinateLayout(desc)) {
    checkNaturalSupport(desc_);
    BuildOptions o;
    o.drivers = false;
    free_ = buildNaturalModel(desc_, o);
    data_ = std::make_unique<nc::Data>(free_.model);
    scratch_ = std::make_unique<nc::Data>(free_.model);
    // Start at the description's initial angles and rates.
    std::vector<double> q, u;
    for (const model::Joint& j : desc_.joints) {
        for (int c = 0; c < j.coordinateCount(); ++c) {
            q.push_back(c < static_cast<int>(j.initialAngles.size()) ? j.initialAngles[c] : 0.0);
            u.push_back(c < static_cast<int>(j.initialRates.size()) ? j.initialRates[c] : 0.0);
        }
    }
    setState(desc_.analysis.startTime, q, u);
}

void NaturalFormulation::setState(double t, const std::vector<double>& q, const std::vector<double>& u) {
    if (q.size() != layout_.size() || u.size() != layout_.size())
        throw std::runtime_error("natural formulation: setState needs " + std::to_string(layout_.size()) +
                                 " coordinates and rates, got " + std::to_string(q.size()) + " and " +
                                 std::to_string(u.size()));
    nc::Data& d = *data_;
    placeBodies(desc_, free_.model, q, u, d.q, d.qd);
    try {
        nc::assemblePositions(free_.model, d, t);
    } catch (const nc::AssemblyError& e) {
        throw std::runtime_error("natural formulation: model '" + desc_.name + "' cannot be assembled at these " +
                                 "coordinates (residual " + std::to_string(e.residual()) + "): " + e.what());
    }
    nc::solveVelocities(free_.model, d);
    d.qdd.setZero();
    qRef_ = q;
}

void NaturalFormulation::drivenCoordinates(double t, std::vector<double>& q, std::vector<double>& u,
                                           std::vector<double>& udot) const {
    q.clear();
    u.clear();
    for (const model::Joint& j : desc_.joints)
        for (int c = 0; c < j.coordinateCount(); ++c)
            q.push_back(c < static_cast<int>(j.initialAngles.size()) ? j.initialAngles[c] : 0.0);
    u.assign(q.size(), 0.0);
    udot.assign(q.size(), 0.0);
    for (const model::Driver& dr : desc_.drivers) {
        const int k = findCoordinate(layout_, dr.jointIndex, dr.coordinate);
        if (k < 0) continue;
        q[k] = dr.angle.evaluate(t, 0);
        u[k] = dr.angle.evaluate(t, 1);
        udot[k] = dr.angle.evaluate(t, 2);
    }
}

void NaturalFormulation::solveDriven(const BuildResult& built, nc::Data& d, double t) const {
    const nc::Model& model = built.model;
    auto solveAt = [&](double ti) {
        try {
            nc::solveKinematics(model, d, ti);
        } catch (const nc::AssemblyError& e) {
            throw std::runtime_error("natural formulation: the driven motion of '" + desc_.name +
                                     "' cannot be assembled at t = " + std::to_string(ti) + ": " + e.what());
        }
    };
    std::vector<double> q, u, udot;
    if (desc_.graph.isTree()) {  // forward kinematics places a tree exactly: no branch to follow
        drivenCoordinates(t, q, u, udot);
        placeBodies(desc_, free_.model, q, u, d.q, d.qd);
        placeChains(desc_, free_.model, built.chains, q, u, d.q, d.qd);
        solveAt(t);
        return;
    }
    // A closed loop has several assembly branches: follow the one of the description's initial
    // angles continuously, from the last driven solve (or the analysis start) in steps of at
    // most 10 ms, each from the Taylor prediction of the previous one.
    if (!drivenCache_) {
        const double t0 = desc_.analysis.startTime;
        drivenCoordinates(t0, q, u, udot);
        placeBodies(desc_, free_.model, q, u, d.q, d.qd);
        placeChains(desc_, free_.model, built.chains, q, u, d.q, d.qd);
        d.qdd.setZero();
        solveAt(t0);
        drivenCache_ = std::make_unique<DrivenCache>(DrivenCache{t0, d.q, d.qd, d.qdd});
    }
    DrivenCache& c = *drivenCache_;
    d.t = c.t;
    d.q = c.q;
    d.qd = c.qd;
    d.qdd = c.qdd;
    const int steps = static_cast<int>(std::ceil(std::abs(t - c.t) / 0.01 - 1e-12));
    const double t0 = c.t;
    for (int i = 1; i <= steps; ++i) {
        const double ti = (i == steps) ? t : t0 + (t - t0) * i / steps;
        nc::predictState(d, ti);
        solveAt(ti);
    }
    if (steps == 0) solveAt(t);
    c.t = t;
    c.q = d.q;
    c.qd = d.qd;
    c.qdd = d.qdd;
}

std::vector<double> NaturalFormulation::drivenReference(double t) const {
    std::vector<double> ref = qRef_;
    if (ref.size() != layout_.size()) {
        ref.clear();
        for (const CoordinateRef& c : layout_) {
            const model::Joint& j = desc_.joints[static_cast<std::size_t>(c.joint)];
            ref.push_back(c.coordinate < static_cast<int>(j.initialAngles.size())
                              ? j.initialAngles[static_cast<std::size_t>(c.coordinate)]
                              : 0.0);
        }
    }
    for (const model::Driver& dr : desc_.drivers) {
        const int k = findCoordinate(layout_, dr.jointIndex, dr.coordinate);
        if (k >= 0) ref[static_cast<std::size_t>(k)] = dr.angle.value(t);
    }
    return ref;
}

void NaturalFormulation::readDriven(const nc::Data& d, std::vector<double>& q, std::vector<double>& u,
                                    std::vector<double>& udot) const {
    const nc::Model& model = free_.model;  // the description's bodies come first in every build
    readCoordinates(desc_, model, d.q, d.qd, drivenReference(d.t), q, u);
    // u is linear in q' at fixed q: du/dt = (du/dq) q' + u(q, q''). The first term by a central
    // difference along q' (h q' moves q by ~1e-6), the second exactly.
    std::vector<double> qa, ua, qb, ub, qc, uc;
    const double h = 1e-6 / std::max(1.0, d.qd.lpNorm<Eigen::Infinity>());
    const nc::VecX qp = d.q + h * d.qd, qm = d.q - h * d.qd;
    readCoordinates(desc_, model, qp, d.qd, q, qa, ua);
    readCoordinates(desc_, model, qm, d.qd, q, qb, ub);
    readCoordinates(desc_, model, d.q, d.qdd, q, qc, uc);
    udot.resize(q.size());
    for (std::size_t k = 0; k < q.size(); ++k) udot[k] = (ua[k] - ub[k]) / (2 * h) + uc[k];
    // Driven coordinates: the driver's own derivatives (exact).
    const double t = d.t;
    for (const model::Driver& dr : desc_.drivers) {
        const int k = findCoordinate(layout_, dr.jointIndex, dr.coordinate);
        if (k >= 0) udot[k] = dr.angle.evaluate(t, 2);
    }
}

Sample NaturalFormulation::setDrivenState(double t) {
    nc::Data& d = *data_;
    // The driven model does not depend on t: built once, its workspace reused by every call.
    if (!kinematics_) {
        kinematics_ = std::make_unique<BuildResult>(buildDriven({}));
        kinematicsData_ = std::make_unique<nc::Data>(kinematics_->model);
    }
    nc::Data& dd = *kinematicsData_;
    solveDriven(*kinematics_, dd, t);
    d.t = t;
    d.q = dd.q.head(d.n);
    d.qd = dd.qd.head(d.n);
    d.qdd.setZero();
    std::vector<double> q, u;
    readCoordinates(desc_, free_.model, d.q, d.qd, drivenReference(t), q, u);
    qRef_ = q;
    std::vector<FatigueState> states;
    for (const model::Muscle& mu : desc_.muscles) states.push_back(mu.initialState);
    return makeSample(d, states);
}

Vec3 NaturalFormulation::calcPointLocation(int body, const Vec3& p) const {
    return toVec3(nc::pointPosition(*data_, body, p));
}
Vec3 NaturalFormulation::calcPointVelocity(int body, const Vec3& p) const {
    return toVec3(nc::pointVelocity(*data_, body, p));
}
double NaturalFormulation::calcMuscleLength(int m) const { return nc::musclePathLength(free_.model, *data_, m); }
double NaturalFormulation::calcMuscleLengtheningSpeed(int m) const {
    return nc::musclePathSpeed(free_.model, *data_, m);
}

double NaturalFormulation::calcMomentArm(int m, int k) const {
    if (k < 0 || k >= static_cast<int>(layout_.size()))
        throw std::runtime_error("natural formulation: no coordinate " + std::to_string(k));
    // r = -dL/dq_k = -L' for the unit rate u = e_k with all other rates zero (tree models).
    std::vector<double> q, u;
    readCoordinates(desc_, free_.model, data_->q, data_->qd, qRef_, q, u);
    std::fill(u.begin(), u.end(), 0.0);
    u[static_cast<std::size_t>(k)] = 1.0;
    nc::VecX qnc, qdnc;
    placeBodies(desc_, free_.model, q, u, qnc, qdnc);
    scratch_->q = data_->q;
    scratch_->qd = qdnc;
    return -nc::musclePathSpeed(free_.model, *scratch_, m);
}

MuscleSample NaturalFormulation::muscleSample(const nc::Data& d, int k, double a, const FatigueState& s) const {
    const HillMuscle& hm = free_.model.muscles()[static_cast<std::size_t>(k)].physics;
    const MuscleForceState& fs = d.muscleState[static_cast<std::size_t>(k)];
    MuscleSample ms;
    ms.activation = a;
    ms.pathLength = d.pathLength[k];
    ms.lengtheningSpeed = d.pathSpeed[k];
    ms.passiveForce = fs.passiveForce;
    ms.maxContractileForce = fs.maxContractileForce;
    ms.fatigue = s;
    ms.contractileForce = a * s.residualCapacity() * fs.maxContractileForce;
    ms.stress = hm.calcStress(ms.contractileForce);
    ms.targetLoad = a * s.residualCapacity();
    return ms;
}

Sample NaturalFormulation::makeSample(nc::Data& d, const std::vector<FatigueState>& states) {
    Sample s;
    s.time = d.t;
    readCoordinates(desc_, free_.model, d.q, d.qd, qRef_, s.q, s.u);
    qRef_ = s.q;
    for (int k = 0; k < d.nm; ++k) d.residualCapacity[k] = states[static_cast<std::size_t>(k)].residualCapacity();
    nc::computeForces(free_.model, d);
    for (int k = 0; k < d.nm; ++k)
        s.muscles.push_back(muscleSample(d, k, d.activation[k], states[static_cast<std::size_t>(k)]));
    const nc::DynamicsReport r = nc::report(free_.model, d);
    s.energy = r.energy;
    s.constraintError = r.positionViolation;
    return s;
}

void NaturalFormulation::simulate(const SimulationOptions& opt, const std::function<bool(const Sample&)>& observer) {
    if (!(opt.outputInterval > 0) || !(opt.duration >= 0))
        throw std::runtime_error("natural formulation: simulate needs outputInterval > 0 and duration >= 0");
    const double t0 = desc_.analysis.startTime;
    std::vector<double> q, u;
    for (const model::Joint& j : desc_.joints)
        for (int c = 0; c < j.coordinateCount(); ++c) {
            q.push_back(c < static_cast<int>(j.initialAngles.size()) ? j.initialAngles[c] : 0.0);
            u.push_back(c < static_cast<int>(j.initialRates.size()) ? j.initialRates[c] : 0.0);
        }
    setState(t0, q, u);
    nc::Data& d = *data_;
    std::vector<FatigueState> states;
    std::vector<FatigueModel> fatigue;
    for (const model::Muscle& mu : desc_.muscles) {
        states.push_back(mu.initialState);
        fatigue.emplace_back(mu.fatigue, mu.parameters.name);
    }
    for (int k = 0; k < d.nm; ++k) d.residualCapacity[k] = states[static_cast<std::size_t>(k)].residualCapacity();
    // Error-controlled Dormand-Prince 5(4) on the index-1 EoM with projections onto the
    // constraints (natural_coords/ForwardDynamics.h, AdaptiveIntegrator). The fatigue states
    // (M_A, M_F per muscle; M_R = 1 - M_A - M_F) are integrated by the same stages under the same
    // error control, with TL = a(t) RC (Eq. 22-26) evaluated at every stage, so the residual
    // capacity in the forces is that of the stage's own fatigue state.
    const std::size_t nm = states.size();
    nc::VecX y(static_cast<Eigen::Index>(2 * nm));
    for (std::size_t k = 0; k < nm; ++k) {
        y[static_cast<Eigen::Index>(2 * k)] = states[k].MA;
        y[static_cast<Eigen::Index>(2 * k + 1)] = states[k].MF;
    }
    auto stateOf = [](const nc::VecX& yy, std::size_t k) {
        FatigueState s;
        s.MA = yy[static_cast<Eigen::Index>(2 * k)];
        s.MF = yy[static_cast<Eigen::Index>(2 * k + 1)];
        s.MR = 1.0 - s.MA - s.MF;
        return s;
    };
    const nc::AdaptiveIntegrator::Prepare prepare = [&](nc::Data& dd, double tau, const nc::VecX& yy, nc::VecX& ydot) {
        for (std::size_t k = 0; k < nm; ++k) {
            const FatigueState s = stateOf(yy, k);
            const double a = std::clamp(desc_.muscles[k].activation.evaluate(tau, 0), 0.0, 1.0);
            const FatigueRates r = fatigue[k].calcRates(s, std::clamp(a * s.residualCapacity(), 0.0, 1.0));
            ydot[static_cast<Eigen::Index>(2 * k)] = r.MA;
            ydot[static_cast<Eigen::Index>(2 * k + 1)] = r.MF;
            dd.residualCapacity[static_cast<int>(k)] = s.residualCapacity();
        }
    };
    std::vector<double> qs, us;
    const nc::AdaptiveIntegrator::Accepted accepted = [&](nc::Data& dd, double, double, const nc::VecX&) {
        // Angle continuity at every step (output intervals may exceed half a turn).
        readCoordinates(desc_, free_.model, dd.q, dd.qd, qRef_, qs, us);
        qRef_ = qs;
    };
    nc::AdaptiveOptions ao;
    ao.accuracy = opt.accuracy;
    ao.maxStep = opt.outputInterval;
    nc::AdaptiveIntegrator integ(free_.model, d, ao);
    integ.initialize(y, prepare);
    const long outputs = static_cast<long>(std::floor(opt.duration / opt.outputInterval + 1e-9));
    if (!observer(makeSample(d, states))) return;
    for (long i = 1; i <= outputs; ++i) {
        integ.advanceTo(t0 + i * opt.outputInterval, prepare, accepted);
        for (std::size_t k = 0; k < nm; ++k) states[k] = stateOf(integ.extra(), k);
        if (!observer(makeSample(d, states))) return;
    }
}

namespace {
/// Rank of the constraint Jacobian Phi_q (m x n) by a sparse QR (COLAMD column order) of Phi_q
/// or of its transpose, whichever is not wide: O(nonzeros of R), linear along a chain, where a
/// dense full-pivot LU costs n^3 (1.7e9 instructions at 64 bodies). A diagonal entry of R at
/// most 1e-9 of the largest column norm counts as zero (the rows are unit vectors and
/// positions of O(1) scale; the dense test used the same relative threshold on its pivots).
int jacobianRank(const Eigen::SparseMatrix<double>& J) {
    Eigen::SparseMatrix<double> T =
        J.rows() >= J.cols() ? Eigen::SparseMatrix<double>(J) : Eigen::SparseMatrix<double>(J.transpose());
    T.makeCompressed();
    double largest = 0;
    for (int c = 0; c < T.outerSize(); ++c) largest = std::max(largest, T.col(c).norm());
    Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> qr;
    qr.setPivotThreshold(1e-9 * std::max(largest, 1e-300));
    qr.compute(T);
    if (qr.info() != Eigen::Success)
        throw std::runtime_error("natural formulation: QR of the constraint Jacobian failed");
    return static_cast<int>(qr.rank());
}
}  // namespace

void NaturalFormulation::requireFullyDriven() {
    if (fullyDriven_ == 1) return;
    if (fullyDriven_ == 0) {
        if (notDrivenUnsupported_) throw NotSupported(notDrivenReason_);
        throw std::runtime_error(notDrivenReason_);
    }
    const BuildResult driven = buildDriven({});
    if (!driven.unsupportedDrivers.empty()) {
        std::string s;
        for (const std::string& n : driven.unsupportedDrivers) s += (s.empty() ? "" : ", ") + n;
        notDrivenReason_ =
            "natural formulation: drivers on spherical-joint coordinates are not supported "
            "(natural_coords has no spherical-angle driver): " +
            s + " of model '" + desc_.name + "'";
        fullyDriven_ = 0;
        notDrivenUnsupported_ = true;
        throw NotSupported(notDrivenReason_);
    }
    nc::Data dd(driven.model);
    solveDriven(driven, dd, desc_.analysis.startTime);
    const int free = dd.n - jacobianRank(nc::assembleJacobian(dd));
    if (free > 0) {
        std::string undriven;
        for (int k = 0; k < static_cast<int>(layout_.size()); ++k) {
            bool driven = false;
            for (const model::Driver& dr : desc_.drivers)
                driven = driven || (dr.jointIndex == layout_[k].joint && dr.coordinate == layout_[k].coordinate);
            const bool closure = std::find(desc_.graph.closureJoints.begin(), desc_.graph.closureJoints.end(),
                                           layout_[k].joint) != desc_.graph.closureJoints.end();
            if (!driven && !closure) undriven += (undriven.empty() ? "" : ", ") + layout_[k].label;
        }
        std::ostringstream os;
        os << "natural formulation: inverse dynamics of model '" << desc_.name << "' needs every degree of freedom "
           << "driven, but " << free << " " << (free == 1 ? "is" : "are") << " free; coordinates without a driver: "
           << (undriven.empty() ? "(none in the tree; the loop leaves freedom)" : undriven);
        notDrivenReason_ = os.str();
        fullyDriven_ = 0;
        throw std::runtime_error(notDrivenReason_);
    }
    fullyDriven_ = 1;
}

InverseDynamicsSample NaturalFormulation::calcInverseDynamics(double t, const std::vector<double>& activations) {
    requireFullyDriven();
    const BuildResult driven =
        buildDriven(activations.empty() ? std::vector<double>(desc_.muscles.size(), 0.0) : activations);
    nc::Data dd(driven.model);
    solveDriven(driven, dd, t);
    nc::inverseDynamics(driven.model, dd);
    InverseDynamicsSample s;
    s.time = t;
    readDriven(dd, s.q, s.u, s.udot);
    for (std::size_t k = 0; k < desc_.drivers.size(); ++k)
        s.driverEfforts.push_back(dd.driverEfforts[static_cast<std::size_t>(driven.driverIndex[k])].torque);
    reactions(driven, dd, s.reactions);
    // Leave the formulation placed at this instant.
    data_->t = t;
    data_->q = dd.q.head(data_->n);
    data_->qd = dd.qd.head(data_->n);
    data_->qdd = dd.qdd.head(data_->n);
    qRef_ = s.q;
    return s;
}

BuildResult NaturalFormulation::buildDriven(const std::vector<double>& activations) const {
    BuildOptions o;
    o.drivers = true;
    o.sphericalChains = true;
    o.activations = activations;
    return buildNaturalModel(desc_, o);
}

void NaturalFormulation::reactions(const BuildResult& built, const nc::Data& d, std::vector<JointReaction>& out) const {
    out.clear();
    for (std::size_t j = 0; j < desc_.joints.size(); ++j) {
        const nc::JointReaction& r = d.jointReactions[static_cast<std::size_t>(built.reactionJoint[j])];
        JointReaction jr{toVec3(r.force), toVec3(r.moment)};
        for (const SphericalChain& c : built.chains) {
            if (c.joint != static_cast<int>(j)) continue;
            // The chain's Rz joint carries, besides the ball joint's force, the moment of the three
            // angle drivers: M with M . axis_k = tau_k (axes x_P, y', z_C). A ball joint transmits
            // no moment of its own: report what is left after removing the drivers' (~0).
            Eigen::Matrix3d B;
            B.col(0) = d.q.segment<3>(12 * c.aux1 + 3);
            B.col(1) = d.q.segment<3>(12 * c.aux1 + 6);
            B.col(2) = d.q.segment<3>(12 * c.aux2 + 9);
            Eigen::Vector3d tau = Eigen::Vector3d::Zero();
            Eigen::Vector3d total = r.moment;
            const nc::Model& m = built.model;
            for (std::size_t di = 0; di < m.drivers().size(); ++di)
                for (int k = 0; k < 3; ++k)
                    if (m.drivers()[di].joint == c.ncJoints[static_cast<std::size_t>(k)]) {
                        tau[k] += d.driverEfforts[di].torque;
                        if (k == 2) total += d.driverEfforts[di].torque * d.driverEfforts[di].axis;
                    }
            const Eigen::Vector3d Md = B.transpose().partialPivLu().solve(tau);
            jr.moment = toVec3(total - Md);
        }
        out.push_back(jr);
    }
}

}  // namespace fsim::formulations::natural

namespace fsim::formulations {
std::unique_ptr<Formulation> makeNaturalFormulation(const model::ModelDescription& desc) {
    return std::make_unique<natural::NaturalFormulation>(desc);
}
}  // namespace fsim::formulations
