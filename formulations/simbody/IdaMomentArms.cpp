#include "formulations/simbody/IdaMomentArms.h"

#include <algorithm>
#include <stdexcept>

namespace fsim::formulations::simbody {

IdaMomentArms::IdaMomentArms(const SimbodyModel& m, const SimTK::State& s) : m_(m) {
    const SimTK::SimbodyMatterSubsystem& matter = m.matter;
    nu_ = s.getNU();
    const int nb = matter.getNumBodies();
    uMobod_.assign(nu_, SimTK::MobilizedBodyIndex());
    uLocal_.assign(nu_, -1);
    for (SimTK::MobilizedBodyIndex b(1); b < nb; ++b) {
        const SimTK::MobilizedBody& B = matter.getMobilizedBody(b);
        const int u0 = B.getFirstUIndex(s);
        for (int k = 0; k < B.getNumU(s); ++k) {
            uMobod_[u0 + k] = b;
            uLocal_[u0 + k] = k;
        }
    }
    // Only description coordinates (tree joints) are reported, as the frame builder uses them.
    std::vector<char> isCoordinate(nu_, 0);
    for (const CoordinateMap& c : m.coordinates)
        if (!c.closure && c.uIndex >= 0 && c.uIndex < nu_) isCoordinate[c.uIndex] = 1;

    const int nm = m.muscles.getNumMuscles();
    muscles_.resize(nm);
    int values = 0;
    auto level = [&](SimTK::MobilizedBodyIndex b) { return matter.getMobilizedBody(b).getLevelInMultibodyTree(); };
    auto parent = [&](SimTK::MobilizedBodyIndex b) {
        return matter.getMobilizedBody(b).getParentMobilizedBody().getMobilizedBodyIndex();
    };
    for (int j = 0; j < nm; ++j) {
        Muscle& M = muscles_[j];
        const fsim::MusclePath& path = m.muscles.getPath(j);
        for (const fsim::MusclePathPoint& p : path.getPoints()) M.bodies.push_back(p.body);
        for (const fsim::MusclePathWrap& w : path.getWraps()) M.bodies.push_back(w.body);
        std::sort(M.bodies.begin(), M.bodies.end());
        M.bodies.erase(std::unique(M.bodies.begin(), M.bodies.end()), M.bodies.end());
        // Lowest common ancestor of the path's bodies.
        SimTK::MobilizedBodyIndex lca = M.bodies.front();
        for (SimTK::MobilizedBodyIndex body : M.bodies) {
            SimTK::MobilizedBodyIndex a = lca, b = body;
            while (level(a) > level(b)) a = parent(a);
            while (level(b) > level(a)) b = parent(b);
            while (a != b) {
                a = parent(a);
                b = parent(b);
            }
            lca = a;
        }
        // Each body moves with the mobilities from it up to the ancestor (exclusive).
        std::vector<std::vector<int>> bodyU(M.bodies.size());
        for (size_t i = 0; i < M.bodies.size(); ++i)
            for (SimTK::MobilizedBodyIndex b = M.bodies[i]; b != lca; b = parent(b)) {
                const SimTK::MobilizedBody& B = matter.getMobilizedBody(b);
                const int u0 = B.getFirstUIndex(s);
                for (int k = 0; k < B.getNumU(s); ++k)
                    if (isCoordinate[u0 + k]) {
                        bodyU[i].push_back(u0 + k);
                        M.u.push_back(u0 + k);
                    }
            }
        // A moving point's force also acts on the mobility it follows.
        for (const fsim::MusclePathPoint& p : path.getPoints())
            if (p.movingQ >= 0) {
                const int u = matter.getMobilizedBody(p.movingMobod).getFirstUIndex(s) + p.movingQ;
                if (isCoordinate[u]) M.u.push_back(u);
            }
        std::sort(M.u.begin(), M.u.end());
        M.u.erase(std::unique(M.u.begin(), M.u.end()), M.u.end());
        for (size_t i = 0; i < M.bodies.size(); ++i) {
            M.firstTerm.push_back(int(M.terms.size()));
            for (int u : bodyU[i]) {
                const int local = int(std::lower_bound(M.u.begin(), M.u.end(), u) - M.u.begin());
                M.terms.push_back(Term{u, local, int(uMobod_[u])});
            }
        }
        M.firstTerm.push_back(int(M.terms.size()));
        M.valueOffset = values;
        values += int(M.u.size());
    }
    values_.assign(values, 0.0);
    origin_.assign(nb, SimTK::Vec3(0));
    H_.assign(nu_, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    hNeeded_.assign(nu_, 0);
    for (const Muscle& M : muscles_)
        for (int u : M.u) hNeeded_[u] = 1;
}

bool IdaMomentArms::spans(int j, int u) const {
    const std::vector<int>& v = muscles_.at(j).u;
    return std::binary_search(v.begin(), v.end(), u);
}

void IdaMomentArms::update(const SimTK::State& s) {
    const SimTK::SimbodyMatterSubsystem& matter = m_.matter;
    // Hinge-matrix columns and mobilizer origins, once per frame for the mobilities in use.
    for (int u = 0; u < nu_; ++u) {
        if (!hNeeded_[u]) continue;
        const SimTK::MobilizedBody& B = matter.getMobilizedBody(uMobod_[u]);
        H_[u] = B.getHCol(s, SimTK::MobilizerUIndex(uLocal_[u]));
        origin_[uMobod_[u]] = B.getBodyOriginLocation(s);
    }
    for (int j = 0; j < int(muscles_.size()); ++j) {
        Muscle& M = muscles_[j];
        if (M.u.empty()) continue;
        // The plugin's polyline at this State (its Position stage): points and tangent points.
        const fsim::FatigueMuscleSubsystem::PathPolyline pl = m_.muscles.getPathPolyline(s, fsim::MuscleIndex(j));
        double* r = values_.data() + M.valueOffset;
        for (size_t l = 0; l < M.u.size(); ++l) r[l] = 0.0;
        for (int i = 0; i < pl.count; ++i) {
            const SimTK::Vec3 f = fsim::path_geometry::calcPointForce(pl.e_G, pl.count, i, 1.0);
            const int b = int(std::lower_bound(M.bodies.begin(), M.bodies.end(), pl.body[i]) - M.bodies.begin());
            for (int t = M.firstTerm[b]; t < M.firstTerm[b + 1]; ++t) {
                const Term& term = M.terms[t];
                const SimTK::SpatialVec& H = H_[term.u];
                r[term.local] += SimTK::dot(H[1], f) + SimTK::dot(H[0], (pl.p_G[i] - origin_[term.mobod]) % f);
            }
            if (pl.u[i] >= 0) {
                const auto it = std::lower_bound(M.u.begin(), M.u.end(), pl.u[i]);
                if (it != M.u.end() && *it == pl.u[i]) r[it - M.u.begin()] += SimTK::dot(f, pl.dp_G[i]);
            }
        }
    }
}

}  // namespace fsim::formulations::simbody
