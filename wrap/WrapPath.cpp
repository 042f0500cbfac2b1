// A path of points with wrapping surfaces: which segment each surface wraps, and the sums.
#include "wrap/WrapPath.h"

#include <limits>
#include <stdexcept>

namespace fsim::wrap {

SegmentWrap PlacedSurface::calcWrapInF(const Vec3& p_FP, const Vec3& p_FS) const {
    const Eigen::Matrix3d R_WF = R_FW.transpose();
    const Vec3 p_WP = R_WF * (p_FP - p_FW), p_WS = R_WF * (p_FS - p_FW);
    SegmentWrap r = std::visit([&](const auto& s) { return s.calcWrap(p_WP, p_WS); }, surface);
    r.dL_dP = R_FW * r.dL_dP;
    r.dL_dS = R_FW * r.dL_dS;
    if (r.wraps) {
        r.p_WT1 = R_FW * r.p_WT1 + p_FW;
        r.p_WT2 = R_FW * r.p_WT2 + p_FW;
    }
    return r;
}

PathGeometry calcPathGeometry(const std::vector<PathVertex>& vertices, const std::vector<PlacedSurface>& surfaces) {
    PathGeometry g;
    calcPathGeometry(vertices.data(), static_cast<int>(vertices.size()), surfaces.data(),
                     static_cast<int>(surfaces.size()), g);
    return g;
}

void calcPathGeometry(const PathVertex* vertices, int numVertices, const PlacedSurface* surfaces, int numSurfaces,
                      PathGeometry& g) {
    if (numVertices < 2) throw std::invalid_argument("calcPathGeometry: a path needs at least two points");
    const int nSeg = numVertices - 1;
    g.length = 0;
    g.segments.resize(nSeg);
    g.surfaceOfSegment.assign(nSeg, -1);
    for (int k = 0; k < nSeg; ++k) g.segments[k] = calcStraightSegment(vertices[k].p_FV, vertices[k + 1].p_FV);

    for (int s = 0; s < numSurfaces; ++s) {
        const PlacedSurface& ps = surfaces[s];
        const int lo = ps.rangeBegin < 1 ? std::numeric_limits<int>::min() : ps.rangeBegin;
        const int hi = ps.rangeEnd < 1 ? std::numeric_limits<int>::max() : ps.rangeEnd;
        int best = -1;
        double bestChange = std::numeric_limits<double>::infinity();
        SegmentWrap bestWrap;
        for (int k = 0; k < nSeg; ++k) {
            if (g.surfaceOfSegment[k] >= 0) continue;
            if (vertices[k].index < lo || vertices[k + 1].index > hi) continue;
            const SegmentWrap w = ps.calcWrapInF(vertices[k].p_FV, vertices[k + 1].p_FV);
            if (!w.wraps) continue;
            if (w.straightLineIntersects) {  // OpenSim's mandatory wrap: the first one wins
                best = k;
                bestWrap = w;
                break;
            }
            const double change = w.length - g.segments[k].length;
            if (change < bestChange) {
                bestChange = change;
                best = k;
                bestWrap = w;
            }
        }
        if (best >= 0) {
            g.segments[best] = bestWrap;
            g.surfaceOfSegment[best] = s;
        }
    }

    g.dL_dVertex.assign(numVertices, Vec3::Zero());
    for (int k = 0; k < nSeg; ++k) {
        g.length += g.segments[k].length;
        g.dL_dVertex[k] += g.segments[k].dL_dP;
        g.dL_dVertex[k + 1] += g.segments[k].dL_dS;
    }
}

void calcPathPolyline(const PathGeometry& g, const PathVertex* vertices, int numVertices, PathPolyline& out) {
    out.points.clear();
    out.directions.clear();
    auto direction = [](const Vec3& from, const Vec3& to) {
        const Vec3 d = to - from;
        const double n = d.norm();
        return n > 1e-12 ? Vec3(d / n) : Vec3(Vec3::Zero());
    };
    for (int k = 0; k < numVertices; ++k) {
        out.points.push_back({vertices[k].p_FV, k, -1});
        if (k + 1 == numVertices) break;
        const int s = g.surfaceOfSegment[k];
        if (s < 0) {
            out.directions.push_back(direction(vertices[k].p_FV, vertices[k + 1].p_FV));
            continue;
        }
        const SegmentWrap& w = g.segments[k];
        out.directions.push_back(direction(vertices[k].p_FV, w.p_WT1));
        out.points.push_back({w.p_WT1, -1, s});
        out.directions.push_back(Vec3::Zero());
        out.points.push_back({w.p_WT2, -1, s});
        out.directions.push_back(direction(w.p_WT2, vertices[k + 1].p_FV));
    }
}

}  // namespace fsim::wrap
