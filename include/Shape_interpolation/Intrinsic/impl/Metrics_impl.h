// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTRINSIC_IMPL_METRICS_IMPL_H
#define SHAPE_INTERPOLATION_INTRINSIC_IMPL_METRICS_IMPL_H

// The definitions of Metrics.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Intrinsic/internal/Displacement_norms.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE double quantile(std::vector<double> values, double q)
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

SHAPE_INTERPOLATION_INLINE Error_quantiles error_quantiles(const std::vector<double>& values)
{
  Error_quantiles e;
  e.p99 = quantile(values, 0.99);
  e.p999 = quantile(values, 0.999);
  e.max = values.empty() ? 0 : *std::max_element(values.begin(), values.end());
  return e;
}

SHAPE_INTERPOLATION_INLINE double signed_volume(const Triangle_connectivity& c, const Point_matrix& x)
{
  double v = 0;
  for(const std::array<int, 3>& f : c.faces())
    v += x.row(f[0]).dot(x.row(f[1]).cross(x.row(f[2])));
  return v / 6;
}

SHAPE_INTERPOLATION_INLINE Intrinsic_errors intrinsic_errors(const Triangle_connectivity& c,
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

SHAPE_INTERPOLATION_INLINE double aligned_rms_distance(const Point_matrix& x, const Point_matrix& reference)
{
  if(x.rows() == 0)
    return 0;
  const Point_matrix moved = best_rigid_motion(x, reference).transformed(x);
  return std::sqrt((moved - reference).rowwise().squaredNorm().mean());
}

SHAPE_INTERPOLATION_INLINE Step_ratios step_ratios(const std::vector<Point_matrix>& frames)
{
  if(frames.size() < 3)
    throw Invalid_input("step ratios need at least 3 frames, got " + std::to_string(frames.size()));
  for(std::size_t i = 0; i < frames.size(); ++i)
    if(!frames[i].allFinite())
      throw Invalid_input("step ratios: frame " + std::to_string(i) + " has a coordinate that is not finite");
  std::vector<double> rms, largest;
  for(std::size_t i = 0; i + 1 < frames.size(); ++i)
  {
    if(frames[i + 1].rows() != frames[i].rows() || frames[i + 1].cols() != frames[i].cols())
      throw Invalid_input("step ratios: frame " + std::to_string(i + 1) + " differs in size from frame " +
                          std::to_string(i));
    const Point_matrix d = frames[i + 1] - frames[i];
    rms.push_back(d.rows() == 0 ? 0. : internal::rms_norm(d));
    largest.push_back(d.rows() == 0 ? 0. : internal::largest_norm(d));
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

#endif // SHAPE_INTERPOLATION_INTRINSIC_IMPL_METRICS_IMPL_H
