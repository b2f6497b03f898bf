// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Shape space (Shape_space/; paper sections 3.2 end, 3.4, 3.5): extrapolation and its
// repair rule, constrained interpolation by per-edge length scales, pose weights from a
// control polygon, key-frame paths (Key_frame_path.h: linear and Catmull-Rom paths, the
// key-file parser), coherent paths (Interpolation_path.h), the cursor
// (Interpolation_cursor.h) and cancellation (Cancellation.h). Every mesh is generated.

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Shape_space/Control_polygon.h>
#include <Shape_interpolation/Shape_space/Interpolation_cursor.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>
#include <Shape_interpolation/Shape_space/Key_frame_path.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <boost/property_map/function_property_map.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace SI = Shape_interpolation;
namespace SIP = Shape_interpolation::parameters;
namespace fs = std::filesystem;
using test_helpers::diagonal_of;
using test_helpers::Mesh;
using test_helpers::Point_matrix;

namespace {

typedef SI::Multiscale_interpolation<> Interpolation;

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
    const Interpolation interp(poses, SIP::refinement_policy(SI::Selectable_refinement(method)));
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

namespace {

using test_helpers::key;

// A file name in the temporary folder unique to this process.
std::string temporary_path(const std::string& name)
{
  return (fs::temp_directory_path() / ("shape_interpolation_" + std::to_string(::getpid()) + "_" + name)).string();
}

// Four keys of three weights at non-uniform times.
std::vector<SI::Key_frame> four_keys()
{
  return {key(0, {1, 0, 0}), key(0.5, {0.2, 0.8, 0}), key(2, {0, 0.3, 0.7}), key(2.25, {0.5, -0.25, 0.75})};
}

double sum(const std::vector<double>& w)
{
  double s = 0;
  for(double x : w)
    s += x;
  return s;
}

std::vector<SI::Key_frame> parse(const std::string& text)
{
  std::istringstream in(text);
  return SI::parse_key_frames(in, "test.keys");
}

// The message of the Invalid_input thrown by parsing `text` (empty if none is thrown).
std::string parse_error(const std::string& text)
{
  try
  {
    parse(text);
  }
  catch(const SI::Invalid_input& e)
  {
    return e.what();
  }
  return std::string();
}

bool throws_invalid_input(const std::vector<SI::Key_frame>& keys)
{
  try
  {
    SI::Key_frame_path path(keys);
  }
  catch(const SI::Invalid_input&)
  {
    return true;
  }
  return false;
}

} // namespace

BOOST_AUTO_TEST_SUITE(key_frames)

BOOST_AUTO_TEST_CASE(both_modes_reproduce_the_keys)
{
  for(SI::Key_interpolation mode : {SI::Key_interpolation::Linear, SI::Key_interpolation::Catmull_rom})
  {
    const SI::Key_frame_path path(four_keys(), mode);
    BOOST_TEST(path.number_of_keys() == 4u);
    BOOST_TEST(path.number_of_weights() == 3u);
    BOOST_TEST(path.first_time() == 0.);
    BOOST_TEST(path.last_time() == 2.25);
    for(const SI::Key_frame& k : four_keys())
    {
      const std::vector<double> w = path.weights_at(k.time);
      BOOST_TEST(w == k.weights, boost::test_tools::per_element());
    }
  }
}

BOOST_AUTO_TEST_CASE(weights_sum_to_one_everywhere)
{
  for(SI::Key_interpolation mode : {SI::Key_interpolation::Linear, SI::Key_interpolation::Catmull_rom})
  {
    const SI::Key_frame_path path(four_keys(), mode);
    for(int i = 0; i <= 1000; ++i)
    {
      const double t = -0.5 + 3.25 * i / 1000.0;
      const std::vector<double> w = path.weights_at(t);
      BOOST_TEST(w.size() == 3u);
      BOOST_TEST(std::abs(sum(w) - 1) < 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(linear_values_between_keys)
{
  const SI::Key_frame_path path({key(0, {1, 0}), key(2, {0, 1}), key(3, {0.5, 0.5})}, SI::Key_interpolation::Linear);
  BOOST_TEST((path.interpolation() == SI::Key_interpolation::Linear));
  std::vector<double> w = path.weights_at(0.5);
  BOOST_TEST(w[0] == 0.75, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(w[1] == 0.25, boost::test_tools::tolerance(1e-15));
  w = path.weights_at(2.5); // midpoint of the second segment
  BOOST_TEST(w[0] == 0.25, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(w[1] == 0.75, boost::test_tools::tolerance(1e-15));
}

// Keys (0: 1,0), (1: 0,1), (2: 1,0): tangents of the second weight 1, 0, -1; at t = 0.5
// h00 = h01 = 0.5, h10 = 0.125, h11 = -0.125, so w = 0.125 + 0.5 = 0.625.
BOOST_AUTO_TEST_CASE(catmull_rom_known_value)
{
  const SI::Key_frame_path path({key(0, {1, 0}), key(1, {0, 1}), key(2, {1, 0})});
  BOOST_TEST((path.interpolation() == SI::Key_interpolation::Catmull_rom));
  const std::vector<double> w = path.weights_at(0.5);
  BOOST_TEST(w[1] == 0.625, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(w[0] == 0.375, boost::test_tools::tolerance(1e-15));
  // Symmetric about t = 1.
  BOOST_TEST(path.weights_at(1.5)[1] == 0.625, boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(catmull_rom_on_collinear_keys_is_linear)
{
  // Weights linear in t at non-uniform key times: w(t) = (1 - t/4, t/4 - 0.5, 0.5).
  std::vector<SI::Key_frame> keys;
  for(double t : {0.0, 1.0, 1.25, 3.0, 4.0})
    keys.push_back(key(t, {1 - t / 4, t / 4 - 0.5, 0.5}));
  const SI::Key_frame_path cubic(keys, SI::Key_interpolation::Catmull_rom);
  const SI::Key_frame_path linear(keys, SI::Key_interpolation::Linear);
  for(int i = 0; i <= 400; ++i)
  {
    const double t = 4.0 * i / 400;
    const std::vector<double> a = cubic.weights_at(t), b = linear.weights_at(t);
    for(int j = 0; j < 3; ++j)
      BOOST_TEST(std::abs(a[j] - b[j]) < 1e-14);
    BOOST_TEST(std::abs(b[0] - (1 - t / 4)) < 1e-14);
  }
  // Two keys: Catmull-Rom is linear too.
  const SI::Key_frame_path two({key(1, {1, 0}), key(3, {0, 1})});
  BOOST_TEST(two.weights_at(1.5)[1] == 0.25, boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(times_are_clamped)
{
  for(SI::Key_interpolation mode : {SI::Key_interpolation::Linear, SI::Key_interpolation::Catmull_rom})
  {
    const SI::Key_frame_path path(four_keys(), mode);
    BOOST_TEST(path.weights_at(-10) == four_keys().front().weights, boost::test_tools::per_element());
    BOOST_TEST(path.weights_at(1e300) == four_keys().back().weights, boost::test_tools::per_element());
    BOOST_CHECK_THROW(path.weights_at(std::numeric_limits<double>::quiet_NaN()), SI::Invalid_input);
    BOOST_CHECK_THROW(path.weights_at(std::numeric_limits<double>::infinity()), SI::Invalid_input);
  }
  const SI::Key_frame_path constant({key(5, {0.25, 0.75})});
  BOOST_TEST(constant.weights_at(0)[1] == 0.75);
  BOOST_TEST(constant.weights_at(7)[1] == 0.75);
  BOOST_TEST(constant.sample(3).size() == 3u);
}

BOOST_AUTO_TEST_CASE(sampling_is_even_over_the_keys)
{
  SI::Key_frame_path path({key(1, {1, 0}), key(2, {0.5, 0.5}), key(3, {0, 1})}, SI::Key_interpolation::Linear);
  const std::vector<double> times = path.sample_times(5);
  BOOST_TEST(times.size() == 5u);
  BOOST_TEST(times.front() == 1.);
  BOOST_TEST(times.back() == 3.);
  for(int i = 0; i < 5; ++i)
    BOOST_TEST(times[i] == 1 + 0.5 * i, boost::test_tools::tolerance(1e-15));
  const std::vector<std::vector<double> > frames = path.sample(5);
  BOOST_TEST(frames.size() == 5u);
  BOOST_TEST(frames[1][1] == 0.25, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(frames[4][1] == 1.);
  BOOST_TEST(path.sample_times(1).size() == 1u);
  BOOST_CHECK_THROW(path.sample(0), SI::Invalid_input);
  path.set_interpolation(SI::Key_interpolation::Catmull_rom);
  BOOST_TEST((path.interpolation() == SI::Key_interpolation::Catmull_rom));
  BOOST_TEST(std::string(SI::key_interpolation_name(SI::Key_interpolation::Catmull_rom)) == "catmull-rom");
  BOOST_TEST(std::string(SI::key_interpolation_name(SI::Key_interpolation::Linear)) == "linear");
}

// Key times that span nearly the largest double: the sample times stay finite, increase,
// and end at the last key, in both modes; so do the weights there.
BOOST_AUTO_TEST_CASE(sampling_spans_up_to_the_largest_double)
{
  const double largest = std::numeric_limits<double>::max();
  for(SI::Key_interpolation mode : {SI::Key_interpolation::Linear, SI::Key_interpolation::Catmull_rom})
    for(const std::vector<double>& ends : {std::vector<double>{0, 1e308}, std::vector<double>{0, 1, largest},
                                           std::vector<double>{-largest / 2, largest / 2}})
    {
      std::vector<SI::Key_frame> keys;
      for(std::size_t k = 0; k < ends.size(); ++k)
        keys.push_back(key(ends[k], k % 2 == 0 ? std::vector<double>{1, 0} : std::vector<double>{0, 1}));
      const SI::Key_frame_path path(keys, mode);
      const std::vector<double> times = path.sample_times(30);
      BOOST_TEST(times.front() == ends.front());
      BOOST_TEST(times.back() == ends.back());
      for(std::size_t i = 1; i < times.size(); ++i)
        BOOST_TEST((std::isfinite(times[i]) && times[i] > times[i - 1]), "sample " << i << ": " << times[i]);
      for(const std::vector<double>& w : path.sample(30))
        BOOST_TEST((std::isfinite(w[0]) && std::isfinite(w[1])));
    }
}

BOOST_AUTO_TEST_CASE(parser_accepts_comments_blank_lines_and_commas)
{
  const std::vector<SI::Key_frame> keys = parse("# time tube helix\n"
                                                "\n"
                                                "0 1 0   # start\n"
                                                "   \t\n"
                                                "0.5, 0.75,0.25\r\n"
                                                "+1e0\t0 , 1\n"
                                                "#  the end");
  BOOST_TEST(keys.size() == 3u);
  BOOST_TEST(keys[1].time == 0.5);
  BOOST_TEST(keys[1].weights[0] == 0.75);
  BOOST_TEST(keys[1].weights[1] == 0.25);
  BOOST_TEST(keys[2].time == 1.);
  BOOST_TEST(keys[2].weights[1] == 1.);
  // Three poses.
  BOOST_TEST(parse("0 0.2 0.3 0.5\n2 0 0 1\n")[0].weights.size() == 3u);
}

BOOST_AUTO_TEST_CASE(parser_names_the_bad_line)
{
  const struct
  {
    const char* text;
    const char* message;
  } cases[] = {
    {"0 1 0\n\n1 abc 0\n", "test.keys: line 3: 'abc' is not a number"},
    {"# c\n0 1 0\n1 0.5\n", "test.keys: line 3: expected a time and at least 2 weights, got 2 numbers"},
    {"0 1\n", "test.keys: line 1: expected a time and at least 2 weights, got 2 numbers"},
    {"0 1 0\n1 0.5 0.6\n", "test.keys: line 2: the weights sum to"},
    {"0 1 0\n# x\n1 0 0 1\n", "test.keys: line 3: 3 weights, but the key on line 1 has 2"},
    {"0 1 0\n1 0 1\n1 0.5 0.5\n", "test.keys: line 3: time 1 is not after the previous key's time 1"},
    {"0 1 0\n2 0 1\n1 0.5 0.5\n", "test.keys: line 3: time 1 is not after"},
    {"0 nan 1\n", "test.keys: line 1: 'nan' is not a finite number"},
    {"0 1 0\n1 0 inf\n", "test.keys: line 2: 'inf' is not a finite number"},
    {"1e999 1 0\n", "test.keys: line 1: '1e999' is out of range"},
    {"0 1 0\n1 0;1\n", "test.keys: line 2: '0;1' is not a number"},
    {"0 1 0\n1 0 1 x\n", "test.keys: line 2: 'x' is not a number"},
    {"# only comments\n\n", "test.keys: no keys"},
    {"", "test.keys: no keys"},
  };
  for(const auto& c : cases)
  {
    const std::string message = parse_error(c.text);
    BOOST_TEST_INFO("input: " << c.text);
    BOOST_TEST(message.find(c.message) == 0, "'" << message << "' does not start with '" << c.message << "'");
  }
}

// The parser bounds what a file can make it hold, and quotes at most 40 characters of a token.
BOOST_AUTO_TEST_CASE(parser_bounds_keys_weights_and_quotes)
{
  std::string many;
  for(int i = 0; i <= 100000; ++i)
    many += std::to_string(i) + " 0.5 0.5\n";
  BOOST_TEST(parse_error(many) == "test.keys: line 100001: more than 100000 keys");
  std::string wide = "0";
  for(int i = 0; i < 10001; ++i)
    wide += " 0";
  BOOST_TEST(parse_error(wide + "\n").find("more than 10000 weights") != std::string::npos);
  const std::string message = parse_error("0 1 " + std::string(5000, 'x') + "\n");
  BOOST_TEST(message.find("is not a number") != std::string::npos);
  BOOST_TEST(message.size() < 100u, message.size());
}

BOOST_AUTO_TEST_CASE(key_files)
{
  const std::string file = temporary_path("path.keys");
  {
    std::ofstream out(file);
    out << "# test\n0 1 0\n1 0 1\n";
  }
  const SI::Key_frame_path path = SI::read_key_frame_path(file, SI::Key_interpolation::Linear);
  BOOST_TEST(path.number_of_keys() == 2u);
  BOOST_TEST(path.weights_at(0.25)[1] == 0.25);
  {
    std::ofstream out(file);
    out << "0 1 0\n1 0 x\n";
  }
  try
  {
    SI::read_key_frame_path(file);
    BOOST_ERROR("a bad key file was accepted");
  }
  catch(const SI::Invalid_input& e)
  {
    BOOST_TEST(std::string(e.what()).find(file + ": line 2: 'x'") == 0);
  }
  fs::remove(file);
  BOOST_CHECK_THROW(SI::read_key_frame_path(file), SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(bad_keys_throw)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(throws_invalid_input({}));
  BOOST_TEST(throws_invalid_input({key(0, {1})}));                       // one weight
  BOOST_TEST(throws_invalid_input({key(0, {1, 0}), key(1, {0, 0, 1})})); // sizes differ
  BOOST_TEST(throws_invalid_input({key(0, {0.5, 0.6})}));                // sum 1.1
  BOOST_TEST(throws_invalid_input({key(0, {1, 0}), key(0, {0, 1})}));    // equal times
  BOOST_TEST(throws_invalid_input({key(1, {1, 0}), key(0, {0, 1})}));    // decreasing
  BOOST_TEST(throws_invalid_input({key(nan, {1, 0})}));
  BOOST_TEST(throws_invalid_input({key(0, {nan, 1})}));
  BOOST_TEST(throws_invalid_input({key(-1e308, {1, 0}), key(1e308, {0, 1})})); // span overflows
  BOOST_TEST(!throws_invalid_input({key(0, {0.1, 0.2, 0.7}), key(1, {1.5, -0.5, 0})}));
  try
  {
    SI::Key_frame_path path({key(0, {1, 0}), key(1, {0, 1}), key(1, {0, 1})});
    BOOST_ERROR("equal times were accepted");
  }
  catch(const SI::Invalid_input& e)
  {
    BOOST_TEST(std::string(e.what()).find("key 3:") == 0);
  }
}

BOOST_AUTO_TEST_SUITE_END()

// Coherent paths (Interpolation_path).
namespace {

typedef SI::Multiscale_interpolation<> Path_interpolation;
typedef SI::Interpolation_path<Path_interpolation> Path;

} // namespace

BOOST_AUTO_TEST_SUITE(coherent_paths)

// A tube wound into a helix of half a turn to one and a half turns. The path's frames
// reproduce the poses exactly and stay finite, its steps stay even, and its energy stays
// near the independent frames': on these tubes the continuation's wedge corrector lags
// behind the winding and the path follows the hierarchy's frames instead (measured: RMS
// step ratios 1.04-1.30, largest-vertex ratios 1.04-1.68).
BOOST_AUTO_TEST_CASE(wide_motion)
{
  for(double turns : {0.5, 1.0, 1.5})
  {
    const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 60, turns);
    const Path_interpolation interpolation(poses);
    const Path path(interpolation, SI::Weight_path::two_poses());
    BOOST_TEST(path.sample_parameters().size() == Path::default_samples);
    const std::vector<SI::Point_matrix> frames = path.frames(41);
    const SI::Step_ratios ratios = SI::step_ratios(frames);
    BOOST_TEST_MESSAGE(turns << " turns: path step ratios " << ratios.rms << " " << ratios.largest);
    BOOST_TEST(ratios.rms <= 1.5);
    BOOST_TEST(ratios.largest <= 2.0);
    const double diagonal = test_helpers::diagonal_of(interpolation.pose_points()[0]);
    BOOST_TEST(test_helpers::max_distance(frames.front(), interpolation.pose_points()[0]) <= 1e-9 * diagonal);
    BOOST_TEST(test_helpers::max_distance(frames.back(), interpolation.pose_points()[1]) <= 1e-9 * diagonal);
    for(const SI::Point_matrix& x : frames)
      BOOST_TEST(x.allFinite());
    // As faithful as independent frames, within a bound.
    double e_path = 0, e_independent = 0;
    for(std::size_t i = 0; i < path.sample_parameters().size(); ++i)
    {
      const std::vector<double>& w = path.sample_weights()[i];
      e_path += SI::intrinsic_energy(interpolation.connectivity(), interpolation.targets(w), path.samples()[i]);
      e_independent += SI::intrinsic_energy(interpolation.connectivity(), interpolation.targets(w),
                                            interpolation.interpolate(w));
    }
    BOOST_TEST_MESSAGE(turns << " turns: mean energy path / independent frames " << e_path / e_independent);
    BOOST_TEST(e_path <= 1.7 * e_independent); // measured 1.51-1.54
  }
}

// The step ratios of a sequence: 1 for uniform steps, and a pop shows; frames that are not
// finite are refused.
BOOST_AUTO_TEST_CASE(step_ratios_of_a_pop)
{
  std::vector<SI::Point_matrix> frames;
  for(int i = 0; i < 11; ++i)
    frames.push_back(SI::Point_matrix::Constant(4, 3, 0.1 * i + (i >= 6 ? 0.5 : 0.)));
  const SI::Step_ratios r = SI::step_ratios(frames);
  BOOST_TEST(r.rms == 6., boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.largest == 6., boost::test_tools::tolerance(1e-9));
  // A frame that is not finite (here all NaN, between two finite ones) is refused, not skipped.
  std::vector<SI::Point_matrix> broken = frames;
  broken[5].setConstant(std::numeric_limits<double>::quiet_NaN());
  BOOST_CHECK_THROW(SI::step_ratios(broken), SI::Invalid_input);
  broken[5].setConstant(std::numeric_limits<double>::infinity());
  BOOST_CHECK_THROW(SI::step_ratios(broken), SI::Invalid_input);
  frames.resize(2);
  BOOST_CHECK_THROW(SI::step_ratios(frames), SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(random_access)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const Path path(interpolation, SI::Weight_path::two_poses(), SI::parameters::path_samples(11));
  const std::vector<double>& s = path.sample_parameters();
  BOOST_TEST(s.size() == 11u);
  for(std::size_t i = 0; i < s.size(); ++i)
    BOOST_TEST((path.frame(s[i]) - path.samples()[i]).cwiseAbs().maxCoeff() == 0.);
  // Between two samples: the cubic Hermite (Catmull-Rom) blend of the four around, continuous
  // at both ends; at the path's first interval the velocity is one-sided.
  const std::vector<SI::Point_matrix>& p = path.samples();
  const SI::Point_matrix mid = path.frame(0.5 * (s[3] + s[4]));
  BOOST_TEST((mid - (0.5625 * (p[3] + p[4]) - 0.0625 * (p[2] + p[5]))).cwiseAbs().maxCoeff() <= 1e-12);
  const SI::Point_matrix first = path.frame(0.5 * (s[0] + s[1]));
  BOOST_TEST((first - (0.4375 * p[0] + 0.625 * p[1] - 0.0625 * p[2])).cwiseAbs().maxCoeff() <= 1e-12);
  const SI::Point_matrix near = path.frame(std::nextafter(s[4], 0.));
  BOOST_TEST(test_helpers::max_distance(near, path.samples()[4]) <= 1e-9);
  BOOST_CHECK_THROW(path.frame(1.5), SI::Invalid_input);
  BOOST_CHECK_THROW(path.frame(std::nan("")), SI::Invalid_input);
  BOOST_CHECK_THROW(Path(interpolation, SI::Weight_path::two_poses(), SI::parameters::path_samples(1)),
                    SI::Invalid_input);
  BOOST_CHECK_THROW(Path(interpolation, SI::Weight_path::segment({1., 0., 0.}, {0., 0., 1.})), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::Weight_path::two_poses(1, 0), SI::Invalid_input);
}

// The settings object: its defaults are the path's, its fields change the path, the named
// parameters path_samples and path_polish_solves replace its fields, and every field outside
// its range is refused.
BOOST_AUTO_TEST_CASE(settings)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const SI::Weight_path two = SI::Weight_path::two_poses();
  const Path plain(interpolation, two, SI::parameters::path_samples(9));
  SI::Path_settings settings;
  settings.samples = 9;
  const Path same(interpolation, two, SI::parameters::path_settings(settings));
  BOOST_TEST(same.polish_solves() == SI::Path_settings::default_polish_solves);
  BOOST_TEST(*same.settings().polish_solves == SI::Path_settings::default_polish_solves);
  for(std::size_t i = 0; i < plain.samples().size(); ++i)
    BOOST_TEST(test_helpers::max_distance(same.samples()[i], plain.samples()[i]) == 0);

  settings.samples = 41;
  const Path replaced(interpolation, two, SI::parameters::path_settings(settings).path_samples(9).path_polish_solves(0));
  BOOST_TEST(replaced.samples().size() == 9u);
  BOOST_TEST(replaced.polish_solves() == 0);
  settings.samples = 9;
  settings.polish_solves = 0;
  settings.blend_corrections = 0;
  const Path changed(interpolation, two, SI::parameters::path_settings(settings));
  double difference = 0;
  for(std::size_t i = 0; i < changed.samples().size(); ++i)
    difference = (std::max)(difference, test_helpers::max_distance(changed.samples()[i], plain.samples()[i]));
  BOOST_TEST(difference > 0);

  auto refused = [&](void (*spoil)(SI::Path_settings&)) {
    SI::Path_settings bad;
    spoil(bad);
    BOOST_CHECK_THROW(bad.check(), SI::Invalid_input);
    BOOST_CHECK_THROW(Path(interpolation, two, SI::parameters::path_settings(bad)), SI::Invalid_input);
  };
  refused([](SI::Path_settings& s) { s.samples = 1; });
  refused([](SI::Path_settings& s) { s.polish_solves = -1; });
  refused([](SI::Path_settings& s) { s.continuation_corrections = -1; });
  refused([](SI::Path_settings& s) { s.blend_corrections = -1; });
  refused([](SI::Path_settings& s) { s.outward_corrections = -1; });
  refused([](SI::Path_settings& s) { s.hierarchy_corrections = -1; });
  refused([](SI::Path_settings& s) { s.polish_weight = std::nan(""); });
  refused([](SI::Path_settings& s) { s.polish_seed_fraction = 0; });
  refused([](SI::Path_settings& s) { s.polish_seed_fraction = 1.5; });
  refused([](SI::Path_settings& s) { s.polish_largest_seeds = 0; });
  refused([](SI::Path_settings& s) { s.polish_rings = -1; });
  refused([](SI::Path_settings& s) { s.polish_sweeps = -1; });
  refused([](SI::Path_settings& s) { s.polish_swept_vertices = 0; });
  refused([](SI::Path_settings& s) { s.transition_rate = 0; });
  refused([](SI::Path_settings& s) { s.transition_rate = std::numeric_limits<double>::infinity(); });
  refused([](SI::Path_settings& s) { s.hierarchy_energy_ratio = -1; });
  refused([](SI::Path_settings& s) { s.smooth_rms_step_ratio = 0.5; });
  refused([](SI::Path_settings& s) { s.smooth_largest_step_ratio = std::nan(""); });
  refused([](SI::Path_settings& s) { s.first_step_hierarchy_share = 1.5; });
  SI::Path_settings().check();
}

BOOST_AUTO_TEST_CASE(extrapolated_segment)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 40, 1);
  const Path_interpolation interpolation(poses);
  const Path path(interpolation, SI::Weight_path::two_poses(-0.25, 1.25));
  // The poses' parameters are samples, and reproduce the poses exactly.
  const std::vector<double>& s = path.sample_parameters();
  for(std::size_t p = 0; p < 2; ++p)
  {
    const auto it = std::find(s.begin(), s.end(), static_cast<double>(p));
    BOOST_TEST_REQUIRE((it != s.end()));
    BOOST_TEST((path.samples()[static_cast<std::size_t>(it - s.begin())] - interpolation.pose_points()[p])
                 .cwiseAbs()
                 .maxCoeff() == 0.);
  }
  const std::vector<SI::Point_matrix> frames = path.frames(41);
  for(const SI::Point_matrix& x : frames)
    BOOST_TEST(x.allFinite());
  // Measured 1.33 and 1.46.
  const SI::Step_ratios ratios = SI::step_ratios(frames);
  BOOST_TEST_MESSAGE("extrapolated path step ratios " << ratios.rms << " " << ratios.largest);
  BOOST_TEST(ratios.rms <= 1.6);
  BOOST_TEST(ratios.largest <= 2.0);
}

// The named parameter `progress` is told shares in [0, 1], each larger than the one before,
// at least one per sample that is not an anchor (9 of 11 here), the last 1, for every kind
// of path (with and without refinement, through the poses and beyond them, sequential and
// parallel); the samples are those of a path without it; an exception of the callable ends
// the precomputation.
BOOST_AUTO_TEST_CASE(progress_of_the_precomputation)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 24, 1);
  const Path_interpolation refined(poses);
  const Path_interpolation unrefined(
    poses, SI::parameters::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None)));
  for(const Path_interpolation* interpolation : {&refined, &unrefined})
    for(const SI::Weight_path& weights : {SI::Weight_path::two_poses(), SI::Weight_path::two_poses(-0.25, 1.25),
                                          SI::Weight_path::two_poses(0.2, 0.7)})
    {
      std::vector<double> shares;
      const Path path(*interpolation, weights,
                      SI::parameters::path_samples(11).progress([&](double share) { shares.push_back(share); }));
      BOOST_TEST_REQUIRE(shares.size() >= 9u);
      BOOST_TEST(shares.front() >= 0.);
      BOOST_TEST(shares.back() == 1.);
      BOOST_TEST((std::adjacent_find(shares.begin(), shares.end(), std::greater_equal<double>()) == shares.end()));
      const Path quiet(*interpolation, weights, SI::parameters::path_samples(11));
      BOOST_TEST((path.samples() == quiet.samples()));
    }
  std::mutex guard;
  std::vector<double> parallel;
  const SI::Parallel_multiscale_interpolation<> parallel_interpolation(poses);
  const SI::Interpolation_path<SI::Parallel_multiscale_interpolation<> > in_parallel(
    parallel_interpolation, SI::Weight_path::two_poses(), SI::parameters::path_samples(11).progress([&](double share) {
      const std::lock_guard<std::mutex> lock(guard);
      parallel.push_back(share);
    }));
  BOOST_TEST((std::adjacent_find(parallel.begin(), parallel.end(), std::greater_equal<double>()) == parallel.end()));
  BOOST_TEST(parallel.back() == 1.);
  struct Stop
  {
  };
  BOOST_CHECK_THROW(Path(refined, SI::Weight_path::two_poses(), SI::parameters::progress([](double share) {
                           if(share > 0.5)
                             throw Stop();
                         })),
                    Stop);
}

BOOST_AUTO_TEST_CASE(frames_from_several_threads)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const Path path(interpolation, SI::Weight_path::two_poses(), SI::parameters::path_samples(9));
  const std::vector<double> s = path.evenly_spaced_parameters(57);
  const std::vector<SI::Point_matrix> expected = path.frames(s);
  std::vector<std::vector<SI::Point_matrix> > got(2);
  std::vector<std::thread> threads;
  for(std::size_t k = 0; k < got.size(); ++k)
    threads.emplace_back([&, k] { got[k] = path.frames(s); });
  for(std::thread& t : threads)
    t.join();
  for(const std::vector<SI::Point_matrix>& g : got)
    for(std::size_t i = 0; i < s.size(); ++i)
      BOOST_TEST((g[i] - expected[i]).cwiseAbs().maxCoeff() == 0.);
}

// The hierarchy's frame before refinement is what an interpolation without refinement
// returns.
BOOST_AUTO_TEST_CASE(unrefined_frame)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation refined(poses);
  const Path_interpolation unrefined(
    poses, SI::parameters::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None)));
  for(double t : {0.3, 1.4})
    BOOST_TEST((refined.unrefined_frame({1 - t, t}) - unrefined.interpolate({1 - t, t})).cwiseAbs().maxCoeff() == 0.);
  BOOST_CHECK_THROW(refined.unrefined_frame({0.5, 0.6}), SI::Invalid_input);
}

// A path through given weight vectors passes through each at its index.
BOOST_AUTO_TEST_CASE(path_through_weight_vectors)
{
  const SI::Weight_path w = SI::Weight_path::through({{1., 0.}, {0.5, 0.5}, {0., 1.}, {0.2, 0.8}});
  BOOST_TEST(w.begin() == 0.);
  BOOST_TEST(w.end() == 3.);
  BOOST_TEST((w.weights(1.) == std::vector<double>{0.5, 0.5}));
  BOOST_TEST((w.weights(3.) == std::vector<double>{0.2, 0.8}));
  BOOST_TEST(w.weights(2.5)[0] == 0.1, boost::test_tools::tolerance(1e-15));
  BOOST_TEST((w.pose_parameters() == std::vector<double>{0., 2.}));
  BOOST_CHECK_THROW(SI::Weight_path::through({{1., 0.}}), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::Weight_path::through({{1., 0.}, {0.5, 0.25, 0.25}}), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::Weight_path::through({{1., 0.}, {std::nan(""), 1.}}), SI::Invalid_input);
  // Parameters outside the path's interval, and NaN, are refused on every kind of path.
  const std::array<SI::Weight_path, 3> paths{w, SI::Weight_path::two_poses(-0.25, 1.25),
                                              SI::Weight_path::segment({1., 0., 0.}, {0., 0.5, 0.5})};
  for(const SI::Weight_path& p : paths)
    for(double s : {p.begin() - 1.5, p.end() + 1e-9, std::nan(""), std::numeric_limits<double>::infinity()})
      BOOST_CHECK_THROW(p.weights(s), SI::Invalid_input);
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const Path path(interpolation, w, SI::parameters::path_samples(13));
  BOOST_TEST((path.frame(2.) - interpolation.pose_points()[1]).cwiseAbs().maxCoeff() == 0.);
}

// The ordered frames of interpolate_frames(): by default those of one path through the
// weight vectors (the poses among them exact), else the independent frames.
BOOST_AUTO_TEST_CASE(ordered_frames_along_a_path)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const std::vector<std::vector<double> > weights{{1., 0.}, {0.6, 0.4}, {0.3, 0.7}, {0., 1.}};
  const std::vector<SI::Point_matrix> frames = interpolation.interpolate_frames(weights);
  const Path path(interpolation, SI::Weight_path::through(weights), SI::parameters::path_samples(43));
  BOOST_TEST_REQUIRE(frames.size() == weights.size());
  for(std::size_t i = 0; i < weights.size(); ++i)
    BOOST_TEST((frames[i] - path.frame(static_cast<double>(i))).cwiseAbs().maxCoeff() == 0.);
  BOOST_TEST((frames.front() - interpolation.pose_points()[0]).cwiseAbs().maxCoeff() == 0.);
  BOOST_TEST((frames.back() - interpolation.pose_points()[1]).cwiseAbs().maxCoeff() == 0.);
  // The path's parameters reach the path.
  const std::vector<SI::Point_matrix> unpolished =
    interpolation.interpolate_frames(weights, SI::parameters::path_polish_solves(0));
  const Path unpolished_path(interpolation, SI::Weight_path::through(weights),
                             SI::parameters::path_samples(43).path_polish_solves(0));
  for(std::size_t i = 0; i < weights.size(); ++i)
    BOOST_TEST((unpolished[i] - unpolished_path.frame(static_cast<double>(i))).cwiseAbs().maxCoeff() == 0.);
  const std::vector<SI::Point_matrix> independent =
    interpolation.interpolate_frames(weights, SI::parameters::independent_frames(true));
  for(std::size_t i = 0; i < weights.size(); ++i)
    BOOST_TEST((independent[i] - interpolation.interpolate(weights[i])).cwiseAbs().maxCoeff() == 0.);
  BOOST_TEST(interpolation.interpolate_frames({{0.5, 0.5}}).size() == 1u);
}

// A key-frame path through both poses, and a path through no pose (its ends are the
// independent frames).
BOOST_AUTO_TEST_CASE(key_frame_and_pose_free_paths)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const SI::Key_frame_path keys({{0., {1., 0.}}, {1., {0.5, 0.5}}, {2., {0., 1.}}});
  const Path along_keys(interpolation, SI::Weight_path::key_frames(keys), SI::parameters::path_samples(21));
  BOOST_TEST((along_keys.frame(2.) - interpolation.pose_points()[1]).cwiseAbs().maxCoeff() == 0.);
  // A pose inside a path of 2 samples becomes a third sample; the ends stay samples.
  const SI::Key_frame_path through({{0., {0.5, 0.5}}, {1., {1., 0.}}, {2., {0.5, 0.5}}}, SI::Key_interpolation::Linear);
  const Path short_path(interpolation, SI::Weight_path::key_frames(through), SI::parameters::path_samples(2));
  BOOST_TEST((short_path.sample_parameters() == std::vector<double>{0., 1., 2.}));
  BOOST_TEST((short_path.frame(1.) - interpolation.pose_points()[0]).cwiseAbs().maxCoeff() == 0.);
  const Path pose_free(interpolation, SI::Weight_path::segment({0.8, 0.2}, {0.3, 0.7}),
                       SI::parameters::path_samples(9));
  BOOST_TEST((pose_free.frame(0.) - interpolation.interpolate({0.8, 0.2})).cwiseAbs().maxCoeff() == 0.);
  for(const SI::Point_matrix& x : pose_free.frames(9))
    BOOST_TEST(x.allFinite());
}

BOOST_AUTO_TEST_SUITE_END()

// Live positions in shape space (Interpolation_cursor).
namespace {

typedef SI::Interpolation_cursor<Path_interpolation> Cursor;

// Three poses: a tube straight, wound into half a turn and into one turn of a helix.
std::vector<test_helpers::Mesh> three_tubes()
{
  std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 0.5);
  poses.push_back(test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1)[1]);
  return poses;
}

// The weights after `move` of 40 moves around the circle of radius 1/3 about the centre.
std::vector<double> around(int move)
{
  std::vector<double> w(3);
  for(int p = 0; p < 3; ++p)
    w[p] = 1. / 3 + 1. / 3 * std::cos(2 * M_PI * (move / 40. - p / 3.));
  return w;
}

double energy_at(const Path_interpolation& interpolation, const std::vector<double>& w, const SI::Point_matrix& x)
{
  return SI::intrinsic_energy(interpolation.connectivity(), interpolation.targets(w), x);
}

// A policy of the concept's required members only, counting its calls: the cursor's
// corrections are its refinements.
struct Counting_refinement
{
  struct State
  {
  };
  std::shared_ptr<int> refinements = std::make_shared<int>(0);
  bool is_enabled() const { return true; }
  State prepare(const SI::Triangle_connectivity&) const { return State(); }
  void probe(const State&, const SI::Triangle_connectivity&, const SI::Intrinsic_targets&, SI::Point_matrix&) const {}
  void refine(const State&, const SI::Triangle_connectivity&, const SI::Intrinsic_targets&, SI::Point_matrix&) const
  {
    ++*refinements;
  }
};

// The same with the concept's continuation members: moves call correct(), with the
// continuation the cursor made once, and settle() calls refine().
struct Continuing_refinement : Counting_refinement
{
  struct Continuation
  {
    int corrections = 0;
  };
  std::shared_ptr<int> corrections = std::make_shared<int>(0), continuations = std::make_shared<int>(0);
  Continuation continuation(const State&) const
  {
    ++*continuations;
    return Continuation();
  }
  void correct(const State&, Continuation& continuation, const SI::Triangle_connectivity&,
               const SI::Intrinsic_targets&, SI::Point_matrix&) const
  {
    *corrections = ++continuation.corrections;
  }
};

template <class Refinement>
using Interpolation_with = SI::Multiscale_interpolation<SI::Default_policies::with_refinement<Refinement> >;

} // namespace

BOOST_AUTO_TEST_SUITE(cursor)

// The first move and every jump are independent frames; moves along a closed circle through
// the simplex stay finite, without a pop, and below the linear blend's energy; settle()
// gives the independent frame's energy; the same weights return the same frame.
BOOST_AUTO_TEST_CASE(moves_jumps_and_settles)
{
  const Path_interpolation interpolation(three_tubes());
  Cursor cursor(interpolation);
  BOOST_TEST(!cursor.has_frame());
  BOOST_CHECK_THROW(cursor.frame(), SI::Invalid_input);
  BOOST_CHECK_THROW(cursor.settle(), SI::Invalid_input);
  BOOST_TEST(test_helpers::max_distance(cursor.move_to(around(0)), interpolation.interpolate(around(0))) == 0);
  BOOST_TEST(cursor.is_settled()); // a jump settles
  std::vector<SI::Point_matrix> frames{cursor.frame()};
  double e_moves = 0, e_linear = 0;
  for(int m = 1; m <= 40; ++m)
  {
    frames.push_back(cursor.move_to(around(m)));
    BOOST_TEST(!cursor.is_settled());
    BOOST_TEST(frames.back().allFinite());
    e_moves += energy_at(interpolation, around(m), frames.back());
    e_linear += energy_at(interpolation, around(m), interpolation.linear_blend(around(m)));
  }
  const SI::Step_ratios ratios = SI::step_ratios(frames);
  BOOST_TEST_MESSAGE("cursor: step ratios " << ratios.rms << " " << ratios.largest << ", mean energy moves / "
                                            << "linear blend " << e_moves / e_linear);
  BOOST_TEST(ratios.rms <= 3.5); // the steps grow smoothly along this circle (the tubes wind faster)
  BOOST_TEST(ratios.largest <= 2.5);
  BOOST_TEST(e_moves <= e_linear);
  BOOST_TEST(cursor.weights() == around(40));

  const double moved = energy_at(interpolation, around(40), cursor.frame());
  const SI::Point_matrix same = cursor.move_to(around(40));
  BOOST_TEST(test_helpers::max_distance(same, frames.back()) == 0);
  const SI::Point_matrix settled = cursor.settle();
  const SI::Point_matrix independent = interpolation.interpolate(around(40));
  const double independent_energy = energy_at(interpolation, around(40), independent);
  BOOST_TEST(independent_energy < moved);
  BOOST_TEST(energy_at(interpolation, around(40), settled) == independent_energy, boost::test_tools::tolerance(1e-9));
  // rigidly fitted onto the moved frame: the same shape, in the moved frame's place
  BOOST_TEST(test_helpers::max_distance(settled, SI::best_rigid_motion(independent, frames.back()).transformed(
                                                   independent)) <= 1e-12 * test_helpers::diagonal_of(settled));
  BOOST_TEST(cursor.is_settled());

  // A jump, half the circle away, is the independent frame there, settled; a pose's weights
  // give the pose.
  const SI::Point_matrix jumped = cursor.move_to(around(20));
  BOOST_TEST(cursor.is_settled());
  BOOST_TEST(test_helpers::max_distance(jumped, interpolation.interpolate(around(20))) == 0);
  BOOST_TEST(test_helpers::max_distance(cursor.move_to({0, 1, 0}), interpolation.pose_points()[1]) == 0);
  BOOST_TEST(cursor.is_settled());
}

// After a rest the moves release the settled frame's correction gradually: every vertex
// moves at most the largest vertex step of a cursor that never rested plus the larger of
// release_rate times that step and 1 / release_moves of the correction (no jump back at the
// next move), and after release_moves moves the frames are that cursor's.
BOOST_AUTO_TEST_CASE(moves_after_a_rest_do_not_jump_back)
{
  const Path_interpolation interpolation(three_tubes());
  Cursor resting(interpolation), dragged(interpolation);
  const int rest = 2 * Cursor::release_moves; // after the release of the first move's (a jump's)
  for(int m = 0; m <= rest; ++m)
    BOOST_TEST(test_helpers::max_distance(resting.move_to(around(m)), dragged.move_to(around(m))) == 0);
  SI::Point_matrix last_resting = resting.settle(), last_dragged = dragged.frame();
  const double correction = test_helpers::max_distance(last_resting, last_dragged);
  BOOST_TEST(correction > 0);
  for(int m = rest + 1; m <= rest + Cursor::release_moves; ++m)
  {
    const SI::Point_matrix r = resting.move_to(around(m)), d = dragged.move_to(around(m));
    const double step = test_helpers::max_distance(d, last_dragged);
    BOOST_TEST(test_helpers::max_distance(r, last_resting) <=
               (step + (std::max)(Cursor::release_rate * step, correction / Cursor::release_moves)) * (1 + 1e-9));
    last_resting = r;
    last_dragged = d;
  }
  BOOST_TEST(test_helpers::max_distance(resting.frame(), dragged.frame()) == 0);
}

BOOST_AUTO_TEST_CASE(bad_input)
{
  const Path_interpolation interpolation(three_tubes());
  BOOST_CHECK_THROW(Cursor(interpolation, 0.), SI::Invalid_input);
  BOOST_CHECK_THROW(Cursor(interpolation, std::nan("")), SI::Invalid_input);
  Cursor cursor(interpolation);
  BOOST_CHECK_THROW(cursor.move_to({0.5, 0.5}), SI::Invalid_input);
  BOOST_CHECK_THROW(cursor.move_to({0.5, 0.5, 0.5}), SI::Invalid_input);
  BOOST_CHECK_THROW(cursor.move_to({0.5, 0.5, std::nan("")}), SI::Invalid_input);
  BOOST_TEST(!cursor.has_frame());
  // Extrapolating weights, as for interpolate().
  BOOST_TEST(cursor.move_to({-0.25, 0.5, 0.75}).allFinite());
  BOOST_TEST(cursor.move_to({-0.3, 0.55, 0.75}).allFinite());
}

// Without refinement a move gives the hierarchy's frame, rigidly fitted onto the last one.
BOOST_AUTO_TEST_CASE(unrefined_moves_are_the_hierarchys_frames)
{
  const Path_interpolation interpolation(
    three_tubes(), SI::parameters::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None)));
  Cursor cursor(interpolation);
  cursor.move_to(around(0));
  for(int m = 1; m <= 3; ++m)
  {
    const SI::Point_matrix before = cursor.frame();
    const SI::Point_matrix& x = cursor.move_to(around(m));
    const SI::Point_matrix hierarchy = interpolation.unrefined_frame(around(m));
    const SI::Point_matrix fitted = SI::best_rigid_motion(hierarchy, before).transformed(hierarchy);
    BOOST_TEST(test_helpers::max_distance(x, fitted) <= 1e-12 * test_helpers::diagonal_of(x));
    BOOST_TEST(test_helpers::max_distance(cursor.settle(), x) == 0);
  }
}

// A user's policy with refine() only gets a refinement per move and per settle(); one with
// the continuation members gets correct() on moves, with one continuation per cursor.
BOOST_AUTO_TEST_CASE(users_policies_receive_the_calls)
{
  const Counting_refinement counting;
  const Interpolation_with<Counting_refinement> plain(three_tubes(), SI::parameters::refinement_policy(counting));
  const int after_preprocessing = *plain.refinement().refinements;
  SI::Interpolation_cursor<Interpolation_with<Counting_refinement> > a(plain);
  a.move_to(around(0)); // a jump: one independent frame
  BOOST_TEST(*counting.refinements == after_preprocessing + 1);
  a.move_to(around(1));
  a.move_to(around(2));
  BOOST_TEST(*counting.refinements == after_preprocessing + 3);
  a.settle();
  BOOST_TEST(*counting.refinements == after_preprocessing + 4);

  const Continuing_refinement continuing;
  const Interpolation_with<Continuing_refinement> own(three_tubes(), SI::parameters::refinement_policy(continuing));
  const int refinements = *continuing.refinements;
  SI::Interpolation_cursor<Interpolation_with<Continuing_refinement> > b(own);
  BOOST_TEST(*continuing.continuations == 1);
  b.move_to(around(0)); // a jump: an independent frame; the next move corrects its start
  BOOST_TEST(*continuing.corrections == 0);
  BOOST_TEST(*continuing.refinements == refinements + 1);
  const int along_the_jump = SI::Interpolation_cursor<Interpolation_with<Continuing_refinement> >::jump_corrections;
  b.move_to(around(1));
  BOOST_TEST(*continuing.corrections == along_the_jump + 1);
  b.move_to(around(2));
  BOOST_TEST(*continuing.corrections == along_the_jump + 2);
  BOOST_TEST(*continuing.refinements == refinements + 1);
  b.settle();
  BOOST_TEST(*continuing.refinements == refinements + 2);
  BOOST_TEST(*continuing.corrections == along_the_jump + 2);
}

// The corrections of the default policy's methods never raise E, and lower it from the
// linear blend; without refinement they leave the frame as it is.
BOOST_AUTO_TEST_CASE(corrections_of_the_default_policy)
{
  const Path_interpolation interpolation(three_tubes());
  const SI::Triangle_connectivity& c = interpolation.connectivity();
  const SI::Intrinsic_targets targets = interpolation.targets(around(0));
  const SI::Point_matrix linear = interpolation.linear_blend(around(0));
  const double start = energy_at(interpolation, around(0), linear);
  for(SI::Refinement_method method :
      {SI::Refinement_method::None, SI::Refinement_method::Wedge, SI::Refinement_method::Gauss_newton,
       SI::Refinement_method::Wedge_then_gauss_newton, SI::Refinement_method::Wedge_then_localized_gauss_newton})
  {
    const SI::Selectable_refinement policy(method);
    const SI::Selectable_refinement::State state = policy.prepare(c);
    SI::Selectable_refinement::Continuation continuation = policy.continuation(state);
    SI::Point_matrix x = linear;
    double previous = start;
    for(int i = 0; i < 3; ++i)
    {
      policy.correct(state, continuation, c, targets, x);
      const double e = energy_at(interpolation, around(0), x);
      BOOST_TEST(e <= previous);
      previous = e;
    }
    if(method == SI::Refinement_method::None)
      BOOST_TEST(test_helpers::max_distance(x, linear) == 0);
    else
      BOOST_TEST(previous < 0.9 * start);
  }
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
// Cancellation_scope: long computations stop at their checkpoints and change nothing.
namespace {

// A predicate that asks to stop at its `stop_at`-th call (never when 0), counting its
// calls and the threads that made them.
struct Stop_at_call
{
  int stop_at;
  std::shared_ptr<int> calls = std::make_shared<int>(0);
  std::shared_ptr<std::vector<std::thread::id> > threads = std::make_shared<std::vector<std::thread::id> >();
  bool operator()() const
  {
    threads->push_back(std::this_thread::get_id());
    return ++*calls == stop_at;
  }
};

} // namespace

BOOST_AUTO_TEST_SUITE(cancellation)

// A computation cancelled at any of its first checkpoints throws Cancelled; the
// interpolation it ran on gives the same frames afterwards; without a request the scope
// changes no result; the predicate is asked often (at least 20 times in one frame).
BOOST_AUTO_TEST_CASE(cancelled_frames_change_nothing)
{
  const Path_interpolation interpolation(three_tubes());
  const std::vector<double> w = around(3);
  const SI::Point_matrix expected = interpolation.interpolate(w);
  Stop_at_call counter{0};
  {
    const SI::Cancellation_scope scope(counter);
    BOOST_TEST((interpolation.interpolate(w) - expected).cwiseAbs().maxCoeff() == 0.);
  }
  BOOST_TEST(*counter.calls >= 20);
  for(int stop : {1, 2, *counter.calls / 2, *counter.calls})
  {
    const SI::Cancellation_scope scope(Stop_at_call{stop});
    BOOST_CHECK_THROW(interpolation.interpolate(w), SI::Cancelled);
  }
  BOOST_TEST((interpolation.interpolate(w) - expected).cwiseAbs().maxCoeff() == 0.);
  SI::Cancellation_token token;
  token.request();
  const SI::Cancellation_scope scope(std::ref(token));
  BOOST_CHECK_THROW(Path_interpolation{three_tubes()}, SI::Cancelled);
  BOOST_CHECK_THROW(Path(interpolation, SI::Weight_path::through({{1, 0, 0}, {0, 1, 0}})), SI::Cancelled);
}

// A cancelled move, jump or settle() leaves the cursor where it was, and the next calls
// give the frames of a cursor that was never cancelled.
BOOST_AUTO_TEST_CASE(cancelled_cursor_stays)
{
  const Path_interpolation interpolation(three_tubes());
  Cursor cursor(interpolation), reference(interpolation);
  reference.move_to(around(0));
  reference.move_to(around(1));
  {
    const SI::Cancellation_scope scope(Stop_at_call{3});
    BOOST_CHECK_THROW(cursor.move_to(around(0)), SI::Cancelled);
  }
  BOOST_TEST(!cursor.has_frame());
  cursor.move_to(around(0));
  auto cancelled = [&](const std::function<void()>& call) {
    const SI::Point_matrix before = cursor.frame();
    const std::vector<double> weights = cursor.weights();
    const SI::Cancellation_scope scope(Stop_at_call{1});
    BOOST_CHECK_THROW(call(), SI::Cancelled);
    BOOST_TEST((cursor.frame() - before).cwiseAbs().maxCoeff() == 0.);
    BOOST_TEST(cursor.weights() == weights);
  };
  cancelled([&] { cursor.move_to(around(1)); });
  BOOST_TEST((cursor.move_to(around(1)) - reference.frame()).cwiseAbs().maxCoeff() == 0.);
  cancelled([&] { cursor.settle(); });
  cancelled([&] { cursor.move_to({0.1, 0.1, 0.8}); }); // a jump
  BOOST_TEST((cursor.settle() - reference.settle()).cwiseAbs().maxCoeff() == 0.);
}

// In parallel loops the predicate is asked on the scope's thread only, and a request made
// there stops the worker threads' tasks too; an enclosing scope's request stops the
// computations of an inner one.
BOOST_AUTO_TEST_CASE(scopes_in_threads_and_nested)
{
  const SI::Parallel_multiscale_interpolation<> parallel(three_tubes());
  typedef SI::Interpolation_path<SI::Parallel_multiscale_interpolation<> > Parallel_path;
  const Stop_at_call late{0};
  {
    const SI::Cancellation_scope scope(late);
    Parallel_path(parallel, SI::Weight_path::through({{1, 0, 0}, {0, 1, 0}}));
  }
  BOOST_TEST(*late.calls > 0);
  for(std::thread::id id : *late.threads)
    BOOST_TEST((id == std::this_thread::get_id()));
  const Stop_at_call early{*late.calls / 2};
  {
    const SI::Cancellation_scope scope(early);
    BOOST_CHECK_THROW(Parallel_path(parallel, SI::Weight_path::through({{1, 0, 0}, {0, 1, 0}})), SI::Cancelled);
  }
  SI::Cancellation_token token;
  const SI::Cancellation_scope outer(std::ref(token));
  const SI::Cancellation_scope inner([] { return false; });
  BOOST_TEST(parallel.interpolate(around(2)).allFinite());
  token.request();
  BOOST_CHECK_THROW(parallel.interpolate(around(2)), SI::Cancelled);
}

BOOST_AUTO_TEST_SUITE_END()
