#include "natural_coords/LinearAlgebra.h"

#include "natural_coords/Model.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

namespace fsim::nc {

int SystemMatrix::blockIndex(int bi, int bj) const {
    if (bi == bj) return diag_[bj];
    const auto& rows = colRows_[bj];
    const auto it = std::lower_bound(rows.begin(), rows.end(), bi);
    if (it == rows.end() || *it != bi) return -1;
    return colBlocks_[bj][static_cast<std::size_t>(it - rows.begin())];
}

void SystemMatrix::init(const Model& model, const std::vector<std::array<int, 2>>& rowBody, bool musclePairs) {
    nb_ = model.numBodies();
    rowBody_ = rowBody;
    mbar_.clear();
    for (const Body& b : model.bodies()) mbar_.push_back(b.mbar);
    // Lower pattern of A by block columns: rows i > j coupled to j.
    std::vector<std::set<int>> pattern(nb_);
    for (const auto& rb : rowBody)
        if (rb[1] >= 0) pattern[rb[0]].insert(rb[1]);  // rb[0] < rb[1]
    muscleBodies_.clear();
    for (const Muscle& mu : model.muscles()) {
        const std::vector<int> bodies = mu.bodies();
        muscleBodies_.emplace_back(bodies.begin(), bodies.end());
        if (musclePairs)
            for (int b1 : bodies)
                for (int b2 : bodies)
                    if (b1 < b2) pattern[b1].insert(b2);
    }
    // Symbolic block Cholesky: eliminating column j couples every pair of its rows.
    for (int j = 0; j < nb_; ++j) {
        const std::vector<int> rows(pattern[j].begin(), pattern[j].end());
        for (std::size_t a = 0; a < rows.size(); ++a)
            for (std::size_t b = a + 1; b < rows.size(); ++b) pattern[rows[a]].insert(rows[b]);
    }
    blocks_.clear();
    diag_.assign(nb_, -1);
    colRows_.assign(nb_, {});
    colBlocks_.assign(nb_, {});
    for (int j = 0; j < nb_; ++j) {
        diag_[j] = static_cast<int>(blocks_.size());
        blocks_.push_back(Block::Zero());
        for (int i : pattern[j]) {
            colRows_[j].push_back(i);
            colBlocks_[j].push_back(static_cast<int>(blocks_.size()));
            blocks_.push_back(Block::Zero());
        }
    }
    // Right-looking updates after column j: A(i, k) -= L(i, j) L(k, j)^T for rows i >= k > j.
    updates_.assign(nb_, {});
    for (int j = 0; j < nb_; ++j) {
        const auto& rows = colRows_[j];
        for (std::size_t a = 0; a < rows.size(); ++a)
            for (std::size_t b = 0; b <= a; ++b)
                updates_[j].push_back({blockIndex(rows[a], rows[b]), colBlocks_[j][a], colBlocks_[j][b]});
    }
    rowBlocks_.assign(rowBody.size(), {-1, -1, -1});
    for (std::size_t r = 0; r < rowBody.size(); ++r) {
        const int b0 = rowBody[r][0], b1 = rowBody[r][1];
        if (b0 >= 0) rowBlocks_[r][0] = diag_[b0];
        if (b1 >= 0) {
            rowBlocks_[r][1] = diag_[b1];
            rowBlocks_[r][2] = blockIndex(b1, b0);
        }
    }
    linv_.assign(nb_, Block::Identity());
    pointRow_.assign(rowBody.size(), 0);
    for (std::size_t r = 0; r < rowBody.size() && r < model.rows().size(); ++r)
        pointRow_[r] = model.rows()[r].kind == ConstraintRow::Kind::PointComponent ? 1 : 0;
}

void SystemMatrix::assemble(const JacobianRows& jac, double c, bool useMass, double diagShift) {
    for (Block& B : blocks_) B.setZero();
    for (int b = 0; b < nb_; ++b) {
        Block& B = blocks_[diag_[b]];
        if (useMass)
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) B.block<3, 3>(3 * i, 3 * j).diagonal().setConstant(mbar_[b][4 * i + j]);
        B.diagonal().array() += diagShift;
    }
    using V9 = Eigen::Matrix<double, 9, 1>;
    const int nrows = static_cast<int>(jac.rows());
    for (int r = 0; r < nrows; ++r) {
        const auto& rb = rowBlocks_[r];
        if (rb[0] < 0) continue;
        const double* g = jac.row(r).data();
        if (pointRow_[r]) {
            // A point-component row k has non-zeros only at k, 3+k, 6+k, 9+k of each body.
            int k = 0;
            while (k < 3 && g[k] == 0.0 && (rb[1] < 0 || g[12 + k] == 0.0)) ++k;
            if (k == 3) continue;
            const int nbk = rb[1] >= 0 ? 2 : 1;
            for (int s0 = 0; s0 < nbk; ++s0)
                for (int s1 = 0; s1 <= s0; ++s1) {
                    Block& B = blocks_[s0 == s1 ? rb[s0] : rb[2]];  // (b1, b0) when s0 = 1, s1 = 0
                    const double* ga = g + 12 * s0;
                    const double* gb = g + 12 * s1;
                    for (int i = 0; i < 4; ++i)
                        for (int j = 0; j < 4; ++j) B(3 * i + k, 3 * j + k) += c * ga[3 * i + k] * gb[3 * j + k];
                }
            continue;
        }
        // Dot and driver rows touch only the unit-vector coordinates 3..11.
        const Eigen::Map<const V9> g0(g + 3), g1(g + 15);
        blocks_[rb[0]].bottomRightCorner<9, 9>().noalias() += (c * g0) * g0.transpose();
        if (rb[1] >= 0) {
            blocks_[rb[1]].bottomRightCorner<9, 9>().noalias() += (c * g1) * g1.transpose();
            blocks_[rb[2]].bottomRightCorner<9, 9>().noalias() += (c * g1) * g0.transpose();
        }
    }
}

void SystemMatrix::addRankOne(int muscle, const Eigen::VectorXd& v, double w) {
    const auto& bodies = muscleBodies_[muscle];
    for (int bj : bodies)
        for (int bi : bodies) {
            if (bi < bj) continue;
            blocks_[blockIndex(bi, bj)].noalias() += (w * v.segment<12>(12 * bi)) * v.segment<12>(12 * bj).transpose();
        }
}

void SystemMatrix::addRankOne(int muscle, const double* blocks, double w) {
    using V12 = Eigen::Matrix<double, 12, 1>;
    const auto& bodies = muscleBodies_[muscle];
    for (std::size_t j = 0; j < bodies.size(); ++j)
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            if (bodies[i] < bodies[j]) continue;
            const Eigen::Map<const V12> vi(blocks + 12 * i), vj(blocks + 12 * j);
            blocks_[blockIndex(bodies[i], bodies[j])].noalias() += (w * vi) * vj.transpose();
        }
}

void SystemMatrix::factorize() {
    for (int j = 0; j < nb_; ++j) {
        llt_.compute(blocks_[diag_[j]]);
        if (llt_.info() != Eigen::Success)
            throw std::runtime_error(
                "natural_coords: the system matrix D + c Phi_q^T Phi_q is not positive definite "
                "(block of body " +
                std::to_string(j) + ")");
        // Li = L(j, j)^{-1} by forward substitution on the 12x12 lower factor (column by column).
        Block& Li = linv_[j];
        const Block& L = llt_.matrixLLT();  // lower triangle holds L
        Li.setZero();
        for (int c = 0; c < 12; ++c) {
            Li(c, c) = 1.0 / L(c, c);
            for (int r = c + 1; r < 12; ++r) {
                double sum = 0.0;
                for (int k = c; k < r; ++k) sum += L(r, k) * Li(k, c);
                Li(r, c) = -sum / L(r, r);
            }
        }
        for (int idx : colBlocks_[j]) {  // L(i, j) = A(i, j) L(j, j)^{-T}
            const Block T = blocks_[idx];
            blocks_[idx].noalias() = T.lazyProduct(Li.transpose());  // small: no GEMM packing
        }
        for (const Update& u : updates_[j])
            blocks_[u.target].noalias() -= blocks_[u.left].lazyProduct(blocks_[u.right].transpose());
    }
}

void SystemMatrix::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    using V12 = Eigen::Matrix<double, 12, 1>;
    x = b;
    for (int j = 0; j < nb_; ++j) {  // L y = b
        const V12 yj = linv_[j].lazyProduct(x.segment<12>(12 * j));
        x.segment<12>(12 * j) = yj;
        const auto& rows = colRows_[j];
        for (std::size_t a = 0; a < rows.size(); ++a)
            x.segment<12>(12 * rows[a]).noalias() -= blocks_[colBlocks_[j][a]].lazyProduct(yj);
    }
    for (int j = nb_ - 1; j >= 0; --j) {  // L^T x = y
        V12 yj = x.segment<12>(12 * j);
        const auto& rows = colRows_[j];
        for (std::size_t a = 0; a < rows.size(); ++a)
            yj.noalias() -= blocks_[colBlocks_[j][a]].transpose().lazyProduct(x.segment<12>(12 * rows[a]));
        x.segment<12>(12 * j).noalias() = linv_[j].transpose().lazyProduct(yj);
    }
}

}  // namespace fsim::nc
