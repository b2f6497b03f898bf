// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_PLY_HEADER_READER_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_PLY_HEADER_READER_H

/// \file Ply_header_reader.h
/// The header of a PLY file read into a `Ply_header`: its lines read one byte at a time, at
/// most `max_ply_header_lines` of at most `max_ply_header_line` bytes, its format, elements
/// and properties, and the roles of the vertex and face properties.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/internal/Number_tokens.h>
#include <Shape_interpolation/IO/internal/Ply_layout.h>
#include <Shape_interpolation/IO/internal/Text_scanner.h>

#include <cstddef>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// The longest line of a PLY header and the most lines it may have.
constexpr std::size_t max_ply_header_line = 4096;
constexpr std::size_t max_ply_header_lines = 1000;

/// Reads the next line of the PLY header `header` from `in` (of `size` bytes in all) into
/// `line`, without its end, and counts it and its bytes.
inline void next_ply_header_line(std::istream& in, std::uintmax_t size, const std::string& name, Ply_header& header,
                                 std::string& line)
{
  line.clear();
  if(++header.lines > max_ply_header_lines)
    throw Invalid_input(name + ": the PLY header has more than " + std::to_string(max_ply_header_lines) + " lines");
  while(true)
  {
    const int c = header.bytes < size ? in.get() : std::char_traits<char>::eof();
    if(c == std::char_traits<char>::eof())
      throw Invalid_input(name + (header.lines == 1 && line.empty() ? ": the file is empty"
                                                                   : ": the PLY header has no end_header line"));
    ++header.bytes;
    if(c == '\n')
      break;
    if(!is_text_byte(static_cast<unsigned char>(c)))
      throw Invalid_input(header.lines == 1 ? name + ": not a PLY file"
                                            : header.where(name) + "not a text header line");
    if(line.size() == max_ply_header_line)
      throw Invalid_input(header.where(name) + "longer than " + std::to_string(max_ply_header_line) + " bytes");
    line.push_back(static_cast<char>(c));
  }
  if(!line.empty() && line.back() == '\r')
    line.pop_back();
}

/// Adds the element of the header line `element NAME COUNT` (`words` after the keyword).
inline void add_ply_element(const std::vector<std::string_view>& words, const std::string& where,
                            std::vector<Ply_element>& elements)
{
  Ply_element element;
  element.name = words[0];
  if(!parse_integer(words[1], element.count))
    throw Invalid_input(where + quote_token(words[1]) + " is not an element count");
  for(const Ply_element& e : elements)
    if(e.name == element.name)
      throw Invalid_input(where + "a second element " + quote_token(element.name));
  elements.push_back(std::move(element));
}

/// Adds to `element` the property of the header line `property TYPE NAME` or
/// `property list COUNT_TYPE TYPE NAME` (`words` after the keyword).
inline void add_ply_property(const std::vector<std::string_view>& words, const std::string& where,
                             Ply_element& element)
{
  Ply_property property;
  property.list = words.size() == 4;
  const std::optional<Ply_type> type = ply_type(words[words.size() - 2]);
  const std::optional<Ply_type> count_type = property.list ? ply_type(words[1]) : type;
  if(!type || !count_type)
    throw Invalid_input(where + "unknown PLY type " + quote_token(type ? words[1] : words[words.size() - 2]));
  if(property.list && !ply_is_integer(*count_type))
    throw Invalid_input(where + "a list count of type " + quote_token(words[1]) + ", not an integer type");
  property.type = *type;
  property.count_type = *count_type;
  property.name = words.back();
  for(const Ply_property& p : element.properties)
    if(p.name == property.name)
      throw Invalid_input(where + "a second property " + quote_token(property.name));
  element.properties.push_back(std::move(property));
}

/// The role of the property `p` of `element`: 0, 1, 2 for the scalar `x`, `y`, `z` of
/// `vertex`, 3 for the list `vertex_indices` or `vertex_index` of `face`, -1 for the others.
/// \throws Invalid_input naming `name` if the face vertex indices are of a real type.
inline int ply_property_role(const Ply_element& element, const Ply_property& p, const std::string& name)
{
  if(element.name == "vertex" && !p.list && (p.name == "x" || p.name == "y" || p.name == "z"))
    return p.name[0] - 'x';
  if(element.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index"))
  {
    if(!ply_is_integer(p.type))
      throw Invalid_input(name + ": the face vertex indices are of a real type");
    return 3;
  }
  return -1;
}

/// Sets the roles of the properties of `header` (`ply_property_role()`) and its vertex and
/// face elements.
/// \throws Invalid_input naming `name` if the vertices lack a coordinate, the faces their
///         vertex indices, or the faces have both index lists.
inline void assign_ply_roles(Ply_header& header, const std::string& name)
{
  header.roles.assign(header.elements.size(), std::vector<int>());
  for(std::size_t e = 0; e < header.elements.size(); ++e)
  {
    const Ply_element& element = header.elements[e];
    int found[4] = {0, 0, 0, 0};
    for(const Ply_property& p : element.properties)
    {
      const int role = ply_property_role(element, p, name);
      if(role >= 0 && found[role]++)
        throw Invalid_input(name + ": the faces have both vertex_indices and vertex_index");
      header.roles[e].push_back(role);
    }
    if(element.name == "vertex")
    {
      if(!found[0] || !found[1] || !found[2])
        throw Invalid_input(name + ": the PLY vertices have no x, y and z scalar properties");
      header.vertex = static_cast<int>(e);
    }
    if(element.name == "face")
    {
      if(!found[3])
        throw Invalid_input(name + ": the PLY faces have no vertex_indices list");
      header.face = static_cast<int>(e);
    }
  }
}

/// The encoding of the header line `format WORD 1.0`.
/// \throws Invalid_input starting with `where` if `word` is no PLY format.
inline Ply_encoding ply_encoding(std::string_view word, const std::string& where)
{
  if(word == "ascii")
    return Ply_encoding::ascii;
  if(word == "binary_little_endian")
    return Ply_encoding::little_endian;
  if(word == "binary_big_endian")
    return Ply_encoding::big_endian;
  throw Invalid_input(where + "unknown PLY format " + quote_token(word));
}

/// Takes the header line `line` of the PLY file `name` into `header` and `encoding` (set by
/// the `format` line, which comes before the elements): a comment, `obj_info`, `format`,
/// `element` or `property`; false if it is `end_header`.
/// \throws Invalid_input with the line if it is blank or another line.
inline bool read_ply_header_line(const std::string& line, const std::string& name, Ply_header& header,
                                 std::optional<Ply_encoding>& encoding)
{
  Tokens tokens(line);
  std::string_view keyword;
  if(!tokens.next(keyword))
    throw Invalid_input(header.where(name) + "blank header line");
  std::vector<std::string_view> words;
  for(std::string_view word; tokens.next(word);)
    words.push_back(word);
  if(keyword == "comment" || keyword == "obj_info")
    return true;
  if(keyword == "end_header" && words.empty())
    return false;
  if(keyword == "format" && !encoding && words.size() == 2 && words[1] == "1.0")
    encoding = ply_encoding(words[0], header.where(name));
  else if(keyword == "element" && encoding && words.size() == 2)
    add_ply_element(words, header.where(name), header.elements);
  else if(keyword == "property" && !header.elements.empty() &&
          (words.size() == 2 || (words.size() == 4 && words[0] == "list")))
    add_ply_property(words, header.where(name), header.elements.back());
  else
    throw Invalid_input(header.where(name) + "not a PLY header line (" + quote_token(line) + ")");
  return true;
}

/// Skips a UTF-8 byte-order mark at the start of `in` (of `size` bytes), counting its bytes
/// in `header`.
/// \throws Invalid_input naming `name` if the file starts with its first byte only.
inline void skip_ply_byte_order_mark(std::istream& in, std::uintmax_t size, const std::string& name,
                                     Ply_header& header)
{
  if(size < utf8_byte_order_mark.size() || in.peek() != static_cast<unsigned char>(utf8_byte_order_mark[0]))
    return;
  char mark[3];
  in.read(mark, 3);
  if(std::string_view(mark, static_cast<std::size_t>(in.gcount())) != utf8_byte_order_mark)
    throw Invalid_input(name + ": not a PLY file (the first line is not 'ply')");
  header.bytes = utf8_byte_order_mark.size();
}

/// Reads the header of a PLY file of `size` bytes from `in` (a UTF-8 byte-order mark before
/// `ply` skipped), its lines up to `end_header`, and assigns the roles of its properties.
/// \throws Invalid_input naming `name` if the first line is not `ply`, a line is malformed,
///         there is no `format` line or as `assign_ply_roles()`.
inline Ply_header read_ply_header(std::istream& in, std::uintmax_t size, const std::string& name)
{
  Ply_header header;
  skip_ply_byte_order_mark(in, size, name, header);
  std::string line;
  next_ply_header_line(in, size, name, header, line);
  if(line != "ply")
    throw Invalid_input(name + ": not a PLY file (the first line is not 'ply')");
  std::optional<Ply_encoding> encoding;
  do
    next_ply_header_line(in, size, name, header, line);
  while(read_ply_header_line(line, name, header, encoding));
  if(!encoding)
    throw Invalid_input(name + ": the PLY header has no format line");
  header.encoding = *encoding;
  assign_ply_roles(header, name);
  return header;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_PLY_HEADER_READER_H
