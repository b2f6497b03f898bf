// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_COUNTED_REFINEMENT_H
#define SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_COUNTED_REFINEMENT_H

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>

namespace Shape_interpolation {
namespace internal {

/// What the refinements with one iteration count share (CRTP: `Derived` has
/// `refine(state, c, targets, x, iterations)`): the count, checked at construction, and the
/// members of the `Refinement` concept built on it. A derived class that declares `refine`
/// overloads brings these in with `using Counted_refinement<Derived>::refine;`.
template <class Derived>
class Counted_refinement
{
public:
  /// The largest number of iterations of one `refine()` call.
  int iterations() const { return m_iterations; }

  /// Whether `refine()` runs at all (`iterations() > 0`).
  bool is_enabled() const { return m_iterations > 0; }

  /// One iteration: the probe of a candidate start (see the `Refinement` concept).
  template <class State>
  void probe(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
             Point_matrix& x) const
  {
    static_cast<const Derived&>(*this).refine(state, c, targets, x, 1);
  }

  /// Improves `x` in place with at most `iterations()` iterations.
  template <class State>
  void refine(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x) const
  {
    static_cast<const Derived&>(*this).refine(state, c, targets, x, m_iterations);
  }

  /// What `correct()` keeps from one frame of a sequence to the next: nothing.
  struct Continuation
  {
  };

  /// The continuation of a sequence of frames refined with `state`.
  template <class State>
  Continuation continuation(const State&) const
  {
    return Continuation();
  }

protected:
  /// \throws Invalid_input if `iterations < 0` ("`what` must be at least 0").
  Counted_refinement(const char* what, int iterations) : m_iterations(iterations)
  {
    require_at_least(what, iterations, 0);
  }

private:
  int m_iterations;
};

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_COUNTED_REFINEMENT_H
