// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERNAL_PIPELINE_TYPES_IMPL_H
#define SHAPE_INTERPOLATION_INTERNAL_PIPELINE_TYPES_IMPL_H

// The definitions of Pipeline_types.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Pipeline_types.h>

#include <cmath>
#include <string>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE std::string weights_problem(const std::vector<double>& weights)
{
  double sum = 0;
  for(std::size_t i = 0; i < weights.size(); ++i)
  {
    const double w = weights[i];
    if(!std::isfinite(w))
      return "a weight is not finite";
    if(!(std::abs(w) <= max_weight_magnitude))
      return "weight " + std::to_string(i + 1) + " is " + exact_number(w) + ", outside the supported range [-1e7, 1e7]";
    sum += w;
  }
  if(!(std::abs(sum - 1) <= 1e-9))
    return "the weights sum to " + exact_number(sum) + ", not 1";
  return std::string();
}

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

#endif // SHAPE_INTERPOLATION_INTERNAL_PIPELINE_TYPES_IMPL_H
