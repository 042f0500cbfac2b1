#include "formulations/simbody/IdaReactions.h"

namespace fsim::formulations::simbody {

void TreeReactions::calc(const SimTK::State& s, const SimTK::Vector& udot, SimTK::Vector_<SimTK::SpatialVec>& atM) {
    calc(s, udot, m_.system.getRigidBodyForces(s, SimTK::Stage::Dynamics), atM);
}

void TreeReactions::calc(const SimTK::State& s, const SimTK::Vector& udot,
                         const SimTK::Vector_<SimTK::SpatialVec>& applied, SimTK::Vector_<SimTK::SpatialVec>& atM) {
    const SimTK::SimbodyMatterSubsystem& matter = m_.matter;
    const int nb = matter.getNumBodies();
    matter.calcBodyAccelerationFromUDot(s, udot, A_GB_);
    F_Bo_.resize(nb);
    atM.resize(nb);
    // Each body's own required force about its origin, in Ground.
    for (SimTK::MobilizedBodyIndex b(1); b < nb; ++b) {
        const SimTK::MobilizedBody& B = matter.getMobilizedBody(b);
        const SimTK::Rotation& R = B.getBodyTransform(s).R();
        const SimTK::MassProperties& mp = B.getBodyMassProperties(s);
        const double mass = mp.getMass();
        const SimTK::Vec3 p_BoC = R * mp.getMassCenter();
        const SimTK::Inertia I_B = mp.calcInertia();  // about Bo, in B
        const SimTK::Vec3& w = B.getBodyAngularVelocity(s);
        const SimTK::Vec3& alpha = A_GB_[b][0];
        const SimTK::Vec3& a = A_GB_[b][1];
        const SimTK::Vec3 w_B = ~R * w;
        const SimTK::Vec3 Mb = I_B * (~R * alpha) + w_B % (I_B * w_B);
        const SimTK::Vec3 F = mass * (a + alpha % p_BoC + w % (w % p_BoC));
        const SimTK::Vec3 M = R * Mb + mass * (p_BoC % a);
        F_Bo_[b] = SimTK::SpatialVec(M - applied[b][0], F - applied[b][1]);
    }
    F_Bo_[0] = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
    // Tip to base (a parent's index is below its children's): subtree totals about each origin.
    for (int bi = nb - 1; bi >= 1; --bi) {
        const SimTK::MobilizedBodyIndex b(bi);
        const SimTK::MobilizedBody& B = matter.getMobilizedBody(b);
        const SimTK::MobilizedBody& P = B.getParentMobilizedBody();
        const SimTK::Vec3 p_PoBo = B.getBodyOriginLocation(s) - P.getBodyOriginLocation(s);
        SimTK::SpatialVec& Fp = F_Bo_[P.getMobilizedBodyIndex()];
        Fp[0] += F_Bo_[b][0] + p_PoBo % F_Bo_[b][1];
        Fp[1] += F_Bo_[b][1];
    }
    atM[0] = F_Bo_[0];
    for (SimTK::MobilizedBodyIndex b(1); b < nb; ++b) {
        const SimTK::MobilizedBody& B = matter.getMobilizedBody(b);
        const SimTK::Transform& X_GB = B.getBodyTransform(s);
        const SimTK::Vec3 p_MoBo = X_GB.p() - X_GB * B.getOutboardFrame(s).p();
        atM[b] = SimTK::SpatialVec(F_Bo_[b][0] + p_MoBo % F_Bo_[b][1], F_Bo_[b][1]);
    }
}

}  // namespace fsim::formulations::simbody
