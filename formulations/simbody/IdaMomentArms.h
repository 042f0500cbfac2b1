#pragma once
/// @file IdaMomentArms.h
/// Moment arms of every muscle of a built Simbody model (SimbodyBuilder.h) about only the
/// mobilities its tension can move, for the static-optimization frame builder (SimbodyIda.cpp;
/// O(N) per frame on a chain, bench/formulations benchmark 3).
///
/// A muscle's unit tension applies f_i = e_i - e_{i-1} at the points P_i of its polyline (its
/// path points and, where it wraps, the tangent points on the wrap's body; MusclePath.h,
/// FatigueMuscleSubsystem::getPathPolyline). These forces are internal: they sum to zero and so do
/// their moments. Mobilizer A's generalised force per unit u_k is the power of the forces under
/// the velocity field that u_k = 1 alone produces; with H_k = (w_k, v_k) the column of A's hinge
/// matrix H_PB_G (MobilizedBody::getHCol), every body outboard of A moves rigidly with A's
/// origin Ao:
///
///   r_k = sum_{P_i outboard of A} f_i . (v_k + w_k x (p_Pi - p_Ao))
///       = sum_i  v_k . f_i + w_k . ((p_Pi - p_Ao) x f_i)
///
/// which is exactly the row u_k of J^T F (FatigueMuscleSubsystem::calcMomentArm). For a
/// mobilizer that is inboard of (or is the mobilizer of) the lowest common ancestor of all the
/// path's bodies (its points' and its wraps'), every point is outboard and the sum vanishes: the
/// muscle spans only the mobilities on the tree paths from those bodies up to (not including)
/// that ancestor. A moving point adds f . dp_G/dq on the mobility it follows (MusclePath.h). The
/// cost per muscle is O(polyline points x spanned mobilities), with no allocation per frame.
///
/// Only mobilities that are description coordinates (CoordinateMap, tree joints) are reported,
/// as the frame builder uses them.

#include "formulations/simbody/SimbodyBuilder.h"

#include <vector>

namespace fsim::formulations::simbody {

class IdaMomentArms {
public:
    /// Topology from the built model; `s` must be realized to Model stage at least (u indices).
    IdaMomentArms(const SimbodyModel& m, const SimTK::State& s);

    int numMuscles() const { return int(muscles_.size()); }
    int numU() const { return nu_; }
    /// System u indices (ascending) of the mobilities muscle `j` spans.
    const std::vector<int>& spannedU(int j) const { return muscles_[j].u; }
    /// Does muscle j span system mobility u?
    bool spans(int j, int u) const;

    /// Recompute every muscle's moment arms at `s` (Position stage realized).
    void update(const SimTK::State& s);
    /// Moment arms of muscle j after update(), parallel to spannedU(j) [m per unit u].
    const double* values(int j) const { return values_.data() + muscles_[j].valueOffset; }

private:
    struct Term {   // one (body, spanned mobility) pair
        int u;      // system u index
        int local;  // index into spannedU / values
        int mobod;  // the mobilizer owning u (its origin is the lever's base)
    };
    struct Muscle {
        std::vector<SimTK::MobilizedBodyIndex> bodies;  // the path's bodies (points and wraps)
        std::vector<int> firstTerm;                     // per body, into terms (one more entry)
        std::vector<int> u;
        std::vector<Term> terms;
        int valueOffset = 0;
    };
    const SimbodyModel& m_;
    int nu_ = 0;
    std::vector<Muscle> muscles_;
    // Per frame, preallocated.
    std::vector<SimTK::Vec3> origin_;                // per mobilized body
    std::vector<SimTK::SpatialVec> H_;               // per system u
    std::vector<char> hNeeded_;                      // per system u
    std::vector<SimTK::MobilizedBodyIndex> uMobod_;  // per system u
    std::vector<int> uLocal_;                        // per system u: index within its mobilizer
    std::vector<double> values_;
};

}  // namespace fsim::formulations::simbody
