// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_KEY_FRAME_PATH_H
#define SHAPE_INTERPOLATION_KEY_FRAME_PATH_H

/// \file Key_frame_path.h
/// Paths through shape space: weight vectors given at key times, evaluated at any time by
/// piecewise linear or Catmull-Rom interpolation, and a reader of key files.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Pipeline_types.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// How a `Key_frame_path` evaluates weights between its keys.
enum class Key_interpolation
{
  /// Piecewise linear: w(t) = (1 - s) w_i + s w_{i+1}, s = (t - t_i) / (t_{i+1} - t_i).
  Linear,
  /// Cubic Hermite with Catmull-Rom tangents for non-uniform times (C^1 in t).
  Catmull_rom
};

/// \ingroup PkgShapeInterpolationRef
/// The name of `mode` as used on the command line: "linear" or "catmull-rom".
inline const char* key_interpolation_name(Key_interpolation mode)
{
  return mode == Key_interpolation::Linear ? "linear" : "catmull-rom";
}

/// \ingroup PkgShapeInterpolationRef
/// One key of a `Key_frame_path`: the pose weights at a time.
struct Key_frame
{
  /// The time of the key (any unit; seconds when the path drives an animation).
  double time = 0;
  /// The pose weights at `time`: k >= 2 finite values summing to 1.
  std::vector<double> weights;
};

namespace internal {

// `x` with all the digits needed to read it back.
inline std::string key_number(double x)
{
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

// What is wrong with `key` (empty if nothing): `k` the expected number of weights,
// `previous_time` the time of the key before (null for the first key).
inline std::string key_problem(const Key_frame& key, std::size_t k, const double* previous_time)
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

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// A path through shape space: weight vectors `w_0, ..., w_{n-1}` (one per pose of a
/// `Multiscale_interpolation`) at strictly increasing times `t_0 < ... < t_{n-1}`.
///
/// `weights_at(t)` clamps t to [t_0, t_{n-1}] and returns the key's weights exactly at a
/// key time. Between keys it interpolates every weight component separately:
/// - `Key_interpolation::Linear`: piecewise linear.
/// - `Key_interpolation::Catmull_rom`: on [t_i, t_{i+1}], with h = t_{i+1} - t_i and
///   s = (t - t_i) / h, the cubic Hermite curve
///   w(t) = h00(s) w_i + h10(s) h m_i + h01(s) w_{i+1} + h11(s) h m_{i+1}
///   with the tangents m_i = (w_{i+1} - w_{i-1}) / (t_{i+1} - t_{i-1}) at inner keys and
///   the one-sided differences m_0 = (w_1 - w_0) / (t_1 - t_0),
///   m_{n-1} = (w_{n-1} - w_{n-2}) / (t_{n-1} - t_{n-2}) at the ends. It passes through
///   every key, and equals the linear path when the keys lie on one straight line in time
///   (in particular with two keys).
///
/// In both modes the weights sum to 1 at every time (up to rounding): the key weights sum
/// to 1, every tangent is a difference of two weight vectors and so sums to 0, and
/// h00 + h01 = 1. Catmull-Rom weights may leave [0, 1] between keys (overshoot), which
/// the interpolation treats as extrapolation. A path of a single key is constant.
class Key_frame_path
{
public:
  /// The path through `keys` evaluated with `mode`.
  /// \throws Invalid_input if `keys` is empty, a key has fewer than 2 weights or another
  ///         number of weights than the first key, a weight or time is not finite, the
  ///         weights of a key do not sum to 1 within 1e-9, or the times are not strictly
  ///         increasing, or if the weights change so fast that a tangent overflows.
  ///         The message names the key (counted from 1).
  explicit Key_frame_path(std::vector<Key_frame> keys, Key_interpolation mode = Key_interpolation::Catmull_rom)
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

  /// The keys, in increasing time.
  const std::vector<Key_frame>& keys() const { return m_keys; }

  /// The number of keys.
  std::size_t number_of_keys() const { return m_keys.size(); }

  /// The number k of weights of every key (the number of poses).
  std::size_t number_of_weights() const { return m_keys[0].weights.size(); }

  /// The time of the first key.
  double first_time() const { return m_keys.front().time; }

  /// The time of the last key.
  double last_time() const { return m_keys.back().time; }

  /// The interpolation mode.
  Key_interpolation interpolation() const { return m_mode; }

  /// Sets the interpolation mode.
  void set_interpolation(Key_interpolation mode) { m_mode = mode; }

  /// The weights at time `t`, clamped to [`first_time()`, `last_time()`]: a vector of
  /// `number_of_weights()` values summing to 1 (see the class description).
  /// \throws Invalid_input if `t` is not finite.
  std::vector<double> weights_at(double t) const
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

  /// `n` evenly spaced times from `first_time()` to `last_time()`, both included (exactly);
  /// `{first_time()}` for n = 1.
  /// \throws Invalid_input if n = 0.
  std::vector<double> sample_times(std::size_t n) const
  {
    if(n == 0)
      throw Invalid_input("a key-frame path needs at least one sample");
    std::vector<double> times(n, first_time());
    for(std::size_t i = 1; i < n; ++i)
      times[i] = i + 1 == n ? last_time()
                            : first_time() + (last_time() - first_time()) * static_cast<double>(i) /
                                               static_cast<double>(n - 1);
    return times;
  }

  /// The weights at the `n` times of `sample_times(n)`: one weight vector per frame, ready
  /// for `Multiscale_interpolation::interpolate_frames()`.
  /// \throws Invalid_input if n = 0.
  std::vector<std::vector<double> > sample(std::size_t n) const
  {
    std::vector<std::vector<double> > frames;
    for(double t : sample_times(n))
      frames.push_back(weights_at(t));
    return frames;
  }

private:
  void compute_tangents()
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

  std::vector<Key_frame> m_keys;
  Key_interpolation m_mode;
  std::vector<std::vector<double> > m_tangents; // m_i per key
};

/// \ingroup PkgShapeInterpolationRef
/// Reads keys from a text stream: one key per line, `time w1 w2 ... wk`, the numbers
/// separated by whitespace and/or commas. Everything from `#` to the end of a line is a
/// comment; blank lines are ignored. Every key needs k >= 2 weights, the same k on every
/// line, weights summing to 1 within 1e-9, and times increasing strictly.
/// Example:
/// \code
/// # time  tube  helix
/// 0       1     0
/// 1.5     0.5,  0.5
/// 3       0     1
/// \endcode
/// \param in the text to read.
/// \param source names the input in messages (a file name, say).
/// At most 100000 keys of at most 10000 weights each are read (bounds on the memory a file
/// can take); messages quote at most 40 characters of a bad token.
/// \throws Invalid_input naming `source` and the line number (from 1) of the first bad
///         line ("keys.txt: line 3: 'abc' is not a number"), or if there is no key.
inline std::vector<Key_frame> parse_key_frames(std::istream& in, const std::string& source = "keys")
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
    std::vector<double> numbers;
    std::size_t pos = 0;
    while(true)
    {
      pos = line.find_first_not_of(" \t\r\f\v,", pos);
      if(pos == std::string::npos)
        break;
      std::size_t end = line.find_first_of(" \t\r\f\v,", pos);
      if(end == std::string::npos)
        end = line.size();
      const std::string token = line.substr(pos, end - pos);
      pos = end;
      // std::from_chars is locale-independent; it does not take a leading '+'.
      const char* first = token.data() + (token[0] == '+' && token.size() > 1 ? 1 : 0);
      const char* last = token.data() + token.size();
      double value = 0;
      const std::from_chars_result r = std::from_chars(first, last, value);
      if(r.ec == std::errc::result_out_of_range)
        throw Invalid_input(where + internal::quote_token(token) + " is out of range");
      if(r.ec != std::errc() || r.ptr != last)
        throw Invalid_input(where + internal::quote_token(token) + " is not a number");
      if(!std::isfinite(value))
        throw Invalid_input(where + internal::quote_token(token) + " is not a finite number");
      if(numbers.size() > max_weights)
        throw Invalid_input(where + "more than " + std::to_string(max_weights) + " weights");
      numbers.push_back(value);
    }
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

/// \ingroup PkgShapeInterpolationRef
/// Reads the key file at `path` (format of `parse_key_frames()`, messages prefixed with
/// `path`) into a path evaluated with `mode`.
/// \throws Invalid_input if the file cannot be opened or as `parse_key_frames()`.
inline Key_frame_path read_key_frame_path(const std::string& path,
                                          Key_interpolation mode = Key_interpolation::Catmull_rom)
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

#endif // SHAPE_INTERPOLATION_KEY_FRAME_PATH_H
