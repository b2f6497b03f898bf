// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Suites `policies` (every registration and blending model), `concept_archetypes` (the
// pipeline instantiated with policies that have only what the concepts require),
// `parallel_execution` (the concurrency tag), `three_column_solve` (the blending systems'
// back-substitution) and `cholmod_solver` (when built with CHOLMOD).

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"

#include <Shape_interpolation/Blending/Edge_least_squares.h>
#include <Shape_interpolation/Blending/Length_preserving.h>
#include <Shape_interpolation/Blending/Vertex_averaging.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Registration/Alternating_procrustes.h>
#include <Shape_interpolation/Registration/Sequential_procrustes.h>
#include <Shape_interpolation/Registration/Williams_bennamoun.h>
#include <Shape_interpolation/Solvers/Three_column_solve.h>
#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
#include <Shape_interpolation/Solvers/Cholmod_solver_traits.h>
#endif

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

#include <array>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

namespace SI = Shape_interpolation;
namespace SIP = Shape_interpolation::parameters;

namespace {

typedef SI::Default_solver_traits Solver;

using test_helpers::diagonal_of;
using test_helpers::max_distance;
using test_helpers::Mesh;
using test_helpers::Point_matrix;

std::vector<Mesh> tube_and_helix() { return test_helpers::tube_and_helix<Mesh>(); }

// ---------------------------------------------------------------------------------------
// Registration on synthetic nodes: m patches, each a rigidly moved, optionally noisy copy
// of an overlapping window of one point cloud.

struct Synthetic_node
{
  std::vector<Point_matrix> patches;
  std::vector<SI::Patch_overlap> overlaps;

  std::vector<const Point_matrix*> pointers() const
  {
    std::vector<const Point_matrix*> p;
    for(const Point_matrix& x : patches)
      p.push_back(&x);
    return p;
  }
};

// Patch k holds cloud points [k * step, k * step + width); consecutive windows overlap.
// `noise` adds Gaussian noise, `bend` a smooth non-rigid distortion of its own per patch.
Synthetic_node synthetic_node(int m, double noise, unsigned seed, double bend = 0)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss(0, 1);
  const int step = 12, width = 30, n = step * (m - 1) + width;
  Point_matrix cloud(n, 3);
  for(int i = 0; i < n; ++i)
    cloud.row(i) << std::cos(0.2 * i) * (1 + 0.01 * i), std::sin(0.2 * i), 0.05 * i + 0.3 * std::sin(0.7 * i);
  Synthetic_node node;
  for(int k = 0; k < m; ++k)
  {
    SI::Rigid_motion g;
    g.rotation = Eigen::AngleAxisd(0.4 * k + 0.3, Eigen::Vector3d(1, k, 2).normalized()).toRotationMatrix();
    g.translation = Eigen::Vector3d(k, -2. * k, 0.5);
    Point_matrix window = cloud.middleRows(k * step, width);
    for(Eigen::Index r = 0; r < window.rows(); ++r)
      window(r, 2) += bend * std::sin(0.3 * static_cast<double>(r) + k);
    Point_matrix x = g.transformed(window);
    for(Eigen::Index r = 0; r < x.rows(); ++r)
      for(int c = 0; c < 3; ++c)
        x(r, c) += noise * gauss(random);
    node.patches.push_back(x);
  }
  for(int a = 0; a < m; ++a)
    for(int b = a + 1; b < m; ++b)
    {
      SI::Patch_overlap o;
      o.first = a;
      o.second = b;
      for(int i = b * step; i < a * step + width; ++i)
        o.vertex_pairs.push_back({i - a * step, i - b * step});
      if(!o.vertex_pairs.empty())
        node.overlaps.push_back(o);
    }
  return node;
}

// Sum of squared distances between the registered copies of all shared vertices.
double registration_energy(const Synthetic_node& node, const std::vector<SI::Rigid_motion>& motions)
{
  double e = 0;
  for(const SI::Patch_overlap& o : node.overlaps)
    for(const std::array<int, 2>& p : o.vertex_pairs)
    {
      const Eigen::Vector3d a = motions[o.first].rotation * node.patches[o.first].row(p[0]).transpose() +
                                motions[o.first].translation;
      const Eigen::Vector3d b = motions[o.second].rotation * node.patches[o.second].row(p[1]).transpose() +
                                motions[o.second].translation;
      e += (a - b).squaredNorm();
    }
  return e;
}

template <class Registration>
double registered_energy(const Registration& registration, const Synthetic_node& node)
{
  std::vector<SI::Rigid_motion> motions;
  registration(node.pointers(), node.overlaps, motions);
  BOOST_TEST(motions.size() == node.patches.size());
  BOOST_TEST((motions[0].rotation - Eigen::Matrix3d::Identity()).norm() <= 1e-12);
  BOOST_TEST(motions[0].translation.norm() <= 1e-12);
  for(const SI::Rigid_motion& g : motions)
    BOOST_TEST(std::abs(g.rotation.determinant() - 1) <= 1e-9);
  return registration_energy(node, motions);
}

// Every registration x blending model, without refinement: the poses come back at
// weights (1, 0) and (0, 1), and the middle frame is finite and no worse than the linear
// blend at edge lengths.
template <class Registration, class Blending>
void check_combination(const std::vector<Mesh>& poses)
{
  const SI::Multiscale_interpolation<Mesh, Registration, Blending> interp(
    poses, SIP::refinement(SI::Refinement_method::None));
  const double diag = diagonal_of(interp.pose_points()[0]);
  BOOST_TEST(max_distance(interp.interpolate({1, 0}), interp.pose_points()[0]) <= 1e-9 * diag);
  BOOST_TEST(max_distance(interp.interpolate({0, 1}), interp.pose_points()[1]) <= 1e-9 * diag);
  const Point_matrix x = interp.interpolate({0.5, 0.5});
  BOOST_TEST(x.allFinite());
  const double ours = SI::intrinsic_errors(interp, {0.5, 0.5}, x).edge_length.p99;
  const double linear = SI::intrinsic_errors(interp, {0.5, 0.5}, interp.linear_blend({0.5, 0.5})).edge_length.p99;
  BOOST_TEST(ours < linear, "edge p99 " << ours << " vs linear " << linear);
}

template <class Registration>
void check_with_every_blending(const std::vector<Mesh>& poses)
{
  check_combination<Registration, SI::Length_preserving_blending<Solver> >(poses);
  check_combination<Registration, SI::Edge_least_squares_blending<Solver> >(poses);
  check_combination<Registration, SI::Vertex_averaging_blending>(poses);
}

// ---------------------------------------------------------------------------------------
// Archetypes: only what doc/Concepts requires.

// MultiRegistration: translations that match the centroids of every overlap along the
// order of the patches, no rotation.
struct Registration_archetype
{
  void operator()(const std::vector<const Point_matrix*>& patches, const std::vector<SI::Patch_overlap>& overlaps,
                  std::vector<SI::Rigid_motion>& motions) const
  {
    motions.assign(patches.size(), SI::Rigid_motion());
    std::vector<char> placed(patches.size(), 0);
    placed[0] = 1;
    for(bool progress = true; progress;)
    {
      progress = false;
      for(const SI::Patch_overlap& o : overlaps)
        if(placed[o.first] != placed[o.second])
        {
          const int fixed = placed[o.first] ? o.first : o.second, moving = placed[o.first] ? o.second : o.first;
          Eigen::Vector3d d = Eigen::Vector3d::Zero();
          for(const std::array<int, 2>& p : o.vertex_pairs)
          {
            const int pf = fixed == o.first ? p[0] : p[1], pm = fixed == o.first ? p[1] : p[0];
            d += (patches[fixed]->row(pf) - patches[moving]->row(pm)).transpose();
          }
          motions[moving].translation = motions[fixed].translation + d / static_cast<double>(o.vertex_pairs.size());
          placed[moving] = 1;
          progress = true;
        }
    }
  }
};

// Blending: every node vertex from the first child holding it.
struct Blending_archetype
{
  struct Node_system
  {
  };
  Node_system prepare(const SI::Blending_stencil&) const { return Node_system(); }
  void blend(const Node_system&, const SI::Blending_stencil& stencil, const std::vector<const Point_matrix*>& patches,
             const std::vector<SI::Rigid_motion>& motions, const std::vector<double>&, Point_matrix& out) const
  {
    out.setZero(stencil.number_of_vertices, 3);
    for(std::size_t k = patches.size(); k-- > 0;)
      for(std::size_t i = 0; i < stencil.to_node[k].size(); ++i)
        out.row(stencil.to_node[k][i]) = motions[k].transformed(Point_matrix(patches[k]->row(i)));
  }
};

// SparseLinearAlgebraWithFactorTraits_d, as far as the blending uses it: a dense LDLT.
struct Solver_archetype
{
  typedef double NT;
  struct Vector
  {
    explicit Vector(int n) : values(n) {}
    double& operator[](int i) { return values[i]; }
    double operator[](int i) const { return values[i]; }
    Eigen::VectorXd values;
  };
  struct Matrix
  {
    Matrix(int rows, int columns) : values(Eigen::MatrixXd::Zero(rows, columns)) {}
    void set_coef(int i, int j, double v, bool /* new_coef */) { values(i, j) = v; }
    Eigen::MatrixXd values;
  };
  bool factor(const Matrix& A, NT& D)
  {
    ldlt.compute(A.values);
    D = 1;
    return ldlt.info() == Eigen::Success;
  }
  bool linear_solver(const Vector& B, Vector& X)
  {
    X.values = ldlt.solve(B.values);
    return true;
  }
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
};

// Refinement: enabled, and its probe and refinement keep x.
struct Refinement_archetype
{
  struct State
  {
  };
  bool is_enabled() const { return true; }
  State prepare(const SI::Triangle_connectivity&) const { return State(); }
  void probe(const State&, const SI::Triangle_connectivity&, const SI::Intrinsic_targets&, Point_matrix&) const {}
  void refine(const State&, const SI::Triangle_connectivity&, const SI::Intrinsic_targets&, Point_matrix&) const {}
};

} // namespace

// =======================================================================================
BOOST_AUTO_TEST_SUITE(policies)

// Exact copies (no noise): every model registers the copies onto each other exactly.
BOOST_AUTO_TEST_CASE(registrations_recover_exact_copies)
{
  for(int m : {2, 4, 6, 9})
  {
    const Synthetic_node node = synthetic_node(m, 0, 1);
    const double scale = node.patches[0].squaredNorm();
    BOOST_TEST(registered_energy(SI::Williams_bennamoun_registration(), node) <= 1e-20 * scale);
    BOOST_TEST(registered_energy(SI::Sequential_procrustes_registration(), node) <= 1e-20 * scale);
    BOOST_TEST(registered_energy(SI::Alternating_procrustes_registration(), node) <= 1e-20 * scale);
  }
}

// Distorted, noisy copies: the simultaneous methods reach a lower energy than the
// sequential fit they start from, more sweeps never raise it, and both approach the same
// minimum.
BOOST_AUTO_TEST_CASE(simultaneous_registrations_beat_sequential_on_distorted_copies)
{
  for(unsigned seed : {1u, 2u, 3u})
  {
    const Synthetic_node node = synthetic_node(6, 0.01, seed, 0.1 * seed);
    const double sequential = registered_energy(SI::Sequential_procrustes_registration(), node);
    double previous_wb = sequential, previous_ap = sequential;
    for(int sweeps : {1, 2, 4, 16, 100})
    {
      const double wb = registered_energy(SI::Williams_bennamoun_registration(sweeps), node);
      const double ap = registered_energy(SI::Alternating_procrustes_registration(sweeps), node);
      BOOST_TEST(wb <= previous_wb * (1 + 1e-9));
      BOOST_TEST(ap <= previous_ap * (1 + 1e-9));
      previous_wb = wb;
      previous_ap = ap;
    }
    BOOST_TEST_MESSAGE("sequential " << sequential << ", Williams-Bennamoun " << previous_wb << ", alternating "
                                     << previous_ap);
    BOOST_TEST(previous_wb < 0.9 * sequential);
    BOOST_TEST(previous_ap < 0.9 * sequential);
    BOOST_TEST(std::abs(previous_wb - previous_ap) <= 2e-3 * previous_wb); // alternating converges slower
  }
}

BOOST_AUTO_TEST_CASE(negative_sweeps_throw)
{
  BOOST_CHECK_THROW(SI::Alternating_procrustes_registration(-1), SI::Invalid_input);
  BOOST_CHECK_THROW((SI::Multiscale_interpolation<Mesh, SI::Alternating_procrustes_registration>(
                      tube_and_helix(), SIP::registration_sweeps(-2))),
                    SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(every_combination_reproduces_the_poses)
{
  const std::vector<Mesh> poses = tube_and_helix();
  check_with_every_blending<SI::Williams_bennamoun_registration>(poses);
  check_with_every_blending<SI::Sequential_procrustes_registration>(poses);
  check_with_every_blending<SI::Alternating_procrustes_registration>(poses);
}

// A policy object passed as a named parameter is the one used.
BOOST_AUTO_TEST_CASE(policy_objects_as_named_parameters)
{
  const std::vector<Mesh> poses = tube_and_helix();
  typedef SI::Multiscale_interpolation<Mesh, SI::Alternating_procrustes_registration> Alternating;
  const auto none = SIP::refinement(SI::Refinement_method::None);
  const Point_matrix by_object =
    Alternating(poses, none.registration_policy(SI::Alternating_procrustes_registration(1))).interpolate({0.5, 0.5});
  const Point_matrix by_sweeps = Alternating(poses, none.registration_sweeps(1)).interpolate({0.5, 0.5});
  const Point_matrix by_default = Alternating(poses, none).interpolate({0.5, 0.5});
  BOOST_TEST(max_distance(by_object, by_sweeps) == 0);
  BOOST_TEST(max_distance(by_object, by_default) > 0);
  typedef SI::Multiscale_interpolation<Mesh, CGAL::Default, SI::Vertex_averaging_blending> Averaging;
  BOOST_TEST(Averaging(poses, none.blending_policy(SI::Vertex_averaging_blending())).interpolate({0.5, 0.5}).allFinite());
}

// A registration of one's own: Williams-Bennamoun with the sweeps that its
// from_named_parameters() reads, as a user's policy would read them.
struct Own_sweeps_registration
{
  int sweeps = 4;
  template <class NamedParameters>
  static Own_sweeps_registration from_named_parameters(const NamedParameters& np)
  {
    Own_sweeps_registration r;
    r.sweeps = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, SI::internal_np::registration_sweeps), 4);
    return r;
  }
  void operator()(const std::vector<const Point_matrix*>& patches, const std::vector<SI::Patch_overlap>& overlaps,
                  std::vector<SI::Rigid_motion>& motions) const
  {
    const SI::Williams_bennamoun_registration registration(sweeps);
    registration(patches, overlaps, motions);
  }
};

// A policy with from_named_parameters() is built by it: it receives registration_sweeps.
// A refinement object passed as refinement_policy is the one used.
BOOST_AUTO_TEST_CASE(policies_built_from_named_parameters)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const auto none = SIP::refinement(SI::Refinement_method::None);
  const Point_matrix own =
    SI::Multiscale_interpolation<Mesh, Own_sweeps_registration>(poses, none.registration_sweeps(1)).interpolate({0.5, 0.5});
  const Point_matrix library = SI::Multiscale_interpolation<Mesh>(poses, none.registration_sweeps(1)).interpolate({0.5, 0.5});
  const Point_matrix four = SI::Multiscale_interpolation<Mesh>(poses, none).interpolate({0.5, 0.5});
  BOOST_TEST(max_distance(own, library) == 0);
  BOOST_TEST(max_distance(own, four) > 0);

  typedef SI::Multiscale_interpolation<Mesh, CGAL::Default, CGAL::Default, CGAL::Default, CGAL::Default,
                                       SI::Wedge_local_global_refinement>
    Wedge_interpolation;
  const Point_matrix by_object = Wedge_interpolation(poses, SIP::refinement_policy(SI::Wedge_local_global_refinement(3)))
                                   .interpolate({0.5, 0.5});
  const Point_matrix selected =
    SI::Multiscale_interpolation<Mesh>(poses, SIP::refinement(SI::Refinement_method::Wedge).refinement_iterations(3))
      .interpolate({0.5, 0.5});
  BOOST_TEST(max_distance(by_object, selected) == 0);
  BOOST_TEST(max_distance(by_object, Wedge_interpolation(poses).interpolate({0.5, 0.5})) > 0);
}

// The paper's ordering of the blendings holds on the tube -> helix pair: eq. (3) keeps edge
// lengths better than eq. (1), and eq. (1) better than averaging.
BOOST_AUTO_TEST_CASE(length_preserving_blending_keeps_lengths_best)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const auto none = SIP::refinement(SI::Refinement_method::None);
  auto edge_p99 = [&](const auto& interp) {
    return SI::intrinsic_errors(interp, {0.5, 0.5}, interp.interpolate({0.5, 0.5})).edge_length.p99;
  };
  const double eq3 = edge_p99(SI::Multiscale_interpolation<Mesh>(poses, none));
  const double eq1 = edge_p99(
    SI::Multiscale_interpolation<Mesh, CGAL::Default, SI::Edge_least_squares_blending<Solver> >(poses, none));
  const double averaging = edge_p99(SI::Multiscale_interpolation<Mesh, CGAL::Default, SI::Vertex_averaging_blending>(poses, none));
  BOOST_TEST_MESSAGE("edge p99: eq. 3 " << eq3 << ", eq. 1 " << eq1 << ", averaging " << averaging);
  BOOST_TEST(eq3 < eq1);
  BOOST_TEST(eq1 < averaging);
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(concept_archetypes)

// The pipeline compiles and runs with policies that have only what the concepts require
// (the solver archetype serves the default blending, below: a Blending of one's own names
// its solver itself).
BOOST_AUTO_TEST_CASE(archetype_policies_suffice)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const SI::Multiscale_interpolation<Mesh, Registration_archetype, Blending_archetype, CGAL::Default, CGAL::Default,
                                     Refinement_archetype>
    interp(poses);
  for(double t : {0., 0.5, 1.})
  {
    const Point_matrix x = interp.interpolate({1 - t, t});
    BOOST_TEST(x.rows() == interp.pose_points()[0].rows());
    BOOST_TEST(x.allFinite());
  }
}

// The solver archetype behind the default blending gives the default solver's frames.
BOOST_AUTO_TEST_CASE(solver_archetype_matches_the_default_solver)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const auto none = SIP::refinement(SI::Refinement_method::None);
  const SI::Multiscale_interpolation<Mesh> reference(poses, none);
  const SI::Multiscale_interpolation<Mesh, CGAL::Default, CGAL::Default, Solver_archetype> dense(poses, none);
  const double diag = diagonal_of(reference.pose_points()[0]);
  for(double t : {0., 0.3, 1.})
    BOOST_TEST(max_distance(dense.interpolate({1 - t, t}), reference.interpolate({1 - t, t})) <= 1e-9 * diag);
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(parallel_execution)

// Parallel_multiscale_interpolation (CGAL::Parallel_tag: TBB when linked, else sequential)
// gives the sequential frames bit for bit, for single frames and for interpolate_frames()
// (independent frames, and a path whose precomputation runs its continuations, corrections
// and polish in parallel), with and without refinement.
BOOST_AUTO_TEST_CASE(parallel_frames_equal_sequential_frames)
{
  const std::vector<Mesh> poses = tube_and_helix();
  for(SI::Refinement_method method : {SI::Refinement_method::None, SI::Refinement_method::Wedge_then_gauss_newton})
  {
    const auto np = SIP::refinement(method);
    const SI::Multiscale_interpolation<Mesh> sequential(poses, np);
    const SI::Parallel_multiscale_interpolation<Mesh> parallel(poses, np);
    BOOST_TEST(parallel.hierarchy().nodes().size() == sequential.hierarchy().nodes().size());
    std::vector<std::vector<double> > weights;
    for(double t : {-0.25, 0., 0.3, 0.5, 1., 1.25})
      weights.push_back({1 - t, t});
    const std::vector<Point_matrix> frames = parallel.interpolate_frames(weights, SIP::independent_frames(true));
    const std::vector<Point_matrix> path = parallel.interpolate_frames(weights);
    const std::vector<Point_matrix> expected_path = sequential.interpolate_frames(weights);
    BOOST_TEST(frames.size() == weights.size());
    BOOST_TEST(path.size() == weights.size());
    for(std::size_t i = 0; i < weights.size(); ++i)
    {
      const Point_matrix expected = sequential.interpolate(weights[i]);
      BOOST_TEST(max_distance(parallel.interpolate(weights[i]), expected) == 0);
      BOOST_TEST(max_distance(frames[i], expected) == 0);
      BOOST_TEST(max_distance(path[i], expected_path[i]) == 0);
    }
  }
}

BOOST_AUTO_TEST_CASE(interpolate_frames_checks_every_weight_vector_first)
{
  const SI::Multiscale_interpolation<Mesh> interp(tube_and_helix(), SIP::refinement(SI::Refinement_method::None));
  BOOST_CHECK_THROW(interp.interpolate_frames({{0.5, 0.5}, {0.5, 0.6}}), SI::Invalid_input);
  BOOST_TEST(interp.interpolate_frames({}).empty());
}

BOOST_AUTO_TEST_SUITE_END()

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
  const auto none = SIP::refinement(SI::Refinement_method::None);
  const SI::Multiscale_interpolation<Mesh> reference(poses, none);
  const SI::Multiscale_interpolation<Mesh, CGAL::Default, CGAL::Default, SI::Cholmod_solver_traits> cholmod(poses,
                                                                                                           none);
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
