// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Suite `genericity`: the same interpolation on other halfedge structures (OpenMesh's
// TriMesh through CGAL's adapter, when built with OpenMesh; a minimal structure written
// here with only what the library documents as required), other kernels (float, exact),
// and poses given as several vertex point maps of one mesh.

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"

#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#ifdef SHAPE_INTERPOLATION_HAS_OPENMESH
// OpenMesh's PropertyT<VectorT>::push_back() appends a deliberately uninitialised T(), which
// GCC 12 reports (-Wmaybe-uninitialized) wherever the template is instantiated.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#endif

#include <CGAL/Iterator_range.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/counting_iterator.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace SI = Shape_interpolation;
namespace SIP = Shape_interpolation::parameters;

namespace {

using test_helpers::diagonal_of;
using test_helpers::K;
using test_helpers::max_distance;
using test_helpers::Mesh;
using test_helpers::Point_matrix;

std::vector<Mesh> tube_and_helix() { return test_helpers::tube_and_helix<Mesh>(10, 30); }

std::vector<std::array<int, 3> > faces_of(const Mesh& mesh)
{
  std::vector<std::array<int, 3> > faces;
  for(Mesh::Face_index f : mesh.faces())
  {
    std::array<int, 3> t;
    int k = 0;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t[k++] = static_cast<int>(v.idx());
    faces.push_back(t);
  }
  return faces;
}

// The reference: Surface_mesh with double points, at these weights.
const std::vector<std::vector<double> > weights{{1, 0}, {0.6, 0.4}, {0, 1}, {-0.5, 1.5}};

std::vector<Point_matrix> reference_frames(const std::vector<Mesh>& poses)
{
  const SI::Multiscale_interpolation<Mesh> interp(poses);
  std::vector<Point_matrix> frames;
  for(const std::vector<double>& w : weights)
    frames.push_back(interp.interpolate(w));
  return frames;
}

template <class Interpolation>
void check_agrees(const Interpolation& interp, const std::vector<Point_matrix>& reference, double tolerance,
                  const char* label)
{
  const double diag = diagonal_of(reference[0]);
  for(std::size_t i = 0; i < weights.size(); ++i)
  {
    const double d = max_distance(interp.interpolate(weights[i]), reference[i]);
    BOOST_TEST(d <= tolerance * diag, label << ", frame " << i << ": " << d / diag);
  }
}

// The poses copied into meshes of type Target: `point(q)` converts a point and
// `add_face(mesh, f)` adds a face of three vertex indices.
template <class Target, class ConvertPoint, class AddFace>
std::vector<Target> converted(const std::vector<Mesh>& poses, ConvertPoint point, AddFace add_face)
{
  std::vector<Target> out(poses.size());
  for(std::size_t p = 0; p < poses.size(); ++p)
  {
    for(Mesh::Vertex_index v : vertices(poses[p]))
      out[p].add_vertex(point(poses[p].point(v)));
    for(const std::array<int, 3>& f : faces_of(poses[p]))
      add_face(out[p], f);
  }
  return out;
}

template <class SurfaceMesh>
void add_surface_mesh_face(SurfaceMesh& mesh, const std::array<int, 3>& f)
{
  typedef typename SurfaceMesh::Vertex_index V;
  mesh.add_face(V(f[0]), V(f[1]), V(f[2]));
}

} // namespace

// ---------------------------------------------------------------------------------------
// A minimal triangle structure: vertices 0..n-1, faces 0..m-1, halfedge 3 f + k from corner
// k to corner k + 1 of face f. It models only what Multiscale_interpolation documents as
// required of a TriangleMesh: `vertices`, `num_vertices`, `faces`, `halfedge(f)`,
// `next(h)`, `target(h)` and an internal vertex index map.

namespace tiny {

struct Triangle_soup_mesh
{
  std::size_t vertex_count = 0;
  std::vector<std::array<int, 3> > triangles;
};

typedef boost::counting_iterator<int> Index_iterator;

inline CGAL::Iterator_range<Index_iterator> vertices(const Triangle_soup_mesh& m)
{
  return {Index_iterator(0), Index_iterator(static_cast<int>(m.vertex_count))};
}
inline std::size_t num_vertices(const Triangle_soup_mesh& m) { return m.vertex_count; }
inline CGAL::Iterator_range<Index_iterator> faces(const Triangle_soup_mesh& m)
{
  return {Index_iterator(0), Index_iterator(static_cast<int>(m.triangles.size()))};
}
inline int halfedge(int f, const Triangle_soup_mesh&) { return 3 * f; }
inline int next(int h, const Triangle_soup_mesh&) { return h % 3 == 2 ? h - 2 : h + 1; }
inline int target(int h, const Triangle_soup_mesh& m) { return m.triangles[h / 3][(h % 3 + 1) % 3]; }

// The identity vertex index map.
struct Vertex_index_map
{
  typedef int key_type;
  typedef int value_type;
  typedef int reference;
  typedef boost::readable_property_map_tag category;
  friend int get(Vertex_index_map, int v) { return v; }
};
inline Vertex_index_map get(boost::vertex_index_t, const Triangle_soup_mesh&) { return Vertex_index_map(); }

// One pose: a point per vertex.
struct Pose_map
{
  typedef int key_type;
  typedef K::Point_3 value_type;
  typedef const K::Point_3& reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<K::Point_3>* points;
  friend reference get(const Pose_map& m, int v) { return (*m.points)[v]; }
};

} // namespace tiny

namespace boost {

template <>
struct graph_traits<tiny::Triangle_soup_mesh>
{
  typedef int vertex_descriptor;
  typedef int halfedge_descriptor;
  typedef int face_descriptor;
  typedef tiny::Index_iterator vertex_iterator;
  typedef tiny::Index_iterator face_iterator;
  typedef std::size_t vertices_size_type;
  typedef std::size_t faces_size_type;
};

template <>
struct property_map<tiny::Triangle_soup_mesh, boost::vertex_index_t>
{
  typedef tiny::Vertex_index_map type;
  typedef tiny::Vertex_index_map const_type;
};

} // namespace boost

namespace CGAL {
template <>
struct graph_has_property<tiny::Triangle_soup_mesh, boost::vertex_index_t> : std::true_type
{
};
} // namespace CGAL

BOOST_AUTO_TEST_SUITE(genericity)

BOOST_AUTO_TEST_CASE(minimal_halfedge_structure)
{
  const std::vector<Mesh> poses = tube_and_helix();
  tiny::Triangle_soup_mesh mesh;
  std::vector<std::vector<K::Point_3> > points(2);
  mesh.vertex_count = num_vertices(poses[0]);
  mesh.triangles = faces_of(poses[0]);
  for(int p = 0; p < 2; ++p)
    for(Mesh::Vertex_index v : vertices(poses[p]))
      points[p].push_back(poses[p].point(v));
  const SI::Multiscale_interpolation<tiny::Triangle_soup_mesh, CGAL::Default, CGAL::Default, CGAL::Default,
                                     tiny::Pose_map>
    interp(mesh, {tiny::Pose_map{&points[0]}, tiny::Pose_map{&points[1]}});
  check_agrees(interp, reference_frames(poses), 1e-12, "minimal structure");
}

// Poses as two vertex point maps of one Surface_mesh give the frames of two meshes.
BOOST_AUTO_TEST_CASE(one_mesh_with_several_point_maps)
{
  const std::vector<Mesh> poses = tube_and_helix();
  Mesh mesh = poses[0];
  Mesh::Property_map<Mesh::Vertex_index, K::Point_3> second =
    mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:second_pose").first;
  for(Mesh::Vertex_index v : vertices(mesh))
    second[v] = poses[1].point(v);
  const SI::Multiscale_interpolation<Mesh> interp(mesh, {mesh.points(), second});
  check_agrees(interp, reference_frames(poses), 0, "point maps");
  BOOST_CHECK_THROW(SI::Multiscale_interpolation<Mesh>(mesh, {mesh.points()}), SI::Invalid_input);
}

// Simple_cartesian<float>: the numerics run in double on the float coordinates, so the
// frames equal those of double poses holding the same (rounded) values; only writing a
// frame back into float points rounds it (relative 6e-8 of the coordinates).
BOOST_AUTO_TEST_CASE(float_kernel)
{
  typedef CGAL::Simple_cartesian<float> Kf;
  typedef CGAL::Surface_mesh<Kf::Point_3> Float_mesh;
  std::vector<Mesh> poses = tube_and_helix();
  const std::vector<Float_mesh> float_poses = converted<Float_mesh>(
    poses, [](const K::Point_3& q) { return Kf::Point_3(q.x(), q.y(), q.z()); }, add_surface_mesh_face<Float_mesh>);
  for(int p = 0; p < 2; ++p)
    for(Mesh::Vertex_index v : vertices(poses[p])) // the double poses get the float values
    {
      const Kf::Point_3& q = float_poses[p].point(Float_mesh::Vertex_index(v.idx()));
      poses[p].point(v) = K::Point_3(q.x(), q.y(), q.z());
    }
  const SI::Multiscale_interpolation<Float_mesh> interp(float_poses);
  const std::vector<Point_matrix> reference = reference_frames(poses);
  check_agrees(interp, reference, 1e-12, "float kernel");
  Float_mesh frame = float_poses[0];
  interp.interpolate(weights[1], frame);
  Point_matrix written(static_cast<Eigen::Index>(num_vertices(frame)), 3);
  for(Float_mesh::Vertex_index v : vertices(frame))
    written.row(v.idx()) << frame.point(v).x(), frame.point(v).y(), frame.point(v).z();
  BOOST_TEST(max_distance(written, reference[1]) <= 1e-6 * diagonal_of(reference[1]));
}

// Epeck: coordinates converted to double, results written back exactly.
BOOST_AUTO_TEST_CASE(exact_kernel)
{
  typedef CGAL::Exact_predicates_exact_constructions_kernel Ke;
  typedef CGAL::Surface_mesh<Ke::Point_3> Exact_mesh;
  const std::vector<Mesh> poses = tube_and_helix();
  const std::vector<Exact_mesh> exact_poses = converted<Exact_mesh>(
    poses, [](const K::Point_3& q) { return Ke::Point_3(q.x(), q.y(), q.z()); }, add_surface_mesh_face<Exact_mesh>);
  const SI::Multiscale_interpolation<Exact_mesh> interp(exact_poses);
  const std::vector<Point_matrix> reference = reference_frames(poses);
  check_agrees(interp, reference, 0, "exact kernel");
  Exact_mesh frame = exact_poses[0];
  interp.interpolate(weights[1], frame);
  double worst = 0;
  for(Exact_mesh::Vertex_index v : vertices(frame))
  {
    const Ke::Point_3& q = frame.point(v);
    worst = (std::max)(worst, (Eigen::RowVector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()),
                                                  CGAL::to_double(q.z())) -
                               reference[1].row(v.idx()))
                                .norm());
  }
  BOOST_TEST(worst == 0);
}

#ifdef SHAPE_INTERPOLATION_HAS_OPENMESH
// OpenMesh's TriMesh (double points) through CGAL's graph adapter.
BOOST_AUTO_TEST_CASE(openmesh_trimesh)
{
  struct Double_traits : OpenMesh::DefaultTraits
  {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
  };
  typedef OpenMesh::TriMesh_ArrayKernelT<Double_traits> Open_mesh;
  const std::vector<Mesh> poses = tube_and_helix();
  const std::vector<Open_mesh> open_poses = converted<Open_mesh>(
    poses, [](const K::Point_3& q) { return OpenMesh::Vec3d(q.x(), q.y(), q.z()); },
    [](Open_mesh& mesh, const std::array<int, 3>& f) {
      mesh.add_face(OpenMesh::VertexHandle(f[0]), OpenMesh::VertexHandle(f[1]), OpenMesh::VertexHandle(f[2]));
    });
  const SI::Multiscale_interpolation<Open_mesh> interp(open_poses);
  check_agrees(interp, reference_frames(poses), 1e-12, "OpenMesh");
}
#endif

BOOST_AUTO_TEST_SUITE_END()
