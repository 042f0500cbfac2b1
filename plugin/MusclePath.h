#pragma once
/// @file MusclePath.h
/// The geometric path of one muscle: origin, any number of via points, insertion, each a station
/// fixed on a MobilizedBody; straight segments between consecutive points (paper Sec. 2.2).
///
/// With the points P_0 .. P_n located in Ground, the segment vectors d_i = p_GP(i+1) - p_GP(i),
/// their lengths |d_i| and unit vectors e_i = d_i / |d_i|:
///
///   L  = sum_i |d_i|                                      path length
///   L' = sum_i e_i . (v_GP(i+1) - v_GP(i))                lengthening speed
///
/// The same tension F acts in every segment, so at every point the applied force is the
/// difference of the unit vectors of its two adjacent segments times F (paper Eq. 4-6):
///
///   F_G(0) = F e_0,   F_G(i) = F (e_i - e_{i-1}) (via points),   F_G(n) = -F e_{n-1}
///
/// whose power is -F L' (virtual power), and whose generalized force on mobility u_j is
/// -F dL'/du_j: the moment arm about u_j is r_j = -dL'/du_j (= -dL/dq_j for a pin joint).
/// A segment shorter than 1e-12 m has no direction: it contributes nothing to L' or to the forces.
///
/// Wrapping surfaces (addWrap): a cylinder, sphere or ellipsoid fixed on a body, over which the
/// path between two consecutive points runs as the shortest path outside it (wrap/WrapPath.h and
/// wrap/WrapSurface.h: OpenSim's PathWrap rules). Such a segment becomes straight line, surface
/// path, straight line through the tangent points T1, T2; the polyline of points and tangent
/// points then follows the rules above, with a zero direction along the surface: the wrap's body
/// receives -F e at T1 and +F e' at T2 (e, e' the unit vectors of the straight pieces, into T1
/// and out of T2), and L' takes T1, T2 as material points of that body.
///
/// Only this header, FatigueMuscleSubsystem.h and MuscleWrapping.h of the plugin include Simbody.

#include <SimTKcommon.h>
#include <simbody/internal/MobilizedBody.h>

#include <array>
#include <memory>
#include <vector>

namespace fsim {

/// A scalar function of one generalized coordinate: a moving point's location component [m] as a
/// function of q (MusclePath::setMoving).
class PathPointFunction {
public:
    virtual ~PathPointFunction() = default;
    virtual double value(double q) const = 0;
    virtual double derivative(double q) const = 0;  ///< d value / dq
};

/// One path point: station p_BS (in the body frame B) fixed on a mobilized body. A conditional
/// point (MusclePath::setCondition) is part of the path only while generalized coordinate
/// `conditionQ` of mobilizer `conditionMobod` lies in [activeLo, activeHi].
struct MusclePathPoint {
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 p_BS;
    SimTK::MobilizedBodyIndex conditionMobod;
    int conditionQ = -1;  ///< -1: always part of the path
    double activeLo = 0, activeHi = 0;
    /// A moving point (MusclePath::setMoving): p_BS component k = location[k](q), q generalized
    /// coordinate `movingQ` of mobilizer `movingMobod` (whose q' is its u, as for a pin or a
    /// universal joint).
    SimTK::MobilizedBodyIndex movingMobod;
    int movingQ = -1;  ///< -1: fixed at p_BS
    std::array<std::shared_ptr<const PathPointFunction>, 3> location;
};

/// A wrapping surface on a mobilized body: frame W at X_BW in the body (its origin the surface's
/// centre, a cylinder's axis along W's z); dimensions in m; the quadrant (axis 0, 1, 2 of W with
/// sign +-1, or -1 for none) as wrap::Quadrant; `rangeBegin`, `rangeEnd` the 1-based path points
/// whose segments it may wrap (-1: the first / the last).
struct MusclePathWrap {
    enum class Shape { Cylinder, Sphere, Ellipsoid };
    Shape shape = Shape::Cylinder;
    SimTK::MobilizedBodyIndex body;
    SimTK::Transform X_BW;
    double radius = 0, length = 0;    ///< cylinder (radius, length), sphere (radius)
    SimTK::Vec3 dimensions{0, 0, 0};  ///< ellipsoid semi-axes along W's x, y, z
    int quadrantAxis = -1, quadrantSign = 0;
    int rangeBegin = -1, rangeEnd = -1;
};

/// An ordered list of path points, origin first, insertion last. A value type: it holds body
/// indices, not bodies, and is checked against the system when the muscle is added to a
/// FatigueMuscleSubsystem (at least two points; every body in that subsystem's system).
class MusclePath {
public:
    MusclePath() = default;
    /// Origin p_BO on body `origin` and insertion p_BI on body `insertion`; add via points between
    /// them with addViaPoint().
    MusclePath(const SimTK::MobilizedBody& origin, const SimTK::Vec3& p_BO, const SimTK::MobilizedBody& insertion,
               const SimTK::Vec3& p_BI);

    /// Append a point at the end of the path (use for building a path point by point, origin
    /// first).
    MusclePath& addPoint(const SimTK::MobilizedBody& body, const SimTK::Vec3& p_BS);
    /// Insert a via point just before the insertion (the last point); needs a path of at least
    /// two points.
    MusclePath& addViaPoint(const SimTK::MobilizedBody& body, const SimTK::Vec3& p_BS);

    /// A wrapping surface on `body` (applied in the order added; the surface's values are checked
    /// when the muscle is added to a subsystem).
    MusclePath& addWrap(const SimTK::MobilizedBody& body, MusclePathWrap wrap);
    /// Makes point `i` (not the origin or the insertion) conditional: part of the path only while
    /// q `which` of `mobod` lies in [lo, hi]. Throws std::invalid_argument otherwise or if lo >= hi.
    MusclePath& setCondition(int i, const SimTK::MobilizedBody& mobod, int which, double lo, double hi);
    bool hasConditions() const;
    /// Makes point `i` move on its body: p_BS component k = location[k](q `which` of `mobod`), a
    /// mobilizer with q' = u (pin, universal). Its velocity then has the term (dp_BS/dq) u, and a
    /// tension's force F at it does work on that mobility too: the generalized force F . R_GB
    /// dp_BS/dq. Throws std::invalid_argument for a missing function.
    MusclePath& setMoving(int i, const SimTK::MobilizedBody& mobod, int which,
                          std::array<std::shared_ptr<const PathPointFunction>, 3> location);
    bool hasMovingPoints() const;
    int getNumWraps() const { return int(wraps_.size()); }
    const std::vector<MusclePathWrap>& getWraps() const { return wraps_; }
    const std::vector<SimTK::MobilizedBody>& getWrapBodies() const { return wrapBodies_; }

    int getNumPoints() const { return int(points_.size()); }
    const MusclePathPoint& getPoint(int i) const { return points_.at(i); }
    const std::vector<MusclePathPoint>& getPoints() const { return points_; }

    /// For validation: the bodies as given (handles refer to the bodies of some matter subsystem).
    const std::vector<SimTK::MobilizedBody>& getBodies() const { return bodies_; }

private:
    std::vector<MusclePathPoint> points_;
    std::vector<SimTK::MobilizedBody> bodies_;  // parallel to points_, kept for checks only
    std::vector<MusclePathWrap> wraps_;
    std::vector<SimTK::MobilizedBody> wrapBodies_;  // parallel to wraps_, kept for checks only
};

/// Geometry helpers shared by the subsystem (no caching, no allocation). Points are given in
/// Ground; e_G receives the segment unit vectors (zero for a degenerate segment).
namespace path_geometry {
/// Fills e_G[i] (size n-1) and returns the path length L.
double calcLengthAndDirections(const SimTK::Vec3* p_GP, int n, SimTK::Vec3* e_G);
/// Lengthening speed L' from the point velocities v_GP and the directions of
/// calcLengthAndDirections.
double calcLengtheningSpeed(const SimTK::Vec3* v_GP, const SimTK::Vec3* e_G, int n);
/// Force on point i (0 <= i < n) of a path with tension F (paper Eq. 4-6).
inline SimTK::Vec3 calcPointForce(const SimTK::Vec3* e_G, int n, int i, double tension) {
    SimTK::Vec3 f(0);
    if (i < n - 1) f += e_G[i];
    if (i > 0) f -= e_G[i - 1];
    return tension * f;
}
}  // namespace path_geometry

}  // namespace fsim
