// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_LOCALIZED_GAUSS_NEWTON_H
#define SHAPE_INTERPOLATION_REFINEMENT_LOCALIZED_GAUSS_NEWTON_H

/// \file Localized_gauss_newton.h
/// %Refinement policy: Levenberg-Marquardt solves restricted to the neighbourhood of the
/// largest residuals, in rounds.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Intrinsic/internal/Intrinsic_energy_derivatives.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Refinement/Gauss_newton.h>
#include <Shape_interpolation/Refinement/internal/Counted_refinement.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>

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
std::vector<bool> vertices_near_largest_residuals(
  const Triangle_connectivity& c, const Eigen::VectorXd& residuals, double seed_fraction, int rings,
  std::size_t largest_seeds = std::numeric_limits<std::size_t>::max());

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
/// rounds help less (see \ref md_doc_benchmarks "Benchmarks", "Localized Levenberg-Marquardt
/// rounds").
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
  /// Damping lambda of the first solve of every round, larger than
  /// `Gauss_newton_refinement::default_initial_damping`: rounds solve around the largest
  /// residuals, where the Gauss-Newton model is poorest: from the smaller damping most of
  /// their steps are rejected (each rejection costs a factorization) and the rounds stop
  /// early (see \ref md_doc_benchmarks "Benchmarks", "Whole-mesh solves on large meshes").
  static constexpr double initial_damping = 1e-3;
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
                                             int rings = default_rings, double tolerance = default_tolerance);

  /// The maximum number of linear solves per round.
  int solves_per_round() const { return m_solves_per_round; }
  /// The share of the residuals that seeds a round.
  double seed_fraction() const { return m_seed_fraction; }
  /// The number of rings of face neighbours added to the seed vertices.
  int rings() const { return m_rings; }
  /// The relative energy decrease of a round below which `refine()` stops.
  double tolerance() const { return m_tolerance; }

  /// Records the sizes of `c`.
  State prepare(const Triangle_connectivity& c) const;

  /// Corrects `x`, a prediction close to a minimum of E for `targets` (a frame of a
  /// sequence moved towards the next one): one round. E does not increase.
  /// \throws Invalid_input as `refine()`.
  void correct(const State& state, Continuation&, const Triangle_connectivity& c, const Intrinsic_targets& targets,
               Point_matrix& x) const
  {
    refine(state, c, targets, x, 1);
  }

  using internal::Counted_refinement<Localized_gauss_newton_refinement>::refine;

  /// Improves `x` in place with at most `rounds` rounds (`iterations()` when not given); see
  /// the class description.
  /// \throws Invalid_input if `rounds < 0`, if `state` was not prepared for `c`, if
  ///         `targets` or `x` do not match `c`, if a target length is not positive or if `x`
  ///         is not finite.
  /// \throws Numerical_failure as `Gauss_newton_refinement::refine()`.
  void refine(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x, int rounds) const;

private:
  int m_solves_per_round;
  double m_seed_fraction;
  int m_rings;
  double m_tolerance;
};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Refinement/impl/Localized_gauss_newton_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REFINEMENT_LOCALIZED_GAUSS_NEWTON_H
