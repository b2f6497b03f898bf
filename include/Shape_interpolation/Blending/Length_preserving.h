// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_BLENDING_LENGTH_PRESERVING_H
#define SHAPE_INTERPOLATION_BLENDING_LENGTH_PRESERVING_H

/// \file Length_preserving.h
/// Blending policy of eq. (3): child edge directions at the blended target lengths.

#include <Shape_interpolation/Blending/Blending_stencil.h>
#include <Shape_interpolation/internal/Edge_blending_system.h>

#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationBlending
/// Blending policy (paper eq. 3, the default): the node's vertices solve, in least squares,
/// v_i - v_j = s_ij (x_i^k - x_j^k) / |x_i^k - x_j^k| for every node edge (i, j) and every
/// registered child k holding it, where s_ij is the blended target length; one vertex is
/// pinned. The normal matrix depends on connectivity only: `prepare()` factors it once,
/// `blend()` only back-substitutes.
/// \tparam SolverTraits a model of `SparseLinearAlgebraWithFactorTraits_d`.
template <class SolverTraits>
class Length_preserving_blending
{
public:
  /// The pre-factored system of one node.
  typedef internal::Edge_blending_system<SolverTraits> Node_system;

  /// Builds and factors the system of one node (with a default-constructed `SolverTraits`).
  Node_system prepare(const Blending_stencil& stencil) const { return Node_system(stencil); }

  /// Blends the children (`patches[k]`, child-local rows, moved by `motions[k]`) into
  /// node coordinates (one row per node vertex).
  void blend(const Node_system& system, const Blending_stencil& stencil, const std::vector<const Point_matrix*>& patches,
             const std::vector<Rigid_motion>& motions, const std::vector<double>& target_lengths,
             Point_matrix& out) const
  {
    system.solve(stencil, [&](const Blending_row& row) {
      return internal::blending_edge_vector(row, patches, motions, target_lengths, true);
    }, out);
  }
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_BLENDING_LENGTH_PRESERVING_H
