// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_TRIANGLE_SOUP_H
#define SHAPE_INTERPOLATION_IO_TRIANGLE_SOUP_H

/// \file Triangle_soup.h
/// `Triangle_soup`, the points and triangles of a mesh as a file or arrays give them, and
/// `check_triangle_soup()`, which checks its indices and coordinates; IO/Read_pose.h reads a
/// file into one and makes a pose mesh of it.

#include <Shape_interpolation/Errors.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// The points and triangles of a mesh, in the order of its file or arrays, each triangle
/// its three vertex indices from 0. `read_triangle_soup()` reads one from a mesh file,
/// `check_triangle_soup()` checks it and `triangle_soup_to_pose()` makes a pose mesh of it.
struct Triangle_soup
{
  /// The vertex positions.
  std::vector<std::array<double, 3> > points;
  /// The triangles, vertex indices into `points`.
  std::vector<std::array<std::size_t, 3> > triangles;
  /// The number of the first vertex in messages: 1 for OBJ, 0 for OFF, PLY and arrays.
  std::size_t first_index = 0;
};

namespace internal {

/// Checks that `faces` (vertex indices from 0) are not empty, that every face refers to
/// one of the `points` and that every coordinate is finite. Points used by no face are
/// allowed (they follow the linear blend of the poses).
/// \throws Invalid_input naming `name` and the first problem.
template <class FaceRange>
void check_soup(const std::vector<std::array<double, 3> >& points, const FaceRange& faces, const std::string& name)
{
  if(points.empty() || faces.empty())
    throw Invalid_input(name + ": the mesh is empty");
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(std::size_t v : faces[f])
      if(v >= points.size())
        throw Invalid_input(name + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + " of " +
                            std::to_string(points.size()));
  for(std::size_t v = 0; v < points.size(); ++v)
    if(!std::isfinite(points[v][0]) || !std::isfinite(points[v][1]) || !std::isfinite(points[v][2]))
      throw Invalid_input(name + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
}

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// Checks that `soup` has a point and a triangle, that every triangle refers to one of its
/// points and that every coordinate is finite. Points used by no triangle are allowed (they
/// follow the linear blend of the poses).
/// \throws Invalid_input naming `name` and the first problem: "the mesh is empty", "face F
///         refers to vertex V of N" or "vertex V has a non-finite coordinate" (F and V from 0).
inline void check_triangle_soup(const Triangle_soup& soup, const std::string& name)
{
  internal::check_soup(soup.points, soup.triangles, name);
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_TRIANGLE_SOUP_H
