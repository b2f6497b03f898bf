// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_OFF_READER_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_OFF_READER_H

/// \file Off_reader.h
/// The OFF reader of read_pose(): ASCII `[ST][C][N]OFF`, its counts checked against the
/// bytes left before anything is allocated for them.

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

/// The prefixes of an OFF header keyword.
struct Off_keyword
{
  bool texture = false, colour = false, normal = false;
};

/// The prefixes of the OFF header keyword `keyword` (`[ST][C][N]OFF`).
/// \throws Invalid_input starting with `where` if it is another.
inline Off_keyword off_keyword(std::string_view keyword, const std::string& where)
{
  const std::size_t off = keyword.size() >= 3 ? keyword.size() - 3 : 0;
  if(keyword.size() < 3 || keyword.substr(off) != "OFF")
    throw Invalid_input(where + "not an OFF file (the header is " + quote_token(keyword) + ")");
  std::string_view prefix = keyword.substr(0, off);
  auto take = [&](std::string_view p) {
    const bool present = prefix.substr(0, p.size()) == p;
    if(present)
      prefix.remove_prefix(p.size());
    return present;
  };
  Off_keyword result;
  result.texture = take("ST");
  result.colour = take("C");
  result.normal = take("N");
  if(take("4") || take("n"))
    throw Invalid_input(where + quote_token(keyword) + ": only 3-dimensional OFF is supported");
  if(!prefix.empty())
    throw Invalid_input(where + "not an OFF file (the header is " + quote_token(keyword) + ")");
  return result;
}

/// An OFF header as read: its keyword and the vertex and face counts.
struct Off_header
{
  std::string keyword;
  Off_keyword kind;
  std::uintmax_t vertices = 0, faces = 0;

  /// The numbers of a vertex line, its colour's alpha aside: the position, then the normal,
  /// the colour and the texture coordinates its keyword announces.
  std::size_t numbers_per_vertex() const
  {
    return 3 + (kind.normal ? 3 : 0) + (kind.colour ? 3 : 0) + (kind.texture ? 2 : 0);
  }
};

/// Reads the vertex, face and edge counts, the rest of the keyword's line in `tokens` or
/// else the next content line, into `header`.
/// \throws Invalid_input naming `name` (and the line) if they are missing, not 3 or not counts.
inline void read_off_counts(Text_lines& lines, Tokens& tokens, const std::string& name, Off_header& header)
{
  std::string_view token;
  if(tokens.count() == 0 && !next_content_line(lines, tokens))
    throw Invalid_input(name + ": no vertex and face counts after the header");
  std::uintmax_t edges = 0;
  if(tokens.count() != 3)
    throw Invalid_input(lines.where() + "expected the vertex, face and edge counts");
  for(std::uintmax_t* count : {&header.vertices, &header.faces, &edges})
    if(!tokens.next(token) || !parse_integer(token, *count))
      throw Invalid_input(lines.where() + quote_token(token) + " is not a count");
}

/// Reads the header of an OFF file: its keyword (`off_keyword()`) and its counts
/// (`read_off_counts()`), which must fit the bytes left: every number takes a byte and a
/// separator, a vertex 2 * `numbers_per_vertex()` bytes at the least, a face 8; the last
/// separator may be missing.
/// \throws Invalid_input naming `name` (and the line) on an empty file, a binary OFF, as
///         `off_keyword()` or `read_off_counts()`, or if the counts announce too much.
inline Off_header read_off_header(Text_lines& lines, const std::string& name)
{
  Tokens tokens{std::string_view()};
  if(!next_content_line(lines, tokens))
    throw Invalid_input(name + ": the file is empty");
  std::string_view keyword, token;
  tokens.next(keyword);
  Off_header header;
  header.keyword = std::string(keyword);
  header.kind = off_keyword(keyword, lines.where());
  Tokens counts = tokens;
  if(counts.next(token) && token == "BINARY")
    throw Invalid_input(lines.where() + "binary OFF is not supported");
  read_off_counts(lines, tokens, name, header);
  const std::uintmax_t nv = header.vertices, nf = header.faces;
  const std::size_t numbers_per_vertex = header.numbers_per_vertex();
  const std::uintmax_t left = lines.bytes_left() + 1;
  if(nv > left / (2 * numbers_per_vertex) || nf > (left - nv * 2 * numbers_per_vertex) / 8)
    throw Invalid_input(lines.where() + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                        " faces announced, more than the " + std::to_string(left - 1) + " bytes after the counts hold");
  return header;
}

/// Reads the vertex line of `tokens`, the line last read from `lines`, of an OFF file of
/// `header` and appends its position to `soup`; the other numbers are checked and dropped.
/// \throws Invalid_input with the line if it has other than `numbers_per_vertex()` numbers
///         (or one more, an alpha, with a colour) or a token that is not a number.
inline void read_off_vertex(Tokens& tokens, const Text_lines& lines, const Off_header& header, Polygon_soup& soup)
{
  const std::size_t numbers_per_vertex = header.numbers_per_vertex();
  const bool colour = header.kind.colour;
  const std::size_t n = tokens.count();
  if(n != numbers_per_vertex && !(colour && n == numbers_per_vertex + 1))
    throw Invalid_input(lines.where() + "a vertex of " + quote_token(header.keyword) + " has " +
                        std::to_string(numbers_per_vertex) +
                        (colour ? " or " + std::to_string(numbers_per_vertex + 1) : "") + " numbers, not " +
                        std::to_string(n));
  std::array<double, 3> p;
  double unused = 0;
  std::string_view token;
  for(std::size_t k = 0; k < n; ++k)
    if(!tokens.next(token) || !parse_real(token, k < 3 ? p[k] : unused))
      throw Invalid_input(lines.where() + quote_token(token) + " is not a number");
  soup.points.push_back(p);
}

/// Reads face `f` (from 0) of an OFF file, `n i1 ... in` and an optional colour of up to 4
/// numbers, the line of `tokens` last read from `lines`, and appends it to `soup`.
/// \throws Invalid_input naming `name` (and the line) on a face of fewer than 3 vertices,
///         fewer indices than announced, a token that is not an index or not a number, or a
///         colour of more than 4 numbers.
inline void read_off_face(Tokens& tokens, const Text_lines& lines, const std::string& name, std::uintmax_t f,
                          Polygon_soup& soup)
{
  std::string_view token;
  std::uintmax_t k = 0;
  if(!tokens.next(token) || !parse_integer(token, k))
    throw Invalid_input(lines.where() + quote_token(token) + " is not a vertex count");
  if(k < 3)
    throw_short_face(name, f, k, lines.line_number());
  if(k > tokens.count())
    throw Invalid_input(lines.where() + "a face of " + std::to_string(k) + " vertices has " + std::to_string(k) +
                        " vertex indices, not " + std::to_string(tokens.count()) + " numbers");
  std::vector<std::size_t> face(static_cast<std::size_t>(k));
  for(std::size_t& i : face)
  {
    tokens.next(token);
    if(!parse_integer(token, i))
      throw Invalid_input(lines.where() + quote_token(token) + " is not a vertex index");
  }
  const std::size_t n = tokens.count();
  if(n > 4)
    throw Invalid_input(lines.where() + "a face is followed by a colour of at most 4 numbers, not " +
                        std::to_string(n));
  double unused = 0;
  while(tokens.next(token))
    if(!parse_real(token, unused))
      throw Invalid_input(lines.where() + quote_token(token) + " is not a number");
  soup.polygons.push_back(std::move(face));
}

/// Reads an ASCII OFF file: the header keyword `OFF` with the prefixes `ST` (texture
/// coordinates), `C` (a colour of 3 or 4 numbers) and `N` (a normal), in this order; the
/// counts (vertices, faces, edges) on the keyword's line or the next; then one vertex or face
/// per line, a face `n i1 ... in` (n >= 3) optionally followed by a colour of up to 4 numbers; `#`
/// comments and blank lines anywhere; a UTF-8 byte-order mark at the start of the file is
/// skipped.
/// \throws Invalid_input naming `name` (and the line) if the counts announce more than the
///         rest of the file can hold, on a face of fewer than 3 vertices, a line with other
///         than the expected numbers, content after the last face, binary OFF, 4OFF and nOFF,
///         or non-text bytes.
inline void read_off(std::istream& in, std::uintmax_t size, const std::string& name, Polygon_soup& soup)
{
  soup = Polygon_soup();
  Text_lines lines(in, size, name);
  const Off_header header = read_off_header(lines, name);
  soup.points.reserve(static_cast<std::size_t>(header.vertices));
  soup.polygons.reserve(static_cast<std::size_t>(header.faces));
  Tokens tokens{std::string_view()};
  for(std::uintmax_t v = 0; v < header.vertices; ++v)
  {
    if(!next_content_line(lines, tokens))
      throw Invalid_input(name + ": the file ends after " + std::to_string(v) + " of " +
                          std::to_string(header.vertices) + " vertices");
    read_off_vertex(tokens, lines, header, soup);
  }
  for(std::uintmax_t f = 0; f < header.faces; ++f)
  {
    if(!next_content_line(lines, tokens))
      throw Invalid_input(name + ": the file ends after " + std::to_string(f) + " of " + std::to_string(header.faces) +
                          " faces");
    read_off_face(tokens, lines, name, f, soup);
  }
  if(next_content_line(lines, tokens))
    throw Invalid_input(lines.where() + "content after the last face");
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_OFF_READER_H
