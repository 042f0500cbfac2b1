// Wrapped muscle paths in the plugin: wrap/ surfaces on mobilized bodies, placed in Ground.
#include "plugin/MuscleWrapping.h"

#include <simbody/internal/MobilizedBody.h>

namespace fsim::plugin_detail {

namespace {
wrap::Vec3 toEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Vec3 toSimTK(const wrap::Vec3& v) { return {v[0], v[1], v[2]}; }
}  // namespace

MuscleWrapWork makeMuscleWrapWork(const MusclePath& path) {
    MuscleWrapWork w;
    for (const MusclePathWrap& pw : path.getWraps()) {
        wrap::Quadrant q;
        q.axis = pw.quadrantAxis;
        q.sign = pw.quadrantSign;
        wrap::PlacedSurface ps{wrap::WrapSphere(1.0)};
        switch (pw.shape) {
            case MusclePathWrap::Shape::Cylinder:
                ps.surface = wrap::WrapCylinder(pw.radius, pw.length, q);
                break;
            case MusclePathWrap::Shape::Sphere:
                ps.surface = wrap::WrapSphere(pw.radius, q);
                break;
            case MusclePathWrap::Shape::Ellipsoid:
                ps.surface = wrap::WrapEllipsoid(toEigen(pw.dimensions), q);
                break;
        }
        ps.rangeBegin = pw.rangeBegin;
        ps.rangeEnd = pw.rangeEnd;
        w.surfaces.push_back(ps);
        w.surfaceBody.push_back(pw.body);
        w.X_BW.push_back(pw.X_BW);
    }
    const int n = path.getNumPoints();
    w.vertices.resize(n);
    w.vertexPoint.resize(n);
    w.points = path.getPoints();
    // Reserve the largest sizes once, so that the realizations do not allocate.
    w.geometry.segments.reserve(n);
    w.geometry.surfaceOfSegment.reserve(n);
    w.geometry.dL_dVertex.reserve(n);
    w.polyline.points.reserve(n + 2 * w.surfaces.size());
    w.polyline.directions.reserve(n + 2 * w.surfaces.size());
    return w;
}

double calcWrappedPath(MuscleWrapWork& w, const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                       const SimTK::Vec3* p_GP, const SimTK::MobilizedBodyIndex* pointBody, const SimTK::Vec3* p_BP_G,
                       const SimTK::Vec3* dp_G, const int* pointU, int n, SimTK::MobilizedBodyIndex* effBody,
                       SimTK::Vec3* effP_GP, SimTK::Vec3* effP_BP_G, SimTK::Vec3* effE_G, SimTK::Vec3* effDp_G,
                       int* effU, int& effCount) {
    int nv = 0;
    for (int i = 0; i < n; ++i) {
        const MusclePathPoint& p = w.points[i];
        if (p.conditionQ >= 0) {
            const double q = matter.getMobilizedBody(p.conditionMobod).getOneQ(s, SimTK::MobilizerQIndex(p.conditionQ));
            if (q < p.activeLo || q > p.activeHi) continue;
        }
        w.vertices[nv] = {toEigen(p_GP[i]), i + 1};
        w.vertexPoint[nv++] = i;
    }
    const int ns = int(w.surfaces.size());
    for (int k = 0; k < ns; ++k) {
        const SimTK::Transform X_GW = matter.getMobilizedBody(w.surfaceBody[k]).getBodyTransform(s) * w.X_BW[k];
        const SimTK::Mat33& R = X_GW.R().asMat33();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) w.surfaces[k].R_FW(r, c) = R(r, c);
        w.surfaces[k].p_FW = toEigen(X_GW.p());
    }
    wrap::calcPathGeometry(w.vertices.data(), nv, w.surfaces.data(), ns, w.geometry);
    wrap::calcPathPolyline(w.geometry, w.vertices.data(), nv, w.polyline);
    effCount = int(w.polyline.points.size());
    for (int k = 0; k < effCount; ++k) {
        const wrap::PolylinePoint& pp = w.polyline.points[k];
        if (pp.vertex >= 0) {
            const int i = w.vertexPoint[pp.vertex];
            effBody[k] = pointBody[i];
            effP_GP[k] = p_GP[i];
            effP_BP_G[k] = p_BP_G[i];
            effDp_G[k] = dp_G[i];
            effU[k] = pointU[i];
        } else {
            const SimTK::MobilizedBodyIndex b = w.surfaceBody[pp.surface];
            effBody[k] = b;
            effP_GP[k] = toSimTK(pp.p_F);
            effP_BP_G[k] = effP_GP[k] - matter.getMobilizedBody(b).getBodyOriginLocation(s);
            effDp_G[k] = SimTK::Vec3(0);
            effU[k] = -1;
        }
        effE_G[k] = k + 1 < effCount ? toSimTK(w.polyline.directions[k]) : SimTK::Vec3(0);
    }
    return w.geometry.length;
}

}  // namespace fsim::plugin_detail
