// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Helpers shared by the test suites: the mesh types, the generated tube -> helix pair and
// distances between point matrices.

#ifndef SHAPE_INTERPOLATION_TEST_HELPERS_H
#define SHAPE_INTERPOLATION_TEST_HELPERS_H

#include <Shape_interpolation/Generators.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

namespace test_helpers {

/// The kernel and mesh most suites run on.
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Shape_interpolation::Point_matrix Point_matrix;

/// Bounding-box diagonal of the rows of `x`.
inline double diagonal_of(const Shape_interpolation::Point_matrix& x)
{
  return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm();
}

/// Largest distance between corresponding rows (same sizes).
inline double max_distance(const Shape_interpolation::Point_matrix& a, const Shape_interpolation::Point_matrix& b)
{
  return (a - b).rowwise().norm().maxCoeff();
}

/// Two poses: a tube of `segments` x `rings` vertices and the same tube wound into a helix
/// of `turns` turns.
template <class Mesh>
std::vector<Mesh> tube_and_helix(int segments = 12, int rings = 40, double turns = 1)
{
  std::vector<Mesh> poses(2);
  Shape_interpolation::Tube_parameters p;
  p.segments = segments;
  p.rings = rings;
  Shape_interpolation::make_tube(poses[0], p);
  p.helix_turns = turns;
  Shape_interpolation::make_tube(poses[1], p);
  return poses;
}

} // namespace test_helpers

#endif // SHAPE_INTERPOLATION_TEST_HELPERS_H
