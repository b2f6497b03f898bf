// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_OBJ_READER_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_OBJ_READER_H

/// \file Obj_reader.h
/// The OBJ reader of read_pose(): `v` and `f` statements, the others of a polygon mesh
/// skipped, strict about every token.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/internal/Number_tokens.h>
#include <Shape_interpolation/IO/internal/Polygon_soup.h>
#include <Shape_interpolation/IO/internal/Text_scanner.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// Reads the rest of the `v x y z [w]` statement of `tokens`, on the line last read from
/// `lines`, and appends its point to `soup`.
/// \throws Invalid_input with the line if it has other than 3 or 4 numbers.
inline void read_obj_vertex(Tokens& tokens, const Text_lines& lines, Polygon_soup& soup)
{
  std::array<double, 3> p;
  double w = 1;
  std::string_view token;
  const std::size_t n = tokens.count();
  if(n != 3 && n != 4)
    throw Invalid_input(lines.where() + "a vertex has 3 coordinates and an optional weight, not " + std::to_string(n) +
                        " numbers");
  for(std::size_t k = 0; k < n; ++k)
    if(!tokens.next(token) || !parse_real(token, k < 3 ? p[k] : w))
      throw Invalid_input(lines.where() + quote_token(token) + " is not a number");
  soup.points.push_back(p);
}

/// Whether the parts of the OBJ vertex reference `token` (i, i/t, i/t/n or i//n) are well
/// formed, `parts` then its index, texture and normal parts (empty where absent).
inline bool split_obj_reference(std::string_view token, std::string_view (&parts)[3])
{
  const std::size_t slash = token.find('/');
  parts[0] = token.substr(0, slash);
  parts[1] = parts[2] = std::string_view();
  if(slash == std::string_view::npos)
    return true;
  const std::string_view rest = token.substr(slash + 1);
  const std::size_t second = rest.find('/');
  parts[1] = rest.substr(0, second);
  if(second == std::string_view::npos)
    return !parts[1].empty();
  parts[2] = rest.substr(second + 1);
  return parts[2].find('/') == std::string_view::npos && !parts[2].empty();
}

/// The vertex (from 0) of the OBJ vertex reference `token` on the line last read from
/// `lines`, `vertex_count` vertices read so far; a negative index counts back from the last.
/// \throws Invalid_input with the line if `token` is not a vertex reference, every part an
///         integer, or if its index is 0 or refers to no vertex read so far.
inline std::size_t obj_vertex_reference(std::string_view token, const Text_lines& lines, std::size_t vertex_count)
{
  std::string_view parts[3];
  const bool well_formed = split_obj_reference(token, parts);
  long long index = 0, unused = 0;
  const bool beyond_range = is_integer_out_of_range(parts[0]); // refers to no vertex either
  if(!well_formed || (!beyond_range && !parse_integer(parts[0], index)) ||
     (!parts[1].empty() && !parse_integer(parts[1], unused)) || (!parts[2].empty() && !parse_integer(parts[2], unused)))
    throw Invalid_input(lines.where() + quote_token(token) + " is not a vertex reference (i, i/t, i/t/n or i//n)");
  if(beyond_range || index == 0 || (index < 0 && static_cast<unsigned long long>(-(index + 1)) >= vertex_count))
    throw Invalid_input(lines.where() + "vertex index " + quote_token(parts[0]) + " refers to no vertex (" +
                        std::to_string(vertex_count) + " so far)");
  return index > 0 ? static_cast<std::size_t>(index - 1) : vertex_count - static_cast<std::size_t>(-(index + 1)) - 1;
}

/// Reads the rest of the `f` statement of `tokens`, on the line last read from `lines`, and
/// appends its face to `soup`.
/// \throws Invalid_input naming `name` on a face of fewer than 3 vertices, or as
///         `obj_vertex_reference()`.
inline void read_obj_face(Tokens& tokens, const Text_lines& lines, const std::string& name, Polygon_soup& soup)
{
  std::vector<std::size_t> face;
  std::string_view token;
  std::size_t n = 0;
  for(; tokens.next(token); ++n)
    face.push_back(obj_vertex_reference(token, lines, soup.points.size()));
  if(n < 3)
    throw_short_face(name, soup.polygons.size(), n, lines.line_number());
  soup.polygons.push_back(std::move(face));
}

/// Whether the OBJ statement `keyword` is one the reader skips: texture coordinates,
/// normals, parameter-space vertices, groups, objects, smoothing groups and materials.
inline bool is_skipped_obj_statement(std::string_view keyword)
{
  return keyword == "vt" || keyword == "vn" || keyword == "vp" || keyword == "g" || keyword == "o" || keyword == "s" ||
         keyword == "usemtl" || keyword == "mtllib";
}

/// Reads an OBJ file: `v x y z [w]` and `f` of three vertex references or more (`i`, `i/t`,
/// `i/t/n`, `i//n`; negative ones relative to the last vertex), skipping `vt`, `vn`, `vp`,
/// `g`, `o`, `s`, `usemtl`, `mtllib`, comments and blank lines.
/// A UTF-8 byte-order mark at the start of the file is skipped.
/// \throws Invalid_input naming `name` (and the line) on any other statement (its name
///         quoted with every byte that is not printable ASCII as its hex code, "\\xc2"), a
///         number token that is not all a number, a face of fewer than 3 vertices, an index 0,
///         beyond the vertices so far or before the first vertex (quoted as written), or
///         non-text bytes.
inline void read_obj(std::istream& in, std::uintmax_t size, const std::string& name, Polygon_soup& soup)
{
  soup = Polygon_soup();
  soup.first_index = 1;
  Text_lines lines(in, size, name);
  Tokens tokens{std::string_view()};
  std::string_view keyword;
  while(next_content_line(lines, tokens))
  {
    tokens.next(keyword);
    if(keyword == "v")
      read_obj_vertex(tokens, lines, soup);
    else if(keyword == "f")
      read_obj_face(tokens, lines, name, soup);
    else if(!is_skipped_obj_statement(keyword))
      throw Invalid_input(lines.where() + "unknown statement " + quote_token(keyword));
  }
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_OBJ_READER_H
