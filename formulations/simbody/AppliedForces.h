#pragma once
/// @file AppliedForces.h
/// Gravity and the description's point and external loads as one Simbody force subsystem, in
/// place of a GeneralForceSubsystem holding Force::UniformGravity and a Force::Custom per load.
///
/// The forces are Simbody's: each body's weight m g at its mass centre (F_G += (R_GB c_B x m g,
/// m g), as Force::UniformGravity), a point load F(t) = scale(t) F at station p_B (F_G +=
/// ((R_GB p_B) x F, F), as MobilizedBody::applyForceToBodyPoint), a measured external load as
/// ExternalLoadForce; the potential energy is gravity's, -sum m g . p_com_G (zero height 0), plus
/// a constant (addConstantPotentialEnergy). They are added in that order, straight into the
/// system's Dynamics-stage body forces, so the sums are those of the general subsystem.
///
/// What it saves is the general subsystem's bookkeeping per realization: a realize call per
/// stage that walks its force elements, a force cache per stage copied into the next, a task
/// through Simbody's ParallelExecutor for the element calls, and the elements' handle lookups
/// (bench/formulations/README.md, "Forward dynamics", has its cost). Masses and mass centres are the
/// builder's (read once at topology; the formulation never changes them in a State).

#include "model/ModelDescription.h"

#include <Simbody.h>

#include <vector>

namespace fsim::formulations::simbody {

class AppliedForceSubsystem : public SimTK::ForceSubsystem {
public:
    explicit AppliedForceSubsystem(SimTK::MultibodySystem& system);

    /// g [m/s^2] in ground axes, applied to every mobilized body but Ground. Before realizeTopology.
    void setGravity(const SimTK::Vec3& g);
    /// scale(t) * load.force at load.point of `body` (ground or body axes as load.frame).
    void addPointLoad(SimTK::MobilizedBodyIndex body, const model::PointLoad& load);
    /// A measured external load (model::ExternalLoad): F(t) at the material point of `body` that
    /// coincides with P(t) given in `pointFrame`, F and the couple T(t) in `forceFrame`'s axes.
    void addExternalLoad(SimTK::MobilizedBodyIndex body, SimTK::MobilizedBodyIndex forceFrame,
                         SimTK::MobilizedBodyIndex pointFrame, const model::ExternalLoad& load);
    /// A constant added to the potential energy [J] (e.g. the weight of a body folded into Ground).
    void addConstantPotentialEnergy(double pe);

    class Guts;

private:
    Guts& updGuts();
};

}  // namespace fsim::formulations::simbody
