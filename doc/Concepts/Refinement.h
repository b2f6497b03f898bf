// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Documentation only: this header is never included.

/// \ingroup PkgShapeInterpolationConcepts
/// \cgalConcept
///
/// A refinement policy improves the positions the hierarchy produced towards the minimum
/// of the intrinsic energy `intrinsic_energy()`:
/// E(x) = (sum_e ((l_e(x) - l*_e) / l*_e)^2 + 0.25 sum_interior wrap(theta_e(x) - theta*_e)^2)
/// / \#edges.
/// `Multiscale_interpolation` prepares it once per connectivity and calls it once per frame:
/// the hierarchy's result and the linear blend of the poses each get one iteration, and the
/// start of lower energy then gets `iterations()` more. A policy with
/// `iterations() == 0` leaves the hierarchy's result as it is.
///
/// \cgalHasModel `Shape_interpolation::Wedge_local_global_refinement`
/// \cgalHasModel `Shape_interpolation::Gauss_newton_refinement`
/// \cgalHasModel `Shape_interpolation::Localized_gauss_newton_refinement`
/// \cgalHasModel `Shape_interpolation::Selectable_refinement` (the default policy: one of
///               the wedge, Gauss-Newton, the wedge then either Gauss-Newton, or none,
///               chosen at run time)
class Refinement
{
public:
  /// Data that depends on the connectivity only (orderings, factorizations, pools).
  /// Movable; `refine()` takes it `const`.
  class State;

  /// The default number of iterations of one `refine()` call.
  int iterations() const;

  /// Builds the state for `c` (preprocessing: analyse and factor what can be).
  State prepare(const Shape_interpolation::Triangle_connectivity& c) const;

  /// Improves `x` (one row per vertex of `c`) in place with at most `iterations` iterations
  /// (`iterations <= 0`: no change). Postconditions: `intrinsic_energy(c, targets, x)` did
  /// not increase, `x` is finite, rows of vertices in no face are unchanged. Must be safe
  /// to call concurrently from several threads with the same `state`.
  void refine(const State& state, const Shape_interpolation::Triangle_connectivity& c,
              const Shape_interpolation::Intrinsic_targets& targets, Shape_interpolation::Point_matrix& x,
              int iterations) const;
};
