// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Shape space (paper sections 3.2 end, 3.4, 3.5): extrapolation and its repair rule,
// constrained interpolation by per-edge length scales, and pose weights from a control
// polygon. Every mesh is generated.

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"

#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Shape_space/Control_polygon.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <boost/property_map/function_property_map.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace SI = Shape_interpolation;
namespace SIP = Shape_interpolation::parameters;
using test_helpers::diagonal_of;
using test_helpers::Mesh;
using test_helpers::Point_matrix;

namespace {

typedef SI::Multiscale_interpolation<Mesh> Interpolation;

// Shortest edge of `x` relative to the bounding-box diagonal.
double shortest_relative_edge(const Interpolation& interp, const Point_matrix& x)
{
  const std::vector<double> l = SI::Intrinsic_coordinates::edge_lengths(interp.connectivity(), x);
  return *std::min_element(l.begin(), l.end()) / diagonal_of(x);
}

// Checks an extrapolated frame: finite, every edge positive, errors within the bounds (99 %
// of the edges and the worst edge, 99 % of the dihedral angles).
void check_extrapolated(const Interpolation& interp, double t, double edge_p99, double edge_max, double dihedral_p99)
{
  const std::vector<double> w{1 - t, t};
  const Point_matrix x = interp.interpolate(w);
  BOOST_TEST_REQUIRE(x.allFinite());
  BOOST_TEST(shortest_relative_edge(interp, x) > 1e-4, "t = " << t);
  const SI::Intrinsic_errors e = SI::intrinsic_errors(interp, w, x);
  BOOST_TEST_MESSAGE("t = " << t << ": edge p99 " << 100 * e.edge_length.p99 << " %, max "
                            << 100 * e.edge_length.max << " %, dihedral p99 " << e.dihedral_degrees.p99
                            << " deg, max " << e.dihedral_degrees.max << " deg, E " << e.energy);
  BOOST_TEST(e.edge_length.p99 <= edge_p99, "t = " << t << ": edge p99 " << e.edge_length.p99);
  BOOST_TEST(e.edge_length.max <= edge_max, "t = " << t << ": worst edge " << e.edge_length.max);
  BOOST_TEST(e.dihedral_degrees.p99 <= dihedral_p99, "t = " << t << ": dihedral p99 " << e.dihedral_degrees.p99);
}

} // namespace

// =======================================================================================
BOOST_AUTO_TEST_SUITE(extrapolation)

// The tube wound into a 3-turn helix, extrapolated backwards (1.5 turns the other way)
// and forwards (4.5 and 6 turns). Bounds: edge p99 0.5 %, worst edge 0.75 % and dihedral
// p99 1 degree at t = -0.5 and 1.5; at t = 2 the blended targets are far from any
// embedding (6 turns of the same radius do not fit the tube's length), 1.5 %, 2 % and 3
// degrees.
BOOST_AUTO_TEST_CASE(tube_to_helix_extrapolated)
{
  const Interpolation interp(test_helpers::tube_and_helix<Mesh>(12, 100, 3));
  check_extrapolated(interp, -0.5, 0.005, 0.0075, 1.0);
  check_extrapolated(interp, 1.5, 0.005, 0.0075, 1.0);
  check_extrapolated(interp, 2.0, 0.015, 0.02, 3.0);
}

// Near-identical poses (Fig. 10): a tube and the same tube wound a quarter turn, taken to
// t = 2, 3, 4 (half a turn to a whole turn). Bounds: edge p99 and worst edge 0.1 %,
// dihedral p99 0.25 degrees.
BOOST_AUTO_TEST_CASE(near_identical_poses_extrapolated_far)
{
  const Interpolation interp(test_helpers::tube_and_helix<Mesh>(12, 100, 0.25));
  for(double t : {2., 3., 4.})
    check_extrapolated(interp, t, 0.001, 0.001, 0.25);
}

// The repair rule of Intrinsic_coordinates: lengths floored, angles clamped beyond pi and
// beyond the poses, and the poses' own values kept.
BOOST_AUTO_TEST_CASE(repair_rule)
{
  // Two triangles folded about their shared edge (0, 1): by 170 degrees in pose 1 and by
  // -170 (unwrapped: 190) in pose 2; pose 2's apex 3 is also much farther out.
  auto wedge = [](double fold_degrees, double apex) {
    Point_matrix x(4, 3);
    const double a = fold_degrees * M_PI / 180;
    x << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -apex * std::cos(a), -apex * std::sin(a);
    return x;
  };
  const SI::Triangle_connectivity c(4, {{0, 1, 2}, {1, 0, 3}});
  const SI::Intrinsic_coordinates ic(c, {wedge(170, 1), wedge(-170, 3)});
  BOOST_TEST_REQUIRE(c.interior_edges().size() == 1u);
  const double angle0 = ic.pose_angles(0)[0], angle1 = ic.pose_angles(1)[0];
  BOOST_TEST(std::abs(angle1 - angle0) < 0.5); // unwrapped: 20 degrees apart, not 340

  SI::Intrinsic_targets t;
  ic.blend({0, 1}, t); // the pose's own angle, beyond pi, is kept
  BOOST_TEST(t.dihedral_angles[0] == angle1);
  ic.blend({0.5, 0.5}, t);
  BOOST_TEST(std::abs(t.dihedral_angles[0] - 0.5 * (angle0 + angle1)) < 1e-12);
  ic.blend({-1, 2}, t); // beyond pi and beyond pose 2: clamped to the farther of the two
  BOOST_TEST(t.dihedral_angles[0] == std::max(M_PI, angle1));
  ic.blend({2, -1}, t); // towards pose 1 side: 150 degrees, inside (-pi, pi], kept
  BOOST_TEST(std::abs(t.dihedral_angles[0] - (2 * angle0 - angle1)) < 1e-12);

  // Edge (1, 3) has length ~1.1 in pose 1 and ~3.04 in pose 2: t = -1 blends it negative.
  ic.blend({2, -1}, t);
  for(std::size_t e = 0; e < c.number_of_edges(); ++e)
  {
    const double largest = std::max(ic.pose_lengths(0)[e], ic.pose_lengths(1)[e]);
    BOOST_TEST(t.edge_lengths[e] >= SI::Intrinsic_coordinates::length_floor * largest);
  }

  // Lengths that break the triangle inequality are repaired where a triangle is built.
  const std::array<double, 3> r = SI::Intrinsic_coordinates::repaired_triangle({5, 1, 1});
  BOOST_TEST(r[0] < r[1] + r[2]);
  BOOST_TEST(r[1] == 1.);
  BOOST_TEST(r[2] == 1.);
  // A valid sliver (height 1e-7 of its longest edge) is left as it is, and a repaired
  // triangle with a short side stays a triangle (its longest side not below the second).
  const std::array<double, 3> sliver{1e-7, 1, std::sqrt(1 + 1e-14)};
  BOOST_TEST((SI::Intrinsic_coordinates::repaired_triangle(sliver) == sliver));
  const std::array<double, 3> q = SI::Intrinsic_coordinates::repaired_triangle({1e-3, 1, 2});
  BOOST_TEST((q[2] < q[0] + q[1] && q[2] >= q[1] && q[1] < q[0] + q[2]));
}

// Extreme extrapolation of a pair whose blend breaks triangles and folds wedges past
// 180 degrees: every frame stays finite with positive edges, and t = 0, 1 still
// reproduce the poses.
BOOST_AUTO_TEST_CASE(extreme_extrapolation_stays_finite)
{
  std::vector<Mesh> poses(2);
  SI::make_triangle_strip(poses[0], 12, 0.0);
  SI::make_triangle_strip(poses[1], 12, 0.5);
  for(Mesh::Vertex_index v : vertices(poses[1])) // stretch pose 2 unevenly
    poses[1].point(v) = test_helpers::K::Point_3(poses[1].point(v).x() * (1 + 0.2 * (v.idx() % 3)),
                                                 poses[1].point(v).y(), poses[1].point(v).z());
  for(SI::Refinement_method method :
      {SI::Refinement_method::None, SI::Refinement_method::Wedge, SI::Refinement_method::Wedge_then_gauss_newton})
  {
    const Interpolation interp(poses, SIP::refinement(method));
    for(double t : {-20., -6., -2., 3., 7., 25.})
    {
      const Point_matrix x = interp.interpolate({1 - t, t});
      BOOST_TEST_REQUIRE(x.allFinite(), "t = " << t);
      BOOST_TEST(shortest_relative_edge(interp, x) > 0, "t = " << t);
    }
    for(int p = 0; p < 2; ++p)
    {
      const Point_matrix x = interp.interpolate({p == 0 ? 1. : 0., p == 0 ? 0. : 1.});
      BOOST_TEST(test_helpers::max_distance(x, interp.pose_points()[p]) <= 1e-9 * diagonal_of(x));
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(edge_length_scale)

// Fig. 12 on a tube: the vertices within a radius of the tube's start get the factor
// 1 + t on their edges. The scaled region's edges grow by the factor within 2 %, the
// others keep the errors of the unscaled frame.
BOOST_AUTO_TEST_CASE(scaled_region_grows_by_the_factor)
{
  const std::vector<Mesh> poses = test_helpers::tube_and_helix<Mesh>(12, 100, 0.5);
  const Interpolation interp(poses);
  const Mesh& mesh = poses[0];
  const test_helpers::K::Point_3 centre(0, 0, 0);
  auto in_region = [&](Mesh::Vertex_index v) { return CGAL::squared_distance(mesh.point(v), centre) < 2.0 * 2.0; };

  for(double t : {0.25, 0.5, 1.0})
  {
    const double factor = 1 + t;
    auto scale = [&](Mesh::Edge_index e) {
      return in_region(source(e, mesh)) && in_region(target(e, mesh)) ? factor : 1.;
    };
    const auto map = boost::make_function_property_map<Mesh::Edge_index, double>(scale);
    const std::vector<double> w{1 - t, t};
    const std::vector<double> scales = interp.edge_length_scales(mesh, map);
    const Point_matrix x = interp.interpolate_scaled(w, scales);
    BOOST_TEST_REQUIRE(x.allFinite());

    // Through the named parameter into a mesh: the same frame.
    Mesh out = mesh;
    interp.interpolate(w, out, SIP::edge_length_scale(map));
    double largest = 0;
    for(Mesh::Vertex_index v : vertices(out))
      largest = std::max(largest, std::sqrt(CGAL::squared_distance(out.point(v),
                                                                    test_helpers::K::Point_3(x(v.idx(), 0), x(v.idx(), 1), x(v.idx(), 2)))));
    BOOST_TEST(largest == 0.);

    // Region edges (away from the region's border) against factor x the blended length;
    // the rest against the blended length, as in the unscaled frame.
    const SI::Intrinsic_targets blended = interp.targets(w);
    const std::vector<double> l = SI::Intrinsic_coordinates::edge_lengths(interp.connectivity(), x);
    const Point_matrix unscaled = interp.interpolate(w);
    const std::vector<double> l0 = SI::Intrinsic_coordinates::edge_lengths(interp.connectivity(), unscaled);
    std::vector<double> region_error, rest_error, unscaled_error;
    for(std::size_t e = 0; e < l.size(); ++e)
    {
      const std::array<int, 2>& ij = interp.connectivity().edge(static_cast<int>(e));
      auto distance = [&](int v) { return std::sqrt(CGAL::squared_distance(mesh.point(Mesh::Vertex_index(v)), centre)); };
      const double near = std::min(distance(ij[0]), distance(ij[1])), far = std::max(distance(ij[0]), distance(ij[1]));
      unscaled_error.push_back(std::abs(l0[e] / blended.edge_lengths[e] - 1));
      if(far < 1.5)
        region_error.push_back(std::abs(l[e] / (factor * blended.edge_lengths[e]) - 1));
      else if(near > 2.5)
        rest_error.push_back(std::abs(l[e] / blended.edge_lengths[e] - 1));
    }
    const double region_max = SI::error_quantiles(region_error).max;
    const double rest_p99 = SI::error_quantiles(rest_error).p99, unscaled_p99 = SI::error_quantiles(unscaled_error).p99;
    BOOST_TEST_MESSAGE("t = " << t << ": " << region_error.size() << " region edges, max error "
                              << 100 * region_max << " %; rest p99 " << 100 * rest_p99 << " % (unscaled frame "
                              << 100 * unscaled_p99 << " %)");
    BOOST_TEST(region_max <= 0.02, "t = " << t);
    BOOST_TEST(rest_p99 <= std::max(2 * unscaled_p99, 0.005), "t = " << t);
  }
}

BOOST_AUTO_TEST_CASE(unit_scales_change_nothing)
{
  const std::vector<Mesh> poses = test_helpers::tube_and_helix<Mesh>(8, 30, 0.5);
  const Interpolation interp(poses);
  const std::vector<double> w{0.4, 0.6};
  const std::vector<double> ones(interp.connectivity().number_of_edges(), 1.);
  BOOST_TEST(test_helpers::max_distance(interp.interpolate_scaled(w, ones), interp.interpolate(w)) == 0.);
}

BOOST_AUTO_TEST_CASE(bad_scales_throw)
{
  const std::vector<Mesh> poses = test_helpers::tube_and_helix<Mesh>(8, 30, 0.5);
  const Interpolation interp(poses);
  const std::size_t ne = interp.connectivity().number_of_edges();
  const std::vector<double> w{0.5, 0.5};
  BOOST_CHECK_THROW(interp.interpolate_scaled(w, std::vector<double>(ne - 1, 1.)), SI::Invalid_input);
  // Outside the supported range [1e-6, 1e6] too: 1e-300 would underflow the blended lengths.
  for(double bad : {0., -1., std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1e-300,
                    9e-7, 2e6})
  {
    std::vector<double> s(ne, 1.);
    s[ne / 2] = bad;
    BOOST_CHECK_THROW(interp.interpolate_scaled(w, s), SI::Invalid_input);
    BOOST_CHECK_THROW(interp.targets(w, s), SI::Invalid_input);
  }
  // A scale map on a mesh with other faces.
  Mesh other;
  SI::make_triangle_strip(other, 4);
  const auto one = boost::make_function_property_map<Mesh::Edge_index, double>([](Mesh::Edge_index) { return 1.; });
  BOOST_CHECK_THROW(interp.edge_length_scales(other, one), SI::Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(control_polygon)

typedef SI::Control_polygon<> Polygon;
typedef Polygon::Point_2 Point_2;

BOOST_AUTO_TEST_CASE(mean_value_weights)
{
  const Polygon square({Point_2(0, 0), Point_2(1, 0), Point_2(1, 1), Point_2(0, 1)});
  BOOST_TEST(square.number_of_poses() == 4u);
  for(std::size_t i = 0; i < 4; ++i) // a corner is its pose
  {
    const std::vector<double> w = square.weights(square.corners()[i]);
    for(std::size_t j = 0; j < 4; ++j)
      BOOST_TEST(std::abs(w[j] - (i == j ? 1. : 0.)) < 1e-12);
  }
  const std::vector<double> centre = square.weights(Point_2(0.5, 0.5));
  for(double c : centre)
    BOOST_TEST(std::abs(c - 0.25) < 1e-12);
  const std::vector<double> side = square.weights(Point_2(0.25, 0)); // linear along a side
  BOOST_TEST(std::abs(side[0] - 0.75) < 1e-12);
  BOOST_TEST(std::abs(side[1] - 0.25) < 1e-12);
  BOOST_TEST(std::abs(side[2]) < 1e-12);
  BOOST_TEST(std::abs(side[3]) < 1e-12);

  // Everywhere: sum 1 and linear precision (the weights reproduce the query point);
  // inside the convex polygon they lie in [0, 1].
  const Polygon pentagon({Point_2(0, 0), Point_2(2, 0), Point_2(2.5, 1.5), Point_2(1, 2.5), Point_2(-0.5, 1.5)});
  for(double x = -1; x <= 3; x += 0.37)
    for(double y = -1; y <= 3; y += 0.41)
    {
      const Point_2 q(x, y);
      const std::vector<double> w = pentagon.weights(q);
      double sum = 0, px = 0, py = 0;
      for(std::size_t i = 0; i < w.size(); ++i)
      {
        sum += w[i];
        px += w[i] * pentagon.corners()[i].x();
        py += w[i] * pentagon.corners()[i].y();
        if(pentagon.contains(q))
          BOOST_TEST((w[i] >= -1e-12 && w[i] <= 1 + 1e-12));
      }
      BOOST_TEST(std::abs(sum - 1) < 1e-9);
      BOOST_TEST(std::abs(px - x) < 1e-9);
      BOOST_TEST(std::abs(py - y) < 1e-9);
    }
  BOOST_TEST(pentagon.contains(Point_2(1, 1)));
  BOOST_TEST(!pentagon.contains(Point_2(3, 3)));
}

BOOST_AUTO_TEST_CASE(exact_kernel_traits)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
  const SI::Control_polygon<Epick> triangle({Epick::Point_2(0, 0), Epick::Point_2(3, 0), Epick::Point_2(0, 3)});
  const std::vector<double> w = triangle.weights(Epick::Point_2(1, 1)); // barycentric in a triangle
  for(double c : w)
    BOOST_TEST(std::abs(c - 1. / 3) < 1e-12);
}

BOOST_AUTO_TEST_CASE(bad_polygons_throw)
{
  BOOST_CHECK_THROW(Polygon({Point_2(0, 0), Point_2(1, 0)}), SI::Invalid_input);
  BOOST_CHECK_THROW(Polygon({Point_2(0, 0), Point_2(1, 1), Point_2(1, 0), Point_2(0, 1)}), SI::Invalid_input); // bow tie
  BOOST_CHECK_THROW(Polygon({Point_2(0, 0), Point_2(1, 0), Point_2(1, 0), Point_2(0, 1)}), SI::Invalid_input);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(Polygon({Point_2(0, 0), Point_2(1, 0), Point_2(nan, 1)}), SI::Invalid_input);
  const Polygon square({Point_2(0, 0), Point_2(1, 0), Point_2(1, 1), Point_2(0, 1)});
  BOOST_CHECK_THROW(square.weights(Point_2(nan, 0)), SI::Invalid_input);
}

// Three poses at the corners of a triangle: the corners give back the poses, the
// centroid gives the frame of weights (1/3, 1/3, 1/3).
BOOST_AUTO_TEST_CASE(shape_space_of_three_poses)
{
  std::vector<Mesh> poses = test_helpers::tube_and_helix<Mesh>(8, 30, 0.5);
  poses.push_back(test_helpers::tube_and_helix<Mesh>(8, 30, 1)[1]);
  const Interpolation interp(poses);
  const Polygon triangle({Point_2(0, 0), Point_2(1, 0), Point_2(0.5, 0.8)});
  for(std::size_t p = 0; p < 3; ++p)
  {
    const Point_matrix x = interp.interpolate(triangle.weights(triangle.corners()[p]));
    BOOST_TEST(test_helpers::max_distance(x, interp.pose_points()[p]) <= 1e-9 * diagonal_of(x));
  }
  const Point_matrix centroid = interp.interpolate(triangle.weights(Point_2(0.5, 0.8 / 3)));
  const Point_matrix thirds = interp.interpolate({1. / 3, 1. / 3, 1. / 3});
  BOOST_TEST(test_helpers::max_distance(centroid, thirds) <= 1e-6 * diagonal_of(thirds));
}

BOOST_AUTO_TEST_SUITE_END()
