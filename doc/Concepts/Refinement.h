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
/// Sequences of frames (`Shape_interpolation::Interpolation_cursor`) continue each frame
/// from the one before: the prediction of the next frame gets the policy's `correct()`, a
/// bounded correction that may keep data from one frame to the next in a `Continuation`
/// (one per sequence); where a sequence rests or jumps (`Interpolation_cursor::settle()`),
/// it gets an independent frame, probed and refined as above. The three continuation members
/// are optional as a group: a policy without them gets `refine()` as its correction.
///
/// A policy is chosen by its type in `Interpolation_policies` and configured by passing the
/// configured object with the named parameter `refinement_policy`.
///
/// Requirements: copy-constructible; default-constructible unless an object is passed with
/// the named parameter `refinement_policy`;
/// `probe()`, `refine()`, `continuation()` and `correct()` are `const` and safe to call
/// concurrently with one `State` (each sequence with its own `Continuation`).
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

  /// Whether the policy changes frames at all (false, e.g., for zero iterations).
  bool is_enabled() const;

  /// Builds the state for `c` (preprocessing: analyse and factor what can be).
  State prepare(const Shape_interpolation::Triangle_connectivity& c) const;

  /// Optional: as `prepare(c)`, for frames whose target edge lengths are close to
  /// `reference_lengths` (one per edge of `c`, as `c` numbers them). `Multiscale_interpolation`
  /// calls it, when it exists, with the mean of the poses' edge lengths (in the units of the
  /// normalised poses the policy refines). The library's wedge refinement weights its
  /// corrections with them.
  State prepare(const Shape_interpolation::Triangle_connectivity& c, const std::vector<double>& reference_lengths) const;

  /// Improves the candidate start `x` a little, so that the energies of the candidates
  /// compare what they refine to (the library's models: one iteration; the combined
  /// methods of `Shape_interpolation::Selectable_refinement`: up to three wedge
  /// iterations). Postconditions as `refine()`.
  void probe(const State& state, const Shape_interpolation::Triangle_connectivity& c,
             const Shape_interpolation::Intrinsic_targets& targets, Shape_interpolation::Point_matrix& x) const;

  /// Optional, with `continuation()` and `correct()`: what `correct()` keeps from one frame
  /// of a sequence to the next (for example a factorization made at an earlier frame).
  /// Movable; used by one thread at a time.
  class Continuation;

  /// Optional: the continuation of a new sequence of frames refined with `state`.
  Continuation continuation(const State& state) const;

  /// Optional: corrects `x`, a prediction of the next frame of a sequence (close to a
  /// minimum of E for `targets`), with a bounded amount of work: the cost of a move of a
  /// slider. Postconditions as `refine()`; E need not reach the minimum. The library's
  /// models: two wedge iterations, one Levenberg-Marquardt solve
  /// (`Shape_interpolation::Gauss_newton_refinement`), one localized round, nothing when
  /// not enabled.
  void correct(const State& state, Continuation& continuation, const Shape_interpolation::Triangle_connectivity& c,
               const Shape_interpolation::Intrinsic_targets& targets, Shape_interpolation::Point_matrix& x) const;

  /// Improves `x` (one row per vertex of `c`) in place. Postconditions:
  /// `intrinsic_energy(c, targets, x)` did not increase, `x` is finite, rows of vertices in
  /// no face are unchanged.
  void refine(const State& state, const Shape_interpolation::Triangle_connectivity& c,
              const Shape_interpolation::Intrinsic_targets& targets, Shape_interpolation::Point_matrix& x) const;
};
