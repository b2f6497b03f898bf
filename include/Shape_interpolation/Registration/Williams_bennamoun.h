// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_WILLIAMS_BENNAMOUN_H
#define SHAPE_INTERPOLATION_REGISTRATION_WILLIAMS_BENNAMOUN_H

/// \file Williams_bennamoun.h
/// Simultaneous multi-registration of overlapping patches (Williams and Bennamoun 2000).

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Pipeline_types.h>
#include <Shape_interpolation/Registration/Sequential_procrustes.h>
#include <Shape_interpolation/Rigid_motion.h>
#include <Shape_interpolation/internal/Overlap_moments.h>

#include <Eigen/Dense>

#include <algorithm>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRegistration
/// How the multi-registration of a node's children is started.
enum class Registration_start
{
  /// Pairwise Kabsch alignments along a maximum-overlap spanning tree of the children,
  /// then Williams-Bennamoun sweeps (default; exact reproduction of the input poses).
  Spanning_tree,
  /// All rotations start as the identity, as in the paper (needs many more sweeps).
  Identity
};

/// \ingroup PkgShapeInterpolationRegistration
/// Registration policy: rigid motions of m patches minimising the summed squared
/// distances between all copies of their shared vertices (paper section 3.1).
///
/// The energy is tr(T A T^T) with T = [R_1 .. R_m | t_1 .. t_m] and a constant 4m x 4m
/// matrix A assembled from the correspondences. With t_1 = 0 the translations are
/// eliminated: tr(R M R^T), M = A_rr - A_rt A_tt^-1 A_tr. R_1 stays the identity; a
/// sweep sets each other R_i to the rotation maximising tr(R_i (-C_i)),
/// C_i = sum_{j != i} M_ij R_j^T (`closest_rotation_maximizing_trace()`, always a proper
/// rotation); sweeps stop early when the rotations no longer change. The translations are
/// recovered from the rotations at the end.
///
/// The sweeps start from pairwise Kabsch alignments along a maximum-overlap spanning tree
/// of the patches (`Registration_start::Spanning_tree`, default) or from identity
/// rotations as in the paper (`Registration_start::Identity`).
class Williams_bennamoun_registration
{
public:
  /// Sweeps stop early once no rotation entry changed by more than this in a sweep.
  static constexpr double convergence_tolerance = 1e-6;

  /// \param sweeps number of block-coordinate sweeps over the rotations (at least 0).
  /// \param start how the rotations are initialised.
  explicit Williams_bennamoun_registration(int sweeps = 4,
                                           Registration_start start = Registration_start::Spanning_tree)
    : m_sweeps(sweeps), m_start(start)
  {
    internal::require_at_least("registration_sweeps", sweeps, 0);
  }

  /// The policy of the named parameters `registration_sweeps` (default 4) and
  /// `registration_start` (default `Registration_start::Spanning_tree`).
  /// \throws Invalid_input if `registration_sweeps` is negative.
  template <class NamedParameters>
  static Williams_bennamoun_registration from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    return Williams_bennamoun_registration(
      choose_parameter(get_parameter(np, internal_np::registration_sweeps), 4),
      choose_parameter(get_parameter(np, internal_np::registration_start), Registration_start::Spanning_tree));
  }

  /// The largest number of sweeps over the rotations.
  int sweeps() const { return m_sweeps; }
  /// How the rotations are initialised.
  Registration_start start() const { return m_start; }

  /// Computes one rigid motion per patch. `patches[k]` holds the local coordinates of
  /// patch k (one row per vertex); `overlaps` lists the corresponding vertices of pairs of
  /// patches and must connect all patches. `motions[0]` is the identity.
  void operator()(const std::vector<const Point_matrix*>& patches,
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

private:
  static constexpr int times(int factor, int size) { return size == Eigen::Dynamic ? Eigen::Dynamic : factor * size; }
  static constexpr int minus_one(int size) { return size == Eigen::Dynamic ? Eigen::Dynamic : size - 1; }

  // Size patches, or any number with Size = Eigen::Dynamic.
  template <int Size>
  void sweep_and_translate(const std::vector<Patch_overlap>& overlaps, const std::vector<internal::Overlap_moments>& moments,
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

  int m_sweeps;
  Registration_start m_start;
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REGISTRATION_WILLIAMS_BENNAMOUN_H
