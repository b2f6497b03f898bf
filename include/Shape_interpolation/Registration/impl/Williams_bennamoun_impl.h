// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_IMPL_WILLIAMS_BENNAMOUN_IMPL_H
#define SHAPE_INTERPOLATION_REGISTRATION_IMPL_WILLIAMS_BENNAMOUN_IMPL_H

// The definitions of Registration/Williams_bennamoun.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Registration/Williams_bennamoun.h>

#include <algorithm>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE void
Williams_bennamoun_registration::operator()(const std::vector<const Point_matrix*>& patches,
                                            const std::vector<Patch_overlap>& overlaps,
                                            std::vector<Rigid_motion>& motions) const
{
  const int m = static_cast<int>(patches.size());
  const std::vector<internal::Overlap_moments> moments =
    internal::start_registration(patches, overlaps, m_start == Registration_start::Spanning_tree, motions);
  if(m < 2)
    return;

  // The default 6 patches get fixed-size matrices, other nodes dynamic ones (each variant
  // costs compile time in every program that uses the registration: doc/benchmarks.md).
  if(m == 6)
    sweep_and_translate<6>(overlaps, moments, motions);
  else
    sweep_and_translate<Eigen::Dynamic>(overlaps, moments, motions);
}

template <int Size>
void Williams_bennamoun_registration::sweep_and_translate(const std::vector<Patch_overlap>& overlaps,
                                                          const std::vector<internal::Overlap_moments>& moments,
                                                          std::vector<Rigid_motion>& motions) const
{
  typedef Eigen::Matrix<double, times(3, Size), times(3, Size)> Matrix_rr;
  typedef Eigen::Matrix<double, times(3, Size), Size> Matrix_rt;
  typedef Eigen::Matrix<double, Size, Size> Matrix_tt;
  typedef Eigen::Matrix<double, minus_one(Size), minus_one(Size)> Matrix_reduced;
  typedef Eigen::Matrix<double, minus_one(Size), times(3, Size)> Matrix_g;
  typedef Eigen::Matrix<double, times(3, Size), 3> Matrix_r3;
  const int m = static_cast<int>(motions.size());
  // A = sum z z^T over corresponding pairs, z = [.. q_a .. -q_b ..], q = (p, 1).
  Matrix_rr Arr = Matrix_rr::Zero(3 * m, 3 * m);
  Matrix_rt Art = Matrix_rt::Zero(3 * m, m);
  Matrix_tt Att = Matrix_tt::Zero(m, m);
  for(std::size_t k = 0; k < overlaps.size(); ++k)
  {
    const int a = overlaps[k].first, b = overlaps[k].second;
    const internal::Overlap_moments& o = moments[k];
    Arr.template block<3, 3>(3 * a, 3 * a) += o.Saa;
    Arr.template block<3, 3>(3 * b, 3 * b) += o.Sbb;
    Arr.template block<3, 3>(3 * a, 3 * b) -= o.Sab;
    Arr.template block<3, 3>(3 * b, 3 * a) -= o.Sab.transpose();
    Art.template block<3, 1>(3 * a, a) += o.sa;
    Art.template block<3, 1>(3 * b, b) += o.sb;
    Art.template block<3, 1>(3 * a, b) -= o.sa;
    Art.template block<3, 1>(3 * b, a) -= o.sb;
    Att(a, a) += o.count;
    Att(b, b) += o.count;
    Att(a, b) -= o.count;
    Att(b, a) -= o.count;
  }
  // Eliminate the translations with t_1 = 0.
  const Eigen::LDLT<Matrix_reduced> Att_reduced(Att.bottomRightCorner(m - 1, m - 1));
  if(Att_reduced.info() != Eigen::Success)
    throw Numerical_failure("registration: the overlap graph of a node is not connected");
  const Matrix_g G = Att_reduced.solve(Art.rightCols(m - 1).transpose()); // (m-1) x 3m
  Matrix_rr M_reduced = Arr;
  M_reduced.noalias() -= Art.rightCols(m - 1).lazyProduct(G);
  const Matrix_rr& M = M_reduced;

  for(int sweep = 0; sweep < m_sweeps; ++sweep)
  {
    double change = 0;
    for(int i = 1; i < m; ++i)
    {
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      for(int j = 0; j < m; ++j)
        if(j != i)
          C += M.template block<3, 3>(3 * i, 3 * j) * motions[j].rotation.transpose();
      const Eigen::Matrix3d R = closest_rotation_maximizing_trace(-C);
      change = (std::max)(change, (R - motions[i].rotation).cwiseAbs().maxCoeff());
      motions[i].rotation = R;
    }
    if(change <= convergence_tolerance)
      break; // converged: further sweeps would not change the rotations
  }

  // Translations: t' = -R A_rt' A_tt'^-1, i.e. t'^T = -G R^T.
  Matrix_r3 Rt(3 * m, 3);
  for(int k = 0; k < m; ++k)
    Rt.template block<3, 3>(3 * k, 0) = motions[k].rotation.transpose();
  const Eigen::Matrix<double, minus_one(Size), 3> T = -G.lazyProduct(Rt); // (m-1) x 3
  motions[0].translation.setZero();
  for(int k = 1; k < m; ++k)
    motions[k].translation = T.row(k - 1).transpose();
}
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REGISTRATION_IMPL_WILLIAMS_BENNAMOUN_IMPL_H
