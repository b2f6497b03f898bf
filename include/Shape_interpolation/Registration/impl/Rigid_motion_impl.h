// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_IMPL_RIGID_MOTION_IMPL_H
#define SHAPE_INTERPOLATION_REGISTRATION_IMPL_RIGID_MOTION_IMPL_H

// The definitions of Rigid_motion.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Registration/Rigid_motion.h>

#include <Eigen/Geometry>

#include <cmath>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE Eigen::Matrix3d rotation_by_svd(const Eigen::Matrix3d& K)
{
  Eigen::JacobiSVD<Eigen::Matrix3d, Eigen::NoQRPreconditioner> svd(K, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d V = svd.matrixV();
  const Eigen::Matrix3d U = svd.matrixU();
  if((V * U.transpose()).determinant() < 0)
    V.col(2) = -V.col(2);
  return V * U.transpose();
}

SHAPE_INTERPOLATION_INLINE Eigen::Matrix3d closest_rotation_from_trace_bound(const Eigen::Matrix3d& K_in,
                                                                             double trace_bound)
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
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REGISTRATION_IMPL_RIGID_MOTION_IMPL_H
