// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_READ_POSE_H
#define SHAPE_INTERPOLATION_IO_READ_POSE_H

/// \file Read_pose.h
/// Reading a pose from a file (OBJ, OFF or PLY) without reordering its vertices, with an
/// error that names the file and the problem: `read_pose()`, or in two steps,
/// `read_triangle_soup()` then `triangle_soup_to_pose()` (which also takes a soup from
/// arrays); the readers are IO/internal/Pose_file_readers.h.

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/Triangle_soup.h>
#include <Shape_interpolation/IO/internal/Pose_file_readers.h>
#include <exception>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <new>
#include <string>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// The faces of a mesh file as `read_pose()` read them, and how the triangle mesh it made
/// relates to the file: the mesh's first `vertex_count` vertices are the file's, in its
/// order; each further vertex is a copy of a non-manifold vertex of the file (a vertex
/// whose faces form several fans), one copy for each fan beyond the first.
struct Pose_file_faces
{
  /// The file's faces, in its order, each its vertex indices from 0 in the file's order.
  std::vector<std::vector<std::size_t> > polygons;
  /// The number of vertices of the file.
  std::size_t vertex_count = 0;
  /// Vertex `vertex_count + i` of the mesh is a copy of vertex `copied_vertices[i]`.
  std::vector<std::size_t> copied_vertices;
};

namespace internal {

/// Checks that the edges of `triangles` can make an oriented surface: no triangle repeats a
/// vertex, and every edge is in at most two triangles, which traverse it in opposite
/// directions. The vertices are numbered from `first_index` in messages.
/// \throws Invalid_input naming `name` and the first edge or vertex at fault.
inline void check_oriented_edges(const std::vector<std::array<std::size_t, 3> >& triangles, const std::string& name,
                                 std::size_t first_index)
{
  const std::string problem = name + ": not an oriented manifold surface (";
  auto number = [first_index](std::size_t v) { return std::to_string(v + first_index); };
  std::vector<std::array<std::size_t, 3> > edges; // smaller vertex, larger vertex, 1 if from the larger
  edges.reserve(3 * triangles.size());
  for(const std::array<std::size_t, 3>& t : triangles)
    for(std::size_t k = 0; k < 3; ++k)
    {
      const std::size_t a = t[k], b = t[(k + 1) % 3];
      if(a == b)
        throw Invalid_input(problem + "a face repeats vertex " + number(a) + ")");
      edges.push_back({std::min(a, b), std::max(a, b), a > b ? std::size_t(1) : std::size_t(0)});
    }
  std::sort(edges.begin(), edges.end());
  auto same_edge = [&edges](std::size_t i, std::size_t j) {
    return j < edges.size() && edges[i][0] == edges[j][0] && edges[i][1] == edges[j][1];
  };
  for(std::size_t i = 0; i + 1 < edges.size(); ++i)
  {
    if(!same_edge(i, i + 1))
      continue;
    const std::string edge = "the edge of vertices " + number(edges[i][0]) + " and " + number(edges[i][1]);
    if(same_edge(i, i + 2))
      throw Invalid_input(problem + "non-manifold edge: " + edge + " is in more than two faces)");
    if(edges[i][2] == edges[i + 1][2])
      throw Invalid_input(problem + "inconsistent orientation: two faces traverse " + edge + " in the same direction)");
  }
}

/// The visitor of `CGAL::Polygon_mesh_processing::orient_polygon_soup()` that records the
/// first non-manifold vertex and the vertices copied.
struct Vertex_split_visitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  std::size_t* first_non_manifold = nullptr;
  std::vector<std::size_t>* copied = nullptr;
  void non_manifold_vertex(std::size_t v, std::size_t)
  {
    if(*first_non_manifold == std::size_t(-1))
      *first_non_manifold = v;
  }
  void duplicated_vertex(std::size_t v, std::size_t) { copied->push_back(v); }
};

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// Checks `soup` (`check_triangle_soup()`, and that its edges can make an oriented surface)
/// and makes it an oriented manifold surface in place, as `read_pose()` does: if `copied` is
/// given, every non-manifold vertex (whose faces form
/// several fans) gets a copy for each fan beyond the first, appended to the points, its
/// faces referring to it (`CGAL::Polygon_mesh_processing::orient_polygon_soup()`), and
/// `copied` the vertex of each copy; without `copied` such a vertex is refused.
/// \throws Invalid_input naming `name` and the first problem.
inline void orient_triangle_soup(Triangle_soup& soup, const std::string& name, std::vector<std::size_t>* copied)
{
  check_triangle_soup(soup, name);
  internal::check_oriented_edges(soup.triangles, name, soup.first_index);
  std::size_t first_non_manifold = std::size_t(-1);
  std::vector<std::size_t> copies;
  internal::Vertex_split_visitor visitor;
  visitor.first_non_manifold = &first_non_manifold;
  visitor.copied = copied ? copied : &copies;
  visitor.copied->clear();
  if(copied)
    CGAL::Polygon_mesh_processing::orient_polygon_soup(soup.points, soup.triangles,
                                                       CGAL::parameters::visitor(visitor));
  else
  {
    std::vector<std::array<double, 3> > points = soup.points;
    std::vector<std::array<std::size_t, 3> > triangles = soup.triangles;
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, triangles, CGAL::parameters::visitor(visitor));
    if(first_non_manifold != std::size_t(-1))
      throw Invalid_input(name + ": not an oriented manifold surface (non-manifold vertex " +
                          std::to_string(first_non_manifold + soup.first_index) + ": its faces form several fans)");
  }
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.triangles))
    throw Invalid_input(name + ": not an oriented manifold surface (non-manifold edge or vertex, "
                               "inconsistent orientation, or repeated vertex in a face)");
}

/// \ingroup PkgShapeInterpolationRef
/// Reads the mesh file `path` (OBJ, OFF or PLY by its extension, read as `read_pose()` reads
/// it) into `soup`, keeping the file's vertex order, each face of n > 3 vertices
/// (v0, v1, ..., vn-1) split into the triangles (v0, vk, vk+1), k = 1, ..., n - 2, in this
/// order, and checks it (`check_triangle_soup()`); `soup.first_index` is the number of the
/// file's first vertex, 1 for OBJ, 0 for OFF and PLY.
/// \throws Invalid_input naming `path`, as `read_pose()` for a missing or unreadable file,
///         another extension, a file its reader refuses, or a mesh `check_triangle_soup()`
///         refuses, or if memory runs out while reading (with the `std::bad_alloc` nested).
/// \throws Cancelled if a `Cancellation_scope` asks to stop (a checkpoint every 64 KiB of
///         text and 65536 binary PLY rows).
inline void read_triangle_soup(const std::string& path, Triangle_soup& soup)
{
  internal::read_pose_file(path, soup);
}

/// \ingroup PkgShapeInterpolationRef
/// Makes the triangle mesh `mesh` (cleared first) of `soup`, its vertices in the soup's
/// order, as `read_pose()` makes it of a file: `orient_triangle_soup()`, then the mesh of
/// the oriented soup; mesh vertex `n + i`, n the number of points the soup had, is a copy
/// of vertex `(*copied)[i]`.
/// The soup's points are released; its triangles then refer to the copies.
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point map,
///         e.g. `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`.
/// \throws Invalid_input naming `name` and the first problem, vertices numbered from
///         `soup.first_index`: as `check_triangle_soup()`, a non-manifold edge, an
///         inconsistent orientation, a face that repeats a vertex, or (without `copied`) a
///         non-manifold vertex.
template <class TriangleMesh>
void triangle_soup_to_pose(Triangle_soup& soup, const std::string& name, TriangleMesh& mesh,
                           std::vector<std::size_t>* copied = nullptr)
{
  typedef typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type Point;
  orient_triangle_soup(soup, name, copied);
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(const std::array<double, 3>& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  soup.points = std::vector<std::array<double, 3> >();
  CGAL::clear(mesh);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.triangles, mesh);
}

/// \ingroup PkgShapeInterpolationRef
/// Reads the mesh in `path` into the triangle mesh `mesh` (cleared first), keeping the
/// file's vertex and face order, so that poses written by one program with identical
/// combinatorics read back with identical combinatorics, and describes in `faces` how the
/// mesh relates to the file. Two repairs, which depend on the faces only and so are the
/// same in every pose of the same faces, make it a triangle mesh:
/// - a face of n > 3 vertices (v0, v1, ..., vn-1) is split into the triangles
///   (v0, vk, vk+1), k = 1, ..., n - 2, the fan of its first vertex, in this order, the
///   triangles of the faces in the order of the faces;
/// - a non-manifold vertex (whose faces form several fans, its edges all manifold) gets a
///   copy for each fan beyond the first, the copies after the file's vertices, in the order
///   of their vertices (`CGAL::Polygon_mesh_processing::orient_polygon_soup()`); the fan
///   of the vertex's first face (in the file's order) keeps the vertex. The copies have
///   the vertex's position; to write a frame with the file's vertices, take the positions
///   of its first `faces.vertex_count` vertices (a split vertex at the position of its
///   first face's fan) and `faces.polygons`.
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
///         above, holds no face, a face of fewer than 3 vertices or that refers to a missing
///         vertex, a non-finite coordinate, a non-manifold edge (naming its vertices, numbered
///         as in the file: from 1 in OBJ, from 0 in OFF and PLY), an inconsistent orientation,
///         or a face that repeats a vertex, or if memory runs out (with the `std::bad_alloc`
///         nested, `std::throw_with_nested()`). A vertex in no face is kept (a frame gives
///         it the linear blend of its positions in the poses).
/// \throws Cancelled if a `Cancellation_scope` asks to stop (a checkpoint every 64 KiB of
///         text, 65536 binary PLY rows, and before the surface is made).
template <class TriangleMesh>
void read_pose(const std::string& path, TriangleMesh& mesh, Pose_file_faces& faces)
{
  try // the soup and the mesh take memory in proportion to the file's size
  {
    faces = Pose_file_faces();
    internal::Polygon_soup polygons;
    internal::read_pose_file(path, polygons);
    faces.vertex_count = polygons.points.size();
    Triangle_soup soup;
    internal::triangulate_polygon_soup(polygons, path, soup);
    faces.polygons = std::move(polygons.polygons);
    throw_if_cancelled();
    triangle_soup_to_pose(soup, path, mesh, &faces.copied_vertices);
  }
  catch(const std::bad_alloc&)
  {
    std::throw_with_nested(Invalid_input(path + ": not enough memory to read the mesh"));
  }
}

/// \ingroup PkgShapeInterpolationRef
/// `read_pose()` without the description of the file's faces.
template <class TriangleMesh>
void read_pose(const std::string& path, TriangleMesh& mesh)
{
  Pose_file_faces faces;
  read_pose(path, mesh, faces);
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_READ_POSE_H
