#pragma once
/// @file Processing.h
/// A motion table prepared as OpenSim's inverse-dynamics tool prepares its coordinates file,
/// each step optional:
///
///  1. padding (only with a low-pass): every column, time included, padded by reflection
///     (Signal.h padReflected) with `padRows` points at each end; default half the rows, OpenSim's
///     choice;
///  2. resampling (only with a low-pass, as OpenSim's filter does it): when the steps are not
///     uniform (the mean step exceeds the smallest by more than 2.2e-16 s) every column is put on
///     the grid t_0 + k dt_min through its natural quintic spline;
///  3. the zero-lag low-pass at `lowpassHz` (Signal.h lowpassButterworth3);
/// then (motion/MotionDrivers.h) each coordinate's column is converted to radians when the file is
/// in degrees and fitted with the natural quintic spline (QuinticSpline.h) that gives q, q', q''
/// (through the samples, or with `gcvSmoothing` through the GCV smoothing spline's values).
/// Without a low-pass the columns are used as read, like OpenSim's tool without a cutoff.

#include "motion/MotionFile.h"

#include <optional>

namespace fsim::motion {

struct ProcessingOptions {
    std::optional<double> lowpassHz;  ///< cutoff [Hz]; none: no padding, resampling or filter
    int padRows = -1;                 ///< with a low-pass: points added at each end; -1: half the rows
    bool resample = true;             ///< with a low-pass: resample non-uniform steps first
    /// The coordinate splines: false, the natural quintic spline through the samples (OpenSim's
    /// inverse-dynamics tool); true, the GCV-smoothed one (SmoothingSpline.h, at most 3000 rows).
    bool gcvSmoothing = false;
};

struct ProcessedMotion {
    MotionTable table;       ///< the processed columns on their (padded, resampled) times
    double dataStart = 0.0;  ///< [s] first and last time of the file itself
    double dataEnd = 0.0;    ///< [s]
    int padRows = 0;         ///< points added at each end
    bool resampled = false;  ///< the steps were made uniform
    double step = 0.0;       ///< [s] the filter's sampling interval (0 without a low-pass)
};

/// Throws MotionError naming the file for a cutoff at or above half the sampling rate, a padding
/// larger than the rows allow, or too few rows to filter.
ProcessedMotion processMotion(const MotionTable& table, const ProcessingOptions& options);

/// The indices of the rows OpenSim's tool analyses for the span [t0, t1]: from the last row at or
/// before t0 (the first row if none) to the last row at or before t1.
std::pair<std::size_t, std::size_t> frameRange(const std::vector<double>& times, double t0, double t1);

}  // namespace fsim::motion
