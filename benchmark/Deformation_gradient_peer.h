// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// The deformation-gradient peer of the benchmarks (after Sumner and Popovic 2004, Xu et al.
// 2005): per face the deformation gradient from pose 1 to every other pose, its polar
// decomposition R S, the rotations blended in log space and the stretches linearly, and
// one Poisson system, factored once, back-substituted per frame.

#ifndef SHAPE_INTERPOLATION_BENCHMARK_DEFORMATION_GRADIENT_PEER_H
#define SHAPE_INTERPOLATION_BENCHMARK_DEFORMATION_GRADIENT_PEER_H

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/Solvers/Three_column_solve.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include <array>
#include <cmath>
#include <vector>

namespace benchmark {

class Deformation_gradient_peer
{
public:
  /// Preprocesses two poses of connectivity `c`: gradients, polar decompositions, and the
  /// factorization of the cotangent-weighted Poisson matrix of pose 1.
  Deformation_gradient_peer(const Shape_interpolation::Triangle_connectivity& c,
                            const Shape_interpolation::Point_matrix& pose1, const Shape_interpolation::Point_matrix& pose2)
    : Deformation_gradient_peer(c, std::vector<Shape_interpolation::Point_matrix>{pose1, pose2})
  {
  }

  /// Preprocesses k >= 2 poses of connectivity `c`: per face the gradient from pose 1 to every
  /// other pose and its polar decomposition, and the Poisson matrix of pose 1.
  Deformation_gradient_peer(const Shape_interpolation::Triangle_connectivity& c,
                            const std::vector<Shape_interpolation::Point_matrix>& poses)
    : m_faces(c.number_of_faces()), m_poses(poses)
  {
    const Shape_interpolation::Point_matrix& pose1 = poses.at(0);
    const Eigen::Index n = pose1.rows();
    std::vector<Eigen::Triplet<double> > entries;
    double weight_sum = 0;
    for(std::size_t f = 0; f < m_faces.size(); ++f)
    {
      Face& face = m_faces[f];
      face.vertices = c.face(static_cast<int>(f));
      for(std::size_t p = 1; p < poses.size(); ++p)
      {
        const Eigen::Matrix3d T = frame(poses[p], face.vertices) * frame(pose1, face.vertices).inverse();
        const Eigen::JacobiSVD<Eigen::Matrix3d> svd(T, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Matrix3d U = svd.matrixU();
        if((U * svd.matrixV().transpose()).determinant() < 0)
          U.col(2) = -U.col(2);
        const Eigen::Matrix3d R = U * svd.matrixV().transpose();
        face.stretch.push_back(R.transpose() * T); // symmetric up to rounding
        const Eigen::AngleAxisd log_rotation(R);
        face.log_rotation.push_back(log_rotation.angle() * log_rotation.axis());
      }
      for(int k = 0; k < 3; ++k)
      {
        // Edge (i, j) opposite corner k, weight cot(angle at k) / 2.
        const int i = face.vertices[(k + 1) % 3], j = face.vertices[(k + 2) % 3], o = face.vertices[k];
        const Eigen::Vector3d a = (pose1.row(i) - pose1.row(o)).transpose(), b = (pose1.row(j) - pose1.row(o)).transpose();
        const double cross = a.cross(b).norm();
        const double w = cross > 0 ? 0.5 * a.dot(b) / cross : 0.;
        face.weights[k] = w;
        entries.emplace_back(i, i, w);
        entries.emplace_back(j, j, w);
        entries.emplace_back(i, j, -w);
        entries.emplace_back(j, i, -w);
        weight_sum += std::abs(w);
      }
    }
    // A tiny pull towards the linear blend fixes each component's translation (the
    // Laplacian leaves it free) without changing the shape measurably.
    m_pull = 1e-9 * weight_sum / static_cast<double>(n > 0 ? n : 1);
    for(Eigen::Index v = 0; v < n; ++v)
      entries.emplace_back(v, v, m_pull);
    Eigen::SparseMatrix<double> L(n, n);
    L.setFromTriplets(entries.begin(), entries.end());
    m_solver.compute(L);
    if(m_solver.info() != Eigen::Success)
      throw Shape_interpolation::Numerical_failure("deformation gradient peer: factorization failed");
  }

  /// The frame of weight t of pose 2 of two poses (t = 0: pose 1).
  Shape_interpolation::Point_matrix interpolate(double t) const { return interpolate(std::vector<double>{1 - t, t}); }

  /// The frame of the pose weights `weights` (one per pose, summing to 1).
  Shape_interpolation::Point_matrix interpolate(const std::vector<double>& weights) const
  {
    Shape_interpolation::Point_matrix linear = weights[0] * m_poses[0];
    for(std::size_t p = 1; p < m_poses.size(); ++p)
      linear += weights[p] * m_poses[p];
    const Shape_interpolation::Point_matrix& pose1 = m_poses[0];
    Shape_interpolation::Point_matrix x = m_pull * linear;
    for(const Face& face : m_faces)
    {
      Eigen::Vector3d log_rotation = Eigen::Vector3d::Zero();
      Eigen::Matrix3d stretch = weights[0] * Eigen::Matrix3d::Identity();
      for(std::size_t p = 1; p < m_poses.size(); ++p)
      {
        log_rotation += weights[p] * face.log_rotation[p - 1];
        stretch += weights[p] * face.stretch[p - 1];
      }
      const double angle = log_rotation.norm();
      const Eigen::Matrix3d rotation = angle > 0 ? Eigen::AngleAxisd(angle, log_rotation / angle).toRotationMatrix()
                                                 : Eigen::Matrix3d::Identity();
      const Eigen::Matrix3d A = rotation * stretch;
      for(int k = 0; k < 3; ++k)
      {
        const int i = face.vertices[(k + 1) % 3], j = face.vertices[(k + 2) % 3];
        const Eigen::RowVector3d target = face.weights[k] * (A * (pose1.row(i) - pose1.row(j)).transpose()).transpose();
        x.row(i) += target;
        x.row(j) -= target;
      }
    }
    Shape_interpolation::solve_three_columns(m_solver, x); // in place: x becomes the solution
    // Rigid placement onto the linear blend, as the multi-scale pipeline does.
    return Shape_interpolation::best_rigid_motion(x, linear).transformed(x);
  }

private:
  struct Face
  {
    std::array<int, 3> vertices;
    std::array<double, 3> weights;
    std::vector<Eigen::Matrix3d> stretch;       // per pose after the first
    std::vector<Eigen::Vector3d> log_rotation; // per pose after the first: angle times axis
  };

  // Sumner and Popovic's frame: two edges and the normal scaled to sqrt of their cross length.
  static Eigen::Matrix3d frame(const Shape_interpolation::Point_matrix& x, const std::array<int, 3>& f)
  {
    const Eigen::Vector3d e1 = (x.row(f[1]) - x.row(f[0])).transpose(), e2 = (x.row(f[2]) - x.row(f[0])).transpose();
    const Eigen::Vector3d n = e1.cross(e2);
    const double len = n.norm();
    Eigen::Matrix3d V;
    V.col(0) = e1;
    V.col(1) = e2;
    V.col(2) = len > 0 ? Eigen::Vector3d(n / std::sqrt(len)) : Eigen::Vector3d::Zero();
    return V;
  }

  std::vector<Face> m_faces;
  std::vector<Shape_interpolation::Point_matrix> m_poses;
  double m_pull = 0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > m_solver;
};

} // namespace benchmark

#endif // SHAPE_INTERPOLATION_BENCHMARK_DEFORMATION_GRADIENT_PEER_H
