// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SOLVER_MUTEX_H
#define SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SOLVER_MUTEX_H

#include <mutex>

namespace Shape_interpolation {
namespace internal {

/// The mutex behind which the back-substitutions of blending solver traits not known to be
/// reentrant take turns (`Solver_is_reentrant`): `Cholmod_solver_traits` calls a BLAS that
/// need not be thread-safe (OpenBLAS's serial build is not), and a user's solver traits may
/// do anything. The library's own factorizations never take it.
inline std::mutex& non_reentrant_solver_mutex()
{
  static std::mutex mutex;
  return mutex;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SOLVER_MUTEX_H
