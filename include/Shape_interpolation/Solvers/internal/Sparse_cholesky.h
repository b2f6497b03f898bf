// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SPARSE_CHOLESKY_H
#define SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SPARSE_CHOLESKY_H

#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>

namespace Shape_interpolation {
namespace internal {

/// A sparse Cholesky factorization of the symmetric positive definite matrices of one
/// pattern, given by their upper triangle and already ordered to reduce fill (the
/// factorization keeps the order): `analyzePattern()` once, then `factorize()` and `solve()`
/// as often as needed, the interface of Eigen's sparse solvers. Not thread-safe: one user at
/// a time (see `Analysed_solver_pool`).
class Sparse_cholesky
{
public:
  /// The matrix type (the upper triangle is read).
  typedef Eigen::SparseMatrix<double> MatrixType;

  virtual ~Sparse_cholesky() = default;
  /// The symbolic analysis of the pattern of `upper`.
  virtual void analyzePattern(const MatrixType& upper) = 0;
  /// The numeric factorization of `upper` (the analysed pattern).
  virtual void factorize(const MatrixType& upper) = 0;
  /// `Eigen::Success` after a factorization of a positive definite matrix.
  virtual Eigen::ComputationInfo info() const = 0;
  /// The solution of A x = b with the last factorization.
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& b) = 0;
  /// After `analyzePattern()`: the floating-point operations of a factorization, the sum over
  /// the columns of L of the square of their entry count (the diagonal included).
  virtual double factorization_flops() const = 0;
};

/// Whether the supernodal factorization is compiled in (SHAPE_INTERPOLATION_HAS_CHOLMOD).
bool has_supernodal_factorization();

/// A new, unanalysed factorization: the supernodal LL^T of Solvers/internal/Supernodal_cholesky.h
/// (CHOLMOD's analysis, a reentrant numeric phase) if `supernodal` (which needs
/// `has_supernodal_factorization()`), Eigen's simplicial LDL^T otherwise.
std::unique_ptr<Sparse_cholesky> make_sparse_cholesky(bool supernodal);

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Solvers/internal/Sparse_cholesky_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SPARSE_CHOLESKY_H
