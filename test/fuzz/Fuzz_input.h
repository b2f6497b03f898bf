// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// The input decoding and the runs of the fuzz harnesses (fuzz_interpolation.cpp,
// fuzz_readers.cpp), shared with the fuzz_regressions suite (test_robustness.cpp), which
// replays their corpora.
//
// Input layout of fuzz_interpolation:
//   byte 0       options: bits 0-1 the refinement (None, Wedge, Gauss_newton,
//                Wedge_then_gauss_newton), bits 2-3 its iterations (0, 1, 2 or the method's
//                default), bits 4-5 patches_per_node - 2, bits 6-7 registration_sweeps
//   byte 1       the weight t of the second pose (weights 1 - t, t): weight_table[b % 16],
//                or, for b == 0xff, the next 8 bytes as a double (native byte order,
//                finite and |t| <= 1e6, else the input is rejected)
//   the rest     two mesh texts split at the first `separator`; a text whose first word is
//                "ply" is read as PLY, one whose first word ends in "OFF" as OFF, any other
//                as OBJ.
// The meshes are read as the shape_interpolate program reads its files: read_pose()'s
// readers (IO/internal/Pose_file_readers.h), the soup turned into a Surface_mesh without
// reordering. The checks read_pose() makes before the library sees the soup (indices in
// range, an oriented manifold soup, every vertex in a face) are made here too; non-finite
// points are left to the library. A text the reader refuses rejects the input.
//
// Input layout of fuzz_readers: byte 0 % 4 picks the OBJ, OFF or PLY reader or
// parse_key_frames(); the rest is the text (or binary PLY) it reads.

#ifndef SHAPE_INTERPOLATION_TEST_FUZZ_INPUT_H
#define SHAPE_INTERPOLATION_TEST_FUZZ_INPUT_H

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/IO/internal/Pose_file_readers.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Shape_space/Key_frame_path.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace Shape_interpolation {
namespace fuzz {

typedef CGAL::Simple_cartesian<double>::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

/// Inputs of more bytes are rejected, and so are meshes of more vertices: each run stays fast.
constexpr std::size_t max_input_size = 4096;
constexpr std::size_t max_vertices = 300;
/// Separates the two mesh texts.
constexpr const char* separator = "\n===\n";
/// Raw weights beyond this magnitude are rejected: (1 - t) + t must still round to 1.
constexpr double max_weight = 1e6;
/// The weights t selected by byte 1: ordinary, extrapolating, huge and tiny ones.
constexpr std::array<double, 16> weight_table{0.5,  0,     1,      0.25,   -0.5, 1.5,  2,    -1,
                                              1e6,  -1e6,  1e-300, -1e-300, 1e-9, 1 - 1e-16, 10, -1e3};

/// The decoded input of one run.
struct Input
{
  Refinement_method refinement = Refinement_method::None;
  int refinement_iterations = 0;
  int patches_per_node = 2;
  int registration_sweeps = 0;
  double t = 0.5;
  std::array<std::string, 2> texts;
};

/// What one run ended with. `Bad_result` is a finding; the others are acceptable.
enum class Outcome
{
  Rejected,          ///< not decodable, or a text the reader (or a size cap) rejects
  Invalid_input,     ///< the library threw Shape_interpolation::Invalid_input
  Numerical_failure, ///< the library threw Shape_interpolation::Numerical_failure
  Interpolated,      ///< a finite frame
  Bad_result         ///< a frame with a non-finite coordinate or the wrong number of rows
};

inline const char* outcome_name(Outcome o)
{
  switch(o)
  {
  case Outcome::Rejected: return "rejected";
  case Outcome::Invalid_input: return "Invalid_input";
  case Outcome::Numerical_failure: return "Numerical_failure";
  case Outcome::Interpolated: return "interpolated";
  default: return "bad result";
  }
}

/// Splits `data` into options, weight and texts (see the layout above).
inline std::optional<Input> decode(const std::uint8_t* data, std::size_t size)
{
  if(size < 2 || size > max_input_size)
    return std::nullopt;
  Input in;
  const unsigned options = data[0];
  const Refinement_method methods[] = {Refinement_method::None, Refinement_method::Wedge,
                                       Refinement_method::Gauss_newton, Refinement_method::Wedge_then_gauss_newton};
  in.refinement = methods[options & 3u];
  const unsigned iterations = (options >> 2) & 3u;
  in.refinement_iterations =
    iterations < 3 ? static_cast<int>(iterations) : Selectable_refinement::default_iterations(in.refinement);
  in.patches_per_node = 2 + static_cast<int>((options >> 4) & 3u);
  in.registration_sweeps = static_cast<int>(options >> 6);

  std::size_t begin = 2;
  if(data[1] == 0xff)
  {
    if(size < 10)
      return std::nullopt;
    std::memcpy(&in.t, data + 2, sizeof(double));
    if(!std::isfinite(in.t) || std::abs(in.t) > max_weight)
      return std::nullopt;
    begin = 10;
  }
  else
    in.t = weight_table[data[1] % weight_table.size()];

  const std::string text(reinterpret_cast<const char*>(data) + begin, size - begin);
  const std::size_t split = text.find(separator);
  if(split == std::string::npos)
    return std::nullopt;
  in.texts[0] = text.substr(0, split);
  in.texts[1] = text.substr(split + std::strlen(separator));
  return in;
}

/// Reads one mesh text as shape_interpolate reads a file; nothing if the reader rejects it.
inline std::optional<Mesh> read_mesh(const std::string& text)
{
  std::string first_word;
  std::istringstream(text) >> first_word;
  const internal::Pose_file_format format =
    first_word == "ply" ? internal::Pose_file_format::ply
    : first_word.size() >= 3 && first_word.compare(first_word.size() - 3, 3, "OFF") == 0
      ? internal::Pose_file_format::off
      : internal::Pose_file_format::obj;
  Triangle_soup soup;
  std::istringstream is(text);
  Mesh mesh;
  std::size_t vertex_count = 0;
  try
  {
    internal::read_pose_file(is, text.size(), "mesh", format, soup);
    vertex_count = soup.points.size();
    if(vertex_count > max_vertices)
      return std::nullopt;
    triangle_soup_to_pose(soup, "mesh", mesh);
  }
  catch(const Shape_interpolation::Invalid_input&)
  {
    return std::nullopt;
  }
  if(num_vertices(mesh) != vertex_count)
    return std::nullopt;
  return mesh;
}

/// Decodes `data`, preprocesses the two poses and interpolates the frame of (1 - t, t).
/// Exceptions other than the library's documented ones propagate.
inline Outcome run(const std::uint8_t* data, std::size_t size)
{
  const std::optional<Input> in = decode(data, size);
  if(!in)
    return Outcome::Rejected;
  std::vector<Mesh> poses;
  for(const std::string& text : in->texts)
  {
    std::optional<Mesh> mesh = read_mesh(text);
    if(!mesh)
      return Outcome::Rejected;
    poses.push_back(std::move(*mesh));
  }
  try
  {
    const Multiscale_interpolation<> interpolation(
      poses, parameters::patches_per_node(in->patches_per_node)
               .registration_policy(Williams_bennamoun_registration(in->registration_sweeps))
               .refinement_policy(Selectable_refinement(in->refinement, in->refinement_iterations)));
    const Point_matrix x = interpolation.interpolate({1 - in->t, in->t});
    return x.rows() == static_cast<Eigen::Index>(num_vertices(poses[0])) && x.allFinite()
             ? Outcome::Interpolated
             : Outcome::Bad_result;
  }
  catch(const Shape_interpolation::Invalid_input&)
  {
    return Outcome::Invalid_input;
  }
  catch(const Shape_interpolation::Numerical_failure&)
  {
    return Outcome::Numerical_failure;
  }
}

/// What one run of fuzz_readers ended with: both are acceptable.
enum class Reader_outcome
{
  Read,         ///< the reader returned
  Invalid_input ///< the reader threw Shape_interpolation::Invalid_input
};

/// Runs the reader byte 0 picks on the rest of `data` (fuzz_readers' layout above); a read
/// mesh holding more points or triangles than the input has bytes throws std::logic_error.
/// Exceptions other than Invalid_input propagate.
inline Reader_outcome run_reader(const std::uint8_t* data, std::size_t size)
{
  if(size == 0) // no byte to pick the reader
    return Reader_outcome::Invalid_input;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::istringstream in(text);
  try
  {
    if(data[0] % 4 == 3)
    {
      parse_key_frames(in, "keys");
      return Reader_outcome::Read;
    }
    const internal::Pose_file_format formats[] = {internal::Pose_file_format::obj, internal::Pose_file_format::off,
                                                  internal::Pose_file_format::ply};
    Triangle_soup soup;
    internal::read_pose_file(in, text.size(), "mesh", formats[data[0] % 4], soup);
    if(soup.points.size() > text.size() || soup.triangles.size() > text.size())
      throw std::logic_error("a mesh larger than its input");
    return Reader_outcome::Read;
  }
  catch(const Shape_interpolation::Invalid_input&)
  {
    return Reader_outcome::Invalid_input;
  }
}

/// Runs `run()` for one input of the harness `harness` and traps (a finding) on any
/// exception it lets through, naming it on stderr.
template <class Run>
int guarded_fuzz_input(const char* harness, Run run)
{
  try
  {
    run();
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "%s: unexpected exception: %s\n", harness, e.what());
    __builtin_trap();
  }
  catch(...)
  {
    std::fprintf(stderr, "%s: unexpected exception of a non-standard type\n", harness);
    __builtin_trap();
  }
  return 0;
}

} // namespace fuzz
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_TEST_FUZZ_INPUT_H
