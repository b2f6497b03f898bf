// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTRINSIC_INTRINSIC_COORDINATES_H
#define SHAPE_INTERPOLATION_INTRINSIC_INTRINSIC_COORDINATES_H

/// \file Intrinsic_coordinates.h
/// Edge lengths and signed dihedral angles of poses, their weighted blend and its repair.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Pose_weights.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Mesh/internal/Power_of_two_scaling.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// Signed dihedral angle, in radians in (-pi, pi], at the edge from `i` to `j`, where the
/// triangle (i, j, k1) holds the halfedge i->j and the triangle (j, i, k2) the halfedge j->i.
/// It is 0 for a flat wedge and positive where the wedge folds towards the normal of
/// the first triangle's opposite side (the convention of `shapeeval.py`).
double signed_dihedral_angle(const Eigen::Vector3d& i, const Eigen::Vector3d& j,
                             const Eigen::Vector3d& k1, const Eigen::Vector3d& k2);

/// \ingroup PkgShapeInterpolationRef
/// Wraps an angle difference into (-pi, pi].
inline double wrap_angle(double a)
{
  if(a > -M_PI && a <= M_PI)
    return a; // the common case, without the division of fmod
  const double two_pi = 2 * M_PI;
  a = std::fmod(a, two_pi);
  if(a > M_PI)
    a -= two_pi;
  else if(a <= -M_PI)
    a += two_pi;
  return a;
}

/// \ingroup PkgShapeInterpolationRef
/// The intrinsic targets of one frame: a blended length per edge and a blended dihedral
/// angle per interior edge (indexed as `Triangle_connectivity` numbers them).
struct Intrinsic_targets
{
  /// Blended edge lengths, positive (see `Intrinsic_coordinates::blend()`).
  std::vector<double> edge_lengths;
  /// Blended signed dihedral angles in radians, one per interior edge. Poses are unwrapped
  /// relative to the first pose, so the blend may leave (-pi, pi] as far as the poses'
  /// unwrapped angles do (see `Intrinsic_coordinates` for the extrapolation rule).
  std::vector<double> dihedral_angles;
};

/// \ingroup PkgShapeInterpolationRef
/// Edge lengths and unwrapped signed dihedral angles of k poses sharing one connectivity,
/// and their weighted blend (paper sections 3, 3.4 and 3.5).
///
/// Extrapolation (weights outside [0, 1], section 3.5) can produce blended values that no
/// triangle mesh has. They are repaired by one rule, so that every frame is finite:
/// - a blended length below `length_floor` times the edge's largest pose length is raised
///   to it (`blend()`), so every target length is positive;
/// - a blended dihedral angle beyond pi (or -pi) that is also beyond every pose's unwrapped
///   angle is clamped to pi (or -pi): the wedge folds flat instead of passing through
///   itself (`blend()`). Angles within the poses' own range are kept, so weights
///   (0, ..., 1, ..., 0) give back every pose's angles and interpolation (weights in [0, 1])
///   is never clamped;
/// - three target lengths of a triangle that break the triangle inequality are repaired
///   where a triangle is built from them, by `repaired_triangle()` (leaves, rest wedges).
///   The targets themselves, and the energy measured against them, are left as blended.
class Intrinsic_coordinates
{
public:
  /// Relative floor of blended edge lengths: no blended length goes below this fraction
  /// of the edge's largest length among the poses (extrapolation can drive it negative).
  static constexpr double length_floor = 1e-3;

  Intrinsic_coordinates() = default;

  /// Computes lengths and angles of every pose. Angles of every pose are unwrapped
  /// relative to pose 0: the representative within pi of pose 0's angle is kept, so a
  /// fold going from +179 to -179 degrees does not blend through 0.
  /// \throws Invalid_input if an edge has zero length in every pose (no relative length
  ///         error, and no target length, can be defined for it).
  Intrinsic_coordinates(const Triangle_connectivity& connectivity,
                        const std::vector<Point_matrix>& poses);

  /// Number of poses.
  std::size_t number_of_poses() const { return m_lengths.size(); }
  /// Edge lengths of pose `p`.
  const std::vector<double>& pose_lengths(std::size_t p) const { return m_lengths[p]; }
  /// Unwrapped dihedral angles of pose `p`.
  const std::vector<double>& pose_angles(std::size_t p) const { return m_angles[p]; }

  /// Blends lengths and angles with `weights` (one per pose, any real values; the caller
  /// checks that they sum to 1), with the extrapolation repairs of the class description:
  /// a blended length below `length_floor` times the edge's largest pose length is raised
  /// to it, and a blended angle beyond +-pi and beyond every pose's angle is clamped to +-pi.
  void blend(const std::vector<double>& weights, Intrinsic_targets& out) const;

  /// Edge lengths of positions `x`.
  static std::vector<double> edge_lengths(const Triangle_connectivity& c,
                                          const Point_matrix& x);

  /// Signed dihedral angles of positions `x` at the interior edges, in (-pi, pi].
  static std::vector<double> dihedral_angles(const Triangle_connectivity& c,
                                             const Point_matrix& x);

  /// Repairs the three side lengths of one triangle so that they satisfy the strict
  /// triangle inequality: the longest side, if longer than the sum of the two others less
  /// 1e-6 times the shorter of them, is shortened to that value, which is at least the second
  /// longest side, so that the lengths form a triangle. Lengths that form a triangle with
  /// that margin are returned unchanged, slivers too: a sliver whose height is r times its
  /// longest edge has a margin of about r times its shortest side.
  static std::array<double, 3> repaired_triangle(std::array<double, 3> l);

private:
  std::vector<std::vector<double> > m_lengths;
  std::vector<std::vector<double> > m_angles;
  std::vector<std::array<double, 2> > m_angle_range; // [min(-pi, poses), max(pi, poses)]
};

/// \ingroup PkgShapeInterpolationRef
/// Weight of the squared dihedral-angle residuals (radians) in `intrinsic_energy()`.
constexpr double dihedral_energy_weight = 0.25;

namespace internal {

/// The squared residual of edge `e` in `intrinsic_energy()`: ((l_e - l*_e) / l*_e)^2.
double squared_edge_residual(const Triangle_connectivity& c, const Intrinsic_targets& targets,
                             const Point_matrix& x, std::size_t e);

/// The weighted squared residual of interior edge `k` in `intrinsic_energy()`:
/// 0.25 wrap(theta_k - theta*_k)^2.
double squared_hinge_residual(const Triangle_connectivity& c, const Intrinsic_targets& targets,
                              const Point_matrix& x, std::size_t k);

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// The intrinsic energy of positions `x` against `targets`:
/// E = (sum_e ((l_e - l*_e) / l*_e)^2 + 0.25 sum_interior (wrap(theta_e - theta*_e))^2) / \#edges,
/// with l* and theta* the target lengths and angles. Its minimum over x is the best any
/// interpolation of these targets can reach. E does not depend on the scale: positions of
/// tiny or huge magnitude are evaluated scaled, with their target lengths, by a power of two.
double intrinsic_energy(const Triangle_connectivity& c, const Intrinsic_targets& targets,
                        const Point_matrix& x);

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Intrinsic/impl/Intrinsic_coordinates_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_INTRINSIC_INTRINSIC_COORDINATES_H
