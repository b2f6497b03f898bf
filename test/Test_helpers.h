// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Helpers shared by the test suites: the mesh types, the interpolation without refinement,
// the generated tube -> helix pair, distances between point matrices and key frames.

#ifndef SHAPE_INTERPOLATION_TEST_HELPERS_H
#define SHAPE_INTERPOLATION_TEST_HELPERS_H

#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Shape_space/Key_frame_path.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <limits>
#include <utility>
#include <vector>

namespace test_helpers {

/// The kernel and mesh most suites run on.
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Shape_interpolation::Point_matrix Point_matrix;
typedef Shape_interpolation::Multiscale_interpolation<> Interpolation;

/// The interpolation of `poses` without refinement: `interpolate()` gives the hierarchy's
/// result, the start the refinements are tested from.
inline Interpolation unrefined(const std::vector<Mesh>& poses)
{
  namespace SI = Shape_interpolation;
  const SI::Selectable_refinement none(SI::Refinement_method::None);
  return Interpolation(poses, SI::parameters::refinement_policy(none));
}

/// Bounding-box diagonal of the rows of `x`.
inline double diagonal_of(const Shape_interpolation::Point_matrix& x)
{
  return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm();
}

/// Largest distance between corresponding rows (infinity if the sizes differ).
inline double max_distance(const Shape_interpolation::Point_matrix& a, const Shape_interpolation::Point_matrix& b)
{
  if(a.rows() != b.rows())
    return std::numeric_limits<double>::infinity();
  if(a.rows() == 0)
    return 0;
  return (a - b).rowwise().norm().maxCoeff();
}

/// Two poses: a tube of `segments` x `rings` vertices and the same tube wound into a helix
/// of `turns` turns (`Shape_interpolation::tube_and_helix()` takes all the tube's parameters).
template <class Mesh>
std::vector<Mesh> tube_and_helix(int segments = 12, int rings = 40, double turns = 1)
{
  Shape_interpolation::Tube_parameters p;
  p.segments = segments;
  p.rings = rings;
  return Shape_interpolation::tube_and_helix<Mesh>(p, turns);
}

/// The tube -> helix pair of the defaults: 12 x 40 vertices, one turn.
inline std::vector<Mesh> tube_and_helix() { return tube_and_helix<Mesh>(); }

/// The key frame of `weights` at `time`.
inline Shape_interpolation::Key_frame key(double time, std::vector<double> weights)
{
  Shape_interpolation::Key_frame k;
  k.time = time;
  k.weights = std::move(weights);
  return k;
}

} // namespace test_helpers

#endif // SHAPE_INTERPOLATION_TEST_HELPERS_H
