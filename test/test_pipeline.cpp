// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// The pipeline end to end (Multiscale_interpolation.h): reproduction of the poses, rigid
// invariance, fidelity, small meshes, several poses, determinism, bad input and degenerate
// geometry; every registration and blending model and the concept archetypes
// (Policies.h), the parallel execution tag, and genericity over mesh types and kernels.
// Every mesh is built in memory with Generators.h. Tolerances are relative to the
// bounding-box diagonal of the reference pose.

#include <boost/test/unit_test.hpp>

#include "Mesh_file_checks.h"
#include "Test_helpers.h"
#include <Shape_interpolation/Blending/Edge_least_squares.h>
#include <Shape_interpolation/Blending/Length_preserving.h>
#include <Shape_interpolation/Blending/Vertex_averaging.h>
#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Registration/Alternating_procrustes.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/Registration/Sequential_procrustes.h>
#include <Shape_interpolation/Registration/Williams_bennamoun.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Random.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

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

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace SI = Shape_interpolation;
namespace SIP = Shape_interpolation::parameters;

namespace {

using namespace test_helpers;
typedef K::Point_3 Point;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Surface_mesh<Epick::Point_3> Epick_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;

// ---------------------------------------------------------------------------------------
// Helpers

/// The points of `mesh`, one row per vertex in the order of its vertex index map.
template <class TriangleMesh>
Point_matrix points_of(const TriangleMesh& mesh)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh);
  const auto vpm = get(CGAL::vertex_point, mesh);
  Point_matrix x(static_cast<Eigen::Index>(num_vertices(mesh)), 3);
  for(auto v : vertices(mesh))
  {
    const auto& p = get(vpm, v);
    x.row(static_cast<Eigen::Index>(get(vim, v))) << CGAL::to_double(p.x()), CGAL::to_double(p.y()),
      CGAL::to_double(p.z());
  }
  return x;
}

/// Largest distance between corresponding rows after the best rigid motion of `x` onto `ref`.
double aligned_max_distance(const Point_matrix& x, const Point_matrix& ref)
{
  return max_distance(SI::best_rigid_motion(x, ref).transformed(x), ref);
}

/// Applies x -> R x + t to every vertex of `mesh`.
void move_rigidly(Mesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
{
  for(Mesh::Vertex_index v : mesh.vertices())
  {
    const Point& p = mesh.point(v);
    const Eigen::Vector3d q = R * Eigen::Vector3d(p.x(), p.y(), p.z()) + t;
    mesh.point(v) = Point(q.x(), q.y(), q.z());
  }
}

Eigen::Matrix3d test_rotation()
{
  return Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
}

SI::Tube_parameters tube(int segments, int rings, double helix_turns)
{
  SI::Tube_parameters p;
  p.segments = segments;
  p.rings = rings;
  p.helix_turns = helix_turns;
  return p;
}

/// Edge-length p99 of `x` and of the linear blend, both against the targets of `w`.
template <class Interp>
std::array<double, 2> edge_p99_and_linear(const Interp& interp, const std::vector<double>& w,
                                          const Point_matrix& x)
{
  return {SI::intrinsic_errors(interp, w, x).edge_length.p99,
          SI::intrinsic_errors(interp, w, interp.linear_blend(w)).edge_length.p99};
}

/// A soup of the faces and points of `mesh` (Surface_mesh indices).
void soup_of(const Mesh& mesh, std::vector<Point>& points, std::vector<std::array<std::size_t, 3> >& faces)
{
  points.clear();
  faces.clear();
  for(Mesh::Vertex_index v : mesh.vertices())
    points.push_back(mesh.point(v));
  for(Mesh::Face_index f : mesh.faces())
  {
    std::array<std::size_t, 3> t;
    std::size_t k = 0;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t[k++] = static_cast<std::size_t>(v.idx());
    faces.push_back(t);
  }
}

/// One mesh holding two separate spheres scaled by (sx, 1, sz), the second one shifted
/// by 4 along x. The combinatorics do not depend on the scaling.
Mesh two_spheres(double sx, double sz)
{
  Mesh sphere;
  SI::make_sphere(sphere, 8, 10, 1, sx, 1, sz);
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3> > faces;
  soup_of(sphere, points, faces);
  const std::size_t n = points.size(), nf = faces.size();
  for(std::size_t i = 0; i < n; ++i)
    points.push_back(Point(points[i].x() + 4, points[i].y(), points[i].z()));
  for(std::size_t f = 0; f < nf; ++f)
    faces.push_back({faces[f][0] + n, faces[f][1] + n, faces[f][2] + n});
  Mesh out;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, out);
  return out;
}

/// The checks of the small_meshes suite for one pair of poses.
void check_small_pair(const std::vector<Mesh>& poses)
{
  const Interpolation interp(poses);
  const Point_matrix p1 = points_of(poses[0]);
  const double diag = diagonal_of(p1);
  const std::vector<double> half{0.5, 0.5};

  const Point_matrix x = interp.interpolate(half);
  BOOST_TEST(x.rows() == p1.rows());
  BOOST_TEST(x.allFinite());

  const double reproduction = max_distance(interp.interpolate({1, 0}), p1);
  BOOST_TEST(reproduction <= 1e-9 * diag, "t=0 error " << reproduction << ", diagonal " << diag);

  const std::array<double, 2> e = edge_p99_and_linear(interp, half, x);
  BOOST_TEST((e[0] < e[1] || e[0] <= 1e-6),
             "edge-length p99 " << e[0] << " vs linear blend " << e[1]);
  BOOST_TEST_MESSAGE("  t=0 error / diagonal " << reproduction / diag << ", edge p99 " << e[0]
                     << ", linear blend " << e[1]);
}

} // namespace

// =======================================================================================
BOOST_AUTO_TEST_SUITE(reproduction)

// Weights (1, 0) and (0, 1) give back each pose in place, as points and through the mesh
// overload (writing into a copy of pose 1).
void check_reproduces_both_poses(const std::vector<Mesh>& poses)
{
  const Interpolation interp(poses);
  for(std::size_t p = 0; p < 2; ++p)
  {
    const Point_matrix ref = points_of(poses[p]);
    const double diag = diagonal_of(ref);
    const std::vector<double> w = p == 0 ? std::vector<double>{1, 0} : std::vector<double>{0, 1};
    const double err = max_distance(interp.interpolate(w), ref);
    BOOST_TEST(err <= 1e-9 * diag, "pose " << p + 1 << ": max error " << err << ", diagonal " << diag);
    BOOST_TEST_MESSAGE("  reproduction of pose " << p + 1 << ": error / diagonal " << err / diag);

    Mesh out = poses[0];
    interp.interpolate(w, out);
    const double err_mesh = max_distance(points_of(out), ref);
    BOOST_TEST(err_mesh <= 1e-9 * diag, "pose " << p + 1 << " (mesh output): max error " << err_mesh);
  }
}

BOOST_AUTO_TEST_CASE(tube_and_helix)
{
  SI::Tube_parameters straight;
  check_reproduces_both_poses(SI::tube_and_helix<Mesh>(straight, 3));
}

BOOST_AUTO_TEST_CASE(bent_tori)
{
  std::vector<Mesh> poses(2);
  SI::make_torus(poses[0], 24, 12, 1, 0.3, 0.1);
  SI::make_torus(poses[1], 24, 12, 1, 0.3, 0.4);
  check_reproduces_both_poses(poses);
}

// Larger leaves (named parameter leaf_faces): fewer nodes, the poses still reproduced, and
// the hierarchy alone still within the helix bounds of `helix_fidelity`.
BOOST_AUTO_TEST_CASE(larger_leaves)
{
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(SI::Tube_parameters(), 3);
  const Interpolation paper(poses, SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None)));
  const Interpolation larger(
    poses, SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None)).leaf_faces(48));
  BOOST_TEST(larger.hierarchy().nodes().size() * 4 < paper.hierarchy().nodes().size());
  for(const SI::Patch_node& node : larger.hierarchy().nodes())
    if(node.children.empty() && node.parent >= 0)
      BOOST_TEST(node.faces.size() < 48u);
  for(std::size_t p = 0; p < 2; ++p)
  {
    const std::vector<double> w = p == 0 ? std::vector<double>{1, 0} : std::vector<double>{0, 1};
    const Point_matrix ref = points_of(poses[p]);
    BOOST_TEST(max_distance(larger.interpolate(w), ref) <= 1e-9 * diagonal_of(ref));
  }
  const std::vector<double> w{0.5, 0.5};
  const SI::Intrinsic_errors e = SI::intrinsic_errors(larger, w, larger.interpolate(w));
  BOOST_TEST(e.edge_length.p99 <= 0.005, "edge-length p99 " << e.edge_length.p99);
  BOOST_TEST(e.dihedral_degrees.p99 <= 0.5, "dihedral p99 (degrees) " << e.dihedral_degrees.p99);
}

// The hierarchy's defaults: the wide hierarchy for refined meshes of at least
// Patch_hierarchy_settings::wide_from_faces faces, the paper's otherwise; a setting given by
// name wins over its default, the other keeps its own.
BOOST_AUTO_TEST_CASE(hierarchy_defaults_follow_the_face_count_and_the_refinement)
{
  typedef SI::Patch_hierarchy_settings Settings;
  const std::size_t wide = Settings::wide_from_faces;
  auto is = [](const Settings& s, int m, int leaf) { return s.patches_per_node == m && s.leaf_faces == leaf; };
  BOOST_TEST(is(Settings::defaults_for(wide - 1, true), 6, 0));
  BOOST_TEST(is(Settings::defaults_for(wide, true), 24, 192));
  BOOST_TEST(is(Settings::defaults_for(wide, false), 6, 0));
  BOOST_TEST(is(Settings::defaults_for(wide, true).with(8, std::nullopt), 8, 192));
  BOOST_TEST(is(Settings::defaults_for(wide, true).with(std::nullopt, 0), 24, 0));
  BOOST_TEST(is(Settings::defaults_for(wide, true).with(std::nullopt, std::nullopt), 24, 192));

  std::vector<Mesh> small(2);
  SI::make_torus(small[0], 24, 12, 1, 0.3, 0.1);
  SI::make_torus(small[1], 24, 12, 1, 0.3, 0.4);
  BOOST_TEST(is(Interpolation(small).hierarchy().settings(), 6, 0));

  std::vector<Mesh> large(2); // 100 x 100 quads, 20,000 faces
  SI::make_torus(large[0], 100, 100, 1, 0.3, 0.1);
  SI::make_torus(large[1], 100, 100, 1, 0.3, 0.4);
  BOOST_TEST(num_faces(large[0]) == wide);
  const auto refined = SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::Wedge, 1));
  const Interpolation defaults(large, refined);
  BOOST_TEST(is(defaults.hierarchy().settings(), 24, 192));
  for(const SI::Patch_node& node : defaults.hierarchy().nodes())
  {
    BOOST_TEST(node.children.size() <= 24u);
    if(node.children.empty() && node.parent >= 0)
      BOOST_TEST(node.faces.size() < 192u);
  }
  const Point_matrix ref = points_of(large[1]);
  BOOST_TEST(max_distance(defaults.interpolate({0, 1}), ref) <= 1e-9 * diagonal_of(ref));
  BOOST_TEST(is(Interpolation(large, refined.patches_per_node(8)).hierarchy().settings(), 8, 192));
  const SI::Selectable_refinement none(SI::Refinement_method::None);
  const SI::Selectable_refinement no_iterations(SI::Selectable_refinement::default_method, 0);
  BOOST_TEST(is(Interpolation(large, SIP::refinement_policy(none)).hierarchy().settings(), 6, 0));
  BOOST_TEST(is(Interpolation(large, SIP::refinement_policy(no_iterations)).hierarchy().settings(), 6, 0));
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(rigid_invariance)

BOOST_AUTO_TEST_CASE(moved_pose)
{
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(tube(8, 40, 0), 3);
  const Eigen::Matrix3d R = test_rotation();
  const Eigen::Vector3d t(3, -2, 5);
  const Interpolation interp(poses);
  // Move pose 2, then pose 1, rigidly.
  for(std::size_t moved = 0; moved < 2; ++moved)
  {
    std::vector<Mesh> moved_poses = poses;
    move_rigidly(moved_poses[moved], R, t);
    const Interpolation moved_interp(moved_poses);
    for(double s : {0.3, 0.5})
    {
      const std::vector<double> w{1 - s, s};
      const Point_matrix x = interp.interpolate(w);
      const Point_matrix y = moved_interp.interpolate(w);
      const double diag = diagonal_of(x);
      BOOST_TEST(y.allFinite());
      const double rms = SI::aligned_rms_distance(y, x);
      const double worst = aligned_max_distance(y, x);
      BOOST_TEST(rms <= 1e-8 * diag, "pose " << moved + 1 << " moved, t=" << s << ": aligned rms " << rms);
      BOOST_TEST(worst <= 1e-8 * diag, "pose " << moved + 1 << " moved, t=" << s << ": aligned max " << worst);
      BOOST_TEST_MESSAGE("  pose " << moved + 1 << " moved, t=" << s << ": aligned rms / diagonal " << rms / diag
                         << ", aligned max / diagonal " << worst / diag);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(identical_poses)

BOOST_AUTO_TEST_CASE(helix_twice)
{
  std::vector<Mesh> poses(2);
  SI::make_tube(poses[0], tube(8, 40, 2));
  poses[1] = poses[0];
  const Interpolation interp(poses);
  const Point_matrix ref = points_of(poses[0]);
  const double diag = diagonal_of(ref);
  for(double s : {-0.5, 0.0, 0.5, 1.0, 2.0})
  {
    const Point_matrix x = interp.interpolate({1 - s, s});
    const double err = max_distance(x, ref);
    BOOST_TEST(err <= 1e-9 * diag, "t=" << s << ": max error " << err << ", diagonal " << diag);
    BOOST_TEST_MESSAGE("  identical poses, t=" << s << ": error / diagonal " << err / diag);
  }
}

BOOST_AUTO_TEST_CASE(torus_twice)
{
  std::vector<Mesh> poses(2);
  SI::make_torus(poses[0], 16, 8, 1, 0.3, 0.3);
  poses[1] = poses[0];
  const Interpolation interp(poses);
  const Point_matrix ref = points_of(poses[0]);
  const double diag = diagonal_of(ref);
  for(double s : {-0.5, 0.5, 2.0})
  {
    const double err = max_distance(interp.interpolate({1 - s, s}), ref);
    BOOST_TEST(err <= 1e-9 * diag, "t=" << s << ": max error " << err << ", diagonal " << diag);
    BOOST_TEST_MESSAGE("  identical poses, t=" << s << ": error / diagonal " << err / diag);
  }
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(helix_fidelity)

BOOST_AUTO_TEST_CASE(tube_to_three_turn_helix)
{
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(SI::Tube_parameters(), 3);
  const Interpolation interp(poses);
  const std::vector<double> w{0.5, 0.5};
  const Point_matrix x = interp.interpolate(w);
  BOOST_TEST(x.rows() == 1200);
  BOOST_TEST(x.allFinite());

  const SI::Intrinsic_errors e = SI::intrinsic_errors(interp, w, x);
  BOOST_TEST(e.nonfinite_coordinates == 0u);
  BOOST_TEST(e.edge_length.p99 <= 0.005, "edge-length p99 " << e.edge_length.p99);
  BOOST_TEST(e.dihedral_degrees.p99 <= 0.5, "dihedral p99 (degrees) " << e.dihedral_degrees.p99);

  const SI::Intrinsic_errors linear = SI::intrinsic_errors(interp, w, interp.linear_blend(w));
  BOOST_TEST(e.edge_length.p99 <= 0.1 * linear.edge_length.p99,
             "edge-length p99 " << e.edge_length.p99 << " vs linear blend " << linear.edge_length.p99);
  BOOST_TEST_MESSAGE("helix t=0.5: edge p99 " << e.edge_length.p99 << ", dihedral p99 " << e.dihedral_degrees.p99
                     << " deg, linear edge p99 " << linear.edge_length.p99);
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(small_meshes)

BOOST_AUTO_TEST_CASE(single_triangle)
{
  std::vector<Mesh> poses(2);
  SI::make_triangle_strip(poses[0], 1);
  SI::make_triangle_strip(poses[1], 1);
  // Pose 2: the apex moved (same combinatorics, other lengths).
  poses[1].point(Mesh::Vertex_index(2)) = Point(0.3, 1.5, 0.4);
  check_small_pair(poses);
}

BOOST_AUTO_TEST_CASE(two_triangle_strip)
{
  std::vector<Mesh> poses(2);
  SI::make_triangle_strip(poses[0], 2, 0.3);
  SI::make_triangle_strip(poses[1], 2, 1.2);
  check_small_pair(poses);
}

BOOST_AUTO_TEST_CASE(open_tube)
{
  check_small_pair(SI::tube_and_helix<Mesh>(tube(8, 30, 0), 1));
}

BOOST_AUTO_TEST_CASE(sphere)
{
  std::vector<Mesh> poses(2);
  SI::make_sphere(poses[0], 12, 16, 1, 1.5, 1, 0.7);
  SI::make_sphere(poses[1], 12, 16, 1, 0.8, 1, 1.4);
  check_small_pair(poses);
}

BOOST_AUTO_TEST_CASE(torus)
{
  std::vector<Mesh> poses(2);
  SI::make_torus(poses[0], 24, 12, 1, 0.3, 0);
  SI::make_torus(poses[1], 24, 12, 1, 0.3, 0.3);
  check_small_pair(poses);
}

BOOST_AUTO_TEST_CASE(two_components)
{
  std::vector<Mesh> poses{two_spheres(1.5, 0.7), two_spheres(0.8, 1.4)};
  BOOST_TEST_REQUIRE(poses[0].number_of_vertices() == poses[1].number_of_vertices());
  const Interpolation interp(poses);
  BOOST_TEST(interp.hierarchy().roots().size() == 2u);
  check_small_pair(poses);
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(multiple_poses)

void check_poses(const std::vector<Mesh>& poses, const std::vector<double>& w)
{
  const std::size_t k = poses.size();
  const Interpolation interp(poses);
  BOOST_TEST(interp.number_of_poses() == k);
  const Point_matrix x = interp.interpolate(w);
  BOOST_TEST(x.allFinite());

  std::vector<double> last(k, 0.);
  last.back() = 1;
  const Point_matrix ref = points_of(poses.back());
  const double diag = diagonal_of(ref);
  const double err = max_distance(interp.interpolate(last), ref);
  BOOST_TEST(err <= 1e-9 * diag, "pose " << k << ": max error " << err << ", diagonal " << diag);

  const std::array<double, 2> e = edge_p99_and_linear(interp, w, x);
  BOOST_TEST(e[0] < e[1], "edge-length p99 " << e[0] << " vs linear blend " << e[1]);
  BOOST_TEST_MESSAGE("  " << k << " poses: last-pose error / diagonal " << err / diag << ", edge p99 " << e[0]
                     << ", linear blend " << e[1]);
}

BOOST_AUTO_TEST_CASE(three_tubes)
{
  std::vector<Mesh> poses(3);
  for(int p = 0; p < 3; ++p)
    SI::make_tube(poses[p], tube(8, 40, p));
  check_poses(poses, {0.2, 0.3, 0.5});
}

BOOST_AUTO_TEST_CASE(four_tubes)
{
  std::vector<Mesh> poses(4);
  for(int p = 0; p < 4; ++p)
    SI::make_tube(poses[p], tube(8, 40, p));
  check_poses(poses, {0.1, 0.2, 0.3, 0.4});
}

BOOST_AUTO_TEST_CASE(three_bent_tori)
{
  std::vector<Mesh> poses(3);
  for(int p = 0; p < 3; ++p)
    SI::make_torus(poses[p], 24, 12, 1, 0.3, 0.15 * p);
  check_poses(poses, {0.2, 0.3, 0.5});
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
// The core on matrices: the constructor from positions and faces, the mesh adapters over
// it, the policy bundle, optional hierarchy settings, and the normalised members.
BOOST_AUTO_TEST_SUITE(matrix_core)

// The poses of `meshes` as matrices and their faces.
void matrices_of(const std::vector<Mesh>& meshes, std::vector<Point_matrix>& points,
                 std::vector<std::array<int, 3> >& faces)
{
  points.clear();
  for(const Mesh& m : meshes)
    points.push_back(points_of(m));
  faces.clear();
  for(Mesh::Face_index f : meshes[0].faces())
  {
    std::array<int, 3> face{};
    int k = 0;
    for(Mesh::Vertex_index v : vertices_around_face(meshes[0].halfedge(f), meshes[0]))
      face[k++] = static_cast<int>(v.idx());
    faces.push_back(face);
  }
}

// Positions and faces give the frames of the meshes they come from, bit for bit, and one
// type serves Surface_mesh and Polyhedron_3 poses.
BOOST_AUTO_TEST_CASE(matrices_give_the_frames_of_their_meshes)
{
  const std::vector<Mesh> poses = tube_and_helix();
  std::vector<Point_matrix> points;
  std::vector<std::array<int, 3> > faces;
  matrices_of(poses, points, faces);
  const Interpolation from_meshes(poses);
  const Interpolation from_matrices(points, faces);
  for(double t : {-0.25, 0.3, 1.})
    BOOST_TEST((from_matrices.interpolate({1 - t, t}) == from_meshes.interpolate({1 - t, t})));
  static_assert(
    std::is_same<SI::Multiscale_interpolation<>, SI::Multiscale_interpolation<SI::Default_policies> >::value,
    "one type for the defaults");
}

// The matrix constructor checks what reading a mesh checks.
BOOST_AUTO_TEST_CASE(matrices_are_checked)
{
  const std::vector<Mesh> poses = tube_and_helix();
  std::vector<Point_matrix> points;
  std::vector<std::array<int, 3> > faces;
  matrices_of(poses, points, faces);
  BOOST_CHECK_THROW(Interpolation({points[0]}, faces), SI::Invalid_input);
  BOOST_CHECK_THROW(Interpolation({points[0], Point_matrix(points[0].topRows(10))}, faces), SI::Invalid_input);
  std::vector<Point_matrix> nan = points;
  nan[1](3, 1) = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(Interpolation(nan, faces), SI::Invalid_input);
  std::vector<std::array<int, 3> > outside = faces;
  outside[0][2] = static_cast<int>(points[0].rows());
  BOOST_CHECK_THROW(Interpolation(points, outside), SI::Invalid_input);
  BOOST_CHECK_THROW(Interpolation(points, {}), SI::Invalid_input);
}

// An empty std::optional is the default; a given one is the value.
BOOST_AUTO_TEST_CASE(optional_hierarchy_settings)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const std::optional<int> none;
  const Interpolation defaults(poses, SIP::patches_per_node(none).leaf_faces(none));
  BOOST_TEST((defaults.interpolate({0.5, 0.5}) == Interpolation(poses).interpolate({0.5, 0.5})));
  const Interpolation eight(poses, SIP::patches_per_node(std::optional<int>(8)));
  BOOST_TEST((eight.interpolate({0.5, 0.5}) == Interpolation(poses, SIP::patches_per_node(8)).interpolate({0.5, 0.5})));
  BOOST_CHECK_THROW(Interpolation(poses, SIP::patches_per_node(std::optional<int>(1))), SI::Invalid_input);
}

// The normalised members are the pose-unit ones scaled by the exact power of two.
BOOST_AUTO_TEST_CASE(normalised_members_scale_exactly)
{
  std::vector<Mesh> poses = tube_and_helix();
  for(Mesh& m : poses)
    for(Mesh::Vertex_index v : m.vertices())
      m.point(v) = Point(m.point(v).x() * 1e3, m.point(v).y() * 1e3, m.point(v).z() * 1e3);
  const Interpolation interpolation(poses);
  BOOST_TEST(interpolation.normalisation_exponent() != 0);
  const SI::Checked_weights w({0.4, 0.6}, 2);
  BOOST_TEST((interpolation.in_pose_units(interpolation.normalised_frame(w)) == interpolation.interpolate({0.4, 0.6})));
  BOOST_TEST((interpolation.in_pose_units(interpolation.normalised_unrefined_frame(w)) ==
              interpolation.unrefined_frame({0.4, 0.6})));
  BOOST_TEST((interpolation.in_normalised_units(interpolation.linear_blend({0.4, 0.6})) ==
              interpolation.normalised_linear_blend(w)));
  const SI::Intrinsic_targets targets = interpolation.targets({0.4, 0.6});
  const SI::Intrinsic_targets normalised = interpolation.normalised_targets(w);
  BOOST_TEST(normalised.dihedral_angles == targets.dihedral_angles);
  for(std::size_t e = 0; e < targets.edge_lengths.size(); ++e)
    BOOST_TEST(std::ldexp(normalised.edge_lengths[e], interpolation.normalisation_exponent()) ==
               targets.edge_lengths[e]);
  BOOST_CHECK_THROW(SI::Checked_weights({0.4, 0.7}, 2), SI::Invalid_input);
  BOOST_CHECK_THROW(interpolation.normalised_frame(SI::Checked_weights({0.2, 0.3, 0.5}, 3)), SI::Invalid_input);
}

// write_frame() writes a frame through a point map, as interpolate(weights, mesh) does.
BOOST_AUTO_TEST_CASE(write_frame_writes_the_points)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const Interpolation interpolation(poses);
  Mesh a = poses[0], b = poses[0];
  interpolation.interpolate({0.5, 0.5}, a);
  SI::write_frame(interpolation.interpolate({0.5, 0.5}), b);
  BOOST_TEST((points_of(a) == points_of(b)));
  Mesh small;
  SI::make_triangle_strip(small, 2, 0.);
  BOOST_CHECK_THROW(SI::write_frame(interpolation.interpolate({0.5, 0.5}), small), SI::Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(determinism)

BOOST_AUTO_TEST_CASE(same_seed_is_bit_identical)
{
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(tube(8, 40, 0), 3);
  const std::vector<double> w{0.6, 0.4};
  const Interpolation a(poses, SIP::random_seed(5u));
  const Interpolation b(poses, SIP::random_seed(5u));
  const Point_matrix xa = a.interpolate(w);
  BOOST_TEST((xa == b.interpolate(w)));
  BOOST_TEST((xa == a.interpolate(w)));

  // Another seed: another hierarchy, still a valid result.
  const Interpolation c(poses, SIP::random_seed(12345u));
  const Point_matrix xc = c.interpolate(w);
  BOOST_TEST(xc.allFinite());
  const std::array<double, 2> e = edge_p99_and_linear(c, w, xc);
  BOOST_TEST(e[0] < e[1], "edge-length p99 " << e[0] << " vs linear blend " << e[1]);
  const double diag = diagonal_of(points_of(poses[0]));
  BOOST_TEST(max_distance(c.interpolate({1, 0}), points_of(poses[0])) <= 1e-9 * diag);
}

// The same tube pair in another mesh type (or kernel) gives the Surface_mesh result to 1e-12,
// both as returned points and as points written into an output mesh.
template <class OtherMesh>
void check_agrees_with_surface_mesh(const char* label)
{
  const SI::Tube_parameters straight = tube(8, 40, 0), wound = tube(8, 40, 3);
  std::vector<Mesh> sm(2);
  SI::make_tube(sm[0], straight);
  SI::make_tube(sm[1], wound);
  std::vector<OtherMesh> other(2);
  SI::make_tube(other[0], straight);
  SI::make_tube(other[1], wound);

  const std::vector<double> w{0.3, 0.7};
  const Point_matrix xs = Interpolation(sm).interpolate(w);
  const SI::Multiscale_interpolation<> other_interp(other);
  const Point_matrix xo = other_interp.interpolate(w);
  const double diag = diagonal_of(xs);
  const double err = max_distance(xs, xo);
  BOOST_TEST(err <= 1e-12 * diag, label << ": max difference " << err);
  BOOST_TEST_MESSAGE("  " << label << ": difference / diagonal " << err / diag);

  OtherMesh out = other[0];
  other_interp.interpolate(w, out);
  const double err_out = max_distance(xs, points_of(out));
  BOOST_TEST(err_out <= 1e-12 * diag, label << " output mesh: max difference " << err_out);
}

BOOST_AUTO_TEST_CASE(surface_mesh_and_polyhedron_agree)
{
  check_agrees_with_surface_mesh<Polyhedron>("Surface_mesh vs Polyhedron_3");
}

BOOST_AUTO_TEST_CASE(epick_and_simple_cartesian_agree)
{
  check_agrees_with_surface_mesh<Epick_mesh>("Epick vs Simple_cartesian");
}

BOOST_AUTO_TEST_CASE(free_function_equals_class)
{
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(tube(8, 40, 0), 3);
  const std::vector<double> w{0.4, 0.6};
  const auto np = SIP::patches_per_node(8).registration_policy(SI::Williams_bennamoun_registration(2)).random_seed(7u);
  const Point_matrix expected = Interpolation(poses, np).interpolate(w);
  BOOST_TEST(expected.allFinite());

  Mesh out; // empty: becomes a copy of pose 1
  SI::interpolate(poses, w, out, np);
  BOOST_TEST(out.number_of_vertices() == poses[0].number_of_vertices());
  BOOST_TEST(out.number_of_faces() == poses[0].number_of_faces());
  BOOST_TEST((points_of(out) == expected));

  // A non-empty output mesh is written in place.
  Mesh out2 = poses[1];
  SI::interpolate(poses, w, out2, np);
  BOOST_TEST((points_of(out2) == expected));

  // Default parameters.
  Mesh out3;
  SI::interpolate(poses, w, out3);
  BOOST_TEST((points_of(out3) == Interpolation(poses).interpolate(w)));
}

BOOST_AUTO_TEST_CASE(named_parameters)
{
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(tube(8, 40, 0), 3);
  const std::vector<double> w{0.5, 0.5};

  // A chain of Shape_interpolation parameters.
  const Interpolation chained(
    poses, SIP::patches_per_node(8).registration_policy(SI::Williams_bennamoun_registration(2)).random_seed(7u));
  const Point_matrix x_chained = chained.interpolate(w);
  BOOST_TEST(x_chained.allFinite());

  // A plain CGAL pack is accepted and means the same as the Shape_interpolation one.
  const Interpolation cgal_seed(poses, CGAL::parameters::random_seed(7u));
  const Interpolation si_seed(poses, SIP::random_seed(7u));
  const Point_matrix x_cgal = cgal_seed.interpolate(w);
  BOOST_TEST(x_cgal.allFinite());
  BOOST_TEST((x_cgal == si_seed.interpolate(w)));

  // Identity start of the registration.
  const Interpolation identity(
    poses, SIP::registration_policy(SI::Williams_bennamoun_registration(4, SI::Registration_start::Identity)));
  const Point_matrix x_identity = identity.interpolate(w);
  BOOST_TEST(x_identity.rows() == x_chained.rows());
  BOOST_TEST(x_identity.allFinite());
  const Interpolation identity_chained(
    poses, SIP::registration_policy(SI::Williams_bennamoun_registration(20, SI::Registration_start::Identity))
             .patches_per_node(4));
  BOOST_TEST(identity_chained.interpolate(w).allFinite());
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(bad_input)

BOOST_AUTO_TEST_CASE(different_vertex_counts)
{
  std::vector<Mesh> poses(2);
  SI::make_tube(poses[0], tube(8, 40, 0));
  SI::make_tube(poses[1], tube(8, 41, 0));
  BOOST_CHECK_THROW(Interpolation{poses}, SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(different_combinatorics)
{
  // Same vertex count, different faces: 8 x 40 and 10 x 32 tubes (320 vertices each).
  std::vector<Mesh> tubes(2);
  SI::make_tube(tubes[0], tube(8, 40, 0));
  SI::make_tube(tubes[1], tube(10, 32, 0));
  BOOST_TEST_REQUIRE(tubes[0].number_of_vertices() == tubes[1].number_of_vertices());
  BOOST_CHECK_THROW(Interpolation{tubes}, SI::Invalid_input);

  // Same vertex and face counts, faces on other vertex indices: a sphere and the same
  // sphere with two vertex labels swapped (same geometry).
  Mesh sphere;
  SI::make_sphere(sphere);
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3> > faces;
  soup_of(sphere, points, faces);
  const std::size_t a = 0, b = 5;
  std::swap(points[a], points[b]);
  for(std::array<std::size_t, 3>& f : faces)
    for(std::size_t& v : f)
      v = v == a ? b : (v == b ? a : v);
  std::vector<Mesh> spheres(2);
  spheres[0] = sphere;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, spheres[1]);
  BOOST_TEST_REQUIRE(spheres[0].number_of_vertices() == spheres[1].number_of_vertices());
  BOOST_TEST_REQUIRE(spheres[0].number_of_faces() == spheres[1].number_of_faces());
  BOOST_CHECK_THROW(Interpolation{spheres}, SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(non_triangle_face)
{
  Mesh quad;
  const Mesh::Vertex_index v0 = quad.add_vertex(Point(0, 0, 0));
  const Mesh::Vertex_index v1 = quad.add_vertex(Point(1, 0, 0));
  const Mesh::Vertex_index v2 = quad.add_vertex(Point(1, 1, 0));
  const Mesh::Vertex_index v3 = quad.add_vertex(Point(0, 1, 0));
  BOOST_TEST_REQUIRE(quad.add_face(v0, v1, v2, v3) != Mesh::null_face());
  Mesh quad2 = quad;
  quad2.point(v2) = Point(1, 1, 0.5);
  const std::vector<Mesh> poses{quad, quad2};
  try
  {
    Interpolation interpolation(poses);
    BOOST_ERROR("a quad was accepted");
  }
  catch(const SI::Invalid_input& e)
  {
    // The message names the face and points to CGAL's triangulation.
    const std::string what = e.what();
    BOOST_TEST(what.find("face 0 is not a triangle") != std::string::npos, what);
    BOOST_TEST(what.find("CGAL::Polygon_mesh_processing::triangulate_faces()") != std::string::npos, what);
  }
}

BOOST_AUTO_TEST_CASE(empty_mesh)
{
  const std::vector<Mesh> empty(2);
  BOOST_CHECK_THROW(Interpolation{empty}, SI::Invalid_input);

  std::vector<Mesh> second_empty(2);
  SI::make_triangle_strip(second_empty[0], 2);
  BOOST_CHECK_THROW(Interpolation{second_empty}, SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(non_finite_coordinates)
{
  std::vector<Mesh> poses(2);
  SI::make_sphere(poses[0]);
  SI::make_sphere(poses[1], 12, 16, 1, 1.3, 1, 0.8);
  for(double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity()})
    for(std::size_t p = 0; p < 2; ++p)
    {
      std::vector<Mesh> broken = poses;
      broken[p].point(Mesh::Vertex_index(7)) = Point(0.1, bad, 0.2);
      BOOST_CHECK_THROW(Interpolation{broken}, SI::Invalid_input);
    }
}

BOOST_AUTO_TEST_CASE(bad_weights)
{
  std::vector<Mesh> poses(2);
  SI::make_triangle_strip(poses[0], 2, 0.3);
  SI::make_triangle_strip(poses[1], 2, 1.2);
  const Interpolation interp(poses);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  // Weight count different from the pose count.
  BOOST_CHECK_THROW(interp.interpolate({0.2, 0.3, 0.5}), SI::Invalid_input);
  BOOST_CHECK_THROW(interp.interpolate({1.0}), SI::Invalid_input);
  // Weights not summing to 1.
  BOOST_CHECK_THROW(interp.interpolate({0.5, 0.6}), SI::Invalid_input);
  BOOST_CHECK_THROW(interp.interpolate({0, 0}), SI::Invalid_input);
  // Non-finite weights.
  BOOST_CHECK_THROW(interp.interpolate({nan, 0.5}), SI::Invalid_input);
  BOOST_CHECK_THROW(interp.interpolate({nan, nan}), SI::Invalid_input);
  BOOST_CHECK_THROW(interp.interpolate({inf, -inf}), SI::Invalid_input);

  // The other entry points check the weights too.
  BOOST_CHECK_THROW(interp.linear_blend({0.5, 0.6}), SI::Invalid_input);
  BOOST_CHECK_THROW(interp.targets({0.2, 0.3, 0.5}), SI::Invalid_input);
  Mesh out = poses[0];
  BOOST_CHECK_THROW(interp.interpolate({0.5, 0.6}, out), SI::Invalid_input);
  Mesh free_out;
  BOOST_CHECK_THROW(SI::interpolate(poses, {0.2, 0.3, 0.5}, free_out), SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(too_few_poses)
{
  std::vector<Mesh> one(1);
  SI::make_triangle_strip(one[0], 2);
  BOOST_CHECK_THROW(Interpolation{one}, SI::Invalid_input);
  const std::vector<Mesh> none;
  BOOST_CHECK_THROW(Interpolation{none}, SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(invalid_parameters)
{
  std::vector<Mesh> poses(2);
  SI::make_triangle_strip(poses[0], 2, 0.3);
  SI::make_triangle_strip(poses[1], 2, 1.2);
  BOOST_CHECK_THROW(Interpolation(poses, SIP::patches_per_node(1)), SI::Invalid_input);
  BOOST_CHECK_THROW(Interpolation(poses, SIP::patches_per_node(0)), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::Williams_bennamoun_registration(-1), SI::Invalid_input);
  BOOST_CHECK_THROW(Interpolation(poses, SIP::leaf_faces(-1)), SI::Invalid_input);
  // The message names the parameter, the bound and the value.
  try
  {
    Interpolation(poses, SIP::patches_per_node(1));
  }
  catch(const SI::Invalid_input& e)
  {
    BOOST_TEST(std::string(e.what()) == "patches_per_node must be at least 2, got 1");
  }
}

// Weights beyond [-1e7, 1e7] are refused with a message naming the range; inside it, every
// frame is finite or the call throws Numerical_failure, with and without refinement.
BOOST_AUTO_TEST_CASE(weights_outside_the_supported_range)
{
  std::vector<Mesh> poses(3);
  SI::make_triangle_strip(poses[0], 6, 0.3);
  SI::make_triangle_strip(poses[1], 6, 1.2);
  SI::make_triangle_strip(poses[2], 6, -0.5);
  for(SI::Refinement_method method : {SI::Refinement_method::None, SI::Refinement_method::Wedge})
  {
    const Interpolation interp(poses, SIP::refinement_policy(SI::Selectable_refinement(method)));
    try
    {
      interp.interpolate({1e200, -1e200, 1});
      BOOST_ERROR("weights of 1e200 accepted");
    }
    catch(const SI::Invalid_input& e)
    {
      BOOST_TEST(std::string(e.what()).find("[-1e7, 1e7]") != std::string::npos, e.what());
    }
    BOOST_CHECK_THROW(interp.linear_blend({-2e7, 2e7, 1}), SI::Invalid_input);
    for(const std::vector<double>& w : {std::vector<double>{1e7, -1e7, 1}, std::vector<double>{-1e7 + 1, 0, 1e7}})
    {
      try
      {
        BOOST_TEST(interp.interpolate(w).allFinite());
      }
      catch(const SI::Numerical_failure&)
      {
      }
    }
  }
  BOOST_CHECK_THROW(SI::Selectable_refinement(static_cast<SI::Refinement_method>(77)), SI::Invalid_input);
}

// A Surface_mesh with removed but not collected elements is refused with a message that says
// what to do; after collect_garbage() it gives the frames of the clean mesh.
BOOST_AUTO_TEST_CASE(surface_mesh_with_garbage)
{
  const std::vector<Mesh> clean = SI::tube_and_helix<Mesh>(tube(8, 20, 0), 1);
  std::vector<Mesh> poses = clean;
  for(Mesh& pose : poses)
    pose.remove_vertex(pose.add_vertex(Point(0, 0, 0)));
  try
  {
    Interpolation interp(poses);
    BOOST_ERROR("a mesh with garbage accepted");
  }
  catch(const SI::Invalid_input& e)
  {
    BOOST_TEST(std::string(e.what()).find("collect_garbage()") != std::string::npos, e.what());
  }
  Mesh out = poses[0];
  BOOST_CHECK_THROW(Interpolation(clean).interpolate({0.5, 0.5}, out), SI::Invalid_input);
  for(Mesh& pose : poses)
    pose.collect_garbage();
  BOOST_TEST(max_distance(Interpolation(poses).interpolate({0.5, 0.5}), Interpolation(clean).interpolate({0.5, 0.5})) == 0);
}

// One vertex_point_map for several Surface_mesh poses (whose vertex indices coincide) would
// read the first pose's points for every pose: it is refused.
BOOST_AUTO_TEST_CASE(one_point_map_for_several_surface_meshes)
{
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(tube(8, 20, 0), 1);
  Mesh out;
  BOOST_CHECK_THROW(SI::interpolate(poses, {0.5, 0.5}, out, SIP::vertex_point_map(poses[0].points())),
                    SI::Invalid_input);
}

// read_pose() keeps the file's vertex order, and names the file and the defect of a bad one.
BOOST_AUTO_TEST_CASE(read_pose_keeps_the_order_and_names_defects)
{
  const Mesh_files files("read_pose");
  // Two triangles whose vertices are listed in an order no mesh builder would choose.
  const std::string good = files.write("good.off", "OFF\n4 2 0\n0 0 1\n1 0 0\n0 1 0\n1 1 0\n3 1 2 0\n3 1 3 2\n");
  Mesh mesh;
  SI::read_pose(good, mesh);
  BOOST_TEST(num_vertices(mesh) == 4u);
  BOOST_TEST(num_faces(mesh) == 2u);
  BOOST_TEST(points_of(mesh)(0, 2) == 1.0);
  BOOST_TEST(points_of(mesh)(3, 0) == 1.0);
  check_refused(files.write("segment.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1 # a segment\n"), {"fewer than 3"});
  // A vertex in no face is kept, in its place.
  SI::read_pose(files.write("isolated.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n3 0 1 2\n"), mesh);
  BOOST_TEST(num_vertices(mesh) == 4u);
  BOOST_TEST(num_faces(mesh) == 1u);
  BOOST_TEST(points_of(mesh)(3, 1) == 5.0);
  check_refused(files.write("flipped.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n"),
                {"oriented manifold"});
  check_refused((files.folder / "missing.off").string(), {"no such file"});
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(degenerate_geometry)

const std::vector<double> degenerate_times{0, 0.5, 1, 2, -1};

/// Interpolates `poses` at every time of `degenerate_times`; every result must be finite.
std::vector<Point_matrix> finite_frames(const std::vector<Mesh>& poses, const char* label)
{
  const Interpolation interp(poses);
  std::vector<Point_matrix> frames;
  for(double t : degenerate_times)
  {
    frames.push_back(interp.interpolate({1 - t, t}));
    BOOST_TEST(frames.back().allFinite(), label << ", t = " << t);
  }
  return frames;
}

/// `mesh` with every point p moved to s p + (d, d, d).
Mesh scaled(Mesh mesh, double s, double d)
{
  for(Mesh::Vertex_index v : mesh.vertices())
  {
    const Point& p = mesh.point(v);
    mesh.point(v) = Point(s * p.x() + d, s * p.y() + d, s * p.z() + d);
  }
  return mesh;
}

// Scaling and translating both poses moves every frame the same way: the pipeline has no
// absolute length scale (coordinates 1e-6 and 1e6, translations by 1e6).
BOOST_AUTO_TEST_CASE(scaled_and_translated_poses)
{
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(tube(8, 30, 0), 1);
  const std::vector<Point_matrix> reference = finite_frames(poses, "unscaled");
  const double d = diagonal_of(reference[0]);
  for(const std::array<double, 2>& st : {std::array<double, 2>{1e-6, 0}, std::array<double, 2>{1e6, 0},
                                         std::array<double, 2>{1, 1e6}})
  {
    const std::vector<Point_matrix> frames =
      finite_frames({scaled(poses[0], st[0], st[1]), scaled(poses[1], st[0], st[1])}, "scaled");
    for(std::size_t f = 0; f < frames.size(); ++f)
    {
      const Point_matrix back = (frames[f].array() - st[1]) / st[0];
      BOOST_TEST(max_distance(back, reference[f]) <= 1e-6 * d,
                 "scale " << st[0] << ", shift " << st[1] << ", t = " << degenerate_times[f] << ": "
                          << max_distance(back, reference[f]) / d);
    }
  }
}

// The numerics do not depend on the poses' size: at every scale of the supported range
// (the largest coordinate magnitude in [1e-150, 1e50]) the frames of every refinement, the
// unrefined frame, the frames along a path, the targets and the errors equal the unit-scale
// ones scaled, to 1e-9 relative; a largest magnitude below the range is refused, naming it.
BOOST_AUTO_TEST_CASE(results_do_not_depend_on_the_scale)
{
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(tube(8, 30, 0), 1);
  auto scaled_poses = [&](double s) {
    return std::vector<Mesh>{scaled(poses[0], s, 0), scaled(poses[1], s, 0)};
  };
  const std::vector<std::vector<double> > weights{{0.5, 0.5}, {-0.3, 1.3}, {1.2, -0.2}};
  struct Results
  {
    std::vector<Point_matrix> frames;
    std::vector<double> lengths, energies, volumes;
  };
  auto results = [&](const std::vector<Mesh>& p) {
    Results r;
    for(SI::Refinement_method method : {SI::Refinement_method::None, SI::Refinement_method::Wedge,
                                        SI::Refinement_method::Wedge_then_gauss_newton})
    {
      const Interpolation interp(p, SIP::refinement_policy(SI::Selectable_refinement(method)));
      for(const std::vector<double>& w : weights)
      {
        r.frames.push_back(interp.interpolate(w));
        const SI::Intrinsic_errors errors = SI::intrinsic_errors(interp, w, r.frames.back());
        r.energies.push_back(errors.energy);
        r.volumes.push_back(errors.volume_relative);
      }
    }
    const Interpolation interp(p);
    r.frames.push_back(interp.unrefined_frame(weights[1]));
    const std::vector<Point_matrix> path = interp.interpolate_frames({{1, 0}, {0.5, 0.5}, {0, 1}, {-0.25, 1.25}});
    r.frames.insert(r.frames.end(), path.begin(), path.end());
    r.lengths = interp.targets(weights[1]).edge_lengths;
    return r;
  };
  const Results unit = results(poses);
  const double size = SI::internal::largest_finite_magnitude(points_of(poses[0]));
  for(double s : {1.01e-150 / size, 1e-80, 1e-20, 1e20, 0.99e50 / size})
  {
    const Results r = results(scaled_poses(s));
    double worst = 0;
    for(std::size_t f = 0; f < unit.frames.size(); ++f)
    {
      const double d = max_distance(r.frames[f] / s, unit.frames[f]) / diagonal_of(unit.frames[f]);
      BOOST_TEST(d <= 1e-9, "scale " << s << ", frame " << f << ": " << d);
      worst = (std::max)(worst, d);
    }
    BOOST_TEST_MESSAGE("  scale " << s << ": largest distance to the unit-scale frames / diagonal " << worst);
    for(std::size_t e = 0; e < unit.lengths.size(); ++e)
      BOOST_TEST(r.lengths[e] / s == unit.lengths[e], boost::test_tools::tolerance(1e-12));
    for(std::size_t i = 0; i < unit.energies.size(); ++i)
    {
      BOOST_TEST(r.energies[i] == unit.energies[i], boost::test_tools::tolerance(1e-9));
      BOOST_TEST(std::abs(r.volumes[i] - unit.volumes[i]) <= 1e-9, "relative volume error " << r.volumes[i]);
    }
  }
  try
  {
    Interpolation interp(scaled_poses(1e-152 / size));
    BOOST_ERROR("no exception below the supported range");
  }
  catch(const SI::Invalid_input& e)
  {
    BOOST_TEST(std::string(e.what()).find("below the supported range [1e-150, 1e50]") != std::string::npos, e.what());
  }
}

// Degenerate second poses: a pose collapsed to a point, a pose flattened onto a line, two
// vertices at one position (zero-length edges, zero-area faces), a third of the vertices
// flattened into a plane (needles and folds), a sphere flattened into a disc. Every frame is
// finite, and the weights of either pose give it exactly.
BOOST_AUTO_TEST_CASE(degenerate_poses_give_finite_frames)
{
  const std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(tube(8, 30, 0), 1);
  Mesh point = scaled(poses[1], 0, 0.5);
  Mesh line = poses[1], duplicate = poses[1], flattened = poses[1];
  for(Mesh::Vertex_index v : line.vertices())
    line.point(v) = Point(line.point(v).x(), 0, 0);
  duplicate.point(Mesh::Vertex_index(1)) = duplicate.point(Mesh::Vertex_index(0));
  for(Mesh::Vertex_index v : flattened.vertices())
    if(v.idx() % 3 == 0)
      flattened.point(v) = Point(flattened.point(v).x(), flattened.point(v).y(), 0);
  std::vector<Mesh> spheres(2);
  SI::make_sphere(spheres[0], 8, 12);
  SI::make_sphere(spheres[1], 8, 12, 1, 1, 1, 0);
  const std::vector<std::pair<std::vector<Mesh>, const char*> > pairs{
    {{poses[0], point}, "pose collapsed to a point"}, {{poses[0], line}, "pose on a line"},
    {{poses[0], duplicate}, "duplicate vertex positions"}, {{poses[0], flattened}, "flattened vertices"},
    {spheres, "flattened sphere"}};
  for(const auto& [pair, label] : pairs)
  {
    finite_frames(pair, label);
    // The weights of a pose give the pose exactly, with and without refinement.
    for(SI::Refinement_method method : {SI::Refinement_method::None, SI::Selectable_refinement::default_method})
    {
      const Interpolation interpolation(pair, SI::parameters::refinement_policy(SI::Selectable_refinement(method)));
      for(std::size_t p = 0; p < 2; ++p)
        BOOST_TEST((interpolation.interpolate({p == 0 ? 1. : 0., p == 1 ? 1. : 0.}) - points_of(pair[p]))
                       .cwiseAbs()
                       .maxCoeff() == 0.,
                   label << ", pose " << p + 1 << ", " << SI::refinement_method_name(method));
    }
  }
  const std::vector<Point_matrix> same = finite_frames({poses[0], poses[0]}, "coincident poses");
  for(const Point_matrix& x : same)
    BOOST_TEST(max_distance(x, same[0]) <= 1e-9 * diagonal_of(same[0]));
}

// Degenerate triangles in both poses: a zero-area face (a vertex on the line of two
// neighbours), a needle (a vertex 1e-9 of the diagonal from a neighbour), a vertex in no
// face. Every frame is finite, weights (1, 0) still return pose 1, and the free vertex
// follows the linear blend. An edge of zero length in both poses is rejected.
BOOST_AUTO_TEST_CASE(degenerate_triangles_in_every_pose)
{
  std::vector<Mesh> poses = SI::tube_and_helix<Mesh>(tube(8, 30, 0), 1);
  Mesh::Vertex_index free_vertex;
  for(Mesh& pose : poses)
  {
    const Point a = pose.point(Mesh::Vertex_index(0)), b = pose.point(Mesh::Vertex_index(1));
    pose.point(Mesh::Vertex_index(8)) = Point((a.x() + b.x()) / 2, (a.y() + b.y()) / 2, (a.z() + b.z()) / 2);
    const Point c = pose.point(Mesh::Vertex_index(20));
    pose.point(Mesh::Vertex_index(21)) = Point(c.x() + 1e-9, c.y(), c.z());
    free_vertex = pose.add_vertex(Point(&pose == &poses[0] ? 0. : 4., 1, 2));
  }
  const std::vector<Point_matrix> frames = finite_frames(poses, "degenerate triangles");
  std::vector<Mesh> zero_edge = poses; // vertices 0 and 1 share an edge: zero length in both poses
  for(Mesh& pose : zero_edge)
    pose.point(Mesh::Vertex_index(1)) = pose.point(Mesh::Vertex_index(0));
  BOOST_CHECK_THROW(Interpolation{zero_edge}, SI::Invalid_input);
  const Point_matrix p1 = points_of(poses[0]);
  BOOST_TEST(max_distance(frames[0], p1) <= 1e-6 * diagonal_of(p1));
  for(std::size_t f = 0; f < frames.size(); ++f)
    BOOST_TEST(frames[f](free_vertex.idx(), 0) == 4 * degenerate_times[f], boost::test_tools::tolerance(1e-12));
}

// A grid of 20 x 20 squares over [0, 1] x [0, h], flat, or bent by z = 0.3 sin(pi x): for a
// small h, every face is a sliver whose height over its longest edge is about h.
Mesh sliver_grid(double h, bool bent)
{
  const int n = 20;
  Mesh mesh;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      const double x = double(i) / n;
      mesh.add_vertex(Point(x, h * j / n, bent ? 0.3 * std::sin(CGAL_PI * x) : 0.));
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      const Mesh::Vertex_index a(static_cast<Mesh::size_type>(j * (n + 1) + i)), b(a.idx() + 1),
        c(a.idx() + n + 1), d(a.idx() + n + 2);
      mesh.add_face(a, b, d);
      mesh.add_face(a, d, c);
    }
  return mesh;
}

// Slivers in every pose: down to a height of 2e-7 times the longest edge they are interpolated
// (their triangle inequality is repaired relative to their shortest side, not their
// perimeter); thinner in every pose, the edge lengths no longer carry their heights, and the
// poses are refused with the share of thin faces and the bound. A pose of slivers beside a
// pose of ordinary faces is interpolated.
BOOST_AUTO_TEST_CASE(slivers_are_interpolated_or_refused_by_a_documented_bound)
{
  const std::vector<double> w{0.5, 0.5};
  for(double h : {1e-5, 1e-6, 3e-7})
  {
    const std::vector<Mesh> poses{sliver_grid(h, false), sliver_grid(h, true)};
    for(SI::Refinement_method method : {SI::Refinement_method::None, SI::Selectable_refinement::default_method})
    {
      const Interpolation interpolation(poses, SIP::refinement_policy(SI::Selectable_refinement(method)));
      const SI::Intrinsic_errors e = SI::intrinsic_errors(interpolation, w, interpolation.interpolate(w));
      const bool refined = method != SI::Refinement_method::None;
      BOOST_TEST(e.edge_length.max <= (refined ? 1e-9 : 5e-3), "h " << h << ": edge error " << e.edge_length.max);
      BOOST_TEST(e.dihedral_degrees.max <= (refined ? 1e-5 : 1e-4), "h " << h << ": " << e.dihedral_degrees.max);
    }
  }
  for(double h : {1e-8, 1e-9})
  {
    try
    {
      Interpolation interpolation(std::vector<Mesh>{sliver_grid(h, false), sliver_grid(h, true)});
      BOOST_ERROR("slivers of height " << h << " accepted");
    }
    catch(const SI::Invalid_input& e)
    {
      const std::string expected = "every pose is too thin to interpolate: in pose 1, the least thin, 100 % of the "
                                   "faces have a height below 2e-07 times their longest edge (the bound: at most 10 %";
      BOOST_TEST(std::string(e.what()).find(expected) != std::string::npos, e.what());
    }
  }
  const Interpolation beside(std::vector<Mesh>{sliver_grid(1e-9, false), sliver_grid(1, true)});
  BOOST_TEST(beside.interpolate(w).allFinite());
}

BOOST_AUTO_TEST_SUITE_END()

namespace {

typedef SI::Default_solver_traits Solver;

using test_helpers::diagonal_of;
using test_helpers::max_distance;
using test_helpers::Mesh;
using test_helpers::Point_matrix;

using test_helpers::tube_and_helix;

// ---------------------------------------------------------------------------------------
// Registration on synthetic nodes: m patches, each a rigidly moved, optionally noisy copy
// of an overlapping window of one point cloud.

struct Synthetic_node
{
  std::vector<Point_matrix> patches;
  std::vector<SI::Patch_overlap> overlaps;

  std::vector<const Point_matrix*> pointers() const
  {
    std::vector<const Point_matrix*> p;
    for(const Point_matrix& x : patches)
      p.push_back(&x);
    return p;
  }
};

// Patch k holds cloud points [k * step, k * step + width); consecutive windows overlap.
// `noise` adds Gaussian noise, `bend` a smooth non-rigid distortion of its own per patch.
Synthetic_node synthetic_node(int m, double noise, unsigned seed, double bend = 0)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss(0, 1);
  const int step = 12, width = 30, n = step * (m - 1) + width;
  Point_matrix cloud(n, 3);
  for(int i = 0; i < n; ++i)
    cloud.row(i) << std::cos(0.2 * i) * (1 + 0.01 * i), std::sin(0.2 * i), 0.05 * i + 0.3 * std::sin(0.7 * i);
  Synthetic_node node;
  for(int k = 0; k < m; ++k)
  {
    SI::Rigid_motion g;
    g.rotation = Eigen::AngleAxisd(0.4 * k + 0.3, Eigen::Vector3d(1, k, 2).normalized()).toRotationMatrix();
    g.translation = Eigen::Vector3d(k, -2. * k, 0.5);
    Point_matrix window = cloud.middleRows(k * step, width);
    for(Eigen::Index r = 0; r < window.rows(); ++r)
      window(r, 2) += bend * std::sin(0.3 * static_cast<double>(r) + k);
    Point_matrix x = g.transformed(window);
    for(Eigen::Index r = 0; r < x.rows(); ++r)
      for(int c = 0; c < 3; ++c)
        x(r, c) += noise * gauss(random);
    node.patches.push_back(x);
  }
  for(int a = 0; a < m; ++a)
    for(int b = a + 1; b < m; ++b)
    {
      SI::Patch_overlap o;
      o.first = a;
      o.second = b;
      for(int i = b * step; i < a * step + width; ++i)
        o.vertex_pairs.push_back({i - a * step, i - b * step});
      if(!o.vertex_pairs.empty())
        node.overlaps.push_back(o);
    }
  return node;
}

// Sum of squared distances between the registered copies of all shared vertices.
double registration_energy(const Synthetic_node& node, const std::vector<SI::Rigid_motion>& motions)
{
  double e = 0;
  for(const SI::Patch_overlap& o : node.overlaps)
    for(const std::array<int, 2>& p : o.vertex_pairs)
    {
      const Eigen::Vector3d a = motions[o.first].rotation * node.patches[o.first].row(p[0]).transpose() +
                                motions[o.first].translation;
      const Eigen::Vector3d b = motions[o.second].rotation * node.patches[o.second].row(p[1]).transpose() +
                                motions[o.second].translation;
      e += (a - b).squaredNorm();
    }
  return e;
}

template <class Registration>
double registered_energy(const Registration& registration, const Synthetic_node& node)
{
  std::vector<SI::Rigid_motion> motions;
  registration(node.pointers(), node.overlaps, motions);
  BOOST_TEST(motions.size() == node.patches.size());
  BOOST_TEST((motions[0].rotation - Eigen::Matrix3d::Identity()).norm() <= 1e-12);
  BOOST_TEST(motions[0].translation.norm() <= 1e-12);
  for(const SI::Rigid_motion& g : motions)
    BOOST_TEST(std::abs(g.rotation.determinant() - 1) <= 1e-9);
  return registration_energy(node, motions);
}

// Every registration x blending model, without refinement: the poses come back at
// weights (1, 0) and (0, 1), and the middle frame is finite and no worse than the linear
// blend at edge lengths.
template <class Registration, class Blending>
void check_combination(const std::vector<Mesh>& poses)
{
  const SI::Multiscale_interpolation<SI::Interpolation_policies<Registration, Blending> > interp(
    poses, SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None)));
  const double diag = diagonal_of(interp.pose_points()[0]);
  BOOST_TEST(max_distance(interp.interpolate({1, 0}), interp.pose_points()[0]) <= 1e-9 * diag);
  BOOST_TEST(max_distance(interp.interpolate({0, 1}), interp.pose_points()[1]) <= 1e-9 * diag);
  const Point_matrix x = interp.interpolate({0.5, 0.5});
  BOOST_TEST(x.allFinite());
  const double ours = SI::intrinsic_errors(interp, {0.5, 0.5}, x).edge_length.p99;
  const double linear = SI::intrinsic_errors(interp, {0.5, 0.5}, interp.linear_blend({0.5, 0.5})).edge_length.p99;
  BOOST_TEST(ours < linear, "edge p99 " << ours << " vs linear " << linear);
}

template <class Registration>
void check_with_every_blending(const std::vector<Mesh>& poses)
{
  check_combination<Registration, SI::Length_preserving_blending<Solver> >(poses);
  check_combination<Registration, SI::Edge_least_squares_blending<Solver> >(poses);
  check_combination<Registration, SI::Vertex_averaging_blending>(poses);
}

// ---------------------------------------------------------------------------------------
// Archetypes: only what doc/Concepts requires.

// MultiRegistration: translations that match the centroids of every overlap along the
// order of the patches, no rotation.
struct Registration_archetype
{
  void operator()(const std::vector<const Point_matrix*>& patches, const std::vector<SI::Patch_overlap>& overlaps,
                  std::vector<SI::Rigid_motion>& motions) const
  {
    motions.assign(patches.size(), SI::Rigid_motion());
    std::vector<char> placed(patches.size(), 0);
    placed[0] = 1;
    for(bool progress = true; progress;)
    {
      progress = false;
      for(const SI::Patch_overlap& o : overlaps)
        if(placed[o.first] != placed[o.second])
        {
          const int fixed = placed[o.first] ? o.first : o.second, moving = placed[o.first] ? o.second : o.first;
          Eigen::Vector3d d = Eigen::Vector3d::Zero();
          for(const std::array<int, 2>& p : o.vertex_pairs)
          {
            const int pf = fixed == o.first ? p[0] : p[1], pm = fixed == o.first ? p[1] : p[0];
            d += (patches[fixed]->row(pf) - patches[moving]->row(pm)).transpose();
          }
          motions[moving].translation = motions[fixed].translation + d / static_cast<double>(o.vertex_pairs.size());
          placed[moving] = 1;
          progress = true;
        }
    }
  }
};

// Blending: every node vertex from the first child holding it.
struct Blending_archetype
{
  struct Node_system
  {
  };
  Node_system prepare(const SI::Blending_stencil&) const { return Node_system(); }
  void blend(const Node_system&, const SI::Blending_stencil& stencil, const std::vector<const Point_matrix*>& patches,
             const std::vector<SI::Rigid_motion>& motions, const std::vector<double>&, Point_matrix& out) const
  {
    out.setZero(stencil.number_of_vertices, 3);
    for(std::size_t k = patches.size(); k-- > 0;)
      for(std::size_t i = 0; i < stencil.to_node[k].size(); ++i)
        out.row(stencil.to_node[k][i]) = motions[k].transformed(Point_matrix(patches[k]->row(i)));
  }
};

// SparseLinearAlgebraWithFactorTraits_d, as far as the blending uses it: a dense LDLT.
struct Solver_archetype
{
  typedef double NT;
  struct Vector
  {
    explicit Vector(int n) : values(n) {}
    double& operator[](int i) { return values[i]; }
    double operator[](int i) const { return values[i]; }
    Eigen::VectorXd values;
  };
  struct Matrix
  {
    Matrix(int rows, int columns) : values(Eigen::MatrixXd::Zero(rows, columns)) {}
    void set_coef(int i, int j, double v, bool /* new_coef */) { values(i, j) = v; }
    Eigen::MatrixXd values;
  };
  bool factor(const Matrix& A, NT& D)
  {
    ldlt.compute(A.values);
    D = 1;
    return ldlt.info() == Eigen::Success;
  }
  bool linear_solver(const Vector& B, Vector& X)
  {
    X.values = ldlt.solve(B.values);
    return true;
  }
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
};

// Refinement: enabled, and its probe and refinement keep x.
struct Refinement_archetype
{
  struct State
  {
  };
  bool is_enabled() const { return true; }
  State prepare(const SI::Triangle_connectivity&) const { return State(); }
  void probe(const State&, const SI::Triangle_connectivity&, const SI::Intrinsic_targets&, Point_matrix&) const {}
  void refine(const State&, const SI::Triangle_connectivity&, const SI::Intrinsic_targets&, Point_matrix&) const {}
};

} // namespace

// =======================================================================================
BOOST_AUTO_TEST_SUITE(policies)

// Exact copies (no noise): every model registers the copies onto each other exactly.
BOOST_AUTO_TEST_CASE(registrations_recover_exact_copies)
{
  for(int m : {2, 4, 6, 9})
  {
    const Synthetic_node node = synthetic_node(m, 0, 1);
    const double scale = node.patches[0].squaredNorm();
    BOOST_TEST(registered_energy(SI::Williams_bennamoun_registration(), node) <= 1e-20 * scale);
    BOOST_TEST(registered_energy(SI::Sequential_procrustes_registration(), node) <= 1e-20 * scale);
    BOOST_TEST(registered_energy(SI::Alternating_procrustes_registration(), node) <= 1e-20 * scale);
  }
}

// Distorted, noisy copies: the simultaneous methods reach a lower energy than the
// sequential fit they start from, more sweeps never raise it, and both approach the same
// minimum.
BOOST_AUTO_TEST_CASE(simultaneous_registrations_beat_sequential_on_distorted_copies)
{
  for(unsigned seed : {1u, 2u, 3u})
  {
    const Synthetic_node node = synthetic_node(6, 0.01, seed, 0.1 * seed);
    const double sequential = registered_energy(SI::Sequential_procrustes_registration(), node);
    double previous_wb = sequential, previous_ap = sequential;
    for(int sweeps : {1, 2, 4, 16, 100})
    {
      const double wb = registered_energy(SI::Williams_bennamoun_registration(sweeps), node);
      const double ap = registered_energy(SI::Alternating_procrustes_registration(sweeps), node);
      BOOST_TEST(wb <= previous_wb * (1 + 1e-9));
      BOOST_TEST(ap <= previous_ap * (1 + 1e-9));
      previous_wb = wb;
      previous_ap = ap;
    }
    BOOST_TEST_MESSAGE("sequential " << sequential << ", Williams-Bennamoun " << previous_wb << ", alternating "
                                     << previous_ap);
    BOOST_TEST(previous_wb < 0.9 * sequential);
    BOOST_TEST(previous_ap < 0.9 * sequential);
    BOOST_TEST(std::abs(previous_wb - previous_ap) <= 2e-3 * previous_wb); // alternating converges slower
  }
}

BOOST_AUTO_TEST_CASE(negative_sweeps_throw)
{
  BOOST_CHECK_THROW(SI::Alternating_procrustes_registration(-1), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::Williams_bennamoun_registration(-2), SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(every_combination_reproduces_the_poses)
{
  const std::vector<Mesh> poses = tube_and_helix();
  check_with_every_blending<SI::Williams_bennamoun_registration>(poses);
  check_with_every_blending<SI::Sequential_procrustes_registration>(poses);
  check_with_every_blending<SI::Alternating_procrustes_registration>(poses);
}

// A policy object passed as a named parameter is the one used.
BOOST_AUTO_TEST_CASE(policy_objects_as_named_parameters)
{
  const std::vector<Mesh> poses = tube_and_helix();
  typedef SI::Default_policies::with_registration<SI::Alternating_procrustes_registration> Alternating_policies;
  typedef SI::Multiscale_interpolation<Alternating_policies> Alternating;
  const auto none = SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None));
  const Point_matrix by_object =
    Alternating(poses, none.registration_policy(SI::Alternating_procrustes_registration(1))).interpolate({0.5, 0.5});
  const Point_matrix by_default = Alternating(poses, none).interpolate({0.5, 0.5});
  BOOST_TEST(max_distance(by_object, by_default) > 0);
  typedef SI::Multiscale_interpolation<SI::Default_policies::with_blending<SI::Vertex_averaging_blending> > Averaging;
  BOOST_TEST(Averaging(poses, none.blending_policy(SI::Vertex_averaging_blending())).interpolate({0.5, 0.5}).allFinite());
}

// A registration of one's own, configured by its object: Williams-Bennamoun with its own
// number of sweeps.
struct Own_sweeps_registration
{
  int sweeps = 4;
  void operator()(const std::vector<const Point_matrix*>& patches, const std::vector<SI::Patch_overlap>& overlaps,
                  std::vector<SI::Rigid_motion>& motions) const
  {
    const SI::Williams_bennamoun_registration registration(sweeps);
    registration(patches, overlaps, motions);
  }
};

// A policy of one's own is configured by the object passed as its named parameter: it is
// the one used. A refinement object passed as refinement_policy is the one used.
BOOST_AUTO_TEST_CASE(policies_configured_by_their_objects)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const auto none = SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None));
  Own_sweeps_registration one_sweep;
  one_sweep.sweeps = 1;
  const Point_matrix own =
    SI::Multiscale_interpolation<SI::Default_policies::with_registration<Own_sweeps_registration> >(
      poses, none.registration_policy(one_sweep))
      .interpolate({0.5, 0.5});
  const Point_matrix library =
    SI::Multiscale_interpolation<>(poses, none.registration_policy(SI::Williams_bennamoun_registration(1)))
      .interpolate({0.5, 0.5});
  const Point_matrix four = SI::Multiscale_interpolation<>(poses, none).interpolate({0.5, 0.5});
  BOOST_TEST(max_distance(own, library) == 0);
  BOOST_TEST(max_distance(own, four) > 0);

  typedef SI::Multiscale_interpolation<SI::Default_policies::with_refinement<SI::Wedge_local_global_refinement> >
    Wedge_interpolation;
  const Point_matrix by_object = Wedge_interpolation(poses, SIP::refinement_policy(SI::Wedge_local_global_refinement(3)))
                                   .interpolate({0.5, 0.5});
  const Point_matrix selected =
    SI::Multiscale_interpolation<>(poses,
                                   SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::Wedge, 3)))
      .interpolate({0.5, 0.5});
  BOOST_TEST(max_distance(by_object, selected) == 0);
  BOOST_TEST(max_distance(by_object, Wedge_interpolation(poses).interpolate({0.5, 0.5})) > 0);
}

// The paper's ordering of the blendings holds on the tube -> helix pair: eq. (3) keeps edge
// lengths better than eq. (1), and eq. (1) better than averaging.
BOOST_AUTO_TEST_CASE(length_preserving_blending_keeps_lengths_best)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const auto none = SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None));
  auto edge_p99 = [&](const auto& interp) {
    return SI::intrinsic_errors(interp, {0.5, 0.5}, interp.interpolate({0.5, 0.5})).edge_length.p99;
  };
  const double eq3 = edge_p99(SI::Multiscale_interpolation<>(poses, none));
  const double eq1 = edge_p99(
    SI::Multiscale_interpolation<SI::Default_policies::with_blending<SI::Edge_least_squares_blending<Solver> > >(
      poses, none));
  typedef SI::Default_policies::with_blending<SI::Vertex_averaging_blending> Averaging_policies;
  const double averaging = edge_p99(SI::Multiscale_interpolation<Averaging_policies>(poses, none));
  BOOST_TEST_MESSAGE("edge p99: eq. 3 " << eq3 << ", eq. 1 " << eq1 << ", averaging " << averaging);
  BOOST_TEST(eq3 < eq1);
  BOOST_TEST(eq1 < averaging);
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(concept_archetypes)

// The pipeline compiles and runs with policies that have only what the concepts require
// (the solver archetype serves the default blending, below: a Blending of one's own names
// its solver itself).
BOOST_AUTO_TEST_CASE(archetype_policies_suffice)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const SI::Multiscale_interpolation<
    SI::Interpolation_policies<Registration_archetype, Blending_archetype, Refinement_archetype> >
    interp(poses);
  for(double t : {0., 0.5, 1.})
  {
    const Point_matrix x = interp.interpolate({1 - t, t});
    BOOST_TEST(x.rows() == interp.pose_points()[0].rows());
    BOOST_TEST(x.allFinite());
  }
}

// The solver archetype behind the default blending gives the default solver's frames.
BOOST_AUTO_TEST_CASE(solver_archetype_matches_the_default_solver)
{
  const std::vector<Mesh> poses = tube_and_helix();
  const auto none = SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None));
  const SI::Multiscale_interpolation<> reference(poses, none);
  typedef SI::Default_policies::with_blending<SI::Length_preserving_blending<Solver_archetype> > Dense_policies;
  const SI::Multiscale_interpolation<Dense_policies> dense(poses, none);
  const double diag = diagonal_of(reference.pose_points()[0]);
  for(double t : {0., 0.3, 1.})
    BOOST_TEST(max_distance(dense.interpolate({1 - t, t}), reference.interpolate({1 - t, t})) <= 1e-9 * diag);
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(parallel_execution)

// Parallel_multiscale_interpolation (CGAL::Parallel_tag: TBB when linked, else sequential)
// gives the sequential frames bit for bit, for single frames and for interpolate_frames()
// (independent frames, and a path whose precomputation runs its continuations, corrections
// and polish in parallel), with and without refinement.
BOOST_AUTO_TEST_CASE(parallel_frames_equal_sequential_frames)
{
  const std::vector<Mesh> poses = tube_and_helix();
  for(SI::Refinement_method method : {SI::Refinement_method::None, SI::Refinement_method::Wedge_then_gauss_newton})
  {
    const auto np = SIP::refinement_policy(SI::Selectable_refinement(method));
    const SI::Multiscale_interpolation<> sequential(poses, np);
    const SI::Parallel_multiscale_interpolation<> parallel(poses, np);
    BOOST_TEST(parallel.hierarchy().nodes().size() == sequential.hierarchy().nodes().size());
    std::vector<std::vector<double> > weights;
    for(double t : {-0.25, 0., 0.3, 0.5, 1., 1.25})
      weights.push_back({1 - t, t});
    const std::vector<Point_matrix> frames = parallel.interpolate_frames(weights, SIP::independent_frames(true));
    const std::vector<Point_matrix> path = parallel.interpolate_frames(weights);
    const std::vector<Point_matrix> expected_path = sequential.interpolate_frames(weights);
    BOOST_TEST(frames.size() == weights.size());
    BOOST_TEST(path.size() == weights.size());
    for(std::size_t i = 0; i < weights.size(); ++i)
    {
      const Point_matrix expected = sequential.interpolate(weights[i]);
      BOOST_TEST(max_distance(parallel.interpolate(weights[i]), expected) == 0);
      BOOST_TEST(max_distance(frames[i], expected) == 0);
      BOOST_TEST(max_distance(path[i], expected_path[i]) == 0);
    }
  }
}

BOOST_AUTO_TEST_CASE(interpolate_frames_checks_every_weight_vector_first)
{
  const SI::Multiscale_interpolation<> interp(
    tube_and_helix(), SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None)));
  BOOST_CHECK_THROW(interp.interpolate_frames({{0.5, 0.5}, {0.5, 0.6}}), SI::Invalid_input);
  BOOST_TEST(interp.interpolate_frames({}).empty());
}

BOOST_AUTO_TEST_SUITE_END()

// The genericity suite's helpers, in its namespace: its tube -> helix pair is smaller.
namespace genericity {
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
  const SI::Multiscale_interpolation<> interp(poses);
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
} // namespace genericity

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
  const SI::Multiscale_interpolation<> interp(mesh, {tiny::Pose_map{&points[0]}, tiny::Pose_map{&points[1]}});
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
  const SI::Multiscale_interpolation<> interp(mesh, {mesh.points(), second});
  check_agrees(interp, reference_frames(poses), 0, "point maps");
  BOOST_CHECK_THROW(SI::Multiscale_interpolation<>(mesh, {mesh.points()}), SI::Invalid_input);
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
  const SI::Multiscale_interpolation<> interp(float_poses);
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
  const SI::Multiscale_interpolation<> interp(exact_poses);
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
  const SI::Multiscale_interpolation<> interp(open_poses);
  check_agrees(interp, reference_frames(poses), 1e-12, "OpenMesh");
}
#endif

BOOST_AUTO_TEST_SUITE_END()
