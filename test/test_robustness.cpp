// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Robustness suites: the fuzz corpora replayed through the harnesses' code paths
// (fuzz/Fuzz_input.h), regressions of what the fuzzers found, the mesh file readers on
// malformed and oversized files, concurrent use of one preprocessed interpolation (run
// under ThreadSanitizer in CI), and the messages and parsers of hostile input (numbers
// printed exactly, indices as written, byte-order marks, key-file separators, glTF frame
// times, the command line's numbers, control polygons of any size). Meshes as scanners and
// modelling programs write them are in test_io.cpp.

#include <boost/test/unit_test.hpp>

#include "../examples/Command_line.h"
#include "Mesh_file_checks.h"
#include "Test_helpers.h"
#include "fuzz/Fuzz_input.h"

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Shape_space/Control_polygon.h>
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
#include <Shape_interpolation/IO/Write_gltf.h>
#endif
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/Shape_space/Interpolation_cursor.h>
#include <Shape_interpolation/Shape_space/Key_frame_path.h>

#include <CGAL/IO/polygon_soup_io.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace SI = Shape_interpolation;
namespace SIP = Shape_interpolation::parameters;
namespace SF = Shape_interpolation::fuzz;

namespace {

typedef SF::Mesh Mesh;
typedef SI::Point_matrix Point_matrix;

const std::filesystem::path corpus_folder(SHAPE_INTERPOLATION_FUZZ_CORPUS);

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

SF::Outcome run_bytes(const std::vector<std::uint8_t>& bytes)
{
  return SF::run(bytes.data(), bytes.size());
}

} // namespace

// =======================================================================================
BOOST_AUTO_TEST_SUITE(fuzz_regressions)

// Every corpus file (seeds and the inputs of past findings) ends in an acceptable outcome:
// no exception other than Invalid_input and Numerical_failure, no non-finite frame.
BOOST_AUTO_TEST_CASE(corpus_replays_cleanly)
{
  std::size_t files = 0;
  for(const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(corpus_folder))
  {
    ++files;
    const std::string name = entry.path().filename().string();
    try
    {
      const SF::Outcome outcome = run_bytes(read_bytes(entry.path()));
      BOOST_TEST((outcome != SF::Outcome::Bad_result), name << ": " << SF::outcome_name(outcome));
      BOOST_TEST_MESSAGE(name << ": " << SF::outcome_name(outcome));
    }
    catch(const std::exception& e)
    {
      BOOST_ERROR(name << ": unexpected exception: " << e.what());
    }
  }
  BOOST_TEST(files >= 12u);
}

// Every file of the readers' corpus (seeds, and inputs that once failed) is read or refused
// with Invalid_input, never another exception or a mesh larger than its input.
BOOST_AUTO_TEST_CASE(readers_corpus_replays_cleanly)
{
  std::size_t files = 0;
  for(const std::filesystem::directory_entry& entry :
      std::filesystem::directory_iterator(corpus_folder.parent_path() / "readers_corpus"))
  {
    ++files;
    const std::vector<std::uint8_t> bytes = read_bytes(entry.path());
    try
    {
      const SF::Reader_outcome outcome = SF::run_reader(bytes.data(), bytes.size());
      BOOST_TEST_MESSAGE(entry.path().filename().string()
                         << ": " << (outcome == SF::Reader_outcome::Read ? "read" : "Invalid_input"));
    }
    catch(const std::exception& e)
    {
      BOOST_ERROR(entry.path().filename().string() << ": unexpected exception: " << e.what());
    }
  }
  BOOST_TEST(files >= 14u);
}

// The seeds end as their names say: valid pairs interpolate, bad files are refused by the
// reader or by the library.
BOOST_AUTO_TEST_CASE(seed_outcomes)
{
  const std::vector<std::pair<std::string, SF::Outcome> > expected{
    {"tetrahedron_pair", SF::Outcome::Interpolated},
    {"tetrahedron_t_1e6", SF::Outcome::Interpolated},
    {"tetrahedron_t_minus_1e6", SF::Outcome::Interpolated},
    {"strip_pair_wedge", SF::Outcome::Interpolated},
    {"strip_pair_obj_gauss_newton", SF::Outcome::Interpolated},
    {"strip_pair_tiny_t", SF::Outcome::Interpolated},
    {"octahedron_raw_t", SF::Outcome::Interpolated},
    {"grid_flat_to_rolled", SF::Outcome::Interpolated},
    {"degenerate_triangle", SF::Outcome::Interpolated},
    {"collapsed_pose", SF::Outcome::Interpolated},
    {"huge_coordinate", SF::Outcome::Interpolated},
    {"grid_scaled_1e45", SF::Outcome::Interpolated},
    {"grid_scaled_1e80", SF::Outcome::Invalid_input},
    {"other_combinatorics", SF::Outcome::Invalid_input},
    {"vertex_count", SF::Outcome::Invalid_input},
    {"quad", SF::Outcome::Interpolated},   // faces of 4 vertices and more are triangulated
    {"nan", SF::Outcome::Rejected},        // read_pose() refuses non-finite coordinates, as the library does
    {"nan_binary", SF::Outcome::Rejected}, // the reader refuses binary OFF
    {"non_manifold_edge", SF::Outcome::Rejected},
    {"huge_index", SF::Outcome::Rejected},
    {"truncated", SF::Outcome::Rejected}};
  for(const auto& e : expected)
  {
    const SF::Outcome outcome = run_bytes(read_bytes(corpus_folder / e.first));
    BOOST_TEST((outcome == e.second), e.first << ": " << SF::outcome_name(outcome) << ", expected "
                                              << SF::outcome_name(e.second));
  }
}

// Finding 1: a pose with a coordinate of 2.1e39 gave NaN frames with every refinement.
// Horn's quartic in closest_rotation_maximizing_trace() grows as |K|^4 (K, the covariance
// of the points, as their squared extent): it overflowed for extents beyond about 1e38.
// Every refinement method (option bits 0-1) must now give a finite frame.
BOOST_AUTO_TEST_CASE(huge_coordinate_every_refinement)
{
  std::vector<std::uint8_t> bytes = read_bytes(corpus_folder / "huge_coordinate");
  BOOST_TEST_REQUIRE(bytes.size() > 2u);
  for(std::uint8_t method = 0; method < 4; ++method)
  {
    bytes[0] = static_cast<std::uint8_t>((bytes[0] & ~3u) | method);
    const SF::Outcome outcome = run_bytes(bytes);
    BOOST_TEST((outcome == SF::Outcome::Interpolated), "method " << int(method) << ": " << SF::outcome_name(outcome));
  }
}

// Finding 2 (probing the range of finding 1 once fixed): poses scaled by 1e80 still gave
// NaN frames, as the dihedral angles multiply four coordinate differences. Coordinates are now limited to a
// magnitude of 1e50 (Invalid_input beyond); a grid scaled by 1e45 and extrapolated to
// t = 1e6 (seed grid_scaled_1e45) stays finite, one scaled by 1e80 is refused.
BOOST_AUTO_TEST_CASE(coordinate_magnitude_limit)
{
  std::vector<Mesh> poses(2);
  SI::make_triangle_strip(poses[0], 6, 0.3);
  SI::make_triangle_strip(poses[1], 6, -0.4);
  const Mesh::Vertex_index v(5);
  for(double z : {1e50, -1e50})
  {
    poses[1].point(v) = SF::Point(0, 0, z);
    const Point_matrix x = SI::Multiscale_interpolation<>(poses).interpolate({0.5, 0.5});
    BOOST_TEST(x.allFinite(), "z = " << z);
  }
  for(double z : {1.0000001e50, -1e51, 1e300})
  {
    poses[1].point(v) = SF::Point(0, 0, z);
    BOOST_CHECK_THROW(SI::Multiscale_interpolation<>{poses}, SI::Invalid_input);
  }
}

// The rotation maximising trace(R K) does not depend on the scale of K, down to tiny and
// up to huge scales, and is exactly the same under power-of-two scalings.
BOOST_AUTO_TEST_CASE(closest_rotation_is_scale_invariant)
{
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  Eigen::Matrix3d S; // symmetric positive definite: sum a_i a_i^T of points a_i
  S << 3, 0.2, -0.3, 0.2, 2, 0.4, -0.3, 0.4, 1.5;
  const Eigen::Matrix3d K = S * R.transpose(); // sum a_i (R a_i)^T: trace(Q K) is largest at Q = R
  const Eigen::Matrix3d reference = SI::closest_rotation_maximizing_trace(K);
  BOOST_TEST((reference - R).norm() < 1e-12);
  for(double scale : {1e-300, 1e-150, 1e-80, 1e80, 1e150, 1e300})
  {
    const Eigen::Matrix3d r = SI::closest_rotation_maximizing_trace(scale * K);
    BOOST_TEST(r.allFinite(), "scale " << scale);
    BOOST_TEST((r - reference).norm() < 1e-12, "scale " << scale);
  }
  for(int exponent : {-1000, -64, 64, 1000})
    BOOST_TEST((SI::closest_rotation_maximizing_trace(std::ldexp(1., exponent) * K) == reference),
               "2^" << exponent);
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(mesh_readers)

namespace {

// The points and triangles of `path` as the reader of its extension reads them, and
// read_pose() builds a mesh of as many vertices and faces from it.
SI::Triangle_soup read_soup(const std::string& path)
{
  SI::Triangle_soup soup;
  std::ifstream in(path, std::ios::binary);
  SI::internal::read_pose_file(in, std::filesystem::file_size(path), path, *SI::internal::pose_file_format(path),
                               soup);
  Mesh mesh;
  SI::read_pose(path, mesh);
  BOOST_TEST(num_vertices(mesh) == soup.points.size());
  BOOST_TEST(num_faces(mesh) == soup.triangles.size());
  return soup;
}

// The strip of two triangles every good file below holds.
const std::vector<std::array<double, 3> > strip_points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.5}};
const std::vector<std::array<std::size_t, 3> > strip_triangles{{0, 1, 2}, {1, 3, 2}};

void check_strip(const SI::Triangle_soup& soup, const std::string& name)
{
  BOOST_TEST((soup.points == strip_points), name);
  BOOST_TEST((soup.triangles == strip_triangles), name);
}

// `value` in `big_endian` or little-endian byte order.
template <class T>
std::string bytes_of(T value, bool big_endian)
{
  std::string bytes(sizeof(T), '\0');
  std::memcpy(&bytes[0], &value, sizeof(T));
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  if(big_endian == (first == 1))
    std::reverse(bytes.begin(), bytes.end());
  return bytes;
}

// The PLY header of the strip: vertices with a colour byte between x, y and z of three
// types, faces with a flag after the indices, and an element of lists the readers skip.
std::string strip_ply_header(const std::string& format)
{
  return "ply\nformat " + format +
         " 1.0\ncomment written by a test\nelement vertex 4\nproperty float x\nproperty uchar red\n"
         "property double y\nproperty short z_scaled\nproperty float z\nelement face 2\n"
         "property list uchar int vertex_indices\nproperty uchar flags\nelement edge 1\n"
         "property list ushort uint ends\nend_header\n";
}

std::string strip_binary_ply(bool big_endian)
{
  std::string ply = strip_ply_header(big_endian ? "binary_big_endian" : "binary_little_endian");
  for(const std::array<double, 3>& p : strip_points)
    ply += bytes_of(static_cast<float>(p[0]), big_endian) + bytes_of(std::uint8_t(7), big_endian) +
           bytes_of(p[1], big_endian) + bytes_of(std::int16_t(-2), big_endian) +
           bytes_of(static_cast<float>(p[2]), big_endian);
  for(const std::array<std::size_t, 3>& t : strip_triangles)
  {
    ply += bytes_of(std::uint8_t(3), big_endian);
    for(std::size_t v : t)
      ply += bytes_of(static_cast<std::int32_t>(v), big_endian);
    ply += bytes_of(std::uint8_t(1), big_endian);
  }
  return ply + bytes_of(std::uint16_t(2), big_endian) + bytes_of(std::uint32_t(0), big_endian) +
         bytes_of(std::uint32_t(1), big_endian);
}

// A binary little-endian PLY of one triangle whose face list count is `face_count`, and an
// element `extra` of one list of `extra_count` bytes.
std::string triangle_ply(std::uint32_t face_count, std::uint32_t extra_count)
{
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uint int vertex_indices\nelement extra 1\n"
                    "property list uint uchar data\nend_header\n";
  for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    ply += bytes_of(c, false);
  ply += bytes_of(face_count, false);
  for(std::int32_t v : {0, 1, 2})
    ply += bytes_of(v, false);
  return ply + bytes_of(extra_count, false);
}

} // namespace

// Counts beyond what the file can hold are refused before anything is allocated for them:
// a face of 3e8 vertices, 4e8 vertices in a 24-byte file, PLY lists of 3e8 and 4e9 items.
BOOST_AUTO_TEST_CASE(announced_counts_are_bounded_by_the_file_size)
{
  const test_helpers::Mesh_files files("mesh_readers");
  test_helpers::check_refused(files.write("huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n300000000 0 1 2\n"),
                {"line 6", "a face of 300000000 vertices"});
  test_helpers::check_refused(files.write("huge_counts.off", "OFF\n400000000 1 0\n0 0 0\n"),
                {"line 2", "400000000 vertices", "bytes"});
  test_helpers::check_refused(files.write("huge_face_list.ply", triangle_ply(300000000, 0)),
                {"a list of 300000000 items", "'face'", "bytes left"});
  test_helpers::check_refused(files.write("huge_face_list_4e9.ply", triangle_ply(4000000000u, 0)),
                {"a list of 4000000000 items", "'face'", "bytes left"});
  test_helpers::check_refused(files.write("huge_list.ply", triangle_ply(3, 300000000)),
                {"a list of 300000000 items", "'extra'", "bytes left"});
  test_helpers::check_refused(files.write("huge_list_4e9.ply", triangle_ply(3, 4000000000u)),
                {"a list of 4000000000 items", "bytes left"});
  test_helpers::check_refused(files.write("huge_element.ply", "ply\nformat binary_big_endian 1.0\nelement vertex 4000000000\n"
                                                "property double x\nproperty double y\nproperty double z\n"
                                                "end_header\n"),
                {"4000000000 elements 'vertex'", "bytes"});
  // The good triangle reads, with its extra element of 0 items.
  const SI::Triangle_soup soup = read_soup(files.write("triangle.ply", triangle_ply(3, 0)));
  BOOST_TEST(soup.points.size() == 3u);
  BOOST_TEST(soup.triangles.size() == 1u);
}

// A sparse file of NUL bytes is refused at its first bytes, naming the file; so is a text
// line longer than the readers take.
BOOST_AUTO_TEST_CASE(binary_bytes_and_long_lines_are_refused_early)
{
  const test_helpers::Mesh_files files("mesh_readers");
  for(const char* name : {"zeros.off", "zeros.obj", "zeros.ply"})
  {
    const std::string path = files.write(name, "");
    std::filesystem::resize_file(path, std::uintmax_t(1) << 30);
    test_helpers::check_refused(path, {std::string(name).find(".ply") != std::string::npos ? "not a PLY file" : "not a text file"});
  }
  test_helpers::check_refused(files.write("control.obj", "v 0 0 0\nv 1 0\x01 0\n"), {"not a text file", "0x01"});
  test_helpers::check_refused(files.write("long_line.obj", "v 0 0 0" + std::string(SI::internal::max_text_line + 10, ' ')),
                {"line 1", "longer than"});
  test_helpers::check_refused(files.write("long_header.ply", "ply\ncomment " + std::string(5000, 'c') + "\n"),
                {"line 2", "longer than"});
}

// Number tokens are all numbers, lines hold nothing more than their statement, and unknown
// statements are refused, each with the line.
BOOST_AUTO_TEST_CASE(strict_obj_and_off)
{
  const test_helpers::Mesh_files files("mesh_readers");
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  test_helpers::check_refused(files.write("real_index.obj", triangle + "f 2 4.5 3\n"), {"line 4", "'4.5'", "vertex reference"});
  test_helpers::check_refused(files.write("vertex_garbage.obj", "v 0 0 0 junk\n"), {"line 1", "'junk' is not a number"});
  test_helpers::check_refused(files.write("vertex_numbers.obj", "v 0 0 0 1 2\n"), {"line 1", "not 5 numbers"});
  test_helpers::check_refused(files.write("number_garbage.obj", "v 0 0 0x\n"), {"line 1", "'0x' is not a number"});
  test_helpers::check_refused(files.write("face_garbage.obj", triangle + "f 1 2 3 x\n"), {"line 4", "'x'"});
  test_helpers::check_refused(files.write("face_slashes.obj", triangle + "f 1/ 2 3\n"), {"line 4", "'1/'"});
  test_helpers::check_refused(files.write("segment.obj", triangle + "f 1 2\n"), {"face 0 has 2 vertices", "line 4"});
  test_helpers::check_refused(files.write("line.obj", triangle + "l 1 2\n"), {"line 4", "unknown statement 'l'"});
  test_helpers::check_refused(files.write("index_zero.obj", triangle + "f 0 1 2\n"), {"line 4", "vertex index '0'"});
  test_helpers::check_refused(files.write("before_first.obj", triangle + "f -4 1 2\n"), {"line 4", "vertex index '-4'"});
  test_helpers::check_refused(files.write("nan.obj", triangle + "v nan 0 0\nf 1 2 3\nf 2 4 3\n"),
                {"vertex 3 has a non-finite coordinate"});
  test_helpers::check_refused(files.write("overflow.obj", "v 0 0 1e400\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
                {"vertex 0 has a non-finite coordinate"});
  const std::string off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
  test_helpers::check_refused(files.write("vertex_garbage.off", "OFF\n3 1 0\n0 0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                {"line 3", "3 numbers, not 4"});
  test_helpers::check_refused(files.write("face_garbage.off", off + "3 0 1 2 junk\n"), {"line 6", "'junk' is not a number"});
  test_helpers::check_refused(files.write("real_index.off", off + "3 0 1.5 2\n"), {"line 6", "'1.5' is not a vertex index"});
  test_helpers::check_refused(files.write("trailing.off", off + "3 0 1 2\n3 0 1 2\n"), {"line 7", "after the last face"});
  test_helpers::check_refused(files.write("binary.off", "OFF BINARY\n"), {"binary OFF is not supported"});
  test_helpers::check_refused(files.write("mesh.stl", "solid\n"), {"unknown mesh file extension", ".obj, .off, .ply"});
}

// OBJ vertex references of every form, negative (relative) ones, the statements the
// reader skips, CRLF line ends and an upper-case extension.
BOOST_AUTO_TEST_CASE(obj_references_and_skipped_statements)
{
  const test_helpers::Mesh_files files("mesh_readers");
  check_strip(read_soup(files.write("strip.OBJ", "# a strip\r\nmtllib strip.mtl\r\no strip\r\n"
                                                 "v 0 0 0 1\r\nv 1 0 0\r\nv 0 1 0\r\nv 1 1 0.5\r\n"
                                                 "vt 0 0\r\nvn 0 0 1\r\nvp 0.5\r\ng top\r\ns 1\r\nusemtl red\r\n"
                                                 "f 1/1/1 2/1/1 3/1/1\r\n\r\nf -3//1 -1//1 -2//1 # comment\r\n")),
              "strip.OBJ");
  check_strip(read_soup(files.write("strip_t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.5\nf 1/1 2/2 3/3\nf 2 4 3")),
              "strip_t.obj");
  check_strip(read_soup(files.write("strip.off", "COFF # colours\n4 2 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n"
                                                 "0 1 0 0 0 1\n1 1 0.5 1 1 1 1\n3 0 1 2 255 0 0\n3 1 3 2\n")),
              "strip.off");
}

// PLY: ASCII and binary of both byte orders, with properties and elements to skip.
BOOST_AUTO_TEST_CASE(ply_encodings_and_extra_properties)
{
  const test_helpers::Mesh_files files("mesh_readers");
  std::string ascii = strip_ply_header("ascii");
  for(const std::array<double, 3>& p : strip_points)
    ascii += std::to_string(p[0]) + " 7 " + std::to_string(p[1]) + " -2 " + std::to_string(p[2]) + "\n";
  ascii += "3 0 1 2 1\n3 1 3 2 1\n2 0 1\n";
  check_strip(read_soup(files.write("ascii.ply", ascii)), "ascii.ply");
  const std::string little_endian = strip_binary_ply(false);
  check_strip(read_soup(files.write("little_endian.ply", little_endian)), "little_endian.ply");
  check_strip(read_soup(files.write("big_endian.ply", strip_binary_ply(true))), "big_endian.ply");
  test_helpers::check_refused(files.write("truncated.ply", little_endian.substr(0, little_endian.size() - 11)),
                {"the file ends in element 'face' 1 of 2"});
  test_helpers::check_refused(files.write("truncated_list.ply", little_endian.substr(0, little_endian.size() - 20)),
                {"a list of 3 items in element 'face' 1, more than the 3 bytes left hold"});
  test_helpers::check_refused(files.write("trailing.ply", strip_binary_ply(true) + "x"), {"1 bytes after the last element"});
  test_helpers::check_refused(files.write("ascii_garbage.ply", ascii + "junk\n"), {"content after the last element"});
  test_helpers::check_refused(files.write("no_faces.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                            "property float y\nend_header\n0 0\n"),
                {"no x, y and z"});
}

// The readers are cancellation checkpoints: a scope that asks to stop at once stops the
// reading of a text file (a checkpoint every 64 KiB) and of a binary PLY (every 65536 rows)
// with Cancelled; without it the same files are read.
BOOST_AUTO_TEST_CASE(reading_stops_when_cancelled)
{
  const int count = 70000; // more than 64 KiB of OBJ text and 65536 PLY rows
  std::string obj, ply = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(count) +
                         "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
                         "property list uchar int vertex_indices\nend_header\n";
  for(int i = 0; i < count; ++i)
  {
    obj += "v " + std::to_string(i) + " " + std::to_string(i % 2) + " 0\n";
    for(float c : {float(i), float(i % 2), 0.f})
      ply += bytes_of(c, false);
  }
  obj += "f 1 2 3\n";
  ply += std::string(1, '\3');
  for(std::int32_t v : {0, 1, 2})
    ply += bytes_of(v, false);
  const test_helpers::Mesh_files files("cancelled_reading");
  for(const std::string& path : {files.write("many.obj", obj), files.write("many.ply", ply)})
  {
    Mesh mesh;
    {
      const SI::Cancellation_scope scope([] { return true; });
      BOOST_CHECK_THROW(SI::read_pose(path, mesh), SI::Cancelled);
    }
    SI::read_pose(path, mesh);
    BOOST_TEST(num_vertices(mesh) == std::size_t(count), path);
  }
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(concurrency)

namespace {

std::vector<Mesh> tube_and_helix() { return test_helpers::tube_and_helix<Mesh>(); }

// Four threads interpolate two weights each with one interpolation, at the same time; the
// frames equal those of sequential calls bit for bit.
template <class NamedParameters>
void check_concurrent_frames(const std::vector<Mesh>& poses, const NamedParameters& np, const char* name)
{
  const SI::Multiscale_interpolation<> interpolation(poses, np);
  const std::array<double, 8> ts{0, 0.25, 0.5, 0.75, 1, -0.25, 1.25, 0.6};
  std::array<Point_matrix, 8> sequential, concurrent;
  for(std::size_t i = 0; i < ts.size(); ++i)
    sequential[i] = interpolation.interpolate({1 - ts[i], ts[i]});
  constexpr std::size_t threads = 4;
  std::vector<std::thread> workers;
  for(std::size_t k = 0; k < threads; ++k)
    workers.emplace_back([&, k] {
      for(std::size_t i = k; i < ts.size(); i += threads)
        concurrent[i] = interpolation.interpolate({1 - ts[i], ts[i]});
    });
  for(std::thread& w : workers)
    w.join();
  for(std::size_t i = 0; i < ts.size(); ++i)
  {
    BOOST_TEST(sequential[i].allFinite(), name << ", t = " << ts[i]);
    BOOST_TEST((concurrent[i] == sequential[i]), name << ", t = " << ts[i]);
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(default_refinement)
{
  check_concurrent_frames(tube_and_helix(), SIP::default_values(), "wedge+gauss-newton");
}

BOOST_AUTO_TEST_CASE(wedge)
{
  check_concurrent_frames(tube_and_helix(),
                          SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::Wedge)), "wedge");
}

BOOST_AUTO_TEST_CASE(localized_rounds)
{
  check_concurrent_frames(tube_and_helix(),
                          SIP::refinement_policy(
                            SI::Selectable_refinement(SI::Refinement_method::Wedge_then_localized_gauss_newton)),
                          "wedge+local-gauss-newton");
}

BOOST_AUTO_TEST_CASE(gauss_newton)
{
  check_concurrent_frames(tube_and_helix(),
                          SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::Gauss_newton)),
                          "gauss-newton");
}

// Cursors in several threads on one interpolation give the frames of one thread: jumps,
// moves and settle() share the interpolation's prepared refinement.
BOOST_AUTO_TEST_CASE(cursors)
{
  const SI::Multiscale_interpolation<> interpolation(tube_and_helix());
  auto drag = [&interpolation](std::vector<Point_matrix>& frames) {
    SI::Interpolation_cursor<SI::Multiscale_interpolation<> > cursor(interpolation);
    for(int m = 0; m <= 8; ++m)
      frames.push_back(cursor.move_to({0.8 - 0.05 * m, 0.2 + 0.05 * m}));
    frames.push_back(cursor.settle());
  };
  std::vector<Point_matrix> alone, first, second;
  drag(alone);
  std::thread t1(drag, std::ref(first)), t2(drag, std::ref(second));
  t1.join();
  t2.join();
  for(std::size_t i = 0; i < alone.size(); ++i)
  {
    BOOST_TEST((first[i] == alone[i]));
    BOOST_TEST((second[i] == alone[i]));
  }
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
BOOST_AUTO_TEST_SUITE(messages_and_parsing)

namespace {

// The message of the exception of type `Error` that `f()` throws (empty if it throws none).
template <class Error = SI::Invalid_input, class F>
std::string message_of(F&& f)
{
  try
  {
    f();
  }
  catch(const Error& e)
  {
    return e.what();
  }
  return std::string();
}

// Whether `message` holds `part`, reported with both.
void check_holds(const std::string& message, const std::string& part)
{
  BOOST_TEST(message.find(part) != std::string::npos, "'" << message << "' (expected '" << part << "')");
}

// The value std::from_chars reads from all of `text` (NaN if it reads less).
double read_back(const std::string& text)
{
  double value = 0;
  const std::from_chars_result r = std::from_chars(text.data(), text.data() + text.size(), value);
  return r.ptr == text.data() + text.size() ? value : std::numeric_limits<double>::quiet_NaN();
}

} // namespace

// Every number of a message reads back as the value it prints, and none is rounded into a
// value that looks valid: 1e7 + 1 is not "1e+07", 1e-300 not "0.000000".
BOOST_AUTO_TEST_CASE(numbers_in_messages_are_exact)
{
  for(double x : {10000001.0, -10000001.0, 0.1, 1.0 / 3, 1e-7, 1e-300, 5e-324, 1.7976931348623157e308, 0.0, 1e22})
  {
    const std::string text = SI::internal::exact_number(x);
    BOOST_TEST(read_back(text) == x, text);
    BOOST_TEST(text.find(' ') == std::string::npos, text);
  }
  BOOST_TEST(SI::internal::exact_number(10000001) == "10000001");
  BOOST_TEST(SI::internal::exact_number(0.1) == "0.1"); // the shortest form
  BOOST_TEST(SI::internal::exact_number(-0.0) == "-0");
  BOOST_TEST(SI::internal::exact_number(std::numeric_limits<double>::infinity()) == "inf");
  // The weights, the refinement settings and the key times print with it.
  const std::string weights = message_of([] { SI::check_weights({-10000000, 10000001}, 2); });
  check_holds(weights, "weight 2 is 10000001, outside the supported range [-1e7, 1e7]");
  const std::string sum = message_of([] { SI::check_weights({0.25, 0.75 + std::ldexp(1.0, -20)}, 2); });
  const std::size_t at = sum.find("sum to ") + 7;
  BOOST_TEST(read_back(sum.substr(at, sum.find(',', at) - at)) == 1 + std::ldexp(1.0, -20), sum);
  check_holds(message_of([] { SI::Selectable_refinement(SI::Refinement_method::Wedge, -1, -1e-300); }),
              "got -1e-300");
  check_holds(message_of([] { SI::Gauss_newton_refinement(5, 1e-9, SI::Cholesky_factorization::Simplicial, -1e-300); }),
              "got -1e-300");
  std::istringstream keys("0.1 1 0\n0.1 0 1\n");
  check_holds(message_of([&] { SI::parse_key_frames(keys, "k.keys"); }),
              "k.keys: line 2: time 0.1 is not after the previous key's time 0.1");
}

// A vertex index beyond every integer type is reported as the file writes it, never
// wrapped to a negative value; a PLY index beyond its type names the type's range.
BOOST_AUTO_TEST_CASE(huge_indices_are_reported_as_written)
{
  const test_helpers::Mesh_files files("messages_and_parsing");
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::string max64 = "18446744073709551615"; // 2^64 - 1
  test_helpers::check_refused(files.write("u64.obj", triangle + "f 1 2 " + max64 + "\n"),
                              {"line 4", "vertex index '" + max64 + "' refers to no vertex (3 so far)"});
  test_helpers::check_refused(files.write("minus_u64.obj", triangle + "f 1 2 -" + max64 + "\n"),
                              {"line 4", "vertex index '-" + max64 + "' refers to no vertex"});
  test_helpers::check_refused(files.write("u64.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 " + max64 + "\n"),
                              {"face 0 refers to vertex " + max64 + " of 3"});
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n"
                          "0 0 0\n1 0 0\n0 1 0\n3 0 1 ";
  test_helpers::check_refused(files.write("u64.ply", ply + max64 + "\n"),
                              {"line 13", "'" + max64 + "' is not a value of the property's type (an integer in [0, "
                                                        "4294967295])"});
  test_helpers::check_refused(files.write("u32.ply", ply + "4294967295\n"), {"face 0 refers to vertex 4294967295 of 3"});
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n";
  for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    binary += mesh_readers::bytes_of(c, false);
  binary += mesh_readers::bytes_of(std::uint8_t(3), false) + mesh_readers::bytes_of(std::uint32_t(0), false) +
            mesh_readers::bytes_of(std::uint32_t(1), false) + mesh_readers::bytes_of(std::uint32_t(4294967295u), false);
  test_helpers::check_refused(files.write("u32_binary.ply", binary), {"face 0 refers to vertex 4294967295 of 3"});
}

// A UTF-8 byte-order mark at the start of an OBJ, OFF or PLY file is skipped, and the file
// reads as without it; elsewhere, bytes that are not printable ASCII show as hex codes, and
// offsets stay those of the file.
BOOST_AUTO_TEST_CASE(byte_order_marks_and_invisible_bytes)
{
  const test_helpers::Mesh_files files("messages_and_parsing");
  const std::string bom = "\xef\xbb\xbf";
  mesh_readers::check_strip(
    mesh_readers::read_soup(files.write("bom.obj", bom + "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.5\nf 1 2 3\nf 2 4 3\n")),
    "bom.obj");
  mesh_readers::check_strip(
    mesh_readers::read_soup(files.write("bom.off", bom + "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n3 0 1 2\n3 1 3 2\n")),
    "bom.off");
  std::string ascii = mesh_readers::strip_ply_header("ascii");
  for(const std::array<double, 3>& p : mesh_readers::strip_points)
    ascii += std::to_string(p[0]) + " 7 " + std::to_string(p[1]) + " -2 " + std::to_string(p[2]) + "\n";
  ascii += "3 0 1 2 1\n3 1 3 2 1\n2 0 1\n";
  mesh_readers::check_strip(mesh_readers::read_soup(files.write("bom_ascii.ply", bom + ascii)), "bom_ascii.ply");
  mesh_readers::check_strip(mesh_readers::read_soup(files.write("bom_binary.ply", bom + mesh_readers::strip_binary_ply(true))),
                            "bom_binary.ply");
  // Not at the start, a mark is part of the statement, and shows.
  test_helpers::check_refused(files.write("inner_bom.obj", "v 0 0 0\n" + bom + "v 1 0 0\n"),
                              {"line 2", "unknown statement '\\xef\\xbb\\xbfv'"});
  test_helpers::check_refused(files.write("no_break_space.obj", "\xc2\xa0v 0 0 0\n"),
                              {"line 1", "unknown statement '\\xc2\\xa0v'"});
  test_helpers::check_refused(files.write("half_bom.ply", "\xef\xbbply\n"), {"not a PLY file"});
  test_helpers::check_refused(files.write("bom_binary.obj", bom + "v 0 0 0\n\x01"), {"byte 0x01 at offset 11"});
  BOOST_TEST(SI::internal::quote_token("a\tb") == "'a\\x09b'");
}

// Key files: every comma lies between two numbers, and a number is decimal, finite and
// all of its token; a bad line is named with its file and number.
BOOST_AUTO_TEST_CASE(key_file_separators_and_numbers)
{
  auto parse = [](const std::string& text) {
    return message_of([&] {
      std::istringstream in(text);
      SI::parse_key_frames(in, "k.keys");
    });
  };
  check_holds(parse("0 1 0\n1,,0 1\n"), "k.keys: line 2: an empty item between two commas");
  check_holds(parse("0 1 0\n1, ,0 1\n"), "k.keys: line 2: an empty item between two commas");
  check_holds(parse("0 1 0\n1 0 1,\n"), "k.keys: line 2: a comma after the last number");
  check_holds(parse("0 1 0\n1 0 1, # a comment\n"), "k.keys: line 2: a comma after the last number");
  check_holds(parse(",0 1 0\n"), "k.keys: line 1: a comma before the first number");
  check_holds(parse("0 1 0\n1 +-0.5 1.5\n"), "k.keys: line 2: '+-0.5' is not a number");
  check_holds(parse("0 1 0\n1 0x0 1\n"), "k.keys: line 2: '0x0' is not a number");
  std::istringstream good("0, 1 ,0\n1\t+0.5 ,0.5\n");
  const std::vector<SI::Key_frame> keys = SI::parse_key_frames(good, "k.keys");
  BOOST_REQUIRE(keys.size() == 2u);
  BOOST_TEST((keys[1].weights == std::vector<double>{0.5, 0.5}));
  // A single key is a constant path, and an error of a key file names it.
  const test_helpers::Mesh_files files("messages_and_parsing");
  const std::string one = files.write("one.keys", "2 0.25 0.75\n");
  const SI::Key_frame_path path = SI::read_key_frame_path(one);
  BOOST_TEST(path.number_of_keys() == 1u);
  BOOST_TEST((path.weights_at(-5) == path.weights_at(7)));
  BOOST_TEST((path.sample_times(3) == std::vector<double>{2, 2, 2}));
  const std::string close = files.write("close.keys", "0 10000000 -9999999\n1e-301 -9999999 10000000\n");
  BOOST_TEST(message_of([&] { SI::read_key_frame_path(close); }).rfind(close + ": key ", 0) == 0);
}

#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
// The glTF preconditions are checked before any frame exists, by check_glb_animation(),
// whose messages name a frame by its index and give its time in seconds; write_glb() says
// the same for the same times.
BOOST_AUTO_TEST_CASE(gltf_checks_before_the_frames)
{
  auto check = [](const std::vector<double>& times) {
    return message_of([&] { SI::check_glb_animation(3, 1, times); });
  };
  BOOST_TEST(check({0, 0.5, 1}).empty());
  check_holds(check({0, 0.5, 0.5}),
              "glTF export: the time of frame 2, 0.5 s, is not after that of frame 1, 0.5 s (frame times must increase "
              "strictly)");
  check_holds(check({0, 1e8, 1e8 + 1}),
              "the time of frame 2, 100000001 s, is not after that of frame 1, 1e+08 s, once both are rounded to float");
  check_holds(check({-0.25, 1}), "the time of frame 0, -0.25 s, is negative");
  check_holds(check({0, std::numeric_limits<double>::quiet_NaN()}), "the time of frame 1, nan s, is not finite");
  check_holds(check({0, 1e39}), "the time of frame 1, 1e+39 s, does not fit a float");
  check_holds(check({}), "no frames");
  check_holds(message_of([] { SI::check_glb_animation(0, 1, {0.0}); }), "no vertices");
  check_holds(message_of([] { SI::check_glb_animation(3, 0, {0.0}); }), "no faces");
  check_holds(message_of([] { SI::check_glb_animation(100000000, 1, {0.0, 1.0}); }), "exceed the 4 GB");
  const std::vector<std::array<int, 3> > faces{{0, 1, 2}};
  const std::vector<Point_matrix> frames(3, Point_matrix::Identity(3, 3));
  std::ostringstream out;
  BOOST_TEST(message_of([&] { SI::write_glb(out, faces, frames, {0, 0.5, 0.5}); }) == check({0, 0.5, 0.5}));
}
#endif

// The command line's numbers: decimal and all of the argument, without hex, inf, nan or
// white space; integers are digits.
BOOST_AUTO_TEST_CASE(command_line_numbers)
{
  using command_line::parse_integer;
  using command_line::parse_number;
  using command_line::Usage_error;
  for(const char* text : {"0.5", "-1e-3", "+2", ".5", "5.", "1E3", "-0"})
    BOOST_TEST(parse_number("--t", text) == read_back(text[0] == '+' ? text + 1 : text), text);
  for(const char* text : {"0x10", "0x1p-1", "inf", "-inf", "nan", "infinity", " 0.5", "0.5 ", "0.5\n", "", "+", "-",
                          "+-1", "++1", "1e400", "1,5", "1e", "e1"})
    check_holds(message_of<Usage_error>([&] { parse_number("--t", text); }),
                std::string("--t expects a finite number (decimal, without spaces), got '") + text + "'");
  BOOST_TEST(parse_integer("--seed", "4294967295", 0, 4294967295L) == 4294967295L);
  BOOST_TEST(parse_integer("--frames", "+16", 2, 100) == 16);
  for(const char* text : {"0x10", "1e1", "2.0", " 2", "2 ", "99999999999999999999", "1", "101", "-3", ""})
    check_holds(message_of<Usage_error>([&] { parse_integer("--frames", text, 2, 100); }),
                std::string("--frames expects an integer in [2, 100] (decimal digits, without spaces), got '") + text +
                  "'");
}

// Control polygons: the weights do not depend on the polygon's size (1e-300, 1, 1e300 or
// subnormal), they reproduce the query (sum of w_i corner_i) up to the bound of the query's
// distance, a query beyond it is refused instead of given NaN weights, many corners do not
// overflow, and the reason a polygon is refused is the real one.
BOOST_AUTO_TEST_CASE(control_polygons_of_any_size)
{
  typedef SI::Control_polygon<> Polygon;
  typedef Polygon::Point_2 Point_2;
  auto triangle = [](double s) { return Polygon({Point_2(0, 0), Point_2(3 * s, 0), Point_2(0, 3 * s)}); };
  const Polygon unit = triangle(1);
  const std::vector<Point_2> queries{Point_2(1, 1), Point_2(0.5, 2), Point_2(-2, 5), Point_2(4e5, -3e5)};
  for(double s : {1e-300, 1e300, std::ldexp(1.0, -1070), 0.75})
  {
    const Polygon scaled = triangle(s);
    for(const Point_2& q : queries)
    {
      const Point_2 sq(q.x() * s, q.y() * s);
      const std::vector<double> w = scaled.weights(sq), expected = unit.weights(q);
      BOOST_REQUIRE(w.size() == 3u);
      // Rounding differs with the size; its effect grows with the distance from the polygon.
      const double tolerance = 1e-14 * (1 + std::abs(q.x()) + std::abs(q.y()));
      for(std::size_t i = 0; i < 3; ++i)
        BOOST_TEST(std::abs(w[i] - expected[i]) <= tolerance * (1 + std::abs(expected[i])), "size " << s << ", " << q);
      BOOST_TEST(scaled.contains(sq) == unit.contains(q));
    }
  }
  BOOST_TEST(unit.weights(Point_2(1, 1))[0] == 1. / 3, boost::test_tools::tolerance(1e-14));
  // Far outside, the weights reproduce the query up to the bound, and beyond it the query
  // is refused: its weights would be of magnitude 1e6 and more.
  const double reach = Polygon::max_query_distance * 3;
  for(const Point_2& q : {Point_2(3 + reach, 0), Point_2(0, -reach), Point_2(-reach, 3 + reach)})
  {
    const std::vector<double> w = unit.weights(q);
    double sum = 0, x = 0, y = 0;
    for(std::size_t i = 0; i < 3; ++i)
    {
      BOOST_TEST(std::isfinite(w[i]));
      sum += w[i];
      x += w[i] * unit.corners()[i].x();
      y += w[i] * unit.corners()[i].y();
    }
    BOOST_TEST(std::abs(sum - 1) <= 1e-6);
    BOOST_TEST(std::abs(x - q.x()) <= 1e-6 * reach);
    BOOST_TEST(std::abs(y - q.y()) <= 1e-6 * reach);
  }
  for(const Point_2& q : {Point_2(1e200, 0), Point_2(0, -1e200), Point_2(3 + 1.01 * reach, 1), Point_2(1.7e308, 1e308)})
    check_holds(message_of([&] { unit.weights(q); }), "lies farther than 1e+06 times the control polygon's extent (3)");
  BOOST_TEST(!unit.contains(Point_2(1e300, 1e300)));
  std::vector<Point_2> circle;
  for(int i = 0; i < 2000; ++i)
    circle.emplace_back(std::cos(i * CGAL_PI / 1000), std::sin(i * CGAL_PI / 1000));
  const std::vector<double> round = Polygon(circle).weights(Point_2(0, 0));
  for(double w : round)
    BOOST_TEST(w == 1. / 2000, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(Polygon({Point_2(-1e308, -1e308), Point_2(1e308, -1e308), Point_2(0, 1e308)}).contains(Point_2(0, 0)));
  check_holds(message_of([] { Polygon({Point_2(1, 1), Point_2(1, 1), Point_2(1, 1)}); }), "they all lie at one point");
  check_holds(message_of([] { Polygon({Point_2(0, 0), Point_2(1, 1), Point_2(1, 0), Point_2(0, 1)}); }),
              "crossing sides");
}

BOOST_AUTO_TEST_SUITE_END()
