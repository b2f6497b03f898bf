// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Option parsing shared by the command-line programs of examples/: a usage error type, a
// cursor over the arguments, strict number parsing (the whole text must be a finite decimal
// number: no hex, inf or nan, no white space around it) and comma-separated lists.

#ifndef SHAPE_INTERPOLATION_EXAMPLES_COMMAND_LINE_H
#define SHAPE_INTERPOLATION_EXAMPLES_COMMAND_LINE_H

#include <Shape_interpolation/Version.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace command_line {

/// A bad option or option value: the programs print it with their usage and exit with 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// The arguments argv[1], ..., argv[argc - 1], one at a time:
/// `for(Arguments args(argc, argv, usage); args.next();)` visits them; `-h` and `--help`
/// print `usage`, `--version` the program's name and the library's version, and exit
/// with 0; an option given twice is a `Usage_error`.
class Arguments
{
public:
  Arguments(int argc, char** argv, const char* usage) : m_argc(argc), m_argv(argv), m_usage(usage) {}

  /// Moves to the next argument; false after the last.
  bool next()
  {
    if(++m_index >= m_argc)
      return false;
    m_current = m_argv[m_index];
    if(m_current == "-h" || m_current == "--help")
    {
      std::cout << m_usage;
      std::exit(0);
    }
    if(m_current == "--version")
    {
      std::cout << std::filesystem::path(m_argv[0]).filename().string() << " " SHAPE_INTERPOLATION_VERSION_STRING "\n";
      std::exit(0);
    }
    if(is_option())
    {
      for(const std::string& seen : m_options)
        if(seen == m_current)
          throw Usage_error(m_current + " is given twice");
      m_options.push_back(m_current);
    }
    return true;
  }

  /// The current argument.
  const std::string& current() const { return m_current; }

  /// Whether the current argument looks like an option (a '-' and more).
  bool is_option() const { return m_current.size() > 1 && m_current[0] == '-'; }

  /// The next argument, as the value of the current option.
  /// \throws Usage_error if there is none.
  std::string value()
  {
    if(m_index + 1 >= m_argc)
      throw Usage_error(m_current + " needs a value");
    return m_argv[++m_index];
  }

private:
  int m_argc;
  char** m_argv;
  const char* m_usage;
  int m_index = 0;
  std::string m_current;
  std::vector<std::string> m_options; // given so far
};

/// The comma-separated items of `text` (a trailing comma gives a last, empty item).
inline std::vector<std::string> split_list(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream ss(text);
  std::string item;
  while(std::getline(ss, item, ','))
    items.push_back(item);
  if(!text.empty() && text.back() == ',')
    items.push_back("");
  return items;
}

/// Reads all of `text` as a decimal `Number` (an optional '+' or '-' first): true if
/// std::from_chars, which reads no hex unless asked to and no white space, reads all of it
/// in range.
template <class Number>
bool parse_decimal(const std::string& text, Number& value)
{
  const bool plus = text.size() > 1 && text[0] == '+' && text[1] != '+' && text[1] != '-';
  const char* last = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data() + (plus ? 1 : 0), last, value);
  return !text.empty() && r.ec == std::errc() && r.ptr == last;
}

/// The value of `text`, which must be a finite decimal number (such as -0.5, 1e-3 or +2)
/// and nothing else: no hex, no inf or nan, no white space before or after.
/// \throws Usage_error naming `option` otherwise.
inline double parse_number(const std::string& option, const std::string& text)
{
  double v = 0;
  if(!parse_decimal(text, v) || !std::isfinite(v))
    throw Usage_error(option + " expects a finite number (decimal, without spaces), got '" + text + "'");
  return v;
}

/// The value of `text`, which must be a decimal integer (digits, an optional '+' or '-'
/// first) in [lo, hi].
/// \throws Usage_error naming `option` otherwise.
inline long parse_integer(const std::string& option, const std::string& text, long lo, long hi)
{
  long v = 0;
  if(!parse_decimal(text, v) || v < lo || v > hi)
    throw Usage_error(option + " expects an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                      "] (decimal digits, without spaces), got '" + text + "'");
  return v;
}

/// `message` cut to at most 1000 characters (a message can quote a whole input line).
inline std::string shortened(const std::string& message)
{
  return message.size() <= 1000 ? message : message.substr(0, 997) + "...";
}

/// The `main` of a program: runs `body()`, which returns the exit status, and reports what
/// it throws as one line "PROGRAM: error: WHAT" (at most 1000 characters of WHAT) on the
/// standard error: a `Usage_error` followed by `after_usage_error` (e.g. the usage text),
/// with status 2; any other exception with status 1.
template <class Body>
int guarded_main(const char* program, Body&& body, const std::string& after_usage_error = std::string())
{
  try
  {
    return body();
  }
  catch(const Usage_error& e)
  {
    std::cerr << program << ": error: " << shortened(e.what()) << after_usage_error;
    if(after_usage_error.empty() || after_usage_error.back() != '\n')
      std::cerr << std::endl;
    return 2;
  }
  catch(const std::exception& e)
  {
    std::cerr << program << ": error: " << shortened(e.what()) << std::endl;
    return 1;
  }
}

} // namespace command_line

#endif // SHAPE_INTERPOLATION_EXAMPLES_COMMAND_LINE_H
