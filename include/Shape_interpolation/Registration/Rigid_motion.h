// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_RIGID_MOTION_H
#define SHAPE_INTERPOLATION_REGISTRATION_RIGID_MOTION_H

/// \file Rigid_motion.h
/// Rigid motions and their least-squares fit to point correspondences (Kabsch / Horn).

#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>

#include <limits>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// A rigid motion x -> rotation * x + translation (a proper rotation, det = +1).
struct Rigid_motion
{
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity(); ///< the rotation, identity by default
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   ///< the translation, zero by default

  /// Applies the motion to every row of `points` (one point per row).
  template <class Matrix>
  Matrix transformed(const Matrix& points) const
  {
    return (points * rotation.transpose()).rowwise() + translation.transpose();
  }
};

namespace internal {

Eigen::Matrix3d rotation_by_svd(const Eigen::Matrix3d& K);

/// `closest_rotation_maximizing_trace(K_in)` with Newton's method started from the smaller
/// of the general bound and `trace_bound`, which must bound max_R trace(R K_in) from above
/// (e.g. sum_i |a_i| |b_i| for K = sum_i a_i b_i^T). A tight bound (a_i nearly fitting the
/// b_i) saves about half the iterations; one below the maximum could give a wrong rotation.
Eigen::Matrix3d closest_rotation_from_trace_bound(const Eigen::Matrix3d& K_in, double trace_bound);

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// The proper rotation R maximising trace(R K) (for K = sum_i a_i b_i^T, the rotation best
/// mapping the a_i onto the b_i). Horn's quaternion method: the unit quaternion of R is the
/// eigenvector of the largest eigenvalue of a symmetric, traceless 4 x 4 matrix N built from
/// K. That eigenvalue is found by Newton's method on the characteristic polynomial of N,
/// started above it (all roots are real, so the iteration decreases monotonically onto the
/// largest one), and the eigenvector is a column of the adjugate of N - lambda I. This is
/// exact for rank-deficient K (planar point sets) and several times cheaper than an SVD,
/// which remains the fallback when the largest eigenvalue is (nearly) double: then the
/// rotation is (nearly) undetermined, as for collinear points.
inline Eigen::Matrix3d closest_rotation_maximizing_trace(const Eigen::Matrix3d& K)
{
  return internal::closest_rotation_from_trace_bound(K, std::numeric_limits<double>::infinity());
}

/// \ingroup PkgShapeInterpolationRef
/// The rigid motion minimising sum_i w_i |R from_i + t - to_i|^2 over corresponding rows
/// of `from` and `to` (weighted Kabsch). With `weights` empty every pair has weight 1.
/// Fewer than three non-collinear points leave the rotation about their line arbitrary
/// but finite.
template <class MatrixA, class MatrixB>
Rigid_motion best_rigid_motion(const MatrixA& from, const MatrixB& to,
                               const Eigen::VectorXd& weights = Eigen::VectorXd())
{
  const Eigen::Index n = from.rows();
  Eigen::VectorXd w = weights.size() == n ? weights : Eigen::VectorXd::Ones(n);
  const double total = w.sum();
  Rigid_motion motion;
  if(n == 0 || !(total > 0))
    return motion;
  const Eigen::RowVector3d cf = (w.transpose() * from) / total;
  const Eigen::RowVector3d ct = (w.transpose() * to) / total;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for(Eigen::Index i = 0; i < n; ++i)
    H += w[i] * (from.row(i) - cf).transpose() * (to.row(i) - ct);
  motion.rotation = closest_rotation_maximizing_trace(H);
  motion.translation = ct.transpose() - motion.rotation * cf.transpose();
  return motion;
}

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Registration/impl/Rigid_motion_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REGISTRATION_RIGID_MOTION_H
