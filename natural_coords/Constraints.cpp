#include "natural_coords/Constraints.h"

#include <cmath>
#include <vector>

namespace fsim::nc {

namespace {

inline Vec3d E(const Vec3& v) { return {v[0], v[1], v[2]}; }

/// Global direction and its time derivative of a body-fixed direction d.
inline void dirAndRate(const Data& D, int body, const Vec3& d, Vec3d& v, Vec3d& vd) {
    if (body < 0) {
        v = E(d);
        vd.setZero();
        return;
    }
    const double* q = D.q.data() + 12 * body;
    const double* qd = D.qd.data() + 12 * body;
    v.setZero();
    vd.setZero();
    for (int i = 0; i < 3; ++i) {
        v += d[i] * Eigen::Map<const Vec3d>(q + 3 + 3 * i);
        vd += d[i] * Eigen::Map<const Vec3d>(qd + 3 + 3 * i);
    }
}

/// Adds the gradient (dPhi/de_i = d_i * w) to the 12-vector slot of `body`.
inline void addDirGradient(Data& D, int row, int body, const Vec3& d, const Vec3d& w) {
    if (body < 0) return;
    double* g = D.jac.row(row).data() + (D.rowBody[row][0] == body ? 0 : 12);
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) g[3 + 3 * i + k] += d[i] * w[k];
}

}  // namespace

Vec3d direction(const Data& data, int body, const Vec3& d) {
    Vec3d v, vd;
    dirAndRate(data, body, d, v, vd);
    return v;
}

Vec3d pointPosition(const Data& data, int body, const Vec3& p) {
    if (body < 0) return E(p);
    return Eigen::Map<const Vec3d>(data.q.data() + 12 * body) + direction(data, body, p);
}

Vec3d pointVelocity(const Data& data, int body, const Vec3& p) {
    if (body < 0) return Vec3d::Zero();
    Vec3d v, vd;
    dirAndRate(data, body, p, v, vd);
    return Eigen::Map<const Vec3d>(data.qd.data() + 12 * body) + vd;
}

void evaluateConstraints(const Model& model, Data& D) {
    const auto& rows = model.rows();
    const auto& drivers = model.drivers();
    D.jac.setZero();
    for (int r = 0; r < D.m; ++r) {
        const ConstraintRow& row = rows[r];
        switch (row.kind) {
            case ConstraintRow::Kind::PointComponent: {
                const int k = row.component;
                const Vec3d pa = pointPosition(D, row.bodyA, row.a), pb = pointPosition(D, row.bodyB, row.b);
                D.phi[r] = pa[k] - pb[k];
                D.phit[r] = 0.0;
                D.gamma[r] = 0.0;
                for (int side = 0; side < 2; ++side) {
                    const int body = side == 0 ? row.bodyA : row.bodyB;
                    if (body < 0) continue;
                    const Vec3& p = side == 0 ? row.a : row.b;
                    const double sign = side == 0 ? 1.0 : -1.0;
                    double* g = D.jac.row(r).data() + (D.rowBody[r][0] == body ? 0 : 12);
                    g[k] += sign;
                    for (int i = 0; i < 3; ++i) g[3 + 3 * i + k] += sign * p[i];
                }
                break;
            }
            case ConstraintRow::Kind::Dot: {
                Vec3d a, ad, b, bd;
                dirAndRate(D, row.bodyA, row.a, a, ad);
                dirAndRate(D, row.bodyB, row.b, b, bd);
                D.phi[r] = a.dot(b) - row.value;
                D.phit[r] = 0.0;
                D.gamma[r] = -2.0 * ad.dot(bd);
                addDirGradient(D, r, row.bodyA, row.a, b);
                addDirGradient(D, r, row.bodyB, row.b, a);
                break;
            }
            case ConstraintRow::Kind::Driver: {
                double th, thd, thdd;
                drivers[row.driver].angle.evaluate(D.t, th, thd, thdd);
                const double cs = std::cos(th), sn = std::sin(th);
                Vec3d u, ud, c, cd, s, sd;
                dirAndRate(D, row.bodyA, row.a, u, ud);
                dirAndRate(D, row.bodyB, row.b, c, cd);
                dirAndRate(D, row.bodyB, row.s, s, sd);
                const Vec3d w = s * cs - c * sn;
                const Vec3d wt = s * sn + c * cs;  // -dw/dtheta
                D.phi[r] = u.dot(w);
                D.phit[r] = -thd * u.dot(wt);
                const Vec3d wd = sd * cs - cd * sn - thd * wt;
                const Vec3d rest = -2.0 * thd * (sd * sn + cd * cs) - thdd * wt - thd * thd * w;
                D.gamma[r] = -(2.0 * ud.dot(wd) + u.dot(rest));
                addDirGradient(D, r, row.bodyA, row.a, w);
                const Vec3 dw{row.s[0] * cs - row.b[0] * sn, row.s[1] * cs - row.b[1] * sn,
                              row.s[2] * cs - row.b[2] * sn};
                addDirGradient(D, r, row.bodyB, dw, u);
                break;
            }
        }
    }
}

void applyJacobian(const Data& D, const VecX& v, VecX& out) {
    for (int r = 0; r < D.m; ++r) {
        double s = 0;
        for (int k = 0; k < 2; ++k) {
            const int b = D.rowBody[r][k];
            if (b < 0) continue;
            s += D.jac.row(r).segment<12>(12 * k).dot(v.segment<12>(12 * b));
        }
        out[r] = s;
    }
}

void applyJacobianTranspose(const Data& D, const VecX& y, VecX& out) {
    out.setZero();
    for (int r = 0; r < D.m; ++r) {
        if (y[r] == 0.0) continue;
        for (int k = 0; k < 2; ++k) {
            const int b = D.rowBody[r][k];
            if (b < 0) continue;
            out.segment<12>(12 * b) += y[r] * D.jac.row(r).segment<12>(12 * k).transpose();
        }
    }
}

Eigen::SparseMatrix<double> assembleJacobian(const Data& D) {
    std::vector<Eigen::Triplet<double>> t;
    for (int r = 0; r < D.m; ++r)
        for (int k = 0; k < 2; ++k) {
            const int b = D.rowBody[r][k];
            if (b < 0) continue;
            for (int c = 0; c < 12; ++c)
                if (D.jac(r, 12 * k + c) != 0.0) t.emplace_back(r, 12 * b + c, D.jac(r, 12 * k + c));
        }
    Eigen::SparseMatrix<double> J(D.m, D.n);
    J.setFromTriplets(t.begin(), t.end());
    return J;
}

const double* rowGradient(const Data& D, int row, int body) {
    if (body < 0) return nullptr;
    if (D.rowBody[row][0] == body) return D.jac.row(row).data();
    if (D.rowBody[row][1] == body) return D.jac.row(row).data() + 12;
    return nullptr;
}

double jointAngle(const Model& model, const Data& D, int joint, int coordinate) {
    const Joint& j = model.joints()[joint];
    auto col = [](const Mat33& R, int c) { return Vec3{R[0][c], R[1][c], R[2][c]}; };
    const Vec3d xP = direction(D, j.parent, col(j.axesInParent, 0)),
                yP = direction(D, j.parent, col(j.axesInParent, 1)),
                zP = direction(D, j.parent, col(j.axesInParent, 2));
    const Vec3d xC = direction(D, j.child, col(j.axesInChild, 0)), yC = direction(D, j.child, col(j.axesInChild, 1)),
                zC = direction(D, j.child, col(j.axesInChild, 2));
    if (j.type == JointType::Revolute) return std::atan2(xC.dot(yP), xC.dot(xP));
    if (j.type == JointType::Universal)
        return coordinate == 0 ? std::atan2(yC.dot(zP), yC.dot(yP)) : std::atan2(xP.dot(zC), xP.dot(xC));
    return 0.0;
}

double jointAngleGradient(const Model& model, const Data& D, int joint, int coordinate, double* gParent,
                          double* gChild) {
    const Joint& j = model.joints()[joint];
    auto col = [](const Mat33& R, int c) { return Vec3{R[0][c], R[1][c], R[2][c]}; };
    // angle = atan2(A . B, A . C): A = E_X alpha on body X, B = E_Y beta and C = E_Y gamma on body Y.
    int X, Y;
    Vec3 alpha, beta, gamma;
    double *gX, *gY;
    if (j.type == JointType::Revolute || (j.type == JointType::Universal && coordinate == 0)) {
        const int a = j.type == JointType::Revolute ? 0 : 1;
        X = j.child;
        Y = j.parent;
        alpha = col(j.axesInChild, a);
        beta = col(j.axesInParent, a == 0 ? 1 : 2);
        gamma = col(j.axesInParent, a == 0 ? 0 : 1);
        gX = gChild;
        gY = gParent;
    } else if (j.type == JointType::Universal && coordinate == 1) {
        X = j.parent;
        Y = j.child;
        alpha = col(j.axesInParent, 0);
        beta = col(j.axesInChild, 2);
        gamma = col(j.axesInChild, 0);
        gX = gParent;
        gY = gChild;
    } else {
        throw std::invalid_argument("jointAngleGradient: joint '" + j.name + "' has no angle " +
                                    std::to_string(coordinate));
    }
    const Vec3d A = direction(D, X, alpha), B = direction(D, Y, beta), C = direction(D, Y, gamma);
    const double s = A.dot(B), c = A.dot(C), n2 = s * s + c * c;
    const Vec3d dA = (c * B - s * C) / n2;  // d angle / d A
    double rate = 0;
    if (X >= 0) {
        for (int k = 0; k < 3; ++k) gX[k] = 0;
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k) {
                gX[3 + 3 * i + k] = alpha[i] * dA[k];
                rate += gX[3 + 3 * i + k] * D.qd[12 * X + 3 + 3 * i + k];
            }
    }
    if (Y >= 0) {
        for (int k = 0; k < 3; ++k) gY[k] = 0;
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k) {
                gY[3 + 3 * i + k] = (c * beta[i] - s * gamma[i]) * A[k] / n2;
                rate += gY[3 + 3 * i + k] * D.qd[12 * Y + 3 + 3 * i + k];
            }
    }
    return rate;
}

}  // namespace fsim::nc
