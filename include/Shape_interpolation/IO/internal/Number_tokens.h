// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_NUMBER_TOKENS_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_NUMBER_TOKENS_H

/// \file Number_tokens.h
/// The numbers of the text mesh files: a token parsed as a whole as a real number or an
/// integer (`std::from_chars`), reals beyond the range of their type as an infinity or a zero.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstddef>
#include <limits>
#include <string_view>
#include <system_error>

namespace Shape_interpolation {
namespace internal {

/// Whether a decimal number out of the range of `double` (as std::from_chars matched it:
/// [-]digits[.digits][e[+-]digits]) is too large rather than too small.
inline bool overflows(std::string_view token)
{
  std::size_t i = token[0] == '-' ? 1 : 0;
  long long exponent = -1; // of the first non-zero digit
  bool nonzero = false;
  for(; i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])); ++i)
    if(nonzero || token[i] != '0')
    {
      nonzero = true;
      ++exponent;
    }
  if(i < token.size() && token[i] == '.')
    for(++i; i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])); ++i)
      if(!nonzero)
      {
        nonzero = token[i] != '0';
        --exponent;
      }
  long long e = 0;
  bool negative = false;
  if(i < token.size() && (token[i] == 'e' || token[i] == 'E'))
  {
    ++i;
    if(i < token.size() && (token[i] == '+' || token[i] == '-'))
      negative = token[i++] == '-';
    for(; i < token.size(); ++i)
      e = std::min<long long>(e * 10 + (token[i] - '0'), 1000000000);
  }
  return exponent + 1 + (negative ? -e : e) > 0;
}

/// Parses all of `token` as a real number (an optional '+', "nan" and "inf" accepted,
/// values beyond the range of `Real` as an infinity or a zero); false if it is not one.
template <class Real>
bool parse_real(std::string_view token, Real& value)
{
  if(token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  const char* last = token.data() + token.size();
  const std::from_chars_result r = std::from_chars(token.data(), last, value);
  if(r.ptr != last || token.empty())
    return false;
  if(r.ec == std::errc::result_out_of_range)
  {
    const Real magnitude = overflows(token) ? std::numeric_limits<Real>::infinity() : Real(0);
    value = token[0] == '-' ? -magnitude : magnitude;
    return true;
  }
  return r.ec == std::errc();
}

/// Parses all of `token` as an integer in the range of `Integer` (no '+'); false if it is not one.
template <class Integer>
bool parse_integer(std::string_view token, Integer& value)
{
  const char* last = token.data() + token.size();
  const std::from_chars_result r = std::from_chars(token.data(), last, value);
  return r.ec == std::errc() && r.ptr == last && !token.empty();
}

/// Whether all of `token` is a decimal integer ([-]digits) beyond the range of `long long`.
inline bool is_integer_out_of_range(std::string_view token)
{
  long long value = 0;
  const char* last = token.data() + token.size();
  const std::from_chars_result r = std::from_chars(token.data(), last, value);
  return r.ec == std::errc::result_out_of_range && r.ptr == last;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_NUMBER_TOKENS_H
