#include "formulations/simbody/SimbodyBuilder.h"

#include "formulations/Formulation.h"
#include "formulations/simbody/FunctionMobilizers.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace fsim::formulations::simbody {

SimTK::Real TimeFunctionAdapter::calcDerivative(const SimTK::Array_<int>& components, const SimTK::Vector& x) const {
    const int order = int(components.size());
    if (order > 2) return 0.0;  // not needed by PrescribedMotion
    return f_.evaluate(x[0], order);
}

SimTK::Transform toTransform(const model::JointFrame& f) {
    const SimTK::Rotation R(SimTK::UnitVec3(toVec3(f.axis)), SimTK::ZAxis, toVec3(f.reference), SimTK::XAxis);
    return SimTK::Transform(R, toVec3(f.location));
}

int orthonormalBasisInto(const double* in, int count, int n, double tol, double* out, double* v) {
    int size = 0;
    for (int i = 0; i < count; ++i) {
        const double* x = in + size_t(i) * n;
        double n0 = 0;
        for (int k = 0; k < n; ++k) {
            v[k] = x[k];
            n0 += v[k] * v[k];
        }
        n0 = std::sqrt(n0);
        for (int pass = 0; pass < 2; ++pass)
            for (int b = 0; b < size; ++b) {
                const double* e = out + size_t(b) * n;
                double d = 0;
                for (int k = 0; k < n; ++k) d += v[k] * e[k];
                for (int k = 0; k < n; ++k) v[k] -= d * e[k];
            }
        double norm = 0;
        for (int k = 0; k < n; ++k) norm += v[k] * v[k];
        norm = std::sqrt(norm);
        if (norm <= tol * std::max(1.0, n0)) continue;
        double* o = out + size_t(size) * n;
        for (int k = 0; k < n; ++k) o[k] = v[k] / norm;
        ++size;
    }
    return size;
}

std::vector<std::vector<double>> orthonormalBasis(const std::vector<std::vector<double>>& vectors, double tol,
                                                  std::vector<int>* independent) {
    std::vector<std::vector<double>> basis;
    if (independent) independent->clear();
    for (int i = 0; i < int(vectors.size()); ++i) {
        std::vector<double> v = vectors[i];
        double n0 = 0;
        for (double x : v) n0 += x * x;
        n0 = std::sqrt(n0);
        for (int pass = 0; pass < 2; ++pass)
            for (const auto& b : basis) {
                double d = 0;
                for (size_t k = 0; k < v.size(); ++k) d += v[k] * b[k];
                for (size_t k = 0; k < v.size(); ++k) v[k] -= d * b[k];
            }
        double n = 0;
        for (double x : v) n += x * x;
        n = std::sqrt(n);
        if (n <= tol * std::max(1.0, n0)) continue;
        for (double& x : v) x /= n;
        basis.push_back(v);
        if (independent) independent->push_back(i);
    }
    return basis;
}

namespace {

/// A moving point's location component: a core::TimeFunction of the coordinate (the angle in place
/// of the time), as the plugin's PathPointFunction.
class MovingPointFunction : public fsim::PathPointFunction {
public:
    explicit MovingPointFunction(core::TimeFunction f) : f_(std::move(f)) {}
    double value(double q) const override { return f_.evaluate(q, 0); }
    double derivative(double q) const override { return f_.evaluate(q, 1); }

private:
    core::TimeFunction f_;
};

/// A description wrap object as the plugin's wrapping surface (MusclePath.h).
fsim::MusclePathWrap toPathWrap(const model::WrapObject& o, const model::MuscleWrap& w) {
    fsim::MusclePathWrap p;
    switch (o.type) {
        case model::WrapType::Cylinder:
            p.shape = fsim::MusclePathWrap::Shape::Cylinder;
            break;
        case model::WrapType::Sphere:
            p.shape = fsim::MusclePathWrap::Shape::Sphere;
            break;
        case model::WrapType::Ellipsoid:
            p.shape = fsim::MusclePathWrap::Shape::Ellipsoid;
            break;
    }
    SimTK::Mat33 R;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = o.rotation[r][c];
    p.X_BW = SimTK::Transform(SimTK::Rotation(R, true), toVec3(o.translation));
    p.radius = o.radius;
    p.length = o.length;
    p.dimensions = toVec3(o.dimensions);
    p.quadrantAxis = o.quadrantAxis;
    p.quadrantSign = o.quadrantSign;
    p.rangeBegin = w.rangeBegin;
    p.rangeEnd = w.rangeEnd;
    return p;
}

std::string jointLabel(const model::ModelDescription& d, int j) { return "joint '" + d.joints[j].name + "'"; }

SimTK::MassProperties massProperties(const model::Body& b) {
    const SimTK::Vec3 com = toVec3(b.centerOfMass);
    const auto& I = b.inertia;
    // Tensor entries as given (products are the tensor's entries, ModelDescription.h).
    const SimTK::Inertia Ig(I[0][0], I[1][1], I[2][2], I[0][1], I[0][2], I[1][2]);
    // About the body origin: parallel-axis theorem (the shift is even in the offset).
    return SimTK::MassProperties(b.mass, com, Ig.shiftFromMassCenter(-com, b.mass));
}

}  // namespace

SimTK::Rotation SimbodyModel::jointFrameRotationInGround(const SimTK::State& s, int bodyIndex,
                                                         const model::JointFrame& f) const {
    if (bodyIndex != model::kGround && folded.at(bodyIndex)) return X_GB[bodyIndex].R() * toTransform(f).R();
    return body(bodyIndex).getBodyRotation(s) * toTransform(f).R();
}

namespace {
/// Per description body: may it be folded into Ground when welded to it? Not when a closure
/// joint, a moving path point or an external load refers to it (those read its own frame).
std::vector<bool> foldable(const model::ModelDescription& desc) {
    std::vector<bool> ok(desc.bodies.size(), true);
    auto no = [&](int b) {
        if (b != model::kGround) ok.at(b) = false;
    };
    for (int j : desc.graph.closureJoints) {
        no(desc.joints[j].parentIndex);
        no(desc.joints[j].childIndex);
    }
    for (const model::Muscle& mu : desc.muscles)
        for (const model::PathPoint& p : mu.path)
            if (p.isMoving()) no(p.bodyIndex);
    for (const model::ExternalLoad& l : desc.externalLoads) {
        no(l.bodyIndex);
        no(l.forceFrame);
        no(l.pointFrame);
    }
    return ok;
}
}  // namespace

double SimbodyModel::closureError(const SimTK::State& s) const {
    double e = 0;
    for (const ClosureEquation& c : closure) {
        if (!c.enabled) continue;
        const SimTK::Vector perr = matter.getConstraint(c.constraint).getPositionErrorsAsVector(s);
        for (int i = 0; i < perr.size(); ++i) e = std::max(e, std::abs(perr[i]));
    }
    return e;
}

std::unique_ptr<SimbodyModel> buildSimbodyModel(const model::ModelDescription& desc,
                                                const SimbodyModel::Options& options) {
    auto mp = std::make_unique<SimbodyModel>();
    SimbodyModel& m = *mp;
    m.desc = &desc;
    m.options = options;
    const int nb = int(desc.bodies.size());
    const int nj = int(desc.joints.size());
    m.bodies.assign(nb, SimTK::MobilizedBodyIndex());
    m.folded.assign(nb, false);
    m.X_GB.assign(nb, SimTK::Transform());
    m.jointMobod.assign(nj, SimTK::MobilizedBodyIndex());
    m.reversed.assign(nj, false);
    const std::vector<bool> canFold = options.foldGroundWelds ? foldable(desc) : std::vector<bool>(nb, false);
    double foldedEnergy = 0;  // the folded bodies' gravitational potential energy, -m g . p_com

    // ---------------------------------------------------------------- tree
    for (int j : desc.graph.treeJoints) {
        const model::Joint& J = desc.joints[j];
        const bool rev = desc.graph.reversedInTree(j, desc.joints);
        m.reversed[j] = rev;
        const int inboard = rev ? J.childIndex : J.parentIndex;
        const int outboard = rev ? J.parentIndex : J.childIndex;
        if (outboard == model::kGround)
            throw std::runtime_error(jointLabel(desc, j) + ": cannot mount ground as a child");
        if (inboard != model::kGround && !m.bodies[inboard].isValid())
            throw std::runtime_error(jointLabel(desc, j) + ": inboard body not yet built");
        const bool inboardFolded = inboard != model::kGround && m.folded[inboard];
        // The fixed frame in the inboard mobilized body (Ground for a folded inboard body).
        const SimTK::Transform X_PF = inboardFolded ? m.X_GB[inboard] * toTransform(rev ? J.inChild : J.inParent)
                                                    : toTransform(rev ? J.inChild : J.inParent);
        const SimTK::Transform X_BM = toTransform(rev ? J.inParent : J.inChild);
        if (J.type == model::JointType::Weld && !rev && canFold[outboard] &&
            (inboard == model::kGround || inboardFolded)) {
            // Welded to Ground: X_GB = X_GF X_MB^-1 (F and M coincide), no mobilizer.
            m.bodies[outboard] = SimTK::GroundIndex;
            m.folded[outboard] = true;
            m.X_GB[outboard] = X_PF * ~X_BM;
            const model::Body& b = desc.bodies[outboard];
            const SimTK::Vec3 com_G = m.X_GB[outboard] * toVec3(b.centerOfMass);
            foldedEnergy -= b.mass * (~toVec3(desc.gravity) * com_G);
            continue;
        }
        const SimTK::MobilizedBody::Direction dir = rev ? SimTK::MobilizedBody::Reverse : SimTK::MobilizedBody::Forward;
        SimTK::MobilizedBody& parent = inboard == model::kGround || inboardFolded
                                           ? m.matter.updGround()
                                           : m.matter.updMobilizedBody(m.bodies[inboard]);
        const SimTK::Body::Rigid info(massProperties(desc.bodies[outboard]));
        SimTK::MobilizedBodyIndex ix;
        switch (J.type) {
            case model::JointType::Revolute:
                ix = SimTK::MobilizedBody::Pin(parent, X_PF, info, X_BM, dir).getMobilizedBodyIndex();
                break;
            case model::JointType::Universal:
                ix = SimTK::MobilizedBody::Universal(parent, X_PF, info, X_BM, dir).getMobilizedBodyIndex();
                break;
            case model::JointType::Spherical:
                ix = SimTK::MobilizedBody::Gimbal(parent, X_PF, info, X_BM, dir).getMobilizedBodyIndex();
                break;
            case model::JointType::Weld:
                ix = SimTK::MobilizedBody::Weld(parent, X_PF, info, X_BM).getMobilizedBodyIndex();
                break;
            case model::JointType::Planar:
            case model::JointType::Custom:
                ix = addFunctionMobilizer(parent, X_PF, info, X_BM, J, dir);
                break;
        }
        m.bodies[outboard] = ix;
        m.jointMobod[j] = ix;
    }
    for (int b = 0; b < nb; ++b)
        if (!m.bodies[b].isValid())
            throw std::runtime_error("body '" + desc.bodies[b].name + "' is not in the joint tree");

    // ---------------------------------------------------------------- closure joints
    for (int j : desc.graph.closureJoints) {
        const model::Joint& J = desc.joints[j];
        SimTK::MobilizedBody& P =
            J.parentIndex == model::kGround ? m.matter.updGround() : m.matter.updMobilizedBody(m.bodies[J.parentIndex]);
        SimTK::MobilizedBody& C = m.matter.updMobilizedBody(m.bodies[J.childIndex]);
        const SimTK::Transform X_PJ = toTransform(J.inParent), X_CJ = toTransform(J.inChild);
        auto add = [&](SimTK::ConstraintIndex ix) {
            ClosureEquation e;
            e.joint = j;
            e.constraint = ix;
            m.closure.push_back(e);
        };
        const SimTK::CoordinateAxis axes[3] = {SimTK::XAxis, SimTK::YAxis, SimTK::ZAxis};
        for (int k = 0; k < 3; ++k) {
            const SimTK::UnitVec3 n = X_PJ.R().getAxisUnitVec(axes[k]);
            add(SimTK::Constraint::PointInPlane(P, n, ~n.asVec3() * X_PJ.p(), C, X_CJ.p()).getConstraintIndex());
        }
        auto angle = [&](int parentAxis, int childAxis) {
            add(SimTK::Constraint::ConstantAngle(P, X_PJ.R().getAxisUnitVec(axes[parentAxis]), C,
                                                 X_CJ.R().getAxisUnitVec(axes[childAxis]))
                    .getConstraintIndex());
        };
        switch (J.type) {
            case model::JointType::Revolute:
                angle(0, 2);
                angle(1, 2);
                break;
            case model::JointType::Universal:
                angle(0, 1);
                break;
            case model::JointType::Spherical:
                break;
            case model::JointType::Weld:
                angle(0, 1);
                angle(1, 2);
                angle(2, 0);
                break;
            case model::JointType::Planar:
            case model::JointType::Custom:
                throw std::runtime_error(jointLabel(desc, j) + ": a " + J.typeName() +
                                         " joint that closes a loop is not supported (make it a tree joint)");
        }
    }

    // ---------------------------------------------------------------- couplers
    for (int k = 0; k < int(desc.couplers.size()); ++k) {
        const model::CoordinateCoupler& c = desc.couplers[k];
        for (int jj : {c.dependentJoint, c.independentJoint})
            if (!m.jointMobod[jj].isValid() || m.reversed[jj])
                throw std::runtime_error("coupler '" + c.name + "': " + jointLabel(desc, jj) +
                                         " must be a tree joint mounted in its own direction");
        ClosureEquation e;
        e.coupler = k;
        e.constraint = addCoupler(m.matter, c, m.jointMobod[c.dependentJoint], m.jointMobod[c.independentJoint]);
        m.closure.push_back(e);
    }

    // ---------------------------------------------------------------- coordinates
    const std::vector<CoordinateRef> layout = coordinateLayout(desc);
    for (const CoordinateRef& r : layout) {
        CoordinateMap c;
        c.joint = r.joint;
        c.coordinate = r.coordinate;
        c.closure = !m.jointMobod[r.joint].isValid();
        c.mobod = m.jointMobod[r.joint];
        m.coordinates.push_back(c);
    }

    // ---------------------------------------------------------------- drivers
    if (options.drivers) {
        for (const model::Driver& d : desc.drivers) {
            const int k = findCoordinate(layout, d.jointIndex, d.coordinate);
            if (k < 0) throw std::runtime_error("driver '" + d.name + "': no such coordinate");
            if (m.coordinates[k].closure)
                throw std::runtime_error("driver '" + d.name + "' drives a coordinate of closure " +
                                         jointLabel(desc, d.jointIndex) +
                                         ", which the Simbody formulation does not support "
                                         "(drive a tree joint of the loop instead)");
            m.drivers.push_back(SimTK::Constraint::PrescribedMotion(m.matter, new TimeFunctionAdapter(d.angle),
                                                                    m.coordinates[k].mobod,
                                                                    SimTK::MobilizerQIndex(d.coordinate))
                                    .getConstraintIndex());
            m.driverCoordinate.push_back(k);
        }
    }

    // ---------------------------------------------------------------- forces
    m.forces.setGravity(toVec3(desc.gravity));
    m.forces.addConstantPotentialEnergy(foldedEnergy);
    for (const model::PointLoad& l : desc.loads)
        if (!m.folded.at(l.bodyIndex)) m.forces.addPointLoad(m.bodies.at(l.bodyIndex), l);
    for (const model::ExternalLoad& l : desc.externalLoads)
        m.forces.addExternalLoad(m.body(l.bodyIndex).getMobilizedBodyIndex(),
                                 m.body(l.forceFrame).getMobilizedBodyIndex(),
                                 m.body(l.pointFrame).getMobilizedBodyIndex(), l);
    for (const model::Muscle& mu : desc.muscles) {
        fsim::MusclePath path;
        for (const model::PathPoint& p : mu.path)
            path.addPoint(m.body(p.bodyIndex), m.station(p.bodyIndex, toVec3(p.location)));
        for (size_t i = 0; i < mu.path.size(); ++i) {
            const model::PathPoint& p = mu.path[i];
            if (p.isMoving()) {
                std::array<std::shared_ptr<const fsim::PathPointFunction>, 3> fns;
                for (int c = 0; c < 3; ++c) fns[c] = std::make_shared<MovingPointFunction>(p.locationFunctions[c]);
                path.setMoving(int(i), m.matter.getMobilizedBody(m.jointMobod[p.movingJoint]), p.movingCoordinate, fns);
            }
            if (!p.isConditional()) continue;
            // A tree joint's coordinate is its mobilizer's q, forward or reversed (the loader
            // refuses closure joints here).
            path.setCondition(int(i), m.matter.getMobilizedBody(m.jointMobod[p.conditionJoint]), p.conditionCoordinate,
                              p.activeLo, p.activeHi);
        }
        for (const model::MuscleWrap& w : mu.wraps) {
            const model::WrapObject& o = desc.wrapObjects[w.objectIndex];
            fsim::MusclePathWrap pw = toPathWrap(o, w);
            if (o.bodyIndex != model::kGround && m.folded[o.bodyIndex]) pw.X_BW = m.X_GB[o.bodyIndex] * pw.X_BW;
            path.addWrap(m.body(o.bodyIndex), pw);
        }
        const int ix = m.muscles.addMuscle(mu.parameters, path, mu.fatigue, mu.initialState);
        if (options.activationFunctions) {
            // A constant activation is the muscle's default (a discrete variable nobody changes in
            // simulate): the plugin then knows a(t) is constant over every step, and at a = 0 it
            // advances the fatigue in one exact step (FatigueMuscleSubsystemGuts.cpp).
            if (mu.activation.getType() == core::TimeFunction::Type::Constant)
                m.muscles.setDefaultActivation(ix, mu.activation.evaluate(0.0));
            else m.muscles.setActivationFunction(ix, new TimeFunctionAdapter(mu.activation));
        }
    }

    // ---------------------------------------------------------------- state
    m.state = m.system.realizeTopology();
    m.system.realizeModel(m.state);
    for (CoordinateMap& c : m.coordinates) {
        if (c.closure) continue;
        const SimTK::MobilizedBody& mb = m.matter.getMobilizedBody(c.mobod);
        c.qIndex = mb.getFirstQIndex(m.state) + c.coordinate;
        c.uIndex = mb.getFirstUIndex(m.state) + c.coordinate;
    }
    m.state.setTime(desc.analysis.startTime);
    for (const CoordinateMap& c : m.coordinates) {
        if (c.closure) continue;
        const model::Joint& J = desc.joints[c.joint];
        m.state.updQ()[c.qIndex] = J.initialAngles.at(c.coordinate);
        m.state.updU()[c.uIndex] = J.initialRates.at(c.coordinate);
    }

    if (!m.closure.empty()) {
        // Assemble the loop at the initial angles with the drivers off (their values need not
        // agree with the initial angles), then disable the redundant closure equations.
        for (SimTK::ConstraintIndex d : m.drivers) m.matter.getConstraint(d).disable(m.state);
        m.system.realize(m.state, SimTK::Stage::Position);
        try {
            m.system.project(m.state, 1e-12);
        } catch (const std::exception& e) {
            throw std::runtime_error(std::string("cannot assemble the closed loop: ") + e.what());
        }
        m.system.realize(m.state, SimTK::Stage::Position);
        const double err = m.closureError(m.state);
        if (err > 1e-8) {
            std::ostringstream os;
            os << "cannot assemble the closed loop at the initial angles: residual " << err;
            throw std::runtime_error(os.str());
        }
        std::vector<std::vector<double>> rows;
        for (const ClosureEquation& c : m.closure) {
            const SimTK::Matrix P = m.matter.getConstraint(c.constraint).calcPositionConstraintMatrixP(m.state);
            std::vector<double> row(P.ncol());
            for (int k = 0; k < P.ncol(); ++k) row[k] = P(0, k);
            rows.push_back(row);
        }
        std::vector<int> keep;
        orthonormalBasis(rows, 1e-9, &keep);
        for (int i = 0; i < int(m.closure.size()); ++i) {
            bool kept = false;
            for (int k : keep) kept = kept || (k == i);
            m.closure[i].enabled = kept;
            if (!kept) m.matter.getConstraint(m.closure[i].constraint).disable(m.state);
        }
        for (SimTK::ConstraintIndex d : m.drivers) m.matter.getConstraint(d).enable(m.state);
        m.system.realize(m.state, SimTK::Stage::Position);
        // Velocities consistent with the loop (drivers off again for this step).
        for (SimTK::ConstraintIndex d : m.drivers) m.matter.getConstraint(d).disable(m.state);
        m.system.realize(m.state, SimTK::Stage::Velocity);
        m.system.project(m.state, 1e-12);
        for (SimTK::ConstraintIndex d : m.drivers) m.matter.getConstraint(d).enable(m.state);
    }
    m.system.realize(m.state, SimTK::Stage::Position);
    return mp;
}

}  // namespace fsim::formulations::simbody
