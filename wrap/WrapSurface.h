#pragma once
/// @file WrapSurface.h
/// Wrapping surfaces for muscle paths: a cylinder, a sphere and an ellipsoid, each in its own frame W
/// (origin at the centre, the cylinder's axis along z). For one path segment from P to S, given in
/// W, a surface says whether the segment wraps and, if it does, where the path touches the surface
/// (tangent points T1, T2), the length of the wrapped segment
///
///     L = |T1 - P| + l_surface(T1, T2) + |S - T2|,
///
/// and the derivatives dL/dP, dL/dS. The wrapped segment is the shortest path from P to S that stays
/// outside the surface and passes on the side the `quadrant` allows: straight to T1, along a geodesic
/// of the surface to T2, straight to S. Because that path is a shortest path, the first variation
/// of its length with respect to an end point is the unit vector along the path at that end
/// (the tangent points' own motion does not contribute):
///
///     dL/dP = (P - T1) / |P - T1|,   dL/dS = (S - T2) / |S - T2|.
///
/// Forces: a path under tension F (N) pulls P with -F dL/dP, S with -F dL/dS, and pushes the
/// surface with F dL/dP at T1 and F dL/dS at T2 (the resultant and moment of the frictionless
/// contact pressure, by the equilibrium of the massless wrapped piece). Units are the caller's
/// (the project uses metres).
///
/// Geometry conventions are OpenSim's: the cylinder is centred on W's origin with its axis along z
/// and `length` along it; the ellipsoid's `dimensions` are its three semi-axes along x, y, z.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace fsim::wrap {

using Vec3 = Eigen::Vector3d;

/// Which side of the surface the path may pass on (OpenSim's `quadrant`): `All` leaves it free
/// (the path wraps only when the straight segment would pass through the surface); the others
/// force the path to pass on the half-space where that coordinate of W has that sign, wrapping
/// even when the straight segment misses the surface but runs on the forbidden side.
struct Quadrant {
    int axis = -1;  ///< 0, 1, 2 for x, y, z; -1 for no constraint ("all").
    int sign = 0;   ///< +1 or -1; 0 for no constraint.
    bool isConstrained() const { return axis >= 0; }
    /// Parses OpenSim's strings: "all", "+x", "x" (same as "+x"), "-x", and the same for y and z.
    /// Throws std::invalid_argument naming the text for anything else.
    static Quadrant parse(const std::string& text);
    /// "all", "+x", "-y", ... (the canonical spelling).
    std::string toString() const;
};

/// What wrapping one segment gives. When `wraps` is false only `length` (= |S - P|) and the
/// derivatives (the straight segment's) are set, and `touchesSurface` says nothing.
struct SegmentWrap {
    bool wraps = false;
    /// True when the straight segment P-S itself passes through the surface (OpenSim's
    /// "mandatory" wrap); false for a wrap forced only by the quadrant.
    bool straightLineIntersects = false;
    /// True when P or S lies inside the surface: no wrapping is computed (as OpenSim does).
    bool endPointInside = false;
    Vec3 p_WT1 = Vec3::Zero();  ///< first tangent point (on the P side), in W
    Vec3 p_WT2 = Vec3::Zero();  ///< second tangent point (on the S side), in W
    double surfaceLength = 0;   ///< length of the geodesic from T1 to T2 on the surface
    double length = 0;          ///< the whole segment's length L (straight |S - P| when not wrapping)
    Vec3 dL_dP = Vec3::Zero();  ///< dL/dP, a unit vector (dimensionless)
    Vec3 dL_dS = Vec3::Zero();  ///< dL/dS, a unit vector (dimensionless)
};

/// The straight segment's result: length |S - P|, derivatives -/+ (S - P)/|S - P|.
SegmentWrap calcStraightSegment(const Vec3& p_WP, const Vec3& p_WS);

/// Given `surfaceLength` and the tangent points, sets `wraps`, L = |T1 - P| + surfaceLength + |S - T2|
/// and the unit derivatives dL/dP = (P - T1)/|P - T1|, dL/dS = (S - T2)/|S - T2|.
void completeWrappedSegment(SegmentWrap& r, const Vec3& p_WP, const Vec3& p_WS);

/// A circular cylinder of `radius` around W's z axis, `length` long, centred on W's origin.
class WrapCylinder {
public:
    /// radius > 0 and length > 0 (m); the quadrant may not be ±z (the cylinder's own axis).
    /// Throws std::invalid_argument otherwise.
    WrapCylinder(double radius, double length, Quadrant quadrant = {});
    double getRadius() const { return m_radius; }
    double getLength() const { return m_length; }
    const Quadrant& getQuadrant() const { return m_quadrant; }

    /// Wraps the segment P-S (in W) over the cylinder. In the xy plane the path is tangent line,
    /// circular arc of angle theta, tangent line (planar lengths a1 = sqrt(|p|^2 - R^2),
    /// R theta, a2); unrolled, the tangent planes and the cylinder form one developable surface on
    /// which the shortest path is straight, so z grows linearly with the planar arc length:
    ///     L = sqrt((a1 + R theta + a2)^2 + (S_z - P_z)^2),
    /// and the surface part is a helix. With theta = (angular distance from p to s in the wrap
    /// direction) - acos(R/|p|) - acos(R/|s|), the segment wraps when theta > 0, so L is continuous
    /// when the path starts and stops touching. As in OpenSim, no wrap when both tangent points lie
    /// beyond the cylinder's ends (|z| > length/2) or when P or S is inside the cylinder.
    SegmentWrap calcWrap(const Vec3& p_WP, const Vec3& p_WS) const;

private:
    double m_radius, m_length;
    Quadrant m_quadrant;
};

/// A sphere of `radius` centred on W's origin.
class WrapSphere {
public:
    /// radius > 0 (m); throws std::invalid_argument otherwise.
    explicit WrapSphere(double radius, Quadrant quadrant = {});
    double getRadius() const { return m_radius; }
    const Quadrant& getQuadrant() const { return m_quadrant; }

    /// Wraps P-S over the sphere along a great circle in the plane through P, S and the centre:
    ///     L = sqrt(|P|^2 - R^2) + R theta + sqrt(|S|^2 - R^2),
    ///     theta = Delta - acos(R/|P|) - acos(R/|S|)   (the short way, Delta = angle(P, S)),
    /// or with 2 pi - Delta when the quadrant sends the path the long way round. Wraps when
    /// theta > 0. When P, S and the centre are collinear the plane is chosen to contain the
    /// quadrant's axis (or any plane when unconstrained: all give the same length).
    SegmentWrap calcWrap(const Vec3& p_WP, const Vec3& p_WS) const;

private:
    double m_radius;
    Quadrant m_quadrant;
};

/// An ellipsoid with semi-axes `dimensions` (a, b, c) along W's x, y, z.
class WrapEllipsoid {
public:
    /// All semi-axes > 0 (m). `geodesicSteps` is the number of Runge-Kutta steps along the
    /// surface geodesic (the refinement; the error falls as steps^-4). Throws
    /// std::invalid_argument on a non-positive semi-axis or fewer than 4 steps.
    WrapEllipsoid(const Vec3& dimensions, Quadrant quadrant = {}, int geodesicSteps = 200);
    const Vec3& getDimensions() const { return m_dim; }
    const Quadrant& getQuadrant() const { return m_quadrant; }
    int getGeodesicSteps() const { return m_steps; }

    /// Wraps P-S over the ellipsoid. Whether it wraps, and on which side, is decided exactly in the
    /// affine image where the ellipsoid is the unit sphere (the map x -> x/(a,b,c) keeps lines,
    /// intersections and the signs of coordinates). The shortest path is then found by a Newton
    /// solve on the tangency conditions: unknowns T1 (2 surface coordinates) and the geodesic's
    /// length l; the geodesic leaves T1 along T1 - P and is integrated (RK4, unit speed,
    /// x'' = -(x'^T D^-2 x') D^-2 x / |D^-2 x|^2 with D = diag(a,b,c)); residuals: T1 - P tangent
    /// at T1, S - T2 tangent at T2 and along the geodesic's arriving direction. The image of the
    /// sphere solution is the starting guess; where Newton stalls there, it restarts from a fixed
    /// list of nearby starts. Throws std::runtime_error if none converges (it names the points).
    SegmentWrap calcWrap(const Vec3& p_WP, const Vec3& p_WS) const;

private:
    Vec3 m_dim;
    Quadrant m_quadrant;
    int m_steps;
};

}  // namespace fsim::wrap
