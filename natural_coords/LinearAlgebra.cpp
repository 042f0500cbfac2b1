#include "natural_coords/LinearAlgebra.h"

#include "natural_coords/Model.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

namespace fsim::nc {

void SystemMatrix::init(const Model& model, const std::vector<std::array<int, 2>>& rowBody) {
    nb_ = model.numBodies();
    rowBody_ = rowBody;
    mbar_.clear();
    for (const Body& b : model.bodies()) mbar_.push_back(b.mbar);
    std::vector<std::set<int>> lowerSet(nb_);
    for (const auto& rb : rowBody)
        if (rb[1] >= 0) lowerSet[rb[1]].insert(rb[0]);  // rb[0] < rb[1]
    muscleBodies_.clear();
    for (const Muscle& mu : model.muscles()) {
        std::set<int> bodies;
        for (const PathPoint& p : mu.path)
            if (p.body >= 0) bodies.insert(p.body);
        muscleBodies_.emplace_back(bodies.begin(), bodies.end());
        for (int b1 : bodies)
            for (int b2 : bodies)
                if (b1 < b2) lowerSet[b2].insert(b1);
    }
    lower_.assign(nb_, {});
    for (int b = 0; b < nb_; ++b) lower_[b].assign(lowerSet[b].begin(), lowerSet[b].end());
    offDiagOffset_.assign(rowBody.size(), -1);
    for (std::size_t r = 0; r < rowBody.size(); ++r)
        if (rowBody[r][1] >= 0) {
            const auto& l = lower_[rowBody[r][1]];
            offDiagOffset_[r] = 12 * static_cast<int>(std::lower_bound(l.begin(), l.end(), rowBody[r][0]) - l.begin());
        }
    // Upper triangle, column-major: column 12 b + c holds the 12 rows of each lower neighbour,
    // then rows 12 b .. 12 b + c of the diagonal block.
    const int n = 12 * nb_;
    std::vector<Eigen::Triplet<double>> trip;
    for (int b = 0; b < nb_; ++b)
        for (int c = 0; c < 12; ++c) {
            for (int nbh : lower_[b])
                for (int r = 0; r < 12; ++r) trip.emplace_back(12 * nbh + r, 12 * b + c, 1.0);
            for (int r = 0; r <= c; ++r) trip.emplace_back(12 * b + r, 12 * b + c, 1.0);
        }
    A_.resize(n, n);
    A_.setFromTriplets(trip.begin(), trip.end());
    A_.makeCompressed();
    ldlt_.analyzePattern(A_);
}

int SystemMatrix::pos(int b1, int b2, int r, int c) const {
    const int* outer = A_.outerIndexPtr();
    return outer[12 * b2 + c] + r +
           (b1 == b2 ? 12 * static_cast<int>(lower_[b2].size())
                     : 12 * static_cast<int>(std::lower_bound(lower_[b2].begin(), lower_[b2].end(), b1) -
                                             lower_[b2].begin()));
}

void SystemMatrix::assemble(const JacobianRows& jac, double c, bool useMass, double diagShift) {
    double* v = A_.valuePtr();
    std::fill(v, v + A_.nonZeros(), 0.0);
    const int* outer = A_.outerIndexPtr();
    // Diagonal blocks: Mbar (x) I3 (entry (3i+a, 3j+b) = Mbar(i, j) delta_ab) and the shift.
    for (int b = 0; b < nb_; ++b) {
        const int base = 12 * static_cast<int>(lower_[b].size());
        for (int col = 0; col < 12; ++col) {
            double* colv = v + outer[12 * b + col] + base;
            if (useMass)
                for (int r = col % 3; r <= col; r += 3) colv[r] += mbar_[b][4 * (r / 3) + col / 3];
            colv[col] += diagShift;
        }
    }
    maxConstraintDiag_ = 0;
    const int nrows = static_cast<int>(jac.rows());
    for (int row = 0; row < nrows; ++row) {
        const double* g = jac.row(row).data();
        const int b0 = rowBody_[row][0], b1 = rowBody_[row][1];
        if (b0 < 0) continue;
        // diagonal block of b0 (and b1)
        for (int k = 0; k < (b1 >= 0 ? 2 : 1); ++k) {
            const int b = k == 0 ? b0 : b1;
            const double* gb = g + 12 * k;
            const int base = 12 * static_cast<int>(lower_[b].size());
            for (int col = 0; col < 12; ++col) {
                const double gc = c * gb[col];
                if (gc == 0.0) continue;
                double* colv = v + outer[12 * b + col] + base;
                for (int r = 0; r <= col; ++r) colv[r] += gb[r] * gc;
            }
        }
        if (b1 >= 0) {  // off-diagonal block: rows of b0, columns of b1
            const int off = offDiagOffset_[row];
            for (int col = 0; col < 12; ++col) {
                const double gc = c * g[12 + col];
                if (gc == 0.0) continue;
                double* colv = v + outer[12 * b1 + col] + off;
                for (int r = 0; r < 12; ++r) colv[r] += g[r] * gc;
            }
        }
    }
    for (int b = 0; b < nb_; ++b)
        for (int col = 0; col < 12; ++col) {
            const double d = v[pos(b, b, col, col)] - diagShift -
                             (useMass ? mbar_[b][4 * (col / 3) + col / 3] : 0.0);
            maxConstraintDiag_ = std::max(maxConstraintDiag_, d);
        }
}

void SystemMatrix::addRankOne(int muscle, const Eigen::VectorXd& vec, double w) {
    double* v = A_.valuePtr();
    const int* outer = A_.outerIndexPtr();
    const auto& bodies = muscleBodies_[muscle];
    for (int b2 : bodies)
        for (int b1 : bodies) {
            if (b1 > b2) continue;
            for (int col = 0; col < 12; ++col) {
                const double gc = w * vec[12 * b2 + col];
                if (gc == 0.0) continue;
                double* colv = v + pos(b1, b2, 0, col);
                const int rmax = b1 == b2 ? col : 11;
                for (int r = 0; r <= rmax; ++r) colv[r] += vec[12 * b1 + r] * gc;
            }
        }
    (void)outer;
}

void SystemMatrix::factorize() {
    ldlt_.refactor(A_);
    if (ldlt_.info() != Eigen::Success || !(ldlt_.vectorD().minCoeff() > 0.0))
        throw std::runtime_error("natural_coords: the system matrix D + c Phi_q^T Phi_q is not positive definite");
}

void SystemMatrix::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const { x = ldlt_.solve(b); }

}  // namespace fsim::nc
