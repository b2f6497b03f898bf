// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_BLENDING_INTERNAL_EDGE_BLENDING_SYSTEM_IMPL_H
#define SHAPE_INTERPOLATION_BLENDING_INTERNAL_EDGE_BLENDING_SYSTEM_IMPL_H

// The definitions of Blending/internal/Edge_blending_system.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Blending/internal/Edge_blending_system.h>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE Eigen::RowVector3d
blending_edge_vector(const Blending_row& row, const std::vector<const Point_matrix*>& patches,
                     const std::vector<Rigid_motion>& motions, const std::vector<double>& target_lengths,
                     bool preserve_length)
{
  const Point_matrix& x = *patches[row.patch];
  const Eigen::Vector3d d = motions[row.patch].rotation * (x.row(row.pi) - x.row(row.pj)).transpose();
  if(!preserve_length)
    return d.transpose();
  const double len = d.norm();
  return len > 0 ? Eigen::RowVector3d(d.transpose() * (target_lengths[row.edge] / len)) : Eigen::RowVector3d(d.transpose());
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_BLENDING_INTERNAL_EDGE_BLENDING_SYSTEM_IMPL_H
