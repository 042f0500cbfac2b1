// Body frames composed from the description's joint definitions (no formulation).
#include "validation/ReferenceKinematics.h"

#include "formulations/Formulation.h"

#include <cmath>
#include <stdexcept>

namespace fsim::validation::detail {

namespace {

using model::Vec3;
using Mat = std::array<std::array<double, 3>, 3>;

Mat mul(const Mat& a, const Mat& b) {
    Mat c{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
    return c;
}
Vec3 mul(const Mat& a, const Vec3& v) {
    Vec3 r{0, 0, 0};
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) r[i] += a[i][k] * v[k];
    return r;
}
Mat transpose(const Mat& a) {
    Mat t{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
    return t;
}
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }

/// Rotation by angle about unit axis u (Rodrigues).
Mat rotation(const Vec3& u, double angle) {
    const double c = std::cos(angle), s = std::sin(angle), v = 1 - c;
    return Mat{{{c + u[0] * u[0] * v, u[0] * u[1] * v - u[2] * s, u[0] * u[2] * v + u[1] * s},
                {u[1] * u[0] * v + u[2] * s, c + u[1] * u[1] * v, u[1] * u[2] * v - u[0] * s},
                {u[2] * u[0] * v - u[1] * s, u[2] * u[1] * v + u[0] * s, c + u[2] * u[2] * v}}};
}

RefFrame compose(const RefFrame& a, const RefFrame& b) { return {mul(a.R, b.R), add(mul(a.R, b.p), a.p)}; }
RefFrame inverse(const RefFrame& a) {
    const Mat t = transpose(a.R);
    return {t, scale(mul(t, a.p), -1.0)};
}

/// A joint frame in its body: columns x = reference, y = z x x, z = axis.
RefFrame jointFrame(const model::JointFrame& f) {
    const Vec3& x = f.reference;
    const Vec3& z = f.axis;
    const Vec3 y{z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]};
    RefFrame r;
    for (int i = 0; i < 3; ++i) {
        r.R[i][0] = x[i];
        r.R[i][1] = y[i];
        r.R[i][2] = z[i];
    }
    r.p = f.location;
    return r;
}

/// The child joint frame in the parent joint frame at the joint's coordinates q.
RefFrame jointMotion(const model::Joint& j, const std::vector<double>& q) {
    const Vec3 ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
    RefFrame X;
    switch (j.type) {
        case model::JointType::Weld:
            break;
        case model::JointType::Revolute:
            X.R = rotation(ez, q[0]);
            break;
        case model::JointType::Universal:
            X.R = mul(rotation(ex, q[0]), rotation(ey, q[1]));
            break;
        case model::JointType::Spherical:
            X.R = mul(mul(rotation(ex, q[0]), rotation(ey, q[1])), rotation(ez, q[2]));
            break;
        case model::JointType::Planar:
            X.R = rotation(ez, q[0]);
            X.p = {q[1], q[2], 0};
            break;
        case model::JointType::Custom: {
            auto value = [&](const model::TransformAxis& a) {
                return a.function.evaluate(a.coordinate >= 0 ? q[static_cast<std::size_t>(a.coordinate)] : 0.0);
            };
            for (const model::TransformAxis& a : j.transform.rotations) X.R = mul(X.R, rotation(a.axis, value(a)));
            for (const model::TransformAxis& a : j.transform.translations) X.p = add(X.p, scale(a.axis, value(a)));
            break;
        }
    }
    return X;
}

}  // namespace

std::vector<RefFrame> referenceBodyFrames(const model::ModelDescription& d, const std::vector<double>& q) {
    if (!d.graph.isTree()) throw std::invalid_argument("referenceBodyFrames: the model has closed loops");
    const std::vector<formulations::CoordinateRef> layout = formulations::coordinateLayout(d);
    std::vector<std::vector<double>> jq(d.joints.size());
    for (std::size_t k = 0; k < layout.size(); ++k) jq[static_cast<std::size_t>(layout[k].joint)].push_back(q.at(k));
    std::vector<RefFrame> frames(d.bodies.size());
    auto frameOf = [&](int b) { return b == model::kGround ? RefFrame{} : frames[static_cast<std::size_t>(b)]; };
    for (const int ji : d.graph.treeJoints) {
        const model::Joint& j = d.joints[static_cast<std::size_t>(ji)];
        const RefFrame X_PC = jointMotion(j, jq[static_cast<std::size_t>(ji)]);
        const RefFrame P = jointFrame(j.inParent), C = jointFrame(j.inChild);
        if (!d.graph.reversedInTree(ji, d.joints)) {  // parent placed: X_GChild = X_GParent P X_PC C^-1
            frames[static_cast<std::size_t>(j.childIndex)] =
                compose(compose(compose(frameOf(j.parentIndex), P), X_PC), inverse(C));
        } else {  // child placed: X_GParent = X_GChild C X_PC^-1 P^-1
            frames[static_cast<std::size_t>(j.parentIndex)] =
                compose(compose(compose(frameOf(j.childIndex), C), inverse(X_PC)), inverse(P));
        }
    }
    return frames;
}

Vec3 referencePoint(const std::vector<RefFrame>& frames, int body, const Vec3& p_B) {
    if (body == model::kGround) return p_B;
    const RefFrame& f = frames.at(static_cast<std::size_t>(body));
    return add(mul(f.R, p_B), f.p);
}

}  // namespace fsim::validation::detail
