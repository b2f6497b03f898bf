// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_INTERNAL_OVERLAP_MOMENTS_H
#define SHAPE_INTERPOLATION_REGISTRATION_INTERNAL_OVERLAP_MOMENTS_H

#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Registration/Patch_overlap.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>

#include <vector>

namespace Shape_interpolation {
namespace internal {

/// Zeroth, first and second moments of the corresponding vertices of two patches a, b of
/// one overlap: everything a least-squares registration needs of their coordinates.
struct Overlap_moments
{
  Eigen::Matrix3d Saa, Sbb, Sab; // sum p_a p_a^T, sum p_b p_b^T, sum p_a p_b^T
  Eigen::Vector3d sa, sb;        // sum p_a, sum p_b
  double count = 0;

  Overlap_moments() = default;
  Overlap_moments(const Point_matrix& a, const Point_matrix& b, const Patch_overlap& o);
};

/// The moments of every overlap of one node.
std::vector<Overlap_moments> overlap_moments(const std::vector<const Point_matrix*>& patches,
                                             const std::vector<Patch_overlap>& overlaps);

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Registration/internal/Overlap_moments_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REGISTRATION_INTERNAL_OVERLAP_MOMENTS_H
