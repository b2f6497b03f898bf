// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SHAPE_SPACE_INTERNAL_PROGRESS_REPORT_H
#define SHAPE_INTERPOLATION_SHAPE_SPACE_INTERNAL_PROGRESS_REPORT_H

// The share of a computation's work done, told to the callable of the named parameter
// `progress` as units of the work are done (by any thread of the computation).

#include <Shape_interpolation/Named_parameters.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <mutex>
#include <utility>

namespace Shape_interpolation {
namespace internal {

class Progress_report
{
public:
  /// No report: advance() does nothing.
  Progress_report() = default;
  /// Reports to `report` (none when empty).
  explicit Progress_report(std::function<void(double)> report) : m_report(std::move(report)) {}

  /// Whether there is a callable to tell.
  bool is_active() const { return static_cast<bool>(m_report); }

  /// The work has `units` units, none done yet.
  void begin(std::size_t units)
  {
    m_total = units;
    m_done = 0;
    m_told = false;
  }

  /// `units` more units are done: the callable is told the share done when it changed, one
  /// call at a time, each share larger than the one before.
  void advance(std::size_t units = 1)
  {
    update([&] { return m_done + units; });
  }

  /// At least `units` units are done: as advance(), by the units missing to them.
  void advance_to(std::size_t units)
  {
    update([&] { return (std::max)(m_done, units); });
  }

  /// Every unit is done: the callable is told 1, unless it was told already.
  void finish()
  {
    update([&] { return m_total; });
  }

private:
  // Sets the units done to done() (at most all) and tells the callable their share if it
  // changed (or was never told).
  template <class Done>
  void update(Done done)
  {
    if(!m_report)
      return;
    const std::lock_guard<std::mutex> lock(m_mutex);
    const std::size_t now = (std::min)(m_total, done());
    if(m_told && now == m_done)
      return;
    m_done = now;
    m_told = true;
    m_report(m_total == 0 ? 1. : static_cast<double>(m_done) / static_cast<double>(m_total));
  }

  std::function<void(double)> m_report;
  std::mutex m_mutex;
  std::size_t m_total = 0;
  std::size_t m_done = 0;
  bool m_told = false; // whether the share of m_done was told
};

/// The report of the named parameter `progress` of `np` (none when it is not given).
template <class NamedParameters>
Progress_report progress_report_of(const NamedParameters& np)
{
  if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, internal_np::progress_t>::value)
    return Progress_report();
  else
    return Progress_report(std::function<void(double)>(CGAL::parameters::get_parameter(np, internal_np::progress)));
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SHAPE_SPACE_INTERNAL_PROGRESS_REPORT_H
