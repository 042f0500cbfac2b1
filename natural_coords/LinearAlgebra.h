#pragma once
/// @file LinearAlgebra.h
/// The one matrix the analyses factorise: A = D + c Phi_q^T Phi_q (n x n, symmetric positive
/// definite), with D = M (forward dynamics, the augmented-Lagrangian leading matrix) or
/// D = eps I (minimum-norm solves for kinematics and inverse dynamics), plus optional rank-one
/// muscle terms. A is block-sparse: a dense 12x12 block for each pair of bodies that share a
/// constraint row or a muscle path. It is factorised as A = L L^T by a block Cholesky with
/// fixed-size 12x12 dense kernels, in body order (natural ordering); the inverses of the
/// diagonal factors are kept so that solves are matrix-vector products. For a chain A is block-
/// tridiagonal and L has no fill-in, so assembly, factorisation and solves cost O(number of
/// bodies). The block pattern (with fill-in) is found once in init(); assemble(), addRankOne(),
/// factorize() and solve() work in place and never allocate.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <array>
#include <vector>

namespace fsim::nc {

class Model;

/// Per constraint row: dPhi_r/dq of its first body (columns 0..11) and second body (12..23).
using JacobianRows = Eigen::Matrix<double, Eigen::Dynamic, 24, Eigen::RowMajor>;

class SystemMatrix {
public:
    using Block = Eigen::Matrix<double, 12, 12>;

    SystemMatrix() = default;
    /// Builds the block pattern for the model's constraint rows (rowBody as in Data.h: first
    /// body < second body, -1 when absent) and, with musclePairs, for every pair of bodies on
    /// one muscle path (needed by addRankOne only).
    void init(const Model& model, const std::vector<std::array<int, 2>>& rowBody, bool musclePairs = true);

    /// A = D + c sum_r g_r g_r^T with g_r the Jacobian rows `jac` (layout of Data.h);
    /// D = mass matrix if useMass, else 0; plus diagShift * I in both cases.
    void assemble(const JacobianRows& jac, double c, bool useMass, double diagShift);
    /// A += w v v^T restricted to the blocks of muscle `muscle`'s bodies (v: an n-vector that is
    /// zero outside them, e.g. a muscle's unitTension). Call after assemble, before factorize.
    void addRankOne(int muscle, const Eigen::VectorXd& v, double w);
    /// The same with v given compactly: 12 values per body of the muscle, bodies ascending
    /// (the layout of Data::unitTensionBlocks from the muscle's first slot).
    void addRankOne(int muscle, const double* blocks, double w);
    /// A = L L^T in place; throws std::runtime_error if A is not positive definite.
    void factorize();
    /// x = A^{-1} b (x must not alias b).
    void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

private:
    int blockIndex(int bi, int bj) const;  // bi >= bj; -1 if not in the pattern
    int nb_ = 0;
    std::vector<Block, Eigen::aligned_allocator<Block>> blocks_;  // lower blocks (bi >= bj)
    std::vector<int> diag_;                                       // block index of (b, b)
    std::vector<std::vector<int>> colRows_;                       // per block column j: rows i > j (sorted)
    std::vector<std::vector<int>> colBlocks_;                     // matching block indices of (i, j)
    struct Update {
        int target, left, right;
    };                                            // target -= blocks[left] * blocks[right]^T
    std::vector<std::vector<Update>> updates_;    // per column j, after its panel is ready
    std::vector<std::array<int, 3>> rowBlocks_;   // per constraint row: (b0,b0), (b1,b1), (b1,b0)
    std::vector<std::vector<int>> muscleBodies_;  // per muscle: sorted distinct bodies
    std::vector<std::array<double, 16>> mbar_;    // per body
    std::vector<std::array<int, 2>> rowBody_;
    std::vector<Block, Eigen::aligned_allocator<Block>> linv_;  // per body: L(j, j)^{-1}
    std::vector<char> pointRow_;  // per constraint row: PointComponent (4 non-zeros per body)
    // Workspace for the diagonal blocks. Made from the identity so that its state is defined
    // before the first factorisation: Eigen's default LLT leaves its info uninitialised, and
    // copying a Data whose minimum-norm matrix was never factorised read it (UBSan).
    Eigen::LLT<Block> llt_{Block::Identity()};
};

}  // namespace fsim::nc
