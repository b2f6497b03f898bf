// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_INTERNAL_TEXT_SCANNER_H
#define SHAPE_INTERPOLATION_IO_INTERNAL_TEXT_SCANNER_H

/// \file Text_scanner.h
/// The lines and tokens of the text mesh files (OBJ, OFF, ASCII PLY): lines read from a
/// stream of known size in chunks, each chunk checked for non-text bytes, lines at most
/// `max_text_line` bytes, and the white-space separated tokens of a line.

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>

namespace Shape_interpolation {
namespace internal {

/// The longest line of an OBJ, OFF or ASCII PLY file, in bytes.
constexpr std::size_t max_text_line = std::size_t(1) << 20;

/// Whether `c` separates tokens on a line: space, tab, carriage return, vertical tab or form feed.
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
        take_line(end, line);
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
  /// Returns in `line` the buffered line that ends at `end` (npos: at the end of the text)
  /// and moves past it.
  void take_line(std::size_t end, std::string_view& line)
  {
    const std::size_t last = end != std::string::npos ? end : m_buffer.size();
    ++m_line_number;
    if(last - m_begin > max_text_line)
      throw_too_long();
    line = std::string_view(m_buffer).substr(m_begin, last - m_begin);
    if(!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    m_begin = end != std::string::npos ? end + 1 : m_buffer.size();
  }

  /// Appends the next chunk of at most 64 KiB to the buffer, skips a byte-order mark at the
  /// start of the text and checks the chunk's bytes.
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
    check_text_bytes(old);
  }

  /// \throws Invalid_input at the first byte of the buffer from `first` on that is not text.
  void check_text_bytes(std::size_t first) const
  {
    for(std::size_t i = first; i < m_buffer.size(); ++i)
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

  /// The next token in `token`; false if there is none left.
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

  /// The number of tokens left.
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

/// Reads lines from `lines` up to the next one that holds a token before its `#` comment,
/// its tokens then in `tokens` (valid until the next line is read); false at the end of the text.
inline bool next_content_line(Text_lines& lines, Tokens& tokens)
{
  std::string_view line;
  while(lines.next(line))
  {
    tokens = Tokens(without_comment(line));
    if(tokens.count() > 0)
      return true;
  }
  return false;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_INTERNAL_TEXT_SCANNER_H
