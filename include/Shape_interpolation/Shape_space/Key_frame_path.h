// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SHAPE_SPACE_KEY_FRAME_PATH_H
#define SHAPE_INTERPOLATION_SHAPE_SPACE_KEY_FRAME_PATH_H

/// \file Key_frame_path.h
/// Paths through shape space: weight vectors given at key times, evaluated at any time by
/// piecewise linear or Catmull-Rom interpolation, and a reader of key files.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Pose_weights.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <cstddef>
#include <istream>
#include <string>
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

// `x` with all the digits needed to read it back: exact_number(x).
std::string key_number(double x);

// The value of `token`, a number of a key file: all of it a decimal number (an optional '+'
// or '-', no hex, no white space), finite. \throws Invalid_input starting with `where`.
double key_file_number(const std::string& token, const std::string& where);

// The numbers of a line of a key file (its comment removed): tokens of `key_file_number()`
// separated by white space and/or commas, every comma between two numbers.
// \throws Invalid_input starting with `where` on a bad token, an empty item ("1,,0", a
//         comma first or last) or more than `max_weights` + 1 numbers.
std::vector<double> key_line_numbers(const std::string& line, const std::string& where, std::size_t max_weights);

// What is wrong with `key` (empty if nothing): `k` the expected number of weights,
// `previous_time` the time of the key before (null for the first key).
std::string key_problem(const Key_frame& key, std::size_t k, const double* previous_time);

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
  explicit Key_frame_path(std::vector<Key_frame> keys, Key_interpolation mode = Key_interpolation::Catmull_rom);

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
  std::vector<double> weights_at(double t) const;

  /// `n` evenly spaced times from `first_time()` to `last_time()`, both included (exactly);
  /// `{first_time()}` for n = 1.
  /// \throws Invalid_input if n = 0.
  std::vector<double> sample_times(std::size_t n) const;

  /// The weights at the `n` times of `sample_times(n)`: one weight vector per frame, ready
  /// for `Multiscale_interpolation::interpolate_frames()`.
  /// \throws Invalid_input if n = 0.
  std::vector<std::vector<double> > sample(std::size_t n) const;

private:
  void compute_tangents();

  std::vector<Key_frame> m_keys;
  Key_interpolation m_mode;
  std::vector<std::vector<double> > m_tangents; // m_i per key
};

/// \ingroup PkgShapeInterpolationRef
/// Reads keys from a text stream: one key per line, `time w1 w2 ... wk`, the numbers
/// (decimal, finite) separated by whitespace and/or commas, every comma between two numbers
/// (no empty item as in `1,,0`, no comma first or last on a line). Everything from `#` to the end of a line is a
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
std::vector<Key_frame> parse_key_frames(std::istream& in, const std::string& source = "keys");

/// \ingroup PkgShapeInterpolationRef
/// Reads the key file at `path` (format of `parse_key_frames()`, messages prefixed with
/// `path`) into a path evaluated with `mode`.
/// \throws Invalid_input if the file cannot be opened or as `parse_key_frames()`.
Key_frame_path read_key_frame_path(const std::string& path, Key_interpolation mode = Key_interpolation::Catmull_rom);

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Shape_space/impl/Key_frame_path_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_SHAPE_SPACE_KEY_FRAME_PATH_H
