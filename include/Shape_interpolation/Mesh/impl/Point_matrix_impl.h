// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MESH_IMPL_POINT_MATRIX_IMPL_H
#define SHAPE_INTERPOLATION_MESH_IMPL_POINT_MATRIX_IMPL_H

// The definitions of Point_matrix.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Mesh/Point_matrix.h>


namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE Point_matrix weighted_sum(const std::vector<Point_matrix>& points,
                                                     const std::vector<double>& weights)
{
  Point_matrix x = Point_matrix::Zero(points.front().rows(), 3);
  for(std::size_t p = 0; p < points.size(); ++p)
    x += weights[p] * points[p];
  return x;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_MESH_IMPL_POINT_MATRIX_IMPL_H
