// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_BLENDING_IMPL_VERTEX_AVERAGING_IMPL_H
#define SHAPE_INTERPOLATION_BLENDING_IMPL_VERTEX_AVERAGING_IMPL_H

// The definitions of Blending/Vertex_averaging.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Blending/Vertex_averaging.h>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE Vertex_averaging_blending::Node_system
Vertex_averaging_blending::prepare(const Blending_stencil& stencil) const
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

SHAPE_INTERPOLATION_INLINE void
Vertex_averaging_blending::blend(const Node_system& system, const Blending_stencil& stencil,
                                 const std::vector<const Point_matrix*>& patches,
                                 const std::vector<Rigid_motion>& motions,
                                 const std::vector<double>& /* target_lengths */, Point_matrix& out) const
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

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_BLENDING_IMPL_VERTEX_AVERAGING_IMPL_H
