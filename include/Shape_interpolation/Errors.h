// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_ERRORS_H
#define SHAPE_INTERPOLATION_ERRORS_H

/// \file Errors.h
/// The exceptions thrown by Shape_interpolation.

#include <charconv>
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

/// `x` as messages print every number: the shortest text that reads back as exactly `x`
/// ("10000001", "1e-07", "0.1", "inf", "nan"), never rounded to fewer digits.
inline std::string exact_number(double x)
{
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

/// The two lower-case hex digits of `byte` ("ef").
inline std::string hex_digits(unsigned char byte)
{
  static const char digits[] = "0123456789abcdef";
  return {digits[byte >> 4], digits[byte & 15]};
}

/// A token as messages quote it, in single quotes: at most 40 bytes, longer ones cut, and
/// every byte that is not printable ASCII (a control character, a byte of a UTF-8
/// byte-order mark or any other byte from 0x80 on) written as its hex code, "\\xef".
inline std::string quote_token(std::string_view token)
{
  const std::string_view shown = token.size() <= 40 ? token : token.substr(0, 37);
  std::string quoted = "'";
  for(const char c : shown)
  {
    const unsigned char byte = static_cast<unsigned char>(c);
    if(byte >= 0x20 && byte < 0x7f)
      quoted.push_back(c);
    else
      quoted += "\\x" + hex_digits(byte);
  }
  return quoted + (shown.size() < token.size() ? "...'" : "'");
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_ERRORS_H
