// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MESH_INTERNAL_THIN_POSES_H
#define SHAPE_INTERPOLATION_MESH_INTERNAL_THIN_POSES_H

// The refusal of poses too thin to interpolate. The edge lengths carry the height of a sliver
// (a triangle whose height over its longest edge is a small ratio r) only to a relative
// precision of about epsilon / r^2, as its longest edge exceeds the next by about r^2 / 2 of
// its length: at r = 1e-8 not at all. When in every pose most faces are such slivers, so are
// the frames, rebuilt from the blended lengths. A few slivers, and degenerate poses beside a
// pose of ordinary faces, are interpolated.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cstddef>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// A face is thin when its height over its longest edge is below this ratio (a face of zero
/// area, or of zero size, is thin).
constexpr double thin_face_ratio = 2e-7;
/// The poses are refused when in every pose more than this share of the faces are thin.
constexpr double thin_face_share = 0.1;

/// Whether the triangle `a`, `b`, `c` has a height over its longest edge below `thin_face_ratio`.
inline bool is_thin_face(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const double longest = (std::max)({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  if(!(longest > 0))
    return true;
  // Edges divided by the longest first, so that no product underflows or overflows.
  return ((b - a) / longest).cross((c - a) / longest).norm() < thin_face_ratio;
}

/// The share of the faces of `x` that are thin (`is_thin_face()`).
inline double thin_face_share_of(const Point_matrix& x, const std::vector<std::array<int, 3> >& faces)
{
  std::size_t thin = 0;
  for(const std::array<int, 3>& f : faces)
    thin += is_thin_face(x.row(f[0]).transpose(), x.row(f[1]).transpose(), x.row(f[2]).transpose()) ? 1 : 0;
  return faces.empty() ? 0. : double(thin) / double(faces.size());
}

/// Refuses `poses` (with faces `faces`) if in every pose more than `thin_face_share` of the
/// faces are thin (`is_thin_face()`).
/// \throws Invalid_input naming the least thin pose, its share of thin faces and the bound.
inline void check_not_too_thin(const std::vector<Point_matrix>& poses, const std::vector<std::array<int, 3> >& faces)
{
  std::size_t least = 0;
  double share = 1;
  for(std::size_t p = 0; p < poses.size(); ++p)
  {
    const double s = thin_face_share_of(poses[p], faces);
    if(s <= thin_face_share)
      return;
    if(s < share || p == 0)
      least = p, share = s;
  }
  std::ostringstream percent;
  percent << std::setprecision(3) << 100 * share;
  throw Invalid_input("every pose is too thin to interpolate: in pose " + std::to_string(least + 1) +
                      ", the least thin, " + percent.str() + " % of the faces have a height below " +
                      exact_number(thin_face_ratio) + " times their longest edge (the bound: at most " +
                      exact_number(100 * thin_face_share) + " % of the faces in some pose)");
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_MESH_INTERNAL_THIN_POSES_H
