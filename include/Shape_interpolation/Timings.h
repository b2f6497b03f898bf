// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_TIMINGS_H
#define SHAPE_INTERPOLATION_TIMINGS_H

/// \file Timings.h
/// The stage times that `Multiscale_interpolation` reports for preprocessing and frames, and
/// `Stopwatch`, the wall clock that measures them.

#include <chrono>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// A wall clock that measures laps in milliseconds on `std::chrono::steady_clock` (monotonic,
/// unaffected by changes of the system time). The library fills `Preprocessing_timings`,
/// `Frame_timings` and `Path_timings` with it; programs can time their own stages the same
/// way. `lap()` changes the object: one stopwatch per thread.
///
/// \code
/// Shape_interpolation::Stopwatch clock;
/// const Shape_interpolation::Point_matrix frame = interpolation.interpolate({0.5, 0.5});
/// const double frame_ms = clock.lap(); // and the next lap starts
/// \endcode
class Stopwatch
{
public:
  /// Starts the first lap.
  Stopwatch() : m_start(std::chrono::steady_clock::now()) {}

  /// Milliseconds since construction or the previous call; starts the next lap.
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

/// \ingroup PkgShapeInterpolationRef
/// Wall-clock times of preprocessing, in milliseconds (paper Table 1).
struct Preprocessing_timings
{
  double splitting_ms = 0;   ///< hierarchy, leaf plans, correspondences
  double factorizing_ms = 0; ///< factorization of every node's blending system and the refinement's
};

/// \ingroup PkgShapeInterpolationRef
/// Wall-clock times of one frame, in milliseconds (paper Table 1).
struct Frame_timings
{
  double targets_and_leaves_ms = 0; ///< blending lengths and angles into the targets, building the leaves
  double registration_ms = 0;       ///< multi-registration at every inner node
  double blending_ms = 0;           ///< least-squares blending at every inner node, final placement
  double refinement_ms = 0;         ///< start safeguard and refinement
  double total_ms = 0;              ///< the whole frame
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_TIMINGS_H
