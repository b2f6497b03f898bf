// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERNAL_FACE_GRAPH_IO_H
#define SHAPE_INTERPOLATION_INTERNAL_FACE_GRAPH_IO_H

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// Largest magnitude of a pose coordinate. The dihedral angles multiply four coordinate
/// differences; beyond about 1e77 they overflow to non-finite values.
constexpr double max_coordinate_magnitude = 1e50;

/// Reads the faces (as vertex indices, in the order of `faces(tm)`) and the points (in the
/// order of `vertices(tm)`) of a FaceListGraph, checking the documented preconditions.
/// Uses only `vertices`, `num_vertices`, `faces`, `halfedge(f)`, `next`, `target` and the
/// vertex index map of `CGAL::get_initialized_vertex_index_map()`.
template <class TriangleMesh, class VertexPointMap>
void read_face_graph(const TriangleMesh& tm, VertexPointMap vpm, const std::string& name,
                     std::vector<std::array<int, 3> >& faces_out, Point_matrix& points)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const std::size_t nv = static_cast<std::size_t>(num_vertices(tm));
  if(nv == 0 || faces(tm).begin() == faces(tm).end())
    throw Invalid_input(name + ": the mesh is empty");
  points.resize(static_cast<Eigen::Index>(nv), 3);
  for(vertex_descriptor v : vertices(tm))
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    const auto& p = get(vpm, v);
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw Invalid_input(name + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    if(!(std::max({std::abs(x), std::abs(y), std::abs(z)}) <= max_coordinate_magnitude))
      throw Invalid_input(name + ": vertex " + std::to_string(i) + " has a coordinate of magnitude above 1e50");
    points.row(static_cast<Eigen::Index>(i)) << x, y, z;
  }
  faces_out.clear();
  for(face_descriptor f : faces(tm))
  {
    std::array<int, 3> tri;
    std::size_t k = 0;
    const halfedge_descriptor first = halfedge(f, tm);
    halfedge_descriptor h = first;
    do
    {
      if(k == 3)
        throw Invalid_input(name + ": face " + std::to_string(faces_out.size()) + " is not a triangle");
      tri[k++] = static_cast<int>(get(vim, target(h, tm)));
      h = next(h, tm);
    } while(h != first);
    if(k != 3)
      throw Invalid_input(name + ": face " + std::to_string(faces_out.size()) + " is not a triangle");
    faces_out.push_back(tri);
  }
}

/// Writes `points` (one row per vertex, in the order of `vertices(tm)`) into `tm`.
template <class TriangleMesh, class VertexPointMap>
void write_points(TriangleMesh& tm, VertexPointMap vpm, const Point_matrix& points)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  if(static_cast<Eigen::Index>(num_vertices(tm)) != points.rows())
    throw Invalid_input("the output mesh has " + std::to_string(num_vertices(tm)) +
                        " vertices, the poses have " + std::to_string(points.rows()));
  for(auto v : vertices(tm))
  {
    const Eigen::Index i = static_cast<Eigen::Index>(get(vim, v));
    put(vpm, v, Point(points(i, 0), points(i, 1), points(i, 2)));
  }
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTERNAL_FACE_GRAPH_IO_H
