// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTRINSIC_IMPL_POSE_WEIGHTS_IMPL_H
#define SHAPE_INTERPOLATION_INTRINSIC_IMPL_POSE_WEIGHTS_IMPL_H

// The definitions of Pose_weights.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Pose_weights.h>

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

} // namespace internal

SHAPE_INTERPOLATION_INLINE void check_weights(const std::vector<double>& weights, std::size_t number_of_poses)
{
  if(weights.size() != number_of_poses)
    throw Invalid_input("got " + std::to_string(weights.size()) + " weights for " +
                        std::to_string(number_of_poses) + " poses");
  const std::string problem = internal::weights_problem(weights);
  if(!problem.empty())
    throw Invalid_input(problem);
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTRINSIC_IMPL_POSE_WEIGHTS_IMPL_H
