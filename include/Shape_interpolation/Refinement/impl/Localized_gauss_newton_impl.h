// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_IMPL_LOCALIZED_GAUSS_NEWTON_IMPL_H
#define SHAPE_INTERPOLATION_REFINEMENT_IMPL_LOCALIZED_GAUSS_NEWTON_IMPL_H

// The definitions of Refinement/Localized_gauss_newton.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Refinement/Localized_gauss_newton.h>

#include <algorithm>
#include <cmath>

namespace Shape_interpolation {

namespace internal {

SHAPE_INTERPOLATION_INLINE std::vector<bool>
vertices_near_largest_residuals(const Triangle_connectivity& c, const Eigen::VectorXd& residuals, double seed_fraction,
                                int rings, std::size_t largest_seeds)
{
  const std::size_t count = static_cast<std::size_t>(residuals.size());
  const std::size_t seeds = (std::max)(
    std::size_t(1), (std::min)(largest_seeds, static_cast<std::size_t>(std::ceil(seed_fraction * count))));
  std::vector<int> order(count);
  for(std::size_t i = 0; i < count; ++i)
    order[i] = static_cast<int>(i);
  std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(seeds - 1), order.end(), [&](int a, int b) {
    const double ra = std::abs(residuals[a]), rb = std::abs(residuals[b]);
    return ra > rb || (ra == rb && a < b);
  });
  std::vector<bool> movable(c.number_of_vertices(), false);
  std::vector<int> frontier;
  auto add = [&](int v) {
    if(!movable[static_cast<std::size_t>(v)])
    {
      movable[static_cast<std::size_t>(v)] = true;
      frontier.push_back(v);
    }
  };
  const int edges = static_cast<int>(c.number_of_edges());
  for(std::size_t s = 0; s < seeds; ++s)
  {
    const int i = order[s];
    if(i < edges)
    {
      add(c.edge(i)[0]);
      add(c.edge(i)[1]);
    }
    else
    {
      const Interior_edge& ie = c.interior_edges()[static_cast<std::size_t>(i - edges)];
      for(int v : {ie.i, ie.j, ie.k1, ie.k2})
        add(v);
    }
  }
  std::size_t begin = 0;
  for(int ring = 0; ring < rings; ++ring)
  {
    const std::size_t end = frontier.size();
    for(std::size_t n = begin; n < end; ++n)
      for(const int* f = c.vertex_faces_begin(frontier[n]); f != c.vertex_faces_end(frontier[n]); ++f)
        for(int v : c.face(*f))
          add(v);
    begin = end;
  }
  return movable;
}

} // namespace internal

SHAPE_INTERPOLATION_INLINE
Localized_gauss_newton_refinement::Localized_gauss_newton_refinement(int rounds, int solves_per_round,
                                                                     double seed_fraction, int rings, double tolerance)
  : internal::Counted_refinement<Localized_gauss_newton_refinement>("the number of refinement rounds", rounds),
    m_solves_per_round(solves_per_round), m_seed_fraction(seed_fraction), m_rings(rings), m_tolerance(tolerance)
{
  internal::require_at_least("the number of solves per round", solves_per_round, 1);
  if(!(seed_fraction > 0 && seed_fraction <= 1))
    throw Invalid_input("the seed fraction of the localized refinement must be in (0, 1]");
  internal::require_at_least("the number of rings", rings, 0);
  internal::require_finite_non_negative("the refinement tolerance", tolerance);
}

SHAPE_INTERPOLATION_INLINE Localized_gauss_newton_refinement::State
Localized_gauss_newton_refinement::prepare(const Triangle_connectivity& c) const
{
  State s;
  s.m_vertices = c.number_of_vertices();
  s.m_edges = c.number_of_edges();
  s.m_interior = c.interior_edges().size();
  return s;
}

SHAPE_INTERPOLATION_INLINE void
Localized_gauss_newton_refinement::refine(const State& state, const Triangle_connectivity& c,
                                          const Intrinsic_targets& targets, Point_matrix& x, int rounds) const
{
  internal::require_at_least("the number of refinement rounds", rounds, 0);
  if(state.m_vertices != c.number_of_vertices() || state.m_edges != c.number_of_edges() ||
     state.m_interior != c.interior_edges().size())
    throw Invalid_input("localized Gauss-Newton refinement: the state was prepared for another connectivity");
  internal::check_refinement_input("localized Gauss-Newton refinement", c, targets, x);
  if(c.number_of_edges() == 0)
    return;
  const Gauss_newton_refinement gauss_newton(m_solves_per_round, Gauss_newton_refinement::default_tolerance,
                                             Cholesky_factorization::Automatic, initial_damping);
  Eigen::VectorXd residuals = internal::intrinsic_residuals(c, targets, x);
  double energy = residuals.squaredNorm();
  for(int round = 0; round < rounds && energy > 0; ++round)
  {
    const Gauss_newton_refinement::State local =
      gauss_newton.prepare(c, internal::vertices_near_largest_residuals(c, residuals, m_seed_fraction, m_rings));
    gauss_newton.refine(local, c, targets, x);
    residuals = internal::intrinsic_residuals(c, targets, x);
    const double refined = residuals.squaredNorm();
    const bool slow = !(energy - refined > m_tolerance * energy);
    energy = refined;
    if(slow)
      return;
  }
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_IMPL_LOCALIZED_GAUSS_NEWTON_IMPL_H
