// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTRINSIC_INTERNAL_DISPLACEMENT_NORMS_H
#define SHAPE_INTERPOLATION_INTRINSIC_INTERNAL_DISPLACEMENT_NORMS_H

// The two sizes of a displacement of every vertex (one row per vertex) that the coherence
// of frames is measured by: the root mean square and the largest vertex displacement.

#include <Shape_interpolation/Mesh/Point_matrix.h>

#include <cmath>

namespace Shape_interpolation {
namespace internal {

/// The root mean square of the rows' lengths of `d` (at least one row).
inline double rms_norm(const Point_matrix& d) { return std::sqrt(d.rowwise().squaredNorm().mean()); }

/// The largest row length of `d` (at least one row).
inline double largest_norm(const Point_matrix& d) { return d.rowwise().norm().maxCoeff(); }

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTRINSIC_INTERNAL_DISPLACEMENT_NORMS_H
