#include "motion/SmoothingSpline.h"

#include "motion/QuinticSpline.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fsim::motion {

namespace {

/// Omega's eigen-decomposition and U^T y.
struct Spectrum {
    Eigen::MatrixXd U;
    Eigen::VectorXd w, z;  // eigenvalues (>= 0), U^T y
};

Spectrum spectrum(const std::vector<double>& t, const std::vector<double>& y) {
    const std::size_t n = t.size();
    if (n < 4 || n > 3000)
        throw std::invalid_argument("a smoothing spline needs 4 to 3000 points, got " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(y[i]))
            throw std::invalid_argument("smoothing spline value " + std::to_string(i) + " is not finite");
    // Column j of the penalty's square root: for the interpolating spline through the unit vector
    // e_j, on piece i with s = h u, f''' = alpha + beta h u + gamma h^2 u^2, u in [0, 1]; its
    // integral of squares is h v^T Hilbert3 v with v = (alpha, beta h, gamma h^2), and
    // Hilbert3 = L L^T, so the rows sqrt(h) L^T v of every piece stacked give Omega = W^T W.
    Eigen::Matrix3d hilbert;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) hilbert(r, c) = 1.0 / (r + c + 1);
    const Eigen::Matrix3d LT = hilbert.llt().matrixU();
    Eigen::MatrixXd W(3 * (n - 1), n);
    std::vector<double> e(n, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
        e[j] = 1.0;
        const QuinticSpline s(t, e);
        e[j] = 0.0;
        const std::vector<double>& c = s.coefficients();
        for (std::size_t i = 0; i + 1 < n; ++i) {
            const double h = t[i + 1] - t[i];
            const Eigen::Vector3d v(6 * c[6 * i + 3], 24 * c[6 * i + 4] * h, 60 * c[6 * i + 5] * h * h);
            W.block<3, 1>(static_cast<Eigen::Index>(3 * i), static_cast<Eigen::Index>(j)) = std::sqrt(h) * (LT * v);
        }
    }
    // The quadratics are Omega's null space exactly (the interpolant of a quadratic is itself, its
    // third derivative zero): split them off by an orthonormal basis, so that rounding in the
    // penalty's large eigenvalues cannot leak into them. Q = [Q3 P] from the QR factors of the
    // (scaled) Vandermonde matrix; the eigenvectors are Q3 (eigenvalue 0) and P V with
    // P^T Omega P = V diag(w) V^T.
    const Eigen::Index N = static_cast<Eigen::Index>(n);
    const double t0 = t.front(), span = t.back() - t.front();
    Eigen::MatrixXd vandermonde(N, 3);
    for (Eigen::Index i = 0; i < N; ++i) {
        const double x = (t[static_cast<std::size_t>(i)] - t0) / span;
        vandermonde(i, 0) = 1.0, vandermonde(i, 1) = x, vandermonde(i, 2) = x * x;
    }
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(vandermonde);
    const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(N, N);
    const Eigen::MatrixXd P = Q.rightCols(N - 3);
    const Eigen::MatrixXd WP = W * P;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(WP.transpose() * WP);
    Spectrum sp;
    sp.U.resize(N, N);
    sp.U.leftCols(3) = Q.leftCols(3);
    sp.U.rightCols(N - 3) = P * eig.eigenvectors();
    sp.w = Eigen::VectorXd::Zero(N);
    sp.w.tail(N - 3) = eig.eigenvalues().cwiseMax(0.0);
    const Eigen::Map<const Eigen::VectorXd> yv(y.data(), static_cast<Eigen::Index>(n));
    sp.z = sp.U.transpose() * yv;
    return sp;
}

/// GCV and its parts at lambda.
void criterion(const Spectrum& sp, double lambda, double& gcv, double& rss, double& trResidual) {
    rss = 0.0, trResidual = 0.0;
    for (Eigen::Index k = 0; k < sp.w.size(); ++k) {
        const double r = lambda * sp.w[k] / (1.0 + lambda * sp.w[k]);  // eigenvalue of I - A
        rss += r * r * sp.z[k] * sp.z[k];
        trResidual += r;
    }
    const double n = static_cast<double>(sp.w.size());
    gcv = trResidual > 0 ? n * rss / (trResidual * trResidual) : std::numeric_limits<double>::infinity();
}

SmoothingFit fitAt(const Spectrum& sp, double lambda) {
    SmoothingFit f;
    f.lambda = lambda;
    double rss, tr;
    criterion(sp, lambda, f.gcv, rss, tr);
    const double n = static_cast<double>(sp.w.size());
    f.degreesOfFreedom = n - tr;
    f.variance = tr > 0 ? rss / tr : 0.0;
    Eigen::VectorXd g(sp.w.size());
    for (Eigen::Index k = 0; k < sp.w.size(); ++k) g[k] = sp.z[k] / (1.0 + lambda * sp.w[k]);
    const Eigen::VectorXd fitted = sp.U * g;
    f.fitted.assign(fitted.data(), fitted.data() + fitted.size());
    return f;
}

}  // namespace

SmoothingFit smoothQuintic(const std::vector<double>& times, const std::vector<double>& values, double lambda) {
    if (!(lambda >= 0) || !std::isfinite(lambda))
        throw std::invalid_argument("a smoothing parameter must be >= 0, got " + std::to_string(lambda));
    return fitAt(spectrum(times, values), lambda);
}

SmoothingFit smoothQuinticGcv(const std::vector<double>& times, const std::vector<double>& values) {
    const Spectrum sp = spectrum(times, values);
    // The scale at which lambda w is of order one for a typical eigenvalue; search 20 decades
    // either side on a grid of tenths of a decade, then refine the best bracket by golden section
    // in log lambda.
    const double mean = sp.w.sum() / static_cast<double>(sp.w.size());
    const double center = std::log10(1.0 / std::max(mean, 1e-300));
    double bestU = center - 20, bestG = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 400; ++k) {
        const double u = center - 20 + 0.1 * k;
        double g, rss, tr;
        criterion(sp, std::pow(10.0, u), g, rss, tr);
        if (g < bestG) bestG = g, bestU = u;
    }
    double a = bestU - 0.1, b = bestU + 0.1;
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    auto G = [&](double u) {
        double g, rss, tr;
        criterion(sp, std::pow(10.0, u), g, rss, tr);
        return g;
    };
    double c = b - phi * (b - a), d = a + phi * (b - a), gc = G(c), gd = G(d);
    for (int it = 0; it < 60; ++it) {
        if (gc < gd) b = d, d = c, gd = gc, c = b - phi * (b - a), gc = G(c);
        else a = c, c = d, gc = gd, d = a + phi * (b - a), gd = G(d);
    }
    return fitAt(sp, std::pow(10.0, 0.5 * (a + b)));
}

}  // namespace fsim::motion
