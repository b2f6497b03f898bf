// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_WILLIAMS_BENNAMOUN_H
#define SHAPE_INTERPOLATION_REGISTRATION_WILLIAMS_BENNAMOUN_H

/// \file Williams_bennamoun.h
/// Simultaneous multi-registration of overlapping patches (Williams and Bennamoun 2000).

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
/// How the multi-registration of a node's children is started.
enum class Registration_start
{
  /// Pairwise Kabsch alignments along a maximum-overlap spanning tree of the children,
  /// then Williams-Bennamoun sweeps (default; exact reproduction of the input poses).
  Spanning_tree,
  /// All rotations start as the identity, as in the paper (needs many more sweeps).
  Identity
};

/// \ingroup PkgShapeInterpolationRegistration
/// Registration policy: rigid motions of m patches minimising the summed squared
/// distances between all copies of their shared vertices (paper section 3.1).
///
/// The energy is tr(T A T^T) with T = [R_1 .. R_m | t_1 .. t_m] and a constant 4m x 4m
/// matrix A assembled from the correspondences. With t_1 = 0 the translations are
/// eliminated: tr(R M R^T), M = A_rr - A_rt A_tt^-1 A_tr. R_1 stays the identity; a
/// sweep sets each other R_i to the rotation maximising tr(R_i (-C_i)),
/// C_i = sum_{j != i} M_ij R_j^T (`closest_rotation_maximizing_trace()`, always a proper
/// rotation); sweeps stop early when the rotations no longer change. The translations are
/// recovered from the rotations at the end.
///
/// The sweeps start from pairwise Kabsch alignments along a maximum-overlap spanning tree
/// of the patches (`Registration_start::Spanning_tree`, default) or from identity
/// rotations as in the paper (`Registration_start::Identity`).
class Williams_bennamoun_registration
{
public:
  /// Sweeps stop early once no rotation entry changed by more than this in a sweep.
  static constexpr double convergence_tolerance = 1e-6;

  /// \param sweeps number of block-coordinate sweeps over the rotations (at least 0).
  /// \param start how the rotations are initialised.
  explicit Williams_bennamoun_registration(int sweeps = 4,
                                           Registration_start start = Registration_start::Spanning_tree)
    : m_sweeps(sweeps), m_start(start)
  {
    internal::require_at_least("registration_sweeps", sweeps, 0);
  }

  /// The largest number of sweeps over the rotations.
  int sweeps() const { return m_sweeps; }
  /// How the rotations are initialised.
  Registration_start start() const { return m_start; }

  /// Computes one rigid motion per patch. `patches[k]` holds the local coordinates of
  /// patch k (one row per vertex); `overlaps` lists the corresponding vertices of pairs of
  /// patches and must connect all patches. `motions[0]` is the identity.
  void operator()(const std::vector<const Point_matrix*>& patches,
                  const std::vector<Patch_overlap>& overlaps,
                  std::vector<Rigid_motion>& motions) const;

private:
  static constexpr int times(int factor, int size) { return size == Eigen::Dynamic ? Eigen::Dynamic : factor * size; }
  static constexpr int minus_one(int size) { return size == Eigen::Dynamic ? Eigen::Dynamic : size - 1; }

  // Size patches, or any number with Size = Eigen::Dynamic.
  template <int Size>
  void sweep_and_translate(const std::vector<Patch_overlap>& overlaps, const std::vector<internal::Overlap_moments>& moments,
                           std::vector<Rigid_motion>& motions) const;

  int m_sweeps;
  Registration_start m_start;
};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Registration/impl/Williams_bennamoun_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REGISTRATION_WILLIAMS_BENNAMOUN_H
