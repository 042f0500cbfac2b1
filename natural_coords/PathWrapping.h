#pragma once
/// @file PathWrapping.h
/// Wrapped muscle paths in natural coordinates: a muscle's PathWrap surfaces (Model.h) as wrap/
/// surfaces, placed in ground from the natural coordinates of their bodies, and the path's
/// polyline of points and tangent points (wrap/WrapPath.h). A tangent point T on body b is the
/// body point with local coordinates p = E^-1 (T - r) (E = [e1 e2 e3], so r + E p = T exactly);
/// it then moves, and takes its share of the tension, as a point of b (Forces.h).

#include "natural_coords/Model.h"
#include "wrap/WrapPath.h"

#include <Eigen/Core>

#include <vector>

namespace fsim::nc {

/// The wrap/ surface of a PathWrap; std::invalid_argument for a bad dimension or quadrant.
wrap::Surface makeSurface(const PathWrap& w);

/// One point of the polyline, as the forces need it.
struct PolylineBodyPoint {
    int body = kGround;
    Vec3 local{0, 0, 0};  ///< body-frame coordinates [m]
    int pathPoint = -1;   ///< the path point it is, or -1 for a tangent point
};

/// One muscle's workspace for a path with wraps or conditional points, sized once (Data's
/// constructor), reused every evaluation.
struct MuscleWrapWork {
    std::vector<wrap::PlacedSurface> surfaces;
    std::vector<wrap::PathVertex> vertices;  ///< the active points (room for all)
    std::vector<int> vertexPoint;            ///< per active point, its index in the path
    std::vector<char> active;                ///< per path point, set by the caller
    std::vector<Vec3> local;                 ///< per path point: its body coordinates now (caller)
    wrap::PathGeometry geometry;
    wrap::PathPolyline polyline;
    std::vector<PolylineBodyPoint> points;  ///< parallel to polyline.points
};

MuscleWrapWork makeMuscleWrapWork(const Muscle& muscle);

/// The path of `muscle` (wraps, conditional points) for body coordinates q [12 nb]: its path
/// points' ground positions `pathPos` given, work.active saying which points are part of the
/// path and work.local where each one is on its body; fills work.polyline and work.points and
/// returns L [m].
/// std::runtime_error from wrap/ when an ellipsoid's shortest path is not found.
double calcWrappedPath(const Muscle& muscle, const Eigen::VectorXd& q, const Eigen::Vector3d* pathPos,
                       MuscleWrapWork& work);

}  // namespace fsim::nc
