// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_SEQUENTIAL_PROCRUSTES_H
#define SHAPE_INTERPOLATION_REGISTRATION_SEQUENTIAL_PROCRUSTES_H

/// \file Sequential_procrustes.h
/// Pairwise registration of overlapping patches along a spanning tree.

#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/Patch_hierarchy.h>
#include <Shape_interpolation/Rigid_motion.h>
#include <Shape_interpolation/internal/Overlap_moments.h>

#include <vector>

namespace Shape_interpolation {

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

#endif // SHAPE_INTERPOLATION_REGISTRATION_SEQUENTIAL_PROCRUSTES_H
