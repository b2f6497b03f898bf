// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERNAL_STOPWATCH_H
#define SHAPE_INTERPOLATION_INTERNAL_STOPWATCH_H

#include <chrono>

namespace Shape_interpolation {
namespace internal {

/// Wall-clock laps in milliseconds, for the stage times of the timings structures.
class Stopwatch
{
public:
  Stopwatch() : m_start(std::chrono::steady_clock::now()) {}
  /// Milliseconds since construction or the last call, and restarts.
  double lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - m_start).count();
    m_start = now;
    return ms;
  }

private:
  std::chrono::steady_clock::time_point m_start;
};

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTERNAL_STOPWATCH_H
