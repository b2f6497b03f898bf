// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SOLVERS_CHOLMOD_SOLVER_TRAITS_H
#define SHAPE_INTERPOLATION_SOLVERS_CHOLMOD_SOLVER_TRAITS_H

/// \file Cholmod_solver_traits.h
/// CHOLMOD's supernodal Cholesky as a sparse solver of the blending systems.
///
/// Needs SuiteSparse (Debian's libsuitesparse-dev) at build time: link `cholmod`. The
/// project's CMake finds it and then builds its tests and benchmarks with this solver too.

#include <CGAL/Eigen_solver_traits.h>

#include <Eigen/CholmodSupport>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// CHOLMOD's supernodal LL^T (through Eigen's CholmodSupport) behind CGAL's
/// `SparseLinearAlgebraWithFactorTraits_d` interface; use it as the `SolverTraits` of
/// `Multiscale_interpolation`. CHOLMOD keeps workspace in the solver object and its BLAS need
/// not be thread-safe, so concurrent frames take turns at the back-substitutions.
typedef CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >
  Cholmod_solver_traits;

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SOLVERS_CHOLMOD_SOLVER_TRAITS_H
