// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SHAPE_SPACE_INTERNAL_EVENLY_SPACED_H
#define SHAPE_INTERPOLATION_SHAPE_SPACE_INTERNAL_EVENLY_SPACED_H

// Evenly spaced values of an interval: the sample times of key-frame paths and the
// parameters of a path's frames.

#include <cmath>
#include <cstddef>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// `n` values from `first` to `last`, both exact (`first` alone when n = 1), the others
/// first + (last - first) * i / (n - 1): finite whenever last - first is, the quotient taken
/// first where the product would overflow (intervals near the largest double).
inline std::vector<double> evenly_spaced(double first, double last, std::size_t n)
{
  std::vector<double> values(n, first);
  const double span = last - first;
  for(std::size_t i = 1; i + 1 < n; ++i)
  {
    const double product = span * static_cast<double>(i);
    values[i] = first + (std::isfinite(product) ? product / static_cast<double>(n - 1)
                                                : span * (static_cast<double>(i) / static_cast<double>(n - 1)));
  }
  if(n > 1)
    values[n - 1] = last;
  return values;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SHAPE_SPACE_INTERNAL_EVENLY_SPACED_H
