// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MESH_INTERNAL_FACE_GRAPH_IO_H
#define SHAPE_INTERPOLATION_MESH_INTERNAL_FACE_GRAPH_IO_H

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Mesh/internal/Face_graph_check.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// The supported range of the poses' largest coordinate magnitude: the pipeline works on the
/// poses scaled by a power of two (Power_of_two_scaling.h), and its frames at any scale in
/// this range equal the unit-scale frames scaled (to 1e-9 relative; the suite measures
/// about 1e-13). Beyond it, blends of weights up to 1e7 or the measures of the frames
/// (volumes are cubes) would leave the range of doubles.
constexpr double min_coordinate_magnitude = 1e-150;
constexpr double max_coordinate_magnitude = 1e50;

/// Appended to the refusal of a face that is not a triangle.
constexpr const char* triangulation_hint =
  " (the poses must be triangle meshes; CGAL::Polygon_mesh_processing::triangulate_faces() triangulates a mesh, "
  "but it may split a face differently in each pose: split the faces of all poses the same way)";

/// The number of vertices of `tm`, after checking that `vertices(tm)` lists `num_vertices(tm)`
/// vertices whose indices in `vim` are 0, ..., n - 1, each once: a `CGAL::Surface_mesh` with
/// removed but not collected elements (whose `num_vertices()` counts the removed ones) is
/// refused, as is any index map with gaps.
template <class TriangleMesh, class VertexIndexMap>
std::size_t checked_vertex_count(const TriangleMesh& tm, const VertexIndexMap& vim, const std::string& name)
{
  const std::size_t nv = static_cast<std::size_t>(num_vertices(tm));
  std::vector<char> seen(nv, 0);
  std::size_t listed = 0;
  for(auto v : vertices(tm))
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if(i >= nv || seen[i])
      throw Invalid_input(name + ": the vertex indices are not 0, ..., " + std::to_string(nv) + " - 1, each once " +
                          "(a Surface_mesh with removed elements needs collect_garbage() first)");
    seen[i] = 1;
    ++listed;
  }
  if(listed != nv)
    throw Invalid_input(name + ": num_vertices() counts " + std::to_string(nv) + " vertices, vertices() lists " +
                        std::to_string(listed) + " (a Surface_mesh with removed elements needs collect_garbage() first)");
  return nv;
}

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
  const std::size_t nv = checked_vertex_count(tm, vim, name);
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
        throw Invalid_input(name + ": face " + std::to_string(faces_out.size()) + " is not a triangle" + triangulation_hint);
      tri[k++] = static_cast<int>(get(vim, target(h, tm)));
      h = next(h, tm);
    } while(h != first);
    if(k != 3)
      throw Invalid_input(name + ": face " + std::to_string(faces_out.size()) + " is not a triangle" + triangulation_hint);
    faces_out.push_back(tri);
  }
}

/// The values of `edge_map` (a readable property map keyed by the edge descriptors of `tm`)
/// for the edges of `connectivity`, which must be the connectivity of `tm`'s faces (as read
/// by `read_face_graph()`). Uses `edge(h, tm)` besides what `read_face_graph()` uses.
template <class TriangleMesh, class EdgeMap>
std::vector<double> read_edge_values(const TriangleMesh& tm, EdgeMap edge_map,
                                     const Triangle_connectivity& connectivity, const std::string& name)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<double> values(connectivity.number_of_edges(), 0.);
  int f = 0;
  for(auto fd : faces(tm))
  {
    if(static_cast<std::size_t>(f) == connectivity.number_of_faces())
      throw Invalid_input(name + " has more faces than the poses");
    const std::array<int, 3>& face = connectivity.face(f);
    const halfedge_descriptor first = halfedge(fd, tm);
    halfedge_descriptor h = first;
    int from = -1;
    for(int k = 0; k < 4; ++k, h = next(h, tm)) // the first halfedge twice: its source is known then
    {
      const int to = static_cast<int>(get(vim, target(h, tm)));
      if(k > 0)
      {
        const int side = static_cast<int>(std::find(face.begin(), face.end(), from) - face.begin());
        if(side == 3 || face[(side + 1) % 3] != to)
          throw Invalid_input(name + ": face " + std::to_string(f) + " differs from the poses' face");
        values[connectivity.face_edge(f, side)] = static_cast<double>(get(edge_map, edge(h, tm)));
      }
      from = to;
    }
    ++f;
  }
  if(static_cast<std::size_t>(f) != connectivity.number_of_faces())
    throw Invalid_input(name + " has fewer faces than the poses");
  return values;
}

/// Throws unless pose `name`'s faces `b` and vertex count `nvb` are those of pose 1 (`a`,
/// `nva`), each face up to a rotation of its vertices.
inline void check_same_combinatorics(const std::vector<std::array<int, 3> >& a,
                                     const std::vector<std::array<int, 3> >& b, Eigen::Index nva, Eigen::Index nvb,
                                     const std::string& name)
{
  if(nva != nvb)
    throw Invalid_input(name + " has " + std::to_string(nvb) + " vertices, pose 1 has " + std::to_string(nva));
  if(a.size() != b.size())
    throw Invalid_input(name + " has " + std::to_string(b.size()) + " faces, pose 1 has " + std::to_string(a.size()));
  auto canonical = [](std::array<int, 3> f) {
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    return f;
  };
  for(std::size_t f = 0; f < a.size(); ++f)
    if(canonical(a[f]) != canonical(b[f]))
      throw Invalid_input(name + ": face " + std::to_string(f) + " differs from pose 1's (different combinatorics)");
}

/// Reads the poses `poses` (a range of k >= 2 face graphs with identical combinatorics) into
/// one matrix of points per pose and the faces of the first, through the `vertex_point_map`
/// of `np` (default: each pose's internal one).
template <class PoseRange, class NamedParameters>
void read_face_graph_poses(const PoseRange& poses, const NamedParameters& np, std::vector<Point_matrix>& points,
                           std::vector<std::array<int, 3> >& faces)
{
  typedef typename std::iterator_traits<decltype(std::begin(poses))>::value_type Mesh;
  static_assert(is_face_graph<Mesh>::value, SHAPE_INTERPOLATION_FACE_GRAPH_MESSAGE);
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t k = static_cast<std::size_t>(std::distance(std::begin(poses), std::end(poses)));
  if(k < 2)
    throw Invalid_input("at least two poses are needed, got " + std::to_string(k));
  points.assign(k, Point_matrix());
  std::vector<std::array<int, 3> > other;
  std::size_t p = 0;
  const Mesh& first = *std::begin(poses);
  for(const Mesh& pose : poses)
  {
    const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                      CGAL::get_const_property_map(CGAL::vertex_point, pose));
    const std::string name = "pose " + std::to_string(p + 1);
    if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::vertex_point_t>::value)
      if(&pose != &first && vertices(pose).begin() != vertices(pose).end() &&
         vertices(first).begin() != vertices(first).end() && *vertices(pose).begin() == *vertices(first).begin())
        throw Invalid_input(name + ": one vertex_point_map is given for several meshes whose vertex descriptors "
                                   "are equal (as indices are), so it would read the same points for every "
                                   "pose; give every pose its points in its own mesh, or use the constructor "
                                   "taking one mesh and one point map per pose");
    read_face_graph(pose, vpm, name, p == 0 ? faces : other, points[p]);
    if(p > 0)
      check_same_combinatorics(faces, other, points[0].rows(), points[p].rows(), name);
    ++p;
  }
}

/// Reads the poses given as the vertex point maps `pose_maps` (at least two) of one mesh.
template <class TriangleMesh, class VertexPointMap>
void read_pose_maps(const TriangleMesh& mesh, const std::vector<VertexPointMap>& pose_maps,
                    std::vector<Point_matrix>& points, std::vector<std::array<int, 3> >& faces)
{
  static_assert(is_face_graph<TriangleMesh>::value, SHAPE_INTERPOLATION_FACE_GRAPH_MESSAGE);
  if(pose_maps.size() < 2)
    throw Invalid_input("at least two vertex point maps are needed, got " + std::to_string(pose_maps.size()));
  points.assign(pose_maps.size(), Point_matrix());
  for(std::size_t p = 0; p < pose_maps.size(); ++p)
    read_face_graph(mesh, pose_maps[p], "pose " + std::to_string(p + 1), faces, points[p]);
}

/// Writes `points` (one row per vertex, in the order of `vertices(tm)`) into `tm`.
template <class TriangleMesh, class VertexPointMap>
void write_points(TriangleMesh& tm, VertexPointMap vpm, const Point_matrix& points)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const std::size_t nv = checked_vertex_count(tm, vim, "the output mesh");
  if(static_cast<Eigen::Index>(nv) != points.rows())
    throw Invalid_input("the output mesh has " + std::to_string(nv) + " vertices, the poses have " +
                        std::to_string(points.rows()));
  for(auto v : vertices(tm))
  {
    const Eigen::Index i = static_cast<Eigen::Index>(get(vim, v));
    put(vpm, v, Point(points(i, 0), points(i, 1), points(i, 2)));
  }
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_MESH_INTERNAL_FACE_GRAPH_IO_H
