// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERNAL_MULTISCALE_PIPELINE_H
#define SHAPE_INTERPOLATION_INTERNAL_MULTISCALE_PIPELINE_H

#include <Shape_interpolation/Blending/Blending_stencil.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/Patch_hierarchy.h>
#include <Shape_interpolation/Rigid_motion.h>
#include <Shape_interpolation/Timings.h>
#include <Shape_interpolation/Triangle_connectivity.h>
#include <Shape_interpolation/internal/Stopwatch.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace Shape_interpolation {

namespace internal {

/// Calls `f(i)` for i = 0, ..., n - 1: in parallel with TBB when `ConcurrencyTag` is
/// `CGAL::Parallel_tag` and CGAL is linked with TBB, otherwise in order.
template <class ConcurrencyTag, class Function>
void for_each_index(std::size_t n, const Function& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i)
        f(i);
    });
    return;
  }
#endif
  for(std::size_t i = 0; i < n; ++i)
    f(i);
}

/// Greedy construction of one leaf (paper section 3.3): the first triangle from its three
/// lengths, every next one across an edge of a placed triangle from its two other lengths and
/// the dihedral angle at that edge, breadth first. Vertex indices are node-local.
struct Leaf_plan
{
  struct Step
  {
    int a, b, c, d;              // halfedge a->b of a placed face (a, b, c); d is new
    std::array<int, 3> edges;    // global edges ab, ad, db of the new face
    int interior;                // interior index of edge ab (its dihedral angle)
  };
  std::array<int, 3> first;       // vertices of the first face
  std::array<int, 3> first_edges; // its global edges ab, bc, ca
  std::vector<Step> steps;
};

/// The mesh-independent pipeline: connectivity, poses, hierarchy, per-node data. With
/// `ConcurrencyTag` = `CGAL::Parallel_tag` (and TBB) the nodes of one level, the leaves,
/// and the per-node preprocessing run in parallel; results do not depend on it.
template <class Registration, class Blending, class Refinement, class ConcurrencyTag = CGAL::Sequential_tag>
class Multiscale_pipeline
{
  typedef typename Blending::Node_system Node_system;

  struct Inner_node
  {
    std::vector<Patch_overlap> overlaps;
    Blending_stencil stencil;
  };

public:
  Multiscale_pipeline(Triangle_connectivity connectivity, std::vector<Point_matrix> poses,
                      int patches_per_node, int leaf_faces, unsigned int seed, const Registration& registration,
                      const Blending& blending, const Refinement& refinement)
    : m_connectivity(std::move(connectivity)), m_poses(std::move(poses)),
      m_registration(registration), m_blending(blending), m_refinement(refinement)
  {
    Stopwatch clock;
    m_intrinsic = Intrinsic_coordinates(m_connectivity, m_poses);
    m_aligned_poses.push_back(m_poses[0]);
    for(std::size_t p = 1; p < m_poses.size(); ++p)
      m_aligned_poses.push_back(best_rigid_motion(m_poses[p], m_poses[0]).transformed(m_poses[p]));
    std::vector<char> in_a_face(m_connectivity.number_of_vertices(), 0);
    for(const std::array<int, 3>& f : m_connectivity.faces())
      for(int v : f)
        in_a_face[v] = 1;
    for(std::size_t v = 0; v < in_a_face.size(); ++v)
      if(!in_a_face[v])
        m_free_vertices.push_back(static_cast<int>(v));
    m_hierarchy = Patch_hierarchy(m_connectivity, patches_per_node, seed, leaf_faces);
    const std::vector<Patch_node>& nodes = m_hierarchy.nodes();
    m_slot.assign(nodes.size(), -1);
    std::vector<int> inner_nodes; // node of every inner node
    for(std::size_t n = 0; n < nodes.size(); ++n)
    {
      const Patch_node& node = nodes[n];
      std::vector<int>& list = node.children.empty() ? m_leaf_nodes : inner_nodes;
      m_slot[n] = static_cast<int>(list.size());
      list.push_back(static_cast<int>(n));
      if(!node.children.empty())
      {
        if(m_levels.size() <= static_cast<std::size_t>(node.level))
          m_levels.resize(node.level + 1);
        m_levels[node.level].push_back(static_cast<int>(n));
      }
    }
    m_leaves.resize(m_leaf_nodes.size());
    for_each_index<ConcurrencyTag>(m_leaf_nodes.size(),
                                   [&](std::size_t i) { m_leaves[i] = make_leaf_plan(nodes[m_leaf_nodes[i]]); });
    m_inner.resize(inner_nodes.size());
    for_each_index<ConcurrencyTag>(inner_nodes.size(),
                                   [&](std::size_t i) { m_inner[i] = make_inner_node(nodes, nodes[inner_nodes[i]]); });
    m_timings.splitting_ms = clock.lap();
    m_systems.resize(m_inner.size());
    for_each_index<ConcurrencyTag>(m_inner.size(),
                                   [&](std::size_t i) { m_systems[i].emplace(m_blending.prepare(m_inner[i].stencil)); });
    m_refinement_state = m_refinement.prepare(m_connectivity);
    m_timings.factorizing_ms = clock.lap();
  }

  const Triangle_connectivity& connectivity() const { return m_connectivity; }
  const std::vector<Point_matrix>& poses() const { return m_poses; }
  const Patch_hierarchy& hierarchy() const { return m_hierarchy; }
  const Intrinsic_coordinates& intrinsic_coordinates() const { return m_intrinsic; }
  const Preprocessing_timings& preprocessing_timings() const { return m_timings; }

  /// The linear blend of the poses.
  Point_matrix linear_blend(const std::vector<double>& weights) const
  {
    Point_matrix x = Point_matrix::Zero(m_connectivity.number_of_vertices(), 3);
    for(std::size_t p = 0; p < m_poses.size(); ++p)
      x += weights[p] * m_poses[p];
    return x;
  }

  /// The blended targets of `weights`, each length multiplied by `length_scales[e]`
  /// unless `length_scales` is empty.
  Intrinsic_targets targets(const std::vector<double>& weights, const std::vector<double>& length_scales) const
  {
    Intrinsic_targets targets;
    m_intrinsic.blend(weights, targets);
    for(std::size_t e = 0; e < length_scales.size(); ++e)
      targets.edge_lengths[e] *= length_scales[e];
    return targets;
  }

  /// One frame. `weights` and `length_scales` (empty, or one positive factor per edge)
  /// are already validated. Without `refined` the hierarchy's result is returned as it is.
  void interpolate(const std::vector<double>& weights, const std::vector<double>& length_scales, Point_matrix& out,
                   Frame_timings* timings, bool refined = true) const
  {
    Stopwatch total, clock;
    Frame_timings t;
    const Intrinsic_targets targets = this->targets(weights, length_scales);

    const std::vector<Patch_node>& nodes = m_hierarchy.nodes();
    std::vector<Point_matrix> coordinates(nodes.size());
    for_each_index<ConcurrencyTag>(m_leaf_nodes.size(), [&](std::size_t i) {
      build_leaf(m_leaves[i], targets, coordinates[m_leaf_nodes[i]]);
    });
    t.interpolation_ms = clock.lap();

    // Bottom-up, one level at a time: the nodes of a level are independent.
    for(std::size_t l = m_levels.size(); l-- > 0;)
    {
      const std::vector<int>& level = m_levels[l];
      auto children_of = [&](int n) {
        std::vector<const Point_matrix*> patches;
        for(int c : nodes[n].children)
          patches.push_back(&coordinates[c]);
        return patches;
      };
      std::vector<std::vector<Rigid_motion> > motions(level.size());
      for_each_index<ConcurrencyTag>(level.size(), [&](std::size_t i) {
        m_registration(children_of(level[i]), m_inner[m_slot[level[i]]].overlaps, motions[i]);
      });
      t.registration_ms += clock.lap();
      for_each_index<ConcurrencyTag>(level.size(), [&](std::size_t i) {
        const int n = level[i];
        m_blending.blend(*m_systems[m_slot[n]], m_inner[m_slot[n]].stencil, children_of(n), motions[i],
                         targets.edge_lengths, coordinates[n]);
        for(int c : nodes[n].children)
          coordinates[c] = Point_matrix();
      });
      t.blending_ms += clock.lap();
    }

    // Each root is placed rigidly onto the linear blend of its vertices; vertices of no
    // face keep the linear blend, vertices of several components get the mean placement.
    const Point_matrix linear = linear_blend(weights);
    out = linear;
    std::vector<int> count(m_connectivity.number_of_vertices(), 0);
    for(int root : m_hierarchy.roots())
    {
      const std::vector<int>& vertices = nodes[root].vertices;
      Point_matrix target(vertices.size(), 3);
      for(std::size_t i = 0; i < vertices.size(); ++i)
        target.row(i) = linear.row(vertices[i]);
      const Point_matrix placed = best_rigid_motion(coordinates[root], target).transformed(coordinates[root]);
      for(std::size_t i = 0; i < vertices.size(); ++i)
      {
        const int v = vertices[i];
        out.row(v) = (count[v] == 0 ? placed.row(i) : Eigen::RowVector3d(out.row(v) + placed.row(i)));
        ++count[v];
      }
    }
    for(std::size_t v = 0; v < count.size(); ++v)
      if(count[v] > 1)
        out.row(v) /= count[v];
    t.blending_ms += clock.lap();

    if(refined)
      refine_from_the_better_start(targets, weights, out);
    t.refinement_ms = clock.lap();
    t.total_ms = total.lap();
    if(timings != nullptr)
      *timings = t;
  }

private:
  // Start safeguard: the linear blend is always a valid candidate. It blends the poses
  // rigidly aligned onto the first one, so that moving a pose rigidly does not change the
  // result's shape, and is itself aligned onto x. Both starts get one refinement iteration
  // (an unrefined start can look better than it refines), and the one of lower energy then
  // gets the full refinement. Without refinement the hierarchy's result is returned as it is.
  void refine_from_the_better_start(const Intrinsic_targets& targets, const std::vector<double>& weights,
                                    Point_matrix& x) const
  {
    const int iterations = m_refinement.iterations();
    if(iterations <= 0)
      return;
    Point_matrix from_linear = Point_matrix::Zero(x.rows(), 3);
    for(std::size_t p = 0; p < m_aligned_poses.size(); ++p)
      from_linear += weights[p] * m_aligned_poses[p];
    from_linear = best_rigid_motion(from_linear, x).transformed(from_linear);
    m_refinement.refine(m_refinement_state, m_connectivity, targets, x, 1);
    m_refinement.refine(m_refinement_state, m_connectivity, targets, from_linear, 1);
    if(intrinsic_energy(m_connectivity, targets, from_linear) < intrinsic_energy(m_connectivity, targets, x))
    {
      for(int v : m_free_vertices) // they keep the linear blend of the unaligned poses
        from_linear.row(v) = x.row(v);
      x.swap(from_linear);
    }
    m_refinement.refine(m_refinement_state, m_connectivity, targets, x, iterations);
  }

  static int local_index(const std::vector<int>& sorted, int global)
  {
    return static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), global) - sorted.begin());
  }

  Leaf_plan make_leaf_plan(const Patch_node& node) const
  {
    const Triangle_connectivity& c = m_connectivity;
    const std::vector<int>& faces = node.faces;
    auto local = [&](int v) { return local_index(node.vertices, v); };
    Leaf_plan plan;
    const std::array<int, 3>& f0 = c.face(faces.front());
    plan.first = {local(f0[0]), local(f0[1]), local(f0[2])};
    plan.first_edges = {c.face_edge(faces.front(), 0), c.face_edge(faces.front(), 1),
                        c.face_edge(faces.front(), 2)};
    std::vector<char> visited(faces.size(), 0), placed(node.vertices.size(), 0);
    for(int v : plan.first)
      placed[v] = 1;
    visited[0] = 1;
    std::vector<int> queue(1, faces.front());
    for(std::size_t q = 0; q < queue.size(); ++q)
    {
      const int f = queue[q];
      const std::array<int, 3>& fv = c.face(f);
      for(int k = 0; k < 3; ++k)
      {
        const int g = c.face_neighbor(f, k);
        if(g == -1)
          continue;
        const int slot = local_index(faces, g);
        if(slot == static_cast<int>(faces.size()) || faces[slot] != g || visited[slot])
          continue;
        visited[slot] = 1;
        queue.push_back(g);
        const int a = fv[k], b = fv[(k + 1) % 3];
        const std::array<int, 3>& gv = c.face(g);
        int s = 0; // side of g holding halfedge b->a
        while(gv[s] != b)
          ++s;
        const int d = gv[(s + 2) % 3];
        if(placed[local(d)])
          continue; // a fan closes here: blending smooths the gap
        placed[local(d)] = 1;
        Leaf_plan::Step step;
        step.a = local(a);
        step.b = local(b);
        step.c = local(fv[(k + 2) % 3]);
        step.d = local(d);
        step.edges = {c.face_edge(g, s), c.face_edge(g, (s + 1) % 3), c.face_edge(g, (s + 2) % 3)};
        step.interior = c.interior_index(c.face_edge(f, k));
        plan.steps.push_back(step);
      }
    }
    return plan;
  }

  Inner_node make_inner_node(const std::vector<Patch_node>& nodes, const Patch_node& node) const
  {
    const Triangle_connectivity& c = m_connectivity;
    Inner_node inner;
    Blending_stencil& stencil = inner.stencil;
    stencil.number_of_vertices = static_cast<int>(node.vertices.size());
    const int m = static_cast<int>(node.children.size());
    std::vector<std::vector<std::pair<int, int> > > copies(node.vertices.size());
    stencil.to_node.resize(m);
    for(int k = 0; k < m; ++k)
    {
      const Patch_node& child = nodes[node.children[k]];
      std::vector<int>& to_node = stencil.to_node[k];
      to_node.resize(child.vertices.size());
      for(std::size_t i = 0; i < child.vertices.size(); ++i)
      {
        to_node[i] = local_index(node.vertices, child.vertices[i]);
        copies[to_node[i]].push_back({k, static_cast<int>(i)});
      }
      std::vector<int> edges;
      for(int f : child.faces)
        for(int s = 0; s < 3; ++s)
          edges.push_back(c.face_edge(f, s));
      std::sort(edges.begin(), edges.end());
      edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
      for(int e : edges)
      {
        Blending_row row;
        row.patch = k;
        row.pi = local_index(child.vertices, c.edge(e)[0]);
        row.pj = local_index(child.vertices, c.edge(e)[1]);
        row.i = to_node[row.pi];
        row.j = to_node[row.pj];
        row.edge = e;
        stencil.rows.push_back(row);
      }
    }
    std::map<std::pair<int, int>, std::size_t> overlap_of;
    for(const std::vector<std::pair<int, int> >& list : copies)
      for(std::size_t x = 0; x < list.size(); ++x)
        for(std::size_t y = x + 1; y < list.size(); ++y)
        {
          const std::pair<int, int> key(list[x].first, list[y].first);
          auto it = overlap_of.find(key);
          if(it == overlap_of.end())
          {
            it = overlap_of.emplace(key, inner.overlaps.size()).first;
            Patch_overlap o;
            o.first = key.first;
            o.second = key.second;
            inner.overlaps.push_back(o);
          }
          inner.overlaps[it->second].vertex_pairs.push_back({list[x].second, list[y].second});
        }
    return inner;
  }

  void build_leaf(const Leaf_plan& plan, const Intrinsic_targets& targets, Point_matrix& x) const
  {
    const std::vector<double>& l = targets.edge_lengths;
    // Every vertex of a leaf is placed once: by the first face or by one step.
    x.setZero(static_cast<Eigen::Index>(plan.steps.size() + 3), 3);
    const std::array<double, 3> t0 = Intrinsic_coordinates::repaired_triangle(
      {l[plan.first_edges[0]], l[plan.first_edges[1]], l[plan.first_edges[2]]});
    const double ab = t0[0], bc = t0[1], ca = t0[2];
    const double cx = ab > 0 ? (ab * ab + ca * ca - bc * bc) / (2 * ab) : 0.;
    x.row(plan.first[1]) << ab, 0, 0;
    x.row(plan.first[2]) << cx, std::sqrt((std::max)(0., ca * ca - cx * cx)), 0;
    for(const Leaf_plan::Step& s : plan.steps)
    {
      const std::array<double, 3> t = Intrinsic_coordinates::repaired_triangle(
        {l[s.edges[0]], l[s.edges[1]], l[s.edges[2]]});
      const double ad = t[1], bd = t[2];
      const Eigen::Vector3d a = x.row(s.a).transpose(), b = x.row(s.b).transpose(),
                            c = x.row(s.c).transpose();
      const double len = (b - a).norm();
      // Degenerate placed geometry (zero-length edge, needle face) gets an arbitrary but
      // finite frame instead of a division by zero.
      const Eigen::Vector3d e = len > 0 ? Eigen::Vector3d((b - a) / len) : Eigen::Vector3d::UnitX();
      Eigen::Vector3d u = (c - a) - (c - a).dot(e) * e;
      const double un = u.norm();
      u = un > 0 ? Eigen::Vector3d(u / un) : Eigen::Vector3d(e.unitOrthogonal());
      const Eigen::Vector3d n = e.cross(u);
      const double theta = targets.dihedral_angles[s.interior];
      const double along = len > 0 ? (ad * ad - bd * bd + len * len) / (2 * len) : 0.;
      const double height = std::sqrt((std::max)(0., ad * ad - along * along));
      x.row(s.d) = (a + along * e + height * (-std::cos(theta) * u - std::sin(theta) * n)).transpose();
    }
  }

  Triangle_connectivity m_connectivity;
  std::vector<Point_matrix> m_poses;
  std::vector<Point_matrix> m_aligned_poses; // each pose rigidly aligned onto the first
  std::vector<int> m_free_vertices;          // vertices in no face
  Registration m_registration;
  Blending m_blending;
  Refinement m_refinement;
  typename Refinement::State m_refinement_state;
  Intrinsic_coordinates m_intrinsic;
  Patch_hierarchy m_hierarchy;
  std::vector<int> m_slot;        // index into m_leaves or m_inner
  std::vector<int> m_leaf_nodes;  // node of every leaf plan
  std::vector<std::vector<int> > m_levels; // inner nodes by level
  std::vector<Leaf_plan> m_leaves;
  std::vector<Inner_node> m_inner;
  std::vector<std::optional<Node_system> > m_systems; // built in place, in parallel when enabled
  Preprocessing_timings m_timings;
};

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTERNAL_MULTISCALE_PIPELINE_H
