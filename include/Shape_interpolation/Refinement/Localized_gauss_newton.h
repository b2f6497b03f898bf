// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_LOCALIZED_GAUSS_NEWTON_H
#define SHAPE_INTERPOLATION_REFINEMENT_LOCALIZED_GAUSS_NEWTON_H

/// \file Localized_gauss_newton.h
/// %Refinement policy: Levenberg-Marquardt solves restricted to the neighbourhood of the
/// largest residuals, in rounds.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/Refinement/Gauss_newton.h>
#include <Shape_interpolation/Triangle_connectivity.h>
#include <Shape_interpolation/internal/Counted_refinement.h>
#include <Shape_interpolation/internal/Intrinsic_energy_derivatives.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace Shape_interpolation {

namespace internal {

/// The vertices of the `seed_fraction` of the residuals (edges, then interior edges, as
/// `intrinsic_residuals()` orders them) of largest magnitude, at least one and at most
/// `largest_seeds`, and `rings` rings of their face neighbours, as flags per vertex. Ties in
/// magnitude go to the smaller index.
inline std::vector<bool> vertices_near_largest_residuals(
  const Triangle_connectivity& c, const Eigen::VectorXd& residuals, double seed_fraction, int rings,
  std::size_t largest_seeds = std::numeric_limits<std::size_t>::max())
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

/// \ingroup PkgShapeInterpolationRefinement
/// %Refinement policy: rounds of `Gauss_newton_refinement` on the vertices near the largest
/// residuals of `intrinsic_energy()`, all other vertices fixed.
///
/// After the hierarchy and a few wedge iterations most of the remaining energy sits in
/// few places: where the blended lengths and angles admit no embedding (a crumpled region,
/// a fold), a small share of the residuals holds most of the energy. A Levenberg-Marquardt
/// solve on the whole mesh factors a matrix whose cost grows faster than the mesh;
/// restricted to those places it costs their size only. Where the energy is spread, the
/// rounds help less (the shares and timings on three meshes are in
/// \ref md_doc_benchmarks "Benchmarks").
///
/// One round: the `seed_fraction()` of all residuals (edges and interior edges) with the
/// largest magnitude, at least one, gives its vertices; `rings()` rings of face neighbours
/// are added to them; `Gauss_newton_refinement` with these vertices movable (a state
/// prepared by `Gauss_newton_refinement::prepare(c, movable)`: ordering and symbolic
/// analysis of the small system) makes at most `solves_per_round()` linear solves. Ties in
/// magnitude are broken by the smaller index, so the result is deterministic. `refine()`
/// stops before its budget of rounds when a round lowers the energy by less than
/// `tolerance()` times its value. Every accepted step lowers the energy, so it never increases.
///
/// Thread safety: `refine()` only reads the policy and the (empty) state; concurrent calls
/// are safe.
class Localized_gauss_newton_refinement : public internal::Counted_refinement<Localized_gauss_newton_refinement>
{
public:
  /// Default number of rounds per `refine()`.
  static constexpr int default_rounds = 5;
  /// Default number of linear solves per round.
  static constexpr int default_solves_per_round = 3;
  /// Default share of the residuals that seeds a round.
  static constexpr double default_seed_fraction = 0.01;
  /// Default number of rings of face neighbours added to the seed vertices.
  static constexpr int default_rings = 3;
  /// Default relative energy decrease of a round below which `refine()` stops.
  static constexpr double default_tolerance = 1e-3;

  /// The connectivity's sizes (the rounds prepare their own Gauss-Newton states).
  class State
  {
  private:
    friend class Localized_gauss_newton_refinement;
    std::size_t m_vertices = 0;
    std::size_t m_edges = 0;
    std::size_t m_interior = 0;
  };

  /// At most `rounds` rounds per `refine()` (`iterations()`, and one for `probe()`).
  /// \throws Invalid_input if `rounds < 0`, `solves_per_round < 1`, `seed_fraction` is not in
  ///         (0, 1], `rings < 0` or `tolerance` is negative or not finite.
  explicit Localized_gauss_newton_refinement(int rounds = default_rounds, int solves_per_round = default_solves_per_round,
                                             double seed_fraction = default_seed_fraction,
                                             int rings = default_rings, double tolerance = default_tolerance)
    : internal::Counted_refinement<Localized_gauss_newton_refinement>("the number of refinement rounds", rounds),
      m_solves_per_round(solves_per_round), m_seed_fraction(seed_fraction), m_rings(rings), m_tolerance(tolerance)
  {
    internal::require_at_least("the number of solves per round", solves_per_round, 1);
    if(!(seed_fraction > 0 && seed_fraction <= 1))
      throw Invalid_input("the seed fraction of the localized refinement must be in (0, 1]");
    internal::require_at_least("the number of rings", rings, 0);
    internal::require_finite_non_negative("the refinement tolerance", tolerance);
  }

  /// The maximum number of linear solves per round.
  int solves_per_round() const { return m_solves_per_round; }
  /// The share of the residuals that seeds a round.
  double seed_fraction() const { return m_seed_fraction; }
  /// The number of rings of face neighbours added to the seed vertices.
  int rings() const { return m_rings; }
  /// The relative energy decrease of a round below which `refine()` stops.
  double tolerance() const { return m_tolerance; }

  /// Records the sizes of `c`.
  State prepare(const Triangle_connectivity& c) const
  {
    State s;
    s.m_vertices = c.number_of_vertices();
    s.m_edges = c.number_of_edges();
    s.m_interior = c.interior_edges().size();
    return s;
  }

  using internal::Counted_refinement<Localized_gauss_newton_refinement>::refine;

  /// Improves `x` in place with at most `rounds` rounds (`iterations()` when not given); see
  /// the class description.
  /// \throws Invalid_input if `rounds < 0`, if `state` was not prepared for `c`, if
  ///         `targets` or `x` do not match `c`, if a target length is not positive or if `x`
  ///         is not finite.
  /// \throws Numerical_failure as `Gauss_newton_refinement::refine()`.
  void refine(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x, int rounds) const
  {
    internal::require_at_least("the number of refinement rounds", rounds, 0);
    if(state.m_vertices != c.number_of_vertices() || state.m_edges != c.number_of_edges() ||
       state.m_interior != c.interior_edges().size())
      throw Invalid_input("localized Gauss-Newton refinement: the state was prepared for another connectivity");
    internal::check_refinement_input("localized Gauss-Newton refinement", c, targets, x);
    if(c.number_of_edges() == 0)
      return;
    const Gauss_newton_refinement gauss_newton(m_solves_per_round, Gauss_newton_refinement::default_tolerance);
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

private:
  int m_solves_per_round;
  double m_seed_fraction;
  int m_rings;
  double m_tolerance;
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_LOCALIZED_GAUSS_NEWTON_H
