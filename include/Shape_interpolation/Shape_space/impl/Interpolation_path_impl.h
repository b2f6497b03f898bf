// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SHAPE_SPACE_IMPL_INTERPOLATION_PATH_IMPL_H
#define SHAPE_INTERPOLATION_SHAPE_SPACE_IMPL_INTERPOLATION_PATH_IMPL_H

// The definitions of Interpolation_path.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Shape_space/Interpolation_path.h>

#include <sstream>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE Weight_path
Weight_path::segment(std::vector<double> a, std::vector<double> b, double t_begin, double t_end)
{
  if(a.size() != b.size() || a.size() < 2)
    throw Invalid_input("a weight segment needs two weight vectors of the same size (at least 2), got " +
                        std::to_string(a.size()) + " and " + std::to_string(b.size()));
  for(std::size_t i = 0; i < a.size(); ++i)
    if(!std::isfinite(a[i]) || !std::isfinite(b[i]))
      throw Invalid_input("a weight of the segment is not finite");
  check_interval(t_begin, t_end);
  Weight_path p;
  p.m_begin = t_begin;
  p.m_end = t_end;
  p.m_weights = [a, b](double t) {
    std::vector<double> w(a.size());
    for(std::size_t i = 0; i < a.size(); ++i)
      w[i] = (1 - t) * a[i] + t * b[i];
    return w;
  };
  for(double t : {0., 1.})
    if(t >= t_begin && t <= t_end && is_pose(t == 0 ? a : b))
      p.m_pose_parameters.push_back(t);
  return p;
}

SHAPE_INTERPOLATION_INLINE Weight_path Weight_path::two_poses(double t_begin, double t_end)
{
  return segment({1., 0.}, {0., 1.}, t_begin, t_end);
}

SHAPE_INTERPOLATION_INLINE Weight_path Weight_path::key_frames(const Key_frame_path& keys)
{
  check_interval(keys.first_time(), keys.last_time());
  Weight_path p;
  p.m_begin = keys.first_time();
  p.m_end = keys.last_time();
  p.m_weights = [keys](double t) { return keys.weights_at(t); };
  for(const Key_frame& k : keys.keys())
    if(is_pose(k.weights))
      p.m_pose_parameters.push_back(k.time);
  return p;
}

SHAPE_INTERPOLATION_INLINE Weight_path Weight_path::through(const std::vector<std::vector<double> >& weights)
{
  if(weights.size() < 2)
    throw Invalid_input("a path through weight vectors needs at least 2 of them, got " +
                        std::to_string(weights.size()));
  for(const std::vector<double>& w : weights)
  {
    if(w.size() != weights.front().size() || w.size() < 2)
      throw Invalid_input("a path through weight vectors needs vectors of one size (at least 2)");
    for(double x : w)
      if(!std::isfinite(x))
        throw Invalid_input("a weight of the path is not finite");
  }
  Weight_path p;
  p.m_begin = 0;
  p.m_end = static_cast<double>(weights.size() - 1);
  p.m_weights = [weights](double s) {
    const std::size_t i = (std::min)(static_cast<std::size_t>(s), weights.size() - 2);
    const double u = s - static_cast<double>(i);
    std::vector<double> w(weights[i].size());
    for(std::size_t k = 0; k < w.size(); ++k)
      w[k] = u == 1 ? weights[i + 1][k] : (1 - u) * weights[i][k] + u * weights[i + 1][k];
    return w;
  };
  for(std::size_t i = 0; i < weights.size(); ++i)
    if(is_pose(weights[i]))
      p.m_pose_parameters.push_back(static_cast<double>(i));
  return p;
}

SHAPE_INTERPOLATION_INLINE std::vector<double> Weight_path::weights(double s) const
{
  if(!(s >= m_begin && s <= m_end))
  {
    std::ostringstream message;
    message.precision(17);
    message << "weight path: parameter " << s << " is outside [" << m_begin << ", " << m_end << "]";
    throw Invalid_input(message.str());
  }
  return m_weights(s);
}

SHAPE_INTERPOLATION_INLINE bool Weight_path::is_pose(const std::vector<double>& w)
{
  std::size_t ones = 0;
  for(double x : w)
  {
    if(x == 1)
      ++ones;
    else if(x != 0)
      return false;
  }
  return ones == 1;
}

SHAPE_INTERPOLATION_INLINE void Weight_path::check_interval(double begin, double end)
{
  if(!std::isfinite(begin) || !std::isfinite(end) || !(begin < end))
    throw Invalid_input("a path needs finite parameters with begin < end");
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SHAPE_SPACE_IMPL_INTERPOLATION_PATH_IMPL_H
