// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_RIGID_MOTION_H
#define SHAPE_INTERPOLATION_RIGID_MOTION_H

/// \file Rigid_motion.h
/// Rigid motions and their least-squares fit to point correspondences (Kabsch / Horn).

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <cmath>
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

inline Eigen::Matrix3d rotation_by_svd(const Eigen::Matrix3d& K)
{
  Eigen::JacobiSVD<Eigen::Matrix3d, Eigen::NoQRPreconditioner> svd(K, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d V = svd.matrixV();
  const Eigen::Matrix3d U = svd.matrixU();
  if((V * U.transpose()).determinant() < 0)
    V.col(2) = -V.col(2);
  return V * U.transpose();
}

/// `closest_rotation_maximizing_trace(K_in)` with Newton's method started from the smaller
/// of the general bound and `trace_bound`, which must bound max_R trace(R K_in) from above
/// (e.g. sum_i |a_i| |b_i| for K = sum_i a_i b_i^T). A tight bound (a_i nearly fitting the
/// b_i) saves about half the iterations; one below the maximum could give a wrong rotation.
inline Eigen::Matrix3d closest_rotation_from_trace_bound(const Eigen::Matrix3d& K_in, double trace_bound)
{
  // The rotation does not depend on the scale of K, but the quartic does: its terms grow
  // as |K|^4 and would overflow (or underflow) for point sets of large (or tiny) extent.
  // K is scaled by a power of two so that its largest entry is in [1, 2): exact, so
  // the result is bit for bit the one of the unscaled computation whenever that one is finite.
  const double largest_entry = K_in.cwiseAbs().maxCoeff();
  if(!(largest_entry > 0) || !std::isfinite(largest_entry))
    return Eigen::Matrix3d::Identity(); // K = 0: every rotation is optimal
  const double scale = std::ldexp(1., -std::ilogb(largest_entry));
  const Eigen::Matrix3d K = K_in * scale;
  const double xx = K(0, 0), xy = K(0, 1), xz = K(0, 2), yx = K(1, 0), yy = K(1, 1), yz = K(1, 2),
               zx = K(2, 0), zy = K(2, 1), zz = K(2, 2);
  Eigen::Matrix4d N;
  N << xx + yy + zz, yz - zy, zx - xz, xy - yx,
       yz - zy, xx - yy - zz, xy + yx, zx + xz,
       zx - xz, xy + yx, -xx + yy - zz, yz + zy,
       xy - yx, zx + xz, yz + zy, -xx - yy + zz;
  // Horn's identities for this N: trace(N^2) = 4 |K|_F^2 and trace(N^3) = 24 det(K).
  const double t2 = 4 * K.squaredNorm();
  if(!(t2 > 0) || !std::isfinite(t2))
    return Eigen::Matrix3d::Identity(); // K = 0: every rotation is optimal
  // det(N - l I) = l^4 + c2 l^2 + c1 l + c0 for a traceless N.
  const double c2 = -0.5 * t2, c1 = -8 * K.determinant(), c0 = N.determinant();
  // Start above the largest eigenvalue: sqrt(3/4 trace(N^2)) bounds it for a traceless N,
  // and so does the caller's bound, scaled like K and raised a little against rounding.
  double lambda = std::sqrt(0.75 * t2);
  const double scaled_bound = trace_bound * scale * (1 + 1e-12);
  if(scaled_bound >= 0 && scaled_bound < lambda)
    lambda = scaled_bound;
  double slope = 0;
  for(int it = 0; it < 100; ++it)
  {
    const double l2 = lambda * lambda;
    const double p = (l2 + c2) * l2 + c1 * lambda + c0;
    slope = (4 * l2 + 2 * c2) * lambda + c1;
    if(!(slope > 0))
      break;
    const double step = p / slope;
    lambda -= step;
    if(std::abs(step) <= 1e-15 * std::abs(lambda))
      break;
  }
  // The slope is the product of the gaps to the other eigenvalues: a (nearly) double
  // largest eigenvalue would leave the eigenvector inaccurate.
  if(!(slope > 1e-4 * t2 * std::sqrt(t2)))
    return internal::rotation_by_svd(K);
  Eigen::Matrix4d B = N;
  B.diagonal().array() -= lambda;
  // adj(B) = mu q q^T: take the column whose diagonal entry is largest.
  static const int others[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  auto minor = [&B](const int* r, const int* c) {
    return B(r[0], c[0]) * (B(r[1], c[1]) * B(r[2], c[2]) - B(r[1], c[2]) * B(r[2], c[1])) -
           B(r[0], c[1]) * (B(r[1], c[0]) * B(r[2], c[2]) - B(r[1], c[2]) * B(r[2], c[0])) +
           B(r[0], c[2]) * (B(r[1], c[0]) * B(r[2], c[1]) - B(r[1], c[1]) * B(r[2], c[0]));
  };
  int column = 0;
  double largest = -1;
  for(int k = 0; k < 4; ++k)
  {
    const double d = std::abs(minor(others[k], others[k]));
    if(d > largest)
    {
      largest = d;
      column = k;
    }
  }
  Eigen::Vector4d q;
  for(int r = 0; r < 4; ++r)
    q[r] = (((column + r) & 1) ? -1 : 1) * minor(others[column], others[r]);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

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

#endif // SHAPE_INTERPOLATION_RIGID_MOTION_H
