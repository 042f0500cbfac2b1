#include "motion/Processing.h"

#include "motion/QuinticSpline.h"
#include "motion/Signal.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace fsim::motion {

namespace {
std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}
}  // namespace

ProcessedMotion processMotion(const MotionTable& table, const ProcessingOptions& options) {
    ProcessedMotion p;
    p.table = table;
    p.dataStart = table.time.front();
    p.dataEnd = table.time.back();
    if (!options.lowpassHz) return p;
    const std::string where = table.source + ": ";
    const double fc = *options.lowpassHz;
    const int n = static_cast<int>(table.time.size());
    const int pad = options.padRows < 0 ? n / 2 : options.padRows;
    if (pad > n - 1)
        throw MotionError(where + "padding of " + std::to_string(pad) + " rows needs at least " +
                          std::to_string(pad + 1) + " rows, the file has " + std::to_string(n));
    MotionTable& t = p.table;
    t.time = padReflected(t.time, pad);
    for (std::vector<double>& c : t.columns) c = padReflected(c, pad);
    p.padRows = pad;
    double dtMin = t.time[1] - t.time[0];
    for (std::size_t k = 1; k + 1 < t.time.size(); ++k) dtMin = std::min(dtMin, t.time[k + 1] - t.time[k]);
    const double mean = (t.time.back() - t.time.front()) / static_cast<double>(t.time.size() - 1);
    if (options.resample && mean - dtMin > 2.2e-16) {
        if (t.time.size() < 3) throw MotionError(where + "too few rows to resample");
        const std::vector<double> grid = uniformGrid(t.time.front(), t.time.back(), dtMin);
        for (std::vector<double>& c : t.columns) {
            const QuinticSpline s(t.time, c);
            std::vector<double> r(grid.size());
            for (std::size_t k = 0; k < grid.size(); ++k) r[k] = s.evaluate(grid[k]);
            c = std::move(r);
        }
        t.time = grid;
        p.resampled = true;
    }
    if (!(fc > 0) || !(fc < 0.5 / dtMin))
        throw MotionError(where + "low-pass cutoff " + num(fc) +
                          " Hz: it must lie between 0 and half the sampling rate (" + num(0.5 / dtMin) +
                          " Hz for steps of " + num(dtMin) + " s)");
    if (t.time.size() < 4)
        throw MotionError(where + "a low-pass filter needs at least 4 rows, the file has " +
                          std::to_string(table.time.size()));
    for (std::vector<double>& c : t.columns) c = lowpassButterworth3(c, dtMin, fc);
    p.step = dtMin;
    t.rowLines.assign(t.time.size(), 0);
    return p;
}

std::pair<std::size_t, std::size_t> frameRange(const std::vector<double>& times, double t0, double t1) {
    auto lastAtOrBefore = [&](double t) {
        const std::size_t i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
        return i == 0 ? std::size_t{0} : i - 1;
    };
    return {lastAtOrBefore(t0), lastAtOrBefore(t1)};
}

}  // namespace fsim::motion
