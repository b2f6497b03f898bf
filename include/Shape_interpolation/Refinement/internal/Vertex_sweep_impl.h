// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_VERTEX_SWEEP_IMPL_H
#define SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_VERTEX_SWEEP_IMPL_H

// The definitions of Refinement/internal/Vertex_sweep.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Intrinsic/internal/Intrinsic_energy_derivatives.h>
#include <Shape_interpolation/Refinement/internal/Vertex_sweep.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE Vertex_sweep::Vertex_sweep(const Triangle_connectivity& c) : m_connectivity(&c)
{
  const std::size_t n = c.number_of_vertices();
  std::vector<std::vector<int> > edges(n), hinges(n);
  for(std::size_t e = 0; e < c.number_of_edges(); ++e)
    for(int v : c.edge(static_cast<int>(e)))
      edges[static_cast<std::size_t>(v)].push_back(static_cast<int>(e));
  for(std::size_t k = 0; k < c.interior_edges().size(); ++k)
  {
    const Interior_edge& ie = c.interior_edges()[k];
    for(int v : {ie.i, ie.j, ie.k1, ie.k2})
      hinges[static_cast<std::size_t>(v)].push_back(static_cast<int>(k));
  }
  auto flatten = [n](const std::vector<std::vector<int> >& lists, std::vector<int>& begin, std::vector<int>& flat) {
    begin.assign(1, 0);
    for(std::size_t v = 0; v < n; ++v)
    {
      flat.insert(flat.end(), lists[v].begin(), lists[v].end());
      begin.push_back(static_cast<int>(flat.size()));
    }
  };
  flatten(edges, m_edge_begin, m_edges);
  flatten(hinges, m_hinge_begin, m_hinges);
}

SHAPE_INTERPOLATION_INLINE double Vertex_sweep::local_energy(const Intrinsic_targets& targets, const Point_matrix& x,
                                                             int v) const
{
  double sum = 0;
  for(int n = m_edge_begin[v]; n < m_edge_begin[v + 1]; ++n)
    sum += squared_edge_residual(*m_connectivity, targets, x, static_cast<std::size_t>(m_edges[n]));
  for(int n = m_hinge_begin[v]; n < m_hinge_begin[v + 1]; ++n)
    sum += squared_hinge_residual(*m_connectivity, targets, x, static_cast<std::size_t>(m_hinges[n]));
  return sum;
}

SHAPE_INTERPOLATION_INLINE std::vector<char>
Vertex_sweep::swept_vertices(const Intrinsic_targets& targets, const Point_matrix& x, std::size_t most_vertices) const
{
  const Triangle_connectivity& c = *m_connectivity;
  std::vector<double> local(static_cast<std::size_t>(x.rows()), 0.);
  for(std::size_t e = 0; e < c.number_of_edges(); ++e)
  {
    const double r = squared_edge_residual(c, targets, x, e);
    for(int v : c.edge(static_cast<int>(e)))
      local[static_cast<std::size_t>(v)] += r;
  }
  for(std::size_t k = 0; k < c.interior_edges().size(); ++k)
  {
    const Interior_edge& ie = c.interior_edges()[k];
    const double r = squared_hinge_residual(c, targets, x, k);
    for(int v : {ie.i, ie.j, ie.k1, ie.k2})
      local[static_cast<std::size_t>(v)] += r;
  }
  // The order of the vertices by decreasing local energy, ties to the smaller index.
  const std::size_t n = local.size();
  const std::size_t count =
    (std::min)(most_vertices, n - static_cast<std::size_t>((1 - swept_share) * static_cast<double>(n)));
  std::vector<int> order(n);
  for(std::size_t v = 0; v < n; ++v)
    order[v] = static_cast<int>(v);
  std::vector<char> swept(n, 0);
  if(count == 0)
    return swept;
  auto heavier = [&local](int a, int b) {
    const double la = local[static_cast<std::size_t>(a)], lb = local[static_cast<std::size_t>(b)];
    return la > lb || (la == lb && a < b);
  };
  std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count - 1), order.end(), heavier);
  for(std::size_t r = 0; r < count; ++r)
    swept[static_cast<std::size_t>(order[r])] = 1;
  return swept;
}

SHAPE_INTERPOLATION_INLINE void Vertex_sweep::sweep(const Intrinsic_targets& targets, Point_matrix& x,
                                                    std::size_t most_vertices) const
{
  const std::vector<char> swept = swept_vertices(targets, x, most_vertices);
  for(int v = 0; v < static_cast<int>(x.rows()); ++v)
    if(swept[static_cast<std::size_t>(v)] && m_edge_begin[v + 1] > m_edge_begin[v])
      move_vertex(targets, x, v);
}

SHAPE_INTERPOLATION_INLINE void Vertex_sweep::move_vertex(const Intrinsic_targets& targets, Point_matrix& x,
                                                          int v) const
{
  const Triangle_connectivity& c = *m_connectivity;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  double before = 0;
  auto add = [&](double r, const Eigen::Vector3d& g) {
    normal.noalias() += g * g.transpose();
    gradient += r * g;
    before += r * r;
  };
  visit_intrinsic_residuals_at(
    c, targets, x, static_cast<std::size_t>(m_edge_begin[v + 1] - m_edge_begin[v]),
    [&](std::size_t n) { return m_edges[static_cast<std::size_t>(m_edge_begin[v]) + n]; },
    static_cast<std::size_t>(m_hinge_begin[v + 1] - m_hinge_begin[v]),
    [&](std::size_t n) { return m_hinges[static_cast<std::size_t>(m_hinge_begin[v]) + n]; },
    [&](int e, double r, const Eigen::Vector3d& g) { add(r, c.edge(e)[0] == v ? g : Eigen::Vector3d(-g)); },
    [&](int k, double r, const std::array<Eigen::Vector3d, 4>& g) {
      const Interior_edge& ie = c.interior_edges()[static_cast<std::size_t>(k)];
      add(r, g[ie.i == v ? 0 : ie.j == v ? 1 : ie.k1 == v ? 2 : 3]);
    });
  const double scale = normal.trace() / 3;
  if(!(scale > 0) || !std::isfinite(scale))
    return;
  const Eigen::RowVector3d start = x.row(v);
  double damping = initial_damping * scale;
  for(int trial = 0; trial < damping_trials; ++trial, damping *= 10)
  {
    const Eigen::Vector3d step = -(normal + damping * Eigen::Matrix3d::Identity()).ldlt().solve(gradient);
    if(!step.allFinite())
      break;
    x.row(v) = start + step.transpose();
    if(local_energy(targets, x, v) < before)
      return;
  }
  x.row(v) = start;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_VERTEX_SWEEP_IMPL_H
