// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SHAPE_SPACE_IMPL_KEY_FRAME_PATH_IMPL_H
#define SHAPE_INTERPOLATION_SHAPE_SPACE_IMPL_KEY_FRAME_PATH_IMPL_H

// The definitions of Key_frame_path.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Shape_space/Key_frame_path.h>
#include <Shape_interpolation/Shape_space/internal/Evenly_spaced.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>
#include <utility>

namespace Shape_interpolation {

namespace internal {

SHAPE_INTERPOLATION_INLINE std::string key_number(double x)
{
  return exact_number(x);
}

SHAPE_INTERPOLATION_INLINE std::string key_problem(const Key_frame& key, std::size_t k, const double* previous_time)
{
  if(!std::isfinite(key.time))
    return "the time is not finite";
  if(previous_time && !(key.time > *previous_time))
    return "time " + key_number(key.time) + " is not after the previous key's time " + key_number(*previous_time) +
           " (times must increase strictly)";
  if(key.weights.size() < 2)
    return "a key needs at least 2 weights, got " + std::to_string(key.weights.size());
  if(key.weights.size() != k)
    return std::to_string(key.weights.size()) + " weights, but the first key has " + std::to_string(k);
  return weights_problem(key.weights);
}

SHAPE_INTERPOLATION_INLINE double key_file_number(const std::string& token, const std::string& where)
{
  // std::from_chars is locale-independent and reads no hex without being asked to; it
  // does not take a leading '+'.
  const bool plus = token.size() > 1 && token[0] == '+' && token[1] != '+' && token[1] != '-';
  const char* last = token.data() + token.size();
  double value = 0;
  const std::from_chars_result r = std::from_chars(token.data() + (plus ? 1 : 0), last, value);
  if(r.ec == std::errc::result_out_of_range)
    throw Invalid_input(where + quote_token(token) + " is out of range");
  if(r.ec != std::errc() || r.ptr != last)
    throw Invalid_input(where + quote_token(token) + " is not a number");
  if(!std::isfinite(value))
    throw Invalid_input(where + quote_token(token) + " is not a finite number");
  return value;
}

SHAPE_INTERPOLATION_INLINE std::vector<double> key_line_numbers(const std::string& line, const std::string& where,
                                                                std::size_t max_weights)
{
  const char* const blanks = " \t\r\f\v";
  std::vector<double> numbers;
  bool comma = false; // a comma after the last number
  for(std::size_t pos = line.find_first_not_of(blanks); pos != std::string::npos;
      pos = line.find_first_not_of(blanks, pos))
  {
    if(line[pos] == ',')
    {
      if(numbers.empty())
        throw Invalid_input(where + "a comma before the first number");
      if(comma)
        throw Invalid_input(where + "an empty item between two commas");
      comma = true;
      ++pos;
      continue;
    }
    const std::size_t end = (std::min)(line.find_first_of(" \t\r\f\v,", pos), line.size());
    if(numbers.size() > max_weights)
      throw Invalid_input(where + "more than " + std::to_string(max_weights) + " weights");
    numbers.push_back(key_file_number(line.substr(pos, end - pos), where));
    comma = false;
    pos = end;
  }
  if(comma)
    throw Invalid_input(where + "a comma after the last number");
  return numbers;
}

} // namespace internal

SHAPE_INTERPOLATION_INLINE Key_frame_path::Key_frame_path(std::vector<Key_frame> keys, Key_interpolation mode)
  : m_keys(std::move(keys)), m_mode(mode)
{
  if(m_keys.empty())
    throw Invalid_input("a key-frame path needs at least one key");
  for(std::size_t i = 0; i < m_keys.size(); ++i)
  {
    const std::string problem = internal::key_problem(m_keys[i], m_keys[0].weights.size(),
                                                      i > 0 ? &m_keys[i - 1].time : nullptr);
    if(!problem.empty())
      throw Invalid_input("key " + std::to_string(i + 1) + ": " + problem);
  }
  if(!std::isfinite(last_time() - first_time()))
    throw Invalid_input("the key times span more than the largest double");
  compute_tangents();
}

SHAPE_INTERPOLATION_INLINE std::vector<double> Key_frame_path::weights_at(double t) const
{
  if(!std::isfinite(t))
    throw Invalid_input("the time of a key-frame path evaluation is not finite");
  if(t <= first_time())
    return m_keys.front().weights;
  if(t >= last_time())
    return m_keys.back().weights;
  // The segment [t_i, t_{i+1}) holding t; t_0 < t < t_{n-1}, so 0 <= i < n - 1.
  const auto after = std::upper_bound(m_keys.begin(), m_keys.end(), t,
                                      [](double x, const Key_frame& k) { return x < k.time; });
  const std::size_t i = static_cast<std::size_t>(after - m_keys.begin()) - 1;
  const Key_frame& a = m_keys[i];
  if(t == a.time)
    return a.weights;
  const Key_frame& b = m_keys[i + 1];
  const double h = b.time - a.time;
  const double s = (t - a.time) / h;
  const std::size_t k = number_of_weights();
  std::vector<double> w(k);
  if(m_mode == Key_interpolation::Linear)
  {
    for(std::size_t j = 0; j < k; ++j)
      w[j] = (1 - s) * a.weights[j] + s * b.weights[j];
    return w;
  }
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  for(std::size_t j = 0; j < k; ++j)
    w[j] = h00 * a.weights[j] + h10 * h * m_tangents[i][j] + h01 * b.weights[j] + h11 * h * m_tangents[i + 1][j];
  return w;
}

SHAPE_INTERPOLATION_INLINE std::vector<double> Key_frame_path::sample_times(std::size_t n) const
{
  if(n == 0)
    throw Invalid_input("a key-frame path needs at least one sample");
  return internal::evenly_spaced(first_time(), last_time(), n); // the span is finite (the constructor checks it)
}

SHAPE_INTERPOLATION_INLINE std::vector<std::vector<double> > Key_frame_path::sample(std::size_t n) const
{
  std::vector<std::vector<double> > frames;
  for(double t : sample_times(n))
    frames.push_back(weights_at(t));
  return frames;
}

SHAPE_INTERPOLATION_INLINE void Key_frame_path::compute_tangents()
{
  const std::size_t n = m_keys.size(), k = number_of_weights();
  m_tangents.assign(n, std::vector<double>(k, 0.0));
  if(n < 2)
    return;
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? n - 1 : i + 1;
    const double dt = m_keys[hi].time - m_keys[lo].time;
    for(std::size_t j = 0; j < k; ++j)
    {
      m_tangents[i][j] = (m_keys[hi].weights[j] - m_keys[lo].weights[j]) / dt;
      if(!std::isfinite(m_tangents[i][j]))
        throw Invalid_input("key " + std::to_string(i + 1) + ": the weights change too fast in time "
                            "(keys too close together)");
    }
  }
}

SHAPE_INTERPOLATION_INLINE std::vector<Key_frame> parse_key_frames(std::istream& in, const std::string& source)
{
  // The most keys and weights per key a file may hold: bounds on the memory it takes.
  const std::size_t max_keys = 100000, max_weights = 10000;
  std::vector<Key_frame> keys;
  std::string line;
  std::size_t line_number = 0, first_line = 0;
  while(std::getline(in, line))
  {
    ++line_number;
    const std::string where = source + ": line " + std::to_string(line_number) + ": ";
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos)
      line.erase(hash);
    const std::vector<double> numbers = internal::key_line_numbers(line, where, max_weights);
    if(numbers.empty())
      continue;
    if(numbers.size() < 3)
      throw Invalid_input(where + "expected a time and at least 2 weights, got " + std::to_string(numbers.size()) +
                          (numbers.size() == 1 ? " number" : " numbers"));
    Key_frame key;
    key.time = numbers[0];
    key.weights.assign(numbers.begin() + 1, numbers.end());
    if(!keys.empty() && key.weights.size() != keys[0].weights.size())
      throw Invalid_input(where + std::to_string(key.weights.size()) + " weights, but the key on line " +
                          std::to_string(first_line) + " has " + std::to_string(keys[0].weights.size()));
    const std::string problem =
      internal::key_problem(key, key.weights.size(), keys.empty() ? nullptr : &keys.back().time);
    if(!problem.empty())
      throw Invalid_input(where + problem);
    if(keys.empty())
      first_line = line_number;
    if(keys.size() == max_keys)
      throw Invalid_input(where + "more than " + std::to_string(max_keys) + " keys");
    keys.push_back(std::move(key));
  }
  if(in.bad())
    throw Invalid_input(source + ": read error");
  if(keys.empty())
    throw Invalid_input(source + ": no keys (expected lines 'time w1 w2 ...')");
  return keys;
}

SHAPE_INTERPOLATION_INLINE Key_frame_path read_key_frame_path(const std::string& path, Key_interpolation mode)
{
  std::ifstream in(path);
  if(!in)
    throw Invalid_input(path + ": cannot open the key file");
  std::vector<Key_frame> keys = parse_key_frames(in, path);
  try
  {
    return Key_frame_path(std::move(keys), mode);
  }
  catch(const Invalid_input& e)
  {
    throw Invalid_input(path + ": " + e.what());
  }
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SHAPE_SPACE_IMPL_KEY_FRAME_PATH_IMPL_H
