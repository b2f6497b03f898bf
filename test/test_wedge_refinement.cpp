// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// The wedge_refinement suite: Wedge_local_global_refinement (Refinement/Wedge_local_global.h).
// Every mesh is built in memory with Generators.h or as an index list.

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"

#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Refinement/Selectable_refinement.h>
#include <Shape_interpolation/Refinement/Wedge_local_global.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <random>
#include <thread>
#include <tuple>
#include <vector>

namespace SI = Shape_interpolation;
namespace SIP = Shape_interpolation::parameters;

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
  const SI::Multiscale_interpolation<Mesh, CGAL::Default, CGAL::Default, CGAL::Default, CGAL::Default,
                                     Reference_recording_refinement>
    interp(poses);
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
