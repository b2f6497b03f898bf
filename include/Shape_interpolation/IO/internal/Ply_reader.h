// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_PLY_READER_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_PLY_READER_H

/// \file Ply_reader.h
/// The PLY reader of read_pose(): the header (Ply_header_reader.h), its counts checked
/// against the bytes after it (Ply_layout.h), then the ASCII or binary body.

#include <Shape_interpolation/IO/internal/Ply_ascii_body.h>
#include <Shape_interpolation/IO/internal/Ply_binary_body.h>
#include <Shape_interpolation/IO/internal/Ply_header_reader.h>
#include <Shape_interpolation/IO/internal/Ply_layout.h>
#include <Shape_interpolation/IO/internal/Polygon_soup.h>

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>

namespace Shape_interpolation {
namespace internal {

/// Reads a PLY file (`ascii`, `binary_little_endian` or `binary_big_endian`, version 1.0):
/// element `vertex` with scalar properties `x`, `y`, `z`, element `face` with an integer
/// list `vertex_indices` or `vertex_index` of 3 vertices or more; other properties and elements are
/// skipped. ASCII records are one per line. A UTF-8 byte-order mark before `ply` is skipped.
/// \throws Invalid_input naming `name` if the header is malformed, longer than
///         `max_ply_header_lines` lines or has a line longer than `max_ply_header_line`, if an
///         element or a list announces more than the bytes left can hold, on a face of fewer
///         than 3 vertices, a negative vertex index, a value that is not of its property's
///         type, a truncated body or data after the last element.
inline void read_ply(std::istream& in, std::uintmax_t size, const std::string& name, Polygon_soup& soup)
{
  soup = Polygon_soup();
  const Ply_header header = read_ply_header(in, size, name);
  const std::uintmax_t body = size - header.bytes;
  check_ply_counts(header, body, name);
  soup.points.reserve(header.vertex >= 0 ? static_cast<std::size_t>(header.elements[header.vertex].count) : 0);
  soup.polygons.reserve(header.face >= 0 ? static_cast<std::size_t>(header.elements[header.face].count) : 0);
  if(header.encoding == Ply_encoding::ascii)
    read_ply_ascii_body(in, body, name, header, soup);
  else
    read_ply_binary_body(in, size, name, header, soup);
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_PLY_READER_H
