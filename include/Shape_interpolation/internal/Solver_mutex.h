// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERNAL_SOLVER_MUTEX_H
#define SHAPE_INTERPOLATION_INTERNAL_SOLVER_MUTEX_H

#include <mutex>

namespace Shape_interpolation {
namespace internal {

/// The one mutex of the process behind which the sparse solvers not known to be reentrant
/// take turns: CHOLMOD's factorizations and solves (in `Gauss_newton_refinement` and as the
/// blending's `Cholmod_solver_traits`) call a BLAS that need not be thread-safe (OpenBLAS's
/// serial build is not), and a user's solver traits may do anything. One mutex for all of
/// them, so that two of them never reach the BLAS at once.
inline std::mutex& non_reentrant_solver_mutex()
{
  static std::mutex mutex;
  return mutex;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTERNAL_SOLVER_MUTEX_H
