#pragma once
/// @file IdaReactions.h
/// Mobilizer reaction forces of a tree from known generalised accelerations, without Simbody's
/// constrained acceleration solve. The IDA system holds one
/// Constraint::PrescribedMotion per driver; realizing it to Acceleration solves for their
/// multipliers with a dense operator G M^-1 G^T (calcGMInvGt, O(drivers x N) to build, cubic to
/// factor), once per frame only to report the reactions. When every mobility is driven the motion
/// already fixes udot, and the reactions follow from Newton-Euler on the bodies, tip to base:
///
///   F_B = sum over the subtree of B of (I_b A_b + gyroscopic_b - F_applied_b)
///
/// about each body's origin, shifted to the mobilizer's M origin: the force the parent exerts on
/// B's subtree across the mobilizer, the mobility (and driver-constraint) forces of that
/// mobilizer included, as SimbodyMatterSubsystem::calcMobilizerReactionForces reports it.
/// O(N) per call, no allocation after the first.

#include "formulations/simbody/SimbodyBuilder.h"

namespace fsim::formulations::simbody {

class TreeReactions {
public:
    explicit TreeReactions(const SimbodyModel& m) : m_(m) {}
    /// `s` realized to Dynamics (the applied forces of the solved activations), `udot` the
    /// generalised accelerations of the motion. Fills atM as calcMobilizerReactionForces does
    /// (one entry per mobilized body, Ground's zero-based entry the base bodies' total).
    void calc(const SimTK::State& s, const SimTK::Vector& udot, SimTK::Vector_<SimTK::SpatialVec>& atM);
    /// The same with the applied body forces given (per mobilized body, in Ground, about the body
    /// origins) instead of read from `s`, which then needs Stage::Velocity only.
    void calc(const SimTK::State& s, const SimTK::Vector& udot, const SimTK::Vector_<SimTK::SpatialVec>& applied,
              SimTK::Vector_<SimTK::SpatialVec>& atM);

private:
    const SimbodyModel& m_;
    SimTK::Vector_<SimTK::SpatialVec> A_GB_, F_Bo_;
};

}  // namespace fsim::formulations::simbody
