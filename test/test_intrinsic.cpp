// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Intrinsic coordinates and measures (Intrinsic/): the public error measures of Metrics.h
// on cases with known answers.

#include <boost/test/unit_test.hpp>

#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace SI = Shape_interpolation;

namespace {

typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef SI::Multiscale_interpolation<> Interpolation;

// An interpolation of a pose with itself: its targets are the pose's lengths and angles.
Interpolation of(const Mesh& pose)
{
  return Interpolation(std::vector<Mesh>{pose, pose},
                       SI::parameters::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None)));
}

} // namespace

BOOST_AUTO_TEST_SUITE(metrics)

BOOST_AUTO_TEST_CASE(quantiles_interpolate_order_statistics)
{
  std::vector<double> values;
  for(int i = 100; i >= 0; --i)
    values.push_back(i);
  const SI::Error_quantiles q = SI::error_quantiles(values);
  BOOST_TEST(q.p99 == 99., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(q.p999 == 99.9, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(q.max == 100.);
  BOOST_TEST(SI::quantile({}, 0.5) == 0.);
  BOOST_TEST(SI::quantile({3.}, 0.99) == 3.);
  BOOST_TEST(SI::quantile({1., 3.}, 0.5) == 2.);
}

// A sphere scaled by 1.1: every edge 10 % too long, every dihedral angle exact, the volume
// 1.1^3 times the target, E = 0.01.
BOOST_AUTO_TEST_CASE(scaled_sphere_has_known_errors)
{
  Mesh sphere;
  SI::make_sphere(sphere, 10, 14);
  const Interpolation interp = of(sphere);
  const SI::Point_matrix x = 1.1 * interp.pose_points()[0];
  const SI::Intrinsic_errors e = SI::intrinsic_errors(interp, {1, 0}, x);
  const auto tolerance = boost::test_tools::tolerance(1e-9);
  BOOST_TEST(e.edge_length.p99 == 0.1, tolerance);
  BOOST_TEST(e.edge_length.max == 0.1, tolerance);
  BOOST_TEST(e.dihedral_degrees.max <= 1e-9);
  BOOST_TEST(e.volume_relative == 1.1 * 1.1 * 1.1 - 1, tolerance);
  BOOST_TEST(e.energy == 0.01, tolerance);
  BOOST_TEST(e.nonfinite_coordinates == 0u);
}

// The volume of a sphere triangulation approaches 4/3 pi from below; a reflection negates it.
BOOST_AUTO_TEST_CASE(signed_volume_of_a_sphere)
{
  Mesh sphere;
  SI::make_sphere(sphere, 40, 80);
  const Interpolation interp = of(sphere);
  const double v = SI::signed_volume(interp.connectivity(), interp.pose_points()[0]);
  BOOST_TEST(v < 4 * M_PI / 3);
  BOOST_TEST(v > 0.99 * 4 * M_PI / 3);
  SI::Point_matrix mirrored = interp.pose_points()[0];
  mirrored.col(0) *= -1;
  BOOST_TEST(SI::signed_volume(interp.connectivity(), mirrored) == -v, boost::test_tools::tolerance(1e-12));
}

// Turning one triangle of a flat two-triangle strip about their shared edge by phi changes
// that dihedral angle by exactly phi, and no length.
BOOST_AUTO_TEST_CASE(folded_strip_has_the_fold_as_dihedral_error)
{
  Mesh flat;
  SI::make_triangle_strip(flat, 2, 0); // faces (0, 1, 2) and (1, 3, 2): shared edge 1-2
  const Interpolation interp = of(flat);
  SI::Point_matrix x = interp.pose_points()[0];
  const double phi = 0.6;
  const Eigen::Vector3d a = x.row(1).transpose(), axis = (x.row(2) - x.row(1)).transpose().normalized();
  x.row(3) = (a + Eigen::AngleAxisd(phi, axis) * (x.row(3).transpose() - a)).transpose();
  const SI::Intrinsic_errors e = SI::intrinsic_errors(interp, {1, 0}, x);
  BOOST_TEST(e.dihedral_degrees.max == phi * 180 / M_PI, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(e.edge_length.max <= 1e-12);
}

// Non-finite coordinates are counted.
BOOST_AUTO_TEST_CASE(nonfinite_coordinates_are_counted)
{
  Mesh sphere;
  SI::make_sphere(sphere, 6, 8);
  const Interpolation interp = of(sphere);
  SI::Point_matrix x = interp.pose_points()[0];
  x(0, 0) = std::nan("");
  x(3, 2) = HUGE_VAL;
  BOOST_TEST(SI::intrinsic_errors(interp, {1, 0}, x).nonfinite_coordinates == 2u);
}

// A rigidly moved copy is at distance 0; a copy scaled by s about its centroid is at
// |s - 1| times the RMS radius (the best rigid fit is the identity).
BOOST_AUTO_TEST_CASE(aligned_rms_distance_known_answers)
{
  Mesh sphere;
  SI::make_sphere(sphere, 12, 16, 1, 1.5, 1, 0.7);
  const SI::Point_matrix ref = of(sphere).pose_points()[0];
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const SI::Point_matrix moved = (ref * R.transpose()).rowwise() + Eigen::RowVector3d(5, -3, 2);
  BOOST_TEST(SI::aligned_rms_distance(moved, ref) <= 1e-12);
  const Eigen::RowVector3d centroid = ref.colwise().mean();
  const SI::Point_matrix centred = ref.rowwise() - centroid;
  const double radius = std::sqrt(centred.rowwise().squaredNorm().mean());
  const SI::Point_matrix scaled = (1.2 * centred).rowwise() + centroid;
  BOOST_TEST(SI::aligned_rms_distance(scaled, ref) == 0.2 * radius, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_SUITE_END()
