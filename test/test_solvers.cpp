// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Solvers (Solvers/): the blending systems' three-column back-substitution
// (Solvers/Three_column_solve.h) and, when built with CHOLMOD, Cholmod_solver_traits.

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Solvers/Three_column_solve.h>
#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
#include <Shape_interpolation/Solvers/Cholmod_solver_traits.h>
#endif

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

namespace SI = Shape_interpolation;
namespace SIP = Shape_interpolation::parameters;

namespace {

using test_helpers::diagonal_of;
using test_helpers::Interpolation;
using test_helpers::max_distance;
using test_helpers::Mesh;
using test_helpers::Point_matrix;
using test_helpers::tube_and_helix;

} // namespace

// =======================================================================================
BOOST_AUTO_TEST_SUITE(three_column_solve)

// A sparse symmetric positive definite matrix: the graph Laplacian of a torus (a mesh's
// pattern, whose factor has fill) plus a small diagonal shift.
Eigen::SparseMatrix<double> torus_laplacian()
{
  Mesh torus;
  SI::make_torus(torus, 20, 10);
  std::vector<Eigen::Triplet<double> > entries;
  for(auto e : edges(torus))
  {
    const int a = static_cast<int>(source(halfedge(e, torus), torus)), b = static_cast<int>(target(halfedge(e, torus), torus));
    entries.emplace_back(a, a, 1.);
    entries.emplace_back(b, b, 1.);
    entries.emplace_back(a, b, -1.);
    entries.emplace_back(b, a, -1.);
  }
  const int n = static_cast<int>(num_vertices(torus));
  for(int v = 0; v < n; ++v)
    entries.emplace_back(v, v, 1e-2 * (1 + v % 3));
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

template <class Solver>
void check_against_eigen(const Eigen::SparseMatrix<double>& a)
{
  Solver solver(a);
  BOOST_TEST_REQUIRE((solver.info() == Eigen::Success));
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(-1, 1);
  Point_matrix b(a.rows(), 3);
  for(Eigen::Index i = 0; i < b.size(); ++i)
    b.data()[i] = uniform(random);
  const Point_matrix expected = solver.solve(b);
  // In place, in a block of a taller matrix as the blending systems use it.
  Point_matrix taller = Point_matrix::Constant(a.rows() + 1, 3, 7.);
  taller.bottomRows(a.rows()) = b;
  BOOST_TEST(SI::solve_three_columns(solver, taller.bottomRows(a.rows())));
  BOOST_TEST((taller.row(0).array() == 7.).all());
  BOOST_TEST((taller.bottomRows(a.rows()) - expected).cwiseAbs().maxCoeff() <= 1e-12 * expected.cwiseAbs().maxCoeff());
  BOOST_TEST((a * taller.bottomRows(a.rows()) - b).cwiseAbs().maxCoeff() <= 1e-10);
}

// The interleaved LDL^T back-substitution solves like Eigen's, with a fill-reducing
// permutation or none, from either triangle of the matrix.
BOOST_AUTO_TEST_CASE(matches_eigen_for_every_ordering)
{
  const Eigen::SparseMatrix<double> a = torus_laplacian();
  typedef Eigen::SparseMatrix<double> Matrix;
  check_against_eigen<Eigen::SimplicialLDLT<Matrix> >(a);
  check_against_eigen<Eigen::SimplicialLDLT<Matrix, Eigen::Upper> >(a);
  check_against_eigen<Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::NaturalOrdering<int> > >(a);
  check_against_eigen<Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::COLAMDOrdering<int> > >(a);
  check_against_eigen<Eigen::SimplicialLLT<Matrix> >(a); // Eigen's own solve
}

// A solver without a successful factorization reports failure and leaves b alone.
BOOST_AUTO_TEST_CASE(reports_a_failed_factorization)
{
  Eigen::SparseMatrix<double> singular(2, 2); // zero pivot
  singular.insert(0, 1) = 1.;
  singular.insert(1, 0) = 1.;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver(singular);
  BOOST_TEST_REQUIRE((solver.info() != Eigen::Success));
  Point_matrix b = Point_matrix::Ones(2, 3);
  BOOST_TEST(!SI::solve_three_columns(solver, b));
  BOOST_TEST((b.array() == 1.).all());
}

BOOST_AUTO_TEST_SUITE_END()

#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
// =======================================================================================
BOOST_AUTO_TEST_SUITE(cholmod_solver)

// CHOLMOD gives the default solver's frames, also from several threads at once.
BOOST_AUTO_TEST_CASE(cholmod_matches_the_default_solver)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const auto none = SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None));
  const SI::Multiscale_interpolation<> reference(poses, none);
  const SI::Multiscale_interpolation<
    SI::Default_policies::with_blending<SI::Length_preserving_blending<SI::Cholmod_solver_traits> > >
    cholmod(poses, none);
  const double diag = diagonal_of(reference.pose_points()[0]);
  const std::vector<double> ts{0., 0.25, 0.5, 1., 1.5};
  std::vector<Point_matrix> sequential;
  for(double t : ts)
  {
    sequential.push_back(cholmod.interpolate({1 - t, t}));
    BOOST_TEST(max_distance(sequential.back(), reference.interpolate({1 - t, t})) <= 1e-9 * diag);
  }
  std::vector<Point_matrix> concurrent(ts.size());
  std::vector<std::thread> threads;
  for(std::size_t i = 0; i < ts.size(); ++i)
    threads.emplace_back([&, i] {
      for(int repeat = 0; repeat < 3; ++repeat)
        concurrent[i] = cholmod.interpolate({1 - ts[i], ts[i]});
    });
  for(std::thread& th : threads)
    th.join();
  for(std::size_t i = 0; i < ts.size(); ++i)
    BOOST_TEST(max_distance(concurrent[i], sequential[i]) == 0);
}

BOOST_AUTO_TEST_SUITE_END()
#endif
