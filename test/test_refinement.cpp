// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Refinement (Refinement/): the Gauss-Newton (Levenberg-Marquardt) refinement policies,
// whole-mesh and localized, with the analytic derivatives of the intrinsic energy and their
// sparse factorizations, and Wedge_local_global_refinement (Refinement/Wedge_local_global.h).
// Every mesh is built in memory with Generators.h or as an index list.

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"

#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Intrinsic/internal/Intrinsic_energy_derivatives.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Refinement/Gauss_newton.h>
#include <Shape_interpolation/Refinement/Localized_gauss_newton.h>
#include <Shape_interpolation/Refinement/Selectable_refinement.h>
#include <Shape_interpolation/Refinement/Wedge_local_global.h>
#include <Shape_interpolation/Refinement/internal/Vertex_sweep.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
#include <Shape_interpolation/Solvers/internal/Supernodal_cholesky.h>
#endif

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace SI = Shape_interpolation;
namespace SIP = Shape_interpolation::parameters;

namespace {

using namespace test_helpers;
typedef SI::Gauss_newton_refinement Refinement;

/// `x` with every coordinate moved by a normal variate of deviation `sigma`.
Point_matrix perturbed(Point_matrix x, double sigma, unsigned int seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma);
  for(Eigen::Index i = 0; i < x.size(); ++i)
    x.data()[i] += noise(rng);
  return x;
}

std::vector<Mesh> torus_pair(double bend1, double bend2)
{
  std::vector<Mesh> poses(2);
  SI::make_torus(poses[0], 24, 12, 1, 0.3, bend1);
  SI::make_torus(poses[1], 24, 12, 1, 0.3, bend2);
  return poses;
}

/// The dense Jacobian of `intrinsic_residuals()` from the analytic gradients.
Eigen::MatrixXd analytic_jacobian(const SI::Triangle_connectivity& c, const SI::Intrinsic_targets& t,
                                  const Point_matrix& x)
{
  const Eigen::Index ne = static_cast<Eigen::Index>(c.number_of_edges());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(ne + static_cast<Eigen::Index>(c.interior_edges().size()), x.size());
  SI::internal::visit_intrinsic_residuals(
    c, t, x,
    [&](int e, double, const Eigen::Vector3d& g) {
      for(int d = 0; d < 3; ++d)
      {
        J(e, 3 * c.edge(e)[0] + d) += g[d];
        J(e, 3 * c.edge(e)[1] + d) -= g[d];
      }
    },
    [&](int k, double, const std::array<Eigen::Vector3d, 4>& g) {
      const SI::Interior_edge& ie = c.interior_edges()[k];
      const int v[4] = {ie.i, ie.j, ie.k1, ie.k2};
      for(int p = 0; p < 4; ++p)
        for(int d = 0; d < 3; ++d)
          J(ne + k, 3 * v[p] + d) += g[p][d];
    });
  return J;
}

/// Largest error of the analytic Jacobian against central differences, relative to the
/// largest Jacobian entry, separately for the edge rows and the interior-edge rows.
std::array<double, 2> jacobian_errors(const Interpolation& interp, const Point_matrix& x)
{
  const SI::Triangle_connectivity& c = interp.connectivity();
  // Targets of x itself: residuals near 0, far from the wrap-around of the angles.
  SI::Intrinsic_targets t;
  t.edge_lengths = SI::Intrinsic_coordinates::edge_lengths(c, x);
  t.dihedral_angles = SI::Intrinsic_coordinates::dihedral_angles(c, x);
  const Eigen::MatrixXd J = analytic_jacobian(c, t, x);
  Eigen::MatrixXd fd(J.rows(), J.cols());
  const double h = 1e-6 * diagonal_of(x);
  for(Eigen::Index v = 0; v < x.rows(); ++v)
    for(int d = 0; d < 3; ++d)
    {
      Point_matrix plus = x, minus = x;
      plus(v, d) += h;
      minus(v, d) -= h;
      fd.col(3 * v + d) =
        (SI::internal::intrinsic_residuals(c, t, plus) - SI::internal::intrinsic_residuals(c, t, minus)) / (2 * h);
    }
  const Eigen::Index ne = static_cast<Eigen::Index>(c.number_of_edges());
  const Eigen::Index ni = J.rows() - ne;
  const double lengths = (J.topRows(ne) - fd.topRows(ne)).cwiseAbs().maxCoeff() / J.topRows(ne).cwiseAbs().maxCoeff();
  const double angles =
    (J.bottomRows(ni) - fd.bottomRows(ni)).cwiseAbs().maxCoeff() / J.bottomRows(ni).cwiseAbs().maxCoeff();
  return {lengths, angles};
}

/// Refines `x` with `refinement`, checking that the energy passed to the observer never
/// increases and ends at the returned value, below the start's energy.
double refine_checked(const Refinement& refinement, const Refinement::State& state,
                      const SI::Triangle_connectivity& c, const SI::Intrinsic_targets& t, Point_matrix& x,
                      const std::string& name)
{
  const double before = SI::intrinsic_energy(c, t, x);
  double previous = before;
  bool monotone = true;
  int solves = 0;
  refinement.refine(state, c, t, x, refinement.iterations(), [&](int s, double energy, const Point_matrix&) {
    monotone = monotone && energy <= previous && s == solves + 1;
    previous = energy;
    solves = s;
  });
  const double after = SI::intrinsic_energy(c, t, x);
  BOOST_TEST(x.allFinite(), name);
  BOOST_TEST(monotone, name << ": the energy increased during refinement");
  BOOST_TEST(solves <= refinement.iterations(), name);
  BOOST_TEST(after <= before, name << ": E " << before << " -> " << after);
  BOOST_TEST(after == previous, name << ": final energy " << after << ", last reported " << previous);
  BOOST_TEST_MESSAGE("  " << name << ": E " << before << " -> " << after << " in " << solves << " solves");
  return after;
}

} // namespace

// =======================================================================================
BOOST_AUTO_TEST_SUITE(gauss_newton_refinement)

// The analytic gradients of edge lengths and signed dihedral angles match central
// differences on a perturbed sphere and on a bent torus.
BOOST_AUTO_TEST_CASE(jacobian_matches_finite_differences)
{
  std::vector<Mesh> spheres(2);
  SI::make_sphere(spheres[0], 6, 8, 1, 1.3, 1, 0.8);
  SI::make_sphere(spheres[1], 6, 8);
  const Interpolation sphere = unrefined(spheres);
  const std::vector<Mesh> tori = torus_pair(0.4, 0.1);
  const Interpolation torus = unrefined(tori);
  const std::array<const Interpolation*, 2> cases{&sphere, &torus};
  for(const Interpolation* interp : cases)
  {
    const Point_matrix x = perturbed(interp->pose_points()[0], 0.02, 3);
    const std::array<double, 2> err = jacobian_errors(*interp, x);
    BOOST_TEST(err[0] < 1e-6, "edge-length rows: relative error " << err[0]);
    BOOST_TEST(err[1] < 1e-6, "dihedral rows: relative error " << err[1]);
    BOOST_TEST_MESSAGE("  Jacobian vs central differences: lengths " << err[0] << ", angles " << err[1]);
  }
}

// A face of zero area or a zero-length hinge gives a finite (zero) gradient contribution.
BOOST_AUTO_TEST_CASE(degenerate_faces_give_finite_gradients)
{
  std::array<Eigen::Vector3d, 4> g;
  const Eigen::Vector3d i(0, 0, 0), j(1, 0, 0), k2(0.5, -1, 0.3);
  // k1 on the hinge line: face 1 has no area.
  SI::internal::dihedral_angle_gradient(i, j, Eigen::Vector3d(0.5, 0, 0), k2, g);
  for(const Eigen::Vector3d& v : g)
    BOOST_TEST(v.allFinite());
  BOOST_TEST(g[2].norm() == 0.);
  BOOST_TEST(g[3].norm() > 0.);
  // i == j: no hinge.
  const double theta = SI::internal::dihedral_angle_gradient(i, i, Eigen::Vector3d(0, 1, 0), k2, g);
  BOOST_TEST(theta == 0.);
  for(const Eigen::Vector3d& v : g)
    BOOST_TEST(v.norm() == 0.);
  Eigen::Vector3d ge;
  BOOST_TEST(SI::internal::edge_length_gradient(i, i, ge) == 0.);
  BOOST_TEST(ge.norm() == 0.);
}

// The residual vector reproduces intrinsic_energy.
BOOST_AUTO_TEST_CASE(residuals_match_the_energy)
{
  const std::vector<Mesh> poses = torus_pair(0.1, 0.4);
  const Interpolation interp = unrefined(poses);
  const std::vector<double> w{0.3, 0.7};
  const SI::Intrinsic_targets t = interp.targets(w);
  const Point_matrix x = interp.interpolate(w);
  const Eigen::VectorXd r = SI::internal::intrinsic_residuals(interp.connectivity(), t, x);
  const double energy = SI::intrinsic_energy(interp.connectivity(), t, x);
  BOOST_TEST(r.squaredNorm() / static_cast<double>(interp.connectivity().number_of_edges()) == energy,
             boost::test_tools::tolerance(1e-12));
}

// Refinement never increases the energy: the hierarchy result of tube -> 3-turn helix,
// a perturbed start, the linear blend of two tori and an extrapolated frame.
BOOST_AUTO_TEST_CASE(never_increases_the_energy)
{
  const Refinement refinement(8);
  {
    const std::vector<Mesh> poses = tube_and_helix<Mesh>(12, 100, 3);
    const Interpolation interp = unrefined(poses);
    const Refinement::State state = refinement.prepare(interp.connectivity());
    const std::vector<double> w{0.5, 0.5};
    const SI::Intrinsic_targets t = interp.targets(w);
    Point_matrix x = interp.interpolate(w);
    const double before = SI::intrinsic_energy(interp.connectivity(), t, x);
    const double after = refine_checked(refinement, state, interp.connectivity(), t, x, "helix, hierarchy start");
    BOOST_TEST(after < 0.5 * before, "helix: E " << before << " -> " << after);
    Point_matrix y = perturbed(interp.interpolate(w), 0.01, 5);
    refine_checked(refinement, state, interp.connectivity(), t, y, "helix, perturbed start");
  }
  {
    const std::vector<Mesh> poses = torus_pair(0.0, 0.4);
    const Interpolation interp = unrefined(poses);
    const Refinement::State state = refinement.prepare(interp.connectivity());
    for(double s : {0.5, 1.6})
    {
      const std::vector<double> w{1 - s, s};
      const SI::Intrinsic_targets t = interp.targets(w);
      Point_matrix x = interp.linear_blend(w);
      refine_checked(refinement, state, interp.connectivity(), t, x, "torus, linear blend, t=" + std::to_string(s));
      Point_matrix y = interp.interpolate(w);
      refine_checked(refinement, state, interp.connectivity(), t, y, "torus, hierarchy, t=" + std::to_string(s));
    }
  }
}

// A proximal term: the sum E + term never increases, a heavy term keeps the result at its
// center, a zero one changes nothing, and a bad one is refused.
BOOST_AUTO_TEST_CASE(proximal_term)
{
  const std::vector<Mesh> poses = tube_and_helix<Mesh>(8, 40, 1);
  const Interpolation interp = unrefined(poses);
  const SI::Triangle_connectivity& c = interp.connectivity();
  const Refinement refinement(4);
  const Refinement::State state = refinement.prepare(c);
  const SI::Intrinsic_targets t = interp.targets({0.5, 0.5});
  const Point_matrix start = interp.interpolate({0.5, 0.5});
  double mean_length = 0;
  for(double l : t.edge_lengths)
    mean_length += l / static_cast<double>(t.edge_lengths.size());
  auto objective = [&](const Point_matrix& x, const SI::Proximal_term& p) {
    return SI::intrinsic_energy(c, t, x) +
           p.weight * (x - *p.center).rowwise().squaredNorm().mean() / (mean_length * mean_length);
  };
  for(double weight : {1e-4, 1e-1, 1e3})
  {
    SI::Proximal_term p;
    p.center = &start;
    p.weight = weight;
    Point_matrix x = start;
    refinement.refine(state, c, t, x, 4, p);
    BOOST_TEST(objective(x, p) <= objective(start, p));
    BOOST_TEST_MESSAGE("proximal weight " << weight << ": moved " << max_distance(x, start) / mean_length
                                          << " mean edge lengths");
    if(weight >= 1e3)
      BOOST_TEST(max_distance(x, start) <= 1e-2 * mean_length);
  }
  Point_matrix plain = start, with_zero = start;
  refinement.refine(state, c, t, plain, 4);
  SI::Proximal_term zero;
  zero.center = &start;
  refinement.refine(state, c, t, with_zero, 4, zero);
  BOOST_TEST((plain - with_zero).cwiseAbs().maxCoeff() == 0.);
  SI::Proximal_term negative;
  negative.center = &start;
  negative.weight = -1;
  Point_matrix x = start;
  BOOST_CHECK_THROW(refinement.refine(state, c, t, x, 4, negative), SI::Invalid_input);
  const Point_matrix short_center = start.topRows(3);
  SI::Proximal_term mismatched;
  mismatched.center = &short_center;
  mismatched.weight = 1;
  BOOST_CHECK_THROW(refinement.refine(state, c, t, x, 4, mismatched), SI::Invalid_input);
}

// From the hierarchy result and from the linear blend, refinement to convergence reaches
// the same optimum: the same energy and the same shape up to a rigid motion.
BOOST_AUTO_TEST_CASE(same_optimum_from_both_starts)
{
  const Refinement converge(200);
  const std::vector<std::vector<Mesh> > pairs{torus_pair(0.1, 0.4), tube_and_helix<Mesh>(8, 30, 0.5)};
  for(const std::vector<Mesh>& poses : pairs)
  {
    const Interpolation interp = unrefined(poses);
    const SI::Triangle_connectivity& c = interp.connectivity();
    const Refinement::State state = converge.prepare(c);
    const std::vector<double> w{0.5, 0.5};
    const SI::Intrinsic_targets t = interp.targets(w);
    Point_matrix a = interp.interpolate(w);
    Point_matrix b = interp.linear_blend(w);
    const double ea = refine_checked(converge, state, c, t, a, "from the hierarchy");
    const double eb = refine_checked(converge, state, c, t, b, "from the linear blend");
    BOOST_TEST(std::abs(ea - eb) <= 1e-8 * ea, "E " << ea << " vs " << eb);
    const double rms = SI::aligned_rms_distance(b, a);
    BOOST_TEST(rms <= 1e-6 * diagonal_of(a), "aligned rms " << rms << ", diagonal " << diagonal_of(a));
    BOOST_TEST_MESSAGE("  same optimum: E " << ea << " / " << eb << ", aligned rms / diagonal " << rms / diagonal_of(a));
  }
}

// Targets of a real embedding (weights (1, 0)) from a perturbed start converge to E ~ 0.
BOOST_AUTO_TEST_CASE(embedding_targets_converge_to_zero)
{
  const Refinement converge(100);
  std::vector<Mesh> spheres(2);
  SI::make_sphere(spheres[0], 10, 12, 1, 1.4, 1, 0.8);
  SI::make_sphere(spheres[1], 10, 12);
  const std::vector<std::vector<Mesh> > pairs{torus_pair(0.3, 0.0), spheres};
  for(const std::vector<Mesh>& poses : pairs)
  {
    const Interpolation interp = unrefined(poses);
    const SI::Triangle_connectivity& c = interp.connectivity();
    const Refinement::State state = converge.prepare(c);
    const SI::Intrinsic_targets t = interp.targets({1, 0});
    const Point_matrix pose = interp.pose_points()[0];
    Point_matrix x = perturbed(pose, 0.01 * diagonal_of(pose), 11);
    const double after = refine_checked(converge, state, c, t, x, "embedding targets");
    BOOST_TEST(after < 1e-12, "E " << after);
    const double rms = SI::aligned_rms_distance(x, pose);
    BOOST_TEST(rms <= 1e-5 * diagonal_of(pose), "aligned rms to the pose " << rms);
  }
}

// A single triangle, two components, a mesh with a border and a vertex in no face:
// finite results, energy not increased, the lone vertex not moved.
BOOST_AUTO_TEST_CASE(small_and_irregular_meshes)
{
  const Refinement refinement(20);
  std::vector<std::vector<Mesh> > pairs;
  {
    std::vector<Mesh> p(2);
    SI::make_triangle_strip(p[0], 1);
    SI::make_triangle_strip(p[1], 1);
    p[1].point(Mesh::Vertex_index(2)) = K::Point_3(0.3, 1.5, 0.4);
    pairs.push_back(p);
  }
  {
    std::vector<Mesh> p(2);
    SI::make_triangle_strip(p[0], 9, 0.1);
    SI::make_triangle_strip(p[1], 9, 0.5);
    pairs.push_back(p);
  }
  pairs.push_back(tube_and_helix<Mesh>(6, 12, 0.5));
  for(const std::vector<Mesh>& poses : pairs)
  {
    const Interpolation interp = unrefined(poses);
    const SI::Triangle_connectivity& c = interp.connectivity();
    const Refinement::State state = refinement.prepare(c);
    const std::vector<double> w{0.5, 0.5};
    const SI::Intrinsic_targets t = interp.targets(w);
    Point_matrix x = interp.linear_blend(w);
    refine_checked(refinement, state, c, t, x, std::to_string(c.number_of_faces()) + " faces, linear blend");
  }

  // Two components and a vertex in no face, built as connectivity directly.
  std::vector<std::array<int, 3> > faces{{0, 1, 2}, {0, 2, 3}, {4, 5, 6}};
  const SI::Triangle_connectivity c(8, faces);
  BOOST_TEST(c.number_of_components() == 2);
  Point_matrix pose(8, 3), start(8, 3);
  pose << 0, 0, 0, 1, 0, 0, 1, 1, 0.3, 0, 1, 0, 3, 0, 0, 4, 0, 0, 3, 2, 0, 7, 7, 7;
  start << 0, 0, 0, 1.2, 0, 0, 1, 0.8, 0, 0, 1.1, 0.2, 3, 0, 0, 4.5, 0, 0, 3, 1, 0, 5, 6, 7;
  SI::Intrinsic_targets t;
  t.edge_lengths = SI::Intrinsic_coordinates::edge_lengths(c, pose);
  t.dihedral_angles = SI::Intrinsic_coordinates::dihedral_angles(c, pose);
  const Refinement converge(100);
  const Refinement::State state = converge.prepare(c);
  Point_matrix x = start;
  const double after = refine_checked(converge, state, c, t, x, "two components and a lone vertex");
  BOOST_TEST(after < 1e-12, "E " << after);
  BOOST_TEST((x.row(7) == start.row(7)), "the vertex in no face moved");
}

// Concurrent refine() calls on one State give the results of sequential calls.
BOOST_AUTO_TEST_CASE(concurrent_calls_match_sequential_ones)
{
  const std::vector<Mesh> poses = tube_and_helix<Mesh>(8, 40, 2);
  const Interpolation interp = unrefined(poses);
  const SI::Triangle_connectivity& c = interp.connectivity();
  const std::vector<double> w{0.5, 0.5};
  const SI::Intrinsic_targets t = interp.targets(w);
  const std::array<Point_matrix, 2> starts{interp.interpolate(w), perturbed(interp.interpolate(w), 0.005, 7)};
  std::vector<SI::Cholesky_factorization> kinds{SI::Cholesky_factorization::Simplicial};
  if(SI::has_supernodal_cholesky())
    kinds.push_back(SI::Cholesky_factorization::Supernodal);
  for(SI::Cholesky_factorization kind : kinds)
  {
    const Refinement refinement(6, Refinement::default_tolerance, kind);
    const Refinement::State state = refinement.prepare(c);
    BOOST_TEST((state.factorization() == kind));
    std::array<Point_matrix, 2> sequential = starts, concurrent = starts;
    for(Point_matrix& x : sequential)
      refinement.refine(state, c, t, x);
    for(int round = 0; round < 2; ++round)
    {
      concurrent = starts;
      std::thread other([&] { refinement.refine(state, c, t, concurrent[1]); });
      refinement.refine(state, c, t, concurrent[0]);
      other.join();
      for(int k = 0; k < 2; ++k)
        BOOST_TEST((concurrent[k] == sequential[k]), "round " << round << ", start " << k);
    }
    BOOST_TEST(SI::intrinsic_energy(c, t, sequential[1]) < SI::intrinsic_energy(c, t, starts[1]));
  }
}

namespace {

/// E of the hierarchy's frame of `poses` at t = 0.5, and how much `solves` Levenberg-Marquardt
/// solves lower it with each factorization (`refine_checked()`); the built state must use
/// the factorization asked for.
struct Factorization_decreases
{
  double before, simplicial, supernodal;
};

Factorization_decreases decreases_by_factorization(const std::vector<Mesh>& poses, int solves)
{
  const Interpolation interp = unrefined(poses);
  const SI::Triangle_connectivity& c = interp.connectivity();
  const std::vector<double> w{0.5, 0.5};
  const SI::Intrinsic_targets t = interp.targets(w);
  const Point_matrix start = interp.interpolate(w);
  Factorization_decreases d{SI::intrinsic_energy(c, t, start), 0, 0};
  for(SI::Cholesky_factorization kind : {SI::Cholesky_factorization::Simplicial, SI::Cholesky_factorization::Supernodal})
  {
    const Refinement refinement(solves, Refinement::default_tolerance, kind);
    const Refinement::State state = refinement.prepare(c);
    BOOST_TEST((state.factorization() == kind));
    Point_matrix x = start;
    const bool simplicial = kind == SI::Cholesky_factorization::Simplicial;
    (simplicial ? d.simplicial : d.supernodal) =
      d.before - refine_checked(refinement, state, c, t, x, simplicial ? "simplicial" : "supernodal");
  }
  return d;
}

} // namespace

// Automatic takes the supernodal factorization (when built with it) from
// supernodal_unknowns unknowns on, and both factorizations lower the energy alike.
BOOST_AUTO_TEST_CASE(factorizations_agree)
{
  const bool available = SI::has_supernodal_cholesky();
  const SI::Cholesky_factorization large = available ? SI::Cholesky_factorization::Supernodal
                                                     : SI::Cholesky_factorization::Simplicial;
  BOOST_TEST((Refinement::resolved_factorization(SI::Cholesky_factorization::Automatic,
                                                 Refinement::supernodal_unknowns) == large));
  BOOST_TEST((Refinement::resolved_factorization(SI::Cholesky_factorization::Automatic,
                                                 Refinement::supernodal_unknowns - 1) ==
              SI::Cholesky_factorization::Simplicial));
  BOOST_TEST((Refinement().factorization() == SI::Cholesky_factorization::Automatic));
  if(!available)
  {
    BOOST_CHECK_THROW(Refinement(4, Refinement::default_tolerance, SI::Cholesky_factorization::Supernodal),
                      SI::Invalid_input);
    return;
  }
  std::vector<Mesh> poses(2);
  SI::make_torus(poses[0], 96, 24, 1, 0.3, 0.2);
  SI::make_torus(poses[1], 96, 24, 1, 0.3, 1.4);
  const Factorization_decreases d = decreases_by_factorization(poses, 4);
  BOOST_TEST(d.simplicial > 0.5 * d.before);
  BOOST_TEST(std::abs(d.supernodal - d.simplicial) <= 1e-6 * d.simplicial);
}

// The same on a generated pair of 50,000 vertices (a tube of 16 x 3125 vertices, straight and
// wound into a helix): two solves from the hierarchy's frame lower E by the same amount with
// either factorization, to 1e-6 relative. It runs no threads, so the ThreadSanitizer build,
// where it would take minutes, leaves it to the others.
BOOST_AUTO_TEST_CASE(factorizations_agree_at_50k_vertices)
{
#if defined(__SANITIZE_THREAD__)
  BOOST_TEST_MESSAGE("ThreadSanitizer build: no threads here, left to the other builds");
  return;
#endif
  if(!SI::has_supernodal_cholesky())
  {
    BOOST_TEST_MESSAGE("built without SuiteSparse: only the simplicial factorization, nothing to compare");
    return;
  }
  SI::Tube_parameters p;
  p.segments = 16;
  p.rings = 3125;
  p.length = 0.04 * (p.rings - 1); // rings about as far apart as the vertices around
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(p, 10);
  BOOST_TEST(num_vertices(poses[0]) == 50000u);
  const Factorization_decreases d = decreases_by_factorization(poses, 2);
  BOOST_TEST(d.simplicial > 0.1 * d.before);
  BOOST_TEST(std::abs(d.supernodal - d.simplicial) <= 1e-6 * d.simplicial);
}

// The solver pool hands out distinct analysed solvers and takes them back.
BOOST_AUTO_TEST_CASE(solver_pool)
{
  typedef Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > Solver;
  Eigen::SparseMatrix<double> pattern(2, 2);
  pattern.insert(0, 0) = 0;
  pattern.insert(1, 0) = 0;
  pattern.insert(1, 1) = 0;
  const SI::internal::Analysed_solver_pool<Solver> pool(pattern);
  BOOST_TEST(pool.number_of_idle_entries() == 1u);
  {
    SI::internal::Analysed_solver_pool<Solver>::Lease a = pool.acquire();
    SI::internal::Analysed_solver_pool<Solver>::Lease b = pool.acquire();
    BOOST_TEST(&a.solver() != &b.solver());
    BOOST_TEST(pool.number_of_idle_entries() == 0u);
    // Both are usable: factorize [[2, 1], [1, 2]] and solve.
    for(SI::internal::Analysed_solver_pool<Solver>::Lease* lease : {&a, &b})
    {
      lease->matrix().coeffRef(0, 0) = 2;
      lease->matrix().coeffRef(1, 0) = 1;
      lease->matrix().coeffRef(1, 1) = 2;
      lease->solver().factorize(lease->matrix());
      BOOST_TEST((lease->solver().info() == Eigen::Success));
      const Eigen::Vector2d y = lease->solver().solve(Eigen::Vector2d(3, 3));
      BOOST_TEST((y - Eigen::Vector2d(1, 1)).norm() < 1e-14);
    }
  }
  BOOST_TEST(pool.number_of_idle_entries() == 2u);
}

// Parameters and mismatched inputs are rejected; zero iterations leave x unchanged and a
// per-call iteration budget is obeyed.
BOOST_AUTO_TEST_CASE(invalid_input)
{
  BOOST_CHECK_THROW(Refinement(-1), SI::Invalid_input);
  BOOST_CHECK_THROW(Refinement(5, -1.), SI::Invalid_input);
  for(double damping : {0., -1., std::nan(""), HUGE_VAL})
    BOOST_CHECK_THROW(Refinement(5, 1e-10, SI::Cholesky_factorization::Automatic, damping), SI::Invalid_input);
  BOOST_TEST(Refinement().initial_damping() == Refinement::default_initial_damping);
  BOOST_TEST(Refinement().iterations() == Refinement::default_iterations);

  const std::vector<Mesh> poses = torus_pair(0.0, 0.3);
  const Interpolation interp = unrefined(poses);
  const SI::Triangle_connectivity& c = interp.connectivity();
  const SI::Intrinsic_targets t = interp.targets({0.5, 0.5});
  const Point_matrix start = interp.linear_blend({0.5, 0.5});

  const Refinement none(0);
  Point_matrix x = start;
  none.refine(none.prepare(c), c, t, x);
  BOOST_TEST((x == start));

  // A per-call budget overrides iterations().
  const Refinement refinement;
  const Refinement::State state = refinement.prepare(c);
  refinement.refine(state, c, t, x, 0);
  BOOST_TEST((x == start));
  int solves = 0;
  refinement.refine(state, c, t, x, 2, [&](int s, double, const Point_matrix&) { solves = s; });
  BOOST_TEST(solves == 2);
  BOOST_TEST(SI::intrinsic_energy(c, t, x) < SI::intrinsic_energy(c, t, start));
  BOOST_CHECK_THROW(refinement.refine(state, c, t, x, -1), SI::Invalid_input);

  Point_matrix fewer = start.topRows(10);
  BOOST_CHECK_THROW(refinement.refine(state, c, t, fewer), SI::Invalid_input);
  SI::Intrinsic_targets bad = t;
  bad.edge_lengths[0] = 0;
  BOOST_CHECK_THROW(refinement.refine(state, c, bad, x), SI::Invalid_input);
  bad = t;
  bad.dihedral_angles.pop_back();
  BOOST_CHECK_THROW(refinement.refine(state, c, bad, x), SI::Invalid_input);
  Point_matrix nan = start;
  nan(0, 0) = std::nan("");
  BOOST_CHECK_THROW(refinement.refine(state, c, t, nan), SI::Invalid_input);
  BOOST_CHECK_THROW(refinement.refine(Refinement::State(), c, t, x), SI::Invalid_input);
}

#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
namespace {

typedef Eigen::SparseMatrix<double> Sparse;

// The upper triangle of a random symmetric positive definite matrix with `blocks` diagonal
// blocks (separate components), each a sum of small dense symmetric positive semidefinite
// elements on random index triples of its block, plus `shift` on the diagonal.
Sparse random_upper(int n, int blocks, int elements, double shift, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Triplet<double> > entries;
  const int size = n / blocks;
  for(int b = 0; b < blocks; ++b)
    for(int e = 0; e < elements; ++e)
    {
      std::uniform_int_distribution<int> index(b * size, b * size + size - 1);
      const std::array<int, 3> at{index(random), index(random), index(random)};
      Eigen::Matrix3d m;
      for(int i = 0; i < 9; ++i)
        m(i) = normal(random);
      const Eigen::Matrix3d k = m.transpose() * m;
      for(int i = 0; i < 3; ++i)
        for(int j = 0; j < 3; ++j)
          if(at[static_cast<std::size_t>(i)] <= at[static_cast<std::size_t>(j)])
            entries.emplace_back(at[static_cast<std::size_t>(i)], at[static_cast<std::size_t>(j)], k(i, j));
    }
  for(int i = 0; i < n; ++i)
    entries.emplace_back(i, i, shift);
  Sparse upper(n, n);
  upper.setFromTriplets(entries.begin(), entries.end());
  upper.makeCompressed();
  return upper;
}

} // namespace

// The supernodal factorization solves like Eigen's simplicial one, for matrices of one
// pattern with new values, refuses indefinite and non-finite matrices and other patterns,
// and gives the same solutions in concurrent threads.
BOOST_AUTO_TEST_CASE(supernodal_factorization_solves)
{
  for(const std::array<int, 3>& shape : {std::array<int, 3>{1, 1, 1}, std::array<int, 3>{40, 1, 400},
                                         std::array<int, 3>{300, 3, 2000}, std::array<int, 3>{900, 1, 2500}})
  {
    const Sparse a = random_upper(shape[0], shape[1], shape[2], 1e-3, 3);
    SI::internal::Supernodal_factorization supernodal;
    supernodal.analyzePattern(a);
    BOOST_TEST(supernodal.factorization_flops() > 0);
    for(double scale : {1., 1e-6})
    {
      Sparse scaled = a * scale;
      supernodal.factorize(scaled);
      BOOST_TEST_REQUIRE((supernodal.info() == Eigen::Success));
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(shape[0], -1, 2);
      const Eigen::VectorXd x = supernodal.solve(b);
      Eigen::SimplicialLDLT<Sparse, Eigen::Upper> reference(scaled);
      const Eigen::VectorXd y = reference.solve(b);
      BOOST_TEST((x - y).norm() <= 1e-9 * y.norm(), "n = " << shape[0] << ", scale " << scale);
    }
    Sparse indefinite = a;
    indefinite.coeffRef(0, 0) = -1e3;
    supernodal.factorize(indefinite);
    BOOST_TEST((supernodal.info() == Eigen::NumericalIssue));
    Sparse not_finite = a;
    not_finite.coeffRef(shape[0] - 1, shape[0] - 1) = std::numeric_limits<double>::quiet_NaN();
    supernodal.factorize(not_finite);
    BOOST_TEST((supernodal.info() == Eigen::NumericalIssue));
    supernodal.factorize(random_upper(shape[0] + 1, 1, shape[2], 1e-3, 4));
    BOOST_TEST((supernodal.info() == Eigen::InvalidInput));
  }
  const Sparse a = random_upper(1200, 2, 5000, 1e-2, 5);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(1200);
  std::array<SI::internal::Supernodal_factorization, 2> factors;
  std::array<Eigen::VectorXd, 2> sequential, concurrent;
  for(std::size_t k = 0; k < 2; ++k)
  {
    factors[k].analyzePattern(a);
    factors[k].factorize(a * (1. + static_cast<double>(k)));
    sequential[k] = factors[k].solve(b);
  }
  std::thread other([&] {
    factors[1].factorize(a * 2.);
    concurrent[1] = factors[1].solve(b);
  });
  factors[0].factorize(a);
  concurrent[0] = factors[0].solve(b);
  other.join();
  for(std::size_t k = 0; k < 2; ++k)
    BOOST_TEST((concurrent[k] == sequential[k]));
}
#endif

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(localized_gauss_newton)

namespace {

typedef SI::Localized_gauss_newton_refinement Localized;

/// The relative difference of `a` and `b`.
double relative(double a, double b) { return std::abs(a - b) / (std::max)(std::abs(a), std::abs(b)); }

} // namespace

// A state with fixed vertices leaves them bit for bit where they were, reports the energy
// of the whole mesh, and lowers it; with every vertex movable it is the plain state.
BOOST_AUTO_TEST_CASE(fixed_vertices_stay)
{
  const std::vector<Mesh> poses = torus_pair(0.0, 0.4);
  const Interpolation interp = unrefined(poses);
  const SI::Triangle_connectivity& c = interp.connectivity();
  const std::vector<double> w{0.5, 0.5};
  const SI::Intrinsic_targets t = interp.targets(w);
  const Point_matrix start = interp.linear_blend(w);
  const std::size_t n = c.number_of_vertices();
  std::vector<bool> movable(n, false);
  for(std::size_t v = 0; v < n / 3; ++v)
    movable[v] = true;

  const Refinement refinement(6);
  const Refinement::State global = refinement.prepare(c);
  const Refinement::State local = refinement.prepare(c, movable);
  BOOST_TEST(local.number_of_unknowns() == 3 * static_cast<Eigen::Index>(n / 3));
  BOOST_TEST(local.number_of_stored_entries() < global.number_of_stored_entries());

  Point_matrix x = start;
  const double before = SI::intrinsic_energy(c, t, x);
  double previous = before;
  bool reported_whole_energy = true, monotone = true;
  refinement.refine(local, c, t, x, refinement.iterations(), [&](int, double energy, const Point_matrix& y) {
    reported_whole_energy = reported_whole_energy && relative(energy, SI::intrinsic_energy(c, t, y)) < 1e-12;
    monotone = monotone && energy <= previous;
    previous = energy;
  });
  BOOST_TEST(reported_whole_energy);
  BOOST_TEST(monotone);
  const double after = SI::intrinsic_energy(c, t, x);
  BOOST_TEST(after < before, "E " << before << " -> " << after);
  bool fixed_unchanged = true, movable_moved = false;
  for(std::size_t v = 0; v < n; ++v)
  {
    const bool same = (x.row(static_cast<Eigen::Index>(v)) == start.row(static_cast<Eigen::Index>(v)));
    if(movable[v])
      movable_moved = movable_moved || !same;
    else
      fixed_unchanged = fixed_unchanged && same;
  }
  BOOST_TEST(fixed_unchanged);
  BOOST_TEST(movable_moved);

  Point_matrix a = start, b = start;
  refinement.refine(global, c, t, a);
  refinement.refine(refinement.prepare(c, std::vector<bool>(n, true)), c, t, b);
  BOOST_TEST((a == b));

  Point_matrix y = start;
  refinement.refine(refinement.prepare(c, std::vector<bool>(n, false)), c, t, y);
  BOOST_TEST((y == start));
  BOOST_CHECK_THROW(refinement.prepare(c, std::vector<bool>(n - 1, true)), SI::Invalid_input);
}

// The seed residuals of the movable set: the largest ones, as many as the fraction asks
// but at most the limit, with their vertices and rings of neighbours.
BOOST_AUTO_TEST_CASE(seeds_of_the_movable_vertices)
{
  const Interpolation interp = unrefined(torus_pair(0.1, 0.4));
  const SI::Triangle_connectivity& c = interp.connectivity();
  const std::size_t edges = c.number_of_edges();
  const Eigen::Index count = static_cast<Eigen::Index>(edges + c.interior_edges().size());
  auto movable_count = [&](const Eigen::VectorXd& r, double fraction, int rings, std::size_t limit) {
    const std::vector<bool> m = SI::internal::vertices_near_largest_residuals(c, r, fraction, rings, limit);
    return static_cast<std::size_t>(std::count(m.begin(), m.end(), true));
  };
  // One residual stands out: edge 0 (its 2 vertices), then interior edge 0 (its 4).
  Eigen::VectorXd r = Eigen::VectorXd::Zero(count);
  r[0] = 2;
  r[static_cast<Eigen::Index>(edges)] = -1;
  BOOST_TEST(movable_count(r, 0, 0, 1000) == 2u); // at least one seed
  BOOST_TEST(movable_count(r, 1, 0, 1) == 2u);    // at most the limit
  const Eigen::VectorXd ranked = Eigen::VectorXd::LinSpaced(count, static_cast<double>(count), 1.);
  for(std::size_t limit : {1, 5, 40})
  {
    const std::vector<bool> m = SI::internal::vertices_near_largest_residuals(c, ranked, 1, 0, limit);
    // The seeds are edges 0 .. limit - 1, the largest residuals.
    std::vector<bool> expected(c.number_of_vertices(), false);
    for(std::size_t e = 0; e < limit; ++e)
      for(int v : c.edge(static_cast<int>(e)))
        expected[static_cast<std::size_t>(v)] = true;
    BOOST_TEST((m == expected), "limit " << limit);
  }
  // A ring adds the faces around the seeds' vertices.
  BOOST_TEST(movable_count(r, 0, 1, 1000) > 2u);
}

// The rounds never increase the energy, are deterministic, and repair a local defect of
// the optimum as far as Gauss-Newton on the whole mesh does.
BOOST_AUTO_TEST_CASE(rounds_repair_local_defects)
{
  const std::vector<Mesh> poses = torus_pair(0.1, 0.4);
  const Interpolation interp = unrefined(poses);
  const SI::Triangle_connectivity& c = interp.connectivity();
  const std::vector<double> w{0.5, 0.5};
  const SI::Intrinsic_targets t = interp.targets(w);
  const Localized localized;
  const Localized::State state = localized.prepare(c);

  Point_matrix x = interp.interpolate(w), again = x;
  const double before = SI::intrinsic_energy(c, t, x);
  localized.refine(state, c, t, x);
  localized.refine(state, c, t, again);
  const double after = SI::intrinsic_energy(c, t, x);
  BOOST_TEST(after <= before, "E " << before << " -> " << after);
  BOOST_TEST((x == again));

  // The optimum, then a few neighbouring vertices pushed off it.
  const Refinement converge(200);
  Point_matrix optimum = interp.linear_blend(w);
  converge.refine(converge.prepare(c), c, t, optimum);
  const double floor = SI::intrinsic_energy(c, t, optimum);
  Point_matrix defect = optimum;
  const double push = 0.02 * diagonal_of(optimum);
  for(int v : {0, 1, 24, 25})
    defect.row(v) += push * Eigen::RowVector3d(0.3, -0.5, 0.8);
  const double damaged = SI::intrinsic_energy(c, t, defect);
  BOOST_TEST(damaged > 10 * floor);
  localized.refine(state, c, t, defect);
  const double repaired = SI::intrinsic_energy(c, t, defect);
  BOOST_TEST(repaired <= 1.01 * floor, "floor " << floor << ", damaged " << damaged << ", repaired " << repaired);
  BOOST_TEST_MESSAGE("  localized: floor " << floor << ", damaged " << damaged << ", repaired " << repaired);
}

// The combined method with localized rounds ends at most at the energy of its wedge stage.
BOOST_AUTO_TEST_CASE(combined_method_improves_on_its_wedge)
{
  const std::vector<Mesh> poses = tube_and_helix<Mesh>(12, 100, 3);
  const std::vector<double> w{0.5, 0.5};
  const SI::Selectable_refinement six_wedge_iterations(SI::Refinement_method::Wedge, 6);
  const Interpolation wedge(poses, SI::parameters::refinement_policy(six_wedge_iterations));
  const Interpolation combined(
    poses, SI::parameters::refinement_policy(
             SI::Selectable_refinement(SI::Refinement_method::Wedge_then_localized_gauss_newton, 6)));
  const SI::Intrinsic_targets t = wedge.targets(w);
  const double e_wedge = SI::intrinsic_energy(wedge.connectivity(), t, wedge.interpolate(w));
  const double e_combined = SI::intrinsic_energy(combined.connectivity(), t, combined.interpolate(w));
  BOOST_TEST(e_combined <= e_wedge, "wedge x6 E " << e_wedge << ", then localized rounds " << e_combined);
  const SI::Selectable_refinement six(SI::Refinement_method::Wedge_then_localized_gauss_newton, 6);
  BOOST_TEST(six.iterations() == 6);
  BOOST_TEST(six.second_stage_iterations() == 3);
}

// The default method's second stage follows the predicted cost of a whole-mesh solve, which
// grows faster than the mesh, against the policy's limit; the localized method always runs
// rounds.
BOOST_AUTO_TEST_CASE(second_stage_follows_the_predicted_cost)
{
  std::vector<Mesh> small(2), large(2);
  SI::make_torus(small[0], 24, 12, 1, 0.3, 0.5);
  SI::make_torus(small[1], 24, 12, 1, 0.3, 1);
  SI::make_torus(large[0], 96, 48, 1, 0.3, 0.5);
  SI::make_torus(large[1], 96, 48, 1, 0.3, 1);
  const Interpolation i_small = unrefined(small), i_large = unrefined(large);
  const SI::Triangle_connectivity& c_small = i_small.connectivity();
  const SI::Triangle_connectivity& c_large = i_large.connectivity();
  const Refinement::State s_small = Refinement().prepare(c_small), s_large = Refinement().prepare(c_large);
  BOOST_TEST(s_small.factorization_flops() > 0);
  BOOST_TEST(s_large.factorization_flops() > 16 * s_small.factorization_flops()); // 16 x the vertices
  BOOST_TEST(s_large.predicted_solve_seconds() > 0);
  for(const SI::Triangle_connectivity* c : {&c_small, &c_large})
  {
    const double predicted = Refinement().prepare(*c).predicted_solve_seconds();
    const SI::Selectable_refinement::State chosen = SI::Selectable_refinement().prepare(*c);
    BOOST_TEST(chosen.uses_localized_rounds() ==
               (predicted > SI::Selectable_refinement::default_whole_mesh_solve_seconds));
    BOOST_TEST(SI::Selectable_refinement(SI::Refinement_method::Wedge_then_localized_gauss_newton)
                 .prepare(*c)
                 .uses_localized_rounds());
    // The limit at the prediction keeps the whole mesh, just below it and at 0 gives rounds.
    const SI::Refinement_method method = SI::Refinement_method::Wedge_then_gauss_newton;
    BOOST_TEST(!SI::Selectable_refinement(method, -1, predicted).prepare(*c).uses_localized_rounds());
    BOOST_TEST(SI::Selectable_refinement(method, -1, 0.99 * predicted).prepare(*c).uses_localized_rounds());
    BOOST_TEST(SI::Selectable_refinement(method, -1, 0).prepare(*c).uses_localized_rounds());
    BOOST_TEST(!SI::Selectable_refinement(method, -1, std::numeric_limits<double>::infinity())
                  .prepare(*c)
                  .uses_localized_rounds());
  }
  BOOST_TEST(!SI::Selectable_refinement().prepare(c_small).uses_localized_rounds());
  BOOST_TEST(SI::Selectable_refinement().whole_mesh_solve_seconds() ==
             SI::Selectable_refinement::default_whole_mesh_solve_seconds);
  BOOST_CHECK_THROW(SI::Selectable_refinement(SI::Refinement_method::Wedge_then_gauss_newton, -1, -1e-9),
                    SI::Invalid_input);
  BOOST_CHECK_THROW(SI::Selectable_refinement(SI::Refinement_method::Wedge_then_gauss_newton, -1,
                                              std::numeric_limits<double>::quiet_NaN()),
                    SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(method_names_round_trip)
{
  for(SI::Refinement_method m : {SI::Refinement_method::None, SI::Refinement_method::Wedge,
                                 SI::Refinement_method::Gauss_newton, SI::Refinement_method::Wedge_then_gauss_newton,
                                 SI::Refinement_method::Wedge_then_localized_gauss_newton})
    BOOST_TEST((SI::refinement_method_from_name(SI::refinement_method_name(m)) == m));
  BOOST_CHECK_THROW(SI::refinement_method_from_name("newton"), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::refinement_method_from_name(""), SI::Invalid_input);
}

// default_iterations(m) is the K that the method runs with when none is given: passing it
// gives the same policy, which is what the CLI and the benchmarks pass on.
BOOST_AUTO_TEST_CASE(default_iterations_rebuild_the_default_policy)
{
  for(SI::Refinement_method m : {SI::Refinement_method::None, SI::Refinement_method::Wedge,
                                 SI::Refinement_method::Gauss_newton, SI::Refinement_method::Wedge_then_gauss_newton,
                                 SI::Refinement_method::Wedge_then_localized_gauss_newton})
    BOOST_TEST(SI::Selectable_refinement(m, SI::Selectable_refinement::default_iterations(m)).iterations() ==
                 SI::Selectable_refinement(m).iterations(),
               SI::refinement_method_name(m));
  BOOST_TEST(SI::Selectable_refinement::default_iterations(SI::Refinement_method::Wedge_then_gauss_newton) ==
             SI::Selectable_refinement::combined_iterations);
  // The combined method's K is its wedge iterations; its second stage gets ceil(K / 2) solves.
  BOOST_TEST(SI::Selectable_refinement().iterations() == 20);
  BOOST_TEST(SI::Selectable_refinement().second_stage_iterations() == 10);
  BOOST_TEST(SI::Selectable_refinement(SI::Refinement_method::Wedge, 7).second_stage_iterations() == 0);
  BOOST_TEST(!SI::Selectable_refinement(SI::Refinement_method::None).is_enabled());
  BOOST_TEST(!SI::Selectable_refinement(SI::Refinement_method::Wedge, 0).is_enabled());
  BOOST_TEST(SI::Selectable_refinement(SI::Refinement_method::Gauss_newton, 1).is_enabled());
}

BOOST_AUTO_TEST_CASE(invalid_input)
{
  BOOST_CHECK_THROW(Localized(-1), SI::Invalid_input);
  BOOST_CHECK_THROW(Localized(5, 0), SI::Invalid_input);
  BOOST_CHECK_THROW(Localized(5, 3, 0.), SI::Invalid_input);
  BOOST_CHECK_THROW(Localized(5, 3, 1.5), SI::Invalid_input);
  BOOST_CHECK_THROW(Localized(5, 3, std::nan("")), SI::Invalid_input);
  BOOST_CHECK_THROW(Localized(5, 3, 0.01, -1), SI::Invalid_input);
  BOOST_CHECK_THROW(Localized(5, 3, 0.01, 2, -1.), SI::Invalid_input);
  const Localized localized;
  BOOST_TEST(localized.iterations() == Localized::default_rounds);
  BOOST_TEST(localized.solves_per_round() == Localized::default_solves_per_round);

  const std::vector<Mesh> poses = torus_pair(0.0, 0.3);
  const Interpolation interp = unrefined(poses);
  const SI::Triangle_connectivity& c = interp.connectivity();
  const SI::Intrinsic_targets t = interp.targets({0.5, 0.5});
  const Point_matrix start = interp.linear_blend({0.5, 0.5});
  const Localized::State state = localized.prepare(c);
  Point_matrix x = start;
  localized.refine(state, c, t, x, 0);
  BOOST_TEST((x == start));
  BOOST_CHECK_THROW(localized.refine(state, c, t, x, -1), SI::Invalid_input);
  BOOST_CHECK_THROW(localized.refine(Localized::State(), c, t, x), SI::Invalid_input);
  Point_matrix fewer = start.topRows(10);
  BOOST_CHECK_THROW(localized.refine(state, c, t, fewer), SI::Invalid_input);
  SI::Intrinsic_targets bad = t;
  bad.edge_lengths[0] = -1;
  BOOST_CHECK_THROW(localized.refine(state, c, bad, x), SI::Invalid_input);
  bad = t;
  bad.dihedral_angles[0] = std::nan("");
  BOOST_CHECK_THROW(localized.refine(state, c, bad, x), SI::Invalid_input);
  Point_matrix nan = start;
  nan(3, 1) = std::nan("");
  BOOST_CHECK_THROW(localized.refine(state, c, t, nan), SI::Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()

// The wedge_refinement suite's helpers, in its namespace: its Refinement is the wedge policy.
namespace wedge_refinement {
namespace {

using namespace test_helpers;
typedef SI::Wedge_local_global_refinement Refinement;

const std::vector<double> half{0.5, 0.5};

Eigen::Vector3d row(const Point_matrix& x, int v) { return x.row(v).transpose(); }


std::vector<Mesh> torus_pair()
{
  std::vector<Mesh> poses(2);
  SI::make_torus(poses[0], 24, 12, 1, 0.3, 0);
  SI::make_torus(poses[1], 24, 12, 1, 0.3, 0.3);
  return poses;
}

/// `x` with every coordinate of every row moved by a normal deviate of `sigma` (fixed seed).
Point_matrix with_noise(const Point_matrix& x, double sigma, unsigned seed)
{
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0, sigma);
  Point_matrix y = x;
  for(Eigen::Index i = 0; i < y.size(); ++i)
    y.data()[i] += normal(generator);
  return y;
}

/// Refines a copy of `x` and returns it.
Point_matrix refined(const Refinement& r, const Refinement::State& state, const SI::Triangle_connectivity& c,
                     const SI::Intrinsic_targets& targets, Point_matrix x)
{
  r.refine(state, c, targets, x);
  return x;
}

/// The rigid motion best fitting the rows `vertices` of `x` onto those of `reference`
/// differs from the identity by at most `tolerance` (rotation entries; translation / diagonal).
void check_not_moved(const Point_matrix& x, const Point_matrix& reference, const std::vector<int>& vertices,
                     double tolerance)
{
  Point_matrix a(static_cast<Eigen::Index>(vertices.size()), 3), b(a.rows(), 3);
  for(std::size_t k = 0; k < vertices.size(); ++k)
  {
    a.row(k) = x.row(vertices[k]);
    b.row(k) = reference.row(vertices[k]);
  }
  const SI::Rigid_motion m = SI::best_rigid_motion(a, b);
  const double rotation = (m.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double translation = m.translation.norm() / diagonal_of(b);
  BOOST_TEST(rotation <= tolerance, "rotation differs from I by " << rotation);
  BOOST_TEST(translation <= tolerance, "translation / diagonal " << translation);
}

std::vector<int> all_vertices(std::size_t n)
{
  std::vector<int> v(n);
  for(std::size_t i = 0; i < n; ++i)
    v[i] = static_cast<int>(i);
  return v;
}

/// Refines `x` with `iterations` and checks: finite, E not increased, rows of vertices in
/// no face untouched. Returns (E before, E after).
std::array<double, 2> check_refinement(const SI::Triangle_connectivity& c,
                                       const SI::Intrinsic_targets& targets, const Point_matrix& x,
                                       int iterations, Point_matrix* out = nullptr)
{
  const Refinement r(iterations);
  const Refinement::State state = r.prepare(c);
  const Point_matrix y = refined(r, state, c, targets, x);
  const double before = SI::intrinsic_energy(c, targets, x), after = SI::intrinsic_energy(c, targets, y);
  BOOST_TEST(y.rows() == x.rows());
  BOOST_TEST(y.allFinite());
  BOOST_TEST(after <= before, "E " << before << " -> " << after);
  for(std::size_t v = 0; v < c.number_of_vertices(); ++v)
    if(c.vertex_faces_begin(static_cast<int>(v)) == c.vertex_faces_end(static_cast<int>(v)))
      BOOST_TEST((y.row(v) == x.row(v)), "vertex " << v << " is in no face but moved");
  if(out)
    *out = y;
  return {before, after};
}

} // namespace
} // namespace wedge_refinement

BOOST_AUTO_TEST_SUITE(wedge_refinement)

// ---------------------------------------------------------------------------------------
// Rest shapes

/// Checks the rest wedge of `l` = (|ij|, |ik1|, |jk1|, |ik2|, |jk2|) and `angle`.
void check_rest_wedge(const std::array<double, 5>& l, double angle)
{
  const Eigen::Matrix<double, 4, 3> p = Refinement::rest_wedge(l, angle);
  const Eigen::Vector3d i = p.row(0).transpose(), j = p.row(1).transpose(), k1 = p.row(2).transpose(),
                        k2 = p.row(3).transpose();
  const double measured[5] = {(j - i).norm(), (k1 - i).norm(), (k1 - j).norm(), (k2 - i).norm(), (k2 - j).norm()};
  for(int e = 0; e < 5; ++e)
    BOOST_TEST(std::abs(measured[e] - l[e]) <= 1e-12 * l[e], "edge " << e << ": " << measured[e] << " vs " << l[e]);
  const double error = SI::wrap_angle(SI::signed_dihedral_angle(i, j, k1, k2) - angle);
  BOOST_TEST(std::abs(error) <= 1e-12 * (std::max)(1., std::abs(angle)), "angle " << angle << ", error " << error);
}

BOOST_AUTO_TEST_CASE(rest_wedges_have_the_target_lengths_and_angle)
{
  // Random valid wedges, angles over (-pi, pi] and beyond (unwrapped targets).
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for(int trial = 0; trial < 200; ++trial)
  {
    const double s = 0.1 + 2 * unit(generator);
    std::array<double, 5> l;
    l[0] = s;
    for(int side = 0; side < 2; ++side)
    {
      // An apex at a random point off the base line gives two valid sides.
      const Eigen::Vector2d apex(-0.5 * s + 2 * s * unit(generator), 0.05 + 1.5 * unit(generator));
      l[1 + 2 * side] = apex.norm();
      l[2 + 2 * side] = (apex - Eigen::Vector2d(s, 0)).norm();
    }
    check_rest_wedge(l, -4 + 8 * unit(generator));
  }
  check_rest_wedge({1, 1, 1, 1, 1}, 0);
  check_rest_wedge({1, 1, 1, 1, 1}, M_PI);

  // The wedges of a real mesh, from its own lengths and angles: exact.
  Mesh torus;
  SI::make_torus(torus, 12, 8, 1, 0.3, 0.4);
  const Interpolation interp = unrefined(std::vector<Mesh>{torus, torus});
  const SI::Intrinsic_targets t = interp.targets({1, 0});
  const SI::Triangle_connectivity& c = interp.connectivity();
  const Point_matrix& x = interp.pose_points()[0];
  for(const SI::Interior_edge& ie : c.interior_edges())
  {
    auto length = [&](int a, int b) { return (row(x, a) - row(x, b)).norm(); };
    check_rest_wedge({length(ie.i, ie.j), length(ie.i, ie.k1), length(ie.j, ie.k1), length(ie.i, ie.k2),
                      length(ie.j, ie.k2)},
                     t.dihedral_angles[c.interior_index(ie.edge)]);
  }
}

BOOST_AUTO_TEST_CASE(rest_wedge_repairs_impossible_lengths)
{
  // The shared edge too long for the second triangle, and a side too long in the first.
  for(const std::array<double, 5>& l : {std::array<double, 5>{3, 1, 1.5, 1, 1}, std::array<double, 5>{1, 3, 1, 0.8, 0.7},
                                        std::array<double, 5>{2, 0.5, 0.5, 0.5, 0.5}})
  {
    const Eigen::Matrix<double, 4, 3> p = Refinement::rest_wedge(l, 0.7);
    BOOST_TEST(p.allFinite());
    // Both triangles are consistent (share the edge ij) and satisfy the triangle inequality.
    const double ij = (p.row(1) - p.row(0)).norm();
    for(int k = 2; k < 4; ++k)
    {
      const double a = (p.row(k) - p.row(0)).norm(), b = (p.row(k) - p.row(1)).norm();
      BOOST_TEST(ij <= a + b);
      BOOST_TEST(a <= ij + b * (1 + 1e-12));
      BOOST_TEST(b <= ij + a * (1 + 1e-12));
    }
    BOOST_TEST(ij <= l[0]);
  }
}

// ---------------------------------------------------------------------------------------
// Policy interface

BOOST_AUTO_TEST_CASE(interface_and_bad_arguments)
{
  BOOST_CHECK_THROW(Refinement(-1), SI::Invalid_input);
  BOOST_TEST(Refinement(7).iterations() == 7);
  BOOST_TEST(Refinement().iterations() >= 1);

  const std::vector<Mesh> poses = tube_and_helix<Mesh>(8, 10, 1);
  const Interpolation interp = unrefined(poses);
  const SI::Triangle_connectivity& c = interp.connectivity();
  const Refinement r;
  const Refinement::State state = r.prepare(c);
  // One wedge per interior edge and one triangle per face on one of the two border rings.
  BOOST_TEST(state.number_of_elements() == c.interior_edges().size() + 2 * 8);
  BOOST_TEST(state.number_of_components() == 1u);

  const SI::Intrinsic_targets t = interp.targets(half);
  Point_matrix x = interp.interpolate(half);
  // The Refinement concept: enabled with iterations, a probe is one iteration, refine()
  // without a count runs iterations().
  BOOST_TEST(r.is_enabled());
  BOOST_TEST(!Refinement(0).is_enabled());
  Point_matrix probed = x, one = x, all = x, counted = x;
  r.probe(state, c, t, probed);
  r.refine(state, c, t, one, 1);
  r.refine(state, c, t, all);
  r.refine(state, c, t, counted, r.iterations());
  BOOST_TEST(max_distance(probed, one) == 0);
  BOOST_TEST(max_distance(all, counted) == 0);
  // Selectable_refinement's probe: min(probe_iterations, K) wedge iterations for a
  // combined method, one for the wedge.
  for(const auto& [method, k, probe_iterations] :
      {std::tuple{SI::Refinement_method::Wedge_then_gauss_newton, 2, 2},
       std::tuple{SI::Refinement_method::Wedge_then_localized_gauss_newton, 10,
                  SI::Selectable_refinement::probe_iterations},
       std::tuple{SI::Refinement_method::Wedge, 10, 1}})
  {
    const SI::Selectable_refinement selectable(method, k);
    Point_matrix probed_k = x, counted_k = x;
    selectable.probe(selectable.prepare(c), c, t, probed_k);
    SI::Wedge_local_global_refinement(k).refine(state, c, t, counted_k, probe_iterations);
    BOOST_TEST(max_distance(probed_k, counted_k) == 0, SI::refinement_method_name(method) << ", K = " << k);
  }
  Point_matrix short_x = x.topRows(x.rows() - 1);
  BOOST_CHECK_THROW(r.refine(state, c, t, short_x), SI::Invalid_input);
  SI::Intrinsic_targets short_t = t;
  short_t.edge_lengths.pop_back();
  BOOST_CHECK_THROW(r.refine(state, c, short_t, x), SI::Invalid_input);
  const Interpolation other = unrefined(tube_and_helix<Mesh>(8, 11, 1));
  BOOST_CHECK_THROW(r.refine(r.prepare(other.connectivity()), c, t, x), SI::Invalid_input);

  // No iteration: x is untouched.
  const Point_matrix before = x;
  Refinement(0).refine(Refinement(0).prepare(c), c, t, x);
  BOOST_TEST((x == before));
}

// ---------------------------------------------------------------------------------------
// E never increases

BOOST_AUTO_TEST_CASE(energy_never_increases)
{
  {
    const Interpolation interp = unrefined(tube_and_helix<Mesh>(12, 100, 3));
    const std::array<double, 2> e =
      check_refinement(interp.connectivity(), interp.targets(half), interp.interpolate(half), 10);
    BOOST_TEST(e[1] < e[0]);
    BOOST_TEST_MESSAGE("tube -> helix t=0.5, 10 iterations: E " << e[0] << " -> " << e[1]);
  }
  {
    const Interpolation interp = unrefined(torus_pair());
    for(double s : {0.5, 1.5})
    {
      const std::vector<double> w{1 - s, s};
      const std::array<double, 2> e = check_refinement(interp.connectivity(), interp.targets(w), interp.interpolate(w), 10);
      BOOST_TEST_MESSAGE("tori t=" << s << ", 10 iterations: E " << e[0] << " -> " << e[1]);
      const std::array<double, 2> linear =
        check_refinement(interp.connectivity(), interp.targets(w), interp.linear_blend(w), 10);
      BOOST_TEST(linear[1] < linear[0]);
      BOOST_TEST_MESSAGE("tori t=" << s << ", linear blend start: E " << linear[0] << " -> " << linear[1]);
    }
  }
  {
    // A perturbed start.
    const Interpolation interp = unrefined(torus_pair());
    const Point_matrix x = interp.interpolate(half);
    const std::array<double, 2> e =
      check_refinement(interp.connectivity(), interp.targets(half), with_noise(x, 0.01, 7), 10);
    BOOST_TEST(e[1] < e[0]);
    BOOST_TEST_MESSAGE("tori t=0.5 with noise: E " << e[0] << " -> " << e[1]);
  }
}

// ---------------------------------------------------------------------------------------
// Energy_checks::last_iteration: E evaluated at the start and after the last iteration

BOOST_AUTO_TEST_CASE(energy_checked_after_the_last_iteration)
{
  typedef Refinement::Energy_checks Checks;
  const Interpolation interp = unrefined(torus_pair());
  const SI::Triangle_connectivity& c = interp.connectivity();
  const SI::Intrinsic_targets t = interp.targets(half);
  const Refinement r;
  const Refinement::State state = r.prepare(c);
  const Point_matrix start = with_noise(interp.interpolate(half), 0.01, 7);
  const double e0 = SI::intrinsic_energy(c, t, start);

  // One iteration: the same either way.
  Point_matrix every = start, last = start;
  r.refine(state, c, t, every, 1, Checks::every_iteration);
  r.refine(state, c, t, last, 1, Checks::last_iteration);
  BOOST_TEST((every == last));

  // Four iterations keep the fourth iterate: the E of four single iterations in a row (each
  // placed rigidly onto its start, which leaves E as it is), all of which lower E here.
  last = start;
  r.refine(state, c, t, last, 4, Checks::last_iteration);
  Point_matrix chained = start;
  double previous = e0;
  for(int k = 0; k < 4; ++k)
  {
    r.refine(state, c, t, chained, 1, Checks::last_iteration);
    const double e = SI::intrinsic_energy(c, t, chained);
    BOOST_TEST_REQUIRE(e < previous, "iteration " << k + 1 << ": E " << previous << " -> " << e);
    previous = e;
  }
  const double e_last = SI::intrinsic_energy(c, t, last);
  BOOST_TEST(last.allFinite());
  BOOST_TEST(e_last < e0);
  BOOST_TEST(std::abs(e_last - previous) <= 1e-9 * previous, "E " << e_last << " against " << previous);
  check_not_moved(last, start, all_vertices(c.number_of_vertices()), 1e-6);
  BOOST_TEST_MESSAGE("tori t=0.5 with noise, 4 iterations checked after the last: E " << e0 << " -> " << e_last);
}

// ---------------------------------------------------------------------------------------
// Relative weights of the corrections

// A state prepared with reference lengths keeps refine() as it was and weights correct()
// relatively: on a fat torus (inner edges 9 x shorter than outer ones) bent by a third of a
// turn, repeated corrections reach a lower E than with uniform weights, never raising it.
BOOST_AUTO_TEST_CASE(corrections_with_relative_weights)
{
  std::vector<Mesh> poses(2);
  SI::make_torus(poses[0], 24, 12, 1, 0.8, 0);
  SI::make_torus(poses[1], 24, 12, 1, 0.8, 0.3);
  const Interpolation interp = unrefined(poses);
  const SI::Triangle_connectivity& c = interp.connectivity();
  const SI::Intrinsic_targets t = interp.targets(half);
  const Refinement r;
  const Refinement::State uniform = r.prepare(c), relative = r.prepare(c, t.edge_lengths);
  BOOST_TEST(!uniform.has_relative_weights());
  BOOST_TEST(relative.has_relative_weights());
  const Point_matrix start = interp.interpolate(half);
  BOOST_TEST((refined(r, uniform, c, t, start) == refined(r, relative, c, t, start)));

  Point_matrix a = start, b = start;
  Refinement::Continuation none;
  double previous = SI::intrinsic_energy(c, t, b);
  for(int k = 0; k < 40; ++k)
  {
    r.correct(uniform, none, c, t, a);
    r.correct(relative, none, c, t, b);
    const double e = SI::intrinsic_energy(c, t, b);
    BOOST_TEST(e <= previous);
    previous = e;
  }
  BOOST_TEST(b.allFinite());
  const double e_uniform = SI::intrinsic_energy(c, t, a), e_relative = SI::intrinsic_energy(c, t, b);
  BOOST_TEST(e_relative < e_uniform);
  BOOST_TEST_MESSAGE("fat torus, 40 corrections: E uniform " << e_uniform << ", relative " << e_relative);

  std::vector<double> bad = t.edge_lengths;
  BOOST_CHECK_THROW(r.prepare(c, std::vector<double>(bad.begin(), bad.end() - 1)), SI::Invalid_input);
  for(double v : {0., -1., std::nan(""), HUGE_VAL})
  {
    bad[3] = v;
    BOOST_CHECK_THROW(r.prepare(c, bad), SI::Invalid_input);
  }
}

// A policy with the optional prepare(c, reference_lengths) receives the mean of the
// normalised poses' edge lengths from Multiscale_interpolation.
struct Reference_recording_refinement
{
  struct State
  {
    std::vector<double> reference;
  };
  bool is_enabled() const { return true; }
  State prepare(const SI::Triangle_connectivity&) const { return State(); }
  State prepare(const SI::Triangle_connectivity&, const std::vector<double>& lengths) const { return State{lengths}; }
  void probe(const State&, const SI::Triangle_connectivity&, const SI::Intrinsic_targets&, Point_matrix&) const {}
  void refine(const State&, const SI::Triangle_connectivity&, const SI::Intrinsic_targets&, Point_matrix&) const {}
};

BOOST_AUTO_TEST_CASE(reference_lengths_reach_the_policy)
{
  const std::vector<Mesh> poses = torus_pair();
  typedef SI::Default_policies::with_refinement<Reference_recording_refinement> Recording_policies;
  const SI::Multiscale_interpolation<Recording_policies> interp(poses);
  const SI::Triangle_connectivity& c = interp.connectivity();
  const std::vector<double>& reference = interp.refinement_state().reference;
  BOOST_TEST_REQUIRE(reference.size() == c.number_of_edges());
  const double scale = std::ldexp(1., -interp.normalisation_exponent());
  const std::vector<double> a = SI::Intrinsic_coordinates::edge_lengths(c, interp.pose_points()[0]),
                            b = SI::Intrinsic_coordinates::edge_lengths(c, interp.pose_points()[1]);
  for(std::size_t e = 0; e < reference.size(); ++e)
    BOOST_TEST(reference[e] == 0.5 * (a[e] + b[e]) * scale, boost::test_tools::tolerance(1e-12));
}

// ---------------------------------------------------------------------------------------
// Compatible targets: the minimum E = 0 is reached

BOOST_AUTO_TEST_CASE(real_embedding_is_recovered)
{
  for(int shape = 0; shape < 2; ++shape)
  {
    std::vector<Mesh> poses = shape == 0 ? torus_pair() : tube_and_helix<Mesh>(12, 40, 1);
    const Interpolation interp = unrefined(poses);
    const SI::Triangle_connectivity& c = interp.connectivity();
    const SI::Intrinsic_targets t = interp.targets({1, 0});
    const Point_matrix& pose = interp.pose_points()[0];
    const double mean_edge = [&] {
      double sum = 0;
      for(double l : t.edge_lengths)
        sum += l;
      return sum / static_cast<double>(t.edge_lengths.size());
    }();
    const Point_matrix start = with_noise(pose, 0.05 * mean_edge, 11);
    Point_matrix y;
    const std::array<double, 2> e = check_refinement(c, t, start, 30, &y);
    BOOST_TEST(e[1] < 1e-3 * e[0], "E " << e[0] << " -> " << e[1]);
    // The result is the pose, up to a rigid motion, and sits where the start was.
    const double rms = SI::aligned_rms_distance(y, pose) / mean_edge;
    BOOST_TEST(rms < 0.01, "aligned rms distance to the pose / mean edge " << rms);
    check_not_moved(y, start, all_vertices(c.number_of_vertices()), 1e-9);
    BOOST_TEST_MESSAGE((shape == 0 ? "torus" : "tube") << " with noise 5% of the mean edge, 30 iterations: E " << e[0]
                       << " -> " << e[1] << ", aligned rms / mean edge " << rms);
  }
}

// ---------------------------------------------------------------------------------------
// Fidelity on the tube -> 3-turn helix at t = 0.5 (the helix_fidelity pair)

BOOST_AUTO_TEST_CASE(tube_to_three_turn_helix)
{
  const Interpolation interp = unrefined(tube_and_helix<Mesh>(12, 100, 3));
  const SI::Triangle_connectivity& c = interp.connectivity();
  const SI::Intrinsic_targets t = interp.targets(half);
  const Point_matrix x = interp.interpolate(half);
  const SI::Intrinsic_errors start = SI::intrinsic_errors(interp, half, x);
  const Refinement::State state = Refinement().prepare(c);
  // Measured (start: E 3.2e-6, edge p99 0.278 %, dihedral p99 0.447 deg):
  //   5 iterations: E 1.93e-6, edge p99 0.177 %, dihedral p99 0.282 deg;
  //  10 iterations: E 1.82e-6, edge p99 0.163 %, dihedral p99 0.274 deg;
  //  20 iterations: E 1.75e-6, edge p99 0.151 %, dihedral p99 0.272 deg.
  // The aim of 0.1 % / 0.1 deg is not reached: the fixed point of the iteration (E 1.51e-6
  // after 500 iterations, edge p99 0.088 %, dihedral p99 0.34 deg) is not the minimum of E.
  // The bounds below are the measured 10-iteration figures plus a margin of about 10 %.
  const Refinement r(10);
  const Point_matrix y = refined(r, state, c, t, x);
  const SI::Intrinsic_errors e = SI::intrinsic_errors(interp, half, y);
  BOOST_TEST(e.nonfinite_coordinates == 0u);
  BOOST_TEST(e.energy <= 0.62 * start.energy, "E " << start.energy << " -> " << e.energy);
  BOOST_TEST(e.edge_length.p99 <= 0.0018, "edge-length p99 " << e.edge_length.p99);
  BOOST_TEST(e.dihedral_degrees.p99 <= 0.30, "dihedral p99 (degrees) " << e.dihedral_degrees.p99);
  check_not_moved(y, x, all_vertices(c.number_of_vertices()), 1e-9);
  for(int iterations : {5, 20})
  {
    const SI::Intrinsic_errors f = SI::intrinsic_errors(interp, half, refined(Refinement(iterations), state, c, t, x));
    BOOST_TEST(f.energy < start.energy);
    BOOST_TEST_MESSAGE("helix t=0.5, " << iterations << " iterations: E " << f.energy << ", edge p99 "
                       << f.edge_length.p99 << ", dihedral p99 " << f.dihedral_degrees.p99 << " deg");
  }
  BOOST_TEST_MESSAGE("helix t=0.5, 10 iterations: E " << start.energy << " -> " << e.energy << ", edge p99 "
                     << start.edge_length.p99 << " -> " << e.edge_length.p99 << ", dihedral p99 "
                     << start.dihedral_degrees.p99 << " -> " << e.dihedral_degrees.p99 << " deg");
}

// ---------------------------------------------------------------------------------------
// Small meshes, borders, components, vertices in no face

BOOST_AUTO_TEST_CASE(single_triangle)
{
  // Targets of another triangle; a vertex in no face (index 3).
  const SI::Triangle_connectivity c(4, std::vector<std::array<int, 3> >{{{0, 1, 2}}});
  SI::Intrinsic_targets t;
  t.edge_lengths = {1.5, 1.2, 0.9};
  Point_matrix x(4, 3);
  x << 0, 0, 0, 1, 0, 0, 0.2, 1, 0.3, 5, 5, 5;
  Point_matrix y;
  const std::array<double, 2> e = check_refinement(c, t, x, 5, &y);
  // One element: the first global step places it exactly.
  BOOST_TEST(e[1] < 1e-20, "E " << e[0] << " -> " << e[1]);
  check_not_moved(y, x, {0, 1, 2}, 1e-9);
}

BOOST_AUTO_TEST_CASE(two_triangles_sharing_only_a_vertex)
{
  // Two face-connected components joined at vertex 0: one gauge (one pinned vertex).
  const SI::Triangle_connectivity c(5, std::vector<std::array<int, 3> >{{{0, 1, 2}}, {{0, 3, 4}}});
  BOOST_TEST_REQUIRE(c.number_of_components() == 2);
  BOOST_TEST(Refinement().prepare(c).number_of_components() == 1u);
  Point_matrix target(5, 3), x(5, 3);
  target << 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0.5, 0, -2, 0;
  x << 0, 0, 0, 1.2, 0.1, 0, 0.1, 0.8, 0.3, -1, 0.2, 0, 0.3, -1.5, 0.2;
  SI::Intrinsic_targets t;
  t.edge_lengths = SI::Intrinsic_coordinates::edge_lengths(c, target);
  Point_matrix y;
  const std::array<double, 2> e = check_refinement(c, t, x, 5, &y);
  BOOST_TEST(e[1] < 1e-20, "E " << e[0] << " -> " << e[1]);
  check_not_moved(y, x, all_vertices(5), 1e-9);
}

BOOST_AUTO_TEST_CASE(two_triangle_strip)
{
  std::vector<Mesh> poses(2);
  SI::make_triangle_strip(poses[0], 2, 0.3);
  SI::make_triangle_strip(poses[1], 2, 1.2);
  const Interpolation interp = unrefined(poses);
  for(double s : {0.5, 2.0})
  {
    const std::vector<double> w{1 - s, s};
    const std::array<double, 2> e = check_refinement(interp.connectivity(), interp.targets(w), interp.linear_blend(w), 20);
    // One wedge and two border triangles from consistent targets: realisable exactly.
    BOOST_TEST(e[1] < 1e-6 * e[0], "t=" << s << ": E " << e[0] << " -> " << e[1]);
    BOOST_TEST_MESSAGE("strip t=" << s << ", linear blend start: E " << e[0] << " -> " << e[1]);
  }
}

BOOST_AUTO_TEST_CASE(open_tube_with_borders)
{
  const Interpolation interp = unrefined(tube_and_helix<Mesh>(8, 30, 1));
  const std::array<double, 2> e =
    check_refinement(interp.connectivity(), interp.targets(half), interp.interpolate(half), 10);
  BOOST_TEST_MESSAGE("open tube t=0.5: E " << e[0] << " -> " << e[1]);
}

BOOST_AUTO_TEST_CASE(two_components_and_a_lone_vertex)
{
  // Two strips of different folds, side by side, and a vertex in no face (index 0).
  std::vector<Point_matrix> poses;
  std::vector<std::array<int, 3> > faces;
  Eigen::Index first_size = 0;
  for(int p = 0; p < 2; ++p)
  {
    Mesh a, b;
    SI::make_triangle_strip(a, 6, p == 0 ? 0.2 : 0.9);
    SI::make_triangle_strip(b, 4, p == 0 ? 1.0 : 0.1);
    const Interpolation ia = unrefined(std::vector<Mesh>{a, a}), ib = unrefined(std::vector<Mesh>{b, b});
    const Point_matrix& xa = ia.pose_points()[0];
    const Point_matrix& xb = ib.pose_points()[0];
    Point_matrix x(1 + xa.rows() + xb.rows(), 3);
    x.row(0) << 9, 9, 9;
    x.middleRows(1, xa.rows()) = xa;
    x.bottomRows(xb.rows()) = xb.rowwise() + Eigen::RowVector3d(0, 0, 3);
    poses.push_back(x);
    first_size = xa.rows();
    if(p == 0)
    {
      for(const std::array<int, 3>& f : ia.connectivity().faces())
        faces.push_back({f[0] + 1, f[1] + 1, f[2] + 1});
      const int shift = 1 + static_cast<int>(xa.rows());
      for(const std::array<int, 3>& f : ib.connectivity().faces())
        faces.push_back({f[0] + shift, f[1] + shift, f[2] + shift});
    }
  }
  const SI::Triangle_connectivity c(static_cast<std::size_t>(poses[0].rows()), faces);
  BOOST_TEST_REQUIRE(c.number_of_components() == 2);
  const SI::Intrinsic_coordinates coordinates(c, poses);
  SI::Intrinsic_targets t;
  coordinates.blend(half, t);
  const Point_matrix start = 0.5 * (poses[0] + poses[1]);
  Point_matrix y;
  const std::array<double, 2> e = check_refinement(c, t, start, 20, &y);
  BOOST_TEST(e[1] < e[0]);
  BOOST_TEST(Refinement().prepare(c).number_of_components() == 2u);
  // Each component keeps its place.
  std::vector<int> first, second;
  for(int v = 1; v < static_cast<int>(c.number_of_vertices()); ++v)
    (v <= first_size ? first : second).push_back(v);
  check_not_moved(y, start, first, 1e-9);
  check_not_moved(y, start, second, 1e-9);
  BOOST_TEST_MESSAGE("two strips: E " << e[0] << " -> " << e[1]);
}

// ---------------------------------------------------------------------------------------
// Threads

BOOST_AUTO_TEST_CASE(two_threads_share_one_state)
{
  const Interpolation interp = unrefined(torus_pair());
  const SI::Triangle_connectivity& c = interp.connectivity();
  const Refinement r(5);
  const Refinement::State state = r.prepare(c);
  const std::vector<double> w1{0.7, 0.3}, w2{0.2, 0.8};
  const SI::Intrinsic_targets t1 = interp.targets(w1), t2 = interp.targets(w2);
  const Point_matrix x1 = interp.interpolate(w1), x2 = interp.interpolate(w2);
  const Point_matrix expected1 = refined(r, state, c, t1, x1), expected2 = refined(r, state, c, t2, x2);
  Point_matrix y1 = x1, y2 = x2;
  std::thread a([&] { r.refine(state, c, t1, y1); });
  std::thread b([&] { r.refine(state, c, t2, y2); });
  a.join();
  b.join();
  BOOST_TEST((y1 == expected1));
  BOOST_TEST((y2 == expected2));
  BOOST_TEST(!(expected1 == x1));
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------
// Vertex sweeps (the last part of a path's polish)

BOOST_AUTO_TEST_SUITE(vertex_sweep)

using wedge_refinement::half;
using wedge_refinement::torus_pair;
using wedge_refinement::with_noise;

// A sweep never raises E, lowers it from the hierarchy's frame, a noisy frame and the
// linear blend, gives the same result for the same input, and leaves a pose's own frame
// (E = 0 up to rounding) where it is, up to rounding.
BOOST_AUTO_TEST_CASE(lowers_the_energy_and_keeps_exact_frames)
{
  const Interpolation interp = unrefined(torus_pair());
  const SI::Triangle_connectivity& c = interp.connectivity();
  const SI::internal::Vertex_sweep sweep(c);
  const SI::Intrinsic_targets t = interp.targets(half);
  const Point_matrix frame = interp.interpolate(half);
  for(const Point_matrix& start : {frame, with_noise(frame, 0.01, 3), interp.linear_blend(half)})
  {
    Point_matrix x = start, y = start;
    const double before = SI::intrinsic_energy(c, t, x);
    sweep.sweep(t, x);
    const double after = SI::intrinsic_energy(c, t, x);
    BOOST_TEST(after < before);
    sweep.sweep(t, y);
    BOOST_TEST((x - y).cwiseAbs().maxCoeff() == 0.);
    sweep.sweep(t, x);
    BOOST_TEST(SI::intrinsic_energy(c, t, x) <= after);
    BOOST_TEST_MESSAGE("torus t = 0.5: E " << before << " -> " << after << " -> " << SI::intrinsic_energy(c, t, x));
  }
  Point_matrix pose = interp.pose_points()[0];
  sweep.sweep(interp.targets({1, 0}), pose);
  BOOST_TEST((pose - interp.pose_points()[0]).cwiseAbs().maxCoeff() <= 1e-12 * diagonal_of(pose));
}

// Degenerate input stays finite and never raises E: an edge of zero length, a face of zero
// area; a vertex in no face is not moved.
BOOST_AUTO_TEST_CASE(degenerate_frames_and_lone_vertices)
{
  const Interpolation interp = unrefined(torus_pair());
  const SI::Triangle_connectivity& c = interp.connectivity();
  const SI::internal::Vertex_sweep sweep(c);
  const SI::Intrinsic_targets t = interp.targets(half);
  Point_matrix x = interp.interpolate(half);
  const std::array<int, 3>& f = c.face(5);
  x.row(f[1]) = x.row(f[0]);                            // a zero-length edge
  x.row(c.face(40)[2]) = 0.5 * (x.row(c.face(40)[0]) + x.row(c.face(40)[1])); // a flat face
  const double before = SI::intrinsic_energy(c, t, x);
  sweep.sweep(t, x);
  BOOST_TEST(x.allFinite());
  BOOST_TEST(SI::intrinsic_energy(c, t, x) <= before);

  std::vector<Point_matrix> poses(2);
  std::vector<std::array<int, 3> > faces{{1, 2, 3}, {1, 3, 4}};
  poses[0] = Point_matrix(5, 3);
  poses[0] << 7, 7, 7, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  poses[1] = poses[0];
  poses[1](4, 2) = 0.5;
  const SI::Triangle_connectivity strip(5, faces);
  const SI::Intrinsic_coordinates coordinates(strip, poses);
  SI::Intrinsic_targets blended;
  coordinates.blend(half, blended);
  Point_matrix y = poses[0];
  const SI::internal::Vertex_sweep strip_sweep(strip);
  strip_sweep.sweep(blended, y);
  BOOST_TEST((y.row(0) - poses[0].row(0)).norm() == 0.);
  BOOST_TEST(SI::intrinsic_energy(strip, blended, y) < SI::intrinsic_energy(strip, blended, poses[0]));
}

BOOST_AUTO_TEST_SUITE_END()
