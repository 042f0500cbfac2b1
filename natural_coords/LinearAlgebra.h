#pragma once
/// @file LinearAlgebra.h
/// The one sparse matrix the analyses factorise: A = D + c Phi_q^T Phi_q (n x n, symmetric
/// positive definite), with D = M (forward dynamics, the augmented-Lagrangian leading matrix)
/// or D = eps I (minimum-norm solves for kinematics and inverse dynamics). It has 12x12 blocks
/// for each pair of bodies that share a constraint row, so for a chain it is block-tridiagonal
/// and the LDL^T factor (natural ordering, bodies in model order) has no fill-in: cost linear in
/// the number of bodies. The sparsity pattern and the symbolic factorisation are computed once;
/// assemble() writes values in place and factorize() reuses the symbolic analysis, so neither
/// allocates.

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <array>
#include <vector>

namespace fsim::nc {

class Model;

/// Per constraint row: dPhi_r/dq of its first body (columns 0..11) and second body (12..23).
using JacobianRows = Eigen::Matrix<double, Eigen::Dynamic, 24, Eigen::RowMajor>;

/// Exposes Eigen's numeric LDL^T on a pre-ordered matrix, skipping the copy that
/// SimplicialLDLT::factorize makes (an allocation per call).
class PreorderedLDLT
    : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> {
public:
    void refactor(const Eigen::SparseMatrix<double>& upper) { this->template factorize_preordered<true>(upper); }
};

class SystemMatrix {
public:
    SystemMatrix() = default;
        /// Builds the pattern (upper triangle, column-major) for the model's constraint rows and
    /// for every pair of bodies that one muscle path touches (for addRankOne).
    void init(const Model& model, const std::vector<std::array<int, 2>>& rowBody);

    /// A = D + c sum_r g_r g_r^T with g_r the Jacobian rows `jac` (layout of Data.h);
    /// D = mass matrix if useMass, else diagShift * I. Also adds diagShift * I when useMass.
    void assemble(const JacobianRows& jac, double c, bool useMass, double diagShift);
    /// A += w v v^T restricted to the blocks of muscle `muscle`'s bodies (v: an n-vector that is
    /// zero outside them, e.g. a muscle's unitTension). Call after assemble, before factorize.
    void addRankOne(int muscle, const Eigen::VectorXd& v, double w);
    /// Numeric factorisation; throws std::runtime_error if a pivot is not positive.
    void factorize();
    /// x = A^{-1} b (x must not alias b).
    void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

    const Eigen::SparseMatrix<double>& matrix() const { return A_; }
    /// Largest diagonal entry of c Phi_q^T Phi_q from the last assemble (for scaling).
    double maxConstraintDiagonal() const { return maxConstraintDiag_; }

private:
    int pos(int b1, int b2, int r, int c) const;  // b1 <= b2; r <= c when b1 == b2
    Eigen::SparseMatrix<double> A_;
    PreorderedLDLT ldlt_;
    std::vector<std::vector<int>> lower_;  // per body: sorted lower neighbours
    std::vector<int> offDiagOffset_;       // per row: 12 * rank of the smaller body among the larger's neighbours
    std::vector<std::array<double, 16>> mbar_;  // per body: Mbar (row-major 4x4)
    std::vector<std::array<int, 2>> rowBody_;
    std::vector<std::vector<int>> muscleBodies_;  // per muscle: sorted distinct bodies
    double maxConstraintDiag_ = 0;
    int nb_ = 0;
};

}  // namespace fsim::nc
