#pragma once
/// @file MuscleWrapping.h
/// The plugin's side of wrapped muscle paths (MusclePath.h): the wrap/ surfaces of one muscle
/// placed in Ground at the current poses, and the path's polyline of points and tangent points
/// written into the subsystem's flattened position cache. Internal to the plugin; it includes
/// both Simbody and Eigen (through wrap/), so it never says `using namespace SimTK` at namespace
/// scope (docs/simbody-traps.md).

#include "plugin/MusclePath.h"
#include "wrap/WrapPath.h"

#include <simbody/internal/SimbodyMatterSubsystem.h>

#include <vector>

namespace fsim::plugin_detail {

/// One muscle's workspace for a path with wraps or conditional points: sized once, reused at every
/// position realization.
struct MuscleWrapWork {
    std::vector<wrap::PlacedSurface> surfaces;  ///< placed in Ground at each realization
    std::vector<SimTK::MobilizedBodyIndex> surfaceBody;
    std::vector<SimTK::Transform> X_BW;
    std::vector<wrap::PathVertex> vertices;  ///< the active points (room for all)
    std::vector<int> vertexPoint;            ///< per active point, its index in the path
    std::vector<MusclePathPoint> points;     ///< the path's points with their conditions
    wrap::PathGeometry geometry;
    wrap::PathPolyline polyline;
};

/// The surfaces of `path`; std::invalid_argument (from wrap/) for a non-positive dimension or a
/// cylinder's quadrant along its own axis.
MuscleWrapWork makeMuscleWrapWork(const MusclePath& path);

/// The wrapped path of one muscle: from its n points (p_GP in Ground, on bodies pointBody with
/// body-origin-to-point vectors p_BP_G; a moving point's dp_G/dq and u, else 0 and -1), those of
/// them active at `s` (a conditional point's
/// coordinate inside its range), to its polyline, written to the eff* arrays (room for
/// n + 2 * wraps points); returns L and sets effCount. std::runtime_error from wrap/ when an
/// ellipsoid's shortest path is not found.
double calcWrappedPath(MuscleWrapWork& work, const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                       const SimTK::Vec3* p_GP, const SimTK::MobilizedBodyIndex* pointBody, const SimTK::Vec3* p_BP_G,
                       const SimTK::Vec3* dp_G, const int* pointU, int n, SimTK::MobilizedBodyIndex* effBody,
                       SimTK::Vec3* effP_GP, SimTK::Vec3* effP_BP_G, SimTK::Vec3* effE_G, SimTK::Vec3* effDp_G,
                       int* effU, int& effCount);

}  // namespace fsim::plugin_detail
