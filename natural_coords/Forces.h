#pragma once
/// @file Forces.h
/// Generalised applied forces (Eq. 5, 6, 9). A force F [N] at a body point p gives
/// g_b += C_p^T F = [F; p1 F; p2 F; p3 F] on that body's 12 coordinates (Eq. 5). There are no
/// velocity-dependent inertial terms: in natural coordinates M is constant.
/// - gravity on body b: integral C^T g dm = [m g; m c1 g; m c2 g; m c3 g] (c: centre of mass).
/// - point forces: F in ground axes, or F = F1 e1 + F2 e2 + F3 e3 for body axes.
/// - muscles: path points P_0 (origin) .. P_k (insertion) — with wrapping surfaces, the polyline
///   of points and tangent points of PathWrapping.h, whose piece along a surface has u = 0; unit vectors
///   u_p = (P_{p+1} - P_p) / |.|; length L = sum |P_{p+1} - P_p| [m], lengthening speed
///   L' = sum u_p . (P'_{p+1} - P'_p) [m/s]. A tension F acts at P_p as F (u_p - u_{p-1})
///   (Eq. 4; u_{-1} = u_k = 0), so the generalised force is F * unitTension with
///   unitTension = sum_p C_p^T (u_p - u_{p-1}) (Eq. 5-6), and its power is -F L'.
///   From fsim::HillMuscle::calcForceState(L, L'): gPE = sum F_PE unitTension,
///   chi row m = F^_CE unitTension (Eq. 13), and the tension used for forward dynamics is
///   F = F_PE + a RC F^_CE (Eq. 7, 22) with a = the muscle's activation(t), RC =
///   Data::residualCapacity.

#include "natural_coords/Data.h"

namespace fsim::nc {

/// Fills gExt, gPE, g, unitTension, chi, path lengths/speeds, activation, tension and
/// muscleState at (data.t, data.q, data.qd). Throws std::runtime_error if a muscle path has a
/// zero-length segment.
void computeForces(const Model& model, Data& data);

/// Muscle `muscle`'s row of chi (resp. unitTension) restricted to the 12 coordinates of `body`,
/// from the last computeForces (the compact blocks of Data.h); nullptr if the body is not on the
/// muscle's path (the row is zero there).
const double* muscleGradient(const Data& data, int muscle, int body);
const double* muscleUnitTension(const Data& data, int muscle, int body);
/// Slot of `body` among muscle `muscle`'s bodies (Data::muscleBodies), -1 if not on its path.
int muscleSlot(const Data& data, int muscle, int body);

/// Length L [m] and lengthening speed L' [m/s] of muscle `muscle` at (data.q, data.qd), with its
/// wraps (PathWrapping.h); they reuse Data's scratch (no allocation), like computeForces.
double musclePathLength(const Model& model, const Data& data, int muscle);
double musclePathSpeed(const Model& model, const Data& data, int muscle);

/// Kinetic energy 1/2 q'^T M q' [J].
double kineticEnergy(const Model& model, const Data& data);
/// Gravity potential -sum m g . r_G plus the energy stored in the muscles' passive elements [J].
double potentialEnergy(const Model& model, const Data& data);
/// out = M v (block-diagonal, Mbar (x) I3 per body).
void multiplyMass(const Model& model, const VecX& v, VecX& out);
/// Centre-of-mass position of a body [m].
Vec3d centreOfMass(const Model& model, const Data& data, int body);

}  // namespace fsim::nc
