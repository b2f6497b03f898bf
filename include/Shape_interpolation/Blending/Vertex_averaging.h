// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_BLENDING_VERTEX_AVERAGING_H
#define SHAPE_INTERPOLATION_BLENDING_VERTEX_AVERAGING_H

/// \file Vertex_averaging.h
/// %Blending policy of the paper's first attempt (section 3.2): mean of the registered copies.

#include <Shape_interpolation/Blending/Blending_stencil.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationBlending
/// %Blending policy (paper section 3.2, the first attempt): every node vertex is the mean of
/// its copies in the registered children, R_k x_i^k + t_k. No system is solved; where the
/// children disagree, the averaging shrinks the overlaps and leaves visible seams, which
/// the paper replaced by eq. (1) and then eq. (3). A model of `Blending`.
class Vertex_averaging_blending
{
public:
  /// What is prepared per node: one over the number of copies of every node vertex.
  struct Node_system
  {
    /// One over the number of children holding each node vertex.
    std::vector<double> inverse_copies;
  };

  /// Counts the copies of every node vertex.
  /// \throws Invalid_input if a node vertex is in no child.
  Node_system prepare(const Blending_stencil& stencil) const;

  /// Averages the moved copies of every node vertex (the target lengths are not used).
  void blend(const Node_system& system, const Blending_stencil& stencil, const std::vector<const Point_matrix*>& patches,
             const std::vector<Rigid_motion>& motions, const std::vector<double>& /* target_lengths */,
             Point_matrix& out) const;
};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Blending/impl/Vertex_averaging_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_BLENDING_VERTEX_AVERAGING_H
