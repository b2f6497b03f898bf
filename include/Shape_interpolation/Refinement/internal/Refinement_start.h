// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REFINEMENT_START_H
#define SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REFINEMENT_START_H

// The last stage of a frame: the refinement policy, run from the better of two starts.

#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>

#include <array>
#include <type_traits>
#include <utility>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// A refinement policy (a model of `Refinement`) with its prepared state and the start
/// safeguard: the linear blend of the poses is always a valid candidate start. It blends
/// the poses rigidly aligned onto the first one, so that moving a pose rigidly does not
/// change the result's shape, and is itself aligned onto the hierarchy's result. Both
/// starts get the policy's probe (an unrefined start can look better than it refines), and
/// the one of lower energy then gets the full refinement.
/// Whether `Refinement` has the optional `prepare(c, reference_lengths)` of the concept.
template <class Refinement, class = void>
struct takes_reference_lengths : std::false_type
{
};

template <class Refinement>
struct takes_reference_lengths<Refinement,
                               std::void_t<decltype(std::declval<const Refinement&>().prepare(
                                 std::declval<const Triangle_connectivity&>(), std::declval<const std::vector<double>&>()))> >
  : std::true_type
{
};

/// The mean over `poses` of every edge's length.
inline std::vector<double> mean_edge_lengths(const Triangle_connectivity& c, const std::vector<Point_matrix>& poses)
{
  std::vector<double> mean(c.number_of_edges(), 0.);
  for(const Point_matrix& pose : poses)
  {
    const std::vector<double> lengths = Intrinsic_coordinates::edge_lengths(c, pose);
    for(std::size_t e = 0; e < mean.size(); ++e)
      mean[e] += lengths[e] / static_cast<double>(poses.size());
  }
  return mean;
}

template <class Refinement>
class Refinement_start
{
public:
  explicit Refinement_start(const Refinement& refinement) : m_refinement(refinement) {}

  /// Prepares the policy for `c` (the factorizations of the preprocessing), with the mean of
  /// the poses' edge lengths as reference lengths when the policy takes them, and the
  /// linear start for `poses`.
  void prepare(const Triangle_connectivity& c, const std::vector<Point_matrix>& poses)
  {
    if constexpr(takes_reference_lengths<Refinement>::value)
      m_state = m_refinement.prepare(c, mean_edge_lengths(c, poses));
    else
      m_state = m_refinement.prepare(c);
    m_aligned_poses.clear();
    m_aligned_poses.push_back(poses[0]);
    for(std::size_t p = 1; p < poses.size(); ++p)
      m_aligned_poses.push_back(best_rigid_motion(poses[p], poses[0]).transformed(poses[p]));
    std::vector<char> in_a_face(c.number_of_vertices(), 0);
    for(const std::array<int, 3>& f : c.faces())
      for(int v : f)
        in_a_face[v] = 1;
    m_free_vertices.clear();
    for(std::size_t v = 0; v < in_a_face.size(); ++v)
      if(!in_a_face[v])
        m_free_vertices.push_back(static_cast<int>(v));
  }

  /// Refines `x`, the hierarchy's frame of `weights`, from the better start; a policy
  /// that is not enabled leaves it as it is. If `start` is not null it receives the start
  /// the refinement ran from, after its probe (`x` itself when the policy is not enabled).
  void refine(const Triangle_connectivity& c, const Intrinsic_targets& targets, const std::vector<double>& weights,
              Point_matrix& x, Point_matrix* start = nullptr) const
  {
    if(!m_refinement.is_enabled())
    {
      if(start != nullptr)
        *start = x;
      return;
    }
    Point_matrix from_linear = weighted_sum(m_aligned_poses, weights);
    from_linear = best_rigid_motion(from_linear, x).transformed(from_linear);
    m_refinement.probe(m_state, c, targets, x);
    m_refinement.probe(m_state, c, targets, from_linear);
    if(intrinsic_energy(c, targets, from_linear) < intrinsic_energy(c, targets, x))
    {
      for(int v : m_free_vertices) // they keep the linear blend of the unaligned poses
        from_linear.row(v) = x.row(v);
      x.swap(from_linear);
    }
    if(start != nullptr)
      *start = x;
    m_refinement.refine(m_state, c, targets, x);
  }

  /// The policy.
  const Refinement& policy() const { return m_refinement; }
  /// Its state, prepared by `prepare()`.
  const typename Refinement::State& state() const { return m_state; }

private:
  Refinement m_refinement;
  typename Refinement::State m_state;
  std::vector<Point_matrix> m_aligned_poses; // each pose rigidly aligned onto the first
  std::vector<int> m_free_vertices;          // vertices in no face
};

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REFINEMENT_START_H
