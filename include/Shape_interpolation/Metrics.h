// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_METRICS_H
#define SHAPE_INTERPOLATION_METRICS_H

/// \file Metrics.h
/// Fidelity of a result against the blended intrinsic targets (the paper's figures 7-9).

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/Rigid_motion.h>
#include <Shape_interpolation/Triangle_connectivity.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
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
inline double quantile(std::vector<double> values, double q)
{
  if(values.empty())
    return 0;
  const double pos = q * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(lo), values.end());
  const double low = values[lo];
  if(lo + 1 >= values.size())
    return low;
  const double high = *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lo) + 1, values.end());
  return low + (pos - static_cast<double>(lo)) * (high - low);
}

/// \ingroup PkgShapeInterpolationMetrics
/// p99, p99.9 and maximum of `values`.
inline Error_quantiles error_quantiles(const std::vector<double>& values)
{
  Error_quantiles e;
  e.p99 = quantile(values, 0.99);
  e.p999 = quantile(values, 0.999);
  e.max = values.empty() ? 0 : *std::max_element(values.begin(), values.end());
  return e;
}

/// \ingroup PkgShapeInterpolationMetrics
/// Signed volume enclosed by the faces (sum of a . (b x c) / 6).
inline double signed_volume(const Triangle_connectivity& c, const Point_matrix& x)
{
  double v = 0;
  for(const std::array<int, 3>& f : c.faces())
    v += x.row(f[0]).dot(x.row(f[1]).cross(x.row(f[2])));
  return v / 6;
}

/// \ingroup PkgShapeInterpolationMetrics
/// Errors of positions `x` against `targets` and the target volume. They do not depend on
/// the scale: positions of tiny or huge magnitude are evaluated scaled, with the target
/// lengths and volume, by a power of two.
inline Intrinsic_errors intrinsic_errors(const Triangle_connectivity& c,
                                         const Intrinsic_targets& targets, double target_volume,
                                         const Point_matrix& x)
{
  const int exponent = internal::magnitude_exponent(x);
  if(!internal::is_moderate_exponent(exponent))
  {
    Intrinsic_targets scaled = targets;
    scaled.edge_lengths = internal::scaled_by_power_of_two(std::move(scaled.edge_lengths), -exponent);
    return intrinsic_errors(c, scaled, std::ldexp(target_volume, -3 * exponent),
                            internal::scaled_by_power_of_two(x, -exponent));
  }
  Intrinsic_errors out;
  for(Eigen::Index i = 0; i < x.size(); ++i)
    if(!std::isfinite(x.data()[i]))
      ++out.nonfinite_coordinates;
  const std::vector<double> l = Intrinsic_coordinates::edge_lengths(c, x);
  const std::vector<double> a = Intrinsic_coordinates::dihedral_angles(c, x);
  std::vector<double> rel(l.size()), deg(a.size());
  for(std::size_t e = 0; e < l.size(); ++e)
    rel[e] = std::abs((l[e] - targets.edge_lengths[e]) / targets.edge_lengths[e]);
  for(std::size_t k = 0; k < a.size(); ++k)
    deg[k] = std::abs(wrap_angle(a[k] - targets.dihedral_angles[k])) * 180 / M_PI;
  out.edge_length = error_quantiles(rel);
  out.dihedral_degrees = error_quantiles(deg);
  out.volume_relative = (signed_volume(c, x) - target_volume) / target_volume;
  out.energy = intrinsic_energy(c, targets, x);
  return out;
}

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
inline double aligned_rms_distance(const Point_matrix& x, const Point_matrix& reference)
{
  if(x.rows() == 0)
    return 0;
  const Point_matrix moved = best_rigid_motion(x, reference).transformed(x);
  return std::sqrt((moved - reference).rowwise().squaredNorm().mean());
}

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
/// \throws Invalid_input for fewer than 3 frames or frames of different sizes.
inline Step_ratios step_ratios(const std::vector<Point_matrix>& frames)
{
  if(frames.size() < 3)
    throw Invalid_input("step ratios need at least 3 frames, got " + std::to_string(frames.size()));
  std::vector<double> rms, largest;
  for(std::size_t i = 0; i + 1 < frames.size(); ++i)
  {
    if(frames[i + 1].rows() != frames[i].rows() || frames[i + 1].cols() != frames[i].cols())
      throw Invalid_input("step ratios: frame " + std::to_string(i + 1) + " differs in size from frame " +
                          std::to_string(i));
    const Point_matrix d = frames[i + 1] - frames[i];
    rms.push_back(d.rows() == 0 ? 0. : std::sqrt(d.rowwise().squaredNorm().mean()));
    largest.push_back(d.rows() == 0 ? 0. : d.rowwise().norm().maxCoeff());
  }
  auto ratio = [](const std::vector<double>& steps) {
    const double median = quantile(steps, 0.5), top = *std::max_element(steps.begin(), steps.end());
    return median > 0 ? top / median : top > 0 ? std::numeric_limits<double>::infinity() : 1.;
  };
  Step_ratios r;
  r.rms = ratio(rms);
  r.largest = ratio(largest);
  return r;
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_METRICS_H
