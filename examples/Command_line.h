// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Option parsing shared by the command-line programs of examples/: a usage error type and
// strict number parsing (the whole text must be a finite number).

#ifndef SHAPE_INTERPOLATION_EXAMPLES_COMMAND_LINE_H
#define SHAPE_INTERPOLATION_EXAMPLES_COMMAND_LINE_H

#include <cmath>
#include <stdexcept>
#include <string>

namespace command_line {

/// A bad option or option value: the programs print it with their usage and exit with 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// The value of `text`, which must be a finite number and nothing else.
/// \throws Usage_error naming `option` otherwise.
inline double parse_number(const std::string& option, const std::string& text)
{
  std::size_t used = 0;
  double v = 0;
  try
  {
    v = std::stod(text, &used);
  }
  catch(const std::exception&)
  {
    used = 0;
  }
  if(used != text.size() || text.empty() || !std::isfinite(v))
    throw Usage_error(option + " expects a finite number, got '" + text + "'");
  return v;
}

/// The value of `text`, which must be an integer in [lo, hi].
/// \throws Usage_error naming `option` otherwise.
inline long parse_integer(const std::string& option, const std::string& text, long lo, long hi)
{
  const double v = parse_number(option, text);
  if(v != std::floor(v) || v < lo || v > hi)
    throw Usage_error(option + " expects an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                      "], got '" + text + "'");
  return static_cast<long>(v);
}

} // namespace command_line

#endif // SHAPE_INTERPOLATION_EXAMPLES_COMMAND_LINE_H
