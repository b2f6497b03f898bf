// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTRINSIC_POSE_WEIGHTS_H
#define SHAPE_INTERPOLATION_INTRINSIC_POSE_WEIGHTS_H

/// \file Pose_weights.h
/// The weights of the poses in a blend, and their check.

#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace Shape_interpolation {

namespace internal {

/// The largest magnitude of a pose weight: beyond it, blends of coordinates up to 1e50 and
/// of dihedral angles lose all their digits to cancellation (an extrapolation as far as
/// t = 1e6 along two poses, weights 1 - t and t, is inside).
constexpr double max_weight_magnitude = 1e7;

/// What is wrong with the pose weights `weights` (empty if nothing): every weight must be
/// finite and of magnitude at most `max_weight_magnitude`, and their sum 1 within 1e-9.
std::string weights_problem(const std::vector<double>& weights);

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// Checks interpolation weights: one per pose, finite, of magnitude at most 1e7 (the
/// supported range), summing to 1 within 1e-9.
/// \throws Invalid_input otherwise.
void check_weights(const std::vector<double>& weights, std::size_t number_of_poses);

/// \ingroup PkgShapeInterpolationRef
/// Pose weights that passed `check_weights()`: what the functions that continue frames
/// (`Multiscale_interpolation`'s normalised members) take, so that a weight vector is
/// checked once on its way through a path or a cursor.
class Checked_weights
{
public:
  /// \throws Invalid_input as `check_weights(weights, number_of_poses)`.
  Checked_weights(std::vector<double> weights, std::size_t number_of_poses) : m_values(std::move(weights))
  {
    check_weights(m_values, number_of_poses);
  }

  /// The weights.
  const std::vector<double>& values() const { return m_values; }

private:
  std::vector<double> m_values;
};
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Intrinsic/impl/Pose_weights_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_INTRINSIC_POSE_WEIGHTS_H
