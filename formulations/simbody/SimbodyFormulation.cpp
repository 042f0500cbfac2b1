#include "formulations/simbody/SimbodyFormulation.h"

#include "formulations/simbody/RkfStepper.h"

#include "simmath/RungeKuttaFeldbergIntegrator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsim::formulations {

std::unique_ptr<Formulation> makeSimbodyFormulation(const model::ModelDescription& desc) {
    return std::make_unique<simbody::SimbodyFormulation>(desc);
}

namespace simbody {

namespace {
constexpr double kProjectAccuracy = 1e-12;
}

SimbodyFormulation::SimbodyFormulation(const model::ModelDescription& desc)
    : desc_(desc), layout_(coordinateLayout(desc_)) {
    SimbodyModel::Options fo;
    fo.activationFunctions = true;
    fo.foldGroundWelds = true;  // a welded body's mobilizer is walked by every realization for nothing
    fda_ = buildSimbodyModel(desc_, fo);
    SimbodyModel::Options io;
    io.drivers = true;
    id_ = buildSimbodyModel(desc_, io);
    fdaState_ = fda_->state;
    idState_ = id_->state;
    cur_ = fda_.get();
    curState_ = &fdaState_;
    lastDrivenTime_ = desc_.analysis.startTime;

    // Does the motion follow from the drivers? Tree: every tree coordinate needs a driver.
    // Loop: the mobilities less the independent closure equations must all be driven.
    std::vector<bool> driven(layout_.size(), false);
    for (int k : id_->driverCoordinate) driven[k] = true;
    int enabledClosure = 0;
    for (const ClosureEquation& c : id_->closure) enabledClosure += c.enabled ? 1 : 0;
    int treeCoordinates = 0;
    std::vector<std::string> free;
    for (size_t k = 0; k < layout_.size(); ++k) {
        if (id_->coordinates[k].closure) continue;
        ++treeCoordinates;
        if (!driven[k]) free.push_back(layout_[k].label);
    }
    const int dof = treeCoordinates - enabledClosure;
    if (dof > int(id_->drivers.size()) && !free.empty()) {
        std::ostringstream os;
        os << "the drivers do not determine the motion: " << dof << " degree(s) of freedom, " << id_->drivers.size()
           << " driver(s); coordinate(s) without a driver: ";
        for (size_t i = 0; i < free.size(); ++i) os << (i ? ", " : "") << free[i];
        undriven_ = os.str();
    }
}

void SimbodyFormulation::checkState(const std::vector<double>& v, const char* what) const {
    if (v.size() != layout_.size()) {
        std::ostringstream os;
        os << "setState: " << what << " has " << v.size() << " entries, the model has " << layout_.size()
           << " coordinates";
        throw std::runtime_error(os.str());
    }
}

void SimbodyFormulation::layoutQU(const SimbodyModel& m, const SimTK::State& s, std::vector<double>& q,
                                  std::vector<double>& u) const {
    q.assign(layout_.size(), kNaN);
    u.assign(layout_.size(), kNaN);
    for (size_t k = 0; k < layout_.size(); ++k) {
        const CoordinateMap& c = m.coordinates[k];
        if (!c.closure) {
            q[k] = s.getQ()[c.qIndex];
            u[k] = s.getU()[c.uIndex];
            continue;
        }
        // Closure joint: relative rotation of the joint frames, R = Rx(q0) Ry(q1) Rz(q2) etc.
        const model::Joint& J = desc_.joints[c.joint];
        const SimTK::Rotation R_GP = m.jointFrameRotationInGround(s, J.parentIndex, J.inParent);
        const SimTK::Rotation R_GC = m.jointFrameRotationInGround(s, J.childIndex, J.inChild);
        const SimTK::Rotation R_PC = ~R_GP * R_GC;
        const SimTK::Vec3 w_G =
            m.body(J.childIndex).getBodyAngularVelocity(s) - m.body(J.parentIndex).getBodyAngularVelocity(s);
        SimTK::Vec3 angles(0), rates(0);
        if (J.type == model::JointType::Revolute) {
            const SimTK::Mat33& A = R_PC.asMat33();
            angles[0] = std::atan2(A(1, 0), A(0, 0));
            rates[0] = ~w_G * R_GP.z();
        } else {
            angles = R_PC.convertRotationToBodyFixedXYZ();
            if (J.type == model::JointType::Universal) angles[2] = 0;
            rates = SimTK::Rotation::convertAngVelInBodyFrameToBodyXYZDot(angles, ~R_GC * w_G);
        }
        q[k] = angles[c.coordinate];
        u[k] = rates[c.coordinate];
    }
}

std::vector<double> SimbodyFormulation::layoutUDot(const SimbodyModel& m, const SimTK::State& s) const {
    std::vector<double> udot(layout_.size(), kNaN);
    for (size_t k = 0; k < layout_.size(); ++k) {
        const CoordinateMap& c = m.coordinates[k];
        if (!c.closure) {
            udot[k] = s.getUDot()[c.uIndex];
            continue;
        }
        const model::Joint& J = desc_.joints[c.joint];
        if (J.type != model::JointType::Revolute) continue;
        // q' = (w_C - w_P) . z_P with w_C - w_P parallel to z_P, so q'' = (a_C - a_P) . z_P.
        const SimTK::Vec3 z = m.jointFrameRotationInGround(s, J.parentIndex, J.inParent).z();
        udot[k] = ~(m.body(J.childIndex).getBodyAngularAcceleration(s) -
                    m.body(J.parentIndex).getBodyAngularAcceleration(s)) *
                  z;
    }
    return udot;
}

void SimbodyFormulation::setState(double t, const std::vector<double>& q, const std::vector<double>& u) {
    checkState(q, "q");
    checkState(u, "u");
    SimTK::State& s = fdaState_;
    s.setTime(t);
    for (size_t k = 0; k < layout_.size(); ++k) {
        const CoordinateMap& c = fda_->coordinates[k];
        if (c.closure) continue;  // follows from the loop
        s.updQ()[c.qIndex] = q[k];
        s.updU()[c.uIndex] = u[k];
    }
    if (!fda_->closure.empty()) {
        fda_->system.realize(s, SimTK::Stage::Time);
        try {
            fda_->system.project(s, kProjectAccuracy);
        } catch (const std::exception& e) {
            throw std::runtime_error(std::string("setState: cannot assemble the loop: ") + e.what());
        }
        fda_->system.realize(s, SimTK::Stage::Position);
        const double err = fda_->closureError(s);
        if (err > 1e-8) {
            std::ostringstream os;
            os << "setState: cannot assemble the loop: residual " << err << " m";
            throw std::runtime_error(os.str());
        }
    }
    fda_->system.realize(s, SimTK::Stage::Velocity);
    cur_ = fda_.get();
    curState_ = &fdaState_;
}

void SimbodyFormulation::placeDriven(double t) {
    SimbodyModel& m = *id_;
    SimTK::State& s = idState_;
    std::vector<bool> driven(layout_.size(), false);
    for (int k : m.driverCoordinate) driven[k] = true;
    // Loops are assembled by Newton from the last placed configuration: march in short time
    // steps so that each projection starts close (and stays on the same assembly branch).
    const int steps = m.closure.empty() ? 1 : std::max(1, int(std::ceil(std::abs(t - lastDrivenTime_) / 0.02)));
    const double t0 = m.closure.empty() ? t : lastDrivenTime_;
    for (int i = 1; i <= steps; ++i) {
        const double ti = (i == steps) ? t : t0 + (t - t0) * i / steps;
        s.setTime(ti);
        // One invalidation of Position and of Velocity each, not one per coordinate written.
        SimTK::Vector& q = s.updQ();
        SimTK::Vector& u = s.updU();
        for (size_t k = 0; k < layout_.size(); ++k) {
            const CoordinateMap& c = m.coordinates[k];
            if (c.closure) continue;
            const model::Joint& J = desc_.joints[c.joint];
            if (!driven[k] && !m.closure.empty()) continue;  // loop: keep the last assembled value
            q[c.qIndex] = J.initialAngles.at(c.coordinate);
            u[c.uIndex] = J.initialRates.at(c.coordinate);
        }
        for (size_t d = 0; d < m.drivers.size(); ++d) {
            const CoordinateMap& c = m.coordinates[m.driverCoordinate[d]];
            const model::TimeFunction& f = desc_.drivers[d].angle;
            q[c.qIndex] = f.evaluate(ti, 0);
            u[c.uIndex] = f.evaluate(ti, 1);
        }
        if (!m.closure.empty()) {
            m.system.realize(s, SimTK::Stage::Time);
            try {
                m.system.project(s, kProjectAccuracy);
            } catch (const std::exception& e) {
                throw std::runtime_error(std::string("cannot assemble the driven loop: ") + e.what());
            }
            m.system.realize(s, SimTK::Stage::Position);
            const double err = m.closureError(s);
            if (err > 1e-8) {
                std::ostringstream os;
                os << "cannot assemble the driven loop at t = " << ti << ": residual " << err << " m";
                throw std::runtime_error(os.str());
            }
        }
    }
    lastDrivenTime_ = t;
    m.system.realize(s, SimTK::Stage::Velocity);
    cur_ = id_.get();
    curState_ = &idState_;
}

void SimbodyFormulation::requireFullyDriven(const char* what) const {
    if (!undriven_.empty()) throw std::runtime_error(std::string(what) + " needs a fully driven model: " + undriven_);
}

void SimbodyFormulation::setDriversEnabled(bool on) {
    if (driversDisabled_ == !on) return;
    for (SimTK::ConstraintIndex c : id_->drivers) {
        const SimTK::Constraint& con = id_->matter.getConstraint(c);
        if (on) con.enable(idState_);
        else con.disable(idState_);
    }
    driversDisabled_ = !on;
}

void SimbodyFormulation::setMuscleInputs(const SimbodyModel& m, SimTK::State& s, const std::vector<double>& a,
                                         const std::vector<FatigueState>& fatigue) const {
    ++muscleInputSets_;
    const int nm = m.muscles.getNumMuscles();
    if (!a.empty() && int(a.size()) != nm) {
        std::ostringstream os;
        os << "activations: " << a.size() << " given, the model has " << nm << " muscles";
        throw std::runtime_error(os.str());
    }
    for (int i = 0; i < nm; ++i) m.muscles.setFatigueState(s, i, fatigue.empty() ? FatigueState() : fatigue[i]);
    for (int i = 0; i < nm; ++i) {
        double ai = a.empty() ? 0.0 : a[i];
        if (!(ai >= -1e-9 && ai <= 1.0 + 1e-9)) {  // round-off allowance only
            std::ostringstream os;
            os << "muscle '" << m.muscles.getMuscleName(i) << "': activation " << ai << " outside [0, 1]";
            throw std::runtime_error(os.str());
        }
        ai = std::min(1.0, std::max(0.0, ai));
        m.muscles.setActivation(s, i, ai);
    }
}

JointReaction SimbodyFormulation::treeJointReaction(const SimbodyModel& m, const SimTK::State& s, int j,
                                                    const SimTK::Vector_<SimTK::SpatialVec>& atM) const {
    const model::Joint& J = desc_.joints[j];
    const SimTK::Rotation R_GP = m.jointFrameRotationInGround(s, J.parentIndex, J.inParent);
    const SimTK::Rotation R_GC = m.jointFrameRotationInGround(s, J.childIndex, J.inChild);
    // The reaction on the mobilizer's outboard body at M (which coincides with the child
    // joint-frame origin); for a reversed joint that body is the parent.
    SimTK::SpatialVec r = atM[m.jointMobod[j]];
    if (m.reversed[j]) r = -r;
    SimTK::Vec3 M = r[0];
    const SimTK::Vec3 F = r[1];
    // The joint's rotation axes (at most three, row-major), no allocation: this runs per joint
    // per IDA frame.
    double H[9], basis[9], work[3];
    int nAxes = 0;
    auto axis = [&](const SimTK::Vec3& a) {
        for (int k = 0; k < 3; ++k) H[3 * nAxes + k] = a[k];
        ++nAxes;
    };
    switch (J.type) {
        case model::JointType::Revolute:
            axis(R_GP.z());
            break;
        case model::JointType::Universal:
            axis(R_GP.x());
            axis(R_GC.y());
            break;
        case model::JointType::Spherical: {
            const int k = findCoordinate(layout_, j, 0);
            const double q0 = s.getQ()[m.coordinates[k].qIndex];
            axis(R_GP.x());
            axis(R_GP * SimTK::Rotation(q0, SimTK::XAxis) * SimTK::Vec3(0, 1, 0));
            axis(R_GC.z());
            break;
        }
        case model::JointType::Planar:
            axis(R_GP.z());
            break;
        default:  // weld: nothing moves; custom: reported whole (ModelDescription.h, Formulation.h)
            break;
    }
    const int nBasis = orthonormalBasisInto(H, nAxes, 3, 1e-9, basis, work);
    for (int b = 0; b < nBasis; ++b) {
        const SimTK::Vec3 ev(basis[3 * b], basis[3 * b + 1], basis[3 * b + 2]);
        M -= (~M * ev) * ev;
    }
    SimTK::Vec3 Fc = F;
    if (J.type == model::JointType::Planar)  // the force along the sliding directions is the driver's
        for (const SimTK::Vec3& ev : {SimTK::Vec3(R_GP.x()), SimTK::Vec3(R_GP.y())}) Fc -= (~Fc * ev) * ev;
    JointReaction out;
    out.force = fromVec3(Fc);
    out.moment = fromVec3(M);
    return out;
}

std::vector<JointReaction> SimbodyFormulation::calcReactions(const SimbodyModel& m, const SimTK::State& s) const {
    std::vector<JointReaction> out(desc_.joints.size());
    SimTK::Vector_<SimTK::SpatialVec> atM;
    m.matter.calcMobilizerReactionForces(s, atM);
    for (int j = 0; j < int(desc_.joints.size()); ++j) {
        if (m.jointMobod[j].isValid()) {
            out[j] = treeJointReaction(m, s, j, atM);
            continue;
        }
        const model::Joint& J = desc_.joints[j];
        SimTK::Vec3 M(0), F(0);
        {
            // Closure joint: the constraint forces on the child body (at its origin; Simbody
            // reports constraint forces with the sign opposite to applied forces).
            const SimTK::MobilizedBody& C = m.body(J.childIndex);
            for (const ClosureEquation& e : m.closure) {
                if (e.joint != j || !e.enabled) continue;
                const SimTK::Constraint& con = m.matter.getConstraint(e.constraint);
                const SimTK::Vector_<SimTK::SpatialVec> f = con.getConstrainedBodyForcesAsVector(s);
                for (int b = 0; b < f.size(); ++b) {
                    if (con.getMobilizedBodyFromConstrainedBody(SimTK::ConstrainedBodyIndex(b))
                            .getMobilizedBodyIndex() != C.getMobilizedBodyIndex())
                        continue;
                    M -= f[b][0];
                    F -= f[b][1];
                }
            }
            const SimTK::Vec3 p_GC = C.findStationLocationInGround(s, toVec3(J.inChild.location));
            const SimTK::Vec3 p_GO = C.getBodyOriginLocation(s);
            M -= (p_GC - p_GO) % F;  // moment about the child joint-frame origin
        }
        out[j].force = fromVec3(F);
        out[j].moment = fromVec3(M);
    }
    return out;
}

MuscleSample SimbodyFormulation::muscleSample(const SimbodyModel& m, const SimTK::State& s, int i,
                                              bool dynamics) const {
    MuscleSample ms;
    ms.activation = m.muscles.getActivation(s, i);
    ms.pathLength = m.muscles.getPathLength(s, i);
    ms.lengtheningSpeed = m.muscles.getLengtheningSpeed(s, i);
    ms.passiveForce = m.muscles.getPassiveForce(s, i);
    ms.maxContractileForce = m.muscles.getMaxContractileForce(s, i);
    if (dynamics) {
        ms.contractileForce = m.muscles.getContractileForce(s, i);
        ms.stress = m.muscles.getStress(s, i);
        ms.targetLoad = m.muscles.getTargetLoad(s, i);
        ms.fatigue = m.muscles.getFatigueState(s, i);
    } else {
        ms.fatigue = m.muscles.getCommittedFatigueState(s, i);
    }
    return ms;
}

Sample SimbodyFormulation::setDrivenState(double t) {
    placeDriven(t);
    Sample out;
    out.time = t;
    layoutQU(*id_, idState_, out.q, out.u);
    for (int i = 0; i < id_->muscles.getNumMuscles(); ++i)
        out.muscles.push_back(muscleSample(*id_, idState_, i, false));
    out.constraintError = id_->closureError(idState_);
    return out;
}

Vec3 SimbodyFormulation::calcPointLocation(int body, const Vec3& p_B) const {
    return fromVec3(cur_->body(body).findStationLocationInGround(*curState_, cur_->station(body, toVec3(p_B))));
}

Vec3 SimbodyFormulation::calcPointVelocity(int body, const Vec3& p_B) const {
    return fromVec3(cur_->body(body).findStationVelocityInGround(*curState_, cur_->station(body, toVec3(p_B))));
}

double SimbodyFormulation::calcMuscleLength(int muscle) const {
    return cur_->muscles.getPathLength(*curState_, muscle);
}

double SimbodyFormulation::calcMuscleLengtheningSpeed(int muscle) const {
    return cur_->muscles.getLengtheningSpeed(*curState_, muscle);
}

double SimbodyFormulation::calcMomentArm(int muscle, int coordinate) const {
    if (coordinate < 0 || coordinate >= int(layout_.size()))
        throw std::runtime_error("calcMomentArm: coordinate index out of range");
    const CoordinateMap& c = cur_->coordinates[coordinate];
    if (c.closure)
        throw std::runtime_error("calcMomentArm: '" + layout_[coordinate].label +
                                 "' is a coordinate of a closure joint (moment arms are defined "
                                 "for tree coordinates)");
    return cur_->muscles.calcMomentArm(*curState_, muscle, cur_->matter.getMobilizedBody(c.mobod),
                                       SimTK::MobilizerUIndex(c.coordinate));
}

Sample SimbodyFormulation::fdaSample(const SimTK::State& st) const {
    const SimbodyModel& m = *fda_;
    Sample s;
    s.time = st.getTime();
    layoutQU(m, st, s.q, s.u);
    for (int i = 0; i < m.muscles.getNumMuscles(); ++i) s.muscles.push_back(muscleSample(m, st, i, true));
    s.energy = m.system.calcEnergy(st);
    s.constraintError = m.closureError(st);
    return s;
}

void SimbodyFormulation::simulate(const SimulationOptions& options,
                                  const std::function<bool(const Sample&)>& observer) {
    if (!(options.duration > 0) || !(options.outputInterval > 0))
        throw std::runtime_error("simulate: duration and outputInterval must be positive");
    SimbodyModel& m = *fda_;
    fdaState_ = m.state;  // the description's initial angles and rates, loop assembled
    m.system.realize(fdaState_, SimTK::Stage::Instance);
    const double t0 = fdaState_.getTime();
    const int n = int(std::floor(options.duration / options.outputInterval + 1e-9));
    cur_ = fda_.get();
    // Runge-Kutta-Fehlberg 5(4), like the natural formulation's Dormand-Prince 5(4): on the
    // elbow's 10 s swing it takes a third of Merson's 4(3) steps at the same accuracy setting
    // (4396 against 12382 at 1e-8), half the realizations. Merson's error estimate is the more
    // pessimistic: at equal setting its answer is ~10x closer to a 100x tighter run (first
    // second, 1e-8: 7.8e-7 against 9.4e-6 rad), i.e. RKF at 1e-8 answers like Merson at 1e-7.
    // Every step ends at or before the next output time, as under a TimeStepper.
    if (RkfStepper::canStep(fdaState_)) {
        // No constraints, no events: Simbody's RKF steps without its integrator's overhead
        // (RkfStepper.h); the observer sees the stepper's State.
        RkfStepper stepper(m.system, options.accuracy);
        stepper.initialize(fdaState_);
        for (int k = 0; k <= n; ++k) {
            const double tk = t0 + k * options.outputInterval;
            while (k > 0 && fdaState_.getTime() < tk) stepper.step(fdaState_, tk);
            curState_ = &fdaState_;
            if (!observer(fdaSample(fdaState_))) break;
        }
        m.system.realize(fdaState_, SimTK::Stage::Dynamics);
        curState_ = &fdaState_;
        return;
    }
    // With constraints: Simbody's integrator (projection onto the constraints, constraint
    // tolerance min(1e-6, accuracy)); the observer reads its own state (a State copy per sample
    // costs ~10 % of the run), the formulation keeps a copy of the last one.
    SimTK::RungeKuttaFeldbergIntegrator integ(m.system);
    integ.setAccuracy(options.accuracy);
    integ.setConstraintTolerance(std::min(1e-6, options.accuracy));
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(fdaState_);
    for (int k = 0; k <= n; ++k) {
        if (k > 0) ts.stepTo(t0 + k * options.outputInterval);
        const SimTK::State& st = integ.getState();
        m.system.realize(st, SimTK::Stage::Dynamics);
        curState_ = &st;
        if (!observer(fdaSample(st))) break;
    }
    fdaState_ = integ.getState();
    m.system.realize(fdaState_, SimTK::Stage::Dynamics);
    curState_ = &fdaState_;
}

InverseDynamicsSample SimbodyFormulation::calcInverseDynamics(double t, const std::vector<double>& activations) {
    requireFullyDriven("inverse dynamics");
    setDriversEnabled(true);
    placeDriven(t);
    SimbodyModel& m = *id_;
    SimTK::State& s = idState_;
    setMuscleInputs(m, s, activations, {});
    m.system.realize(s, SimTK::Stage::Acceleration);
    InverseDynamicsSample out;
    out.time = t;
    layoutQU(m, s, out.q, out.u);
    out.udot = layoutUDot(m, s);
    // docs/simbody-traps.md: the driver's effort on its coordinate is minus the prescribed-motion multiplier.
    for (SimTK::ConstraintIndex d : m.drivers)
        out.driverEfforts.push_back(-m.matter.getConstraint(d).getMultipliersAsVector(s)[0]);
    out.reactions = calcReactions(m, s);
    return out;
}

}  // namespace simbody
}  // namespace fsim::formulations
