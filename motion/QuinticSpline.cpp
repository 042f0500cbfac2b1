#include "motion/QuinticSpline.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fsim::motion {

namespace {

/// The coefficients (a3, a4, a5) of a piece (QuinticSpline.h) as linear functions of the local
/// data [y0, d0, c0, y1, d1, c1]: a[k][j] multiplies datum j.
void pieceMatrix(double h, double a[3][6]) {
    const double h2 = h * h, h3 = h2 * h, h4 = h3 * h, h5 = h4 * h;
    const double r3[6] = {-20, -12 * h, -3 * h2, 20, -8 * h, h2};
    const double r4[6] = {30, 16 * h, 3 * h2, -30, 14 * h, -2 * h2};
    const double r5[6] = {-12, -6 * h, -h2, 12, -6 * h, h2};
    for (int j = 0; j < 6; ++j) {
        a[0][j] = r3[j] / (2 * h3);
        a[1][j] = r4[j] / (2 * h4);
        a[2][j] = r5[j] / (2 * h5);
    }
}

}  // namespace

QuinticSpline::QuinticSpline(std::vector<double> times, const std::vector<double>& y) : times_(std::move(times)) {
    const std::size_t n = times_.size();
    if (n < 3) throw std::invalid_argument("a quintic spline needs at least 3 points, got " + std::to_string(n));
    if (y.size() != n)
        throw std::invalid_argument("a quintic spline needs as many values as times (" + std::to_string(n) +
                                    " times, " + std::to_string(y.size()) + " values)");
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(times_[i]) || !std::isfinite(y[i]))
            throw std::invalid_argument("quintic spline point " + std::to_string(i) + " is not finite");
        if (i + 1 < n && !(times_[i + 1] > times_[i]))
            throw std::invalid_argument("quintic spline times must be strictly increasing (times[" +
                                        std::to_string(i + 1) + "] <= times[" + std::to_string(i) + "])");
    }
    // Unknowns x = [D_0, C_0, D_1, C_1, ...] with D = d H, C = c H^2 (H the mean step), and the
    // equations scaled by H^3 (third derivative) and H^4 (fourth), so the matrix entries are of
    // order one whatever the sampling rate.
    const double H = (times_.back() - times_.front()) / static_cast<double>(n - 1);
    const int N = static_cast<int>(2 * n);
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(N);
    // f''' (order 3) or f'''' (order 4) of piece i at its start (atEnd false) or its end, as a
    // row: coefficient of each unknown and the known part (from the y's), scaled by `scale`.
    auto derivativeRow = [&](std::size_t i, int order, bool atEnd, double sign, int row, double scale) {
        const double h = times_[i + 1] - times_[i];
        double a[3][6];
        pieceMatrix(h, a);
        // f''' = 6 a3 + 24 a4 s + 60 a5 s^2;  f'''' = 24 a4 + 120 a5 s.
        const double s = atEnd ? h : 0.0;
        const double w[3] = {order == 3 ? 6.0 : 0.0, order == 3 ? 24.0 * s : 24.0,
                             order == 3 ? 60.0 * s * s : 120.0 * s};
        double row6[6] = {0, 0, 0, 0, 0, 0};
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 6; ++j) row6[j] += w[k] * a[k][j];
        const double unitD = 1.0 / H, unitC = 1.0 / (H * H);  // d = D / H, c = C / H^2
        const int col[4] = {static_cast<int>(2 * i), static_cast<int>(2 * i + 1), static_cast<int>(2 * i + 2),
                            static_cast<int>(2 * i + 3)};
        const double coef[4] = {row6[1] * unitD, row6[2] * unitC, row6[4] * unitD, row6[5] * unitC};
        for (int k = 0; k < 4; ++k) entries.emplace_back(row, col[k], sign * scale * coef[k]);
        rhs[row] -= sign * scale * (row6[0] * y[i] + row6[3] * y[i + 1]);
    };
    const double s3 = H * H * H, s4 = s3 * H;
    int row = 0;
    derivativeRow(0, 3, false, 1.0, row++, s3);
    derivativeRow(0, 4, false, 1.0, row++, s4);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        derivativeRow(i - 1, 3, true, 1.0, row, s3);
        derivativeRow(i, 3, false, -1.0, row++, s3);
        derivativeRow(i - 1, 4, true, 1.0, row, s4);
        derivativeRow(i, 4, false, -1.0, row++, s4);
    }
    derivativeRow(n - 2, 3, true, 1.0, row++, s3);
    derivativeRow(n - 2, 4, true, 1.0, row++, s4);
    Eigen::SparseMatrix<double> A(N, N);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) throw std::runtime_error("quintic spline: the knot system is singular");
    const Eigen::VectorXd x = lu.solve(rhs);
    coefficients_.resize(6 * (n - 1));
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double h = times_[i + 1] - times_[i];
        const double data[6] = {y[i],     x[2 * i] / H,     x[2 * i + 1] / (H * H),
                                y[i + 1], x[2 * i + 2] / H, x[2 * i + 3] / (H * H)};
        double a[3][6];
        pieceMatrix(h, a);
        double* c = &coefficients_[6 * i];
        c[0] = data[0], c[1] = data[1], c[2] = 0.5 * data[2];
        for (int k = 0; k < 3; ++k) {
            c[3 + k] = 0.0;
            for (int j = 0; j < 6; ++j) c[3 + k] += a[k][j] * data[j];
        }
    }
}

double QuinticSpline::evaluate(double t, int order) const {
    if (order < 0 || order > 5) return 0.0;
    const std::size_t n = times_.size();
    std::size_t i = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
    i = i == 0 ? 0 : std::min(i - 1, n - 2);
    const double s = t - times_[i];
    const double* c = &coefficients_[6 * i];
    // d^order/ds^order of sum_k c_k s^k = sum_{k >= order} c_k k!/(k - order)! s^(k - order).
    double v = 0.0;
    for (int k = 5; k >= order; --k) {
        double fall = 1.0;
        for (int j = 0; j < order; ++j) fall *= k - j;
        v = v * s + c[k] * fall;
    }
    return v;
}

core::TimeFunction QuinticSpline::toTimeFunction(double scale) const {
    std::vector<double> c = coefficients_;
    for (double& v : c) v *= scale;
    return core::TimeFunction::piecewise(times_, 5, std::move(c));
}

}  // namespace fsim::motion
