// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SPARSE_CHOLESKY_IMPL_H
#define SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SPARSE_CHOLESKY_IMPL_H

// The definitions of Solvers/internal/Sparse_cholesky.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Solvers/internal/Sparse_cholesky.h>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
#include <Shape_interpolation/Solvers/internal/Supernodal_cholesky.h>
#endif

namespace Shape_interpolation {
namespace internal {

// Eigen's simplicial LDL^T, reading the upper triangle in the given order.
class Simplicial_cholesky final : public Sparse_cholesky
{
public:
  void analyzePattern(const MatrixType& upper) override
  {
    m_solver.analyzePattern(upper);
    m_flops = m_solver.factorization_flops();
  }
  void factorize(const MatrixType& upper) override { m_solver.factorize(upper); }
  Eigen::ComputationInfo info() const override { return m_solver.info(); }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) override { return m_solver.solve(b); }
  double factorization_flops() const override { return m_flops; }

private:
  // The column counts of L that Eigen's symbolic analysis computes are a protected member.
  struct Counting_ldlt : Eigen::SimplicialLDLT<MatrixType, Eigen::Upper, Eigen::NaturalOrdering<int> >
  {
    double factorization_flops() const
    {
      double flops = 0;
      for(Eigen::Index j = 0; j < this->m_nonZerosPerCol.size(); ++j)
        flops += (this->m_nonZerosPerCol[j] + 1.) * (this->m_nonZerosPerCol[j] + 1.);
      return flops;
    }
  };
  Counting_ldlt m_solver;
  double m_flops = 0;
};

#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
// The reentrant supernodal LL^T of Solvers/internal/Supernodal_cholesky.h.
class Supernodal_cholesky final : public Sparse_cholesky
{
public:
  void analyzePattern(const MatrixType& upper) override { m_factorization.analyzePattern(upper); }
  void factorize(const MatrixType& upper) override { m_factorization.factorize(upper); }
  Eigen::ComputationInfo info() const override { return m_factorization.info(); }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) override { return m_factorization.solve(b); }
  double factorization_flops() const override { return m_factorization.factorization_flops(); }

private:
  Supernodal_factorization m_factorization;
};
#endif

SHAPE_INTERPOLATION_INLINE bool has_supernodal_factorization()
{
#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
  return true;
#else
  return false;
#endif
}

SHAPE_INTERPOLATION_INLINE std::unique_ptr<Sparse_cholesky> make_sparse_cholesky(bool supernodal)
{
#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
  if(supernodal)
    return std::make_unique<Supernodal_cholesky>();
#else
  (void)supernodal; // false: the caller checks has_supernodal_factorization()
#endif
  return std::make_unique<Simplicial_cholesky>();
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SPARSE_CHOLESKY_IMPL_H
