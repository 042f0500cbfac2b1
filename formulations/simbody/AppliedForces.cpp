#include "formulations/simbody/AppliedForces.h"

#include <simbody/internal/ForceSubsystemGuts.h>

#include <array>
#include <vector>

namespace fsim::formulations::simbody {

namespace {
struct PointLoadDef {
    SimTK::MobilizedBodyIndex body;
    model::PointLoad load;
};
struct ExternalLoadDef {
    SimTK::MobilizedBodyIndex body, forceFrame, pointFrame;
    model::ExternalLoad load;
};
SimTK::Vec3 sample(const std::array<core::TimeFunction, 3>& f, double t) {
    return {f[0].value(t), f[1].value(t), f[2].value(t)};
}
SimTK::Vec3 toVec(const model::Vec3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }
}  // namespace

class AppliedForceSubsystem::Guts : public SimTK::ForceSubsystem::Guts {
public:
    Guts() : SimTK::ForceSubsystem::Guts("AppliedForceSubsystem", "1.0") {}
    Guts* cloneImpl() const override {
        Guts* g = new Guts(*this);
        g->system_ = nullptr;  // another system's: found again at its topology
        g->matter_ = nullptr;
        g->mobod_.clear();
        return g;
    }

    SimTK::Vec3 g{0};
    std::vector<PointLoadDef> pointLoads;
    std::vector<ExternalLoadDef> externalLoads;
    double constantEnergy = 0;

    int realizeSubsystemTopologyImpl(SimTK::State&) const override {
        // Per mobilized body (Ground left at zero): mass and mass centre in the body frame.
        system_ = &getMultibodySystem();
        matter_ = &system_->getMatterSubsystem();
        const SimTK::SimbodyMatterSubsystem& matter = *matter_;
        const int nb = matter.getNumBodies();
        mass_.assign(nb, 0.0);
        com_.assign(nb, SimTK::Vec3(0));
        R_GB_.assign(nb, nullptr);
        mobod_.assign(nb, &matter.getGround());
        for (SimTK::MobilizedBodyIndex i(1); i < nb; ++i) {
            mobod_[i] = &matter.getMobilizedBody(i);
            const SimTK::MassProperties& mp = matter.getMobilizedBody(i).getDefaultMassProperties();
            mass_[i] = mp.getMass();
            com_[i] = mp.getMassCenter();
        }
        return 0;
    }

    int realizeSubsystemDynamicsImpl(const SimTK::State& s) const override {
        const SimTK::MultibodySystem& mbs = system_ ? *system_ : getMultibodySystem();
        const SimTK::SimbodyMatterSubsystem& matter = system_ ? *matter_ : mbs.getMatterSubsystem();
        SimTK::Vector_<SimTK::SpatialVec>& F_G = mbs.updRigidBodyForces(s, SimTK::Stage::Dynamics);
        const int nb = int(mass_.size());
        for (SimTK::MobilizedBodyIndex i(1); i < nb; ++i) {
            // Each body's rotation read once (the loads reuse it).
            R_GB_[i] = &(mobod_.empty() ? matter.getMobilizedBody(i) : *mobod_[i]).getBodyTransform(s).R();
            const SimTK::Vec3 com_B_G = *R_GB_[i] * com_[i];
            const SimTK::Vec3 frc_G = mass_[i] * g;
            F_G[i] += SimTK::SpatialVec(com_B_G % frc_G, frc_G);
        }
        const double t = s.getTime();
        for (const PointLoadDef& d : pointLoads) {
            const SimTK::Rotation& R_GB = *R_GB_[d.body];
            SimTK::Vec3 f = d.load.scale.evaluate(t, 0) * toVec(d.load.force);
            if (d.load.frame == model::LoadFrame::Body) f = R_GB * f;
            F_G[d.body] += SimTK::SpatialVec((R_GB * toVec(d.load.point)) % f, f);
        }
        for (const ExternalLoadDef& d : externalLoads) {
            const SimTK::MobilizedBody& b = matter.getMobilizedBody(d.body);
            const SimTK::Rotation& R = matter.getMobilizedBody(d.forceFrame).getBodyRotation(s);
            if (d.load.hasForce) {
                const SimTK::Vec3 f = R * sample(d.load.force, t);
                const SimTK::Vec3 p_G =
                    matter.getMobilizedBody(d.pointFrame).findStationLocationInGround(s, sample(d.load.point, t));
                b.applyForceToBodyPoint(s, b.findStationAtGroundPoint(s, p_G), f, F_G);
            }
            if (d.load.hasTorque) b.applyBodyTorque(s, R * sample(d.load.torque, t), F_G);
        }
        return 0;
    }

    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
        const SimTK::SimbodyMatterSubsystem& matter = getMultibodySystem().getMatterSubsystem();
        double pe = constantEnergy;
        for (SimTK::MobilizedBodyIndex i(1); i < int(mass_.size()); ++i) {
            const SimTK::Transform& X_GB = matter.getMobilizedBody(i).getBodyTransform(s);
            pe -= mass_[i] * (~g * (X_GB.p() + X_GB.R() * com_[i]));
        }
        return pe;
    }

private:
    // Looked up once per topology rather than by dynamic_casts in every realization.
    mutable const SimTK::MultibodySystem* system_ = nullptr;
    mutable const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;
    mutable std::vector<const SimTK::MobilizedBody*> mobod_;  // per MobilizedBodyIndex
    mutable std::vector<const SimTK::Rotation*> R_GB_;        // scratch: this realization's (in the State)
    mutable std::vector<double> mass_;
    mutable std::vector<SimTK::Vec3> com_;
};

AppliedForceSubsystem::AppliedForceSubsystem(SimTK::MultibodySystem& system) {
    adoptSubsystemGuts(new Guts());
    system.addForceSubsystem(*this);
}

AppliedForceSubsystem::Guts& AppliedForceSubsystem::updGuts() { return static_cast<Guts&>(updSubsystemGuts()); }

void AppliedForceSubsystem::setGravity(const SimTK::Vec3& g) { updGuts().g = g; }

void AppliedForceSubsystem::addPointLoad(SimTK::MobilizedBodyIndex body, const model::PointLoad& load) {
    updGuts().pointLoads.push_back({body, load});
}

void AppliedForceSubsystem::addExternalLoad(SimTK::MobilizedBodyIndex body, SimTK::MobilizedBodyIndex forceFrame,
                                            SimTK::MobilizedBodyIndex pointFrame, const model::ExternalLoad& load) {
    updGuts().externalLoads.push_back({body, forceFrame, pointFrame, load});
}

void AppliedForceSubsystem::addConstantPotentialEnergy(double pe) { updGuts().constantEnergy += pe; }

}  // namespace fsim::formulations::simbody
