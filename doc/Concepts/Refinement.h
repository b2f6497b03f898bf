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
/// the hierarchy's result and the linear blend of the poses each get the policy's `probe()`,
/// and the start of lower energy then gets `refine()`. A policy that is not enabled
/// (`is_enabled()` false) leaves the hierarchy's result as it is, and nothing is probed.
///
/// Requirements: copy-constructible; default-constructible unless an object is passed with
/// the named parameter `refinement_policy` or the policy has `from_named_parameters()`;
/// `probe()` and `refine()` are `const` and safe to call concurrently with one `State`.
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

  /// Optional: the policy configured by the named parameters `np` of the
  /// `Multiscale_interpolation` constructor (read with `CGAL::parameters::get_parameter()`).
  /// Used when it exists and no `refinement_policy` is given; without it, giving a parameter
  /// that only this function reads (`refinement`, `refinement_iterations`) does not compile.
  template <class NamedParameters>
  static Refinement from_named_parameters(const NamedParameters& np);

  /// Whether the policy changes frames at all (false, e.g., for zero iterations).
  bool is_enabled() const;

  /// Builds the state for `c` (preprocessing: analyse and factor what can be).
  State prepare(const Shape_interpolation::Triangle_connectivity& c) const;

  /// Improves the candidate start `x` a little, so that the energies of the candidates
  /// compare what they refine to (the library's models: one iteration; the combined
  /// methods of `Shape_interpolation::Selectable_refinement`: up to three wedge
  /// iterations). Postconditions as `refine()`.
  void probe(const State& state, const Shape_interpolation::Triangle_connectivity& c,
             const Shape_interpolation::Intrinsic_targets& targets, Shape_interpolation::Point_matrix& x) const;

  /// Improves `x` (one row per vertex of `c`) in place. Postconditions:
  /// `intrinsic_energy(c, targets, x)` did not increase, `x` is finite, rows of vertices in
  /// no face are unchanged.
  void refine(const State& state, const Shape_interpolation::Triangle_connectivity& c,
              const Shape_interpolation::Intrinsic_targets& targets, Shape_interpolation::Point_matrix& x) const;
};
