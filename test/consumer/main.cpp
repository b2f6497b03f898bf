// SPDX-License-Identifier: LGPL-3.0-or-later
// A minimal user of the installed library: interpolates a strip between two folds.
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Version.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

int main()
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef CGAL::Surface_mesh<K::Point_3> Mesh;
  std::vector<Mesh> poses(2);
  Shape_interpolation::make_triangle_strip(poses[0], 6, 0.1);
  Shape_interpolation::make_triangle_strip(poses[1], 6, 0.6);
  Mesh out;
  Shape_interpolation::interpolate(poses, {0.5, 0.5}, out);
  std::cout << "Shape_interpolation " SHAPE_INTERPOLATION_VERSION_STRING ": interpolated " << num_vertices(out)
            << " vertices" << std::endl;
  return num_vertices(out) == num_vertices(poses[0]) ? 0 : 1;
}
