// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTRINSIC_INTERNAL_INTRINSIC_ENERGY_DERIVATIVES_IMPL_H
#define SHAPE_INTERPOLATION_INTRINSIC_INTERNAL_INTRINSIC_ENERGY_DERIVATIVES_IMPL_H

// The definitions of Intrinsic/internal/Intrinsic_energy_derivatives.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Intrinsic/internal/Intrinsic_energy_derivatives.h>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE void check_refinement_input(const std::string& who, const Triangle_connectivity& c,
                                                       const Intrinsic_targets& targets, const Point_matrix& x)
{
  if(targets.edge_lengths.size() != c.number_of_edges() ||
     targets.dihedral_angles.size() != c.interior_edges().size())
    throw Invalid_input(who + ": the targets do not match the connectivity");
  if(static_cast<std::size_t>(x.rows()) != c.number_of_vertices())
    throw Invalid_input(who + ": got " + std::to_string(x.rows()) + " points for " +
                        std::to_string(c.number_of_vertices()) + " vertices");
  if(!x.allFinite())
    throw Invalid_input(who + ": a coordinate is not finite");
  for(double l : targets.edge_lengths)
    if(!(l > 0) || !std::isfinite(l))
      throw Invalid_input(who + ": a target edge length is not positive");
  for(double a : targets.dihedral_angles)
    if(!std::isfinite(a))
      throw Invalid_input(who + ": a target dihedral angle is not finite");
}

SHAPE_INTERPOLATION_INLINE Eigen::VectorXd intrinsic_residuals(const Triangle_connectivity& c,
                                                                const Intrinsic_targets& targets, const Point_matrix& x)
{
  const Eigen::Index ne = static_cast<Eigen::Index>(c.number_of_edges());
  Eigen::VectorXd r(ne + static_cast<Eigen::Index>(c.interior_edges().size()));
  visit_intrinsic_residuals(
    c, targets, x, [&](int e, double re, const Eigen::Vector3d&) { r[e] = re; },
    [&](int k, double rk, const std::array<Eigen::Vector3d, 4>&) { r[ne + k] = rk; });
  return r;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTRINSIC_INTERNAL_INTRINSIC_ENERGY_DERIVATIVES_IMPL_H
