// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Documentation only: this header is never included.

/// \ingroup PkgShapeInterpolationConcepts
/// \cgalConcept
///
/// The sparse solver of `Length_preserving_blending` and `Edge_least_squares_blending` (their
/// `SolverTraits` parameter, e.g. `Default_policies::with_blending<Length_preserving_blending<S> >`)
/// is a model of CGAL's concept
/// `SparseLinearAlgebraWithFactorTraits_d`. Of it the blending uses exactly:
///
/// - default construction (one object per inner node);
/// - the types `NT`, `Matrix` and `Vector`;
/// - `Matrix(n, n)` and `set_coef(i, j, value, true)` (each entry is set once);
/// - `Vector(n)` and `operator[]`, read and written;
/// - `bool factor(const Matrix& A, NT& D)`, once per node at preprocessing (A is symmetric
///   positive definite: a graph Laplacian with one vertex removed);
/// - `bool linear_solver(const Vector& B, Vector& X)`, three times per node and frame.
///
/// The `Matrix` object outlives the solver. With `CGAL::Eigen_solver_traits` the three
/// right-hand sides are solved in one call. Back-substitutions run concurrently only for
/// Eigen's `SimplicialLDLT` and `SimplicialLLT`; any other solver's solves are serialised.
///
/// The test `concept_archetypes` plugs in a dense solver with only the members above.
///
/// \cgalHasModel `Shape_interpolation::Default_solver_traits` (Eigen's `SimplicialLDLT`, default)
/// \cgalHasModel `Shape_interpolation::Cholmod_solver_traits` (CHOLMOD's supernodal LL^T; needs
///               SuiteSparse)
/// \cgalHasModel any `CGAL::Eigen_solver_traits` of a direct Eigen solver
class SparseLinearSolver
{
};
