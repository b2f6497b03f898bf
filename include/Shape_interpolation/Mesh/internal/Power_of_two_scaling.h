// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MESH_INTERNAL_POWER_OF_TWO_SCALING_H
#define SHAPE_INTERPOLATION_MESH_INTERNAL_POWER_OF_TWO_SCALING_H

// The common scaling that makes the numerics independent of the poses' size: positions and
// lengths are multiplied by a power of two, which is exact, so that the largest coordinate
// magnitude lies in [0.5, 1) while the intrinsic quantities are computed and matched; the
// results are multiplied back. Products of four coordinate differences (dihedral angles)
// and squared lengths then neither underflow nor overflow.

#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <vector>

namespace Shape_interpolation {
namespace internal {

/// The largest finite coordinate magnitude of `x` (0 if none is finite and non-zero).
double largest_finite_magnitude(const Point_matrix& x);

/// The largest finite coordinate magnitude of all `poses`.
double largest_finite_magnitude(const std::vector<Point_matrix>& poses);

/// The binary exponent e of `m` = f 2^e, f in [0.5, 1); 0 for `m` = 0.
int binary_exponent(double m);

/// The binary exponent of the largest finite coordinate magnitude of `x`.
inline int magnitude_exponent(const Point_matrix& x) { return binary_exponent(largest_finite_magnitude(x)); }

/// The binary exponent of the largest finite coordinate magnitude of all `poses`.
inline int magnitude_exponent(const std::vector<Point_matrix>& poses)
{
  return binary_exponent(largest_finite_magnitude(poses));
}

/// Whether quantities of binary exponent `e` are computed as they are: squares and products
/// of four of them stay far from underflow and overflow.
inline bool is_moderate_exponent(int e) { return e >= -64 && e <= 64; }

/// `x` times 2^e, exact unless a coordinate leaves the range of normal doubles.
void scale_by_power_of_two(double* x, Eigen::Index n, int e);

Point_matrix scaled_by_power_of_two(Point_matrix x, int e);

std::vector<double> scaled_by_power_of_two(std::vector<double> v, int e);

std::vector<Point_matrix> scaled_by_power_of_two(std::vector<Point_matrix> poses, int e);

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Mesh/internal/Power_of_two_scaling_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_MESH_INTERNAL_POWER_OF_TWO_SCALING_H
