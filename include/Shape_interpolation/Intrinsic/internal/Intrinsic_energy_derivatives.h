// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTRINSIC_INTERNAL_INTRINSIC_ENERGY_DERIVATIVES_H
#define SHAPE_INTERPOLATION_INTRINSIC_INTERNAL_INTRINSIC_ENERGY_DERIVATIVES_H

/// \file Intrinsic_energy_derivatives.h
/// Residuals of `intrinsic_energy()` and their analytic gradients with respect to the
/// vertex positions: edge lengths trivially, signed dihedral angles by the
/// discrete-shells formulas.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// Relative height below which a face counts as degenerate in `dihedral_angle_gradient()`:
/// a face whose height over the hinge is at most this fraction of the hinge length adds
/// nothing to the gradient (its true gradient grows like the inverse height).
constexpr double degenerate_face_height = 1e-12;

/// Length of the edge from `a` to `b`; `gradient_a` receives its gradient with respect to
/// `a` (the gradient with respect to `b` is its opposite), zero for a zero-length edge.
/// This and `dihedral_angle_gradient()` stay inline in every mode: the residual loops call them.
inline double edge_length_gradient(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Eigen::Vector3d& gradient_a)
{
  const Eigen::Vector3d d = a - b;
  const double l = d.norm();
  if(l > 0)
    gradient_a = d / l;
  else
    gradient_a.setZero();
  return l;
}

/// `signed_dihedral_angle(i, j, k1, k2)` and, in `gradient`, its gradient with respect to
/// i, j, k1 and k2 (in this order). With e = j - i, the face normals n1 = e x (k1 - i) and
/// n2 = (k2 - i) x e (of length twice the face areas) and a = (k - i).e / |e|^2 the foot of
/// a tip on the hinge:
///   d theta / d k1 = -|e| n1 / |n1|^2,          d theta / d k2 = -|e| n2 / |n2|^2,
///   d theta / d i  = sum_f (1 - a_f) |e| n_f / |n_f|^2,   d theta / d j = sum_f a_f |e| n_f / |n_f|^2.
/// A degenerate face (height at most `degenerate_face_height` times |e|) contributes no
/// terms, and a zero-length hinge gives a zero gradient, so the result is always finite.
inline double dihedral_angle_gradient(const Eigen::Vector3d& i, const Eigen::Vector3d& j, const Eigen::Vector3d& k1,
                                      const Eigen::Vector3d& k2, std::array<Eigen::Vector3d, 4>& gradient)
{
  for(Eigen::Vector3d& g : gradient)
    g.setZero();
  const Eigen::Vector3d e = j - i;
  const double l2 = e.squaredNorm();
  if(!(l2 > 0))
    return 0;
  const double l = std::sqrt(l2);
  const Eigen::Vector3d n1 = e.cross(k1 - i);
  const Eigen::Vector3d n2 = (k2 - i).cross(e);
  // |n|^2 = (height |e|)^2: compare it to (degenerate_face_height |e|^2)^2.
  const double threshold = degenerate_face_height * degenerate_face_height * l2 * l2;
  const Eigen::Vector3d* normals[2] = {&n1, &n2};
  const Eigen::Vector3d* tips[2] = {&k1, &k2};
  for(int f = 0; f < 2; ++f)
  {
    const double a2 = normals[f]->squaredNorm();
    if(!(a2 > threshold))
      continue;
    const Eigen::Vector3d u = (l / a2) * *normals[f];
    const double foot = (*tips[f] - i).dot(e) / l2;
    gradient[2 + f] -= u;
    gradient[0] += (1 - foot) * u;
    gradient[1] += foot * u;
  }
  return std::atan2(n1.cross(n2).dot(e) / l, n1.dot(n2));
}

/// Visits the residuals of edges `edge_at(0)`, ..., `edge_at(edges - 1)` and of interior
/// edges `hinge_at(0)`, ..., `hinge_at(hinges - 1)` in this order, as
/// `visit_intrinsic_residuals()` does.
template <class EdgeIndex, class HingeIndex, class EdgeVisitor, class HingeVisitor>
void visit_intrinsic_residuals_at(const Triangle_connectivity& c, const Intrinsic_targets& targets,
                                  const Point_matrix& x, std::size_t edges, EdgeIndex&& edge_at, std::size_t hinges,
                                  HingeIndex&& hinge_at, EdgeVisitor&& edge, HingeVisitor&& hinge)
{
  const double hinge_scale = std::sqrt(dihedral_energy_weight);
  Eigen::Vector3d g;
  for(std::size_t n = 0; n < edges; ++n)
  {
    const int e = edge_at(n);
    const std::array<int, 2>& ab = c.edge(e);
    const double target = targets.edge_lengths[static_cast<std::size_t>(e)];
    const double l = edge_length_gradient(x.row(ab[0]).transpose(), x.row(ab[1]).transpose(), g);
    g /= target;
    edge(e, (l - target) / target, g);
  }
  std::array<Eigen::Vector3d, 4> gradient;
  const std::vector<Interior_edge>& interior = c.interior_edges();
  for(std::size_t n = 0; n < hinges; ++n)
  {
    const int k = hinge_at(n);
    const Interior_edge& ie = interior[static_cast<std::size_t>(k)];
    const double theta = dihedral_angle_gradient(x.row(ie.i).transpose(), x.row(ie.j).transpose(),
                                                 x.row(ie.k1).transpose(), x.row(ie.k2).transpose(), gradient);
    for(Eigen::Vector3d& v : gradient)
      v *= hinge_scale;
    hinge(k, hinge_scale * wrap_angle(theta - targets.dihedral_angles[static_cast<std::size_t>(k)]), gradient);
  }
}

/// Visits every residual of `intrinsic_energy(c, targets, x)` with its gradient:
/// `edge(e, r, g)` for every edge e, with r = (l_e - l*_e) / l*_e and g its gradient with
/// respect to the edge's first vertex `c.edge(e)[0]` (minus g for the second);
/// `hinge(k, r, g)` for every interior edge k, with r = wrap(theta_k - theta*_k) / 2 and
/// g (a `std::array<Eigen::Vector3d, 4>&` the visitor may modify) its gradient with respect
/// to the vertices i, j, k1, k2 of `c.interior_edges()[k]`. The sum of the squared residuals divided by the
/// number of edges is the energy.
template <class EdgeVisitor, class HingeVisitor>
void visit_intrinsic_residuals(const Triangle_connectivity& c, const Intrinsic_targets& targets, const Point_matrix& x,
                               EdgeVisitor&& edge, HingeVisitor&& hinge)
{
  auto identity = [](std::size_t n) { return static_cast<int>(n); };
  visit_intrinsic_residuals_at(c, targets, x, c.number_of_edges(), identity, c.interior_edges().size(), identity,
                               edge, hinge);
}

/// Checks what the derivative-based refinements need of their input.
/// \throws Invalid_input, its message starting with `who`, if `targets` or `x` do not match
///         `c`, if a target length is not positive or a target angle not finite, or if `x`
///         is not finite.
void check_refinement_input(const std::string& who, const Triangle_connectivity& c,
                            const Intrinsic_targets& targets, const Point_matrix& x);

/// The residual vector of `intrinsic_energy(c, targets, x)`: the edge residuals in edge
/// order, then the interior-edge residuals (see `visit_intrinsic_residuals()`).
Eigen::VectorXd intrinsic_residuals(const Triangle_connectivity& c, const Intrinsic_targets& targets,
                                    const Point_matrix& x);

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Intrinsic/internal/Intrinsic_energy_derivatives_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_INTRINSIC_INTERNAL_INTRINSIC_ENERGY_DERIVATIVES_H
