#include "natural_coords/JointSpace.h"

#include "natural_coords/Constraints.h"
#include "natural_coords/InverseDynamics.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>

namespace fsim::nc {

namespace {

/// Whether body b is c or outboard of c (walks b's parents).
bool inSubtree(const std::vector<int>& parentBody, int b, int c) {
    for (; b != kGround; b = parentBody[static_cast<std::size_t>(b)])
        if (b == c) return true;
    return false;
}

/// Number of drivers on each (joint, coordinate).
std::vector<std::array<int, 2>> driverCounts(const Model& model) {
    std::vector<std::array<int, 2>> n(model.joints().size(), {0, 0});
    for (const Driver& d : model.drivers())
        ++n[static_cast<std::size_t>(d.joint)][static_cast<std::size_t>(d.coordinate)];
    return n;
}

}  // namespace

std::string JointSpace::unsupportedReason(const Model& model) {
    const auto& joints = model.joints();
    std::vector<int> parentJoint(static_cast<std::size_t>(model.numBodies()), -1);
    for (std::size_t j = 0; j < joints.size(); ++j) {
        int& pj = parentJoint[static_cast<std::size_t>(joints[j].child)];
        if (pj >= 0)
            return "body '" + model.bodies()[static_cast<std::size_t>(joints[j].child)].name +
                   "' is the child of joints '" + joints[static_cast<std::size_t>(pj)].name + "' and '" +
                   joints[j].name + "' (a closed loop)";
        pj = static_cast<int>(j);
    }
    for (int b = 0; b < model.numBodies(); ++b) {
        if (parentJoint[static_cast<std::size_t>(b)] < 0)
            return "body '" + model.bodies()[static_cast<std::size_t>(b)].name + "' has no joint to a parent";
        // A walk to ground longer than the number of bodies is a loop.
        int steps = 0;
        for (int c = b; c != kGround;
             c = joints[static_cast<std::size_t>(parentJoint[static_cast<std::size_t>(c)])].parent)
            if (++steps > model.numBodies())
                return "body '" + model.bodies()[static_cast<std::size_t>(b)].name + "' does not reach ground (a loop)";
    }
    const std::vector<std::array<int, 2>> count = driverCounts(model);
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const int want = joints[j].type == JointType::Revolute ? 1 : joints[j].type == JointType::Universal ? 2 : 0;
        if (joints[j].type == JointType::Spherical)
            return "joint '" + joints[j].name + "' is spherical: its angles have no drivers";
        for (int c = 0; c < 2; ++c)
            if (count[j][static_cast<std::size_t>(c)] != (c < want ? 1 : 0))
                return "joint '" + joints[j].name + "' has " + std::to_string(count[j][static_cast<std::size_t>(c)]) +
                       " drivers on angle " + std::to_string(c) + ", not " + std::to_string(c < want ? 1 : 0);
    }
    return "";
}

JointSpace::JointSpace(const Model& model) {
    const std::string why = unsupportedReason(model);
    if (!why.empty()) throw std::invalid_argument("natural_coords: no joint-space form: " + why);
    const int nb = model.numBodies();
    const auto& joints = model.joints();
    parentBody_.assign(static_cast<std::size_t>(nb), kGround);
    parentJoint_.assign(static_cast<std::size_t>(nb), -1);
    for (std::size_t j = 0; j < joints.size(); ++j) {
        parentJoint_[static_cast<std::size_t>(joints[j].child)] = static_cast<int>(j);
        parentBody_[static_cast<std::size_t>(joints[j].child)] = joints[j].parent;
    }
    // Outward order: breadth first from ground.
    std::vector<std::vector<int>> children(static_cast<std::size_t>(nb) + 1);  // index 0: ground
    for (int b = 0; b < nb; ++b)
        children[static_cast<std::size_t>(parentBody_[static_cast<std::size_t>(b)] + 1)].push_back(b);
    outwardOrder_ = children[0];
    for (std::size_t i = 0; i < outwardOrder_.size(); ++i)
        for (int c : children[static_cast<std::size_t>(outwardOrder_[i] + 1)]) outwardOrder_.push_back(c);
    jointDrivers_.assign(joints.size(), {});
    for (const Driver& d : model.drivers()) {
        jointDrivers_[static_cast<std::size_t>(d.joint)].push_back(static_cast<int>(driverJoint_.size()));
        driverJoint_.push_back(d.joint);
        driverChild_.push_back(joints[static_cast<std::size_t>(d.joint)].child);
    }
    axis_.assign(driverChild_.size(), Vec3d::Zero());
    centre_.assign(driverChild_.size(), Vec3d::Zero());
    subtree_.assign(static_cast<std::size_t>(nb), Wrench{});

    std::size_t maxSlots = 0;
    for (const Muscle& mu : model.muscles()) {
        const std::vector<int> bodies = mu.bodies();  // the slots of Data::muscleBodies, in order
        maxSlots = std::max(maxSlots, bodies.size());
        bool touchesGround = false;
        for (const PathPoint& p : mu.path) {
            touchesGround = touchesGround || p.body == kGround;
            if (p.movingJoint >= 0)
                for (int jb : p.movingJointBodies) touchesGround = touchesGround || jb == kGround;
        }
        for (const PathWrap& w : mu.wraps) touchesGround = touchesGround || w.body == kGround;
        std::vector<int> drivers, start{0}, slots;
        for (int k = 0; k < numDrivers(); ++k) {
            std::vector<int> inside;
            for (std::size_t s = 0; s < bodies.size(); ++s)
                if (inSubtree(parentBody_, bodies[s], driverChild_[static_cast<std::size_t>(k)]))
                    inside.push_back(static_cast<int>(s));
            if (inside.empty() || (inside.size() == bodies.size() && !touchesGround)) continue;
            drivers.push_back(k);
            slots.insert(slots.end(), inside.begin(), inside.end());
            start.push_back(static_cast<int>(slots.size()));
        }
        muscleDrivers_.push_back(std::move(drivers));
        slotStart_.push_back(std::move(start));
        slots_.push_back(std::move(slots));
    }
    slotWrench_.assign(maxSlots, Wrench{});
}

void JointSpace::update(const Model& model, const Data& data) {
    for (int k = 0; k < numDrivers(); ++k) {
        axis_[static_cast<std::size_t>(k)] = driverAxis(model, data, k);
        const Joint& J = model.joints()[static_cast<std::size_t>(driverJoint_[static_cast<std::size_t>(k)])];
        centre_[static_cast<std::size_t>(k)] = pointPosition(data, J.child, J.inChild.location);
    }
}

void JointSpace::bodyWrench(const Data& data, int body, const double* Q, Wrench& w) const {
    const double* q = data.q.data() + 12 * body;
    const Vec3d F(Q[0], Q[1], Q[2]);
    Vec3d M = Eigen::Map<const Vec3d>(q).cross(F);
    for (int i = 0; i < 3; ++i)
        M += Eigen::Map<const Vec3d>(q + 3 + 3 * i).cross(Eigen::Map<const Vec3d>(Q + 3 + 3 * i));
    w = {F[0], F[1], F[2], M[0], M[1], M[2]};
}

double JointSpace::axisMoment(int driver, const Wrench& w) const {
    const Vec3d F(w[0], w[1], w[2]), M(w[3], w[4], w[5]);
    return axis_[static_cast<std::size_t>(driver)].dot(M - centre_[static_cast<std::size_t>(driver)].cross(F));
}

namespace {
inline void add(std::array<double, 6>& a, const std::array<double, 6>& b) {
    for (int i = 0; i < 6; ++i) a[static_cast<std::size_t>(i)] += b[static_cast<std::size_t>(i)];
}
}  // namespace

void JointSpace::accumulateSubtrees(const Data& data, const VecX& Q) {
    for (std::size_t b = 0; b < subtree_.size(); ++b)
        bodyWrench(data, static_cast<int>(b), Q.data() + 12 * b, subtree_[b]);
    for (auto it = outwardOrder_.rbegin(); it != outwardOrder_.rend(); ++it) {
        const int p = parentBody_[static_cast<std::size_t>(*it)];
        if (p != kGround) add(subtree_[static_cast<std::size_t>(p)], subtree_[static_cast<std::size_t>(*it)]);
    }
}

void JointSpace::project(const Data& data, const VecX& Q, double* out) {
    accumulateSubtrees(data, Q);
    for (int k = 0; k < numDrivers(); ++k)
        out[k] = axisMoment(k, subtree_[static_cast<std::size_t>(driverChild_[static_cast<std::size_t>(k)])]);
}

void JointSpace::projectMuscle(const Data& data, int muscle, const double* blocks, double* out) const {
    const int first = data.muscleBodyStart[static_cast<std::size_t>(muscle)];
    const int count = data.muscleBodyStart[static_cast<std::size_t>(muscle) + 1] - first;
    for (int s = 0; s < count; ++s)
        bodyWrench(data, data.muscleBodies[static_cast<std::size_t>(first + s)], blocks + 12 * (first + s),
                   slotWrench_[static_cast<std::size_t>(s)]);
    const std::vector<int>& drivers = muscleDrivers_[static_cast<std::size_t>(muscle)];
    const std::vector<int>& start = slotStart_[static_cast<std::size_t>(muscle)];
    const std::vector<int>& slots = slots_[static_cast<std::size_t>(muscle)];
    for (std::size_t j = 0; j < drivers.size(); ++j) {
        Wrench w{};
        for (int e = start[j]; e < start[j + 1]; ++e)
            add(w, slotWrench_[static_cast<std::size_t>(slots[static_cast<std::size_t>(e)])]);
        out[j] = axisMoment(drivers[j], w);
    }
}

void JointSpace::calcReactions(const Model& model, Data& data, const VecX& Q, const double* lambdaDriver) {
    accumulateSubtrees(data, Q);
    // W of the joint rows on the child = W_subtree(Q) - W of the driver rows on the child.
    const auto& joints = model.joints();
    for (std::size_t ji = 0; ji < joints.size(); ++ji) {
        const Joint& J = joints[ji];
        Wrench w = subtree_[static_cast<std::size_t>(J.child)];
        for (int k : jointDrivers_[ji]) {
            const double* g = rowGradient(data, model.drivers()[static_cast<std::size_t>(k)].row, J.child);
            if (!g) continue;
            double Qd[12];
            for (int i = 0; i < 12; ++i) Qd[i] = g[i] * lambdaDriver[k];
            Wrench wd;
            bodyWrench(data, J.child, Qd, wd);
            for (int i = 0; i < 6; ++i) w[static_cast<std::size_t>(i)] -= wd[static_cast<std::size_t>(i)];
        }
        JointReaction& R = data.jointReactions[ji];
        R.point = pointPosition(data, J.child, J.inChild.location);
        R.force = -Vec3d(w[0], w[1], w[2]);
        R.moment = -Vec3d(w[3], w[4], w[5]) - R.point.cross(R.force);
    }
    for (int k = 0; k < numDrivers(); ++k) {
        DriverEffort& e = data.driverEfforts[static_cast<std::size_t>(k)];
        e.torque = -lambdaDriver[k];
        e.axis = axis_[static_cast<std::size_t>(k)];
    }
}

Eigen::MatrixXd JointSpace::calcVelocityTransformation(const Data& data) const {
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(data.n, numDrivers());
    for (int k = 0; k < numDrivers(); ++k) {
        const Vec3d& a = axis_[static_cast<std::size_t>(k)];
        for (int b = 0; b < static_cast<int>(parentBody_.size()); ++b) {
            if (!inSubtree(parentBody_, b, driverChild_[static_cast<std::size_t>(k)])) continue;
            const Vec3d r = data.q.segment<3>(12 * b);
            R.col(k).segment<3>(12 * b) = a.cross(r - centre_[static_cast<std::size_t>(k)]);
            for (int i = 0; i < 3; ++i)
                R.col(k).segment<3>(12 * b + 3 + 3 * i) = a.cross(data.q.segment<3>(12 * b + 3 + 3 * i));
        }
    }
    return R;
}

}  // namespace fsim::nc
