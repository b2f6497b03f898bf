// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_PLY_BINARY_BODY_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_PLY_BINARY_BODY_H

/// \file Ply_binary_body.h
/// The body of a binary PLY file, little or big endian: its values read one at a time,
/// every list's bytes checked against the bytes left before it is read.

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/internal/Ply_layout.h>
#include <Shape_interpolation/IO/internal/Ply_records.h>
#include <Shape_interpolation/IO/internal/Polygon_soup.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <istream>
#include <string>

namespace Shape_interpolation {
namespace internal {

/// The value of `type` whose bytes, as an unsigned integer of their size, are `bits`.
inline Ply_value ply_binary_value(Ply_type type, std::uint64_t bits)
{
  Ply_value v;
  switch(type)
  {
  case Ply_type::int8: v.integer = static_cast<std::int8_t>(bits); break;
  case Ply_type::int16: v.integer = static_cast<std::int16_t>(bits); break;
  case Ply_type::int32: v.integer = static_cast<std::int32_t>(bits); break;
  case Ply_type::float32:
  {
    const std::uint32_t b = static_cast<std::uint32_t>(bits);
    float f;
    std::memcpy(&f, &b, sizeof f);
    v.real = f;
    return v;
  }
  case Ply_type::float64: std::memcpy(&v.real, &bits, sizeof v.real); return v;
  default: v.integer = static_cast<long long>(bits);
  }
  v.real = static_cast<double>(v.integer);
  return v;
}

/// The reader of the binary body of a PLY file for `read_ply_records()`, a cancellation
/// checkpoint every 65536 records.
class Ply_binary_body
{
public:
  /// The body of the PLY file `name`, `size` bytes in all, `consumed` of them read.
  Ply_binary_body(std::istream& in, std::uintmax_t size, std::uintmax_t consumed, bool big_endian,
                  const std::string& name)
    : m_in(in), m_size(size), m_consumed(consumed), m_big_endian(big_endian), m_name(name)
  {
  }

  /// Before record `r`: a cancellation checkpoint every 65536 records.
  void begin_record(const Ply_element&, std::uintmax_t r)
  {
    if(r % 65536 == 0)
      throw_if_cancelled();
  }

  /// The next value, of `type`, in record `r` of `element`.
  /// \throws Invalid_input naming the file, the element and the record if the file ends.
  Ply_value scalar(Ply_type type, const Ply_element& element, std::uintmax_t r)
  {
    unsigned char bytes[8];
    const std::size_t n = ply_size(type);
    if(m_size - m_consumed < n || !m_in.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(n)))
      throw Invalid_input(ply_truncated(m_name, element, r));
    m_consumed += n;
    std::uint64_t bits = 0;
    for(std::size_t i = 0; i < n; ++i)
      bits |= std::uint64_t(bytes[m_big_endian ? i : n - 1 - i]) << (8 * (n - 1 - i));
    return ply_binary_value(type, bits);
  }

  /// Reads the next list of record `r` of `element`, its items into `record` as face `r`'s
  /// vertex indices if `is_face`, else skipped.
  /// \throws Invalid_input naming the file, the element and the record on a negative count,
  ///         a face of fewer than 3 vertices, more items than the bytes left hold, a negative
  ///         index or the end of the file.
  void list(const Ply_property& property, bool is_face, const Ply_element& element, std::uintmax_t r,
            Ply_record& record)
  {
    const long long n = scalar(property.count_type, element, r).integer;
    if(n < 0)
      throw Invalid_input(m_name + ": a negative list count in element " + quote_token(element.name) + " " +
                          std::to_string(r));
    if(is_face && n < 3)
      throw_short_face(m_name, r, static_cast<std::uintmax_t>(n), 0);
    const std::uintmax_t bytes = static_cast<std::uintmax_t>(n) * ply_size(property.type);
    if(bytes > left())
      throw Invalid_input(m_name + ": a list of " + std::to_string(n) + " items in element " +
                          quote_token(element.name) + " " + std::to_string(r) + ", more than the " +
                          std::to_string(left()) + " bytes left hold");
    if(!is_face)
    {
      m_in.ignore(static_cast<std::streamsize>(bytes));
      m_consumed += bytes;
      return;
    }
    for(long long i = 0; i < n; ++i)
      record.add_vertex_index(scalar(property.type, element, r), m_name, r);
  }

  /// After a record: nothing to check, its values have their sizes.
  void end_record() {}

  /// \throws Invalid_input naming the file if bytes follow the last record.
  void end_body()
  {
    if(left() > 0 && m_in.peek() != std::char_traits<char>::eof())
      throw Invalid_input(m_name + ": " + std::to_string(left()) + " bytes after the last element");
  }

private:
  /// The bytes not read yet.
  std::uintmax_t left() const { return m_size - m_consumed; }

  std::istream& m_in;
  std::uintmax_t m_size, m_consumed;
  bool m_big_endian;
  const std::string& m_name;
};

/// Reads the binary body of the PLY file `name` of `header` (`size` bytes in all, the
/// header's among them) into `soup`.
/// \throws Invalid_input as `Ply_binary_body`.
inline void read_ply_binary_body(std::istream& in, std::uintmax_t size, const std::string& name,
                                 const Ply_header& header, Polygon_soup& soup)
{
  Ply_binary_body reader(in, size, header.bytes, header.encoding == Ply_encoding::big_endian, name);
  read_ply_records(header, reader, soup);
  reader.end_body();
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_PLY_BINARY_BODY_H
