#include "natural_coords/InverseDynamics.h"

#include "natural_coords/Constraints.h"
#include "natural_coords/Forces.h"
#include "natural_coords/Kinematics.h"

#include <Eigen/Geometry>

#include <cmath>

namespace fsim::nc {

namespace {
inline Vec3 col(const Mat33& R, int c) { return {R[0][c], R[1][c], R[2][c]}; }
}  // namespace

void wrenchFromGeneralisedForce(const Data& D, int body, const double* Q, const Vec3d& point, Vec3d& force,
                                Vec3d& moment) {
    force = Eigen::Map<const Vec3d>(Q);
    const Vec3d rO = Eigen::Map<const Vec3d>(D.q.data() + 12 * body);
    Vec3d mO = Vec3d::Zero();
    for (int k = 0; k < 3; ++k)
        mO += Eigen::Map<const Vec3d>(D.q.data() + 12 * body + 3 + 3 * k).cross(Eigen::Map<const Vec3d>(Q + 3 + 3 * k));
    moment = mO + (rO - point).cross(force);
}

void computeReactions(const Model& model, Data& D) {
    const auto& joints = model.joints();
    double Q[12];
    for (std::size_t ji = 0; ji < joints.size(); ++ji) {
        const Joint& j = joints[ji];
        for (double& v : Q) v = 0.0;
        for (int r = j.firstRow; r < j.firstRow + j.numRows; ++r) {
            const double* g = rowGradient(D, r, j.child);
            if (!g) continue;
            for (int c = 0; c < 12; ++c) Q[c] -= g[c] * D.lambda[r];
        }
        JointReaction& R = D.jointReactions[ji];
        R.point = pointPosition(D, j.child, j.inChild.location);
        wrenchFromGeneralisedForce(D, j.child, Q, R.point, R.force, R.moment);
    }
    const auto& drivers = model.drivers();
    for (std::size_t di = 0; di < drivers.size(); ++di) {
        const Driver& d = drivers[di];
        DriverEffort& e = D.driverEfforts[di];
        e.torque = -D.lambda[d.row];
        e.axis = driverAxis(model, D, static_cast<int>(di));
    }
}

Vec3d driverAxis(const Model& model, const Data& D, int driver) {
    const Driver& d = model.drivers()[static_cast<std::size_t>(driver)];
    const Joint& j = model.joints()[static_cast<std::size_t>(d.joint)];
    if (j.type == JointType::Revolute) return direction(D, j.parent, col(j.axesInParent, 2));
    if (d.coordinate == 0) return direction(D, j.parent, col(j.axesInParent, 0));
    return direction(D, j.child, col(j.axesInChild, 1));
}

void inverseDynamics(const Model& model, Data& D) {
    evaluateConstraints(model, D);
    computeForces(model, D);
    multiplyMass(model, D.qdd, D.Mqdd);
    D.wn4 = D.g - D.Mqdd;  // r
    // y: (eps I + G) iterated to G y = r; lambda = Phi_q y.
    prepareMinimumNorm(D);
    D.wn5.setZero();  // y
    D.lambda.setZero();
    const double scale = 1.0 + D.wn4.lpNorm<Eigen::Infinity>();
    double prev = INFINITY;
    int k = 0;
    for (; k < 12; ++k) {
        applyJacobianTranspose(D, D.lambda, D.wn1);
        D.wn1 = D.wn4 - D.wn1;  // residual in force space
        const double res = D.wn1.lpNorm<Eigen::Infinity>();
        D.idaResidual = res;
        if (res <= 1e-14 * scale || res > 0.5 * prev) break;
        prev = res;
        D.minNormA.solve(D.wn1, D.wn2);
        D.wn5 += D.wn2;
        applyJacobian(D, D.wn5, D.lambda);
    }
    applyJacobianTranspose(D, D.lambda, D.wn1);
    D.idaResidual = (D.wn4 - D.wn1).lpNorm<Eigen::Infinity>();
    D.iterations = k;
    computeReactions(model, D);
}

FramePieces framePieces(const Model& model, Data& D) {
    evaluateConstraints(model, D);
    computeForces(model, D);
    multiplyMass(model, D.qdd, D.Mqdd);
    FramePieces p;
    p.PhiqT = assembleJacobian(D).transpose();
    p.chi = D.chi;
    p.gPE = D.gPE;
    p.Mqdd = D.Mqdd;
    p.gExt = D.gExt;
    for (const Driver& d : model.drivers()) p.driverRows.push_back(d.row);
    return p;
}

}  // namespace fsim::nc
