// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// The hierarchy (Hierarchy/): the invariants Patch_hierarchy documents, on closed, open,
// thin and multi-component meshes with several settings and seeds; the leaves laid out
// from target lengths and angles (Hierarchy/internal/Leaf_construction.h); and what an
// inner node gives its policies (Hierarchy/internal/Node_correspondences.h): the overlaps of
// its children and the blending stencil. Every mesh is built in memory with Generators.h.

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Hierarchy/Patch_hierarchy.h>
#include <Shape_interpolation/Hierarchy/internal/Leaf_construction.h>
#include <Shape_interpolation/Hierarchy/internal/Node_correspondences.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace SI = Shape_interpolation;

namespace {

using test_helpers::diagonal_of;
using test_helpers::max_distance;
using test_helpers::Mesh;
using test_helpers::Point_matrix;

/// A triangle mesh as the pipeline sees it: positions and index triples.
struct Indexed_mesh
{
  std::string name;
  Point_matrix x;
  std::vector<std::array<int, 3> > faces;

  SI::Triangle_connectivity connectivity() const
  {
    return SI::Triangle_connectivity(static_cast<std::size_t>(x.rows()), faces);
  }
};

Indexed_mesh indexed(const std::string& name, const Mesh& mesh)
{
  Indexed_mesh m;
  m.name = name;
  m.x.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  for(Mesh::Vertex_index v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    m.x.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  for(Mesh::Face_index f : mesh.faces())
  {
    std::array<int, 3> t;
    int k = 0;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t[k++] = static_cast<int>(v.idx());
    m.faces.push_back(t);
  }
  return m;
}

/// One mesh of the components `a` and `b`, `b` shifted by 5 along x.
Indexed_mesh merged(const Indexed_mesh& a, const Indexed_mesh& b)
{
  Indexed_mesh m;
  m.name = a.name + " + " + b.name;
  m.x.resize(a.x.rows() + b.x.rows(), 3);
  m.x.topRows(a.x.rows()) = a.x;
  m.x.bottomRows(b.x.rows()) = b.x;
  m.x.bottomRows(b.x.rows()).col(0).array() += 5;
  m.faces = a.faces;
  const int n = static_cast<int>(a.x.rows());
  for(const std::array<int, 3>& f : b.faces)
    m.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
  return m;
}

Indexed_mesh tube(int segments, int rings, double helix_turns = 0)
{
  SI::Tube_parameters p;
  p.segments = segments;
  p.rings = rings;
  p.helix_turns = helix_turns;
  Mesh mesh;
  SI::make_tube(mesh, p);
  return indexed("tube " + std::to_string(segments) + "x" + std::to_string(rings), mesh);
}

Indexed_mesh sphere(int rings, int segments)
{
  Mesh mesh;
  SI::make_sphere(mesh, rings, segments);
  return indexed("sphere " + std::to_string(rings) + "x" + std::to_string(segments), mesh);
}

Indexed_mesh torus(int rings, int segments, double bend = 0)
{
  Mesh mesh;
  SI::make_torus(mesh, rings, segments, 1, 0.3, bend);
  return indexed("torus " + std::to_string(rings) + "x" + std::to_string(segments), mesh);
}

Indexed_mesh strip(int triangles, double fold = 0)
{
  Mesh mesh;
  SI::make_triangle_strip(mesh, triangles, fold);
  return indexed("strip of " + std::to_string(triangles), mesh);
}

/// The meshes the invariants are checked on: closed (sphere, torus), open (tube, strip),
/// a single triangle, and meshes of several components.
std::vector<Indexed_mesh> test_meshes()
{
  return {tube(12, 40),
          sphere(12, 16),
          torus(24, 12),
          torus(48, 24),
          strip(30),
          strip(1),
          merged(sphere(8, 10), torus(20, 10)),
          merged(merged(tube(6, 10), strip(5)), strip(1))};
}

struct Settings
{
  int m;
  int leaf_faces;
  unsigned int seed;
};

const std::vector<Settings> test_settings{{2, 0, 1}, {3, 0, 7}, {6, 0, 0}, {6, 0, 12345}, {4, 10, 11},
                                          {6, 24, 3},  {8, 5, 2}, {24, 192, 5}};

std::string label(const Indexed_mesh& mesh, const Settings& s)
{
  return mesh.name + ", m " + std::to_string(s.m) + ", leaf_faces " + std::to_string(s.leaf_faces) + ", seed " +
         std::to_string(s.seed);
}

/// Whether `faces` (increasing) holds `f`.
bool holds(const std::vector<int>& faces, int f)
{
  return std::binary_search(faces.begin(), faces.end(), f);
}

/// Whether the faces `faces` (increasing) form one edge-connected patch.
bool edge_connected(const SI::Triangle_connectivity& c, const std::vector<int>& faces)
{
  if(faces.empty())
    return false;
  std::vector<char> seen(faces.size(), 0);
  std::vector<int> queue(1, faces.front());
  seen[0] = 1;
  for(std::size_t q = 0; q < queue.size(); ++q)
    for(int k = 0; k < 3; ++k)
    {
      const int g = c.face_neighbor(queue[q], k);
      if(g == -1 || !holds(faces, g))
        continue;
      const std::size_t slot = static_cast<std::size_t>(SI::internal::local_index(faces, g));
      if(!seen[slot])
      {
        seen[slot] = 1;
        queue.push_back(g);
      }
    }
  return queue.size() == faces.size();
}

/// The vertices of `faces`, increasing.
std::vector<int> vertices_of(const SI::Triangle_connectivity& c, const std::vector<int>& faces)
{
  std::vector<int> v;
  for(int f : faces)
    for(int u : c.face(f))
      v.push_back(u);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

/// Whether the patch `faces` (at most 20) has a connected region of at most
/// `faces.size() - (m - 1)` faces (the other m - 1 seeds grow regions of their own) whose
/// widening by one strip is the whole patch: the documented case of a patch of at least
/// max(m, leaf_faces) faces that stays a leaf, since that child would not be smaller.
bool one_region_covers(const SI::Triangle_connectivity& c, const std::vector<int>& faces, int m)
{
  const int n = static_cast<int>(faces.size());
  if(n > 20)
    return false;
  std::vector<unsigned int> adjacent(n, 0);
  for(int i = 0; i < n; ++i)
    for(int k = 0; k < 3; ++k)
    {
      const int g = c.face_neighbor(faces[i], k);
      if(g != -1 && holds(faces, g))
        adjacent[i] |= 1u << SI::internal::local_index(faces, g);
    }
  const unsigned int all = (1u << n) - 1;
  for(unsigned int region = 1; region < all; ++region)
  {
    int size = 0;
    unsigned int widened = region;
    for(int i = 0; i < n; ++i)
      if(region >> i & 1u)
      {
        ++size;
        widened |= adjacent[i];
      }
    if(widened != all || size > n - (m - 1))
      continue;
    unsigned int reached = region & (~region + 1); // its lowest face, then breadth first
    for(unsigned int last = 0; last != reached;)
    {
      last = reached;
      for(int i = 0; i < n; ++i)
        if(reached >> i & 1u)
          reached |= adjacent[i] & region;
    }
    if(reached == region)
      return true;
  }
  return false;
}

/// One root per component of `c`, in the components' order, holding the component's faces.
void check_roots(const SI::Triangle_connectivity& c, const SI::Patch_hierarchy& h, const std::string& what)
{
  const std::vector<SI::Patch_node>& nodes = h.nodes();
  const int nf = static_cast<int>(c.number_of_faces());
  BOOST_TEST_REQUIRE(static_cast<int>(h.roots().size()) == c.number_of_components(), what);
  std::vector<std::vector<int> > components(c.number_of_components());
  for(int f = 0; f < nf; ++f)
    components[c.face_component(f)].push_back(f);
  for(std::size_t r = 0; r < h.roots().size(); ++r)
  {
    const int root = h.roots()[r];
    BOOST_TEST_REQUIRE((root >= 0 && root < static_cast<int>(nodes.size())), what);
    BOOST_TEST(nodes[root].parent == -1, what << ", root " << root);
    BOOST_TEST(nodes[root].level == 0, what << ", root " << root);
    BOOST_TEST(nodes[root].faces == components[r], what << ", root " << root << " of component " << r);
  }
}

/// The one-strip overlap of the children of `node`: every face of the node lies in some
/// child together with all its edge neighbours in the node (a region face of that child), so
/// the two faces at every edge of the node lie together in a child, and where two children's
/// regions meet at an edge both children hold both faces at it.
void check_strip_overlap(const SI::Triangle_connectivity& c, const std::vector<SI::Patch_node>& nodes,
                         const SI::Patch_node& node, const std::string& at)
{
  for(int f : node.faces)
  {
    bool inside = false;
    for(int child : node.children)
    {
      const std::vector<int>& cf = nodes[child].faces;
      bool all = holds(cf, f);
      for(int k = 0; all && k < 3; ++k)
      {
        const int g = c.face_neighbor(f, k);
        all = g == -1 || !holds(node.faces, g) || holds(cf, g);
      }
      inside = inside || all;
    }
    BOOST_TEST(inside, at << ": face " << f << " is inside no child with its neighbours");
  }
}

/// The overlap graph of the children of `node` (two children adjacent when they share a
/// face) is connected.
void check_overlap_graph(const std::vector<SI::Patch_node>& nodes, const SI::Patch_node& node, const std::string& at)
{
  const std::size_t k = node.children.size();
  std::vector<char> reached(k, 0);
  std::vector<std::size_t> queue(1, 0);
  reached[0] = 1;
  for(std::size_t q = 0; q < queue.size(); ++q)
    for(std::size_t b = 0; b < k; ++b)
    {
      if(reached[b])
        continue;
      const std::vector<int>& fa = nodes[node.children[queue[q]]].faces;
      const std::vector<int>& fb = nodes[node.children[b]].faces;
      std::vector<int> shared;
      std::set_intersection(fa.begin(), fa.end(), fb.begin(), fb.end(), std::back_inserter(shared));
      if(!shared.empty())
      {
        reached[b] = 1;
        queue.push_back(b);
      }
    }
  BOOST_TEST(queue.size() == k, at << ": the overlap graph of its " << k << " children is not connected");
}

/// Checks every documented invariant of `h`, built from `c` with `s`.
void check_invariants(const SI::Triangle_connectivity& c, const SI::Patch_hierarchy& h, const Settings& s,
                      const std::string& what)
{
  const std::vector<SI::Patch_node>& nodes = h.nodes();
  const int bound = (std::max)(s.m, s.leaf_faces);
  BOOST_TEST(h.settings().patches_per_node == s.m);
  BOOST_TEST(h.settings().leaf_faces == s.leaf_faces);

  check_roots(c, h, what);
  int parentless = 0;
  std::vector<int> times_a_child(nodes.size(), 0);
  for(std::size_t n = 0; n < nodes.size(); ++n)
  {
    const SI::Patch_node& node = nodes[n];
    const std::string at = what + ", node " + std::to_string(n);
    if(node.parent == -1)
      ++parentless;
    // Faces increasing and edge-connected, vertices those of the faces.
    BOOST_TEST(!node.faces.empty(), at);
    BOOST_TEST((std::adjacent_find(node.faces.begin(), node.faces.end(), std::greater_equal<int>()) ==
                node.faces.end()),
               at << ": faces not increasing");
    BOOST_TEST(edge_connected(c, node.faces), at << ": faces not edge-connected");
    BOOST_TEST(node.vertices == vertices_of(c, node.faces), at << ": vertex list");
    if(node.children.empty())
    {
      // A leaf: below the size bound, or a patch that no split makes smaller.
      BOOST_TEST((static_cast<int>(node.faces.size()) < bound || one_region_covers(c, node.faces, s.m)),
                 at << ": a leaf of " << node.faces.size() << " faces, bound " << bound
                    << ", that a split into " << s.m << " regions could make smaller");
      continue;
    }
    // An inner node: not below the bound, at most m children, parents before children.
    BOOST_TEST(static_cast<int>(node.faces.size()) >= bound, at << ": inner node of " << node.faces.size() << " faces");
    BOOST_TEST(static_cast<int>(node.children.size()) <= s.m, at);
    std::vector<int> covered;
    for(int child : node.children)
    {
      BOOST_TEST_REQUIRE((child > static_cast<int>(n) && child < static_cast<int>(nodes.size())),
                         at << ": child " << child << " stored before its parent");
      ++times_a_child[child];
      const SI::Patch_node& ch = nodes[child];
      BOOST_TEST(ch.parent == static_cast<int>(n), at << ", child " << child);
      BOOST_TEST(ch.level == node.level + 1, at << ", child " << child);
      BOOST_TEST(ch.faces.size() < node.faces.size(), at << ", child " << child << " not smaller");
      BOOST_TEST(std::includes(node.faces.begin(), node.faces.end(), ch.faces.begin(), ch.faces.end()),
                 at << ", child " << child << " not inside its parent");
      covered.insert(covered.end(), ch.faces.begin(), ch.faces.end());
    }
    // The children cover the parent, and identical children are merged.
    std::sort(covered.begin(), covered.end());
    covered.erase(std::unique(covered.begin(), covered.end()), covered.end());
    BOOST_TEST(covered == node.faces, at << ": the children do not cover the node");
    for(std::size_t a = 0; a < node.children.size(); ++a)
      for(std::size_t b = a + 1; b < node.children.size(); ++b)
        BOOST_TEST(nodes[node.children[a]].faces != nodes[node.children[b]].faces,
                   at << ": identical children " << node.children[a] << " and " << node.children[b]);
    check_strip_overlap(c, nodes, node, at);
    check_overlap_graph(nodes, node, at);
  }
  BOOST_TEST(parentless == static_cast<int>(h.roots().size()), what);
  for(std::size_t n = 0; n < nodes.size(); ++n)
    BOOST_TEST(times_a_child[n] == (nodes[n].parent == -1 ? 0 : 1), what << ", node " << n);
}

bool same_hierarchy(const SI::Patch_hierarchy& a, const SI::Patch_hierarchy& b)
{
  if(a.roots() != b.roots() || a.nodes().size() != b.nodes().size())
    return false;
  for(std::size_t n = 0; n < a.nodes().size(); ++n)
  {
    const SI::Patch_node &x = a.nodes()[n], &y = b.nodes()[n];
    if(x.faces != y.faces || x.vertices != y.vertices || x.children != y.children || x.parent != y.parent ||
       x.level != y.level)
      return false;
  }
  return true;
}

/// The rows `rows` of `x`.
Point_matrix rows_of(const Point_matrix& x, const std::vector<int>& rows)
{
  Point_matrix y(static_cast<Eigen::Index>(rows.size()), 3);
  for(std::size_t i = 0; i < rows.size(); ++i)
    y.row(static_cast<Eigen::Index>(i)) = x.row(rows[i]);
  return y;
}

/// The targets of the pose `x`: its own lengths and angles.
SI::Intrinsic_targets targets_of(const SI::Triangle_connectivity& c, const Point_matrix& x)
{
  SI::Intrinsic_targets t;
  t.edge_lengths = SI::Intrinsic_coordinates::edge_lengths(c, x);
  t.dihedral_angles = SI::Intrinsic_coordinates::dihedral_angles(c, x);
  return t;
}

} // namespace

// =======================================================================================
BOOST_AUTO_TEST_SUITE(patch_hierarchy)

// Every documented invariant on every test mesh with every test setting: connected patches,
// children covering their parent and smaller than it, the one-strip overlap and a connected
// overlap graph, leaves below the size bound and inner nodes not, parents stored before
// children, one root per component, vertex lists those of the faces.
BOOST_AUTO_TEST_CASE(invariants)
{
  for(const Indexed_mesh& mesh : test_meshes())
  {
    const SI::Triangle_connectivity c = mesh.connectivity();
    for(const Settings& s : test_settings)
    {
      const SI::Patch_hierarchy h(c, s.m, s.seed, s.leaf_faces);
      int leaves = 0, depth = 0;
      for(const SI::Patch_node& node : h.nodes())
      {
        leaves += node.children.empty() ? 1 : 0;
        depth = (std::max)(depth, node.level);
      }
      BOOST_TEST_MESSAGE("  " << label(mesh, s) << ": " << c.number_of_faces() << " faces, " << h.nodes().size()
                              << " nodes, " << leaves << " leaves, depth " << depth);
      check_invariants(c, h, s, label(mesh, s));
    }
  }
}

// The same connectivity, m, leaf_faces and seed give the same hierarchy, whatever the
// geometry the connectivity came from and whichever copy of it is used.
BOOST_AUTO_TEST_CASE(determinism)
{
  const Indexed_mesh straight = tube(12, 40), wound = tube(12, 40, 2);
  BOOST_TEST_REQUIRE((straight.faces == wound.faces));
  const SI::Triangle_connectivity a = straight.connectivity(), b = wound.connectivity();
  for(const Settings& s : test_settings)
  {
    const SI::Patch_hierarchy first(a, s.m, s.seed, s.leaf_faces);
    BOOST_TEST(same_hierarchy(first, SI::Patch_hierarchy(a, s.m, s.seed, s.leaf_faces)), label(straight, s));
    BOOST_TEST(same_hierarchy(first, SI::Patch_hierarchy(b, s.m, s.seed, s.leaf_faces)), label(wound, s));
    const SI::Triangle_connectivity copy(a.number_of_vertices(), a.faces());
    BOOST_TEST(same_hierarchy(first, SI::Patch_hierarchy(copy, s.m, s.seed, s.leaf_faces)), label(straight, s));
  }
  // The seed matters: some other seed gives another hierarchy of the torus.
  const SI::Triangle_connectivity t = torus(24, 12).connectivity();
  const SI::Patch_hierarchy reference(t, 6, 1);
  bool other = false;
  for(unsigned int seed = 2; seed < 6 && !other; ++seed)
    other = !same_hierarchy(reference, SI::Patch_hierarchy(t, 6, seed));
  BOOST_TEST(other);
}

BOOST_AUTO_TEST_CASE(bad_settings_throw)
{
  const SI::Triangle_connectivity c = strip(4).connectivity();
  BOOST_CHECK_THROW(SI::Patch_hierarchy(c, 1, 0), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::Patch_hierarchy(c, 6, 0, -1), SI::Invalid_input);
  BOOST_CHECK_NO_THROW(SI::Patch_hierarchy(c, 2, 0, 0));
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(leaf_construction)

// Laid out from a pose's own lengths and angles, every leaf is the pose's leaf up to a
// rigid motion, with one row per leaf vertex.
BOOST_AUTO_TEST_CASE(pose_targets_give_the_pose_leaf)
{
  for(const Indexed_mesh& mesh : {tube(12, 40, 1), sphere(12, 16), torus(24, 12, 0.3), strip(12, 0.4),
                                  merged(sphere(8, 10), strip(6, -0.3))})
  {
    const SI::Triangle_connectivity c = mesh.connectivity();
    const SI::Intrinsic_targets targets = targets_of(c, mesh.x);
    const double diag = diagonal_of(mesh.x);
    for(const Settings& s : {Settings{6, 0, 0}, Settings{4, 30, 9}})
    {
      const SI::Patch_hierarchy h(c, s.m, s.seed, s.leaf_faces);
      double worst = 0;
      for(std::size_t n = 0; n < h.nodes().size(); ++n)
      {
        const SI::Patch_node& node = h.nodes()[n];
        if(!node.children.empty())
          continue;
        const SI::internal::Leaf_plan plan = SI::internal::make_leaf_plan(c, node, static_cast<int>(n));
        BOOST_TEST(plan.node == static_cast<int>(n));
        Point_matrix y;
        SI::internal::build_leaf(plan, targets, y);
        BOOST_TEST_REQUIRE(y.rows() == static_cast<Eigen::Index>(node.vertices.size()),
                           label(mesh, s) << ", leaf " << n);
        BOOST_TEST(y.allFinite());
        const Point_matrix pose = rows_of(mesh.x, node.vertices);
        const double d = max_distance(SI::best_rigid_motion(y, pose).transformed(y), pose);
        worst = (std::max)(worst, d);
        BOOST_TEST(d <= 1e-9 * diag, label(mesh, s) << ", leaf " << n << ": distance " << d);
      }
      BOOST_TEST_MESSAGE("  " << label(mesh, s) << ": largest distance / diagonal " << worst / diag);
    }
  }
}

// From blended targets (halfway between a tube and its helix) the leaf's first triangle has
// the target lengths, every step places its new vertex at the target lengths from the two
// ends of the edge it crosses, and the dihedral angle at that edge is the target angle.
BOOST_AUTO_TEST_CASE(lengths_and_angles_are_the_targets)
{
  const Indexed_mesh straight = tube(12, 40), wound = tube(12, 40, 1);
  const SI::Triangle_connectivity c = straight.connectivity();
  const SI::Intrinsic_coordinates coordinates(c, {straight.x, wound.x});
  SI::Intrinsic_targets targets;
  coordinates.blend({0.5, 0.5}, targets);
  const SI::Patch_hierarchy h(c, 6, 4, 40);
  int leaves = 0;
  for(std::size_t n = 0; n < h.nodes().size(); ++n)
  {
    const SI::Patch_node& node = h.nodes()[n];
    if(!node.children.empty())
      continue;
    ++leaves;
    const SI::internal::Leaf_plan plan = SI::internal::make_leaf_plan(c, node, static_cast<int>(n));
    Point_matrix y;
    SI::internal::build_leaf(plan, targets, y);
    BOOST_TEST_REQUIRE(y.rows() == static_cast<Eigen::Index>(node.vertices.size()));
    auto length = [&](int a, int b) { return (y.row(a) - y.row(b)).norm(); };
    auto check = [&](int a, int b, int e, bool placed) {
      const double l = targets.edge_lengths[e];
      if(placed)
        BOOST_TEST(std::abs(length(a, b) - l) <= 1e-9 * l, "leaf " << n << ", edge " << e);
      // The plan's local vertices are the edge's.
      const std::array<int, 2>& ends = c.edge(e);
      const std::set<int> global{node.vertices[a], node.vertices[b]};
      BOOST_TEST((global == std::set<int>{ends[0], ends[1]}), "leaf " << n << ", edge " << e);
    };
    check(plan.first[0], plan.first[1], plan.first_edges[0], true);
    check(plan.first[1], plan.first[2], plan.first_edges[1], true);
    check(plan.first[2], plan.first[0], plan.first_edges[2], true);
    for(const SI::internal::Leaf_plan::Step& step : plan.steps)
    {
      // The step places d at its two target lengths from a and b; a-b itself may be the
      // last edge of a closed fan, whose length the blending, not the leaf, brings back.
      check(step.a, step.b, step.edges[0], false);
      check(step.a, step.d, step.edges[1], true);
      check(step.d, step.b, step.edges[2], true);
      // The dihedral angle at a-b between the placed face (a, b, c) and the new face (b, a, d).
      const SI::Triangle_connectivity wedge(4, {{0, 1, 2}, {1, 0, 3}});
      Point_matrix w(4, 3);
      w << y.row(step.a), y.row(step.b), y.row(step.c), y.row(step.d);
      const double angle = SI::Intrinsic_coordinates::dihedral_angles(wedge, w).at(0);
      BOOST_TEST(std::abs(angle - targets.dihedral_angles[step.interior]) <= 1e-9,
                 "leaf " << n << ", interior edge " << step.interior);
    }
  }
  BOOST_TEST(leaves > 1);
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(node_correspondences)

/// The overlaps of `nc` (of `node`): one per pair of children sharing a vertex, first <
/// second, listing exactly the shared vertices once each.
void check_overlaps(const std::vector<SI::Patch_node>& nodes, const SI::Patch_node& node,
                    const SI::internal::Node_correspondences& nc, const std::string& at)
{
  const std::size_t k = node.children.size();
  std::map<std::pair<int, int>, const SI::Patch_overlap*> of;
  for(const SI::Patch_overlap& o : nc.overlaps)
  {
    BOOST_TEST((0 <= o.first && o.first < o.second && o.second < static_cast<int>(k)), at);
    BOOST_TEST(of.emplace(std::make_pair(o.first, o.second), &o).second, at << ": a pair listed twice");
  }
  for(std::size_t a = 0; a < k; ++a)
    for(std::size_t b = a + 1; b < k; ++b)
    {
      const std::vector<int>& va = nodes[node.children[a]].vertices;
      const std::vector<int>& vb = nodes[node.children[b]].vertices;
      std::vector<int> shared;
      std::set_intersection(va.begin(), va.end(), vb.begin(), vb.end(), std::back_inserter(shared));
      const auto it = of.find({static_cast<int>(a), static_cast<int>(b)});
      if(shared.empty())
      {
        BOOST_TEST((it == of.end()), at << ": an overlap of children " << a << " and " << b << ", disjoint");
        continue;
      }
      BOOST_TEST_REQUIRE((it != of.end()), at << ": children " << a << " and " << b << " share vertices");
      std::vector<int> listed;
      for(const std::array<int, 2>& p : it->second->vertex_pairs)
      {
        BOOST_TEST_REQUIRE((p[0] >= 0 && p[0] < static_cast<int>(va.size())), at);
        BOOST_TEST_REQUIRE((p[1] >= 0 && p[1] < static_cast<int>(vb.size())), at);
        BOOST_TEST(va[p[0]] == vb[p[1]], at << ": a pair of different vertices");
        listed.push_back(va[p[0]]);
      }
      std::sort(listed.begin(), listed.end());
      BOOST_TEST(listed == shared, at << ": children " << a << " and " << b);
    }
}

/// The blending stencil of `nc` (of `node`): node-local indices of every child vertex, and
/// one row per (child, edge of the child's faces) with consistent indices.
void check_stencil(const SI::Triangle_connectivity& c, const std::vector<SI::Patch_node>& nodes,
                   const SI::Patch_node& node, const SI::internal::Node_correspondences& nc, const std::string& at)
{
  const std::size_t k = node.children.size();
  const SI::Blending_stencil& st = nc.stencil;
  BOOST_TEST(st.number_of_vertices == static_cast<int>(node.vertices.size()), at);
  BOOST_TEST_REQUIRE(st.to_node.size() == k, at);
  for(std::size_t p = 0; p < k; ++p)
  {
    const std::vector<int>& cv = nodes[node.children[p]].vertices;
    BOOST_TEST_REQUIRE(st.to_node[p].size() == cv.size(), at);
    for(std::size_t i = 0; i < cv.size(); ++i)
      BOOST_TEST(node.vertices.at(st.to_node[p][i]) == cv[i], at << ", child " << p << ", vertex " << i);
  }
  // One row per (child, edge of the child's faces), consistent indices.
  std::set<std::pair<int, int> > rows; // (child, edge)
  std::set<int> node_edges_seen;
  for(const SI::Blending_row& r : st.rows)
  {
    BOOST_TEST_REQUIRE((r.patch >= 0 && r.patch < static_cast<int>(k)), at);
    const std::vector<int>& cv = nodes[node.children[r.patch]].vertices;
    BOOST_TEST(rows.insert({r.patch, r.edge}).second, at << ": edge " << r.edge << " twice in child " << r.patch);
    BOOST_TEST_REQUIRE((r.pi >= 0 && r.pi < static_cast<int>(cv.size()) && r.pj >= 0 &&
                        r.pj < static_cast<int>(cv.size())), at);
    BOOST_TEST(cv[r.pi] == c.edge(r.edge)[0], at << ", edge " << r.edge);
    BOOST_TEST(cv[r.pj] == c.edge(r.edge)[1], at << ", edge " << r.edge);
    BOOST_TEST(r.i == st.to_node[r.patch][r.pi], at << ", edge " << r.edge);
    BOOST_TEST(r.j == st.to_node[r.patch][r.pj], at << ", edge " << r.edge);
    node_edges_seen.insert(r.edge);
  }
  std::set<std::pair<int, int> > expected;
  std::set<int> node_edges;
  for(std::size_t p = 0; p < k; ++p)
    for(int f : nodes[node.children[p]].faces)
      for(int e = 0; e < 3; ++e)
        expected.insert({static_cast<int>(p), c.face_edge(f, e)});
  for(int f : node.faces)
    for(int e = 0; e < 3; ++e)
      node_edges.insert(c.face_edge(f, e));
  BOOST_TEST((rows == expected), at << ": " << rows.size() << " rows, " << expected.size() << " occurrences");
  BOOST_TEST(st.rows.size() == expected.size(), at);
  BOOST_TEST((node_edges_seen == node_edges), at << ": not every node edge occurs in a child");
}

// For every inner node: the overlaps list exactly the vertices each pair of children
// shares, as child-local index pairs; the stencil has one row per occurrence of a node edge
// in a child, with local and global indices that agree, and every node edge occurs.
BOOST_AUTO_TEST_CASE(overlaps_and_stencil)
{
  for(const Indexed_mesh& mesh : {tube(12, 40), torus(24, 12), strip(30), merged(sphere(8, 10), strip(6))})
  {
    const SI::Triangle_connectivity c = mesh.connectivity();
    for(const Settings& s : {Settings{6, 0, 0}, Settings{3, 0, 5}, Settings{4, 20, 8}})
    {
      const SI::Patch_hierarchy h(c, s.m, s.seed, s.leaf_faces);
      const std::vector<SI::Patch_node>& nodes = h.nodes();
      int inner = 0;
      for(std::size_t n = 0; n < nodes.size(); ++n)
      {
        const SI::Patch_node& node = nodes[n];
        if(node.children.empty())
          continue;
        ++inner;
        const std::string at = label(mesh, s) + ", node " + std::to_string(n);
        const SI::internal::Node_correspondences nc = SI::internal::make_node_correspondences(c, nodes, node);

        check_overlaps(nodes, node, nc, at);
        check_stencil(c, nodes, node, nc, at);
      }
      BOOST_TEST(inner > 0, label(mesh, s));
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
