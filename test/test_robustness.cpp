// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Robustness suites: the fuzz corpus replayed through the harness's code path
// (fuzz/Fuzz_input.h), regressions of what the fuzzer found, and concurrent use of one
// preprocessed interpolation (run under ThreadSanitizer in CI).

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"
#include "fuzz/Fuzz_input.h"

#include <Shape_interpolation/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Rigid_motion.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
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
    {"quad", SF::Outcome::Invalid_input},
    {"nan_binary", SF::Outcome::Invalid_input},
    {"other_combinatorics", SF::Outcome::Invalid_input},
    {"vertex_count", SF::Outcome::Invalid_input},
    {"non_manifold_edge", SF::Outcome::Rejected},
    {"huge_index", SF::Outcome::Rejected},
    {"nan", SF::Outcome::Rejected}, // CGAL's text readers do not parse "nan"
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
    const Point_matrix x = SI::Multiscale_interpolation<Mesh>(poses).interpolate({0.5, 0.5});
    BOOST_TEST(x.allFinite(), "z = " << z);
  }
  for(double z : {1.0000001e50, -1e51, 1e300})
  {
    poses[1].point(v) = SF::Point(0, 0, z);
    BOOST_CHECK_THROW(SI::Multiscale_interpolation<Mesh>{poses}, SI::Invalid_input);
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
BOOST_AUTO_TEST_SUITE(concurrency)

namespace {

std::vector<Mesh> tube_and_helix() { return test_helpers::tube_and_helix<Mesh>(); }

// Four threads interpolate two weights each with one interpolation, at the same time; the
// frames equal those of sequential calls bit for bit.
template <class NamedParameters>
void check_concurrent_frames(const std::vector<Mesh>& poses, const NamedParameters& np, const char* name)
{
  const SI::Multiscale_interpolation<Mesh> interpolation(poses, np);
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
  check_concurrent_frames(tube_and_helix(), SIP::refinement(SI::Refinement_method::Wedge), "wedge");
}

BOOST_AUTO_TEST_CASE(localized_rounds)
{
  check_concurrent_frames(tube_and_helix(), SIP::refinement(SI::Refinement_method::Wedge_then_localized_gauss_newton),
                          "wedge+local-gauss-newton");
}

BOOST_AUTO_TEST_CASE(gauss_newton)
{
  check_concurrent_frames(tube_and_helix(), SIP::refinement(SI::Refinement_method::Gauss_newton), "gauss-newton");
}

BOOST_AUTO_TEST_SUITE_END()
