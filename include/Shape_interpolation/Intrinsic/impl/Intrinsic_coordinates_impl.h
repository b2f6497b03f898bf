// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTRINSIC_IMPL_INTRINSIC_COORDINATES_IMPL_H
#define SHAPE_INTERPOLATION_INTRINSIC_IMPL_INTRINSIC_COORDINATES_IMPL_H

// The definitions of Intrinsic_coordinates.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE double signed_dihedral_angle(const Eigen::Vector3d& i, const Eigen::Vector3d& j,
                                                        const Eigen::Vector3d& k1, const Eigen::Vector3d& k2)
{
  const Eigen::Vector3d e = j - i;
  const Eigen::Vector3d n1 = e.cross(k1 - i);
  const Eigen::Vector3d n2 = (k2 - i).cross(e);
  const double len = e.norm();
  if(!(len > 0))
    return 0;
  return std::atan2(n1.cross(n2).dot(e) / len, n1.dot(n2));
}

SHAPE_INTERPOLATION_INLINE Intrinsic_coordinates::Intrinsic_coordinates(const Triangle_connectivity& connectivity,
                                                                        const std::vector<Point_matrix>& poses)
{
  const std::size_t ne = connectivity.number_of_edges();
  const std::size_t ni = connectivity.interior_edges().size();
  m_lengths.assign(poses.size(), std::vector<double>(ne));
  m_angles.assign(poses.size(), std::vector<double>(ni));
  for(std::size_t p = 0; p < poses.size(); ++p)
  {
    m_lengths[p] = edge_lengths(connectivity, poses[p]);
    m_angles[p] = dihedral_angles(connectivity, poses[p]);
    if(p > 0)
      for(std::size_t a = 0; a < ni; ++a)
        m_angles[p][a] = m_angles[0][a] + wrap_angle(m_angles[p][a] - m_angles[0][a]);
  }
  m_angle_range.assign(ni, {-M_PI, M_PI});
  for(std::size_t p = 0; p < poses.size(); ++p)
    for(std::size_t a = 0; a < ni; ++a)
      m_angle_range[a] = {(std::min)(m_angle_range[a][0], m_angles[p][a]),
                          (std::max)(m_angle_range[a][1], m_angles[p][a])};
  for(std::size_t e = 0; e < ne; ++e)
  {
    bool positive = false;
    for(std::size_t p = 0; p < poses.size() && !positive; ++p)
      positive = m_lengths[p][e] > 0;
    if(!positive && !poses.empty())
      throw Invalid_input("edge (" + std::to_string(connectivity.edge(static_cast<int>(e))[0]) + ", " +
                          std::to_string(connectivity.edge(static_cast<int>(e))[1]) +
                          ") has zero length in every pose");
  }
}

SHAPE_INTERPOLATION_INLINE void
Intrinsic_coordinates::blend(const std::vector<double>& weights, Intrinsic_targets& out) const
{
  const std::size_t ne = m_lengths.empty() ? 0 : m_lengths[0].size();
  const std::size_t ni = m_angles.empty() ? 0 : m_angles[0].size();
  out.edge_lengths.assign(ne, 0.);
  out.dihedral_angles.assign(ni, 0.);
  for(std::size_t p = 0; p < m_lengths.size(); ++p)
  {
    const double w = weights[p];
    for(std::size_t e = 0; e < ne; ++e)
      out.edge_lengths[e] += w * m_lengths[p][e];
    for(std::size_t a = 0; a < ni; ++a)
      out.dihedral_angles[a] += w * m_angles[p][a];
  }
  for(std::size_t e = 0; e < ne; ++e)
  {
    double largest = 0;
    for(std::size_t p = 0; p < m_lengths.size(); ++p)
      largest = (std::max)(largest, m_lengths[p][e]);
    const double floor = length_floor * largest;
    if(!(out.edge_lengths[e] >= floor))
      out.edge_lengths[e] = floor;
  }
  for(std::size_t a = 0; a < ni; ++a)
    out.dihedral_angles[a] = std::clamp(out.dihedral_angles[a], m_angle_range[a][0], m_angle_range[a][1]);
}

SHAPE_INTERPOLATION_INLINE std::vector<double> Intrinsic_coordinates::edge_lengths(const Triangle_connectivity& c,
                                                                                   const Point_matrix& x)
{
  std::vector<double> l(c.number_of_edges());
  for(std::size_t e = 0; e < l.size(); ++e)
    l[e] = (x.row(c.edge(static_cast<int>(e))[0]) - x.row(c.edge(static_cast<int>(e))[1])).norm();
  return l;
}

SHAPE_INTERPOLATION_INLINE std::vector<double> Intrinsic_coordinates::dihedral_angles(const Triangle_connectivity& c,
                                                                                      const Point_matrix& x)
{
  std::vector<double> a(c.interior_edges().size());
  for(std::size_t k = 0; k < a.size(); ++k)
  {
    const Interior_edge& ie = c.interior_edges()[k];
    a[k] = signed_dihedral_angle(x.row(ie.i).transpose(), x.row(ie.j).transpose(),
                                 x.row(ie.k1).transpose(), x.row(ie.k2).transpose());
  }
  return a;
}

SHAPE_INTERPOLATION_INLINE std::array<double, 3> Intrinsic_coordinates::repaired_triangle(std::array<double, 3> l)
{
  const int longest = static_cast<int>(std::max_element(l.begin(), l.end()) - l.begin());
  const double a = l[(longest + 1) % 3], b = l[(longest + 2) % 3];
  const double bound = a + b - 1e-6 * (std::min)(a, b);
  if(l[longest] > bound)
    l[longest] = bound;
  return l;
}

namespace internal {

SHAPE_INTERPOLATION_INLINE double
squared_edge_residual(const Triangle_connectivity& c, const Intrinsic_targets& targets,
                      const Point_matrix& x, std::size_t e)
{
  const std::array<int, 2>& ij = c.edge(static_cast<int>(e));
  const double r = ((x.row(ij[0]) - x.row(ij[1])).norm() - targets.edge_lengths[e]) / targets.edge_lengths[e];
  return r * r;
}

SHAPE_INTERPOLATION_INLINE double
squared_hinge_residual(const Triangle_connectivity& c, const Intrinsic_targets& targets,
                       const Point_matrix& x, std::size_t k)
{
  const Interior_edge& ie = c.interior_edges()[k];
  const double d = wrap_angle(signed_dihedral_angle(x.row(ie.i).transpose(), x.row(ie.j).transpose(),
                                                    x.row(ie.k1).transpose(), x.row(ie.k2).transpose()) -
                              targets.dihedral_angles[k]);
  return dihedral_energy_weight * d * d;
}

} // namespace internal

SHAPE_INTERPOLATION_INLINE double intrinsic_energy(const Triangle_connectivity& c, const Intrinsic_targets& targets,
                                                   const Point_matrix& x)
{
  if(c.number_of_edges() == 0)
    return 0;
  const int exponent = internal::magnitude_exponent(x);
  if(!internal::is_moderate_exponent(exponent))
  {
    Intrinsic_targets scaled = targets;
    scaled.edge_lengths = internal::scaled_by_power_of_two(std::move(scaled.edge_lengths), -exponent);
    return intrinsic_energy(c, scaled, internal::scaled_by_power_of_two(x, -exponent));
  }
  double sum = 0;
  for(std::size_t e = 0; e < c.number_of_edges(); ++e)
    sum += internal::squared_edge_residual(c, targets, x, e);
  for(std::size_t k = 0; k < c.interior_edges().size(); ++k)
    sum += internal::squared_hinge_residual(c, targets, x, k);
  return sum / static_cast<double>(c.number_of_edges());
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTRINSIC_IMPL_INTRINSIC_COORDINATES_IMPL_H
