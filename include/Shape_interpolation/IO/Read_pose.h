// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_READ_POSE_H
#define SHAPE_INTERPOLATION_IO_READ_POSE_H

/// \file Read_pose.h
/// Reading a pose from a file (OBJ, OFF or PLY) without reordering its vertices, with an
/// error that names the file and the problem; the readers are internal/Pose_file_readers.h.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/internal/Pose_file_readers.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <new>
#include <string>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// Checks `soup` (`check_triangle_soup()`, and that it is an oriented manifold surface) and
/// makes `mesh` of it, its vertices in the soup's order; the soup's points are released.
/// \throws Invalid_input naming `name` and the first problem.
template <class TriangleMesh>
void triangle_soup_to_pose(Triangle_soup& soup, const std::string& name, TriangleMesh& mesh)
{
  typedef typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type Point;
  check_triangle_soup(soup, name);
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.triangles))
    throw Invalid_input(name + ": not an oriented manifold surface (non-manifold edge or vertex, "
                               "inconsistent orientation, or repeated vertex in a face)");
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(const std::array<double, 3>& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  soup.points = std::vector<std::array<double, 3> >();
  CGAL::clear(mesh);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.triangles, mesh);
}

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// Reads the triangle mesh in `path` into `mesh` (cleared first), keeping the file's vertex
/// and face order, so that poses written by one program with identical combinatorics
/// read back with identical combinatorics. Nothing is repaired: the file must already be an
/// oriented manifold triangle mesh whose every vertex is in a face.
///
/// The format is chosen by the extension, in any case: `.obj` (`v x y z [w]`, faces of the
/// forms `i`, `i/t`, `i/t/n`, `i//n`, negative indices relative; `vt`, `vn`, `vp`, `g`, `o`,
/// `s`, `usemtl`, `mtllib` and comments skipped), `.off` (ASCII `OFF`, `COFF`, `NOFF`,
/// `STOFF` and their combinations, a face optionally followed by a colour) or `.ply` (ASCII,
/// binary little or big endian; `vertex` x, y, z of any type, `face` `vertex_indices` or
/// `vertex_index` of any integer types, other properties and elements skipped). The readers
/// are strict: every number token must be all a number, and anything else (another OBJ
/// statement, extra tokens on a line, content after the last OFF face or PLY element) is
/// refused with the line. They are bounded: the counts an OFF or PLY file announces, and
/// each PLY list count, are checked against the bytes left before anything is allocated,
/// so that the memory taken stays proportional to the file's size; a text format is
/// refused at the first byte that is neither printable nor white space (a file of NUL bytes
/// within its first 64 KiB) and at the first line longer than 1 MiB; a PLY header is at most
/// 1000 lines of at most 4096 bytes. Binary OFF, 4OFF and nOFF are refused.
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point map,
///         e.g. `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`.
/// \throws Invalid_input, the message starting with `path`, if the file does not exist, is
///         a directory or cannot be opened (the system's reason, e.g. permission denied) or
///         read, has an extension other than .obj, .off or .ply, is refused by its reader as
///         above, holds no face, a face that is not a triangle or refers to a missing
///         vertex, a non-finite coordinate, a non-manifold edge or vertex, an inconsistent
///         orientation, or a vertex in no face, or if memory runs out.
template <class TriangleMesh>
void read_pose(const std::string& path, TriangleMesh& mesh)
{
  try // the soup and the mesh take memory in proportion to the file's size
  {
    internal::Triangle_soup soup;
    internal::read_pose_file(path, soup);
    internal::triangle_soup_to_pose(soup, path, mesh);
  }
  catch(const std::bad_alloc&)
  {
    throw Invalid_input(path + ": not enough memory to read the mesh");
  }
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_READ_POSE_H
