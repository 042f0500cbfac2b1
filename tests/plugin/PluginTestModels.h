#pragma once
// Small Simbody models shared by the plugin tests.
#include "plugin/FatigueMuscleSubsystem.h"

#include <Simbody.h>

namespace fsim::test {

/// Mass properties of a body with mass m, centre of mass com and centroidal unit inertia g.
inline SimTK::MassProperties massAt(double m, const SimTK::Vec3& com, double g) {
    return SimTK::MassProperties(m, com, SimTK::UnitInertia(g).shiftFromCentroid(com));
}

/// A muscle with round numbers; l_opt chosen by the caller.
inline MuscleParameters makeMuscle(const std::string& name, double F0, double lopt,
                                   double slack = 0.0) {
    MuscleParameters p;
    p.name = name;
    p.maxIsometricForce = F0;
    p.optimalFiberLength = lopt;
    p.tendonSlackLength = slack;
    return p;
}

/// Two links in the x-y plane on pins about z: link 1 (length 0.3) pinned at the Ground origin,
/// link 2 (length 0.25) pinned at the tip of link 1. Both links extend along their +x.
struct TwoLinkModel {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    FatigueMuscleSubsystem muscles{system};
    SimTK::MobilizedBody::Pin link1, link2;

    explicit TwoLinkModel(double gravity = 0.0) {
        if (gravity != 0) SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, gravity);
        const SimTK::Body::Rigid body1(massAt(1.0, SimTK::Vec3(0.15, 0, 0), 0.01));
        const SimTK::Body::Rigid body2(massAt(0.8, SimTK::Vec3(0.12, 0, 0), 0.008));
        link1 = SimTK::MobilizedBody::Pin(matter.Ground(), SimTK::Transform(), body1,
                                          SimTK::Transform());
        link2 = SimTK::MobilizedBody::Pin(link1, SimTK::Transform(SimTK::Vec3(0.3, 0, 0)), body2,
                                          SimTK::Transform());
    }
};

}  // namespace fsim::test
