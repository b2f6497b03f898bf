// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_PLY_LAYOUT_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_PLY_LAYOUT_H

/// \file Ply_layout.h
/// The layout of a PLY file as its header describes it: the scalar types, the elements and
/// their properties, the roles the reader gives the properties, and the check that the
/// elements announced fit the bytes after the header.

#include <Shape_interpolation/Errors.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// The scalar types of PLY.
enum class Ply_type
{
  int8,
  uint8,
  int16,
  uint16,
  int32,
  uint32,
  float32,
  float64
};

/// The type named `name` in a PLY header (`char`, `int8`, `uchar`, `uint8`, ... `double`,
/// `float64`), none if it is no type.
inline std::optional<Ply_type> ply_type(std::string_view name)
{
  const std::pair<const char*, Ply_type> names[] = {
    {"char", Ply_type::int8},      {"int8", Ply_type::int8},       {"uchar", Ply_type::uint8},
    {"uint8", Ply_type::uint8},    {"short", Ply_type::int16},     {"int16", Ply_type::int16},
    {"ushort", Ply_type::uint16},  {"uint16", Ply_type::uint16},   {"int", Ply_type::int32},
    {"int32", Ply_type::int32},    {"uint", Ply_type::uint32},     {"uint32", Ply_type::uint32},
    {"float", Ply_type::float32},  {"float32", Ply_type::float32}, {"double", Ply_type::float64},
    {"float64", Ply_type::float64}};
  for(const auto& [n, type] : names)
    if(name == n)
      return type;
  return std::nullopt;
}

/// The bytes a value of `type` takes in a binary body.
inline std::size_t ply_size(Ply_type type)
{
  switch(type)
  {
  case Ply_type::int8:
  case Ply_type::uint8: return 1;
  case Ply_type::int16:
  case Ply_type::uint16: return 2;
  case Ply_type::float64: return 8;
  default: return 4;
  }
}

/// Whether `type` is an integer type.
inline bool ply_is_integer(Ply_type type)
{
  return type != Ply_type::float32 && type != Ply_type::float64;
}

/// A property of a PLY element; `list` ones have a count of type `count_type` first.
struct Ply_property
{
  std::string name;
  bool list = false;
  Ply_type count_type = Ply_type::uint8;
  Ply_type type = Ply_type::float32;
};

/// An element of a PLY header: its name, its number of records and their properties.
struct Ply_element
{
  std::string name;
  std::uintmax_t count = 0;
  std::vector<Ply_property> properties;
};

/// A PLY scalar: exact as a double (every PLY type is), and as an integer if it is one.
struct Ply_value
{
  double real = 0;
  long long integer = 0;
};

/// The encodings of PLY bodies.
enum class Ply_encoding
{
  ascii,
  little_endian,
  big_endian
};

/// A PLY header as read: the encoding and the elements, the roles of their properties, and
/// the lines and bytes the header took.
struct Ply_header
{
  Ply_encoding encoding = Ply_encoding::ascii;
  std::vector<Ply_element> elements;
  /// Per element and property: 0, 1, 2 the coordinates, 3 the vertex indices, -1 skipped.
  std::vector<std::vector<int> > roles;
  /// The indices in `elements` of the vertex and face elements, -1 if there is none.
  int vertex = -1, face = -1;
  std::size_t lines = 0;
  std::uintmax_t bytes = 0;

  /// "name: line N: ", the start of a message about the header line last read.
  std::string where(const std::string& name) const { return name + ": line " + std::to_string(lines) + ": "; }
};

/// Checks that the elements of `header` fit the `body` bytes after it: every record takes
/// its scalars and list counts at the least, in text a byte and a separator each (the last
/// separator may be missing).
inline void check_ply_counts(const Ply_header& header, std::uintmax_t body, const std::string& name)
{
  const bool ascii = header.encoding == Ply_encoding::ascii;
  std::uintmax_t left = ascii ? body + 1 : body;
  for(const Ply_element& element : header.elements)
  {
    std::uintmax_t record = 0;
    for(const Ply_property& p : element.properties)
      record += ascii ? 2 : ply_size(p.list ? p.count_type : p.type);
    if(record > 0 && element.count > left / record)
      throw Invalid_input(name + ": " + std::to_string(element.count) + " elements " + quote_token(element.name) +
                          " announced, more than the " + std::to_string(body) + " bytes after the header hold");
    left -= element.count * record;
  }
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_PLY_LAYOUT_H
