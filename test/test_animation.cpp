// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Suites `key_frames` (Key_frame_path.h: linear and Catmull-Rom paths through shape space,
// the key-file parser), when TinyGLTF is available `gltf_export` (IO/Write_gltf.h: animated
// .glb files read back with TinyGLTF), `coherent_paths` (Interpolation_path.h) and
// `cursor` (Interpolation_cursor.h).

#include <boost/test/unit_test.hpp>

#include "Test_helpers.h"

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Shape_space/Interpolation_cursor.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>
#include <Shape_interpolation/Shape_space/Key_frame_path.h>
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
#include <Shape_interpolation/IO/Write_gltf.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#endif

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace SI = Shape_interpolation;
namespace fs = std::filesystem;

namespace {

SI::Key_frame key(double time, std::vector<double> weights)
{
  SI::Key_frame k;
  k.time = time;
  k.weights = std::move(weights);
  return k;
}

// Four keys of three weights at non-uniform times.
std::vector<SI::Key_frame> four_keys()
{
  return {key(0, {1, 0, 0}), key(0.5, {0.2, 0.8, 0}), key(2, {0, 0.3, 0.7}), key(2.25, {0.5, -0.25, 0.75})};
}

double sum(const std::vector<double>& w)
{
  double s = 0;
  for(double x : w)
    s += x;
  return s;
}

std::vector<SI::Key_frame> parse(const std::string& text)
{
  std::istringstream in(text);
  return SI::parse_key_frames(in, "test.keys");
}

// The message of the Invalid_input thrown by parsing `text` (empty if none is thrown).
std::string parse_error(const std::string& text)
{
  try
  {
    parse(text);
  }
  catch(const SI::Invalid_input& e)
  {
    return e.what();
  }
  return std::string();
}

bool throws_invalid_input(const std::vector<SI::Key_frame>& keys)
{
  try
  {
    SI::Key_frame_path path(keys);
  }
  catch(const SI::Invalid_input&)
  {
    return true;
  }
  return false;
}

// A file name in the temporary folder unique to this process.
std::string temporary_path(const std::string& name)
{
  return (fs::temp_directory_path() / ("shape_interpolation_" + std::to_string(::getpid()) + "_" + name)).string();
}

} // namespace

BOOST_AUTO_TEST_SUITE(key_frames)

BOOST_AUTO_TEST_CASE(both_modes_reproduce_the_keys)
{
  for(SI::Key_interpolation mode : {SI::Key_interpolation::Linear, SI::Key_interpolation::Catmull_rom})
  {
    const SI::Key_frame_path path(four_keys(), mode);
    BOOST_TEST(path.number_of_keys() == 4u);
    BOOST_TEST(path.number_of_weights() == 3u);
    BOOST_TEST(path.first_time() == 0.);
    BOOST_TEST(path.last_time() == 2.25);
    for(const SI::Key_frame& k : four_keys())
    {
      const std::vector<double> w = path.weights_at(k.time);
      BOOST_TEST(w == k.weights, boost::test_tools::per_element());
    }
  }
}

BOOST_AUTO_TEST_CASE(weights_sum_to_one_everywhere)
{
  for(SI::Key_interpolation mode : {SI::Key_interpolation::Linear, SI::Key_interpolation::Catmull_rom})
  {
    const SI::Key_frame_path path(four_keys(), mode);
    for(int i = 0; i <= 1000; ++i)
    {
      const double t = -0.5 + 3.25 * i / 1000.0;
      const std::vector<double> w = path.weights_at(t);
      BOOST_TEST(w.size() == 3u);
      BOOST_TEST(std::abs(sum(w) - 1) < 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(linear_values_between_keys)
{
  const SI::Key_frame_path path({key(0, {1, 0}), key(2, {0, 1}), key(3, {0.5, 0.5})}, SI::Key_interpolation::Linear);
  BOOST_TEST((path.interpolation() == SI::Key_interpolation::Linear));
  std::vector<double> w = path.weights_at(0.5);
  BOOST_TEST(w[0] == 0.75, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(w[1] == 0.25, boost::test_tools::tolerance(1e-15));
  w = path.weights_at(2.5); // midpoint of the second segment
  BOOST_TEST(w[0] == 0.25, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(w[1] == 0.75, boost::test_tools::tolerance(1e-15));
}

// Keys (0: 1,0), (1: 0,1), (2: 1,0): tangents of the second weight 1, 0, -1; at t = 0.5
// h00 = h01 = 0.5, h10 = 0.125, h11 = -0.125, so w = 0.125 + 0.5 = 0.625.
BOOST_AUTO_TEST_CASE(catmull_rom_known_value)
{
  const SI::Key_frame_path path({key(0, {1, 0}), key(1, {0, 1}), key(2, {1, 0})});
  BOOST_TEST((path.interpolation() == SI::Key_interpolation::Catmull_rom));
  const std::vector<double> w = path.weights_at(0.5);
  BOOST_TEST(w[1] == 0.625, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(w[0] == 0.375, boost::test_tools::tolerance(1e-15));
  // Symmetric about t = 1.
  BOOST_TEST(path.weights_at(1.5)[1] == 0.625, boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(catmull_rom_on_collinear_keys_is_linear)
{
  // Weights linear in t at non-uniform key times: w(t) = (1 - t/4, t/4 - 0.5, 0.5).
  std::vector<SI::Key_frame> keys;
  for(double t : {0.0, 1.0, 1.25, 3.0, 4.0})
    keys.push_back(key(t, {1 - t / 4, t / 4 - 0.5, 0.5}));
  const SI::Key_frame_path cubic(keys, SI::Key_interpolation::Catmull_rom);
  const SI::Key_frame_path linear(keys, SI::Key_interpolation::Linear);
  for(int i = 0; i <= 400; ++i)
  {
    const double t = 4.0 * i / 400;
    const std::vector<double> a = cubic.weights_at(t), b = linear.weights_at(t);
    for(int j = 0; j < 3; ++j)
      BOOST_TEST(std::abs(a[j] - b[j]) < 1e-14);
    BOOST_TEST(std::abs(b[0] - (1 - t / 4)) < 1e-14);
  }
  // Two keys: Catmull-Rom is linear too.
  const SI::Key_frame_path two({key(1, {1, 0}), key(3, {0, 1})});
  BOOST_TEST(two.weights_at(1.5)[1] == 0.25, boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(times_are_clamped)
{
  for(SI::Key_interpolation mode : {SI::Key_interpolation::Linear, SI::Key_interpolation::Catmull_rom})
  {
    const SI::Key_frame_path path(four_keys(), mode);
    BOOST_TEST(path.weights_at(-10) == four_keys().front().weights, boost::test_tools::per_element());
    BOOST_TEST(path.weights_at(1e300) == four_keys().back().weights, boost::test_tools::per_element());
    BOOST_CHECK_THROW(path.weights_at(std::numeric_limits<double>::quiet_NaN()), SI::Invalid_input);
    BOOST_CHECK_THROW(path.weights_at(std::numeric_limits<double>::infinity()), SI::Invalid_input);
  }
  const SI::Key_frame_path constant({key(5, {0.25, 0.75})});
  BOOST_TEST(constant.weights_at(0)[1] == 0.75);
  BOOST_TEST(constant.weights_at(7)[1] == 0.75);
  BOOST_TEST(constant.sample(3).size() == 3u);
}

BOOST_AUTO_TEST_CASE(sampling_is_even_over_the_keys)
{
  SI::Key_frame_path path({key(1, {1, 0}), key(2, {0.5, 0.5}), key(3, {0, 1})}, SI::Key_interpolation::Linear);
  const std::vector<double> times = path.sample_times(5);
  BOOST_TEST(times.size() == 5u);
  BOOST_TEST(times.front() == 1.);
  BOOST_TEST(times.back() == 3.);
  for(int i = 0; i < 5; ++i)
    BOOST_TEST(times[i] == 1 + 0.5 * i, boost::test_tools::tolerance(1e-15));
  const std::vector<std::vector<double> > frames = path.sample(5);
  BOOST_TEST(frames.size() == 5u);
  BOOST_TEST(frames[1][1] == 0.25, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(frames[4][1] == 1.);
  BOOST_TEST(path.sample_times(1).size() == 1u);
  BOOST_CHECK_THROW(path.sample(0), SI::Invalid_input);
  path.set_interpolation(SI::Key_interpolation::Catmull_rom);
  BOOST_TEST((path.interpolation() == SI::Key_interpolation::Catmull_rom));
  BOOST_TEST(std::string(SI::key_interpolation_name(SI::Key_interpolation::Catmull_rom)) == "catmull-rom");
  BOOST_TEST(std::string(SI::key_interpolation_name(SI::Key_interpolation::Linear)) == "linear");
}

// Key times that span nearly the largest double: the sample times stay finite, increase,
// and end at the last key, in both modes; so do the weights there.
BOOST_AUTO_TEST_CASE(sampling_spans_up_to_the_largest_double)
{
  const double largest = std::numeric_limits<double>::max();
  for(SI::Key_interpolation mode : {SI::Key_interpolation::Linear, SI::Key_interpolation::Catmull_rom})
    for(const std::vector<double>& ends : {std::vector<double>{0, 1e308}, std::vector<double>{0, 1, largest},
                                           std::vector<double>{-largest / 2, largest / 2}})
    {
      std::vector<SI::Key_frame> keys;
      for(std::size_t k = 0; k < ends.size(); ++k)
        keys.push_back(key(ends[k], k % 2 == 0 ? std::vector<double>{1, 0} : std::vector<double>{0, 1}));
      const SI::Key_frame_path path(keys, mode);
      const std::vector<double> times = path.sample_times(30);
      BOOST_TEST(times.front() == ends.front());
      BOOST_TEST(times.back() == ends.back());
      for(std::size_t i = 1; i < times.size(); ++i)
        BOOST_TEST((std::isfinite(times[i]) && times[i] > times[i - 1]), "sample " << i << ": " << times[i]);
      for(const std::vector<double>& w : path.sample(30))
        BOOST_TEST((std::isfinite(w[0]) && std::isfinite(w[1])));
    }
}

BOOST_AUTO_TEST_CASE(parser_accepts_comments_blank_lines_and_commas)
{
  const std::vector<SI::Key_frame> keys = parse("# time tube helix\n"
                                                "\n"
                                                "0 1 0   # start\n"
                                                "   \t\n"
                                                "0.5, 0.75,0.25\r\n"
                                                "+1e0\t0 , 1\n"
                                                "#  the end");
  BOOST_TEST(keys.size() == 3u);
  BOOST_TEST(keys[1].time == 0.5);
  BOOST_TEST(keys[1].weights[0] == 0.75);
  BOOST_TEST(keys[1].weights[1] == 0.25);
  BOOST_TEST(keys[2].time == 1.);
  BOOST_TEST(keys[2].weights[1] == 1.);
  // Three poses.
  BOOST_TEST(parse("0 0.2 0.3 0.5\n2 0 0 1\n")[0].weights.size() == 3u);
}

BOOST_AUTO_TEST_CASE(parser_names_the_bad_line)
{
  const struct
  {
    const char* text;
    const char* message;
  } cases[] = {
    {"0 1 0\n\n1 abc 0\n", "test.keys: line 3: 'abc' is not a number"},
    {"# c\n0 1 0\n1 0.5\n", "test.keys: line 3: expected a time and at least 2 weights, got 2 numbers"},
    {"0 1\n", "test.keys: line 1: expected a time and at least 2 weights, got 2 numbers"},
    {"0 1 0\n1 0.5 0.6\n", "test.keys: line 2: the weights sum to"},
    {"0 1 0\n# x\n1 0 0 1\n", "test.keys: line 3: 3 weights, but the key on line 1 has 2"},
    {"0 1 0\n1 0 1\n1 0.5 0.5\n", "test.keys: line 3: time 1 is not after the previous key's time 1"},
    {"0 1 0\n2 0 1\n1 0.5 0.5\n", "test.keys: line 3: time 1 is not after"},
    {"0 nan 1\n", "test.keys: line 1: 'nan' is not a finite number"},
    {"0 1 0\n1 0 inf\n", "test.keys: line 2: 'inf' is not a finite number"},
    {"1e999 1 0\n", "test.keys: line 1: '1e999' is out of range"},
    {"0 1 0\n1 0;1\n", "test.keys: line 2: '0;1' is not a number"},
    {"0 1 0\n1 0 1 x\n", "test.keys: line 2: 'x' is not a number"},
    {"# only comments\n\n", "test.keys: no keys"},
    {"", "test.keys: no keys"},
  };
  for(const auto& c : cases)
  {
    const std::string message = parse_error(c.text);
    BOOST_TEST_INFO("input: " << c.text);
    BOOST_TEST(message.find(c.message) == 0, "'" << message << "' does not start with '" << c.message << "'");
  }
}

// The parser bounds what a file can make it hold, and quotes at most 40 characters of a token.
BOOST_AUTO_TEST_CASE(parser_bounds_keys_weights_and_quotes)
{
  std::string many;
  for(int i = 0; i <= 100000; ++i)
    many += std::to_string(i) + " 0.5 0.5\n";
  BOOST_TEST(parse_error(many) == "test.keys: line 100001: more than 100000 keys");
  std::string wide = "0";
  for(int i = 0; i < 10001; ++i)
    wide += " 0";
  BOOST_TEST(parse_error(wide + "\n").find("more than 10000 weights") != std::string::npos);
  const std::string message = parse_error("0 1 " + std::string(5000, 'x') + "\n");
  BOOST_TEST(message.find("is not a number") != std::string::npos);
  BOOST_TEST(message.size() < 100u, message.size());
}

BOOST_AUTO_TEST_CASE(key_files)
{
  const std::string file = temporary_path("path.keys");
  {
    std::ofstream out(file);
    out << "# test\n0 1 0\n1 0 1\n";
  }
  const SI::Key_frame_path path = SI::read_key_frame_path(file, SI::Key_interpolation::Linear);
  BOOST_TEST(path.number_of_keys() == 2u);
  BOOST_TEST(path.weights_at(0.25)[1] == 0.25);
  {
    std::ofstream out(file);
    out << "0 1 0\n1 0 x\n";
  }
  try
  {
    SI::read_key_frame_path(file);
    BOOST_ERROR("a bad key file was accepted");
  }
  catch(const SI::Invalid_input& e)
  {
    BOOST_TEST(std::string(e.what()).find(file + ": line 2: 'x'") == 0);
  }
  fs::remove(file);
  BOOST_CHECK_THROW(SI::read_key_frame_path(file), SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(bad_keys_throw)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(throws_invalid_input({}));
  BOOST_TEST(throws_invalid_input({key(0, {1})}));                       // one weight
  BOOST_TEST(throws_invalid_input({key(0, {1, 0}), key(1, {0, 0, 1})})); // sizes differ
  BOOST_TEST(throws_invalid_input({key(0, {0.5, 0.6})}));                // sum 1.1
  BOOST_TEST(throws_invalid_input({key(0, {1, 0}), key(0, {0, 1})}));    // equal times
  BOOST_TEST(throws_invalid_input({key(1, {1, 0}), key(0, {0, 1})}));    // decreasing
  BOOST_TEST(throws_invalid_input({key(nan, {1, 0})}));
  BOOST_TEST(throws_invalid_input({key(0, {nan, 1})}));
  BOOST_TEST(throws_invalid_input({key(-1e308, {1, 0}), key(1e308, {0, 1})})); // span overflows
  BOOST_TEST(!throws_invalid_input({key(0, {0.1, 0.2, 0.7}), key(1, {1.5, -0.5, 0})}));
  try
  {
    SI::Key_frame_path path({key(0, {1, 0}), key(1, {0, 1}), key(1, {0, 1})});
    BOOST_ERROR("equal times were accepted");
  }
  catch(const SI::Invalid_input& e)
  {
    BOOST_TEST(std::string(e.what()).find("key 3:") == 0);
  }
}

BOOST_AUTO_TEST_SUITE_END()

#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF

namespace {

// The float values of a float accessor, tightly packed or strided.
std::vector<float> accessor_floats(const tinygltf::Model& model, int index)
{
  const tinygltf::Accessor& a = model.accessors.at(static_cast<std::size_t>(index));
  BOOST_REQUIRE(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT);
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  const tinygltf::BufferView& view = model.bufferViews.at(static_cast<std::size_t>(a.bufferView));
  const tinygltf::Buffer& buffer = model.buffers.at(static_cast<std::size_t>(view.buffer));
  const std::size_t stride = view.byteStride ? view.byteStride : 4u * static_cast<std::size_t>(components);
  std::vector<float> out;
  for(std::size_t i = 0; i < a.count; ++i)
    for(int c = 0; c < components; ++c)
    {
      const std::size_t offset = view.byteOffset + a.byteOffset + i * stride + 4u * static_cast<std::size_t>(c);
      BOOST_REQUIRE(offset + 4 <= buffer.data.size());
      float f;
      std::memcpy(&f, buffer.data.data() + offset, 4);
      out.push_back(f);
    }
  return out;
}

tinygltf::Model load(const std::string& file)
{
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  const bool ok = loader.LoadBinaryFromFile(&model, &error, &warning, file, tinygltf::REQUIRE_ALL);
  BOOST_TEST(error.empty(), error);
  BOOST_TEST(warning.empty(), warning);
  BOOST_REQUIRE(ok);
  return model;
}

// Five frames of a small tube -> helix interpolation.
struct Five_frames
{
  Five_frames()
  {
    const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 16, 1);
    const SI::Multiscale_interpolation<test_helpers::Mesh> interpolation(poses);
    faces = interpolation.connectivity().faces();
    const SI::Key_frame_path path({key(0, {1, 0}), key(2, {0, 1})});
    times = path.sample_times(5);
    frames = interpolation.interpolate_frames(path.sample(5));
  }
  std::vector<std::array<int, 3> > faces;
  std::vector<SI::Point_matrix> frames;
  std::vector<double> times;
};

} // namespace

BOOST_AUTO_TEST_SUITE(gltf_export)

BOOST_AUTO_TEST_CASE(frames_read_back_as_morph_targets)
{
  const Five_frames data;
  const std::size_t nf = data.frames.size(), nv = static_cast<std::size_t>(data.frames[0].rows());
  const std::string file = temporary_path("frames.glb");
  SI::write_glb(file, data.faces, data.frames, data.times);
  const tinygltf::Model model = load(file);
  fs::remove(file);

  BOOST_TEST(model.asset.version == "2.0");
  BOOST_REQUIRE(model.scenes.size() == 1u);
  BOOST_REQUIRE(model.nodes.size() == 1u);
  BOOST_TEST(model.nodes[0].mesh == 0);
  BOOST_REQUIRE(model.meshes.size() == 1u);
  const tinygltf::Mesh& mesh = model.meshes[0];
  BOOST_REQUIRE(mesh.primitives.size() == 1u);
  const tinygltf::Primitive& primitive = mesh.primitives[0];
  BOOST_TEST(primitive.mode == TINYGLTF_MODE_TRIANGLES);

  // Indices.
  const tinygltf::Accessor& indices = model.accessors.at(static_cast<std::size_t>(primitive.indices));
  BOOST_TEST(indices.count == 3 * data.faces.size());
  BOOST_TEST(indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  {
    const tinygltf::BufferView& view = model.bufferViews.at(static_cast<std::size_t>(indices.bufferView));
    const tinygltf::Buffer& buffer = model.buffers.at(static_cast<std::size_t>(view.buffer));
    for(std::size_t i = 0; i < indices.count; ++i)
    {
      std::uint32_t v;
      std::memcpy(&v, buffer.data.data() + view.byteOffset + indices.byteOffset + 4 * i, 4);
      BOOST_REQUIRE(v == static_cast<std::uint32_t>(data.faces[i / 3][i % 3]));
    }
  }

  // Base positions with exact bounds, unit normals.
  const int position = primitive.attributes.at("POSITION");
  const tinygltf::Accessor& base_accessor = model.accessors.at(static_cast<std::size_t>(position));
  BOOST_TEST(base_accessor.count == nv);
  BOOST_TEST(base_accessor.type == TINYGLTF_TYPE_VEC3);
  const std::vector<float> base = accessor_floats(model, position);
  BOOST_REQUIRE(base_accessor.minValues.size() == 3u);
  BOOST_REQUIRE(base_accessor.maxValues.size() == 3u);
  for(int c = 0; c < 3; ++c)
  {
    float lo = base[static_cast<std::size_t>(c)], hi = lo;
    for(std::size_t v = 0; v < nv; ++v)
    {
      lo = std::min(lo, base[3 * v + static_cast<std::size_t>(c)]);
      hi = std::max(hi, base[3 * v + static_cast<std::size_t>(c)]);
    }
    BOOST_TEST(base_accessor.minValues[static_cast<std::size_t>(c)] == static_cast<double>(lo));
    BOOST_TEST(base_accessor.maxValues[static_cast<std::size_t>(c)] == static_cast<double>(hi));
  }
  const std::vector<float> normals = accessor_floats(model, primitive.attributes.at("NORMAL"));
  BOOST_REQUIRE(normals.size() == 3 * nv);
  for(std::size_t v = 0; v < nv; ++v)
    BOOST_TEST(std::abs(std::hypot(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]) - 1) < 1e-6);

  // One morph target per frame after the first: base + displacement = the frame.
  BOOST_REQUIRE(primitive.targets.size() == nf - 1);
  BOOST_REQUIRE(mesh.weights.size() == nf - 1);
  for(double w : mesh.weights)
    BOOST_TEST(w == 0.);
  const double scale = data.frames[0].cwiseAbs().maxCoeff() + data.frames.back().cwiseAbs().maxCoeff();
  for(std::size_t t = 0; t + 1 < nf; ++t)
  {
    BOOST_REQUIRE(primitive.targets[t].count("POSITION") == 1u);
    BOOST_TEST(primitive.targets[t].count("NORMAL") == 1u);
    const tinygltf::Accessor& a = model.accessors.at(static_cast<std::size_t>(primitive.targets[t].at("POSITION")));
    BOOST_TEST(a.count == nv);
    BOOST_TEST(a.minValues.size() == 3u);
    BOOST_TEST(a.maxValues.size() == 3u);
    const std::vector<float> d = accessor_floats(model, primitive.targets[t].at("POSITION"));
    double error = 0;
    for(std::size_t v = 0; v < nv; ++v)
      for(int c = 0; c < 3; ++c)
      {
        const std::size_t i = 3 * v + static_cast<std::size_t>(c);
        BOOST_REQUIRE(d[i] >= a.minValues[static_cast<std::size_t>(c)]);
        BOOST_REQUIRE(d[i] <= a.maxValues[static_cast<std::size_t>(c)]);
        const float shown = base[i] + d[i];
        error = std::max(error, std::abs(static_cast<double>(shown) - data.frames[t + 1](static_cast<Eigen::Index>(v), c)));
      }
    BOOST_TEST(error <= 4 * std::numeric_limits<float>::epsilon() * scale, "target " << t << ": error " << error);
  }

  // The STEP animation of the node's weights: frame i shows target i - 1 alone.
  BOOST_REQUIRE(model.animations.size() == 1u);
  const tinygltf::Animation& animation = model.animations[0];
  BOOST_REQUIRE(animation.channels.size() == 1u);
  BOOST_REQUIRE(animation.samplers.size() == 1u);
  BOOST_TEST(animation.channels[0].target_node == 0);
  BOOST_TEST(animation.channels[0].target_path == "weights");
  const tinygltf::AnimationSampler& sampler = animation.samplers[static_cast<std::size_t>(animation.channels[0].sampler)];
  BOOST_TEST(sampler.interpolation == "STEP");
  const tinygltf::Accessor& input = model.accessors.at(static_cast<std::size_t>(sampler.input));
  const tinygltf::Accessor& output = model.accessors.at(static_cast<std::size_t>(sampler.output));
  BOOST_TEST(input.count == nf);
  BOOST_TEST(output.count == nf * (nf - 1));
  BOOST_TEST(input.minValues.size() == 1u);
  BOOST_TEST(input.maxValues.size() == 1u);
  const std::vector<float> times = accessor_floats(model, sampler.input);
  for(std::size_t i = 0; i < nf; ++i)
    BOOST_TEST(times[i] == static_cast<float>(data.times[i]));
  BOOST_TEST(input.maxValues[0] == 2.);
  const std::vector<float> weights = accessor_floats(model, sampler.output);
  for(std::size_t i = 0; i < nf; ++i)
    for(std::size_t t = 0; t + 1 < nf; ++t)
      BOOST_TEST(weights[i * (nf - 1) + t] == (i >= 1 && t == i - 1 ? 1.f : 0.f));
}

BOOST_AUTO_TEST_CASE(one_frame_is_a_static_mesh)
{
  const Five_frames data;
  std::ostringstream out(std::ios::out | std::ios::binary);
  SI::Gltf_animation_options options;
  options.normals = false;
  SI::write_glb(out, data.faces, {data.frames[2]}, {0.0}, options);
  const std::string bytes = out.str();
  BOOST_REQUIRE(bytes.size() > 12u);
  BOOST_TEST(bytes.compare(0, 4, "glTF") == 0);
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  BOOST_REQUIRE(loader.LoadBinaryFromMemory(&model, &error, &warning,
                                            reinterpret_cast<const unsigned char*>(bytes.data()),
                                            static_cast<unsigned int>(bytes.size())));
  BOOST_REQUIRE(model.meshes.size() == 1u);
  BOOST_TEST(model.meshes[0].primitives[0].targets.empty());
  BOOST_TEST(model.meshes[0].primitives[0].attributes.count("NORMAL") == 0u);
  BOOST_TEST(model.animations.empty());
  const std::vector<float> p = accessor_floats(model, model.meshes[0].primitives[0].attributes.at("POSITION"));
  BOOST_TEST(p[3] == static_cast<float>(data.frames[2](1, 0)));
}

BOOST_AUTO_TEST_CASE(bad_input_throws)
{
  const Five_frames data;
  const std::vector<std::array<int, 3> >& faces = data.faces;
  const std::vector<SI::Point_matrix>& frames = data.frames;
  const std::vector<double>& times = data.times;
  const std::string file = temporary_path("bad.glb");
  auto expect_throw = [&](const std::vector<std::array<int, 3> >& f, const std::vector<SI::Point_matrix>& x,
                          const std::vector<double>& t) {
    BOOST_CHECK_THROW(SI::write_glb(file, f, x, t), SI::Invalid_input);
    BOOST_TEST(!fs::exists(file));
  };
  expect_throw(faces, {}, {});                                 // no frames
  expect_throw({}, frames, times);                             // no faces
  expect_throw(faces, frames, {0, 1, 2});                      // times and frames differ in number
  expect_throw(faces, frames, {0, 1, 1, 2, 3});                // times not increasing
  expect_throw(faces, frames, {0, 1, 0.5, 2, 3});              // decreasing
  expect_throw(faces, frames, {-1, 0, 1, 2, 3});               // negative
  expect_throw(faces, frames, {0, 1, 2, 3, std::nan("")});     // not finite
  expect_throw(faces, frames, {0, 1, 2, 3, 3 + 1e-12});        // equal as floats
  std::vector<SI::Point_matrix> bad = frames;
  bad[3].conservativeResize(bad[3].rows() - 1, 3);
  expect_throw(faces, bad, times); // vertex counts differ
  bad = frames;
  bad[2](5, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_throw(faces, bad, times);
  bad = frames;
  bad[0](0, 0) = 1e39; // beyond float
  expect_throw(faces, bad, times);
  std::vector<std::array<int, 3> > bad_faces = faces;
  bad_faces[4][2] = static_cast<int>(frames[0].rows());
  expect_throw(bad_faces, frames, times);
  bad_faces[4][2] = -1;
  expect_throw(bad_faces, frames, times);
  expect_throw(faces, {SI::Point_matrix(0, 3)}, {0.0});
  // An unwritable path.
  BOOST_CHECK_THROW(SI::write_glb(temporary_path("missing_folder/x.glb"), faces, frames, times), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::evenly_spaced_frame_times(3, 0), SI::Invalid_input);
  const std::vector<double> t24 = SI::evenly_spaced_frame_times(3);
  BOOST_TEST(t24[2] == 2.0 / 24);
}

BOOST_AUTO_TEST_SUITE_END()

#endif // SHAPE_INTERPOLATION_HAS_TINYGLTF

// Coherent paths (Interpolation_path).
namespace {

typedef SI::Multiscale_interpolation<test_helpers::Mesh> Path_interpolation;
typedef SI::Interpolation_path<Path_interpolation> Path;

} // namespace

BOOST_AUTO_TEST_SUITE(coherent_paths)

// A tube wound into a helix of half a turn to one and a half turns. The path's frames
// reproduce the poses exactly and stay finite, its steps stay even, and its energy stays
// near the independent frames': on these tubes the continuation's wedge corrector lags
// behind the winding and the path follows the hierarchy's frames instead (measured: RMS
// step ratios 1.04-1.30, largest-vertex ratios 1.04-1.68).
BOOST_AUTO_TEST_CASE(wide_motion)
{
  for(double turns : {0.5, 1.0, 1.5})
  {
    const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 60, turns);
    const Path_interpolation interpolation(poses);
    const Path path(interpolation, SI::Weight_path::two_poses());
    BOOST_TEST(path.sample_parameters().size() == Path::default_samples);
    const std::vector<SI::Point_matrix> frames = path.frames(41);
    const SI::Step_ratios ratios = SI::step_ratios(frames);
    BOOST_TEST_MESSAGE(turns << " turns: path step ratios " << ratios.rms << " " << ratios.largest);
    BOOST_TEST(ratios.rms <= 1.5);
    BOOST_TEST(ratios.largest <= 2.0);
    const double diagonal = test_helpers::diagonal_of(interpolation.pose_points()[0]);
    BOOST_TEST(test_helpers::max_distance(frames.front(), interpolation.pose_points()[0]) <= 1e-9 * diagonal);
    BOOST_TEST(test_helpers::max_distance(frames.back(), interpolation.pose_points()[1]) <= 1e-9 * diagonal);
    for(const SI::Point_matrix& x : frames)
      BOOST_TEST(x.allFinite());
    // As faithful as independent frames, within a bound.
    double e_path = 0, e_independent = 0;
    for(std::size_t i = 0; i < path.sample_parameters().size(); ++i)
    {
      const std::vector<double>& w = path.sample_weights()[i];
      e_path += SI::intrinsic_energy(interpolation.connectivity(), interpolation.targets(w), path.samples()[i]);
      e_independent += SI::intrinsic_energy(interpolation.connectivity(), interpolation.targets(w),
                                            interpolation.interpolate(w));
    }
    BOOST_TEST_MESSAGE(turns << " turns: mean energy path / independent frames " << e_path / e_independent);
    BOOST_TEST(e_path <= 1.7 * e_independent); // measured 1.51-1.54
  }
}

// The step ratios of a sequence: 1 for uniform steps, and a pop shows; frames that are not
// finite are refused.
BOOST_AUTO_TEST_CASE(step_ratios_of_a_pop)
{
  std::vector<SI::Point_matrix> frames;
  for(int i = 0; i < 11; ++i)
    frames.push_back(SI::Point_matrix::Constant(4, 3, 0.1 * i + (i >= 6 ? 0.5 : 0.)));
  const SI::Step_ratios r = SI::step_ratios(frames);
  BOOST_TEST(r.rms == 6., boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.largest == 6., boost::test_tools::tolerance(1e-9));
  // A frame that is not finite (here all NaN, between two finite ones) is refused, not skipped.
  std::vector<SI::Point_matrix> broken = frames;
  broken[5].setConstant(std::numeric_limits<double>::quiet_NaN());
  BOOST_CHECK_THROW(SI::step_ratios(broken), SI::Invalid_input);
  broken[5].setConstant(std::numeric_limits<double>::infinity());
  BOOST_CHECK_THROW(SI::step_ratios(broken), SI::Invalid_input);
  frames.resize(2);
  BOOST_CHECK_THROW(SI::step_ratios(frames), SI::Invalid_input);
}

BOOST_AUTO_TEST_CASE(random_access)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const Path path(interpolation, SI::Weight_path::two_poses(), SI::parameters::path_samples(11));
  const std::vector<double>& s = path.sample_parameters();
  BOOST_TEST(s.size() == 11u);
  for(std::size_t i = 0; i < s.size(); ++i)
    BOOST_TEST((path.frame(s[i]) - path.samples()[i]).cwiseAbs().maxCoeff() == 0.);
  // Between two samples: the cubic Hermite (Catmull-Rom) blend of the four around, continuous
  // at both ends; at the path's first interval the velocity is one-sided.
  const std::vector<SI::Point_matrix>& p = path.samples();
  const SI::Point_matrix mid = path.frame(0.5 * (s[3] + s[4]));
  BOOST_TEST((mid - (0.5625 * (p[3] + p[4]) - 0.0625 * (p[2] + p[5]))).cwiseAbs().maxCoeff() <= 1e-12);
  const SI::Point_matrix first = path.frame(0.5 * (s[0] + s[1]));
  BOOST_TEST((first - (0.4375 * p[0] + 0.625 * p[1] - 0.0625 * p[2])).cwiseAbs().maxCoeff() <= 1e-12);
  const SI::Point_matrix near = path.frame(std::nextafter(s[4], 0.));
  BOOST_TEST(test_helpers::max_distance(near, path.samples()[4]) <= 1e-9);
  BOOST_CHECK_THROW(path.frame(1.5), SI::Invalid_input);
  BOOST_CHECK_THROW(path.frame(std::nan("")), SI::Invalid_input);
  BOOST_CHECK_THROW(Path(interpolation, SI::Weight_path::two_poses(), SI::parameters::path_samples(1)),
                    SI::Invalid_input);
  BOOST_CHECK_THROW(Path(interpolation, SI::Weight_path::segment({1., 0., 0.}, {0., 0., 1.})), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::Weight_path::two_poses(1, 0), SI::Invalid_input);
}

// The settings object: its defaults are the path's, its fields change the path, the named
// parameters path_samples and path_polish_solves replace its fields, and every field outside
// its range is refused.
BOOST_AUTO_TEST_CASE(settings)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const SI::Weight_path two = SI::Weight_path::two_poses();
  const Path plain(interpolation, two, SI::parameters::path_samples(9));
  SI::Path_settings settings;
  settings.samples = 9;
  const Path same(interpolation, two, SI::parameters::path_settings(settings));
  BOOST_TEST(same.polish_solves() == SI::Path_settings::default_polish_solves);
  BOOST_TEST(*same.settings().polish_solves == SI::Path_settings::default_polish_solves);
  for(std::size_t i = 0; i < plain.samples().size(); ++i)
    BOOST_TEST(test_helpers::max_distance(same.samples()[i], plain.samples()[i]) == 0);

  settings.samples = 41;
  const Path replaced(interpolation, two, SI::parameters::path_settings(settings).path_samples(9).path_polish_solves(0));
  BOOST_TEST(replaced.samples().size() == 9u);
  BOOST_TEST(replaced.polish_solves() == 0);
  settings.samples = 9;
  settings.polish_solves = 0;
  settings.blend_corrections = 0;
  const Path changed(interpolation, two, SI::parameters::path_settings(settings));
  double difference = 0;
  for(std::size_t i = 0; i < changed.samples().size(); ++i)
    difference = (std::max)(difference, test_helpers::max_distance(changed.samples()[i], plain.samples()[i]));
  BOOST_TEST(difference > 0);

  auto refused = [&](void (*spoil)(SI::Path_settings&)) {
    SI::Path_settings bad;
    spoil(bad);
    BOOST_CHECK_THROW(bad.check(), SI::Invalid_input);
    BOOST_CHECK_THROW(Path(interpolation, two, SI::parameters::path_settings(bad)), SI::Invalid_input);
  };
  refused([](SI::Path_settings& s) { s.samples = 1; });
  refused([](SI::Path_settings& s) { s.polish_solves = -1; });
  refused([](SI::Path_settings& s) { s.continuation_corrections = -1; });
  refused([](SI::Path_settings& s) { s.blend_corrections = -1; });
  refused([](SI::Path_settings& s) { s.outward_corrections = -1; });
  refused([](SI::Path_settings& s) { s.hierarchy_corrections = -1; });
  refused([](SI::Path_settings& s) { s.polish_weight = std::nan(""); });
  refused([](SI::Path_settings& s) { s.polish_seed_fraction = 0; });
  refused([](SI::Path_settings& s) { s.polish_seed_fraction = 1.5; });
  refused([](SI::Path_settings& s) { s.polish_largest_seeds = 0; });
  refused([](SI::Path_settings& s) { s.polish_rings = -1; });
  refused([](SI::Path_settings& s) { s.transition_rate = 0; });
  refused([](SI::Path_settings& s) { s.transition_rate = std::numeric_limits<double>::infinity(); });
  refused([](SI::Path_settings& s) { s.hierarchy_energy_ratio = -1; });
  refused([](SI::Path_settings& s) { s.smooth_rms_step_ratio = 0.5; });
  refused([](SI::Path_settings& s) { s.smooth_largest_step_ratio = std::nan(""); });
  refused([](SI::Path_settings& s) { s.first_step_hierarchy_share = 1.5; });
  SI::Path_settings().check();
}

BOOST_AUTO_TEST_CASE(extrapolated_segment)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 40, 1);
  const Path_interpolation interpolation(poses);
  const Path path(interpolation, SI::Weight_path::two_poses(-0.25, 1.25));
  // The poses' parameters are samples, and reproduce the poses exactly.
  const std::vector<double>& s = path.sample_parameters();
  for(std::size_t p = 0; p < 2; ++p)
  {
    const auto it = std::find(s.begin(), s.end(), static_cast<double>(p));
    BOOST_TEST_REQUIRE((it != s.end()));
    BOOST_TEST((path.samples()[static_cast<std::size_t>(it - s.begin())] - interpolation.pose_points()[p])
                 .cwiseAbs()
                 .maxCoeff() == 0.);
  }
  const std::vector<SI::Point_matrix> frames = path.frames(41);
  for(const SI::Point_matrix& x : frames)
    BOOST_TEST(x.allFinite());
  // Measured 1.33 and 1.46.
  const SI::Step_ratios ratios = SI::step_ratios(frames);
  BOOST_TEST_MESSAGE("extrapolated path step ratios " << ratios.rms << " " << ratios.largest);
  BOOST_TEST(ratios.rms <= 1.6);
  BOOST_TEST(ratios.largest <= 2.0);
}

// The named parameter `progress` is told shares in [0, 1], each larger than the one before,
// at least one per sample that is not an anchor (9 of 11 here), the last 1, for every kind
// of path (with and without refinement, through the poses and beyond them, sequential and
// parallel); the samples are those of a path without it; an exception of the callable ends
// the precomputation.
BOOST_AUTO_TEST_CASE(progress_of_the_precomputation)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 24, 1);
  const Path_interpolation refined(poses);
  const Path_interpolation unrefined(poses, SI::parameters::refinement(SI::Refinement_method::None));
  for(const Path_interpolation* interpolation : {&refined, &unrefined})
    for(const SI::Weight_path& weights : {SI::Weight_path::two_poses(), SI::Weight_path::two_poses(-0.25, 1.25),
                                          SI::Weight_path::two_poses(0.2, 0.7)})
    {
      std::vector<double> shares;
      const Path path(*interpolation, weights,
                      SI::parameters::path_samples(11).progress([&](double share) { shares.push_back(share); }));
      BOOST_TEST_REQUIRE(shares.size() >= 9u);
      BOOST_TEST(shares.front() >= 0.);
      BOOST_TEST(shares.back() == 1.);
      BOOST_TEST((std::adjacent_find(shares.begin(), shares.end(), std::greater_equal<double>()) == shares.end()));
      const Path quiet(*interpolation, weights, SI::parameters::path_samples(11));
      BOOST_TEST((path.samples() == quiet.samples()));
    }
  std::mutex guard;
  std::vector<double> parallel;
  const SI::Parallel_multiscale_interpolation<test_helpers::Mesh> parallel_interpolation(poses);
  const SI::Interpolation_path<SI::Parallel_multiscale_interpolation<test_helpers::Mesh> > in_parallel(
    parallel_interpolation, SI::Weight_path::two_poses(), SI::parameters::path_samples(11).progress([&](double share) {
      const std::lock_guard<std::mutex> lock(guard);
      parallel.push_back(share);
    }));
  BOOST_TEST((std::adjacent_find(parallel.begin(), parallel.end(), std::greater_equal<double>()) == parallel.end()));
  BOOST_TEST(parallel.back() == 1.);
  struct Stop
  {
  };
  BOOST_CHECK_THROW(Path(refined, SI::Weight_path::two_poses(), SI::parameters::progress([](double share) {
                           if(share > 0.5)
                             throw Stop();
                         })),
                    Stop);
}

BOOST_AUTO_TEST_CASE(frames_from_several_threads)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const Path path(interpolation, SI::Weight_path::two_poses(), SI::parameters::path_samples(9));
  const std::vector<double> s = path.evenly_spaced_parameters(57);
  const std::vector<SI::Point_matrix> expected = path.frames(s);
  std::vector<std::vector<SI::Point_matrix> > got(2);
  std::vector<std::thread> threads;
  for(std::size_t k = 0; k < got.size(); ++k)
    threads.emplace_back([&, k] { got[k] = path.frames(s); });
  for(std::thread& t : threads)
    t.join();
  for(const std::vector<SI::Point_matrix>& g : got)
    for(std::size_t i = 0; i < s.size(); ++i)
      BOOST_TEST((g[i] - expected[i]).cwiseAbs().maxCoeff() == 0.);
}

// The hierarchy's frame before refinement is what an interpolation without refinement
// returns.
BOOST_AUTO_TEST_CASE(unrefined_frame)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation refined(poses);
  const Path_interpolation unrefined(poses, SI::parameters::refinement(SI::Refinement_method::None));
  for(double t : {0.3, 1.4})
    BOOST_TEST((refined.unrefined_frame({1 - t, t}) - unrefined.interpolate({1 - t, t})).cwiseAbs().maxCoeff() == 0.);
  BOOST_CHECK_THROW(refined.unrefined_frame({0.5, 0.6}), SI::Invalid_input);
}

// A path through given weight vectors passes through each at its index.
BOOST_AUTO_TEST_CASE(path_through_weight_vectors)
{
  const SI::Weight_path w = SI::Weight_path::through({{1., 0.}, {0.5, 0.5}, {0., 1.}, {0.2, 0.8}});
  BOOST_TEST(w.begin() == 0.);
  BOOST_TEST(w.end() == 3.);
  BOOST_TEST((w.weights(1.) == std::vector<double>{0.5, 0.5}));
  BOOST_TEST((w.weights(3.) == std::vector<double>{0.2, 0.8}));
  BOOST_TEST(w.weights(2.5)[0] == 0.1, boost::test_tools::tolerance(1e-15));
  BOOST_TEST((w.pose_parameters() == std::vector<double>{0., 2.}));
  BOOST_CHECK_THROW(SI::Weight_path::through({{1., 0.}}), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::Weight_path::through({{1., 0.}, {0.5, 0.25, 0.25}}), SI::Invalid_input);
  BOOST_CHECK_THROW(SI::Weight_path::through({{1., 0.}, {std::nan(""), 1.}}), SI::Invalid_input);
  // Parameters outside the path's interval, and NaN, are refused on every kind of path.
  const std::array<SI::Weight_path, 3> paths{w, SI::Weight_path::two_poses(-0.25, 1.25),
                                              SI::Weight_path::segment({1., 0., 0.}, {0., 0.5, 0.5})};
  for(const SI::Weight_path& p : paths)
    for(double s : {p.begin() - 1.5, p.end() + 1e-9, std::nan(""), std::numeric_limits<double>::infinity()})
      BOOST_CHECK_THROW(p.weights(s), SI::Invalid_input);
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const Path path(interpolation, w, SI::parameters::path_samples(13));
  BOOST_TEST((path.frame(2.) - interpolation.pose_points()[1]).cwiseAbs().maxCoeff() == 0.);
}

// The ordered frames of interpolate_frames(): by default those of one path through the
// weight vectors (the poses among them exact), else the independent frames.
BOOST_AUTO_TEST_CASE(ordered_frames_along_a_path)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const std::vector<std::vector<double> > weights{{1., 0.}, {0.6, 0.4}, {0.3, 0.7}, {0., 1.}};
  const std::vector<SI::Point_matrix> frames = interpolation.interpolate_frames(weights);
  const Path path(interpolation, SI::Weight_path::through(weights), SI::parameters::path_samples(43));
  BOOST_TEST_REQUIRE(frames.size() == weights.size());
  for(std::size_t i = 0; i < weights.size(); ++i)
    BOOST_TEST((frames[i] - path.frame(static_cast<double>(i))).cwiseAbs().maxCoeff() == 0.);
  BOOST_TEST((frames.front() - interpolation.pose_points()[0]).cwiseAbs().maxCoeff() == 0.);
  BOOST_TEST((frames.back() - interpolation.pose_points()[1]).cwiseAbs().maxCoeff() == 0.);
  // The path's parameters reach the path.
  const std::vector<SI::Point_matrix> unpolished =
    interpolation.interpolate_frames(weights, SI::parameters::path_polish_solves(0));
  const Path unpolished_path(interpolation, SI::Weight_path::through(weights),
                             SI::parameters::path_samples(43).path_polish_solves(0));
  for(std::size_t i = 0; i < weights.size(); ++i)
    BOOST_TEST((unpolished[i] - unpolished_path.frame(static_cast<double>(i))).cwiseAbs().maxCoeff() == 0.);
  const std::vector<SI::Point_matrix> independent =
    interpolation.interpolate_frames(weights, SI::parameters::independent_frames(true));
  for(std::size_t i = 0; i < weights.size(); ++i)
    BOOST_TEST((independent[i] - interpolation.interpolate(weights[i])).cwiseAbs().maxCoeff() == 0.);
  BOOST_TEST(interpolation.interpolate_frames({{0.5, 0.5}}).size() == 1u);
}

// A key-frame path through both poses, and a path through no pose (its ends are the
// independent frames).
BOOST_AUTO_TEST_CASE(key_frame_and_pose_free_paths)
{
  const std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1);
  const Path_interpolation interpolation(poses);
  const SI::Key_frame_path keys({{0., {1., 0.}}, {1., {0.5, 0.5}}, {2., {0., 1.}}});
  const Path along_keys(interpolation, SI::Weight_path::key_frames(keys), SI::parameters::path_samples(21));
  BOOST_TEST((along_keys.frame(2.) - interpolation.pose_points()[1]).cwiseAbs().maxCoeff() == 0.);
  // A pose inside a path of 2 samples becomes a third sample; the ends stay samples.
  const SI::Key_frame_path through({{0., {0.5, 0.5}}, {1., {1., 0.}}, {2., {0.5, 0.5}}}, SI::Key_interpolation::Linear);
  const Path short_path(interpolation, SI::Weight_path::key_frames(through), SI::parameters::path_samples(2));
  BOOST_TEST((short_path.sample_parameters() == std::vector<double>{0., 1., 2.}));
  BOOST_TEST((short_path.frame(1.) - interpolation.pose_points()[0]).cwiseAbs().maxCoeff() == 0.);
  const Path pose_free(interpolation, SI::Weight_path::segment({0.8, 0.2}, {0.3, 0.7}),
                       SI::parameters::path_samples(9));
  BOOST_TEST((pose_free.frame(0.) - interpolation.interpolate({0.8, 0.2})).cwiseAbs().maxCoeff() == 0.);
  for(const SI::Point_matrix& x : pose_free.frames(9))
    BOOST_TEST(x.allFinite());
}

BOOST_AUTO_TEST_SUITE_END()

// Live positions in shape space (Interpolation_cursor).
namespace {

typedef SI::Interpolation_cursor<Path_interpolation> Cursor;

// Three poses: a tube straight, wound into half a turn and into one turn of a helix.
std::vector<test_helpers::Mesh> three_tubes()
{
  std::vector<test_helpers::Mesh> poses = test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 0.5);
  poses.push_back(test_helpers::tube_and_helix<test_helpers::Mesh>(8, 30, 1)[1]);
  return poses;
}

// The weights after `move` of 40 moves around the circle of radius 1/3 about the centre.
std::vector<double> around(int move)
{
  std::vector<double> w(3);
  for(int p = 0; p < 3; ++p)
    w[p] = 1. / 3 + 1. / 3 * std::cos(2 * M_PI * (move / 40. - p / 3.));
  return w;
}

double energy_at(const Path_interpolation& interpolation, const std::vector<double>& w, const SI::Point_matrix& x)
{
  return SI::intrinsic_energy(interpolation.connectivity(), interpolation.targets(w), x);
}

// A policy of the concept's required members only, counting its calls: the cursor's
// corrections are its refinements.
struct Counting_refinement
{
  struct State
  {
  };
  std::shared_ptr<int> refinements = std::make_shared<int>(0);
  bool is_enabled() const { return true; }
  State prepare(const SI::Triangle_connectivity&) const { return State(); }
  void probe(const State&, const SI::Triangle_connectivity&, const SI::Intrinsic_targets&, SI::Point_matrix&) const {}
  void refine(const State&, const SI::Triangle_connectivity&, const SI::Intrinsic_targets&, SI::Point_matrix&) const
  {
    ++*refinements;
  }
};

// The same with the concept's continuation members: moves call correct(), with the
// continuation the cursor made once, and settle() calls refine().
struct Continuing_refinement : Counting_refinement
{
  struct Continuation
  {
    int corrections = 0;
  };
  std::shared_ptr<int> corrections = std::make_shared<int>(0), continuations = std::make_shared<int>(0);
  Continuation continuation(const State&) const
  {
    ++*continuations;
    return Continuation();
  }
  void correct(const State&, Continuation& continuation, const SI::Triangle_connectivity&,
               const SI::Intrinsic_targets&, SI::Point_matrix&) const
  {
    *corrections = ++continuation.corrections;
  }
};

template <class Refinement>
using Interpolation_with = SI::Multiscale_interpolation<test_helpers::Mesh, CGAL::Default, CGAL::Default,
                                                        CGAL::Default, CGAL::Default, Refinement>;

} // namespace

BOOST_AUTO_TEST_SUITE(cursor)

// The first move and every jump are independent frames; moves along a closed circle through
// the simplex stay finite, without a pop, and below the linear blend's energy; settle()
// gives the independent frame's energy; the same weights return the same frame.
BOOST_AUTO_TEST_CASE(moves_jumps_and_settles)
{
  const Path_interpolation interpolation(three_tubes());
  Cursor cursor(interpolation);
  BOOST_TEST(!cursor.has_frame());
  BOOST_CHECK_THROW(cursor.frame(), SI::Invalid_input);
  BOOST_CHECK_THROW(cursor.settle(), SI::Invalid_input);
  BOOST_TEST(test_helpers::max_distance(cursor.move_to(around(0)), interpolation.interpolate(around(0))) == 0);
  BOOST_TEST(cursor.is_settled()); // a jump settles
  std::vector<SI::Point_matrix> frames{cursor.frame()};
  double e_moves = 0, e_linear = 0;
  for(int m = 1; m <= 40; ++m)
  {
    frames.push_back(cursor.move_to(around(m)));
    BOOST_TEST(!cursor.is_settled());
    BOOST_TEST(frames.back().allFinite());
    e_moves += energy_at(interpolation, around(m), frames.back());
    e_linear += energy_at(interpolation, around(m), interpolation.linear_blend(around(m)));
  }
  const SI::Step_ratios ratios = SI::step_ratios(frames);
  BOOST_TEST_MESSAGE("cursor: step ratios " << ratios.rms << " " << ratios.largest << ", mean energy moves / "
                                            << "linear blend " << e_moves / e_linear);
  BOOST_TEST(ratios.rms <= 3.5); // the steps grow smoothly along this circle (the tubes wind faster)
  BOOST_TEST(ratios.largest <= 2.5);
  BOOST_TEST(e_moves <= e_linear);
  BOOST_TEST(cursor.weights() == around(40));

  const double moved = energy_at(interpolation, around(40), cursor.frame());
  const SI::Point_matrix same = cursor.move_to(around(40));
  BOOST_TEST(test_helpers::max_distance(same, frames.back()) == 0);
  const SI::Point_matrix settled = cursor.settle();
  const SI::Point_matrix independent = interpolation.interpolate(around(40));
  const double independent_energy = energy_at(interpolation, around(40), independent);
  BOOST_TEST(independent_energy < moved);
  BOOST_TEST(energy_at(interpolation, around(40), settled) == independent_energy, boost::test_tools::tolerance(1e-9));
  // rigidly fitted onto the moved frame: the same shape, in the moved frame's place
  BOOST_TEST(test_helpers::max_distance(settled, SI::best_rigid_motion(independent, frames.back()).transformed(
                                                   independent)) <= 1e-12 * test_helpers::diagonal_of(settled));
  BOOST_TEST(cursor.is_settled());

  // A jump, half the circle away, is the independent frame there, settled; a pose's weights
  // give the pose.
  const SI::Point_matrix jumped = cursor.move_to(around(20));
  BOOST_TEST(cursor.is_settled());
  BOOST_TEST(test_helpers::max_distance(jumped, interpolation.interpolate(around(20))) == 0);
  BOOST_TEST(test_helpers::max_distance(cursor.move_to({0, 1, 0}), interpolation.pose_points()[1]) == 0);
  BOOST_TEST(cursor.is_settled());
}

// After a rest the moves release the settled frame's correction gradually: every vertex
// moves at most the largest vertex step of a cursor that never rested plus the larger of
// release_rate times that step and 1 / release_moves of the correction (no jump back at the
// next move), and after release_moves moves the frames are that cursor's.
BOOST_AUTO_TEST_CASE(moves_after_a_rest_do_not_jump_back)
{
  const Path_interpolation interpolation(three_tubes());
  Cursor resting(interpolation), dragged(interpolation);
  const int rest = 2 * Cursor::release_moves; // after the release of the first move's (a jump's)
  for(int m = 0; m <= rest; ++m)
    BOOST_TEST(test_helpers::max_distance(resting.move_to(around(m)), dragged.move_to(around(m))) == 0);
  SI::Point_matrix last_resting = resting.settle(), last_dragged = dragged.frame();
  const double correction = test_helpers::max_distance(last_resting, last_dragged);
  BOOST_TEST(correction > 0);
  for(int m = rest + 1; m <= rest + Cursor::release_moves; ++m)
  {
    const SI::Point_matrix r = resting.move_to(around(m)), d = dragged.move_to(around(m));
    const double step = test_helpers::max_distance(d, last_dragged);
    BOOST_TEST(test_helpers::max_distance(r, last_resting) <=
               (step + (std::max)(Cursor::release_rate * step, correction / Cursor::release_moves)) * (1 + 1e-9));
    last_resting = r;
    last_dragged = d;
  }
  BOOST_TEST(test_helpers::max_distance(resting.frame(), dragged.frame()) == 0);
}

BOOST_AUTO_TEST_CASE(bad_input)
{
  const Path_interpolation interpolation(three_tubes());
  BOOST_CHECK_THROW(Cursor(interpolation, 0.), SI::Invalid_input);
  BOOST_CHECK_THROW(Cursor(interpolation, std::nan("")), SI::Invalid_input);
  Cursor cursor(interpolation);
  BOOST_CHECK_THROW(cursor.move_to({0.5, 0.5}), SI::Invalid_input);
  BOOST_CHECK_THROW(cursor.move_to({0.5, 0.5, 0.5}), SI::Invalid_input);
  BOOST_CHECK_THROW(cursor.move_to({0.5, 0.5, std::nan("")}), SI::Invalid_input);
  BOOST_TEST(!cursor.has_frame());
  // Extrapolating weights, as for interpolate().
  BOOST_TEST(cursor.move_to({-0.25, 0.5, 0.75}).allFinite());
  BOOST_TEST(cursor.move_to({-0.3, 0.55, 0.75}).allFinite());
}

// Without refinement a move gives the hierarchy's frame, rigidly fitted onto the last one.
BOOST_AUTO_TEST_CASE(unrefined_moves_are_the_hierarchys_frames)
{
  const Path_interpolation interpolation(three_tubes(), SI::parameters::refinement(SI::Refinement_method::None));
  Cursor cursor(interpolation);
  cursor.move_to(around(0));
  for(int m = 1; m <= 3; ++m)
  {
    const SI::Point_matrix before = cursor.frame();
    const SI::Point_matrix& x = cursor.move_to(around(m));
    const SI::Point_matrix hierarchy = interpolation.unrefined_frame(around(m));
    const SI::Point_matrix fitted = SI::best_rigid_motion(hierarchy, before).transformed(hierarchy);
    BOOST_TEST(test_helpers::max_distance(x, fitted) <= 1e-12 * test_helpers::diagonal_of(x));
    BOOST_TEST(test_helpers::max_distance(cursor.settle(), x) == 0);
  }
}

// A user's policy with refine() only gets a refinement per move and per settle(); one with
// the continuation members gets correct() on moves, with one continuation per cursor.
BOOST_AUTO_TEST_CASE(users_policies_receive_the_calls)
{
  const Counting_refinement counting;
  const Interpolation_with<Counting_refinement> plain(three_tubes(), SI::parameters::refinement_policy(counting));
  const int after_preprocessing = *plain.refinement().refinements;
  SI::Interpolation_cursor<Interpolation_with<Counting_refinement> > a(plain);
  a.move_to(around(0)); // a jump: one independent frame
  BOOST_TEST(*counting.refinements == after_preprocessing + 1);
  a.move_to(around(1));
  a.move_to(around(2));
  BOOST_TEST(*counting.refinements == after_preprocessing + 3);
  a.settle();
  BOOST_TEST(*counting.refinements == after_preprocessing + 4);

  const Continuing_refinement continuing;
  const Interpolation_with<Continuing_refinement> own(three_tubes(), SI::parameters::refinement_policy(continuing));
  const int refinements = *continuing.refinements;
  SI::Interpolation_cursor<Interpolation_with<Continuing_refinement> > b(own);
  BOOST_TEST(*continuing.continuations == 1);
  b.move_to(around(0)); // a jump: an independent frame, its start corrected for the moves
  const int along_the_jump = *continuing.corrections;
  BOOST_TEST(along_the_jump == SI::Interpolation_cursor<Interpolation_with<Continuing_refinement> >::jump_corrections);
  BOOST_TEST(*continuing.refinements == refinements + 1);
  b.move_to(around(1));
  b.move_to(around(2));
  BOOST_TEST(*continuing.corrections == along_the_jump + 2);
  BOOST_TEST(*continuing.refinements == refinements + 1);
  b.settle();
  BOOST_TEST(*continuing.refinements == refinements + 2);
  BOOST_TEST(*continuing.corrections == along_the_jump + 2);
}

// The corrections of the default policy's methods never raise E, and lower it from the
// linear blend; without refinement they leave the frame as it is.
BOOST_AUTO_TEST_CASE(corrections_of_the_default_policy)
{
  const Path_interpolation interpolation(three_tubes());
  const SI::Triangle_connectivity& c = interpolation.connectivity();
  const SI::Intrinsic_targets targets = interpolation.targets(around(0));
  const SI::Point_matrix linear = interpolation.linear_blend(around(0));
  const double start = energy_at(interpolation, around(0), linear);
  for(SI::Refinement_method method :
      {SI::Refinement_method::None, SI::Refinement_method::Wedge, SI::Refinement_method::Gauss_newton,
       SI::Refinement_method::Wedge_then_gauss_newton, SI::Refinement_method::Wedge_then_localized_gauss_newton})
  {
    const SI::Selectable_refinement policy(method);
    const SI::Selectable_refinement::State state = policy.prepare(c);
    SI::Selectable_refinement::Continuation continuation = policy.continuation(state);
    SI::Point_matrix x = linear;
    double previous = start;
    for(int i = 0; i < 3; ++i)
    {
      policy.correct(state, continuation, c, targets, x);
      const double e = energy_at(interpolation, around(0), x);
      BOOST_TEST(e <= previous);
      previous = e;
    }
    if(method == SI::Refinement_method::None)
      BOOST_TEST(test_helpers::max_distance(x, linear) == 0);
    else
      BOOST_TEST(previous < 0.9 * start);
  }
}

BOOST_AUTO_TEST_SUITE_END()

// =======================================================================================
// Cancellation_scope: long computations stop at their checkpoints and change nothing.
namespace {

// A predicate that asks to stop at its `stop_at`-th call (never when 0), counting its
// calls and the threads that made them.
struct Stop_at_call
{
  int stop_at;
  std::shared_ptr<int> calls = std::make_shared<int>(0);
  std::shared_ptr<std::vector<std::thread::id> > threads = std::make_shared<std::vector<std::thread::id> >();
  bool operator()() const
  {
    threads->push_back(std::this_thread::get_id());
    return ++*calls == stop_at;
  }
};

} // namespace

BOOST_AUTO_TEST_SUITE(cancellation)

// A computation cancelled at any of its first checkpoints throws Cancelled; the
// interpolation it ran on gives the same frames afterwards; without a request the scope
// changes no result; the predicate is asked often (at least 20 times in one frame).
BOOST_AUTO_TEST_CASE(cancelled_frames_change_nothing)
{
  const Path_interpolation interpolation(three_tubes());
  const std::vector<double> w = around(3);
  const SI::Point_matrix expected = interpolation.interpolate(w);
  Stop_at_call counter{0};
  {
    const SI::Cancellation_scope scope(counter);
    BOOST_TEST((interpolation.interpolate(w) - expected).cwiseAbs().maxCoeff() == 0.);
  }
  BOOST_TEST(*counter.calls >= 20);
  for(int stop : {1, 2, *counter.calls / 2, *counter.calls})
  {
    const SI::Cancellation_scope scope(Stop_at_call{stop});
    BOOST_CHECK_THROW(interpolation.interpolate(w), SI::Cancelled);
  }
  BOOST_TEST((interpolation.interpolate(w) - expected).cwiseAbs().maxCoeff() == 0.);
  SI::Cancellation_token token;
  token.request();
  const SI::Cancellation_scope scope(std::ref(token));
  BOOST_CHECK_THROW(Path_interpolation{three_tubes()}, SI::Cancelled);
  BOOST_CHECK_THROW(Path(interpolation, SI::Weight_path::through({{1, 0, 0}, {0, 1, 0}})), SI::Cancelled);
}

// A cancelled move, jump or settle() leaves the cursor where it was, and the next calls
// give the frames of a cursor that was never cancelled.
BOOST_AUTO_TEST_CASE(cancelled_cursor_stays)
{
  const Path_interpolation interpolation(three_tubes());
  Cursor cursor(interpolation), reference(interpolation);
  reference.move_to(around(0));
  reference.move_to(around(1));
  {
    const SI::Cancellation_scope scope(Stop_at_call{3});
    BOOST_CHECK_THROW(cursor.move_to(around(0)), SI::Cancelled);
  }
  BOOST_TEST(!cursor.has_frame());
  cursor.move_to(around(0));
  auto cancelled = [&](const std::function<void()>& call) {
    const SI::Point_matrix before = cursor.frame();
    const std::vector<double> weights = cursor.weights();
    const SI::Cancellation_scope scope(Stop_at_call{1});
    BOOST_CHECK_THROW(call(), SI::Cancelled);
    BOOST_TEST((cursor.frame() - before).cwiseAbs().maxCoeff() == 0.);
    BOOST_TEST(cursor.weights() == weights);
  };
  cancelled([&] { cursor.move_to(around(1)); });
  BOOST_TEST((cursor.move_to(around(1)) - reference.frame()).cwiseAbs().maxCoeff() == 0.);
  cancelled([&] { cursor.settle(); });
  cancelled([&] { cursor.move_to({0.1, 0.1, 0.8}); }); // a jump
  BOOST_TEST((cursor.settle() - reference.settle()).cwiseAbs().maxCoeff() == 0.);
}

// In parallel loops the predicate is asked on the scope's thread only, and a request made
// there stops the worker threads' tasks too; an enclosing scope's request stops the
// computations of an inner one.
BOOST_AUTO_TEST_CASE(scopes_in_threads_and_nested)
{
  const SI::Parallel_multiscale_interpolation<test_helpers::Mesh> parallel(three_tubes());
  typedef SI::Interpolation_path<SI::Parallel_multiscale_interpolation<test_helpers::Mesh> > Parallel_path;
  const Stop_at_call late{0};
  {
    const SI::Cancellation_scope scope(late);
    Parallel_path(parallel, SI::Weight_path::through({{1, 0, 0}, {0, 1, 0}}));
  }
  BOOST_TEST(*late.calls > 0);
  for(std::thread::id id : *late.threads)
    BOOST_TEST((id == std::this_thread::get_id()));
  const Stop_at_call early{*late.calls / 2};
  {
    const SI::Cancellation_scope scope(early);
    BOOST_CHECK_THROW(Parallel_path(parallel, SI::Weight_path::through({{1, 0, 0}, {0, 1, 0}})), SI::Cancelled);
  }
  SI::Cancellation_token token;
  const SI::Cancellation_scope outer(std::ref(token));
  const SI::Cancellation_scope inner([] { return false; });
  BOOST_TEST(parallel.interpolate(around(2)).allFinite());
  token.request();
  BOOST_CHECK_THROW(parallel.interpolate(around(2)), SI::Cancelled);
}

BOOST_AUTO_TEST_SUITE_END()
