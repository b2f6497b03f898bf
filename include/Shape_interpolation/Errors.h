// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_ERRORS_H
#define SHAPE_INTERPOLATION_ERRORS_H

/// \file Errors.h
/// The exceptions thrown by Shape_interpolation.

#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// Thrown when the input violates a documented precondition: fewer than two poses,
/// poses with different combinatorics, a non-triangle face, an empty mesh, a non-finite
/// coordinate or one of magnitude above 1e50, a non-manifold or inconsistently oriented
/// edge, a mesh whose vertex indices are not 0, ..., n - 1 (a `CGAL::Surface_mesh` with
/// removed elements that were not collected), weights that do not match the poses, lie
/// outside [-1e7, 1e7] or do not sum to one, or an invalid parameter value.
/// These checks are made in release builds too.
class Invalid_input : public std::invalid_argument
{
public:
  /// Constructs the exception with a message describing the problem.
  explicit Invalid_input(const std::string& what) : std::invalid_argument(what) {}
};

/// \ingroup PkgShapeInterpolationRef
/// Thrown when a numerical step fails although the input was valid, for example when
/// a sparse factorization reports an error or a frame would not be finite. Never silently
/// ignored.
class Numerical_failure : public std::runtime_error
{
public:
  /// Constructs the exception with a message describing the failed step.
  explicit Numerical_failure(const std::string& what) : std::runtime_error(what) {}
};

namespace internal {

/// Throws `Invalid_input` ("`what` must be at least `minimum`, got `value`") unless
/// `value >= minimum`: the check of every count parameter.
inline void require_at_least(const char* what, long long value, long long minimum)
{
  if(value < minimum)
    throw Invalid_input(std::string(what) + " must be at least " + std::to_string(minimum) + ", got " +
                        std::to_string(value));
}

/// Throws `Invalid_input` ("`what` must be finite and non-negative") unless `value` is.
inline void require_finite_non_negative(const char* what, double value)
{
  if(!(value >= 0 && value < std::numeric_limits<double>::infinity()))
    throw Invalid_input(std::string(what) + " must be finite and non-negative");
}

/// A token as messages quote it, in single quotes: at most 40 bytes, longer ones cut.
inline std::string quote_token(std::string_view token)
{
  return "'" + (token.size() <= 40 ? std::string(token) : std::string(token.substr(0, 37)) + "...") + "'";
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_ERRORS_H
