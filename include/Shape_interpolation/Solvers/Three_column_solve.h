// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SOLVERS_THREE_COLUMN_SOLVE_H
#define SHAPE_INTERPOLATION_SOLVERS_THREE_COLUMN_SOLVE_H

/// \file Three_column_solve.h
/// Back-substitution of three right-hand sides (the x, y and z coordinates of the unknowns) with a
/// factorized Eigen sparse solver, the solve every linear stage of the library uses.

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// Right-hand sides of the back-substitutions: the x, y and z coordinates of every unknown.
typedef Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, 3> > Three_columns;

/// \ingroup PkgShapeInterpolationRef
/// Solves A X = B in place (`b` holds B, then X) with any Eigen sparse solver that has
/// factorized A; false if the solver reports a failure (then `b` is unspecified).
template <class Solver>
bool solve_three_columns(const Solver& solver, Three_columns b)
{
  b = solver.solve(b);
  return solver.info() == Eigen::Success;
}

/// \ingroup PkgShapeInterpolationRef
/// The same for Eigen's `SimplicialLDLT`, with one pass over its factor L per triangular
/// solve for the three columns together. Eigen's own sparse triangular solves go column by
/// column, reading the factor three times; this interleaves the coordinates of every
/// unknown instead, so the factor is read once, which matters once it no longer fits in the
/// cache (see \ref md_doc_benchmarks "Benchmarks", "Where the time goes"). The results agree
/// with Eigen's to rounding.
/// Threads may solve at the same time: the scratch space is per thread.
template <class MatrixType, int UpLo, class Ordering>
bool solve_three_columns(const Eigen::SimplicialLDLT<MatrixType, UpLo, Ordering>& solver, Three_columns b)
{
  if(solver.info() != Eigen::Success)
    return false;
  const auto& factor = solver.matrixL().nestedExpression(); // strictly lower, unit diagonal implied
  const auto& permutation = solver.permutationP().indices();
  const auto& d = solver.vectorD();
  const Eigen::Index n = b.rows();
  const bool permuted = permutation.size() > 0;
  thread_local std::vector<double> scratch;
  scratch.resize(static_cast<std::size_t>(3 * n));
  double* y = scratch.data();
  // y = P b, interleaved.
  for(Eigen::Index i = 0; i < n; ++i)
  {
    double* yi = y + 3 * (permuted ? permutation[i] : i);
    yi[0] = b(i, 0);
    yi[1] = b(i, 1);
    yi[2] = b(i, 2);
  }
  const auto* outer = factor.outerIndexPtr();
  const auto* inner = factor.innerIndexPtr();
  const double* value = factor.valuePtr();
  // L y = y, column by column of L.
  for(Eigen::Index j = 0; j < n; ++j)
  {
    const double y0 = y[3 * j], y1 = y[3 * j + 1], y2 = y[3 * j + 2];
    for(auto p = outer[j]; p < outer[j + 1]; ++p)
    {
      double* yr = y + 3 * inner[p];
      yr[0] -= value[p] * y0;
      yr[1] -= value[p] * y1;
      yr[2] -= value[p] * y2;
    }
  }
  // y = D^-1 y, then L^T y = y.
  for(Eigen::Index j = n - 1; j >= 0; --j)
  {
    const double inverse = 1 / d[j];
    double y0 = y[3 * j] * inverse, y1 = y[3 * j + 1] * inverse, y2 = y[3 * j + 2] * inverse;
    for(auto p = outer[j]; p < outer[j + 1]; ++p)
    {
      const double* yr = y + 3 * inner[p];
      y0 -= value[p] * yr[0];
      y1 -= value[p] * yr[1];
      y2 -= value[p] * yr[2];
    }
    y[3 * j] = y0;
    y[3 * j + 1] = y1;
    y[3 * j + 2] = y2;
  }
  // b = P^-1 y.
  for(Eigen::Index i = 0; i < n; ++i)
  {
    const double* yi = y + 3 * (permuted ? permutation[i] : i);
    b(i, 0) = yi[0];
    b(i, 1) = yi[1];
    b(i, 2) = yi[2];
  }
  return true;
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SOLVERS_THREE_COLUMN_SOLVE_H
