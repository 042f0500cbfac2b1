#pragma once
/// @file RepeatedMotion.h
/// A measured trial repeated cyclically, for fatigue runs longer than the trial: the drivers' angles
/// on [t0, t1] (one trial, period T = t1 - t0) laid end to end n times, the ends blended so that q,
/// q' and q'' stay continuous at every seam.
///
/// The blend. Repetition k (k = 0..n-1) runs over [t0 + k T, t0 + (k + 1) T]; with s the time into
/// it, repetition 0 is the trial itself, q_0(s) = q(t0 + s), and every later repetition adds a
/// correction over the first `blendWindow` seconds w (0 < w <= T),
///   q_k(s) = q(t0 + s) + c(s),   c = 0 for s >= w,
/// where c is the quintic Hermite polynomial with
///   c(0) = q(t1) - q(t0),  c'(0) = q'(t1) - q'(t0),  c''(0) = q''(t1) - q''(t0),
///   c(w) = c'(w) = c''(w) = 0,
/// i.e. (QuinticSpline.h's piece formulas with the right end at rest), D_j the jumps above,
///   c(s) = D0 + D1 s + D2 s^2/2 + a3 s^3 + a4 s^4 + a5 s^5,
///   a3 = -(20 D0 + 12 D1 w + 3 D2 w^2) / (2 w^3),
///   a4 =  (30 D0 + 16 D1 w + 3 D2 w^2) / (2 w^4),
///   a5 = -(12 D0 +  6 D1 w +    D2 w^2) / (2 w^5).
/// So each repetition starts where the previous one ended (value, velocity and acceleration) and is
/// the trial itself from s = w to its end. The blend's size is max |c| over [0, w] (exact: the
/// extrema of a quintic, core::TimeFunction::range): the largest change the blend makes to q.
///
/// A driver whose angle is constant stays constant; one whose angle is a piecewise polynomial (a
/// motion's spline, MotionDrivers.h) becomes the piecewise polynomial of the n repetitions; any
/// other type is refused. Beyond t0 + n T each function continues as its end parabola (TimeFunction
/// type piecewise), so a run must end there.

#include "model/ModelDescription.h"

#include <string>
#include <vector>

namespace fsim::motion {

struct RepeatOptions {
    double blendWindow = 0.25;  ///< [s] w, 0 < w <= the trial's length
    int repetitions = 1000;     ///< n >= 1
};

struct RepeatedDriver {
    std::string driver;          ///< the driver's name
    double largestChange = 0.0;  ///< max |c| over the blend [rad, or m for a slider]
    double jump[3] = {0, 0, 0};  ///< D0, D1, D2: q, q', q'' at the trial's end minus at its start
};

struct RepeatedMotion {
    double start = 0.0;                   ///< [s] t0
    double period = 0.0;                  ///< [s] T
    double blendWindow = 0.0;             ///< [s] w
    int repetitions = 0;                  ///< n
    std::vector<RepeatedDriver> drivers;  ///< the drivers that move, in description order
    double largestChange = 0.0;           ///< the largest of drivers[].largestChange
    std::string largestChangeDriver;      ///< whose it is
    double end() const { return start + period * repetitions; }
};

/// The function f on [t0, t1] repeated n times with the blend above; `largestChange` receives max
/// |c|, `jump` (if not null, 3 numbers) D0..D2. f must be constant (returned as it is) or piecewise
/// with its breaks covering [t0, t1]. Throws std::invalid_argument otherwise, for t1 <= t0, w
/// outside (0, t1 - t0] or n < 1.
core::TimeFunction repeatFunction(const core::TimeFunction& f, double t0, double t1, double blendWindow,
                                  int repetitions, double& largestChange, double* jump = nullptr);

/// The correction c of the blend for jumps D0..D2 over the window w, as a TimeFunction on [0, w]
/// (type piecewise, one piece; its continuation past w is not zero, use it on [0, w] only).
core::TimeFunction blendCorrection(const double jump[3], double blendWindow);

/// Replaces every driver's angle in `desc` by its repetition over [t0, t1]. Throws MotionError
/// (naming `source`) for bad options or a driver that is neither constant nor piecewise.
RepeatedMotion repeatMotion(model::ModelDescription& desc, double t0, double t1, const RepeatOptions& options,
                            const std::string& source);

}  // namespace fsim::motion
