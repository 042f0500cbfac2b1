#pragma once
// Small models shared by the natural-coordinate tests. SI units; gravity (0, -9.81, 0).
#include "natural_coords/Model.h"

#include <cmath>

namespace fsim::nc::test {

/// Inertia of a solid box with edges (a, b, c) along body x, y, z [kg m^2].
inline Inertia boxInertia(double m, double a, double b, double c) {
    Inertia I;
    I.xx = m * (b * b + c * c) / 12.0;
    I.yy = m * (a * a + c * c) / 12.0;
    I.zz = m * (a * a + b * b) / 12.0;
    return I;
}

/// A pendulum of length l: body frame at the pivot, x axis along the rod, centre of mass at
/// (l, 0, 0), hinged to ground about z at the origin. Angle 0 = hanging straight down (the
/// ground joint frame's x axis is -y), positive counter-clockwise about +z.
inline Model pendulum(double m, double l, const Inertia& IG, double theta0) {
    Model model;
    model.addBody("bob", m, {l, 0, 0}, IG);
    JointFrame ground{{0, 0, 0}, {0, 0, 1}, {0, -1, 0}};
    JointFrame body{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
    model.addJoint("pivot", JointType::Revolute, "ground", "bob", ground, body, {theta0, 0});
    return model;
}

/// A closed planar four-bar in the x-y plane: ground pivots A = (0,0,0) and D = (d,0,0),
/// crank AB (length a, angle theta from ground x), coupler BC (b), rocker DC (c). Every link
/// has its body frame at its first joint, x along the link, centre of mass at the link middle,
/// box inertia with the given width. Four revolute joints about z: with the rigid-body rows
/// this is 39 constraints for 36 coordinates, 3 of them redundant (out-of-plane). `upper`
/// selects the assembly with C above the line B-D.
struct FourBarGeometry {
    double a = 0.3, b = 0.8, c = 0.6, d = 0.7;
    double ma = 1.0, mb = 2.0, mc = 1.5;
    double width = 0.03;
};
inline Model fourBar(const FourBarGeometry& g, double theta0) {
    Model model;
    model.addBody("crank", g.ma, {g.a / 2, 0, 0}, boxInertia(g.ma, g.a, g.width, g.width));
    model.addBody("coupler", g.mb, {g.b / 2, 0, 0}, boxInertia(g.mb, g.b, g.width, g.width));
    model.addBody("rocker", g.mc, {g.c / 2, 0, 0}, boxInertia(g.mc, g.c, g.width, g.width));
    // Approximate initial angles for the tree part; the loop closes by assembly.
    const double Bx = g.a * std::cos(theta0), By = g.a * std::sin(theta0);
    const double ex = g.d - Bx, ey = -By, e = std::hypot(ex, ey);
    const double along = (g.b * g.b - g.c * g.c + e * e) / (2 * e);
    const double h = std::sqrt(std::max(0.0, g.b * g.b - along * along));
    const double Cx = Bx + along * ex / e - h * ey / e, Cy = By + along * ey / e + h * ex / e;
    const double phiB = std::atan2(Cy - By, Cx - Bx), phiC = std::atan2(Cy, Cx - g.d);
    const JointFrame zAtOrigin{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
    model.addJoint("A", JointType::Revolute, "ground", "crank", zAtOrigin, zAtOrigin, {theta0, 0});
    model.addJoint("B", JointType::Revolute, "crank", "coupler", {{g.a, 0, 0}, {0, 0, 1}, {1, 0, 0}}, zAtOrigin,
                   {phiB - theta0, 0});
    model.addJoint("D", JointType::Revolute, "ground", "rocker", {{g.d, 0, 0}, {0, 0, 1}, {1, 0, 0}}, zAtOrigin,
                   {phiC, 0});
    model.addJoint("C", JointType::Revolute, "coupler", "rocker", {{g.b, 0, 0}, {0, 0, 1}, {1, 0, 0}},
                   {{g.c, 0, 0}, {0, 0, 1}, {1, 0, 0}}, {0, 0});
    return model;
}

}  // namespace fsim::nc::test
