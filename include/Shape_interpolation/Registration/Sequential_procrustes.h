// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_SEQUENTIAL_PROCRUSTES_H
#define SHAPE_INTERPOLATION_REGISTRATION_SEQUENTIAL_PROCRUSTES_H

/// \file Sequential_procrustes.h
/// Pairwise registration of overlapping patches along a spanning tree.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Registration/Patch_overlap.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/Registration/internal/Overlap_moments.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>

#include <vector>

namespace Shape_interpolation {
namespace internal {

/// Sequential pairwise registration: starting from patch 0 (fixed), the patch sharing the
/// most vertices with the placed ones is Kabsch-fitted onto its placed partner, until all
/// are placed (Prim's maximum spanning tree of the overlap graph).
/// \throws Numerical_failure if the overlap graph is not connected.
void spanning_tree_registration(const std::vector<Patch_overlap>& overlaps, const std::vector<Overlap_moments>& moments,
                                std::vector<Rigid_motion>& motions);

/// The start of every registration: `motions` becomes one identity per patch; for two or
/// more patches, returns the moments of every overlap, after the sequential spanning-tree
/// fit of the motions when `spanning_tree_start`. (Fewer patches: nothing to register.)
std::vector<Overlap_moments> start_registration(const std::vector<const Point_matrix*>& patches,
                                                const std::vector<Patch_overlap>& overlaps, bool spanning_tree_start,
                                                std::vector<Rigid_motion>& motions);

} // namespace internal

/// \ingroup PkgShapeInterpolationRegistration
/// Registration policy: sequential pairwise Procrustes (Besl and McKay's / Horn's closed
/// form, here Kabsch's) along a maximum-overlap spanning tree of the patches. Patch 0
/// stays fixed; each next patch is the one sharing the most vertices with an already placed
/// patch, and is fitted onto that partner alone. Every fit ignores the other overlaps, so
/// errors accumulate along the tree: the alternative the paper rejects (section 3.1), kept
/// for ablation studies. It is also the start of `Williams_bennamoun_registration`.
class Sequential_procrustes_registration
{
public:
  /// Computes one rigid motion per patch (see `Williams_bennamoun_registration`).
  /// \throws Numerical_failure if the overlaps do not connect the patches.
  void operator()(const std::vector<const Point_matrix*>& patches, const std::vector<Patch_overlap>& overlaps,
                  std::vector<Rigid_motion>& motions) const
  {
    internal::start_registration(patches, overlaps, true, motions);
  }
};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Registration/impl/Sequential_procrustes_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REGISTRATION_SEQUENTIAL_PROCRUSTES_H
