// Static-optimization inverse dynamics in Simbody's joint space (paper Sec. 2.4-2.5 written with
// mobilities instead of natural coordinates; issue 6 "Simbody IDA").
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
// Unknowns x = [tau (driver order); a (muscle order)], |tau_d| <= eps for bounded drivers
// (Eq. 17), free otherwise, 0 <= a <= 1 (Eq. 18); cost sum w |a|^p from IdaOptions::cost.
// After a solved frame the muscles are set to the solved activations and the frame's fatigue
// state and the state is realised to Acceleration: the joint reactions are Simbody's (workless
// part of the mobilizer reactions, closure-constraint forces).

#include "ida/FatigueLoop.h"
#include "ida/StaticOptimizer.h"
#include "validation/simbody/SimbodyFormulation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsim::validation::simbody {

namespace {

struct FrameData {
    std::vector<double> q, u, udot;
    std::vector<double> length, speed, passive, maxForce;
    std::vector<FatigueState> fatigue;  // in effect during the frame
};

}  // namespace

IdaSummary SimbodyFormulation::runStaticOptimization(
    const IdaOptions& options, const std::function<bool(const IdaFrame&)>& observer) {
    requireFullyDriven("static optimization");
    if (!(options.frameRate > 0)) throw std::runtime_error("ida: frameRate must be positive");
    // In joint space a reaction is affine in x (it includes the inertial and gravity part); the
    // optimizer's group term has no offset, so the joint-load penalty is not offered here.
    if (!options.reactionPenalties.empty())
        throw std::runtime_error("reaction_penalty is supported by the natural formulation (the paper's method) only");
    SimbodyModel& m = *id_;
    SimTK::State& s = idState_;
    const int nd = int(m.drivers.size());
    const int nm = m.muscles.getNumMuscles();
    const int nu = s.getNU();
    const int n = nd + nm;

    // Independent equations: nu less the enabled closure equations.
    std::vector<int> closureRows;
    for (int i = 0; i < int(m.closure.size()); ++i)
        if (m.closure[i].enabled) closureRows.push_back(i);
    const int neq = nu - int(closureRows.size());
    if (neq <= 0) throw std::runtime_error("ida: the model has no equations of motion left");

    // Cost exponents and the weight of each activation per unit of its force scale.
    double p = 3.0;
    switch (options.cost) {
    case model::Cost::Sigma3: p = 3.0; break;
    case model::Cost::A2: p = 2.0; break;
    case model::Cost::A3: p = 3.0; break;
    case model::Cost::ForceP: p = options.costPower; break;
    }
    if (!(p >= 2.0))
        throw std::runtime_error("ida: the optimizer needs a cost exponent >= 2 (cost_power = " +
                                 std::to_string(p) + ")");

    std::vector<int> rows, cols;
    for (int i = 0; i < neq; ++i)
        for (int j = 0; j < n; ++j) {
            rows.push_back(i);
            cols.push_back(j);
        }
    std::vector<double> exponents(n, 2.0);
    for (int i = 0; i < nm; ++i) exponents[nd + i] = p;
    ida::ProblemStructure structure(n, neq, rows, cols, exponents);
    ida::SolverOptions so;
    so.tolerance = std::min(so.tolerance, options.solver.tolerance);
    so.maxIterations = options.solver.maxIterations;
    so.printLevel = options.solver.printLevel;
    if (options.referenceSolver) {  // the benchmarks' baseline: one cold Ipopt solve per frame
        so.warmStart = false;
        so.activeSetFastPath = false;
        // The KKT polish stays on: where sum sigma^3 is degenerate at a = 0, Ipopt alone leaves
        // unneeded muscles at ~mu^(1/3) (1e-4..1e-3 in arm6); the polish makes the answer exact
        // at the cost of one small Newton solve, still one cold Ipopt solve per frame.
        so.polish = true;
    }
    so.injectIterationLimitAtSolve = options.injectSolverFailureAtFrame;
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

    FrameData fd;
    SimTK::Vector R0, udot;
    std::vector<std::vector<double>> N;   // null-space basis of the closure rows (rows of N^T)
    std::vector<std::vector<double>> r(nm, std::vector<double>(nu, 0.0));  // moment arms per u

    auto builder = [&](int, double t, const std::vector<double>& RC, ida::FrameProblem& f) {
        placeDriven(t);
        fd.fatigue = loop.states();
        setMuscleInputs(m, s, {}, fd.fatigue);
        m.system.realize(s, SimTK::Stage::Acceleration);
        udot = s.getUDot();
        m.matter.calcResidualForce(s, m.system.getMobilityForces(s, SimTK::Stage::Dynamics),
                                   m.system.getRigidBodyForces(s, SimTK::Stage::Dynamics), udot,
                                   SimTK::Vector(), R0);
        layoutQU(m, s, fd.q, fd.u);
        fd.udot = layoutUDot(m, s);
        fd.length.resize(nm);
        fd.speed.resize(nm);
        fd.passive.resize(nm);
        fd.maxForce.resize(nm);
        for (int i = 0; i < nm; ++i) {
            fd.length[i] = m.muscles.getPathLength(s, i);
            fd.speed[i] = m.muscles.getLengtheningSpeed(s, i);
            fd.passive[i] = m.muscles.getPassiveForce(s, i);
            fd.maxForce[i] = m.muscles.getMaxContractileForce(s, i);
            for (const CoordinateMap& c : m.coordinates)
                if (!c.closure)
                    r[i][c.uIndex] = m.muscles.calcMomentArm(s, i, m.matter.getMobilizedBody(c.mobod),
                                                             SimTK::MobilizerUIndex(c.coordinate));
        }
        // Rows: the identity on a tree, else an orthonormal basis of the null space of G.
        N.clear();
        if (closureRows.empty()) {
            for (int i = 0; i < nu; ++i) {
                std::vector<double> e(nu, 0.0);
                e[i] = 1.0;
                N.push_back(e);
            }
        } else {
            std::vector<std::vector<double>> G;
            for (int ci : closureRows) {
                const SimTK::Matrix P =
                    m.matter.getConstraint(m.closure[ci].constraint).calcPositionConstraintMatrixP(s);
                std::vector<double> row(nu);
                for (int k = 0; k < nu; ++k) row[k] = P(0, k);
                G.push_back(row);
            }
            std::vector<std::vector<double>> V = orthonormalBasis(G, 1e-9, nullptr);
            const size_t rank = V.size();
            for (int i = 0; i < nu; ++i) {
                std::vector<double> e(nu, 0.0);
                e[i] = 1.0;
                V.push_back(e);
            }
            std::vector<int> keep;
            const auto B = orthonormalBasis(V, 1e-9, &keep);
            for (size_t b = 0; b < B.size(); ++b)
                if (b >= rank) N.push_back(B[b]);
            if (int(N.size()) != neq)
                throw std::runtime_error("ida: the closure constraints changed rank along the motion");
        }
        int nz = 0;
        for (int i = 0; i < neq; ++i) {
            double b = 0;
            for (int k = 0; k < nu; ++k) b += N[i][k] * R0[k];
            f.rhs[i] = b;
            for (int d = 0; d < nd; ++d)
                f.jacobianValues[nz++] = N[i][m.coordinates[m.driverCoordinate[d]].uIndex];
            for (int j = 0; j < nm; ++j) {
                double v = 0;
                for (int k = 0; k < nu; ++k) v += N[i][k] * r[j][k];
                f.jacobianValues[nz++] = v * RC[j] * fd.maxForce[j];
            }
        }
        for (int d = 0; d < nd; ++d) {
            const model::Driver& D = desc_.drivers[d];
            f.lower[d] = D.boundedEffort ? -D.eps : -ida::kInf;
            f.upper[d] = D.boundedEffort ? D.eps : ida::kInf;
            f.weights[d] = 0.0;
        }
        for (int j = 0; j < nm; ++j) {
            f.lower[nd + j] = 0.0;
            f.upper[nd + j] = 1.0;
            const double scale = RC[j] * fd.maxForce[j];
            double w = 1.0;
            switch (options.cost) {
            case model::Cost::Sigma3: w = std::pow(scale / pcsa[j], 3); break;
            case model::Cost::A2:
            case model::Cost::A3: w = 1.0; break;
            case model::Cost::ForceP: w = std::pow(scale / F0[j], p); break;
            }
            f.weights[nd + j] = w;
        }
    };

    IdaSummary summary;
    bool stoppedByUser = false;
    auto loopObserver = [&](int k, double t, const ida::FrameResult& res,
                            const std::vector<FatigueState>&) {
        IdaFrame fr;
        fr.index = k;
        fr.time = t;
        fr.q = fd.q;
        fr.u = fd.u;
        fr.udot = fd.udot;
        fr.status = res.status == ida::FrameStatus::Solved       ? "solved"
                    : res.status == ida::FrameStatus::Infeasible ? "infeasible"
                                                                 : "failed";
        fr.solverStatus = res.ipoptStatus;
        fr.iterations = res.iterations;
        fr.objective = res.objective;
        std::vector<double> a(nm);
        for (int d = 0; d < nd; ++d) fr.driverEfforts.push_back(res.x[d]);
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
            ms.stress = ms.contractileForce / pcsa[j];
            ms.targetLoad = a[j] * RC;
            ms.fatigue = fd.fatigue[j];
            fr.muscles.push_back(ms);
        }
        if (res.status == ida::FrameStatus::Solved) {
            setMuscleInputs(m, s, a, fd.fatigue);
            m.system.realize(s, SimTK::Stage::Acceleration);
            fr.reactions = calcReactions(m, s);
        } else {
            fr.reactions.assign(desc_.joints.size(), JointReaction());
        }
        const bool go = observer ? observer(fr) : true;
        if (!go) stoppedByUser = true;
        return go;
    };

    const ida::FatigueLoop::Summary S =
        loop.run(options.startTime, dt, numFrames, builder, loopObserver, true);
    summary.frames = S.framesRun;
    summary.lastFeasibleTime = S.lastSolvedTime;
    summary.finalStates = loop.states();
    std::ostringstream os;
    if (S.lastStatus == ida::FrameStatus::Infeasible) {
        summary.status = "infeasible";
        summary.enduranceTime = S.enduranceTime;
        os << "frame " << S.firstInfeasibleFrame << " (t = " << S.enduranceTime
           << " s) infeasible: the muscles cannot produce the prescribed motion within their "
              "residual capacity and the drivers' bounds";
    } else if (S.lastStatus == ida::FrameStatus::Failed) {
        summary.status = "failed";
        os << "frame " << (S.framesRun - 1) << " (t = " << options.startTime + (S.framesRun - 1) * dt
           << " s): solver failed (" << S.lastIpoptStatus << ")";
    } else {
        summary.status = "completed";
        if (stoppedByUser)
            os << "stopped by the observer after " << S.framesRun << " frames";
        else if (options.untilFailure)
            os << "no infeasible frame up to maxTime = " << options.maxTime << " s";
        else
            os << S.framesRun << " frames solved";
    }
    summary.reason = os.str();
    return summary;
}

}  // namespace fsim::validation::simbody
