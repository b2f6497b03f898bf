// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_PIPELINE_INTERNAL_MULTISCALE_PIPELINE_H
#define SHAPE_INTERPOLATION_PIPELINE_INTERNAL_MULTISCALE_PIPELINE_H

// The orchestrator of the stages: the intrinsic coordinates (Intrinsic_coordinates.h), the
// hierarchy (Patch_hierarchy.h), the leaves (Leaf_construction.h), the registration and
// blending of every inner node (Node_correspondences.h and the policies), the rigid
// placement of the roots, and the refinement (Refinement_start.h). All of them work on the
// poses scaled by one power of two (Power_of_two_scaling.h), and the frames are scaled back.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Hierarchy/Patch_hierarchy.h>
#include <Shape_interpolation/Hierarchy/internal/Leaf_construction.h>
#include <Shape_interpolation/Hierarchy/internal/Node_correspondences.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Mesh/internal/Power_of_two_scaling.h>
#include <Shape_interpolation/Refinement/internal/Refinement_start.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/Timings.h>
#include <Shape_interpolation/internal/Parallel_for.h>

#include <CGAL/tags.h>

#include <optional>
#include <utility>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// The mesh-independent pipeline: connectivity, poses, hierarchy, per-node data. With
/// `ConcurrencyTag` = `CGAL::Parallel_tag` (and TBB) the nodes of one level, the leaves,
/// and the per-node preprocessing run in parallel; results do not depend on it.
template <class Registration, class Blending, class Refinement, class ConcurrencyTag = CGAL::Sequential_tag>
class Multiscale_pipeline
{
  // An inner node of the hierarchy with what its registration and blending work on.
  struct Inner_node
  {
    int node;
    Node_correspondences correspondences;
    std::optional<typename Blending::Node_system> system; // built in place, in parallel when enabled
  };

public:
  /// The pipeline of `poses` on `connectivity`, split by `hierarchy` (built on it in
  /// `hierarchy_ms` milliseconds, which count as splitting time).
  Multiscale_pipeline(Triangle_connectivity connectivity, std::vector<Point_matrix> poses, Patch_hierarchy hierarchy,
                      double hierarchy_ms, const Registration& registration, const Blending& blending,
                      const Refinement& refinement);

  const Triangle_connectivity& connectivity() const { return m_connectivity; }
  const std::vector<Point_matrix>& poses() const { return m_poses; }
  const Patch_hierarchy& hierarchy() const { return m_hierarchy; }
  const Preprocessing_timings& preprocessing_timings() const { return m_timings; }
  const Refinement& refinement() const { return m_refinement.policy(); }
  int exponent() const { return m_exponent; }
  const typename Refinement::State& refinement_state() const { return m_refinement.state(); }

  /// The units of a result: the poses', or those of the poses scaled by 2^-exponent() (the
  /// pipeline's and the refinement state's).
  enum class Units
  {
    poses,
    normalised
  };

  /// The linear blend of the poses.
  Point_matrix linear_blend(const std::vector<double>& weights) const { return weighted_sum(m_poses, weights); }

  /// The blended targets of `weights`, each length multiplied by `length_scales[e]`
  /// unless `length_scales` is empty.
  Intrinsic_targets targets(const std::vector<double>& weights, const std::vector<double>& length_scales,
                            Units units = Units::poses) const;

  /// One frame. `weights` and `length_scales` (empty, or one positive factor per edge)
  /// are already validated. Without `refined` the hierarchy's result is returned as it is.
  /// If `start` is not null it receives the start of the refinement (Refinement_start).
  void interpolate(const std::vector<double>& weights, const std::vector<double>& length_scales, Point_matrix& out,
                   Frame_timings* timings, bool refined = true, Point_matrix* start = nullptr,
                   Units units = Units::poses) const;

  /// `x` (normalised) in the poses' units.
  Point_matrix in_pose_units(Point_matrix x) const { return scaled_by_power_of_two(std::move(x), m_exponent); }
  /// `x` (in the poses' units) normalised.
  Point_matrix normalised(Point_matrix x) const { return scaled_by_power_of_two(std::move(x), -m_exponent); }

private:

  // Bottom-up, one level at a time (the nodes of a level are independent): every inner
  // node's children are registered and blended into its coordinates, and then released.
  void register_and_blend(const Intrinsic_targets& targets, std::vector<Point_matrix>& coordinates, Frame_timings& t,
                          Stopwatch& clock) const;

  // Each root is placed rigidly onto the linear blend of its vertices; vertices of no face
  // keep the linear blend, vertices of several components get the mean placement.
  void place_roots(const std::vector<Point_matrix>& coordinates, const Point_matrix& linear, Point_matrix& out) const;

  Triangle_connectivity m_connectivity;
  std::vector<Point_matrix> m_poses;
  int m_exponent; // the binary exponent of the poses' largest coordinate magnitude
  Patch_hierarchy m_hierarchy;
  Intrinsic_coordinates m_intrinsic;
  std::vector<Leaf_plan> m_leaves;
  std::vector<Inner_node> m_inner;
  std::vector<std::vector<int> > m_levels; // indices into m_inner, by level of their node
  Registration m_registration;
  Blending m_blending;
  Refinement_start<Refinement> m_refinement;
  Preprocessing_timings m_timings;
};

template <class Registration, class Blending, class Refinement, class ConcurrencyTag>
Multiscale_pipeline<Registration, Blending, Refinement, ConcurrencyTag>::Multiscale_pipeline(
  Triangle_connectivity connectivity, std::vector<Point_matrix> poses, Patch_hierarchy hierarchy, double hierarchy_ms,
  const Registration& registration, const Blending& blending, const Refinement& refinement)
  : m_connectivity(std::move(connectivity)), m_poses(std::move(poses)), m_exponent(magnitude_exponent(m_poses)),
    m_hierarchy(std::move(hierarchy)), m_registration(registration), m_blending(blending), m_refinement(refinement)
{
  Stopwatch clock;
  const std::vector<Point_matrix> normalised_poses = scaled_by_power_of_two(m_poses, -m_exponent);
  m_intrinsic = Intrinsic_coordinates(m_connectivity, normalised_poses);
  const std::vector<Patch_node>& nodes = m_hierarchy.nodes();
  for(std::size_t n = 0; n < nodes.size(); ++n)
  {
    const Patch_node& node = nodes[n];
    if(node.children.empty())
    {
      m_leaves.emplace_back();
      m_leaves.back().node = static_cast<int>(n);
      continue;
    }
    if(m_levels.size() <= static_cast<std::size_t>(node.level))
      m_levels.resize(node.level + 1);
    m_levels[node.level].push_back(static_cast<int>(m_inner.size()));
    m_inner.push_back(Inner_node{static_cast<int>(n), Node_correspondences(), std::nullopt});
  }
  for_each_index<ConcurrencyTag>(m_leaves.size(), [&](std::size_t i) {
    const int n = m_leaves[i].node;
    m_leaves[i] = make_leaf_plan(m_connectivity, nodes[n], n);
  });
  for_each_index<ConcurrencyTag>(m_inner.size(), [&](std::size_t i) {
    m_inner[i].correspondences = make_node_correspondences(m_connectivity, nodes, nodes[m_inner[i].node]);
  });
  m_timings.splitting_ms = hierarchy_ms + clock.lap();
  for_each_index<ConcurrencyTag>(m_inner.size(), [&](std::size_t i) {
    m_inner[i].system.emplace(m_blending.prepare(m_inner[i].correspondences.stencil));
  });
  m_refinement.prepare(m_connectivity, normalised_poses);
  m_timings.factorizing_ms = clock.lap();
}

template <class Registration, class Blending, class Refinement, class ConcurrencyTag>
Intrinsic_targets Multiscale_pipeline<Registration, Blending, Refinement, ConcurrencyTag>::targets(
  const std::vector<double>& weights, const std::vector<double>& length_scales, Units units) const
{
  Intrinsic_targets targets;
  m_intrinsic.blend(weights, targets);
  for(std::size_t e = 0; e < length_scales.size(); ++e)
    targets.edge_lengths[e] *= length_scales[e];
  if(units == Units::poses)
    targets.edge_lengths = scaled_by_power_of_two(std::move(targets.edge_lengths), m_exponent);
  return targets;
}

template <class Registration, class Blending, class Refinement, class ConcurrencyTag>
void Multiscale_pipeline<Registration, Blending, Refinement, ConcurrencyTag>::interpolate(
  const std::vector<double>& weights, const std::vector<double>& length_scales, Point_matrix& out,
  Frame_timings* timings, bool refined, Point_matrix* start, Units units) const
{
  Stopwatch total, clock;
  Frame_timings t;
  const Intrinsic_targets targets = this->targets(weights, length_scales, Units::normalised);
  std::vector<Point_matrix> coordinates(m_hierarchy.nodes().size()); // per node, until its parent is blended
  for_each_index<ConcurrencyTag>(m_leaves.size(), [&](std::size_t i) {
    build_leaf(m_leaves[i], targets, coordinates[m_leaves[i].node]);
  });
  t.targets_and_leaves_ms = clock.lap();
  register_and_blend(targets, coordinates, t, clock);
  place_roots(coordinates, normalised(linear_blend(weights)), out);
  t.blending_ms += clock.lap();
  if(refined)
    m_refinement.refine(m_connectivity, targets, weights, out, start);
  else if(start != nullptr)
    *start = out;
  if(units == Units::poses)
  {
    out = in_pose_units(std::move(out));
    if(start != nullptr)
      *start = in_pose_units(std::move(*start));
  }
  if(!out.allFinite())
    throw Numerical_failure("interpolation: the frame has a non-finite coordinate");
  t.refinement_ms = clock.lap();
  t.total_ms = total.lap();
  if(timings != nullptr)
    *timings = t;
}

template <class Registration, class Blending, class Refinement, class ConcurrencyTag>
void Multiscale_pipeline<Registration, Blending, Refinement, ConcurrencyTag>::register_and_blend(
  const Intrinsic_targets& targets, std::vector<Point_matrix>& coordinates, Frame_timings& t, Stopwatch& clock) const
{
  const std::vector<Patch_node>& nodes = m_hierarchy.nodes();
  for(std::size_t l = m_levels.size(); l-- > 0;)
  {
    const std::vector<int>& level = m_levels[l];
    auto children_of = [&](const Inner_node& inner) {
      std::vector<const Point_matrix*> patches;
      for(int c : nodes[inner.node].children)
        patches.push_back(&coordinates[c]);
      return patches;
    };
    std::vector<std::vector<Rigid_motion> > motions(level.size());
    for_each_index<ConcurrencyTag>(level.size(), [&](std::size_t i) {
      const Inner_node& inner = m_inner[level[i]];
      m_registration(children_of(inner), inner.correspondences.overlaps, motions[i]);
    });
    t.registration_ms += clock.lap();
    for_each_index<ConcurrencyTag>(level.size(), [&](std::size_t i) {
      const Inner_node& inner = m_inner[level[i]];
      m_blending.blend(*inner.system, inner.correspondences.stencil, children_of(inner), motions[i],
                       targets.edge_lengths, coordinates[inner.node]);
      for(int c : nodes[inner.node].children)
        coordinates[c] = Point_matrix();
    });
    t.blending_ms += clock.lap();
  }
}

template <class Registration, class Blending, class Refinement, class ConcurrencyTag>
void Multiscale_pipeline<Registration, Blending, Refinement, ConcurrencyTag>::place_roots(
  const std::vector<Point_matrix>& coordinates, const Point_matrix& linear, Point_matrix& out) const
{
  const std::vector<Patch_node>& nodes = m_hierarchy.nodes();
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
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_PIPELINE_INTERNAL_MULTISCALE_PIPELINE_H
