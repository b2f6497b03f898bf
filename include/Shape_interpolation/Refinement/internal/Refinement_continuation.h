// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REFINEMENT_CONTINUATION_H
#define SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REFINEMENT_CONTINUATION_H

// The continuation members of the Refinement concept (doc/Concepts/Refinement.h) for any
// policy: the policy's own `continuation()` and `correct()` when it has them, else no
// continuation data and `refine()` as the correction.

#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Refinement/Selectable_refinement.h>

#include <type_traits>
#include <utility>

namespace Shape_interpolation {
namespace internal {

template <class Refinement, class = void>
struct has_continuation : std::false_type
{
};

template <class Refinement>
struct has_continuation<
  Refinement, std::void_t<typename Refinement::Continuation,
                          decltype(std::declval<const Refinement&>().continuation(
                            std::declval<const typename Refinement::State&>())),
                          decltype(std::declval<const Refinement&>().correct(
                            std::declval<const typename Refinement::State&>(),
                            std::declval<typename Refinement::Continuation&>(),
                            std::declval<const Triangle_connectivity&>(), std::declval<const Intrinsic_targets&>(),
                            std::declval<Point_matrix&>()))> > : std::true_type
{
};

/// The continuation of one sequence of frames (a path's, a cursor's) refined with one
/// policy and its state: what the policy keeps between frames, and its correction.
template <class Refinement, bool = has_continuation<Refinement>::value>
class Refinement_continuation
{
public:
  Refinement_continuation(const Refinement& policy, const typename Refinement::State& state)
    : m_policy(&policy), m_state(&state), m_continuation(policy.continuation(state))
  {
  }

  /// Corrects `x`, a prediction close to a minimum of E for `targets`.
  void correct(const Triangle_connectivity& c, const Intrinsic_targets& targets, Point_matrix& x)
  {
    m_policy->correct(*m_state, m_continuation, c, targets, x);
  }

private:
  const Refinement* m_policy;
  const typename Refinement::State* m_state;
  typename Refinement::Continuation m_continuation;
};

// A policy with `refine()` only: its refinement is the correction.
template <class Refinement>
class Refinement_continuation<Refinement, false>
{
public:
  Refinement_continuation(const Refinement& policy, const typename Refinement::State& state)
    : m_policy(&policy), m_state(&state)
  {
  }

  void correct(const Triangle_connectivity& c, const Intrinsic_targets& targets, Point_matrix& x)
  {
    if(m_policy->is_enabled())
      m_policy->refine(*m_state, c, targets, x);
  }

private:
  const Refinement* m_policy;
  const typename Refinement::State* m_state;
};

/// Whether `policy` refines with Gauss-Newton solves: only the library's models tell.
template <class Refinement>
bool uses_gauss_newton(const Refinement&)
{
  return false;
}
inline bool uses_gauss_newton(const Gauss_newton_refinement& policy) { return policy.is_enabled(); }
inline bool uses_gauss_newton(const Localized_gauss_newton_refinement& policy) { return policy.is_enabled(); }
inline bool uses_gauss_newton(const Selectable_refinement& policy) { return policy.uses_gauss_newton(); }

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REFINEMENT_CONTINUATION_H
