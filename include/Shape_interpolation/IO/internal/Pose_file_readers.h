// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_POSE_FILE_READERS_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_POSE_FILE_READERS_H

/// \file Pose_file_readers.h
/// The readers of read_pose(): OBJ, OFF (ASCII) and PLY (ASCII and binary) polygon meshes
/// from a stream of known size, strict and bounded. Every count a file announces is checked
/// against the bytes left before anything is allocated for it, so that what a reader holds
/// stays proportional to the size of its input; text is refused at the first byte that is
/// neither printable nor white space, and at the first line longer than `max_text_line`.
/// Every message starts with the name given for the input.

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// The points and triangles of a mesh, in the file's order, the vertex indices from 0.
struct Triangle_soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 3> > triangles;
  /// The number of the first vertex in messages: 1 for OBJ, 0 for OFF, PLY and arrays.
  std::size_t first_index = 0;
};

/// The points and faces (polygons of 3 vertices or more) of a mesh file, in the file's
/// order, the vertex indices from 0.
struct Polygon_soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::vector<std::size_t> > polygons;
  /// The number of the first vertex in the file's own numbering: 1 for OBJ, 0 for OFF and PLY.
  std::size_t first_index = 0;
};

/// The mesh file formats, chosen by the file's extension (`pose_file_format()`).
enum class Pose_file_format
{
  obj,
  off,
  ply
};

/// The longest line of an OBJ, OFF or ASCII PLY file, in bytes.
constexpr std::size_t max_text_line = std::size_t(1) << 20;
/// The longest line of a PLY header and the most lines it may have.
constexpr std::size_t max_ply_header_line = 4096;
constexpr std::size_t max_ply_header_lines = 1000;

/// The format of `path` by its extension (.obj, .off, .ply in any case), none if another.
inline std::optional<Pose_file_format> pose_file_format(const std::string& path)
{
  const std::size_t dot = path.find_last_of("./\\");
  if(dot == std::string::npos || path[dot] != '.')
    return std::nullopt;
  std::string extension = path.substr(dot + 1);
  for(char& c : extension)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if(extension == "obj")
    return Pose_file_format::obj;
  if(extension == "off")
    return Pose_file_format::off;
  if(extension == "ply")
    return Pose_file_format::ply;
  return std::nullopt;
}

inline bool is_blank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// Whether `c` may occur in a text file: printable, white space, or any byte of 0x80 and up
/// (UTF-8 in comments).
inline bool is_text_byte(unsigned char c)
{
  return (c >= 0x20 && c != 0x7f) || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/// The UTF-8 byte-order mark, which some editors write at the start of a text file.
constexpr std::string_view utf8_byte_order_mark = "\xef\xbb\xbf";

/// The lines of a text of `size` bytes read from a stream, their ends (\n or \r\n) removed.
/// Every chunk read is checked for non-text bytes before any of its lines is returned. A
/// text that starts a file (`first_line` 0) may start with a UTF-8 byte-order mark, which
/// is skipped.
class Text_lines
{
public:
  /// `first_line` is the number of the line before the first one read (lines of a header
  /// already read).
  Text_lines(std::istream& in, std::uintmax_t size, const std::string& name, std::size_t first_line = 0)
      : m_in(in), m_size(size), m_name(name), m_line_number(first_line)
  {
  }

  /// The next line in `line` (valid until the next call); false at the end of the text.
  bool next(std::string_view& line)
  {
    std::size_t scanned = m_begin;
    while(true)
    {
      const std::size_t end = m_buffer.find('\n', scanned);
      if(end != std::string::npos || (m_at_end && m_begin < m_buffer.size()))
      {
        const std::size_t last = end != std::string::npos ? end : m_buffer.size();
        ++m_line_number;
        if(last - m_begin > max_text_line)
          throw_too_long();
        line = std::string_view(m_buffer).substr(m_begin, last - m_begin);
        if(!line.empty() && line.back() == '\r')
          line.remove_suffix(1);
        m_begin = end != std::string::npos ? end + 1 : m_buffer.size();
        return true;
      }
      if(m_at_end)
        return false;
      if(m_buffer.size() - m_begin > max_text_line)
      {
        ++m_line_number;
        throw_too_long();
      }
      m_buffer_offset += m_begin;
      m_buffer.erase(0, m_begin);
      m_begin = 0;
      scanned = m_buffer.size();
      fill();
    }
  }

  /// The number of the line last returned, from 1.
  std::size_t line_number() const { return m_line_number; }
  /// "name: line N: ", the start of a message about the line last returned.
  std::string where() const { return m_name + ": line " + std::to_string(m_line_number) + ": "; }
  /// The bytes of the text after the line last returned.
  std::uintmax_t bytes_left() const { return m_size - (m_buffer_offset + m_begin); }

private:
  void fill()
  {
    throw_if_cancelled(); // a checkpoint every 64 KiB of text
    const std::size_t chunk = 1 << 16;
    const std::size_t old = m_buffer.size();
    const std::uintmax_t unread = m_size - m_buffer_offset - old;
    const std::size_t wanted = static_cast<std::size_t>(std::min<std::uintmax_t>(chunk, unread));
    m_buffer.resize(old + wanted);
    m_in.read(&m_buffer[old], static_cast<std::streamsize>(wanted));
    const std::size_t got = static_cast<std::size_t>(m_in.gcount());
    m_buffer.resize(old + got);
    if(m_in.bad())
      throw Invalid_input(m_name + ": read error");
    if(got < wanted)
      m_size = m_buffer_offset + old + got; // the stream ended before its announced size
    if(got == 0 || m_buffer_offset + m_buffer.size() == m_size)
      m_at_end = true;
    if(m_line_number == 0 && m_buffer_offset == 0 && old == 0 &&
       std::string_view(m_buffer).substr(0, utf8_byte_order_mark.size()) == utf8_byte_order_mark)
      m_begin = utf8_byte_order_mark.size();
    for(std::size_t i = old; i < m_buffer.size(); ++i)
      if(!is_text_byte(static_cast<unsigned char>(m_buffer[i])))
      {
        const unsigned char c = static_cast<unsigned char>(m_buffer[i]);
        throw Invalid_input(m_name + ": not a text file (byte 0x" + hex_digits(c) + " at offset " +
                            std::to_string(m_buffer_offset + i) + ")");
      }
  }

  [[noreturn]] void throw_too_long() const
  {
    throw Invalid_input(where() + "longer than " + std::to_string(max_text_line) + " bytes");
  }

  std::istream& m_in;
  std::uintmax_t m_size;
  const std::string& m_name;
  std::size_t m_line_number;
  std::string m_buffer;
  std::uintmax_t m_buffer_offset = 0; // of m_buffer[0] in the text
  std::size_t m_begin = 0;            // of the first byte of m_buffer not yet returned
  bool m_at_end = false;
};

/// The white-space separated tokens of a line.
class Tokens
{
public:
  explicit Tokens(std::string_view line) : m_rest(line) {}

  bool next(std::string_view& token)
  {
    std::size_t i = 0;
    while(i < m_rest.size() && is_blank(m_rest[i]))
      ++i;
    if(i == m_rest.size())
      return false;
    std::size_t j = i;
    while(j < m_rest.size() && !is_blank(m_rest[j]))
      ++j;
    token = m_rest.substr(i, j - i);
    m_rest.remove_prefix(j);
    return true;
  }

  std::size_t count() const
  {
    Tokens copy(*this);
    std::string_view token;
    std::size_t n = 0;
    while(copy.next(token))
      ++n;
    return n;
  }

private:
  std::string_view m_rest;
};

/// `line` up to its first '#'.
inline std::string_view without_comment(std::string_view line)
{
  return line.substr(0, line.find('#'));
}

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

/// \throws Invalid_input naming `name`, face `f` (from 0) of `n` vertices and its line.
[[noreturn]] inline void throw_short_face(const std::string& name, std::uintmax_t f, std::uintmax_t n, std::size_t line)
{
  throw Invalid_input(name + ": face " + std::to_string(f) + " has " + std::to_string(n) +
                      " vertices, fewer than 3" + (line > 0 ? " (line " + std::to_string(line) + ")" : std::string()));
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
  std::string_view line, token;
  while(lines.next(line))
  {
    Tokens tokens(without_comment(line));
    std::string_view keyword;
    if(!tokens.next(keyword))
      continue;
    if(keyword == "v")
    {
      std::array<double, 3> p;
      double w = 1;
      const std::size_t n = tokens.count();
      if(n != 3 && n != 4)
        throw Invalid_input(lines.where() + "a vertex has 3 coordinates and an optional weight, not " +
                            std::to_string(n) + " numbers");
      for(std::size_t k = 0; k < n; ++k)
        if(!tokens.next(token) || !parse_real(token, k < 3 ? p[k] : w))
          throw Invalid_input(lines.where() + quote_token(token) + " is not a number");
      soup.points.push_back(p);
    }
    else if(keyword == "f")
    {
      std::vector<std::size_t> face;
      std::size_t n = 0;
      for(; tokens.next(token); ++n)
      {
        // i, i/t, i/t/n or i//n, every part an integer
        const std::size_t slash = token.find('/');
        std::string_view parts[3] = {token.substr(0, slash), {}, {}};
        bool well_formed = true;
        if(slash != std::string_view::npos)
        {
          const std::string_view rest = token.substr(slash + 1);
          const std::size_t second = rest.find('/');
          parts[1] = rest.substr(0, second);
          if(second != std::string_view::npos)
          {
            parts[2] = rest.substr(second + 1);
            well_formed = parts[2].find('/') == std::string_view::npos && !parts[2].empty();
          }
          else
            well_formed = !parts[1].empty();
        }
        long long index = 0, unused = 0;
        const bool beyond_range = is_integer_out_of_range(parts[0]); // refers to no vertex either
        if(!well_formed || (!beyond_range && !parse_integer(parts[0], index)) ||
           (!parts[1].empty() && !parse_integer(parts[1], unused)) ||
           (!parts[2].empty() && !parse_integer(parts[2], unused)))
          throw Invalid_input(lines.where() + quote_token(token) +
                              " is not a vertex reference (i, i/t, i/t/n or i//n)");
        if(beyond_range || index == 0 ||
           (index < 0 && static_cast<unsigned long long>(-(index + 1)) >= soup.points.size()))
          throw Invalid_input(lines.where() + "vertex index " + quote_token(parts[0]) + " refers to no vertex (" +
                              std::to_string(soup.points.size()) + " so far)");
        face.push_back(index > 0 ? static_cast<std::size_t>(index - 1)
                                 : soup.points.size() - static_cast<std::size_t>(-(index + 1)) - 1);
      }
      if(n < 3)
        throw_short_face(name, soup.polygons.size(), n, lines.line_number());
      soup.polygons.push_back(std::move(face));
    }
    else if(keyword != "vt" && keyword != "vn" && keyword != "vp" && keyword != "g" && keyword != "o" &&
            keyword != "s" && keyword != "usemtl" && keyword != "mtllib")
      throw Invalid_input(lines.where() + "unknown statement " + quote_token(keyword));
  }
}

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
  std::string_view line, token;
  // The next line holding more than a comment, its tokens in `tokens`.
  auto next_content = [&](Tokens& tokens) {
    while(lines.next(line))
    {
      tokens = Tokens(without_comment(line));
      if(tokens.count() > 0)
        return true;
    }
    return false;
  };
  Tokens tokens(line);
  if(!next_content(tokens))
    throw Invalid_input(name + ": the file is empty");
  std::string_view keyword;
  tokens.next(keyword);
  const Off_keyword header = off_keyword(keyword, lines.where());
  const bool texture = header.texture, colour = header.colour, normal = header.normal;
  Tokens counts = tokens;
  if(counts.next(token) && token == "BINARY")
    throw Invalid_input(lines.where() + "binary OFF is not supported");
  if(tokens.count() == 0 && !next_content(tokens))
    throw Invalid_input(name + ": no vertex and face counts after the header");
  std::uintmax_t nv = 0, nf = 0, ne = 0;
  if(tokens.count() != 3)
    throw Invalid_input(lines.where() + "expected the vertex, face and edge counts");
  for(std::uintmax_t* count : {&nv, &nf, &ne})
    if(!tokens.next(token) || !parse_integer(token, *count))
      throw Invalid_input(lines.where() + quote_token(token) + " is not a count");
  // Every number takes a byte and a separator: a vertex 2 * numbers_per_vertex bytes at the
  // least, a face 8; the last separator may be missing.
  const std::size_t numbers_per_vertex = 3 + (normal ? 3 : 0) + (colour ? 3 : 0) + (texture ? 2 : 0);
  const std::uintmax_t left = lines.bytes_left() + 1;
  if(nv > left / (2 * numbers_per_vertex) || nf > (left - nv * 2 * numbers_per_vertex) / 8)
    throw Invalid_input(lines.where() + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                        " faces announced, more than the " + std::to_string(left - 1) + " bytes after the counts hold");
  soup.points.reserve(static_cast<std::size_t>(nv));
  soup.polygons.reserve(static_cast<std::size_t>(nf));
  for(std::uintmax_t v = 0; v < nv; ++v)
  {
    if(!next_content(tokens))
      throw Invalid_input(name + ": the file ends after " + std::to_string(v) + " of " + std::to_string(nv) +
                          " vertices");
    const std::size_t n = tokens.count();
    if(n != numbers_per_vertex && !(colour && n == numbers_per_vertex + 1))
      throw Invalid_input(lines.where() + "a vertex of " + quote_token(keyword) + " has " +
                          std::to_string(numbers_per_vertex) +
                          (colour ? " or " + std::to_string(numbers_per_vertex + 1) : "") + " numbers, not " +
                          std::to_string(n));
    std::array<double, 3> p;
    double unused = 0;
    for(std::size_t k = 0; k < n; ++k)
      if(!tokens.next(token) || !parse_real(token, k < 3 ? p[k] : unused))
        throw Invalid_input(lines.where() + quote_token(token) + " is not a number");
    soup.points.push_back(p);
  }
  for(std::uintmax_t f = 0; f < nf; ++f)
  {
    if(!next_content(tokens))
      throw Invalid_input(name + ": the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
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
  if(next_content(tokens))
    throw Invalid_input(lines.where() + "content after the last face");
}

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

/// Sets the roles of the properties of `header` and its vertex and face elements.
inline void assign_ply_roles(Ply_header& header, const std::string& name)
{
  header.roles.assign(header.elements.size(), std::vector<int>());
  for(std::size_t e = 0; e < header.elements.size(); ++e)
  {
    const Ply_element& element = header.elements[e];
    int found[4] = {0, 0, 0, 0};
    for(const Ply_property& p : element.properties)
    {
      int role = -1;
      if(element.name == "vertex" && !p.list && (p.name == "x" || p.name == "y" || p.name == "z"))
        role = p.name[0] - 'x';
      if(element.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index"))
      {
        if(!ply_is_integer(p.type))
          throw Invalid_input(name + ": the face vertex indices are of a real type");
        role = 3;
      }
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

/// Reads the header of a PLY file of `size` bytes from `in` (a UTF-8 byte-order mark before
/// `ply` skipped).
inline Ply_header read_ply_header(std::istream& in, std::uintmax_t size, const std::string& name)
{
  Ply_header header;
  if(size >= utf8_byte_order_mark.size() && in.peek() == static_cast<unsigned char>(utf8_byte_order_mark[0]))
  {
    char mark[3];
    in.read(mark, 3);
    if(std::string_view(mark, static_cast<std::size_t>(in.gcount())) != utf8_byte_order_mark)
      throw Invalid_input(name + ": not a PLY file (the first line is not 'ply')");
    header.bytes = utf8_byte_order_mark.size();
  }
  std::string line;
  next_ply_header_line(in, size, name, header, line);
  if(line != "ply")
    throw Invalid_input(name + ": not a PLY file (the first line is not 'ply')");
  std::optional<Ply_encoding> encoding;
  while(true)
  {
    next_ply_header_line(in, size, name, header, line);
    Tokens tokens(line);
    std::string_view keyword;
    if(!tokens.next(keyword))
      throw Invalid_input(header.where(name) + "blank header line");
    std::vector<std::string_view> words;
    for(std::string_view word; tokens.next(word);)
      words.push_back(word);
    if(keyword == "comment" || keyword == "obj_info")
      continue;
    if(keyword == "end_header" && words.empty())
      break;
    if(keyword == "format" && !encoding && words.size() == 2 && words[1] == "1.0")
    {
      if(words[0] == "ascii")
        encoding = Ply_encoding::ascii;
      else if(words[0] == "binary_little_endian")
        encoding = Ply_encoding::little_endian;
      else if(words[0] == "binary_big_endian")
        encoding = Ply_encoding::big_endian;
      else
        throw Invalid_input(header.where(name) + "unknown PLY format " + quote_token(words[0]));
    }
    else if(keyword == "element" && encoding && words.size() == 2)
      add_ply_element(words, header.where(name), header.elements);
    else if(keyword == "property" && !header.elements.empty() &&
            (words.size() == 2 || (words.size() == 4 && words[0] == "list")))
      add_ply_property(words, header.where(name), header.elements.back());
    else
      throw Invalid_input(header.where(name) + "not a PLY header line (" + quote_token(line) + ")");
  }
  if(!encoding)
    throw Invalid_input(name + ": the PLY header has no format line");
  header.encoding = *encoding;
  assign_ply_roles(header, name);
  return header;
}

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

/// "name: face R", the start of a message about face R of a PLY file.
inline std::string ply_face_problem(const std::string& name, std::uintmax_t r)
{
  return name + ": face " + std::to_string(r);
}

/// The next value of `tokens`, an ASCII PLY scalar of `type` on the line last read from `lines`.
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
  if(!parse_integer(token, v.integer) || v.integer < low || v.integer > high)
    throw Invalid_input(lines.where() + quote_token(token) + problem + " (an integer in [" + std::to_string(low) +
                        ", " + std::to_string(high) + "])");
  v.real = static_cast<double>(v.integer);
  return v;
}

/// Reads the ASCII body of the PLY file `name` of `header`, `body` bytes, into `soup`.
inline void read_ply_ascii_body(std::istream& in, std::uintmax_t body, const std::string& name,
                                const Ply_header& header, Polygon_soup& soup)
{
  Text_lines lines(in, body, name, header.lines);
  std::string_view text_line, token;
  for(std::size_t e = 0; e < header.elements.size(); ++e)
  {
    const Ply_element& element = header.elements[e];
    for(std::uintmax_t r = 0; r < element.count && !element.properties.empty(); ++r)
    {
      do
        if(!lines.next(text_line))
          throw Invalid_input(name + ": the file ends in element " + quote_token(element.name) + " " +
                              std::to_string(r) + " of " + std::to_string(element.count));
      while(Tokens(text_line).count() == 0);
      Tokens tokens(text_line);
      std::array<double, 3> p{0, 0, 0};
      std::vector<std::size_t> polygon;
      for(std::size_t k = 0; k < element.properties.size(); ++k)
      {
        const Ply_property& property = element.properties[k];
        const int role = header.roles[e][k];
        if(!property.list)
        {
          const Ply_value v = ply_ascii_value(tokens, property.type, lines);
          if(role >= 0)
            p[role] = v.real;
          continue;
        }
        const long long n = ply_ascii_value(tokens, property.count_type, lines).integer;
        if(n < 0)
          throw Invalid_input(lines.where() + "a negative list count");
        if(role == 3 && n < 3)
          throw_short_face(name, r, static_cast<std::uintmax_t>(n), lines.line_number());
        for(long long i = 0; i < n; ++i)
        {
          const Ply_value v = ply_ascii_value(tokens, property.type, lines);
          if(role == 3 && v.integer < 0)
            throw Invalid_input(ply_face_problem(name, r) + " refers to vertex " + std::to_string(v.integer));
          if(role == 3)
            polygon.push_back(static_cast<std::size_t>(v.integer));
        }
      }
      if(tokens.next(token))
        throw Invalid_input(lines.where() + quote_token(token) + " after the element's properties");
      if(static_cast<int>(e) == header.vertex)
        soup.points.push_back(p);
      if(static_cast<int>(e) == header.face)
        soup.polygons.push_back(std::move(polygon));
    }
  }
  while(lines.next(text_line))
    if(Tokens(text_line).count() > 0)
      throw Invalid_input(lines.where() + "content after the last element");
}

/// The values of a binary PLY body, read one at a time.
class Ply_binary_values
{
public:
  /// The body of `size` bytes in all, `consumed` of them read.
  Ply_binary_values(std::istream& in, std::uintmax_t size, std::uintmax_t consumed, bool big_endian,
                    const std::string& name)
    : m_in(in), m_size(size), m_consumed(consumed), m_big_endian(big_endian), m_name(name)
  {
  }

  /// The next value, of `type`, in record `r` of `element`.
  Ply_value read(Ply_type type, const Ply_element& element, std::uintmax_t r)
  {
    unsigned char bytes[8];
    const std::size_t n = ply_size(type);
    if(m_size - m_consumed < n || !m_in.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(n)))
      throw Invalid_input(m_name + ": the file ends in element " + quote_token(element.name) + " " + std::to_string(r) +
                          " of " + std::to_string(element.count));
    m_consumed += n;
    std::uint64_t bits = 0;
    for(std::size_t i = 0; i < n; ++i)
      bits |= std::uint64_t(bytes[m_big_endian ? i : n - 1 - i]) << (8 * (n - 1 - i));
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

  /// Skips `bytes` bytes.
  void skip(std::uintmax_t bytes)
  {
    m_in.ignore(static_cast<std::streamsize>(bytes));
    m_consumed += bytes;
  }

  /// The bytes not read yet.
  std::uintmax_t left() const { return m_size - m_consumed; }

private:
  std::istream& m_in;
  std::uintmax_t m_size, m_consumed;
  bool m_big_endian;
  const std::string& m_name;
};

/// Reads the binary body of the PLY file `name` of `header` (`size` bytes in all, the
/// header's among them) into `soup`.
inline void read_ply_binary_body(std::istream& in, std::uintmax_t size, const std::string& name,
                                 const Ply_header& header, Polygon_soup& soup)
{
  Ply_binary_values values(in, size, header.bytes, header.encoding == Ply_encoding::big_endian, name);
  for(std::size_t e = 0; e < header.elements.size(); ++e)
  {
    const Ply_element& element = header.elements[e];
    for(std::uintmax_t r = 0; r < element.count && !element.properties.empty(); ++r)
    {
      if(r % 65536 == 0)
        throw_if_cancelled();
      std::array<double, 3> p{0, 0, 0};
      std::vector<std::size_t> polygon;
      for(std::size_t k = 0; k < element.properties.size(); ++k)
      {
        const Ply_property& property = element.properties[k];
        const int role = header.roles[e][k];
        if(!property.list)
        {
          const Ply_value v = values.read(property.type, element, r);
          if(role >= 0)
            p[role] = v.real;
          continue;
        }
        const long long n = values.read(property.count_type, element, r).integer;
        if(n < 0)
          throw Invalid_input(name + ": a negative list count in element " + quote_token(element.name) + " " +
                              std::to_string(r));
        if(role == 3 && n < 3)
          throw_short_face(name, r, static_cast<std::uintmax_t>(n), 0);
        const std::uintmax_t bytes = static_cast<std::uintmax_t>(n) * ply_size(property.type);
        if(bytes > values.left())
          throw Invalid_input(name + ": a list of " + std::to_string(n) + " items in element " +
                              quote_token(element.name) + " " + std::to_string(r) + ", more than the " +
                              std::to_string(values.left()) + " bytes left hold");
        if(role != 3)
        {
          values.skip(bytes);
          continue;
        }
        for(long long i = 0; i < n; ++i)
        {
          const Ply_value v = values.read(property.type, element, r);
          if(v.integer < 0)
            throw Invalid_input(ply_face_problem(name, r) + " refers to vertex " + std::to_string(v.integer));
          polygon.push_back(static_cast<std::size_t>(v.integer));
        }
      }
      if(static_cast<int>(e) == header.vertex)
        soup.points.push_back(p);
      if(static_cast<int>(e) == header.face)
        soup.polygons.push_back(std::move(polygon));
    }
  }
  if(values.left() > 0 && in.peek() != std::char_traits<char>::eof())
    throw Invalid_input(name + ": " + std::to_string(values.left()) + " bytes after the last element");
}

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

/// Reads the mesh of `format` from `in`, which holds `size` bytes, into `soup`, a
/// cancellation checkpoint every 64 KiB of text or 65536 binary rows.
/// \throws Invalid_input naming `name`, as the format's reader, or if memory runs out (with
///         the `std::bad_alloc` nested, `std::throw_with_nested()`).
/// \throws Cancelled if a `Cancellation_scope` asks to stop.
inline void read_pose_file(std::istream& in, std::uintmax_t size, const std::string& name, Pose_file_format format,
                           Polygon_soup& soup)
{
  try
  {
    switch(format)
    {
    case Pose_file_format::obj: read_obj(in, size, name, soup); break;
    case Pose_file_format::off: read_off(in, size, name, soup); break;
    default: read_ply(in, size, name, soup);
    }
  }
  catch(const std::bad_alloc&)
  {
    soup = Polygon_soup();
    std::throw_with_nested(Invalid_input(name + ": not enough memory to read the mesh"));
  }
}

/// Reads the mesh file `path` (OBJ, OFF or PLY by its extension) into `soup`.
/// \throws Invalid_input naming `path` if it is missing, not a regular file, has another
///         extension, cannot be read, or as `read_pose_file()`.
inline void read_pose_file(const std::string& path, Polygon_soup& soup)
{
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if(!std::filesystem::exists(status))
    throw Invalid_input(path + ": no such file");
  if(std::filesystem::is_directory(status))
    throw Invalid_input(path + ": is a directory, not a mesh file");
  if(!std::filesystem::is_regular_file(status))
    throw Invalid_input(path + ": is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw Invalid_input(path + ": cannot be opened (" + std::strerror(errno) + ")");
  const std::optional<Pose_file_format> format = pose_file_format(path);
  if(!format)
    throw Invalid_input(path + ": unknown mesh file extension (supported: .obj, .off, .ply)");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if(ec)
    throw Invalid_input(path + ": cannot be read (" + ec.message() + ")");
  read_pose_file(in, size, path, *format, soup);
}

/// Checks that `faces` (vertex indices from 0) are not empty, that every face refers to
/// one of the `points` and that every coordinate is finite. Points used by no face are
/// allowed (they follow the linear blend of the poses).
/// \throws Invalid_input naming `name` and the first problem.
template <class FaceRange>
void check_soup(const std::vector<std::array<double, 3> >& points, const FaceRange& faces, const std::string& name)
{
  if(points.empty() || faces.empty())
    throw Invalid_input(name + ": the mesh is empty");
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(std::size_t v : faces[f])
      if(v >= points.size())
        throw Invalid_input(name + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + " of " +
                            std::to_string(points.size()));
  for(std::size_t v = 0; v < points.size(); ++v)
    if(!std::isfinite(points[v][0]) || !std::isfinite(points[v][1]) || !std::isfinite(points[v][2]))
      throw Invalid_input(name + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
}

/// `check_soup()` of the triangles of `soup`.
inline void check_triangle_soup(const Triangle_soup& soup, const std::string& name)
{
  check_soup(soup.points, soup.triangles, name);
}

/// Checks `polygons` (`check_soup()`) and appends to `triangles` the triangulation of each
/// face by the fan of its first vertex: face (v0, v1, ..., vn-1) gives the triangles
/// (v0, vk, vk+1), k = 1, ..., n - 2, in this order. The rule depends on the vertex order
/// only, so that every pose of the same faces is triangulated the same way; the triangles
/// of a face are contiguous, in the order of the faces.
/// \throws Invalid_input naming `name` and the first problem.
inline void fan_triangulation(const std::vector<std::array<double, 3> >& points,
                              const std::vector<std::vector<std::size_t> >& polygons, const std::string& name,
                              std::vector<std::array<std::size_t, 3> >& triangles)
{
  check_soup(points, polygons, name);
  std::size_t count = 0;
  for(const std::vector<std::size_t>& polygon : polygons)
    count += polygon.size() - 2;
  triangles.reserve(triangles.size() + count);
  for(const std::vector<std::size_t>& polygon : polygons)
    for(std::size_t k = 1; k + 1 < polygon.size(); ++k)
      triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
}

/// The triangle soup of `polygons` (`fan_triangulation()`); `polygons`' points are moved.
/// \throws Invalid_input naming `name` and the first problem.
inline void triangulate_polygon_soup(Polygon_soup& polygons, const std::string& name, Triangle_soup& soup)
{
  soup = Triangle_soup();
  fan_triangulation(polygons.points, polygons.polygons, name, soup.triangles);
  soup.points = std::move(polygons.points);
  soup.first_index = polygons.first_index;
}

/// Reads the mesh of `format` from `in` (`size` bytes) into `soup`, its faces triangulated
/// by `fan_triangulation()` and checked.
/// \throws Invalid_input naming `name`, as the format's reader or `fan_triangulation()`.
inline void read_pose_file(std::istream& in, std::uintmax_t size, const std::string& name, Pose_file_format format,
                           Triangle_soup& soup)
{
  Polygon_soup polygons;
  read_pose_file(in, size, name, format, polygons);
  triangulate_polygon_soup(polygons, name, soup);
}

/// Reads the mesh file `path` into `soup`, its faces triangulated by `fan_triangulation()`
/// and checked.
/// \throws Invalid_input naming `path`, as `read_pose_file()` or `fan_triangulation()`.
inline void read_pose_file(const std::string& path, Triangle_soup& soup)
{
  Polygon_soup polygons;
  read_pose_file(path, polygons);
  triangulate_polygon_soup(polygons, path, soup);
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_POSE_FILE_READERS_H
