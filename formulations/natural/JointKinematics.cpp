#include "formulations/natural/JointKinematics.h"

#include "core/Types.h"

#include <Eigen/Geometry>

#include <cmath>

namespace fsim::formulations::natural {

namespace {
using Mat3d = Eigen::Matrix3d;
using nc::Vec3d;

Mat3d rotX(double a) { return Eigen::AngleAxisd(a, Vec3d::UnitX()).toRotationMatrix(); }
Mat3d rotY(double a) { return Eigen::AngleAxisd(a, Vec3d::UnitY()).toRotationMatrix(); }
Mat3d rotZ(double a) { return Eigen::AngleAxisd(a, Vec3d::UnitZ()).toRotationMatrix(); }

Mat3d fromRowMajor(const core::Mat33& m) {
    Mat3d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
    return r;
}
Vec3d vec(const nc::Vec3& v) { return Vec3d(v[0], v[1], v[2]); }

Mat3d relativeRotation(model::JointType t, const double* q) {
    switch (t) {
        case model::JointType::Revolute:
            return rotZ(q[0]);
        case model::JointType::Universal:
            return rotX(q[0]) * rotY(q[1]);
        case model::JointType::Spherical:
            return rotX(q[0]) * rotY(q[1]) * rotZ(q[2]);
        default:
            return Mat3d::Identity();
    }
}

/// Relative angular velocity in ground axes; GP, GC: joint frames in ground axes.
Vec3d relativeAngularVelocity(model::JointType t, const double* q, const double* u, const Mat3d& GP, const Mat3d& GC) {
    switch (t) {
        case model::JointType::Revolute:
            return u[0] * GC.col(2);
        case model::JointType::Universal:
            return u[0] * GP.col(0) + u[1] * GC.col(1);
        case model::JointType::Spherical:
            return u[0] * GP.col(0) + u[1] * (GP * rotX(q[0])).col(1) + u[2] * GC.col(2);
        default:
            return Vec3d::Zero();
    }
}

struct Pose {
    Mat3d R = Mat3d::Identity();
    Vec3d r = Vec3d::Zero(), w = Vec3d::Zero(), v = Vec3d::Zero();
};

Pose poseOf(const nc::VecX& qnc, const nc::VecX& qdnc, int b) {
    Pose p;
    if (b < 0) return p;
    const int o = 12 * b;
    p.r = qnc.segment<3>(o);
    p.v = qdnc.segment<3>(o);
    for (int k = 0; k < 3; ++k) p.R.col(k) = qnc.segment<3>(o + 3 + 3 * k);
    Vec3d w = Vec3d::Zero();
    for (int k = 0; k < 3; ++k) w += p.R.col(k).cross(Vec3d(qdnc.segment<3>(o + 3 + 3 * k)));
    p.w = 0.5 * w;
    return p;
}
}  // namespace

void placeBodies(const model::ModelDescription& desc, const nc::Model& model, const std::vector<double>& q,
                 const std::vector<double>& u, nc::VecX& qnc, nc::VecX& qdnc) {
    const int nb = static_cast<int>(desc.bodies.size());
    std::vector<Pose> pose(static_cast<std::size_t>(nb));
    std::vector<int> first(desc.joints.size(), 0);
    int k = 0;
    for (std::size_t j = 0; j < desc.joints.size(); ++j) {
        first[j] = k;
        k += desc.joints[j].coordinateCount();
    }
    auto at = [&](int b) -> Pose& { return pose[static_cast<std::size_t>(b)]; };
    Pose groundPose;
    for (int j : desc.graph.treeJoints) {
        const model::Joint& dj = desc.joints[static_cast<std::size_t>(j)];
        const nc::Joint& nj = model.joints()[static_cast<std::size_t>(j)];
        const double* qj = q.data() + first[static_cast<std::size_t>(j)];
        const double* uj = u.data() + first[static_cast<std::size_t>(j)];
        const Mat3d AP = fromRowMajor(nj.axesInParent), AC = fromRowMajor(nj.axesInChild);
        const Vec3d oP = vec(nj.inParent.location), oC = vec(nj.inChild.location);
        const Mat3d Rrel = relativeRotation(dj.type, qj);
        const bool reversed = desc.graph.reversedInTree(j, desc.joints);
        if (!reversed) {
            const Pose& P = dj.parentIndex < 0 ? groundPose : at(dj.parentIndex);
            Pose& C = at(dj.childIndex);
            C.R = P.R * AP * Rrel * AC.transpose();
            const Vec3d center = P.r + P.R * oP;
            C.r = center - C.R * oC;
            const Vec3d wrel = relativeAngularVelocity(dj.type, qj, uj, P.R * AP, C.R * AC);
            C.w = P.w + wrel;
            const Vec3d vc = P.v + P.w.cross(P.R * oP);
            C.v = vc - C.w.cross(C.R * oC);
        } else {
            const Pose& C = at(dj.childIndex);
            Pose& P = at(dj.parentIndex);
            P.R = C.R * AC * Rrel.transpose() * AP.transpose();
            const Vec3d center = C.r + C.R * oC;
            P.r = center - P.R * oP;
            const Vec3d wrel = relativeAngularVelocity(dj.type, qj, uj, P.R * AP, C.R * AC);
            P.w = C.w - wrel;
            const Vec3d vc = C.v + C.w.cross(C.R * oC);
            P.v = vc - P.w.cross(P.R * oP);
        }
    }
    qnc.resize(12 * nb);
    qdnc.resize(12 * nb);
    for (int b = 0; b < nb; ++b) {
        const Pose& p = at(b);
        qnc.segment<3>(12 * b) = p.r;
        qdnc.segment<3>(12 * b) = p.v;
        for (int c = 0; c < 3; ++c) {
            qnc.segment<3>(12 * b + 3 + 3 * c) = p.R.col(c);
            qdnc.segment<3>(12 * b + 3 + 3 * c) = p.w.cross(p.R.col(c));
        }
    }
}

void placeChains(const model::ModelDescription& desc, const nc::Model& freeModel,
                 const std::vector<SphericalChain>& chains, const std::vector<double>& q, const std::vector<double>& u,
                 nc::VecX& qnc, nc::VecX& qdnc) {
    const int nb = static_cast<int>(desc.bodies.size());
    const int total = nb + 2 * static_cast<int>(chains.size());
    qnc.conservativeResize(12 * total);
    qdnc.conservativeResize(12 * total);
    std::vector<int> first(desc.joints.size(), 0);
    int k = 0;
    for (std::size_t j = 0; j < desc.joints.size(); ++j) {
        first[j] = k;
        k += desc.joints[j].coordinateCount();
    }
    for (const SphericalChain& c : chains) {
        const model::Joint& dj = desc.joints[static_cast<std::size_t>(c.joint)];
        const nc::Joint& nj = freeModel.joints()[static_cast<std::size_t>(c.joint)];
        const double* qj = q.data() + first[static_cast<std::size_t>(c.joint)];
        const double* uj = u.data() + first[static_cast<std::size_t>(c.joint)];
        const Pose P = poseOf(qnc, qdnc, dj.parentIndex);
        const Mat3d GP = P.R * fromRowMajor(nj.axesInParent);
        const Vec3d oP = P.R * vec(nj.inParent.location);
        const Vec3d center = P.r + oP, vc = P.v + P.w.cross(oP);
        const Mat3d R1 = GP * rotX(qj[0]), R2 = R1 * rotY(qj[1]);
        const Vec3d w1 = P.w + uj[0] * GP.col(0), w2 = w1 + uj[1] * R1.col(1);
        const Mat3d* Rs[2] = {&R1, &R2};
        const Vec3d* ws[2] = {&w1, &w2};
        const int bodies[2] = {c.aux1, c.aux2};
        for (int i = 0; i < 2; ++i) {
            const int o = 12 * bodies[i];
            qnc.segment<3>(o) = center;
            qdnc.segment<3>(o) = vc;
            for (int col = 0; col < 3; ++col) {
                qnc.segment<3>(o + 3 + 3 * col) = Rs[i]->col(col);
                qdnc.segment<3>(o + 3 + 3 * col) = ws[i]->cross(Rs[i]->col(col));
            }
        }
    }
}

void readJoint(const model::ModelDescription& desc, const nc::Model& model, const nc::VecX& qnc, const nc::VecX& qdnc,
               int joint, double* q, double* u) {
    const model::Joint& dj = desc.joints[static_cast<std::size_t>(joint)];
    const nc::Joint& nj = model.joints()[static_cast<std::size_t>(joint)];
    const Pose P = poseOf(qnc, qdnc, dj.parentIndex), C = poseOf(qnc, qdnc, dj.childIndex);
    // Orthonormalise the body rotations' effect away: the natural coordinates satisfy the
    // rigid-body constraints to the assembly tolerance, which is all we rely on.
    const Mat3d GP = P.R * fromRowMajor(nj.axesInParent), GC = C.R * fromRowMajor(nj.axesInChild);
    const Mat3d R = GP.transpose() * GC;
    const Vec3d wrel = C.w - P.w;
    switch (dj.type) {
        case model::JointType::Revolute:
            q[0] = std::atan2(R(1, 0), R(0, 0));
            u[0] = wrel.dot(GC.col(2));
            break;
        case model::JointType::Universal:
            // Rx(a) Ry(b) = [[cb, 0, sb], [sa sb, ca, -sa cb], [-ca sb, sa, ca cb]]
            q[0] = std::atan2(R(2, 1), R(1, 1));
            q[1] = std::atan2(R(0, 2), R(0, 0));
            u[0] = wrel.dot(GP.col(0));
            u[1] = wrel.dot(GC.col(1));
            break;
        case model::JointType::Spherical: {
            // Rx(a) Ry(b) Rz(c): R02 = sb, R12 = -sa cb, R22 = ca cb, R00 = cb cc, R01 = -cb sc
            q[0] = std::atan2(-R(1, 2), R(2, 2));
            q[1] = std::atan2(R(0, 2), std::hypot(R(0, 0), R(0, 1)));
            q[2] = std::atan2(-R(0, 1), R(0, 0));
            Mat3d B;
            B.col(0) = GP.col(0);
            B.col(1) = (GP * rotX(q[0])).col(1);
            B.col(2) = GC.col(2);
            const Vec3d r = B.partialPivLu().solve(wrel);
            for (int k = 0; k < 3; ++k) u[k] = r[k];
            break;
        }
        default:
            break;
    }
}

void readCoordinates(const model::ModelDescription& desc, const nc::Model& model, const nc::VecX& qnc,
                     const nc::VecX& qdnc, const std::vector<double>& near, std::vector<double>& q,
                     std::vector<double>& u) {
    const int n = desc.coordinateCount();
    q.assign(static_cast<std::size_t>(n), 0.0);
    u.assign(static_cast<std::size_t>(n), 0.0);
    int k = 0;
    for (std::size_t j = 0; j < desc.joints.size(); ++j) {
        const int c = desc.joints[j].coordinateCount();
        if (c > 0) readJoint(desc, model, qnc, qdnc, static_cast<int>(j), q.data() + k, u.data() + k);
        k += c;
    }
    if (near.size() == q.size()) {
        const double twoPi = 2.0 * M_PI;
        for (std::size_t i = 0; i < q.size(); ++i) q[i] += twoPi * std::round((near[i] - q[i]) / twoPi);
    }
}

}  // namespace fsim::formulations::natural
