// Ellipsoid wrapping: the shortest path by a Newton solve on the tangency conditions, with the
// surface geodesic integrated by fixed-step RK4.
#include "wrap/WrapSurface.h"

#include <Eigen/LU>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsim::wrap {

namespace {

/// The ellipsoid x^T D^-2 x = 1 with its inverse squared semi-axes d2 = (1/a^2, 1/b^2, 1/c^2).
struct Surface {
    Vec3 d2;
    Vec3 gradient(const Vec3& x) const { return x.cwiseProduct(d2); }  // half of grad F
    Vec3 normal(const Vec3& x) const { return gradient(x).normalized(); }
    /// Geodesic acceleration at unit speed: x'' = -(t^T D^-2 t) D^-2 x / |D^-2 x|^2.
    Vec3 acceleration(const Vec3& x, const Vec3& t) const {
        const Vec3 g = gradient(x);
        return -(t.dot(t.cwiseProduct(d2)) / g.squaredNorm()) * g;
    }
    /// Back onto the surface (radial scaling) with the direction made tangent and unit.
    void project(Vec3& x, Vec3& t) const {
        x /= std::sqrt(x.dot(x.cwiseProduct(d2)));
        const Vec3 n = normal(x);
        t -= t.dot(n) * n;
        t.normalize();
    }
    /// Follows the geodesic from (x, t) for arc length `length` (may be negative) in `steps` RK4 steps.
    void integrate(Vec3& x, Vec3& t, double length, int steps) const {
        const double h = length / steps;
        for (int i = 0; i < steps; ++i) {
            const Vec3 k1x = t, k1t = acceleration(x, t);
            const Vec3 x2 = x + 0.5 * h * k1x, t2 = t + 0.5 * h * k1t;
            const Vec3 k2x = t2, k2t = acceleration(x2, t2);
            const Vec3 x3 = x + 0.5 * h * k2x, t3 = t + 0.5 * h * k2t;
            const Vec3 k3x = t3, k3t = acceleration(x3, t3);
            const Vec3 x4 = x + h * k3x, t4 = t + h * k3t;
            const Vec3 k4x = t4, k4t = acceleration(x4, t4);
            x += (h / 6) * (k1x + 2 * k2x + 2 * k3x + k4x);
            t += (h / 6) * (k1t + 2 * k2t + 2 * k3t + k4t);
            project(x, t);
        }
    }
};

/// Unknowns z = (u, v, l): T1 = D normalize(u0 + u e1 + v e2) and the geodesic's length l.
struct TangencyProblem {
    const Surface& surface;
    Vec3 dim, u0, e1, e2, P, S;
    int steps;

    Vec3 calcT1(const Eigen::Vector3d& z) const { return dim.cwiseProduct((u0 + z[0] * e1 + z[1] * e2).normalized()); }
    /// Residuals (sines of angles): (T1 - P) tangent at T1; (S - T2) tangent at T2 and along the
    /// geodesic's arriving direction t2. Also returns T2 and t2.
    Eigen::Vector3d calcResidual(const Eigen::Vector3d& z, Vec3& T1, Vec3& T2, Vec3& t2) const {
        T1 = calcT1(z);
        const Vec3 d1 = (T1 - P).normalized();
        const Vec3 n1 = surface.normal(T1);
        Vec3 x = T1, t = d1;
        surface.project(x, t);
        surface.integrate(x, t, z[2], steps);
        T2 = x;
        t2 = t;
        const Vec3 n2 = surface.normal(T2);
        const Vec3 d2 = (S - T2).normalized();
        return Eigen::Vector3d(n1.dot(d1), n2.dot(d2), n2.cross(t2).dot(d2));
    }
};

/// Damped Newton on the tangency residuals from z (finite-difference Jacobian); true when converged.
bool solveTangency(const TangencyProblem& problem, double lScale, Eigen::Vector3d& z, Eigen::Vector3d& res, Vec3& T1,
                   Vec3& T2, Vec3& t2) {
    res = problem.calcResidual(z, T1, T2, t2);
    bool converged = false;
    for (int iter = 0; iter < 60 && !converged; ++iter) {
        if (res.lpNorm<Eigen::Infinity>() < 1e-13) {
            converged = true;
            break;
        }
        Eigen::Matrix3d J;
        for (int j = 0; j < 3; ++j) {
            const double h = j < 2 ? 1e-6 : 1e-6 * lScale;
            Eigen::Vector3d zp = z, zm = z;
            zp[j] += h;
            zm[j] -= h;
            Vec3 a, b, c;
            J.col(j) = (problem.calcResidual(zp, a, b, c) - problem.calcResidual(zm, a, b, c)) / (2 * h);
        }
        const Eigen::Vector3d step = J.fullPivLu().solve(-res);
        // Damped step: halve until the residual falls.
        double alpha = 1;
        for (int k = 0; k < 20; ++k, alpha *= 0.5) {
            const Eigen::Vector3d zt = z + alpha * step;
            Vec3 a, b, c;
            const Eigen::Vector3d rt = problem.calcResidual(zt, a, b, c);
            if (rt.norm() < res.norm() || k == 19) {
                z = zt;
                res = problem.calcResidual(z, T1, T2, t2);
                break;
            }
        }
        if (alpha * step.norm() < 1e-15 * (1 + std::abs(z[2]) / lScale)) converged = res.norm() < 1e-9;
        if (iter == 20 && res.norm() > 1e-6) break;  // stalled: Newton is quadratic near the solution
    }
    return converged;
}

}  // namespace

WrapEllipsoid::WrapEllipsoid(const Vec3& dimensions, Quadrant quadrant, int geodesicSteps)
    : m_dim(dimensions), m_quadrant(quadrant), m_steps(geodesicSteps) {
    for (int i = 0; i < 3; ++i)
        if (!(dimensions[i] > 0) || !std::isfinite(dimensions[i]))
            throw std::invalid_argument("WrapEllipsoid: every semi-axis must be positive and finite");
    if (geodesicSteps < 4) throw std::invalid_argument("WrapEllipsoid: geodesicSteps must be at least 4");
}

SegmentWrap WrapEllipsoid::calcWrap(const Vec3& p_WP, const Vec3& p_WS) const {
    // The decision, the side and the starting guess, in the image where the surface is the unit sphere.
    const Vec3 Pm = p_WP.cwiseQuotient(m_dim), Sm = p_WS.cwiseQuotient(m_dim);
    const SegmentWrap mapped = WrapSphere(1.0, m_quadrant).calcWrap(Pm, Sm);
    SegmentWrap r = calcStraightSegment(p_WP, p_WS);
    r.endPointInside = mapped.endPointInside;
    r.straightLineIntersects = mapped.straightLineIntersects;
    if (!mapped.wraps) return r;

    Surface surface{Vec3(1 / (m_dim.x() * m_dim.x()), 1 / (m_dim.y() * m_dim.y()), 1 / (m_dim.z() * m_dim.z()))};
    const Vec3 u0 = mapped.p_WT1;
    const Vec3 tau = (mapped.p_WT1 - Pm).normalized();  // travel direction on the unit sphere at T1'
    const Vec3 side = u0.cross(tau);
    // Length guess: the image of the unit-sphere great-circle arc, as a polyline.
    const double thetaM = mapped.surfaceLength;
    double l0 = 0;
    Vec3 prev = m_dim.cwiseProduct(u0);
    for (int k = 1; k <= 32; ++k) {
        const double phi = thetaM * k / 32;
        const Vec3 cur = m_dim.cwiseProduct(std::cos(phi) * u0 + std::sin(phi) * tau);
        l0 += (cur - prev).norm();
        prev = cur;
    }
    TangencyProblem problem{surface, m_dim, u0, tau, side, p_WP, p_WS, m_steps};

    // Newton from the image of the sphere's solution; where it stalls (a stationary point of the
    // residual's norm away from the solution), again from a fixed list of nearby starts.
    static const double kStarts[][3] = {{0, 0, 1},      {-0.3, 0, 1},    {0.3, 0, 1},   {0, -0.3, 1},
                                        {0, 0.3, 1},    {-0.3, -0.3, 1}, {0.3, 0.3, 1}, {-0.3, 0.3, 1},
                                        {0.3, -0.3, 1}, {0, 0, 4},       {0, 0, 0.5},   {0.3, 0, 4}};
    Eigen::Vector3d z;
    Vec3 T1, T2, t2;
    Eigen::Vector3d res;
    bool converged = false;
    for (const auto& start : kStarts) {
        z = Eigen::Vector3d(start[0], start[1], start[2] * l0);
        converged = solveTangency(problem, m_dim.maxCoeff(), z, res, T1, T2, t2) && z[2] >= 0 && t2.dot(p_WS - T2) > 0;
        if (converged) break;
    }
    if (!converged) {
        std::ostringstream os;
        os.precision(17);
        os << "WrapEllipsoid: no shortest path found from P = (" << p_WP.transpose() << ") to S = (" << p_WS.transpose()
           << ") over semi-axes (" << m_dim.transpose() << "), residual " << res.norm();
        throw std::runtime_error(os.str());
    }
    r.p_WT1 = T1;
    r.p_WT2 = T2;
    r.surfaceLength = z[2];
    completeWrappedSegment(r, p_WP, p_WS);
    return r;
}

}  // namespace fsim::wrap
