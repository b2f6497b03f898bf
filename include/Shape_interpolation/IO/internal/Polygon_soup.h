// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_POLYGON_SOUP_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_POLYGON_SOUP_H

/// \file Polygon_soup.h
/// The faces of a mesh file as its reader gives them, polygons of 3 vertices or more, and
/// their triangulation into a `Triangle_soup` by the fan of each face's first vertex.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/Triangle_soup.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// The points and faces (polygons of 3 vertices or more) of a mesh file, in the file's
/// order, the vertex indices from 0.
struct Polygon_soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::vector<std::size_t> > polygons;
  /// The number of the first vertex in the file's own numbering: 1 for OBJ, 0 for OFF and PLY.
  std::size_t first_index = 0;
};

/// \throws Invalid_input naming `name`, face `f` (from 0) of `n` vertices and its line
///         (none if `line` is 0).
[[noreturn]] inline void throw_short_face(const std::string& name, std::uintmax_t f, std::uintmax_t n, std::size_t line)
{
  throw Invalid_input(name + ": face " + std::to_string(f) + " has " + std::to_string(n) +
                      " vertices, fewer than 3" + (line > 0 ? " (line " + std::to_string(line) + ")" : std::string()));
}

/// Checks `polygons` (`check_soup()`) and appends to `triangles` the triangulation of each
/// face by the fan of its first vertex: face (v0, v1, ..., vn-1) gives the triangles
/// (v0, vk, vk+1), k = 1, ..., n - 2, in this order. The rule depends on the vertex order
/// only, so that every pose of the same faces is triangulated the same way; the triangles
/// of a face are contiguous, in the order of the faces.
/// \throws Invalid_input naming `name` and the first problem.
inline void fan_triangulation(const std::vector<std::array<double, 3> >& points,
                              const std::vector<std::vector<std::size_t> >& polygons, const std::string& name,
                              std::vector<std::array<std::size_t, 3> >& triangles)
{
  check_soup(points, polygons, name);
  std::size_t count = 0;
  for(const std::vector<std::size_t>& polygon : polygons)
    count += polygon.size() - 2;
  triangles.reserve(triangles.size() + count);
  for(const std::vector<std::size_t>& polygon : polygons)
    for(std::size_t k = 1; k + 1 < polygon.size(); ++k)
      triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
}

/// The triangle soup of `polygons` (`fan_triangulation()`); `polygons`' points are moved.
/// \throws Invalid_input naming `name` and the first problem.
inline void triangulate_polygon_soup(Polygon_soup& polygons, const std::string& name, Triangle_soup& soup)
{
  soup = Triangle_soup();
  fan_triangulation(polygons.points, polygons.polygons, name, soup.triangles);
  soup.points = std::move(polygons.points);
  soup.first_index = polygons.first_index;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_POLYGON_SOUP_H
