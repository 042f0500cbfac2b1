// The paper's static-optimization IDA in natural coordinates (Sec. 2.4-2.5, Eq. 14-22):
//   x = [lambda; a],  [Phi_q^T  -chi^T RC] x = g_ext + g_PE - M q''          (Eq. 15, 22)
//   |lambda_d| <= eps on bounded drivers (Eq. 17), 0 <= a <= 1 (Eq. 18), other lambda free (Eq. 19)
//   cost: sigma3 sum (a RC F^_CE / PCSA)^3 (Eq. 20), a2, a3, force_p sum (a RC F^_CE / F0)^p;
//   multipliers weight 0 (exponent 2).
// On a fully driven tree without reaction penalties the rows are multiplied by R^T (the velocity
// transformation), which leaves only the drivers' multipliers (IdaProblem.h, joint-space form);
// the reactions are then recovered per frame. Bounds and costs are the same in both forms.
// A driver row is Phi = sin(angle - theta(t)) (natural_coords/Model.h): at the solution
// dPhi/d(angle) = 1, so its multiplier is in N m and the driver effort is -lambda exactly; eps
// bounds lambda directly, no scale conversion.
// Coordinate actuators (IdaActuators.h): x gains u after a; actuator k's column is its
// coordinate's driver-row gradient times -F_opt (the effort F_opt u acts as -lambda of that row).
// Joint-load penalties (IdaOptions::reactionPenalties, the paper's conclusion): one quadratic
// group W |F|^2 per penalised joint, see penaltyGroups(); they keep the full form.
#include "formulations/CostWeight.h"
#include "formulations/IdaActuators.h"
#include "formulations/IdaSolverOptions.h"
#include "formulations/IdaSummary.h"
#include "formulations/natural/IdaProblem.h"
#include "formulations/natural/NaturalFormulation.h"

#include "ida/FatigueLoop.h"
#include "natural_coords/Constraints.h"
#include "natural_coords/Forces.h"
#include "natural_coords/InverseDynamics.h"
#include "natural_coords/JointSpace.h"
#include "natural_coords/Kinematics.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace fsim::formulations::natural {

namespace {

constexpr double kDrivenRegularization = 1e-11;

/// One ida::QuadraticGroup per penalised joint, with ||R lambda_J||^2 = |F|^2 exactly, F the
/// reaction force on the description's child (natural_coords computeReactions: the first three
/// components of Q = -sum over the joint's rows of (dPhi_r/dq_child)^T lambda_r). Of a joint's
/// rows only the PointComponent rows o_P - o_C involve the child's origin r_C (Dot rows hold unit
/// vectors only), each with dPhi/dr_C = -e_k when the child is the row's body B (+e_k as body A).
/// So F_k = +-lambda of the component-k row: R is a constant signed identity on those three
/// multipliers, valid in every configuration (the multipliers of o_P = o_C, written in ground
/// axes, are the force components themselves). No per-frame map is needed.
std::vector<ida::QuadraticGroup> penaltyGroups(const model::ModelDescription& desc, const BuildResult& built,
                                               const std::vector<model::ReactionPenalty>& penalties) {
    std::vector<ida::QuadraticGroup> groups;
    const nc::Model& M = built.model;
    for (const model::ReactionPenalty& pen : penalties) {
        if (pen.jointIndex < 0 || pen.jointIndex >= static_cast<int>(desc.joints.size()))
            throw std::runtime_error("natural formulation: reaction_penalty names joint index " +
                                     std::to_string(pen.jointIndex) + " ('" + pen.joint +
                                     "'), which the model does not have");
        const std::string& name = desc.joints[static_cast<std::size_t>(pen.jointIndex)].name;
        if (!(pen.weight >= 0) || !std::isfinite(pen.weight))
            throw std::runtime_error("natural formulation: reaction_penalty weight of joint '" + name +
                                     "' must be finite and >= 0, got " + std::to_string(pen.weight));
        for (const ida::QuadraticGroup& g : groups)
            if (g.name == name + " reaction")
                throw std::runtime_error("natural formulation: joint '" + name + "' is penalised twice");
        const nc::Joint& J =
            M.joints()[static_cast<std::size_t>(built.reactionJoint[static_cast<std::size_t>(pen.jointIndex)])];
        ida::QuadraticGroup g;
        g.name = name + " reaction";
        g.variables.assign(3, -1);
        g.map.assign(9, 0.0);
        g.rows = 3;
        for (int r = J.firstRow; r < J.firstRow + J.numRows; ++r) {
            const nc::ConstraintRow& row = M.rows()[static_cast<std::size_t>(r)];
            if (row.kind != nc::ConstraintRow::Kind::PointComponent) continue;
            const double sign = row.bodyB == J.child ? 1.0 : row.bodyA == J.child ? -1.0 : 0.0;
            const int k = row.component;
            if (sign == 0.0 || k < 0 || k > 2 || g.variables[static_cast<std::size_t>(k)] != -1)
                throw std::logic_error("natural formulation: unexpected point rows of joint '" + name + "'");
            g.variables[static_cast<std::size_t>(k)] = r;
            g.map[static_cast<std::size_t>(4 * k)] = sign;
        }
        for (int v : g.variables)
            if (v < 0)
                throw std::runtime_error("natural formulation: joint '" + name +
                                         "' has no shared-point rows, so its reaction force cannot be penalised");
        groups.push_back(std::move(g));
    }
    return groups;
}

}  // namespace

IdaSummary NaturalFormulation::runStaticOptimization(const IdaOptions& opt,
                                                     const std::function<bool(const IdaFrame&)>& observer) {
    requireFullyDriven();
    if (!(opt.frameRate > 0)) throw std::runtime_error("natural formulation: IDA frame rate must be > 0");
    if (opt.cost == model::Cost::ForceP && !(opt.costPower >= 2))
        throw std::runtime_error(
            "natural formulation: force_p cost needs p >= 2 (the optimizer needs a C2 "
            "cost), got p = " +
            std::to_string(opt.costPower));
    const BuildResult driven = buildDriven({});
    const nc::Model& M = driven.model;
    nc::Data d(M);
    const int nm = d.nm;

    // Coordinate actuators: the nc driver of each one's coordinate.
    const IdaActuators actuators(desc_, opt);
    const int na = actuators.size();
    std::vector<ActuatorColumn> actuatorColumns(static_cast<std::size_t>(na));
    for (int a = 0; a < na; ++a) {
        const IdaActuators::Column& c = actuators.columns()[static_cast<std::size_t>(a)];
        for (std::size_t k = 0; k < desc_.drivers.size(); ++k)
            if (desc_.drivers[k].jointIndex == c.joint && desc_.drivers[k].coordinate == c.coordinate)
                actuatorColumns[static_cast<std::size_t>(a)].driver = driven.driverIndex[k];
        if (actuatorColumns[static_cast<std::size_t>(a)].driver < 0)
            throw std::runtime_error("natural formulation: actuator '" + c.name + "' acts on an undriven coordinate");
        actuatorColumns[static_cast<std::size_t>(a)].optimalForce = c.optimalForce;
    }
    // The joint-space form where it exists and no reaction multiplier carries a cost (IdaProblem.h).
    const bool jointSpace =
        opt.eliminateReactions && opt.reactionPenalties.empty() && nc::JointSpace::unsupportedReason(M).empty();
    const std::unique_ptr<IdaProblem> problem =
        jointSpace ? makeJointSpaceProblem(M, d, actuatorColumns) : makeFullProblem(M, d, actuatorColumns);
    const int nx = problem->numVariables(), firstActuator = problem->firstActuator();
    std::vector<double> exponents(static_cast<std::size_t>(nx), 2.0);
    const double pExp = activationCostExponent(opt);
    if (!(pExp >= 2))
        throw std::runtime_error("natural formulation: the activation exponent must be >= 2, got " +
                                 std::to_string(pExp));
    // OpenSim's conventions leave the passive fibre force (gPE) out of the equations of motion.
    const bool noPassive = opt.opensimStaticOptimization;
    for (int k = 0; k < nm; ++k) exponents[static_cast<std::size_t>(problem->activationVariable(k))] = pExp;
    actuators.setExponents(exponents, firstActuator);
    ida::ProblemStructure structure(nx, problem->numEqualities(), problem->jacobianRows(), problem->jacobianCols(),
                                    exponents, penaltyGroups(desc_, driven, opt.reactionPenalties));
    const ida::SolverOptions so = makeSolverOptions(opt);
    ida::StaticOptimizer optimizer(structure, so);

    std::vector<int> actVars;
    std::vector<FatigueModel> models;
    for (int k = 0; k < nm; ++k) {
        actVars.push_back(problem->activationVariable(k));
        models.emplace_back(desc_.muscles[static_cast<std::size_t>(k)].fatigue,
                            desc_.muscles[static_cast<std::size_t>(k)].parameters.name);
    }
    ida::FatigueLoop loop(optimizer, actVars, models);
    std::vector<FatigueState> init;
    for (const model::Muscle& mu : desc_.muscles) init.push_back(mu.initialState);
    loop.setStates(init);

    // Constant bounds and the driver rows.
    ida::FrameProblem& P = loop.problem();
    std::vector<int> boundedRow(desc_.drivers.size(), -1);
    for (std::size_t k = 0; k < desc_.drivers.size(); ++k) {
        const int row = problem->driverVariable(driven.driverIndex[k]);
        if (actuators.boundedDriver(desc_.drivers[k])) {
            P.lower[static_cast<std::size_t>(row)] = -desc_.drivers[k].eps;
            P.upper[static_cast<std::size_t>(row)] = desc_.drivers[k].eps;
            boundedRow[k] = row;
        }
    }
    for (int k = 0; k < nm; ++k) {
        const auto v = static_cast<std::size_t>(problem->activationVariable(k));
        P.lower[v] = activationLower(opt, desc_.muscles[static_cast<std::size_t>(k)]);
        P.upper[v] = activationUpper(opt, desc_.muscles[static_cast<std::size_t>(k)]);
    }
    actuators.setBounds(P.lower.data(), P.upper.data(), P.weights.data(), firstActuator);
    for (std::size_t g = 0; g < opt.reactionPenalties.size(); ++g) P.groupWeights[g] = opt.reactionPenalties[g].weight;

    const double dt = 1.0 / opt.frameRate;
    const double t0 = opt.startTime;
    long frames = opt.untilFailure
                      ? static_cast<long>(std::floor(opt.maxTime * opt.frameRate + 1e-9)) + 1
                      : static_cast<long>(std::floor((opt.endTime - opt.startTime) * opt.frameRate + 1e-9)) + 1;
    frames = std::max(frames, 1L);
    if (frames > 2000000000L) throw std::runtime_error("natural formulation: too many IDA frames");

    std::vector<FatigueState> frameStates = init;  // in effect during the current frame
    std::vector<double> fhat(static_cast<std::size_t>(nm), 0.0);
    bool first = true;
    nc::KinematicsOptions drivenKinematics;  // fully driven: q is unique, see KinematicsOptions
    drivenKinematics.correctionSteps = 1;
    // Fully driven: Phi_q has full column rank, so the minimum-norm solves may use a smaller
    // Tikhonov shift (Data.h); each refinement step then gains ~1e-5 instead of ~1e-2 on a
    // 64-link chain (velocities and accelerations 6 -> 3 steps), same converged q', q''.
    d.minNormRegularization = kDrivenRegularization;
    d.minNormReuse = true;  // fully driven: see Data::minNormReuse

    std::vector<double> frameRC(static_cast<std::size_t>(nm), 1.0);  // RC of the frame last built
    auto builder = [&](int, double t, const std::vector<double>& RC, ida::FrameProblem& f) {
        frameStates = loop.states();
        frameRC = RC;
        if (first) {
            solveDriven(driven, d, t);
            nc::evaluateConstraints(M, d);
            first = false;
        } else {
            nc::predictState(d, t);
            // Ends with solveAccelerations, which evaluates the constraints at the final (q, q').
            nc::solveKinematics(M, d, t, drivenKinematics);
        }
        nc::computeForces(M, d);
        nc::multiplyMass(M, d.qdd, d.Mqdd);
        problem->fill(d, RC, noPassive, f);
        for (int k = 0; k < nm; ++k) {
            const HillMuscle& hm = M.muscles()[static_cast<std::size_t>(k)].physics;
            const double F = d.muscleState[static_cast<std::size_t>(k)].maxContractileForce;
            fhat[static_cast<std::size_t>(k)] = F;
            f.weights[static_cast<std::size_t>(problem->activationVariable(k))] = activationCostWeight(
                opt, RC[static_cast<std::size_t>(k)] * F, hm.getPCSA(), hm.getParameters().maxIsometricForce);
        }
    };

    auto frameObserver = [&](int k, double t, const ida::FrameResult& res, const std::vector<FatigueState>&) {
        IdaFrame fr;
        fr.index = k;
        fr.time = t;
        readDriven(d, fr.q, fr.u, fr.udot);
        qRef_ = fr.q;
        problem->calcReactions(d, res.x, frameRC, noPassive);
        for (int j = 0; j < nm; ++j) {
            const double a = std::clamp(res.x[static_cast<std::size_t>(problem->activationVariable(j))], 0.0, 1.0);
            fr.muscles.push_back(muscleSample(d, j, a, frameStates[static_cast<std::size_t>(j)]));
            fr.muscles.back().force =
                fr.muscles.back().contractileForce + (noPassive ? 0.0 : fr.muscles.back().passiveForce);
        }
        for (std::size_t q = 0; q < desc_.drivers.size(); ++q)
            fr.driverEfforts.push_back(
                -res.x[static_cast<std::size_t>(problem->driverVariable(driven.driverIndex[q]))]);
        actuators.appendSamples(res.x.data(), firstActuator, fr);
        reactions(driven, d, fr.reactions);
        fr.status = res.status;
        fr.solverStatus = res.ipoptStatus;
        fr.iterations = res.iterations;
        fr.objective = res.objective;
        return observer ? observer(fr) : true;
    };

    const ida::FatigueLoop::Summary s =
        opt.frameTimes.empty()
            ? loop.run(t0, dt, static_cast<int>(frames), builder, frameObserver, /*stopOnInfeasible=*/true)
            : loop.run(opt.frameTimes, builder, frameObserver, /*stopOnInfeasible=*/true);
    std::vector<std::string> names;
    for (const model::Muscle& mu : desc_.muscles) names.push_back(mu.parameters.name);
    IdaSummary summary = makeIdaSummary(opt, s, names, loop.states());
    // Leave the formulation placed at the last frame.
    data_->t = d.t;
    data_->q = d.q.head(data_->n);
    data_->qd = d.qd.head(data_->n);
    data_->qdd = d.qdd.head(data_->n);
    return summary;
}

}  // namespace fsim::formulations::natural
