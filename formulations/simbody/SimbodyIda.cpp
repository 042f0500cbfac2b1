// Static-optimization inverse dynamics in Simbody's joint space (paper Sec. 2.4-2.5 written with
// mobilities instead of natural coordinates).
//
// Per frame t_k, on the motion the drivers prescribe (q, u, udot; loops assembled):
//
//   sum_d e_d tau_d + sum_m r_m RC_m F^_m a_m = R0,    R0 = M udot + c - f_applied(a = 0)
//
// R0 is Simbody's calcResidualForce with the realised udot, no multipliers and the applied forces
// of gravity, point loads and the muscles' passive forces (activations 0); r_m is the plugin's
// moment arm (generalised force per unit tension), e_d the unit vector of the driven mobility.
// With closure constraints G u = 0 (enabled equations only) the rows are premultiplied by an
// orthonormal basis N^T of the null space of G, which removes the closure multipliers exactly.
//
// Cost per frame on a tree (O(N) on a chain): r_m only over the mobilities
// on the tree paths between the muscle's path-point bodies (IdaMomentArms.h), A declared sparse
// ((u, m) where m spans u, (u, d) on d's own mobility), udot from the drivers when every
// mobility is driven once (no constrained acceleration solve, which is dense in the drivers:
// neither for R0 nor for the reactions, IdaReactions.h), and no allocation in the builder. With
// closure constraints N^T mixes the rows: A stays dense.
// Unknowns x = [tau (driver order); a (muscle order); u (actuator order)], |tau_d| <= eps for bounded drivers
// (Eq. 17), free otherwise, 0 <= a <= 1 (Eq. 18); cost sum w |a|^p from IdaOptions::cost. A
// coordinate actuator's u enters its coordinate's mobility row as F_opt u (IdaActuators.h).
// After a solved frame the muscles are set to the solved activations and the frame's fatigue
// state and the state is realised to Acceleration: the joint reactions are Simbody's (workless
// part of the mobilizer reactions, closure-constraint forces).

#include "formulations/CostWeight.h"
#include "formulations/IdaActuators.h"
#include "formulations/IdaSolverOptions.h"
#include "formulations/IdaSummary.h"
#include "formulations/simbody/IdaMomentArms.h"
#include "formulations/simbody/IdaReactions.h"
#include "formulations/simbody/SimbodyFormulation.h"
#include "ida/FatigueLoop.h"
#include "ida/StaticOptimizer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

namespace fsim::formulations::simbody {

namespace {

// Runs `f` when the scope ends, also by an exception.
class AtScopeExit {
public:
    explicit AtScopeExit(std::function<void()> f) : f_(std::move(f)) {}
    ~AtScopeExit() { f_(); }
    AtScopeExit(const AtScopeExit&) = delete;
    AtScopeExit& operator=(const AtScopeExit&) = delete;

private:
    std::function<void()> f_;
};

struct FrameData {
    std::vector<double> q, u, udot;
    std::vector<double> length, speed, passive, maxForce;
    std::vector<FatigueState> fatigue;  // in effect during the frame
};

}  // namespace

IdaSummary SimbodyFormulation::runStaticOptimization(const IdaOptions& options,
                                                     const std::function<bool(const IdaFrame&)>& observer) {
    requireFullyDriven("static optimization");
    if (!(options.frameRate > 0)) throw std::runtime_error("ida: frameRate must be positive");
    // In joint space a reaction is affine in x (it includes the inertial and gravity part); the
    // optimizer's group term has no offset, so the joint-load penalty is not offered here.
    if (!options.reactionPenalties.empty())
        throw NotSupported("reaction_penalty is supported by the natural formulation (the paper's method) only");
    SimbodyModel& m = *id_;
    SimTK::State& s = idState_;
    const int nd = int(m.drivers.size());
    const int nm = m.muscles.getNumMuscles();
    const int nu = s.getNU();
    const IdaActuators actuators(desc_, options);
    const int na = actuators.size(), firstActuator = nd + nm;
    const int n = nd + nm + na;

    // Independent equations: nu less the enabled closure equations.
    std::vector<int> closureRows;
    for (int i = 0; i < int(m.closure.size()); ++i)
        if (m.closure[i].enabled) closureRows.push_back(i);
    const int neq = nu - int(closureRows.size());
    if (neq <= 0) throw std::runtime_error("ida: the model has no equations of motion left");

    // Cost exponents and the weight of each activation per unit of its force scale.
    const double p = activationCostExponent(options);
    if (!(p >= 2.0))
        throw std::runtime_error("ida: the optimizer needs a cost exponent >= 2 (cost_power = " + std::to_string(p) +
                                 ")");
    // OpenSim's conventions leave the passive fibre force out: R0 (which includes it, the muscles
    // at activation 0) gets r F_PE back.
    const bool noPassive = options.opensimStaticOptimization;

    // Moment arms over only the mobilities each muscle spans (IdaMomentArms.h).
    IdaMomentArms arms(m, s);
    std::vector<int> driverU(nd);
    for (int d = 0; d < nd; ++d) driverU[d] = m.coordinates[m.driverCoordinate[d]].uIndex;
    std::vector<char> boundedDriver(nd);
    for (int d = 0; d < nd; ++d) boundedDriver[d] = actuators.boundedDriver(desc_.drivers[d]);
    std::vector<int> actuatorU(na);
    for (int k = 0; k < na; ++k) {
        actuatorU[k] = m.coordinates[actuators.columns()[k].layoutIndex].uIndex;
        if (actuatorU[k] < 0)
            throw NotSupported("ida: actuator '" + actuators.columns()[k].name +
                               "' acts on a coordinate that is not a mobility (a closure joint's)");
    }

    // The pattern of A, row by row. On a tree the rows are the mobilities themselves: (u, muscle
    // j) only where j spans u, (u, driver d) only on d's own mobility. With closure constraints
    // the rows N^T mix the mobilities: dense (small).
    const bool tree = closureRows.empty();
    // No loops and every mobility driven exactly once: the motion fixes udot.
    bool prescribedUDot = m.closure.empty();
    {
        std::vector<int> drivenTimes(nu, 0);
        for (int d = 0; d < nd; ++d) ++drivenTimes[driverU[d]];
        for (int i = 0; i < nu; ++i) prescribedUDot = prescribedUDot && drivenTimes[i] == 1;
    }
    // While every mobility is driven once (no loops) a frame needs neither the drivers'
    // multipliers nor their position and velocity errors (placeDriven sets q and u from the
    // drivers exactly, udot comes from them too): their PrescribedMotion constraints are disabled
    // for the run, so that realizing Position and Velocity does not evaluate 2 x (number of
    // drivers) constraint errors per frame. Enabled again (the state realized to Velocity, as
    // placeDriven leaves it) when the run ends or throws.
    if (prescribedUDot) setDriversEnabled(false);
    const AtScopeExit enableDrivers([&]() {
        if (!driversDisabled_) return;
        setDriversEnabled(true);
        try {
            m.system.realize(s, SimTK::Stage::Velocity);
        } catch (...) {  // the next placeDriven realizes again
        }
    });
    std::vector<int> rows, cols;
    std::vector<int> driverSlot(nd, -1);           // tree: A-value index of (driverU[d], d)
    std::vector<std::vector<int>> muscleSlot(nm);  // tree: parallel to arms.spannedU(j)
    std::vector<int> actuatorSlot(na, -1);         // tree: A-value index of (actuatorU[k], k)
    if (tree) {
        std::vector<std::vector<int>> rowDrivers(nu);
        std::vector<std::vector<std::pair<int, int>>> rowMuscles(nu);  // (muscle, local index)
        for (int d = 0; d < nd; ++d) rowDrivers[driverU[d]].push_back(d);
        for (int j = 0; j < nm; ++j) {
            const std::vector<int>& U = arms.spannedU(j);
            muscleSlot[j].assign(U.size(), -1);
            for (size_t l = 0; l < U.size(); ++l) rowMuscles[U[l]].emplace_back(j, int(l));
        }
        for (int i = 0; i < nu; ++i) {
            for (int d : rowDrivers[i]) {
                driverSlot[d] = int(rows.size());
                rows.push_back(i);
                cols.push_back(d);
            }
            for (const auto& jl : rowMuscles[i]) {
                muscleSlot[jl.first][jl.second] = int(rows.size());
                rows.push_back(i);
                cols.push_back(nd + jl.first);
            }
        }
        for (int k = 0; k < na; ++k) {
            actuatorSlot[k] = int(rows.size());
            rows.push_back(actuatorU[k]);
            cols.push_back(firstActuator + k);
        }
    } else {
        for (int i = 0; i < neq; ++i)
            for (int j = 0; j < n; ++j) {
                rows.push_back(i);
                cols.push_back(j);
            }
    }
    std::vector<double> exponents(n, 2.0);
    for (int i = 0; i < nm; ++i) exponents[nd + i] = p;
    actuators.setExponents(exponents, firstActuator);
    ida::ProblemStructure structure(n, neq, rows, cols, exponents);
    ida::SolverOptions so = makeSolverOptions(options);
    // This formulation has always run Ipopt at tol <= the optimizer's default 1e-9 (the
    // natural one uses the model's value, 1e-8 by default); kept, so results are unchanged.
    so.tolerance = std::min(ida::SolverOptions().tolerance, options.solver.tolerance);
    ida::StaticOptimizer optimizer(structure, so);

    std::vector<int> actIndex;
    std::vector<FatigueModel> models;
    std::vector<FatigueState> initial;
    for (int i = 0; i < nm; ++i) {
        actIndex.push_back(nd + i);
        models.push_back(m.muscles.getFatigueModel(i));
        initial.push_back(desc_.muscles[i].initialState);
    }
    ida::FatigueLoop loop(optimizer, actIndex, models);
    loop.setStates(initial);

    const double dt = 1.0 / options.frameRate;
    const double span = options.untilFailure ? options.maxTime : options.endTime - options.startTime;
    const int numFrames = std::max(1, int(std::floor(span * options.frameRate + 1e-9)) + 1);

    std::vector<double> pcsa(nm), F0(nm);
    for (int i = 0; i < nm; ++i) {
        pcsa[i] = m.muscles.getHillMuscle(i).getPCSA();
        F0[i] = desc_.muscles[i].parameters.maxIsometricForce;
    }

    // Everything the builder writes per frame is allocated here, once.
    FrameData fd;
    fd.length.resize(nm);
    fd.speed.resize(nm);
    fd.passive.resize(nm);
    fd.maxForce.resize(nm);
    fd.udot.assign(m.coordinates.size(), kNaN);
    SimTK::Vector R0(nu), udot(nu);
    const SimTK::Vector noMultipliers;
    const std::vector<double> noActivations;  // setMuscleInputs: every activation 0
    // Loops only: N^T (neq x nu, row-major), the closure rows G and the moment arms r (nm x nu,
    // row-major; zero outside the spanned mobilities).
    // The Gram-Schmidt buffers: G's span V, [V; identity] VI, its basis B, scratch.
    std::vector<double> Nt, r, G, V, VI, B, work;
    if (!tree) {
        const size_t nc = closureRows.size();
        Nt.assign(size_t(neq) * nu, 0.0);
        r.assign(size_t(nm) * nu, 0.0);
        G.assign(nc * nu, 0.0);
        V.assign(nc * nu, 0.0);
        VI.assign((nc + nu) * nu, 0.0);
        B.assign((nc + nu) * nu, 0.0);
        work.assign(nu, 0.0);
    }

    unsigned long zeroActivationsSet = muscleInputSets_ - 1;  // after the builder's last full set (none yet)
    auto builder = [&](int, double t, const std::vector<double>& RC, ida::FrameProblem& f) {
        placeDriven(t);
        fd.fatigue = loop.states();
        if (prescribedUDot && muscleInputSets_ == zeroActivationsSet) {
            // The activations are still the 0 set by this builder (treeJointReactions leaves
            // them, and nothing else called setMuscleInputs since): only the fatigue states change.
            for (int j = 0; j < nm; ++j) m.muscles.setFatigueState(s, j, fd.fatigue[j]);
        } else {
            setMuscleInputs(m, s, noActivations, fd.fatigue);
            zeroActivationsSet = muscleInputSets_;
        }
        if (prescribedUDot) {
            // Every mobility is driven: udot is the drivers' second derivative, and Simbody's
            // constrained acceleration solve (dense in the number of drivers) is not needed.
            m.system.realize(s, SimTK::Stage::Dynamics);
            for (int d = 0; d < nd; ++d) udot[driverU[d]] = desc_.drivers[d].angle.evaluate(t, 2);
        } else {
            m.system.realize(s, SimTK::Stage::Acceleration);
            udot = s.getUDot();
        }
        m.matter.calcResidualForce(s, m.system.getMobilityForces(s, SimTK::Stage::Dynamics),
                                   m.system.getRigidBodyForces(s, SimTK::Stage::Dynamics), udot, noMultipliers, R0);
        layoutQU(m, s, fd.q, fd.u);
        if (m.closure.empty()) {  // every coordinate is a mobility: no allocation
            for (size_t k = 0; k < m.coordinates.size(); ++k) fd.udot[k] = udot[m.coordinates[k].uIndex];
        } else {
            fd.udot = layoutUDot(m, s);
        }
        for (int i = 0; i < nm; ++i) {
            fd.length[i] = m.muscles.getPathLength(s, i);
            fd.speed[i] = m.muscles.getLengtheningSpeed(s, i);
            const MuscleForceState& fs = m.muscles.getForceState(s, i);  // one checked query for both
            fd.passive[i] = fs.passiveForce;
            fd.maxForce[i] = fs.maxContractileForce;
        }
        arms.update(s);
        if (tree) {
            // Rows: the identity.
            for (int i = 0; i < nu; ++i) f.rhs[i] = R0[i];
            for (int d = 0; d < nd; ++d) f.jacobianValues[driverSlot[d]] = 1.0;
            for (int k = 0; k < na; ++k) f.jacobianValues[actuatorSlot[k]] = actuators.columns()[k].optimalForce;
            for (int j = 0; j < nm; ++j) {
                const double* rj = arms.values(j);
                const std::vector<int>& slot = muscleSlot[j];
                for (size_t l = 0; l < slot.size(); ++l) f.jacobianValues[slot[l]] = rj[l] * RC[j] * fd.maxForce[j];
                if (noPassive) {
                    const std::vector<int>& U = arms.spannedU(j);
                    for (size_t l = 0; l < U.size(); ++l) f.rhs[U[l]] += rj[l] * fd.passive[j];
                }
            }
        } else {
            // Rows: an orthonormal basis of the null space of G.
            for (size_t c = 0; c < closureRows.size(); ++c) {
                const SimTK::Matrix P =
                    m.matter.getConstraint(m.closure[closureRows[c]].constraint).calcPositionConstraintMatrixP(s);
                for (int k = 0; k < nu; ++k) G[c * nu + k] = P(0, k);
            }
            // The span of G's rows, then that basis completed by the unit vectors: the vectors
            // after the first `rank` span the null space.
            const int nc = int(closureRows.size());
            const int rank = orthonormalBasisInto(G.data(), nc, nu, 1e-9, V.data(), work.data());
            std::copy(V.begin(), V.begin() + size_t(rank) * nu, VI.begin());
            std::fill(VI.begin() + size_t(rank) * nu, VI.end(), 0.0);
            for (int i = 0; i < nu; ++i) VI[size_t(rank + i) * nu + i] = 1.0;
            const int nb = orthonormalBasisInto(VI.data(), rank + nu, nu, 1e-9, B.data(), work.data());
            if (nb < rank || nb - rank != neq)
                throw std::runtime_error("ida: the closure constraints changed rank along the motion");
            std::copy(B.begin() + size_t(rank) * nu, B.begin() + size_t(rank + neq) * nu, Nt.begin());
            for (int j = 0; j < nm; ++j) {
                const std::vector<int>& U = arms.spannedU(j);
                for (size_t l = 0; l < U.size(); ++l) r[size_t(j) * nu + U[l]] = arms.values(j)[l];
            }
            int nz = 0;
            for (int i = 0; i < neq; ++i) {
                const double* Ni = &Nt[size_t(i) * nu];
                double b = 0;
                for (int k = 0; k < nu; ++k) b += Ni[k] * R0[k];
                for (int d = 0; d < nd; ++d) f.jacobianValues[nz++] = Ni[driverU[d]];
                for (int j = 0; j < nm; ++j) {
                    const double* rj = &r[size_t(j) * nu];
                    double v = 0;
                    for (int k = 0; k < nu; ++k) v += Ni[k] * rj[k];
                    f.jacobianValues[nz++] = v * RC[j] * fd.maxForce[j];
                    if (noPassive) b += v * fd.passive[j];
                }
                for (int k = 0; k < na; ++k)
                    f.jacobianValues[nz++] = Ni[actuatorU[k]] * actuators.columns()[k].optimalForce;
                f.rhs[i] = b;
            }
        }
        for (int d = 0; d < nd; ++d) {
            const model::Driver& D = desc_.drivers[d];
            f.lower[d] = boundedDriver[d] ? -D.eps : -ida::kInf;
            f.upper[d] = boundedDriver[d] ? D.eps : ida::kInf;
            f.weights[d] = 0.0;
        }
        for (int j = 0; j < nm; ++j) {
            f.lower[nd + j] = activationLower(options, desc_.muscles[j]);
            f.upper[nd + j] = activationUpper(options, desc_.muscles[j]);
            f.weights[nd + j] = activationCostWeight(options, RC[j] * fd.maxForce[j], pcsa[j], F0[j]);
        }
        actuators.setBounds(f.lower.data(), f.upper.data(), f.weights.data(), firstActuator);
    };

    // Joint reactions when every mobility is driven (no loops): the mobilizer reactions from
    // Newton-Euler with the motion's udot (IdaReactions.h, O(N)) instead of realizing the
    // driver constraints' dense multiplier solve; then as calcReactions (SimbodyFormulation.cpp,
    // tree joints): the reaction on the child at the child joint-frame origin, the workless part
    // (the components along the joint's rotation axes removed).
    //   The State stays as the builder left it (activations 0, realized to Dynamics): the applied
    // forces are the builder's passive ones plus each muscle's active tension a RC F^ along its
    // path (the plugin's addInPathForces), so the activations are never set and no second
    // Dynamics realization is needed per frame.
    TreeReactions treeReactions(m);
    SimTK::Vector_<SimTK::SpatialVec> atM, applied;
    SimTK::Vector mobilityScratch(nu, 0.0);  // moving points' share: not part of a reaction
    auto treeJointReactions = [&](const std::vector<MuscleSample>& active) {
        applied = m.system.getRigidBodyForces(s, SimTK::Stage::Dynamics);
        for (int j = 0; j < nm; ++j)
            if (active[j].contractileForce != 0.0)
                m.muscles.addInPathForces(s, j, active[j].contractileForce, applied, mobilityScratch);
        treeReactions.calc(s, udot, applied, atM);
        std::vector<JointReaction> out(desc_.joints.size());
        for (int j = 0; j < int(desc_.joints.size()); ++j) out[j] = treeJointReaction(m, s, j, atM);
        return out;
    };

    std::vector<double> solvedA(nm);
    auto loopObserver = [&](int k, double t, const ida::FrameResult& res, const std::vector<FatigueState>&) {
        IdaFrame fr;
        fr.index = k;
        fr.time = t;
        fr.q = fd.q;
        fr.u = fd.u;
        fr.udot = fd.udot;
        fr.status = res.status;
        fr.solverStatus = res.ipoptStatus;
        fr.iterations = res.iterations;
        fr.objective = res.objective;
        std::vector<double>& a = solvedA;
        for (int d = 0; d < nd; ++d) fr.driverEfforts.push_back(res.x[d]);
        actuators.appendSamples(res.x.data(), firstActuator, fr);
        for (int j = 0; j < nm; ++j) {
            a[j] = std::min(1.0, std::max(0.0, res.x[nd + j]));
            MuscleSample ms;
            const double RC = fd.fatigue[j].residualCapacity();
            ms.activation = a[j];
            ms.pathLength = fd.length[j];
            ms.lengtheningSpeed = fd.speed[j];
            ms.passiveForce = fd.passive[j];
            ms.maxContractileForce = fd.maxForce[j];
            ms.contractileForce = a[j] * RC * fd.maxForce[j];
            ms.force = ms.contractileForce + (noPassive ? 0.0 : fd.passive[j]);
            ms.stress = ms.contractileForce / pcsa[j];
            ms.targetLoad = a[j] * RC;
            ms.fatigue = fd.fatigue[j];
            fr.muscles.push_back(ms);
        }
        if (res.status == ida::FrameStatus::Solved) {
            if (prescribedUDot) {
                fr.reactions = treeJointReactions(fr.muscles);
            } else {
                setMuscleInputs(m, s, a, fd.fatigue);
                m.system.realize(s, SimTK::Stage::Acceleration);
                fr.reactions = calcReactions(m, s);
            }
        } else {
            fr.reactions.assign(desc_.joints.size(), JointReaction());
        }
        return observer ? observer(fr) : true;
    };

    const ida::FatigueLoop::Summary S = options.frameTimes.empty()
                                            ? loop.run(options.startTime, dt, numFrames, builder, loopObserver, true)
                                            : loop.run(options.frameTimes, builder, loopObserver, true);
    std::vector<std::string> names;
    for (const model::Muscle& mu : desc_.muscles) names.push_back(mu.parameters.name);
    return makeIdaSummary(options, S, names, loop.states());
}

}  // namespace fsim::formulations::simbody
