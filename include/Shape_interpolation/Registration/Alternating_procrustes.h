// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_ALTERNATING_PROCRUSTES_H
#define SHAPE_INTERPOLATION_REGISTRATION_ALTERNATING_PROCRUSTES_H

/// \file Alternating_procrustes.h
/// Multi-view registration by fitting each patch in turn onto all its neighbours.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Registration/Patch_overlap.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/Registration/Sequential_procrustes.h>
#include <Shape_interpolation/Registration/internal/Overlap_moments.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>

#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRegistration
/// Registration policy: alternating Procrustes, the "one view against all others" scheme of
/// the N-view methods compared by Cunnington and Stoddart (the paper's reference [10]).
/// Starting from the sequential spanning-tree fit (`Sequential_procrustes_registration`),
/// a sweep visits patches 1, ..., m-1 and replaces the rigid motion of each by the
/// closed-form (Kabsch) fit of all its shared vertices onto their copies in the other
/// patches, as those currently lie. Patch 0 stays fixed. Each fit minimises the same energy
/// as `Williams_bennamoun_registration` over one patch's rotation and translation, so the
/// energy never increases; sweeps stop early when the motions no longer change.
class Alternating_procrustes_registration
{
public:
  /// Sweeps stop early once no rotation entry or relative translation changed by more than this.
  static constexpr double convergence_tolerance = 1e-6;

  /// \param sweeps number of sweeps after the spanning-tree start (at least 0).
  explicit Alternating_procrustes_registration(int sweeps = 4) : m_sweeps(sweeps)
  {
    internal::require_at_least("registration_sweeps", sweeps, 0);
  }

  /// The number of sweeps after the spanning-tree start.
  int sweeps() const { return m_sweeps; }

  /// Computes one rigid motion per patch (see `Williams_bennamoun_registration`).
  /// \throws Numerical_failure if the overlaps do not connect the patches.
  void operator()(const std::vector<const Point_matrix*>& patches, const std::vector<Patch_overlap>& overlaps,
                  std::vector<Rigid_motion>& motions) const;

private:
  int m_sweeps;
};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Registration/impl/Alternating_procrustes_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REGISTRATION_ALTERNATING_PROCRUSTES_H
