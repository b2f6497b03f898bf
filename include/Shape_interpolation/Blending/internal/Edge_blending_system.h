// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_BLENDING_INTERNAL_EDGE_BLENDING_SYSTEM_H
#define SHAPE_INTERPOLATION_BLENDING_INTERNAL_EDGE_BLENDING_SYSTEM_H

#include <Shape_interpolation/Blending/Blending_stencil.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/Solvers/internal/Solver_mutex.h>
#include <Shape_interpolation/Solvers/Three_column_solve.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <CGAL/Eigen_solver_traits.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <type_traits>
#include <utility>
#include <vector>

namespace Shape_interpolation {
namespace internal {

template <class T>
struct Is_eigen_solver_traits : std::false_type
{
};

template <class EigenSolver>
struct Is_eigen_solver_traits<CGAL::Eigen_solver_traits<EigenSolver> > : std::true_type
{
};

/// Whether concurrent back-substitutions are safe: Eigen's simplicial Cholesky solvers only
/// read their factorization. Solves of any other solver are serialised, across all nodes
/// and interpolators (`non_reentrant_solver_mutex()`): CHOLMOD keeps workspace in its solver
/// object and calls a BLAS that need not be thread-safe, and a user's traits may do anything.
template <class T>
struct Solver_is_reentrant : std::false_type
{
};

template <class Matrix, int UpLo, class Ordering>
struct Solver_is_reentrant<CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Matrix, UpLo, Ordering> > > : std::true_type
{
};

template <class Matrix, int UpLo, class Ordering>
struct Solver_is_reentrant<CGAL::Eigen_solver_traits<Eigen::SimplicialLLT<Matrix, UpLo, Ordering> > > : std::true_type
{
};

/// The least-squares system M^T M v = M^T e of eqs. (1)-(3) with node vertex 0 pinned at
/// the origin. The matrix depends on the stencil only and is factored once.
template <class SolverTraits>
class Edge_blending_system
{
public:
  typedef typename SolverTraits::Matrix Matrix;
  typedef typename SolverTraits::Vector Vector;
  typedef typename SolverTraits::NT NT;

  // A fresh solver per node: `CGAL::Eigen_solver_traits` copies share one Eigen solver.
  explicit Edge_blending_system(const Blending_stencil& stencil)
    : m_unknowns(stencil.number_of_vertices - 1)
  {
    if(m_unknowns < 1)
      throw Invalid_input("blending: a node needs at least two vertices");
    // The matrix entries (j, value) of every row i, bucketed by i, then sorted by j within
    // their row and summed, and given to the matrix once each (a matrix may keep the
    // storage of every entry it was given).
    std::vector<int> row_start(static_cast<std::size_t>(m_unknowns) + 1, 0);
    auto for_each_entry = [&](auto&& f) {
      for(const Blending_row& r : stencil.rows)
      {
        const int i = r.i - 1, j = r.j - 1; // vertex 0 is pinned
        if(i >= 0)
          f(i, i, 1.);
        if(j >= 0)
          f(j, j, 1.);
        if(i >= 0 && j >= 0)
        {
          f(i, j, -1.);
          f(j, i, -1.);
        }
      }
    };
    for_each_entry([&](int i, int, double) { ++row_start[i + 1]; });
    for(int i = 0; i < m_unknowns; ++i)
      row_start[i + 1] += row_start[i];
    std::vector<std::pair<int, double> > entries(static_cast<std::size_t>(row_start.back()));
    std::vector<int> fill(row_start.begin(), row_start.end() - 1);
    for_each_entry([&](int i, int j, double v) { entries[fill[i]++] = {j, v}; });
    m_matrix.reset(new Matrix(m_unknowns, m_unknowns));
    for(int i = 0; i < m_unknowns; ++i)
    {
      const auto begin = entries.begin() + row_start[i], end = entries.begin() + row_start[i + 1];
      std::sort(begin, end, [](const std::pair<int, double>& x, const std::pair<int, double>& y) { return x.first < y.first; });
      for(auto e = begin; e != end;)
      {
        const int j = e->first;
        double sum = 0;
        for(; e != end && e->first == j; ++e)
          sum += e->second;
        m_matrix->set_coef(i, j, sum, true);
      }
    }
    NT denominator;
    if(!m_solver.factor(*m_matrix, denominator))
      throw Numerical_failure("blending: factorization of a node system failed");
  }

  /// Solves for the node's vertices given the right-hand side edge vector of every row.
  template <class EdgeVector>
  void solve(const Blending_stencil& stencil, EdgeVector edge_vector, Point_matrix& out) const
  {
    // The right-hand side is assembled in rows 1.. of `out`; row 0 is the pinned vertex.
    out.setZero(m_unknowns + 1, 3);
    for(const Blending_row& row : stencil.rows)
    {
      const Eigen::RowVector3d e = edge_vector(row);
      out.row(row.i) += e;
      out.row(row.j) -= e;
    }
    auto b = out.bottomRows(m_unknowns);
    std::unique_lock<std::mutex> lock;
    if constexpr(!Solver_is_reentrant<SolverTraits>::value)
      lock = std::unique_lock<std::mutex>(non_reentrant_solver_mutex());
    if constexpr(Is_eigen_solver_traits<SolverTraits>::value)
    {
      // One solve for the three coordinates at once, in place.
      if(!solve_three_columns(m_solver.solver(), b))
        throw Numerical_failure("blending: back-substitution failed");
    }
    else
    {
      Vector rhs(m_unknowns), x(m_unknowns);
      for(int c = 0; c < 3; ++c)
      {
        for(int i = 0; i < m_unknowns; ++i)
          rhs[i] = b(i, c);
        if(!m_solver.linear_solver(rhs, x))
          throw Numerical_failure("blending: back-substitution failed");
        for(int i = 0; i < m_unknowns; ++i)
          b(i, c) = x[i];
      }
    }
    out.row(0).setZero();
  }

private:
  mutable SolverTraits m_solver; // back-substitution only reads the factorization
  std::unique_ptr<Matrix> m_matrix; // kept alive: the solver traits may refer to it
  int m_unknowns;
};

/// The edge vector of eq. (1) (`preserve_length` false) or eq. (3) (true) for one row: the
/// child's edge turned by the child's rotation, or its direction scaled to the target
/// length. A degenerate child edge keeps its (zero) vector.
Eigen::RowVector3d blending_edge_vector(const Blending_row& row, const std::vector<const Point_matrix*>& patches,
                                        const std::vector<Rigid_motion>& motions,
                                        const std::vector<double>& target_lengths, bool preserve_length);

/// The blending of eqs. (1) and (3): one pre-factored `Edge_blending_system` per node whose
/// right-hand side holds the child edge vectors of `blending_edge_vector()`.
template <class SolverTraits, bool PreserveLength>
class Edge_vector_blending
{
public:
  /// The pre-factored system of one node.
  typedef Edge_blending_system<SolverTraits> Node_system;

  /// Builds and factors the system of one node (with a default-constructed `SolverTraits`).
  Node_system prepare(const Blending_stencil& stencil) const { return Node_system(stencil); }

  /// Blends the children (`patches[k]`, child-local rows, moved by `motions[k]`) into
  /// node coordinates (one row per node vertex).
  void blend(const Node_system& system, const Blending_stencil& stencil, const std::vector<const Point_matrix*>& patches,
             const std::vector<Rigid_motion>& motions, const std::vector<double>& target_lengths,
             Point_matrix& out) const
  {
    system.solve(stencil, [&](const Blending_row& row) {
      return blending_edge_vector(row, patches, motions, target_lengths, PreserveLength);
    }, out);
  }
};

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Blending/internal/Edge_blending_system_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_BLENDING_INTERNAL_EDGE_BLENDING_SYSTEM_H
