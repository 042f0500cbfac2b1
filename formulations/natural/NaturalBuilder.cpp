#include "formulations/natural/NaturalBuilder.h"

#include "core/JointType.h"
#include "core/TimeFunction.h"

#include <cmath>
#include <stdexcept>

namespace fsim::formulations::natural {

std::string driverLabel(const model::ModelDescription& desc, int d) {
    const model::Driver& dr = desc.drivers.at(static_cast<std::size_t>(d));
    std::string s = "driver " + std::to_string(d);
    s += " (" + (dr.name.empty() ? dr.joint + " coordinate " + std::to_string(dr.coordinate) : dr.name) + ")";
    return s;
}

namespace {
std::string bodyName(const model::ModelDescription& desc, int index) {
    return index == model::kGround ? std::string("ground") : desc.bodies.at(static_cast<std::size_t>(index)).name;
}
struct Axes {
    nc::Vec3 x, y, z;
};
/// The joint frame's orthonormal axes (z = axis, x = reference made orthogonal, y = z x x), as
/// nc::Model::addJoint builds them.
Axes orthonormalAxes(const model::JointFrame& f) {
    auto unit = [](nc::Vec3 v) {
        const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        for (double& c : v) c /= n;
        return v;
    };
    Axes a;
    a.z = unit(f.axis);
    const double d = f.reference[0] * a.z[0] + f.reference[1] * a.z[1] + f.reference[2] * a.z[2];
    a.x = unit({f.reference[0] - d * a.z[0], f.reference[1] - d * a.z[1], f.reference[2] - d * a.z[2]});
    a.y = {a.z[1] * a.x[2] - a.z[2] * a.x[1], a.z[2] * a.x[0] - a.z[0] * a.x[2], a.z[0] * a.x[1] - a.z[1] * a.x[0]};
    return a;
}
nc::JointFrame frame(const model::JointFrame& f) {
    nc::JointFrame j;
    j.location = f.location;
    j.axis = f.axis;
    j.reference = f.reference;
    return j;
}
}  // namespace

BuildResult buildNaturalModel(const model::ModelDescription& desc, const BuildOptions& opt) {
    BuildResult out;
    nc::Model& m = out.model;
    m.setGravity(desc.gravity);
    try {
        for (const model::Body& b : desc.bodies) {
            nc::Inertia I;
            I.xx = b.inertia[0][0];
            I.yy = b.inertia[1][1];
            I.zz = b.inertia[2][2];
            I.xy = b.inertia[0][1];
            I.xz = b.inertia[0][2];
            I.yz = b.inertia[1][2];
            m.addBody(b.name, b.mass, b.centerOfMass, I);
        }
        // Auxiliary bodies of the spherical chains, right after the description's bodies (so that
        // description body b stays nc body b).
        if (opt.sphericalChains) {
            nc::Inertia tiny;
            tiny.xx = tiny.yy = tiny.zz = 1e-15;
            for (std::size_t j = 0; j < desc.joints.size(); ++j)
                if (desc.joints[j].type == model::JointType::Spherical) {
                    SphericalChain c;
                    c.joint = static_cast<int>(j);
                    c.aux1 = m.addBody(desc.joints[j].name + "#x", 1e-12, {0, 0, 0}, tiny);
                    c.aux2 = m.addBody(desc.joints[j].name + "#xy", 1e-12, {0, 0, 0}, tiny);
                    out.chains.push_back(c);
                }
        }
        out.reactionJoint.resize(desc.joints.size());
        std::size_t chain = 0;
        for (std::size_t ji = 0; ji < desc.joints.size(); ++ji) {
            const model::Joint& j = desc.joints[ji];
            out.reactionJoint[ji] = static_cast<int>(ji);
            const core::JointType t = j.type;
            std::array<double, 2> init{0, 0};
            if (t == core::JointType::Revolute || t == core::JointType::Universal)
                for (std::size_t k = 0; k < j.initialAngles.size() && k < 2; ++k) init[k] = j.initialAngles[k];
            if (t == core::JointType::Spherical && opt.sphericalChains) {
                // Rx about the parent joint frame's x: a revolute whose frame has z = x_P and
                // x = y_P (its Rz is Rx of the joint frame); aux1's body frame is J_P Rx(q0).
                SphericalChain& c = out.chains[chain++];
                const Axes P = orthonormalAxes(j.inParent);
                nc::JointFrame fp{j.inParent.location, P.x, P.y};
                const std::string aux1 = m.bodies()[static_cast<std::size_t>(c.aux1)].name;
                c.ncJoints[0] = m.addJoint(j.name, core::JointType::Revolute, bodyName(desc, j.parentIndex), aux1, fp,
                                           nc::JointFrame{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 0});
                continue;
            }
            m.addJoint(j.name, t, bodyName(desc, j.parentIndex), bodyName(desc, j.childIndex), frame(j.inParent),
                       frame(j.inChild), init);
        }
        for (SphericalChain& c : out.chains) {
            const model::Joint& j = desc.joints[static_cast<std::size_t>(c.joint)];
            const std::string aux1 = m.bodies()[static_cast<std::size_t>(c.aux1)].name;
            const std::string aux2 = m.bodies()[static_cast<std::size_t>(c.aux2)].name;
            // Ry about aux1's y (frame z = y, x = z); aux2's body frame is J_P Rx(q0) Ry(q1).
            const nc::JointFrame fy{{0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
            c.ncJoints[1] = m.addJoint(j.name + "#y", core::JointType::Revolute, aux1, aux2, fy, fy, {0, 0});
            // Rz about aux2's z onto the child's joint frame.
            c.ncJoints[2] = m.addJoint(j.name + "#z", core::JointType::Revolute, aux2, bodyName(desc, j.childIndex),
                                       nc::JointFrame{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}}, frame(j.inChild), {0, 0});
            out.reactionJoint[static_cast<std::size_t>(c.joint)] = c.ncJoints[2];
        }
        out.driverIndex.assign(desc.drivers.size(), -1);
        if (opt.drivers) {
            for (std::size_t d = 0; d < desc.drivers.size(); ++d) {
                const model::Driver& dr = desc.drivers[d];
                const model::Joint& j = desc.joints.at(static_cast<std::size_t>(dr.jointIndex));
                const std::string name = dr.name.empty() ? driverLabel(desc, static_cast<int>(d)) : dr.name;
                if (j.type == model::JointType::Spherical) {
                    if (!opt.sphericalChains) {
                        out.unsupportedDrivers.push_back(driverLabel(desc, static_cast<int>(d)));
                        continue;
                    }
                    for (const SphericalChain& c : out.chains)
                        if (c.joint == dr.jointIndex) {
                            const int nj = c.ncJoints[static_cast<std::size_t>(dr.coordinate)];
                            out.driverIndex[d] =
                                m.addDriver(m.joints()[static_cast<std::size_t>(nj)].name, 0, dr.angle, name);
                        }
                    continue;
                }
                out.driverIndex[d] = m.addDriver(j.name, dr.coordinate, dr.angle, name);
            }
        }
        for (std::size_t l = 0; l < desc.loads.size(); ++l) {
            const model::PointLoad& L = desc.loads[l];
            std::array<core::TimeFunction, 3> comp;
            for (int k = 0; k < 3; ++k) comp[k] = L.scale.scaled(L.force[k]);
            m.addPointForce(L.name.empty() ? "load " + std::to_string(l) : L.name, bodyName(desc, L.bodyIndex), L.point,
                            comp, L.frame == model::LoadFrame::Body);
        }
        for (const model::ExternalLoad& L : desc.externalLoads) {
            nc::ExternalForce f;
            f.name = L.name;
            f.hasForce = L.hasForce;
            f.hasTorque = L.hasTorque;
            f.force = L.force;
            f.point = L.point;
            f.torque = L.torque;
            m.addExternalForce(f, bodyName(desc, L.bodyIndex), bodyName(desc, L.forceFrame),
                               bodyName(desc, L.pointFrame));
        }
        for (std::size_t k = 0; k < desc.muscles.size(); ++k) {
            const model::Muscle& mu = desc.muscles[k];
            std::vector<std::pair<std::string, nc::Vec3>> path;
            for (const model::PathPoint& p : mu.path) path.emplace_back(bodyName(desc, p.bodyIndex), p.location);
            core::TimeFunction act = mu.activation;
            if (!opt.activations.empty()) {
                if (opt.activations.size() != desc.muscles.size())
                    throw std::runtime_error("natural formulation: " + std::to_string(opt.activations.size()) +
                                             " activations given for " + std::to_string(desc.muscles.size()) +
                                             " muscles");
                act = core::TimeFunction::constant(opt.activations[k]);
            }
            const int ix = m.addMuscle(mu.parameters, path, act);
            for (std::size_t i = 0; i < mu.path.size(); ++i) {
                const model::PathPoint& p = mu.path[i];
                if (p.isMoving())
                    m.setPathPointMoving(ix, static_cast<int>(i),
                                         desc.joints[static_cast<std::size_t>(p.movingJoint)].name, p.movingCoordinate,
                                         p.locationFunctions);
                if (p.isConditional())
                    m.setPathPointCondition(ix, static_cast<int>(i),
                                            desc.joints[static_cast<std::size_t>(p.conditionJoint)].name,
                                            p.conditionCoordinate, p.activeLo, p.activeHi);
            }
            for (const model::MuscleWrap& w : mu.wraps) {
                const model::WrapObject& o = desc.wrapObjects[static_cast<std::size_t>(w.objectIndex)];
                nc::PathWrap pw;
                pw.shape = o.type == model::WrapType::Cylinder ? nc::PathWrap::Shape::Cylinder
                           : o.type == model::WrapType::Sphere ? nc::PathWrap::Shape::Sphere
                                                               : nc::PathWrap::Shape::Ellipsoid;
                pw.translation = o.translation;
                pw.rotation = o.rotation;
                pw.radius = o.radius;
                pw.length = o.length;
                pw.dimensions = o.dimensions;
                pw.quadrantAxis = o.quadrantAxis;
                pw.quadrantSign = o.quadrantSign;
                pw.rangeBegin = w.rangeBegin;
                pw.rangeEnd = w.rangeEnd;
                m.addMuscleWrap(ix, bodyName(desc, o.bodyIndex), pw);
            }
        }
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(std::string("natural formulation: cannot build model '") + desc.name +
                                 "': " + e.what());
    }
    return out;
}

}  // namespace fsim::formulations::natural
