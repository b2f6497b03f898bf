// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MESH_INTERNAL_POWER_OF_TWO_SCALING_IMPL_H
#define SHAPE_INTERPOLATION_MESH_INTERNAL_POWER_OF_TWO_SCALING_IMPL_H

// The definitions of Mesh/internal/Power_of_two_scaling.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Mesh/internal/Power_of_two_scaling.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE double largest_finite_magnitude(const Point_matrix& x)
{
  double largest = 0;
  for(Eigen::Index i = 0; i < x.size(); ++i)
  {
    const double a = std::abs(x.data()[i]);
    if(a > largest && a <= (std::numeric_limits<double>::max)())
      largest = a;
  }
  return largest;
}

SHAPE_INTERPOLATION_INLINE double largest_finite_magnitude(const std::vector<Point_matrix>& poses)
{
  double largest = 0;
  for(const Point_matrix& x : poses)
    largest = (std::max)(largest, largest_finite_magnitude(x));
  return largest;
}

SHAPE_INTERPOLATION_INLINE int binary_exponent(double m)
{
  int e = 0;
  std::frexp(m, &e);
  return e;
}

SHAPE_INTERPOLATION_INLINE void scale_by_power_of_two(double* x, Eigen::Index n, int e)
{
  if(e == 0)
    return;
  if(e >= -1000 && e <= 1000)
  {
    const double factor = std::ldexp(1.0, e);
    for(Eigen::Index i = 0; i < n; ++i)
      x[i] *= factor;
  }
  else
    for(Eigen::Index i = 0; i < n; ++i)
      x[i] = std::ldexp(x[i], e);
}

SHAPE_INTERPOLATION_INLINE Point_matrix scaled_by_power_of_two(Point_matrix x, int e)
{
  scale_by_power_of_two(x.data(), x.size(), e);
  return x;
}

SHAPE_INTERPOLATION_INLINE std::vector<double> scaled_by_power_of_two(std::vector<double> v, int e)
{
  scale_by_power_of_two(v.data(), static_cast<Eigen::Index>(v.size()), e);
  return v;
}

SHAPE_INTERPOLATION_INLINE std::vector<Point_matrix> scaled_by_power_of_two(std::vector<Point_matrix> poses, int e)
{
  for(Point_matrix& x : poses)
    scale_by_power_of_two(x.data(), x.size(), e);
  return poses;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_MESH_INTERNAL_POWER_OF_TWO_SCALING_IMPL_H
