// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_RIGID_MOTION_H
#define SHAPE_INTERPOLATION_RIGID_MOTION_H

/// \file Rigid_motion.h
/// Rigid motions and their least-squares fit to point correspondences (Kabsch / Horn).

#include <Eigen/Dense>

#include <cmath>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// A rigid motion x -> rotation * x + translation (a proper rotation, det = +1).
struct Rigid_motion
{
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  /// Applies the motion to every row of `points` (one point per row).
  template <class Matrix>
  Matrix transformed(const Matrix& points) const
  {
    return (points * rotation.transpose()).rowwise() + translation.transpose();
  }
};

namespace internal {

inline Eigen::Matrix3d rotation_by_svd(const Eigen::Matrix3d& K)
{
  Eigen::JacobiSVD<Eigen::Matrix3d, Eigen::NoQRPreconditioner> svd(K, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d V = svd.matrixV();
  const Eigen::Matrix3d U = svd.matrixU();
  if((V * U.transpose()).determinant() < 0)
    V.col(2) = -V.col(2);
  return V * U.transpose();
}

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// The proper rotation R maximising trace(R K): R = V U^T from the SVD K = U S V^T, with
/// the sign of V's last column flipped when that would be a reflection. When K is well
/// conditioned with det(K) > 0, R is the orthogonal polar factor of K^T, computed by the
/// scaled Newton iteration X <- (g X + (g X)^-T) / 2 (Higham), several times cheaper than
/// the SVD used otherwise.
inline Eigen::Matrix3d closest_rotation_maximizing_trace(const Eigen::Matrix3d& K)
{
  const double norm = K.norm();
  const double det = K.determinant();
  if(!(det > 1e-4 * norm * norm * norm))
    return internal::rotation_by_svd(K);
  Eigen::Matrix3d X = K.transpose();
  for(int it = 0; it < 30; ++it)
  {
    const Eigen::Matrix3d Xinv_t = X.inverse().transpose();
    const double g = std::sqrt(std::sqrt(Xinv_t.squaredNorm() / X.squaredNorm()));
    const Eigen::Matrix3d next = 0.5 * (g * X + Xinv_t / g);
    const double change = (next - X).cwiseAbs().maxCoeff();
    X = next;
    if(change < 1e-15)
      return X;
  }
  return internal::rotation_by_svd(K);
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

#endif // SHAPE_INTERPOLATION_RIGID_MOTION_H
