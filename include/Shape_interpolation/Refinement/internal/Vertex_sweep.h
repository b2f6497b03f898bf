// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_VERTEX_SWEEP_H
#define SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_VERTEX_SWEEP_H

#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <cstddef>
#include <limits>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// Nonlinear Gauss-Seidel on `intrinsic_energy()`: a sweep visits, in index order, the
/// `swept_share` of the vertices whose residuals weigh most (the sum of the squared
/// residuals that depend on the vertex, at the sweep's start: its edges' lengths and the
/// dihedral angles of the interior edges whose wedges hold it), and moves each by one damped
/// Gauss-Newton step on those residuals, the other vertices held. A step is kept only if it
/// lowers their sum, and the damping grows tenfold until it does (at most `damping_trials`
/// times), so E never increases. The correction is local: it removes the high-frequency part
/// of the residuals that a global method leaves, and it is the same for the same input.
class Vertex_sweep
{
public:
  /// The starting damping, relative to the mean diagonal of the vertex's 3 x 3 system.
  static constexpr double initial_damping = 1e-3;
  /// The most damping values tried per vertex.
  static constexpr int damping_trials = 8;
  /// The share of the vertices a sweep moves, those whose residuals weigh most (the others'
  /// steps gain little: on lion and horse frames, sweeping all of them lowers E by no more).
  static constexpr double swept_share = 0.25;

  /// The incidences of `c`'s vertices (`c` must outlive the sweep's calls).
  explicit Vertex_sweep(const Triangle_connectivity& c);

  /// One sweep over the vertices of `x` (positions, one row per vertex of the connectivity)
  /// towards `targets`: over the `swept_share` of them whose residuals weigh most, and at
  /// most `most_vertices` of them. Vertices in no face are not moved.
  void sweep(const Intrinsic_targets& targets, Point_matrix& x,
             std::size_t most_vertices = std::numeric_limits<std::size_t>::max()) const;

private:
  // Flags of the `swept_share` of the vertices of largest local energy in `x`, at most
  // `most_vertices` of them.
  std::vector<char> swept_vertices(const Intrinsic_targets& targets, const Point_matrix& x,
                                   std::size_t most_vertices) const;
  // One damped Gauss-Newton step of vertex v, kept if it lowers its local energy.
  void move_vertex(const Intrinsic_targets& targets, Point_matrix& x, int v) const;
  // The sum of the squared residuals that depend on vertex v.
  double local_energy(const Intrinsic_targets& targets, const Point_matrix& x, int v) const;

  const Triangle_connectivity* m_connectivity;
  // Per vertex v: its edges m_edges[m_edge_begin[v] .. m_edge_begin[v + 1]) and the interior
  // edges whose wedges hold it, m_hinges[m_hinge_begin[v] .. m_hinge_begin[v + 1]).
  std::vector<int> m_edge_begin, m_edges, m_hinge_begin, m_hinges;
};

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Refinement/internal/Vertex_sweep_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_VERTEX_SWEEP_H
