#pragma once
/// @file WrapPath.h
/// A muscle path through points with wrapping surfaces, all in one frame F (e.g. ground), with
/// OpenSim's PathWrap semantics for which segment a surface wraps.
///
/// `range` (OpenSim's PathWrap `range`, two 1-based indices into the muscle's full list of path
/// points, a value < 1 meaning the first or the last point) limits a surface to the segments between
/// the active points inside the range. Among those segments the surface wraps the first one whose
/// straight line passes through it; if none does, the one (wrapped only because of its quadrant)
/// whose length grows least. Surfaces are applied in their listed order, each to a segment no
/// earlier surface has taken: a segment is wrapped by at most one surface.
///
/// The path length is the sum of its segments, L = sum_k L_k, and its gradient with respect to
/// each point is the sum of the unit vectors of the segments meeting there (WrapSurface.h): the
/// tension F pulls point i with -F dL/dp_i, and each wrapping surface receives F dL/dP at T1 and
/// F dL/dS at T2.

#include "wrap/WrapSurface.h"

#include <Eigen/Core>

#include <variant>
#include <vector>

namespace fsim::wrap {

using Surface = std::variant<WrapCylinder, WrapSphere, WrapEllipsoid>;

/// A surface placed in F: p_F = R_FW p_W + p_FW.
struct PlacedSurface {
    Surface surface;
    Eigen::Matrix3d R_FW = Eigen::Matrix3d::Identity();
    Vec3 p_FW = Vec3::Zero();
    int rangeBegin = -1;  ///< 1-based index of the first path point it may wrap from (< 1: the first)
    int rangeEnd = -1;    ///< 1-based index of the last path point it may wrap to (< 1: the last)

    /// Wraps the segment P-S given in F; the result's points and derivatives are in F.
    SegmentWrap calcWrapInF(const Vec3& p_FP, const Vec3& p_FS) const;
};

/// One active path point: its location in F and its 1-based index in the full path-point list.
struct PathVertex {
    Vec3 p_FV;
    int index;
};

struct PathGeometry {
    double length = 0;                  ///< L (m)
    std::vector<Vec3> dL_dVertex;       ///< dL/dp_i for each vertex (unit-free)
    std::vector<SegmentWrap> segments;  ///< one per segment i -> i+1, in F
    std::vector<int> surfaceOfSegment;  ///< index into the surfaces, or -1 (straight)
};

/// The path's length, gradient and per-segment wrapping. Throws std::invalid_argument with fewer
/// than two vertices.
PathGeometry calcPathGeometry(const std::vector<PathVertex>& vertices, const std::vector<PlacedSurface>& surfaces);
/// The same into `out`, reusing its storage: once `out` has held a path of as many vertices, no
/// allocation (the form for a dynamics loop).
void calcPathGeometry(const PathVertex* vertices, int numVertices, const PlacedSurface* surfaces, int numSurfaces,
                      PathGeometry& out);

/// The wrapped path as one polyline for the dynamics: the vertices and, inside each wrapped
/// segment, its two tangent points, with the unit vector of every piece between consecutive
/// points (zero along a surface, where the path lies on it). With the points moving as material
/// points of their bodies (a tangent point as the point of the surface's body where it lies),
///     L' = sum_k direction_k . (v_{k+1} - v_k),
/// and a tension F applies F (direction_k - direction_{k-1}) at point k (direction_{-1} =
/// direction_last = 0): F dL/dP's opposite at the vertices, F dL/dP at T1 and F dL/dS at T2 of each
/// surface, whose power is -F L'.
struct PolylinePoint {
    Vec3 p_F = Vec3::Zero();
    int vertex = -1;   ///< index into the vertices, or -1 for a tangent point
    int surface = -1;  ///< index into the surfaces for a tangent point, else -1
};
struct PathPolyline {
    std::vector<PolylinePoint> points;
    std::vector<Vec3> directions;  ///< one per piece (points.size() - 1), unit or zero
};

/// The polyline of a path geometry computed from these vertices, into `out` (storage reused). A
/// straight piece shorter than 1e-12 gets a zero direction.
void calcPathPolyline(const PathGeometry& geometry, const PathVertex* vertices, int numVertices, PathPolyline& out);

}  // namespace fsim::wrap
