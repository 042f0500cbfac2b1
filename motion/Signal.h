#pragma once
/// @file Signal.h
/// The signal steps of OpenSim's inverse-dynamics tool on one sampled column, each written from
/// its definition:
///
/// - padReflected(x, p): p points prepended and appended by reflecting the signal about its end
///   points (odd reflection), x_{-k} = 2 x_0 - x_k and x_{n-1+k} = 2 x_{n-1} - x_{n-1-k},
///   k = 1..p, so value and slope carry on across each end (p <= n - 1). Times are padded the
///   same way, which continues a uniform grid.
/// - lowpassButterworth3(x, dt, fc): the third-order Butterworth low-pass H(s) = 1 / ((s/w + 1)
///   ((s/w)^2 + s/w + 1)), discretised by the bilinear transform with the cutoff prewarped
///   (w' = tan(pi fc dt)), run forward and then backward over the samples, so the phase cancels
///   (zero lag) and the magnitude is squared: |H|^2 = 1 / (1 + (tan(pi f dt) / tan(pi fc dt))^6)
///   at frequency f, 1/2 (-6 dB) at the cutoff. Each pass starts from its first three input
///   samples as outputs (the recursion begins at the fourth), as OpenSim's does; padding keeps
///   that start away from the data. fc must be below half the sampling rate.
/// - resampleUniform: the natural quintic spline (QuinticSpline.h) through the samples evaluated
///   at t_0 + k dt, k = 0, 1, ... while <= t_{n-1} (+ dt 1e-9).

#include <vector>

namespace fsim::motion {

/// Throws std::invalid_argument when p < 0 or p > n - 1.
std::vector<double> padReflected(const std::vector<double>& x, int p);

/// The feed-forward b[0..3] and feedback a[0..3] (a[0] = 1) coefficients of one pass:
/// y_k = sum b_j x_{k-j} - sum_{j >= 1} a_j y_{k-j}. Throws std::invalid_argument unless
/// 0 < fc < 1 / (2 dt).
void butterworth3Coefficients(double dt, double fc, double b[4], double a[4]);

/// Throws std::invalid_argument as butterworth3Coefficients, or for fewer than 4 samples.
std::vector<double> lowpassButterworth3(const std::vector<double>& x, double dt, double fc);

/// The grid t_0 + k dt (k = 0.. while <= t_{n-1} + 1e-9 dt).
std::vector<double> uniformGrid(double t0, double t1, double dt);

}  // namespace fsim::motion
