// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_PLY_ASCII_BODY_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_PLY_ASCII_BODY_H

/// \file Ply_ascii_body.h
/// The body of an ASCII PLY file: one record a line, blank lines skipped, every value a
/// token of its property's type and range.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/internal/Number_tokens.h>
#include <Shape_interpolation/IO/internal/Ply_layout.h>
#include <Shape_interpolation/IO/internal/Ply_records.h>
#include <Shape_interpolation/IO/internal/Polygon_soup.h>
#include <Shape_interpolation/IO/internal/Text_scanner.h>

#include <cstdint>
#include <istream>
#include <string>
#include <string_view>
#include <utility>

namespace Shape_interpolation {
namespace internal {

/// The smallest and the largest value of the integer PLY type `type`.
inline std::pair<long long, long long> ply_integer_range(Ply_type type)
{
  const long long low = type == Ply_type::int8    ? -128
                        : type == Ply_type::int16 ? -32768
                        : type == Ply_type::int32 ? -2147483648LL
                                                  : 0;
  const long long high = type == Ply_type::int8     ? 127
                         : type == Ply_type::uint8  ? 255
                         : type == Ply_type::int16  ? 32767
                         : type == Ply_type::uint16 ? 65535
                         : type == Ply_type::int32  ? 2147483647LL
                                                    : 4294967295LL;
  return {low, high};
}

/// The next value of `tokens`, an ASCII PLY scalar of `type` on the line last read from `lines`.
/// \throws Invalid_input with the line if there is none, or it is not a number of `type`
///         (a real of its precision, or an integer in its range).
inline Ply_value ply_ascii_value(Tokens& tokens, Ply_type type, const Text_lines& lines)
{
  std::string_view token;
  if(!tokens.next(token))
    throw Invalid_input(lines.where() + "fewer values than the element's properties");
  const char* const problem = " is not a value of the property's type";
  Ply_value v;
  if(!ply_is_integer(type))
  {
    float f = 0;
    const bool ok = type == Ply_type::float32 ? parse_real(token, f) : parse_real(token, v.real);
    if(!ok)
      throw Invalid_input(lines.where() + quote_token(token) + problem + " (a real number)");
    if(type == Ply_type::float32)
      v.real = f;
    return v;
  }
  const auto [low, high] = ply_integer_range(type);
  if(!parse_integer(token, v.integer) || v.integer < low || v.integer > high)
    throw Invalid_input(lines.where() + quote_token(token) + problem + " (an integer in [" + std::to_string(low) +
                        ", " + std::to_string(high) + "])");
  v.real = static_cast<double>(v.integer);
  return v;
}

/// The reader of the ASCII body of a PLY file for `read_ply_records()`, a record a line.
class Ply_ascii_body
{
public:
  /// The body of `size` bytes of the PLY file `name` from `in`, after `header_lines` lines.
  Ply_ascii_body(std::istream& in, std::uintmax_t size, const std::string& name, std::size_t header_lines)
    : m_lines(in, size, name, header_lines), m_name(name)
  {
  }

  /// Reads the next line that is not blank, record `r` of `element`.
  /// \throws Invalid_input naming the file, the element and the record if the file ends.
  void begin_record(const Ply_element& element, std::uintmax_t r)
  {
    do
      if(!m_lines.next(m_line))
        throw Invalid_input(ply_truncated(m_name, element, r));
    while(Tokens(m_line).count() == 0);
    m_tokens = Tokens(m_line);
  }

  /// The next scalar of the record, of `type` (`ply_ascii_value()`).
  Ply_value scalar(Ply_type type, const Ply_element&, std::uintmax_t)
  {
    return ply_ascii_value(m_tokens, type, m_lines);
  }

  /// Reads the next list of the record, face `r`'s vertex indices into `record` if `is_face`.
  /// \throws Invalid_input with the line on a negative count, a face of fewer than 3
  ///         vertices, a negative index or as `ply_ascii_value()`.
  void list(const Ply_property& property, bool is_face, const Ply_element&, std::uintmax_t r, Ply_record& record)
  {
    const long long n = ply_ascii_value(m_tokens, property.count_type, m_lines).integer;
    if(n < 0)
      throw Invalid_input(m_lines.where() + "a negative list count");
    if(is_face && n < 3)
      throw_short_face(m_name, r, static_cast<std::uintmax_t>(n), m_lines.line_number());
    for(long long i = 0; i < n; ++i)
    {
      const Ply_value v = ply_ascii_value(m_tokens, property.type, m_lines);
      if(is_face)
        record.add_vertex_index(v, m_name, r);
    }
  }

  /// \throws Invalid_input with the line if a token follows the record's properties.
  void end_record()
  {
    std::string_view token;
    if(m_tokens.next(token))
      throw Invalid_input(m_lines.where() + quote_token(token) + " after the element's properties");
  }

  /// \throws Invalid_input with the line if anything but blank lines follows the last record.
  void end_body()
  {
    while(m_lines.next(m_line))
      if(Tokens(m_line).count() > 0)
        throw Invalid_input(m_lines.where() + "content after the last element");
  }

private:
  Text_lines m_lines;
  const std::string& m_name;
  std::string_view m_line;
  Tokens m_tokens{std::string_view()};
};

/// Reads the ASCII body of the PLY file `name` of `header`, `body` bytes, into `soup`.
/// \throws Invalid_input as `Ply_ascii_body`, or on non-text bytes or too long a line.
inline void read_ply_ascii_body(std::istream& in, std::uintmax_t body, const std::string& name,
                                const Ply_header& header, Polygon_soup& soup)
{
  Ply_ascii_body reader(in, body, name, header.lines);
  read_ply_records(header, reader, soup);
  reader.end_body();
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_PLY_ASCII_BODY_H
