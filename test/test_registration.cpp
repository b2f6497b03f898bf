// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Registration (Registration/): the closest rotation of Rigid_motion.h on spatial, planar,
// scaled and degenerate point sets.

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"
#include <Shape_interpolation/Registration/Rigid_motion.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <vector>

namespace SI = Shape_interpolation;

namespace {

using namespace test_helpers;

} // namespace

// =======================================================================================
BOOST_AUTO_TEST_SUITE(rigid_motion)

// The rotation maximising trace(R K) for K = sum a_i b_i^T with b_i = R0 a_i maps a onto b.
Eigen::Matrix3d covariance(const std::vector<Eigen::Vector3d>& a, const Eigen::Matrix3d& R0)
{
  Eigen::Matrix3d K = Eigen::Matrix3d::Zero();
  for(const Eigen::Vector3d& p : a)
    K += p * (R0 * p).transpose();
  return K;
}

BOOST_AUTO_TEST_CASE(recovers_rotations_of_spatial_planar_and_scaled_sets)
{
  CGAL::Random random(3);
  for(int trial = 0; trial < 200; ++trial)
  {
    const Eigen::Quaterniond q(random.get_double(-1, 1), random.get_double(-1, 1), random.get_double(-1, 1),
                               random.get_double(-1, 1));
    const Eigen::Matrix3d R0 = q.normalized().toRotationMatrix();
    const double scale = std::pow(10., random.get_int(-6, 7));
    std::vector<Eigen::Vector3d> a;
    for(int i = 0; i < 5; ++i)
      a.push_back(scale * Eigen::Vector3d(random.get_double(-1, 1), random.get_double(-1, 1),
                                          trial % 2 ? 0. : random.get_double(-1, 1))); // odd trials: planar
    const Eigen::Matrix3d R = SI::closest_rotation_maximizing_trace(covariance(a, R0));
    BOOST_TEST((R - R0).cwiseAbs().maxCoeff() < 1e-9, "trial " << trial);
    BOOST_TEST(std::abs(R.determinant() - 1) < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(degenerate_covariances_give_rotations)
{
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  // Collinear points: the rotation about their line is free, the line must be mapped.
  const std::vector<Eigen::Vector3d> line{{1, 1, 0}, {-2, -2, 0}, {3, 3, 0}};
  const Eigen::Matrix3d R = SI::closest_rotation_maximizing_trace(covariance(line, R0));
  BOOST_TEST(((R - R0) * Eigen::Vector3d(1, 1, 0)).norm() < 1e-9);
  BOOST_TEST((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  // Zero and reflecting covariances.
  BOOST_TEST((SI::closest_rotation_maximizing_trace(Eigen::Matrix3d::Zero()) - Eigen::Matrix3d::Identity()).norm() == 0);
  const Eigen::Matrix3d reflection = Eigen::Vector3d(1, 1, -1).asDiagonal();
  const Eigen::Matrix3d Rr = SI::closest_rotation_maximizing_trace(reflection);
  BOOST_TEST(std::abs(Rr.determinant() - 1) < 1e-12);
  BOOST_TEST((Rr * reflection).trace() >= 1 - 1e-12); // the best proper rotation reaches 1
}

// Starting Newton's method from the bound sum |a_i| |b_i| (the wedge refinement's) gives the
// rotation of the general start: for exact and noisy fits, spatial and planar sets, tight
// and loose bounds.
BOOST_AUTO_TEST_CASE(a_trace_bound_gives_the_same_rotation)
{
  CGAL::Random random(5);
  for(int trial = 0; trial < 400; ++trial)
  {
    const Eigen::Matrix3d R0 =
      Eigen::AngleAxisd(random.get_double(-3, 3),
                        Eigen::Vector3d(random.get_double(-1, 1), random.get_double(-1, 1), random.get_double(0.1, 1)).normalized())
        .toRotationMatrix();
    const double noise = (trial % 4) * 0.1, scale = std::pow(10., random.get_int(-4, 5));
    Eigen::Matrix3d K = Eigen::Matrix3d::Zero();
    double bound = 0;
    for(int i = 0; i < 5; ++i)
    {
      const Eigen::Vector3d a = scale * Eigen::Vector3d(random.get_double(-1, 1), random.get_double(-1, 1),
                                                        trial % 3 ? random.get_double(-1, 1) : 0.);
      const Eigen::Vector3d b =
        R0 * a + noise * scale * Eigen::Vector3d(random.get_double(-1, 1), random.get_double(-1, 1), random.get_double(-1, 1));
      K += a * b.transpose();
      bound += a.norm() * b.norm();
    }
    const Eigen::Matrix3d general = SI::closest_rotation_maximizing_trace(K);
    for(double looseness : {1., 1.5, 100.})
    {
      const Eigen::Matrix3d R = SI::internal::closest_rotation_from_trace_bound(K, looseness * bound);
      BOOST_TEST((R - general).cwiseAbs().maxCoeff() < 1e-10, "trial " << trial << ", bound x " << looseness);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
