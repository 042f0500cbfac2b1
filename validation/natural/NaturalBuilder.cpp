#include "validation/natural/NaturalBuilder.h"

#include <stdexcept>

namespace fsim::validation::natural {

nc::TimeFunction toNc(const model::TimeFunction& f, double scale) {
    using T = model::TimeFunction::Type;
    switch (f.type) {
        case T::Constant: return nc::TimeFunction::constant(scale * f.value);
        case T::Sinusoid:
            return nc::TimeFunction::sinusoid(scale * f.mean, scale * f.amplitude, f.frequency, f.phase);
        case T::Spline: {
            std::vector<double> v = f.values;
            for (double& x : v) x *= scale;
            return nc::TimeFunction::cubicSpline(f.times, v);
        }
    }
    throw std::logic_error("toNc: unknown time function type");
}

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
nc::JointFrame frame(const model::JointFrame& f) {
    nc::JointFrame j;
    j.origin = f.location;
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
        for (const model::Joint& j : desc.joints) {
            nc::JointType t = nc::JointType::Weld;
            switch (j.type) {
                case model::JointType::Fixed:
                case model::JointType::Weld: t = nc::JointType::Weld; break;
                case model::JointType::Revolute: t = nc::JointType::Revolute; break;
                case model::JointType::Universal: t = nc::JointType::Universal; break;
                case model::JointType::Spherical: t = nc::JointType::Spherical; break;
            }
            std::array<double, 2> init{0, 0};
            if ((t == nc::JointType::Revolute || t == nc::JointType::Universal))
                for (std::size_t k = 0; k < j.initialAngles.size() && k < 2; ++k) init[k] = j.initialAngles[k];
            m.addJoint(j.name, t, bodyName(desc, j.parentIndex), bodyName(desc, j.childIndex),
                       frame(j.inParent), frame(j.inChild), init);
        }
        out.driverIndex.assign(desc.drivers.size(), -1);
        if (opt.drivers) {
            for (std::size_t d = 0; d < desc.drivers.size(); ++d) {
                const model::Driver& dr = desc.drivers[d];
                const model::Joint& j = desc.joints.at(static_cast<std::size_t>(dr.jointIndex));
                if (j.type == model::JointType::Spherical) {
                    out.unsupportedDrivers.push_back(driverLabel(desc, static_cast<int>(d)));
                    continue;
                }
                out.driverIndex[d] = m.addDriver(j.name, dr.coordinate, toNc(dr.angle),
                                                 dr.name.empty() ? driverLabel(desc, static_cast<int>(d)) : dr.name);
            }
        }
        for (std::size_t l = 0; l < desc.loads.size(); ++l) {
            const model::PointLoad& L = desc.loads[l];
            std::array<nc::TimeFunction, 3> comp;
            for (int k = 0; k < 3; ++k) comp[k] = toNc(L.scale, L.force[k]);
            m.addPointForce(L.name.empty() ? "load " + std::to_string(l) : L.name, bodyName(desc, L.bodyIndex),
                            L.point, comp, L.frame == model::LoadFrame::Body);
        }
        for (std::size_t k = 0; k < desc.muscles.size(); ++k) {
            const model::Muscle& mu = desc.muscles[k];
            std::vector<std::pair<std::string, nc::Vec3>> path;
            for (const model::PathPoint& p : mu.path) path.emplace_back(bodyName(desc, p.bodyIndex), p.location);
            nc::TimeFunction act = toNc(mu.activation);
            if (!opt.activations.empty()) {
                if (opt.activations.size() != desc.muscles.size())
                    throw std::runtime_error("natural formulation: " + std::to_string(opt.activations.size()) +
                                             " activations given for " + std::to_string(desc.muscles.size()) +
                                             " muscles");
                act = nc::TimeFunction::constant(opt.activations[k]);
            }
            m.addMuscle(mu.parameters, path, act);
        }
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(std::string("natural formulation: cannot build model '") + desc.name +
                                 "': " + e.what());
    }
    return out;
}

}  // namespace fsim::validation::natural
