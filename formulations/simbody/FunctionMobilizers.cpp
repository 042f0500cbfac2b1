#include "formulations/simbody/FunctionMobilizers.h"

#include <stdexcept>

namespace fsim::formulations::simbody {

SimTK::Real CoordinateFunctionAdapter::calcDerivative(const SimTK::Array_<int>& components,
                                                      const SimTK::Vector& x) const {
    const int order = int(components.size());
    if (n_ == 0 || order > 2) return 0.0;
    return f_.evaluate(x[0], order);
}

namespace {

SimTK::Vec3 toVec(const model::Vec3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

/// The given axes followed by coordinate axes independent of them (as many as make three).
std::vector<SimTK::Vec3> completeAxes(const std::vector<model::TransformAxis>& given) {
    std::vector<SimTK::Vec3> axes;
    for (const model::TransformAxis& a : given) axes.emplace_back(a.axis[0], a.axis[1], a.axis[2]);
    for (int e = 0; e < 3 && axes.size() < 3; ++e) {
        SimTK::Vec3 u(0);
        u[e] = 1;
        // Independent of those present: non-zero remainder after removing their span.
        SimTK::Vec3 r = u;
        if (axes.size() == 1) r = u - (~u * axes[0]) / axes[0].normSqr() * axes[0];
        if (axes.size() == 2) {
            const SimTK::Vec3 n = axes[0] % axes[1];
            r = (~u * n) * n / n.normSqr();
        }
        if (r.norm() > 1e-3) axes.push_back(u);
    }
    return axes;
}

/// A coupler residual of two arguments (q_dep, q_ind): q_dep - f(q_ind).
class CouplerResidual : public SimTK::Function {
public:
    explicit CouplerResidual(core::CoordinateFunction f) : f_(std::move(f)) {}
    SimTK::Real calcValue(const SimTK::Vector& x) const override { return x[0] - f_.evaluate(x[1], 0); }
    SimTK::Real calcDerivative(const SimTK::Array_<int>& c, const SimTK::Vector& x) const override {
        const int order = int(c.size());
        if (order == 1) return c[0] == 0 ? 1.0 : -f_.evaluate(x[1], 1);
        if (order == 2) return (c[0] == 1 && c[1] == 1) ? -f_.evaluate(x[1], 2) : 0.0;
        return 0.0;
    }
    int getArgumentSize() const override { return 2; }
    int getMaxDerivativeOrder() const override { return 2; }
    SimTK::Function* clone() const override { return new CouplerResidual(f_); }

private:
    core::CoordinateFunction f_;
};

}  // namespace

SimTK::MobilizedBodyIndex addFunctionMobilizer(SimTK::MobilizedBody& parent, const SimTK::Transform& X_PF,
                                               const SimTK::Body& body, const SimTK::Transform& X_BM,
                                               const model::Joint& joint, SimTK::MobilizedBody::Direction dir) {
    if (joint.type == model::JointType::Planar)
        return SimTK::MobilizedBody::Planar(parent, X_PF, body, X_BM, dir).getMobilizedBodyIndex();
    if (joint.type != model::JointType::Custom)
        throw std::logic_error("addFunctionMobilizer: joint '" + joint.name + "' is neither planar nor custom");
    if (joint.coordinateCount() == 0) {
        // Nothing moves (Simbody's custom mobilizers need a mobility): a weld at the constant
        // transform, its rotations in order, then its translations.
        SimTK::Transform X;
        for (const model::TransformAxis& a : joint.transform.rotations)
            X.updR() = X.R() * SimTK::Rotation(a.function.evaluate(0.0), SimTK::UnitVec3(toVec(a.axis)));
        for (const model::TransformAxis& a : joint.transform.translations)
            X.updP() += a.function.evaluate(0.0) * toVec(a.axis);
        const SimTK::Transform X_FM = dir == SimTK::MobilizedBody::Reverse ? ~X : X;
        return SimTK::MobilizedBody::Weld(parent, X_PF * X_FM, body, X_BM).getMobilizedBodyIndex();
    }
    std::vector<const SimTK::Function*> functions;
    std::vector<std::vector<int>> indices;
    std::vector<SimTK::Vec3> axes;
    for (const auto* list : {&joint.transform.rotations, &joint.transform.translations}) {
        const std::vector<SimTK::Vec3> full = completeAxes(*list);
        for (size_t k = 0; k < 3; ++k) {
            axes.push_back(full[k]);
            if (k < list->size() && (*list)[k].coordinate >= 0) {
                functions.push_back(new CoordinateFunctionAdapter((*list)[k].function, 1));
                indices.push_back({(*list)[k].coordinate});
            } else {
                const double c = k < list->size() ? (*list)[k].function.evaluate(0.0) : 0.0;
                functions.push_back(new CoordinateFunctionAdapter(core::CoordinateFunction::constant(c), 0));
                indices.emplace_back();
            }
        }
    }
    return SimTK::MobilizedBody::FunctionBased(parent, X_PF, body, X_BM, joint.coordinateCount(), functions, indices,
                                               axes, dir)
        .getMobilizedBodyIndex();
}

SimTK::ConstraintIndex addCoupler(SimTK::SimbodyMatterSubsystem& matter, const model::CoordinateCoupler& coupler,
                                  SimTK::MobilizedBodyIndex dependent, SimTK::MobilizedBodyIndex independent) {
    SimTK::Array_<SimTK::MobilizedBodyIndex> bodies{dependent, independent};
    SimTK::Array_<SimTK::MobilizerQIndex> q{SimTK::MobilizerQIndex(coupler.dependentCoordinate),
                                            SimTK::MobilizerQIndex(coupler.independentCoordinate)};
    return SimTK::Constraint::CoordinateCoupler(matter, new CouplerResidual(coupler.function), bodies, q)
        .getConstraintIndex();
}

}  // namespace fsim::formulations::simbody
