// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_READ_POSE_H
#define SHAPE_INTERPOLATION_IO_READ_POSE_H

/// \file Read_pose.h
/// Reading a pose from a file (OBJ, OFF or PLY) without reordering its vertices, with an
/// error that names the file and the problem.

#include <Shape_interpolation/Errors.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// Reads the triangle mesh in `path` (OBJ, OFF or PLY, through CGAL's
/// `CGAL::IO::read_polygon_soup()`) into `mesh` (cleared first), keeping the file's vertex
/// and face order, so that poses written by one program with identical combinatorics
/// read back with identical combinatorics. Nothing is repaired: the file must already be an
/// oriented manifold triangle mesh whose every vertex is in a face.
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point map,
///         e.g. `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`.
/// \throws Invalid_input, the message starting with `path`, if the file does not exist, is
///         a directory or cannot be opened (the system's reason, e.g. permission denied) or
///         read, holds no face, a face that is not a triangle or refers to a
///         missing vertex, a non-finite coordinate, a non-manifold edge or vertex, an
///         inconsistent orientation, or a vertex in no face.
template <class TriangleMesh>
void read_pose(const std::string& path, TriangleMesh& mesh)
{
  typedef typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if(!std::filesystem::exists(status))
    throw Invalid_input(path + ": no such file");
  if(std::filesystem::is_directory(status))
    throw Invalid_input(path + ": is a directory, not a mesh file");
  if(!std::filesystem::is_regular_file(status))
    throw Invalid_input(path + ": is not a regular file");
  if(!std::ifstream(path))
    throw Invalid_input(path + ": cannot be opened (" + std::strerror(errno) + ")");
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)))
    throw Invalid_input(path + ": cannot be read as an OBJ, OFF or PLY mesh");
  if(points.empty() || polygons.empty())
    throw Invalid_input(path + ": the mesh is empty");
  std::vector<char> used(points.size(), 0);
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    if(polygons[f].size() != 3)
      throw Invalid_input(path + ": face " + std::to_string(f) + " is not a triangle");
    for(std::size_t v : polygons[f])
    {
      if(v >= points.size())
        throw Invalid_input(path + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + " of " +
                            std::to_string(points.size()));
      used[v] = 1;
    }
  }
  for(std::size_t v = 0; v < points.size(); ++v)
    if(!used[v])
      throw Invalid_input(path + ": vertex " + std::to_string(v) + " is used by no face");
  for(std::size_t v = 0; v < points.size(); ++v)
    if(!std::isfinite(CGAL::to_double(points[v].x())) || !std::isfinite(CGAL::to_double(points[v].y())) ||
       !std::isfinite(CGAL::to_double(points[v].z())))
      throw Invalid_input(path + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    throw Invalid_input(path + ": not an oriented manifold surface (non-manifold edge or vertex, "
                               "inconsistent orientation, or repeated vertex in a face)");
  CGAL::clear(mesh);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_READ_POSE_H
