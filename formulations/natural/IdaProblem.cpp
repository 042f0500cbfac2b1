#include "formulations/natural/IdaProblem.h"

#include "natural_coords/Constraints.h"
#include "natural_coords/InverseDynamics.h"
#include "natural_coords/JointSpace.h"

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>
#include <string>

namespace fsim::formulations::natural {

namespace {

/// x = [lambda; a; u], n rows: Phi_q^T lambda - chi^T RC a - F_u grad(Phi_d)^T u = b.
class FullProblem final : public IdaProblem {
public:
    FullProblem(const nc::Model& model, const nc::Data& d, const std::vector<ActuatorColumn>& actuators)
        : model_(model) {
        const int n = d.n, m = d.m, nm = d.nm;
        numEqualities_ = n;
        firstActivation_ = m;
        firstActuator_ = m + nm;
        numVariables_ = m + nm + static_cast<int>(actuators.size());
        for (const nc::Driver& dr : model.drivers()) driverVariable_.push_back(dr.row);
        // Row r of Phi_q touches the 12 coordinates of each body in d.rowBody[r]; muscle k those
        // of each body of its path (Data::muscleBodies); an actuator those of its driver row.
        for (int r = 0; r < m; ++r)
            for (int b : d.rowBody[static_cast<std::size_t>(r)])
                if (b >= 0) {
                    rowBlocks_.push_back({r, b});
                    addBlock(b, r);
                }
        for (int k = 0; k < nm; ++k)
            for (int s = d.muscleBodyStart[static_cast<std::size_t>(k)];
                 s < d.muscleBodyStart[static_cast<std::size_t>(k) + 1]; ++s)
                addBlock(d.muscleBodies[static_cast<std::size_t>(s)], m + k);
        for (std::size_t a = 0; a < actuators.size(); ++a) {
            const int row = model.drivers()[static_cast<std::size_t>(actuators[a].driver)].row;
            for (int b : d.rowBody[static_cast<std::size_t>(row)])
                if (b >= 0) {
                    actuatorBlocks_.push_back({row, b, actuators[a].optimalForce});
                    addBlock(b, firstActuator_ + static_cast<int>(a));
                }
        }
    }
    bool jointSpace() const override { return false; }

    void fill(const nc::Data& d, const std::vector<double>& RC, bool noPassive, ida::FrameProblem& f) override {
        std::size_t e = 0;
        for (const RowBlock& b : rowBlocks_) {
            const double* g = nc::rowGradient(d, b.row, b.body);
            for (int i = 0; i < 12; ++i) f.jacobianValues[e++] = g ? g[i] : 0.0;
        }
        for (int k = 0; k < d.nm; ++k)
            for (int s = d.muscleBodyStart[static_cast<std::size_t>(k)];
                 s < d.muscleBodyStart[static_cast<std::size_t>(k) + 1]; ++s) {
                const double* c = d.chiBlocks.data() + 12 * s;
                for (int i = 0; i < 12; ++i) f.jacobianValues[e++] = -c[i] * RC[static_cast<std::size_t>(k)];
            }
        for (const ActuatorBlock& b : actuatorBlocks_) {
            const double* g = nc::rowGradient(d, b.row, b.body);
            for (int i = 0; i < 12; ++i) f.jacobianValues[e++] = g ? -b.optimalForce * g[i] : 0.0;
        }
        for (int i = 0; i < d.n; ++i)
            f.rhs[static_cast<std::size_t>(i)] = d.gExt[i] + (noPassive ? 0.0 : d.gPE[i]) - d.Mqdd[i];
    }

    void calcReactions(nc::Data& d, const std::vector<double>& x, const std::vector<double>&, bool) override {
        for (int i = 0; i < d.m; ++i) d.lambda[i] = x[static_cast<std::size_t>(i)];
        nc::computeReactions(model_, d);
    }

private:
    struct RowBlock {
        int row, body;
    };
    struct ActuatorBlock {
        int row, body;
        double optimalForce;
    };
    void addBlock(int body, int column) {
        for (int i = 0; i < 12; ++i) {
            jr_.push_back(12 * body + i);
            jc_.push_back(column);
        }
    }
    const nc::Model& model_;
    std::vector<RowBlock> rowBlocks_;
    std::vector<ActuatorBlock> actuatorBlocks_;
};

/// x = [lambda_d; a; u], nd rows: lambda_d - (R^T chi^T) RC a - F_u u = R^T b.
class JointSpaceProblem final : public IdaProblem {
public:
    JointSpaceProblem(const nc::Model& model, const nc::Data& d, const std::vector<ActuatorColumn>& actuators)
        : model_(model), space_(model), actuators_(actuators), b_(d.n), Q_(d.n) {
        const int nd = space_.numDrivers(), nm = d.nm;
        numEqualities_ = nd;
        firstActivation_ = nd;
        firstActuator_ = nd + nm;
        numVariables_ = nd + nm + static_cast<int>(actuators.size());
        std::size_t longest = 0;
        for (int k = 0; k < nd; ++k) {
            driverVariable_.push_back(k);
            jr_.push_back(k);
            jc_.push_back(k);
        }
        for (int k = 0; k < nm; ++k) {
            for (int j : space_.muscleDrivers(k)) {
                jr_.push_back(j);
                jc_.push_back(nd + k);
            }
            longest = std::max(longest, space_.muscleDrivers(k).size());
        }
        for (std::size_t a = 0; a < actuators.size(); ++a) {
            jr_.push_back(actuators[a].driver);
            jc_.push_back(firstActuator_ + static_cast<int>(a));
        }
        column_.assign(longest, 0.0);
    }
    bool jointSpace() const override { return true; }

    void fill(const nc::Data& d, const std::vector<double>& RC, bool noPassive, ida::FrameProblem& f) override {
        space_.update(model_, d);
        if (!checked_) {
            checkTransformation(d);
            checked_ = true;
        }
        const int nd = space_.numDrivers();
        std::size_t e = 0;
        for (int k = 0; k < nd; ++k) f.jacobianValues[e++] = 1.0;
        for (int k = 0; k < d.nm; ++k) {
            space_.projectMuscle(d, k, d.chiBlocks.data(), column_.data());
            for (std::size_t j = 0; j < space_.muscleDrivers(k).size(); ++j)
                f.jacobianValues[e++] = -column_[j] * RC[static_cast<std::size_t>(k)];
        }
        for (const ActuatorColumn& a : actuators_) f.jacobianValues[e++] = -a.optimalForce;
        b_ = d.gExt - d.Mqdd;
        if (!noPassive) b_ += d.gPE;
        space_.project(d, b_, f.rhs.data());
    }

    void calcReactions(nc::Data& d, const std::vector<double>& x, const std::vector<double>& RC,
                       bool noPassive) override {
        // Q = Phi_q^T lambda = b + chi^T RC a + F_u grad(Phi_d)^T u.
        Q_ = d.gExt - d.Mqdd;
        if (!noPassive) Q_ += d.gPE;
        for (int k = 0; k < d.nm; ++k) {
            const double s = x[static_cast<std::size_t>(firstActivation_ + k)] * RC[static_cast<std::size_t>(k)];
            for (int sl = d.muscleBodyStart[static_cast<std::size_t>(k)];
                 sl < d.muscleBodyStart[static_cast<std::size_t>(k) + 1]; ++sl)
                Q_.segment<12>(12 * d.muscleBodies[static_cast<std::size_t>(sl)]) +=
                    s * Eigen::Map<const Eigen::Matrix<double, 12, 1>>(d.chiBlocks.data() + 12 * sl);
        }
        for (std::size_t a = 0; a < actuators_.size(); ++a) {
            const int row = model_.drivers()[static_cast<std::size_t>(actuators_[a].driver)].row;
            const double s = actuators_[a].optimalForce * x[static_cast<std::size_t>(firstActuator_) + a];
            for (int b : d.rowBody[static_cast<std::size_t>(row)])
                if (b >= 0)
                    Q_.segment<12>(12 * b) +=
                        s * Eigen::Map<const Eigen::Matrix<double, 12, 1>>(nc::rowGradient(d, row, b));
        }
        space_.calcReactions(model_, d, Q_, x.data());
    }

private:
    /// Phi_q R = [0; I] at the first frame: the tree's rotations are the drivers' motions. A
    /// failure means a joint whose motion is not a rotation about its driver's axis, which
    /// nc::JointSpace should have refused.
    void checkTransformation(const nc::Data& d) const {
        const Eigen::MatrixXd R = space_.calcVelocityTransformation(d);
        nc::VecX col(d.n), out(d.m);
        double worst = 0;
        for (int k = 0; k < space_.numDrivers(); ++k) {
            col = R.col(k);
            nc::applyJacobian(d, col, out);
            out[model_.drivers()[static_cast<std::size_t>(k)].row] -= 1.0;
            worst = std::max(worst, out.lpNorm<Eigen::Infinity>());
        }
        // Phi_q R is exact to the kinematics' residual (~1e-12): 1e-8 leaves room for long chains.
        if (!(worst <= 1e-8))
            throw std::logic_error(
                "natural formulation: the joint-space form of the IDA does not satisfy "
                "Phi_q R = [0; I] (worst entry off by " +
                std::to_string(worst) + ")");
    }

    const nc::Model& model_;
    nc::JointSpace space_;
    std::vector<ActuatorColumn> actuators_;
    std::vector<double> column_;
    nc::VecX b_, Q_;
    bool checked_ = false;
};

}  // namespace

std::unique_ptr<IdaProblem> makeFullProblem(const nc::Model& model, const nc::Data& d,
                                            const std::vector<ActuatorColumn>& actuators) {
    return std::make_unique<FullProblem>(model, d, actuators);
}

std::unique_ptr<IdaProblem> makeJointSpaceProblem(const nc::Model& model, const nc::Data& d,
                                                  const std::vector<ActuatorColumn>& actuators) {
    return std::make_unique<JointSpaceProblem>(model, d, actuators);
}

}  // namespace fsim::formulations::natural
