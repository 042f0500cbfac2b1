// Wrapping surfaces on bodies described by natural coordinates.
#include "natural_coords/PathWrapping.h"

#include <Eigen/LU>

namespace fsim::nc {

namespace {
Eigen::Vector3d toE(const Vec3& v) { return {v[0], v[1], v[2]}; }
}  // namespace

wrap::Surface makeSurface(const PathWrap& w) {
    wrap::Quadrant q;
    q.axis = w.quadrantAxis;
    q.sign = w.quadrantSign;
    switch (w.shape) {
        case PathWrap::Shape::Cylinder:
            return wrap::WrapCylinder(w.radius, w.length, q);
        case PathWrap::Shape::Sphere:
            return wrap::WrapSphere(w.radius, q);
        case PathWrap::Shape::Ellipsoid:
            break;
    }
    return wrap::WrapEllipsoid(toE(w.dimensions), q);
}

MuscleWrapWork makeMuscleWrapWork(const Muscle& mu) {
    MuscleWrapWork w;
    for (const PathWrap& pw : mu.wraps) {
        wrap::PlacedSurface ps{makeSurface(pw)};
        ps.rangeBegin = pw.rangeBegin;
        ps.rangeEnd = pw.rangeEnd;
        w.surfaces.push_back(ps);
    }
    const std::size_t n = mu.path.size(), np = n + 2 * mu.wraps.size();
    w.vertices.resize(n);
    w.vertexPoint.resize(n);
    w.active.assign(n, 1);
    w.local.resize(n);
    for (std::size_t i = 0; i < n; ++i) w.local[i] = mu.path[i].point;
    w.geometry.segments.reserve(n);
    w.geometry.surfaceOfSegment.reserve(n);
    w.geometry.dL_dVertex.reserve(n);
    w.polyline.points.reserve(np);
    w.polyline.directions.reserve(np);
    w.points.reserve(np);
    return w;
}

double calcWrappedPath(const Muscle& mu, const Eigen::VectorXd& q, const Eigen::Vector3d* pathPos, MuscleWrapWork& w) {
    const int n = static_cast<int>(mu.path.size());
    int nv = 0;
    for (int i = 0; i < n; ++i) {
        if (!w.active[i]) continue;
        w.vertices[nv] = {pathPos[i], i + 1};
        w.vertexPoint[nv++] = i;
    }
    auto frame = [&](int body, Eigen::Matrix3d& E, Eigen::Vector3d& r) {
        if (body < 0) {
            E.setIdentity();
            r.setZero();
            return;
        }
        r = q.segment<3>(12 * body);
        for (int k = 0; k < 3; ++k) E.col(k) = q.segment<3>(12 * body + 3 + 3 * k);
    };
    const int ns = static_cast<int>(mu.wraps.size());
    for (int k = 0; k < ns; ++k) {
        const PathWrap& pw = mu.wraps[k];
        Eigen::Matrix3d E, R_BW;
        Eigen::Vector3d r;
        frame(pw.body, E, r);
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) R_BW(a, b) = pw.rotation[a][b];
        w.surfaces[k].R_FW = E * R_BW;
        w.surfaces[k].p_FW = r + E * toE(pw.translation);
    }
    wrap::calcPathGeometry(w.vertices.data(), nv, w.surfaces.data(), ns, w.geometry);
    wrap::calcPathPolyline(w.geometry, w.vertices.data(), nv, w.polyline);
    w.points.resize(w.polyline.points.size());
    for (std::size_t k = 0; k < w.polyline.points.size(); ++k) {
        const wrap::PolylinePoint& pp = w.polyline.points[k];
        if (pp.vertex >= 0) {
            const int i = w.vertexPoint[pp.vertex];
            w.points[k] = {mu.path[static_cast<std::size_t>(i)].body, w.local[static_cast<std::size_t>(i)], i};
            continue;
        }
        const int body = mu.wraps[pp.surface].body;
        Eigen::Matrix3d E;
        Eigen::Vector3d r;
        frame(body, E, r);
        const Eigen::Vector3d local = E.lu().solve(pp.p_F - r);
        w.points[k] = {body, {local[0], local[1], local[2]}, -1};
    }
    return w.geometry.length;
}

}  // namespace fsim::nc
