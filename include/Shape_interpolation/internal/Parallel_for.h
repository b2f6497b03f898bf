// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERNAL_PARALLEL_FOR_H
#define SHAPE_INTERPOLATION_INTERNAL_PARALLEL_FOR_H

#include <Shape_interpolation/Cancellation.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>
#endif

#include <cstddef>
#include <type_traits>

namespace Shape_interpolation {
namespace internal {

/// Calls `f(i)` for i = 0, ..., n - 1: in parallel with TBB when `ConcurrencyTag` is
/// `CGAL::Parallel_tag` and CGAL is linked with TBB, otherwise in order. Every call is a
/// cancellation checkpoint (`throw_if_cancelled()`), on every thread of the loop.
template <class ConcurrencyTag, class Function>
void for_each_index(std::size_t n, const Function& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    Cancellation_state* const scopes = current_cancellation;
    // An isolated context: an exception in a task of an enclosing loop must not cancel this
    // loop silently (its caller would go on with the iterations it skipped).
    tbb::task_group_context context(tbb::task_group_context::isolated);
    tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n),
      [&](const tbb::blocked_range<std::size_t>& r) {
        const Adopted_cancellation adopted(scopes);
        for(std::size_t i = r.begin(); i != r.end(); ++i)
        {
          throw_if_cancelled();
          f(i);
        }
      },
      context);
    return;
  }
#endif
  for(std::size_t i = 0; i < n; ++i)
  {
    throw_if_cancelled();
    f(i);
  }
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTERNAL_PARALLEL_FOR_H
