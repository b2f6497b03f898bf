// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTRINSIC_METRICS_H
#define SHAPE_INTERPOLATION_INTRINSIC_METRICS_H

/// \file Metrics.h
/// Fidelity of a result against the blended intrinsic targets (the paper's figures 7-9).

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationMetrics
/// Quantiles of absolute errors.
struct Error_quantiles
{
  double p99 = 0;  ///< 99 % of the errors are at most this
  double p999 = 0; ///< 99.9 % of the errors are at most this
  double max = 0;  ///< the largest error
};

/// \ingroup PkgShapeInterpolationMetrics
/// Intrinsic errors of one result.
struct Intrinsic_errors
{
  /// |l - l*| / l* over all edges (l* the blended length).
  Error_quantiles edge_length;
  /// |theta - theta*| in degrees over interior edges, the difference wrapped to (-180, 180].
  Error_quantiles dihedral_degrees;
  /// (V - V*) / V*, V* the weighted blend of the poses' signed volumes.
  double volume_relative = 0;
  /// E = (sum_e ((l - l*)/l*)^2 + 0.25 sum_interior (theta - theta*)^2) / number of edges,
  /// angles in radians.
  double energy = 0;
  /// Number of non-finite coordinates in the result.
  std::size_t nonfinite_coordinates = 0;
};

/// \ingroup PkgShapeInterpolationMetrics
/// The q-quantile of `values` with linear interpolation between order statistics
/// (numpy's default); 0 for an empty range.
double quantile(std::vector<double> values, double q);

/// \ingroup PkgShapeInterpolationMetrics
/// p99, p99.9 and maximum of `values`.
Error_quantiles error_quantiles(const std::vector<double>& values);

/// \ingroup PkgShapeInterpolationMetrics
/// Signed volume enclosed by the faces (sum of a . (b x c) / 6).
double signed_volume(const Triangle_connectivity& c, const Point_matrix& x);

/// \ingroup PkgShapeInterpolationMetrics
/// Errors of positions `x` against `targets` and the target volume. They do not depend on
/// the scale: positions of tiny or huge magnitude are evaluated scaled, with the target
/// lengths and volume, by a power of two.
Intrinsic_errors intrinsic_errors(const Triangle_connectivity& c,
                                  const Intrinsic_targets& targets, double target_volume,
                                  const Point_matrix& x);

/// \ingroup PkgShapeInterpolationMetrics
/// Errors of positions `x` (such as `interpolation.interpolate(weights)`) against the targets
/// of `weights` for a `Multiscale_interpolation`, the target volume being the blend of the
/// poses' volumes. Evaluated on everything scaled by the power of two that brings the poses'
/// largest coordinate magnitude into [0.5, 1), so that no volume underflows.
template <class Interpolation>
Intrinsic_errors intrinsic_errors(const Interpolation& interpolation, const std::vector<double>& weights,
                                  const Point_matrix& x)
{
  const int exponent = internal::magnitude_exponent(interpolation.pose_points());
  double volume = 0;
  for(std::size_t p = 0; p < interpolation.number_of_poses(); ++p)
    volume += weights[p] * signed_volume(interpolation.connectivity(),
                                         internal::scaled_by_power_of_two(interpolation.pose_points()[p], -exponent));
  Intrinsic_targets targets = interpolation.targets(weights);
  targets.edge_lengths = internal::scaled_by_power_of_two(std::move(targets.edge_lengths), -exponent);
  return intrinsic_errors(interpolation.connectivity(), targets, volume,
                          internal::scaled_by_power_of_two(x, -exponent));
}

/// \ingroup PkgShapeInterpolationMetrics
/// RMS distance between corresponding rows of `x` and `reference` after the rigid motion
/// of `x` that best fits `reference`.
double aligned_rms_distance(const Point_matrix& x, const Point_matrix& reference);

/// \ingroup PkgShapeInterpolationMetrics
/// How much the largest step of an animation stands out from its typical step (see
/// `step_ratios()`): about 1 along a smooth path, large where a part of the mesh pops.
struct Step_ratios
{
  /// The largest per-step RMS vertex displacement over its median over the steps.
  double rms = 0;
  /// The same for the largest single-vertex displacement of each step.
  double largest = 0;
};

/// \ingroup PkgShapeInterpolationMetrics
/// The step ratios of the sequence `frames` (steps from frame i to i + 1). A median of even
/// count is the mean of the two middle values. A ratio whose median step is 0 is 1 if its
/// largest step is 0 too, else infinite.
/// \throws Invalid_input for fewer than 3 frames, frames of different sizes, or a frame with
///         a coordinate that is not finite.
Step_ratios step_ratios(const std::vector<Point_matrix>& frames);

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Intrinsic/impl/Metrics_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_INTRINSIC_METRICS_H
