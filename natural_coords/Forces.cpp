#include "natural_coords/Forces.h"

#include "natural_coords/Constraints.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>

namespace fsim::nc {

namespace {
inline Vec3d E(const Vec3& v) { return {v[0], v[1], v[2]}; }

/// g_b += C_p^T F.
inline void addPointLoad(VecX& g, int body, const Vec3& p, const Vec3d& F) {
    if (body < 0) return;
    double* gb = g.data() + 12 * body;
    for (int k = 0; k < 3; ++k) {
        gb[k] += F[k];
        for (int i = 0; i < 3; ++i) gb[3 + 3 * i + k] += p[i] * F[k];
    }
}
/// The 12 values of one body block (a muscle's slot in Data::unitTensionBlocks) += C_p^T F.
inline void addPointLoadBlock(double* blocks, int slot, const Vec3& p, const Vec3d& F) {
    if (slot < 0) return;
    double* gb = blocks + 12 * slot;
    for (int k = 0; k < 3; ++k) {
        gb[k] += F[k];
        for (int i = 0; i < 3; ++i) gb[3 + 3 * i + k] += p[i] * F[k];
    }
}
}  // namespace

/// A general path's points now: which are part of it (a conditional point's angle inside its
/// range), where each is on its body (a moving point's functions of its angle) and in ground.
static void preparePath(const Model& model, const Data& D, const Muscle& mu, MuscleWrapWork& w, Vec3d* pos) {
    for (std::size_t p = 0; p < mu.path.size(); ++p) {
        const PathPoint& pt = mu.path[p];
        if (pt.conditionJoint >= 0) {
            const double a = jointAngle(model, D, pt.conditionJoint, pt.conditionCoordinate);
            w.active[p] = a >= pt.activeLo && a <= pt.activeHi;
        }
        if (pt.movingJoint >= 0) {
            const double a = jointAngle(model, D, pt.movingJoint, pt.movingCoordinate);
            for (int k = 0; k < 3; ++k) w.local[p][k] = pt.location[k].value(a);
        }
        pos[p] = pointPosition(D, pt.body, w.local[p]);
    }
}

/// Velocity of a point of a general path's polyline; for a moving point also E dlocation/dangle
/// (into dG) and the angle's gradient on the joint's bodies (into gP, gC), else dG = 0.
static Vec3d polylinePointVelocity(const Model& model, const Data& D, const Muscle& mu, const PolylineBodyPoint& bp,
                                   Vec3d& dG, double* gP, double* gC) {
    Vec3d v = pointVelocity(D, bp.body, bp.local);
    dG.setZero();
    if (bp.pathPoint < 0) return v;
    const PathPoint& pt = mu.path[static_cast<std::size_t>(bp.pathPoint)];
    if (pt.movingJoint < 0) return v;
    const double a = jointAngle(model, D, pt.movingJoint, pt.movingCoordinate);
    const Vec3 d{pt.location[0].evaluate(a, 1), pt.location[1].evaluate(a, 1), pt.location[2].evaluate(a, 1)};
    dG = direction(D, bp.body, d);
    const double rate = jointAngleGradient(model, D, pt.movingJoint, pt.movingCoordinate, gP, gC);
    return v + rate * dG;
}

void multiplyMass(const Model& model, const VecX& v, VecX& out) {
    const auto& bodies = model.bodies();
    for (int b = 0; b < model.numBodies(); ++b) {
        const auto& M = bodies[b].mbar;
        for (int i = 0; i < 4; ++i) {
            Vec3d s = Vec3d::Zero();
            for (int j = 0; j < 4; ++j) s += M[4 * i + j] * v.segment<3>(12 * b + 3 * j);
            out.segment<3>(12 * b + 3 * i) = s;
        }
    }
}

int muscleSlot(const Data& D, int muscle, int body) {
    if (body < 0 || muscle < 0 || muscle >= D.nm) return -1;
    const auto first = D.muscleBodies.begin() + D.muscleBodyStart[muscle];
    const auto last = D.muscleBodies.begin() + D.muscleBodyStart[muscle + 1];
    const auto it = std::lower_bound(first, last, body);
    return it != last && *it == body ? static_cast<int>(it - D.muscleBodies.begin()) : -1;
}

const double* muscleGradient(const Data& D, int muscle, int body) {
    const int s = muscleSlot(D, muscle, body);
    return s < 0 ? nullptr : D.chiBlocks.data() + 12 * s;
}

const double* muscleUnitTension(const Data& D, int muscle, int body) {
    const int s = muscleSlot(D, muscle, body);
    return s < 0 ? nullptr : D.unitTensionBlocks.data() + 12 * s;
}

Vec3d centreOfMass(const Model& model, const Data& data, int body) {
    return pointPosition(data, body, model.bodies()[body].com);
}

void computeForces(const Model& model, Data& D) {
    D.gExt.setZero();
    const Vec3d grav = E(model.gravity());
    for (int b = 0; b < model.numBodies(); ++b) {
        const Body& body = model.bodies()[b];
        addPointLoad(D.gExt, b, body.com, body.mass * grav);
    }
    for (const PointForce& f : model.pointForces()) {
        Vec3d F(f.components[0].value(D.t), f.components[1].value(D.t), f.components[2].value(D.t));
        if (f.inBodyAxes) F = direction(D, f.body, {F[0], F[1], F[2]});
        addPointLoad(D.gExt, f.body, f.point, F);
    }
    for (const ExternalForce& f : model.externalForces()) {
        const auto sample = [&](const std::array<TimeFunction, 3>& c) {
            return Vec3d(c[0].value(D.t), c[1].value(D.t), c[2].value(D.t));
        };
        const auto inGround = [&](const Vec3d& v) {
            return f.forceFrame < 0 ? v : direction(D, f.forceFrame, {v[0], v[1], v[2]});
        };
        const double* qb = D.q.data() + 12 * f.body;
        const Eigen::Map<const Vec3d> r(qb), e1(qb + 3), e2(qb + 6), e3(qb + 9);
        if (f.hasForce) {
            const Vec3d P = sample(f.point);
            const Vec3d pG = pointPosition(D, f.pointFrame, {P[0], P[1], P[2]});
            const Vec3d d = pG - r;
            addPointLoad(D.gExt, f.body, {e1.dot(d), e2.dot(d), e3.dot(d)}, inGround(sample(f.force)));
        }
        if (f.hasTorque) {
            const Vec3d T = inGround(sample(f.torque));
            double* gb = D.gExt.data() + 12 * f.body;
            Eigen::Map<Vec3d>(gb + 3) += 0.5 * T.cross(e1);
            Eigen::Map<Vec3d>(gb + 6) += 0.5 * T.cross(e2);
            Eigen::Map<Vec3d>(gb + 9) += 0.5 * T.cross(e3);
        }
    }
    D.g = D.gExt;
    D.gPE.setZero();
    const auto& muscles = model.muscles();
    for (int mi = 0; mi < D.nm; ++mi) {
        const Muscle& mu = muscles[mi];
        const std::size_t k = mu.path.size();
        for (std::size_t p = 0; p < k; ++p) {
            D.pathPos[p] = pointPosition(D, mu.path[p].body, mu.path[p].point);
            D.pathVel[p] = pointVelocity(D, mu.path[p].body, mu.path[p].point);
        }
        double L = 0, Ld = 0;
        // Only the blocks of the path's bodies are non-zero (Data.h): O(path), not O(n).
        const int s0 = D.muscleBodyStart[mi], s1 = D.muscleBodyStart[mi + 1];
        const int* slot = D.pathPointSlot.data() + D.pathPointStart[mi];
        double* ut = D.unitTensionBlocks.data();
        std::fill(ut + 12 * s0, ut + 12 * s1, 0.0);
        const bool general = mu.hasGeneralPath();
        if (general) {
            // The polyline of the active points and tangent points (PathWrapping.h): a zero
            // direction along each surface.
            MuscleWrapWork& w = D.wrapWork[mi];
            preparePath(model, D, mu, w, D.pathPos.data());
            try {
                L = calcWrappedPath(mu, D.q, D.pathPos.data(), w);
            } catch (const std::runtime_error& e) {
                throw std::runtime_error("muscle '" + mu.name() + "': " + e.what());
            }
            const std::size_t np = w.points.size();
            Vec3d vPrev = Vec3d::Zero();
            double gP[12], gC[12];
            for (std::size_t p = 0; p < np; ++p) {
                const PolylineBodyPoint& bp = w.points[p];
                Vec3d dG;
                const Vec3d v = polylinePointVelocity(model, D, mu, bp, dG, gP, gC);
                const Vec3d uOut = p + 1 < np ? w.polyline.directions[p] : Vec3d::Zero();
                const Vec3d uIn = p > 0 ? w.polyline.directions[p - 1] : Vec3d::Zero();
                if (p > 0) Ld += uIn.dot(v - vPrev);
                vPrev = v;
                const Vec3d f = uOut - uIn;
                addPointLoadBlock(ut, muscleSlot(D, mi, bp.body), bp.local, f);
                if (dG.squaredNorm() > 0) {
                    // The force at a moving point also acts through its angle: (f . dG) dangle/dq.
                    const PathPoint& pt = mu.path[static_cast<std::size_t>(bp.pathPoint)];
                    const double scale = f.dot(dG);
                    for (int side = 0; side < 2; ++side) {
                        const int b = pt.movingJointBodies[side];
                        const int slot = muscleSlot(D, mi, b);
                        if (slot < 0) continue;
                        const double* g = side == 0 ? gP : gC;
                        for (int i = 0; i < 12; ++i) ut[12 * slot + i] += scale * g[i];
                    }
                }
            }
        }
        for (std::size_t p = 0; p + 1 < k && !general; ++p) {
            const Vec3d d = D.pathPos[p + 1] - D.pathPos[p];
            const double len = d.norm();
            if (!(len > 0))
                throw std::runtime_error("muscle '" + mu.name() + "': path segment " + std::to_string(p) +
                                         " has zero length");
            const Vec3d u = d / len;
            L += len;
            Ld += u.dot(D.pathVel[p + 1] - D.pathVel[p]);
            // +u at the segment's start point, -u at its end point.
            addPointLoadBlock(ut, slot[p], mu.path[p].point, u);
            addPointLoadBlock(ut, slot[p + 1], mu.path[p + 1].point, -u);
        }
        D.pathLength[mi] = L;
        D.pathSpeed[mi] = Ld;
        const MuscleForceState s = mu.physics.calcForceState(L, Ld);
        D.muscleState[mi] = s;
        D.activation[mi] = mu.activation.value(D.t);
        D.tension[mi] = HillMuscle::calcTension(s, D.activation[mi], D.residualCapacity[mi]);
        double* chi = D.chiBlocks.data();
        for (int sl = s0; sl < s1; ++sl) {
            const int c0 = 12 * D.muscleBodies[sl];
            for (int i = 0; i < 12; ++i) {
                const double v = ut[12 * sl + i];
                chi[12 * sl + i] = s.maxContractileForce * v;
                D.gPE[c0 + i] += s.passiveForce * v;
                D.g[c0 + i] += D.tension[mi] * v;
                D.unitTension(mi, c0 + i) = v;  // dense copies, for their readers (Data.h)
                D.chi(mi, c0 + i) = chi[12 * sl + i];
            }
        }
        // Derivatives for implicit integrators (HillMuscle::calcTensionDerivatives).
        const fsim::MuscleTensionDerivatives dF =
            mu.physics.calcTensionDerivatives(s, Ld, D.activation[mi] * D.residualCapacity[mi]);
        D.tensionRate[mi] = dF.dSpeed;
        D.tensionStiffness[mi] = dF.dLength;
    }
}

double musclePathLength(const Model& model, const Data& D, int muscle) {
    const Muscle& mu = model.muscles().at(static_cast<std::size_t>(muscle));
    const std::size_t k = mu.path.size();
    for (std::size_t p = 0; p < k; ++p) D.queryPos[p] = pointPosition(D, mu.path[p].body, mu.path[p].point);
    if (mu.hasGeneralPath()) {
        preparePath(model, D, mu, D.wrapWork[muscle], D.queryPos.data());
        return calcWrappedPath(mu, D.q, D.queryPos.data(), D.wrapWork[muscle]);
    }
    double L = 0;
    for (std::size_t p = 0; p + 1 < k; ++p) L += (D.queryPos[p + 1] - D.queryPos[p]).norm();
    return L;
}

double musclePathSpeed(const Model& model, const Data& D, int muscle) {
    const Muscle& mu = model.muscles().at(static_cast<std::size_t>(muscle));
    const std::size_t k = mu.path.size();
    for (std::size_t p = 0; p < k; ++p) D.queryPos[p] = pointPosition(D, mu.path[p].body, mu.path[p].point);
    double Ld = 0;
    if (!mu.hasGeneralPath()) {
        for (std::size_t p = 0; p + 1 < k; ++p) {
            const Vec3d d = D.queryPos[p + 1] - D.queryPos[p];
            Ld += d.dot(pointVelocity(D, mu.path[p + 1].body, mu.path[p + 1].point) -
                        pointVelocity(D, mu.path[p].body, mu.path[p].point)) /
                  d.norm();
        }
        return Ld;
    }
    MuscleWrapWork& w = D.wrapWork[muscle];
    preparePath(model, D, mu, w, D.queryPos.data());
    calcWrappedPath(mu, D.q, D.queryPos.data(), w);
    double gP[12], gC[12];
    Vec3d dG, vPrev = Vec3d::Zero();
    for (std::size_t p = 0; p < w.points.size(); ++p) {
        const Vec3d v = polylinePointVelocity(model, D, mu, w.points[p], dG, gP, gC);
        if (p > 0) Ld += w.polyline.directions[p - 1].dot(v - vPrev);
        vPrev = v;
    }
    return Ld;
}

double kineticEnergy(const Model& model, const Data& D) {
    double T = 0;
    for (int b = 0; b < model.numBodies(); ++b) {
        const auto& M = model.bodies()[b].mbar;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                T += M[4 * i + j] * D.qd.segment<3>(12 * b + 3 * i).dot(D.qd.segment<3>(12 * b + 3 * j));
    }
    return 0.5 * T;
}

double potentialEnergy(const Model& model, const Data& D) {
    double V = 0;
    const Vec3d grav = E(model.gravity());
    for (int b = 0; b < model.numBodies(); ++b) V -= model.bodies()[b].mass * grav.dot(centreOfMass(model, D, b));
    for (int mi = 0; mi < D.nm; ++mi) {
        const Muscle& mu = model.muscles()[mi];
        V += mu.physics.calcPassiveEnergy(musclePathLength(model, D, mi));
    }
    return V;
}

}  // namespace fsim::nc
