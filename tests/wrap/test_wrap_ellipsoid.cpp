// The ellipsoid's iterative shortest path: equal semi-axes give the sphere's closed form, a path in a
// principal plane follows that plane's ellipse, and the length converges as the geodesic is refined.
#include "wrap/WrapSurface.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsim::wrap;

namespace {
struct PS {
    Vec3 P, S;
};
std::vector<PS> wrappingCases() {
    return {{Vec3(0.06, 0.01, 0.0), Vec3(-0.05, -0.02, 0.01)},
            {Vec3(0.02, 0.07, -0.03), Vec3(-0.01, -0.06, 0.04)},
            {Vec3(0.05, 0.05, 0.05), Vec3(-0.04, -0.03, -0.06)}};
}
}  // namespace

// RK4 with 200 steps along an arc of at most ~pi R has a global error ~ (pi/200)^4 R / 100 ~ 1e-11 m.
TEST(WrapEllipsoid, EqualSemiAxesReduceToTheSphere) {
    const double R = 0.025;
    for (const char* q : {"all", "+x", "-y", "+z"}) {
        const WrapSphere sphere(R, Quadrant::parse(q));
        const WrapEllipsoid ell(Vec3(R, R, R), Quadrant::parse(q));
        for (const auto& c : wrappingCases()) {
            const SegmentWrap s = sphere.calcWrap(c.P, c.S), e = ell.calcWrap(c.P, c.S);
            ASSERT_EQ(s.wraps, e.wraps) << q;
            EXPECT_NEAR(e.length, s.length, 1e-9) << q;
            if (!s.wraps) continue;
            EXPECT_LT((e.p_WT1 - s.p_WT1).norm(), 1e-8) << q;
            EXPECT_LT((e.p_WT2 - s.p_WT2).norm(), 1e-8) << q;
        }
    }
}

// P and S in the z = 0 plane of a triaxial ellipsoid: by symmetry the shortest path stays in that
// plane and follows the ellipse x^2/a^2 + y^2/b^2 = 1. Tangent points map to tangent points under
// x -> x/(a, b), so they follow from the unit circle's; the arc is integrated by Simpson's rule
// (20000 intervals: error ~1e-16).
TEST(WrapEllipsoid, PrincipalPlanePathFollowsTheEllipse) {
    const double a = 0.03, b = 0.018, c = 0.045;
    const Vec3 P(0.05, 0.035, 0), S(-0.045, 0.03, 0);
    const SegmentWrap w = WrapEllipsoid(Vec3(a, b, c), Quadrant::parse("-y"), 400).calcWrap(P, S);
    ASSERT_TRUE(w.wraps);
    auto tangentAngle = [&](const Vec3& X, double sense) {
        const double px = X.x() / a, py = X.y() / b, r = std::hypot(px, py);
        return std::atan2(py, px) + sense * std::acos(1 / r);
    };
    // Round the -y side: from P (first quadrant) clockwise to S (second quadrant).
    const double phi1 = tangentAngle(P, -1), phi2 = tangentAngle(S, +1) - 2 * 3.14159265358979323846;
    const int n = 20000;
    double arc = 0;
    for (int i = 0; i <= n; ++i) {
        const double phi = phi1 + (phi2 - phi1) * i / n;
        const double f = std::hypot(a * std::sin(phi), b * std::cos(phi));
        arc += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
    }
    arc *= std::abs(phi2 - phi1) / n / 3;
    const Vec3 T1(a * std::cos(phi1), b * std::sin(phi1), 0), T2(a * std::cos(phi2), b * std::sin(phi2), 0);
    const double expected = (P - T1).norm() + arc + (S - T2).norm();
    EXPECT_NEAR(w.length, expected, 1e-10);
    EXPECT_LT((w.p_WT1 - T1).norm(), 1e-8);
    EXPECT_LT((w.p_WT2 - T2).norm(), 1e-8);
}

// Halving the step divides the length error by ~16 (RK4): the differences between successive
// refinements shrink by at least 8, and the finest is within 1e-10 m of the extrapolated limit.
TEST(WrapEllipsoid, LengthConvergesUnderRefinement) {
    const Vec3 dim(0.03, 0.02, 0.04);
    for (const auto& c : wrappingCases()) {
        std::vector<double> L;
        for (int steps : {10, 20, 40, 80, 160}) L.push_back(WrapEllipsoid(dim, {}, steps).calcWrap(c.P, c.S).length);
        for (size_t i = 2; i < L.size(); ++i) {
            const double prev = std::abs(L[i - 1] - L[i - 2]), cur = std::abs(L[i] - L[i - 1]);
            if (prev > 1e-13) {
                EXPECT_LT(cur, prev / 8) << i;
            }
        }
        const double limit = L.back() + (L.back() - L[L.size() - 2]) / 15;  // Richardson, order 4
        EXPECT_NEAR(WrapEllipsoid(dim).calcWrap(c.P, c.S).length, limit, 1e-10);
    }
}

TEST(WrapEllipsoid, RefusesBadDimensions) {
    EXPECT_THROW(WrapEllipsoid(Vec3(0.1, 0, 0.1)), std::invalid_argument);
    EXPECT_THROW(WrapEllipsoid(Vec3(0.1, 0.1, std::nan(""))), std::invalid_argument);
    EXPECT_THROW(WrapEllipsoid(Vec3(0.1, 0.1, 0.1), {}, 2), std::invalid_argument);
}

// A pose of arm26's TRIlonghh where Newton from the sphere's image stalls (a stationary point of the
// residual's norm): the restarts find the wrapped path, tangent to the surface at both tangent
// points, with the length converging under refinement.
TEST(WrapEllipsoid, AStalledStartIsRecoveredByTheRestarts) {
    const Vec3 dim(0.035, 0.02, 0.02);
    const Vec3 P(-0.041745527161359694, 0.024253208527476002, -0.0059132079339932128);
    const Vec3 S(0.055956683912619876, -0.092999584740299762, 0.028101887189919184);
    const SegmentWrap w = WrapEllipsoid(dim, Quadrant::parse("z")).calcWrap(P, S);
    ASSERT_TRUE(w.wraps);
    ASSERT_TRUE(w.straightLineIntersects);
    // Tangency at both ends: the straight pieces lie in the tangent planes.
    auto normal = [&](const Vec3& x) { return Vec3(x.cwiseQuotient(dim.cwiseProduct(dim))).normalized(); };
    EXPECT_LT(std::abs(normal(w.p_WT1).dot((P - w.p_WT1).normalized())), 1e-9);
    EXPECT_LT(std::abs(normal(w.p_WT2).dot((S - w.p_WT2).normalized())), 1e-9);
    // On the surface.
    EXPECT_NEAR(w.p_WT1.cwiseQuotient(dim).norm(), 1.0, 1e-12);
    EXPECT_NEAR(w.p_WT2.cwiseQuotient(dim).norm(), 1.0, 1e-12);
    // Longer than the straight line through the surface.
    EXPECT_GT(w.length, (S - P).norm());
    std::vector<double> L;
    for (int steps : {50, 100, 200}) L.push_back(WrapEllipsoid(dim, Quadrant::parse("z"), steps).calcWrap(P, S).length);
    EXPECT_LT(std::abs(L[2] - L[1]), std::abs(L[1] - L[0]) / 8 + 1e-14);
    EXPECT_NEAR(w.length, L[2], 1e-14);
}
