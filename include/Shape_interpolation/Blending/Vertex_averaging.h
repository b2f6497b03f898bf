// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_BLENDING_VERTEX_AVERAGING_H
#define SHAPE_INTERPOLATION_BLENDING_VERTEX_AVERAGING_H

/// \file Vertex_averaging.h
/// %Blending policy of the paper's first attempt (section 3.2): mean of the registered copies.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Pipeline_types.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/Rigid_motion.h>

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
  Node_system prepare(const Blending_stencil& stencil) const
  {
    Node_system system;
    system.inverse_copies.assign(stencil.number_of_vertices, 0.);
    for(const std::vector<int>& to_node : stencil.to_node)
      for(int v : to_node)
        system.inverse_copies[v] += 1;
    for(double& c : system.inverse_copies)
    {
      if(c == 0)
        throw Invalid_input("blending: a node vertex is in no child patch");
      c = 1 / c;
    }
    return system;
  }

  /// Averages the moved copies of every node vertex (the target lengths are not used).
  void blend(const Node_system& system, const Blending_stencil& stencil, const std::vector<const Point_matrix*>& patches,
             const std::vector<Rigid_motion>& motions, const std::vector<double>& /* target_lengths */,
             Point_matrix& out) const
  {
    out.setZero(stencil.number_of_vertices, 3);
    for(std::size_t k = 0; k < patches.size(); ++k)
    {
      const Point_matrix moved = motions[k].transformed(*patches[k]);
      const std::vector<int>& to_node = stencil.to_node[k];
      for(std::size_t i = 0; i < to_node.size(); ++i)
        out.row(to_node[i]) += moved.row(i);
    }
    for(Eigen::Index v = 0; v < out.rows(); ++v)
      out.row(v) *= system.inverse_copies[v];
  }
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_BLENDING_VERTEX_AVERAGING_H
