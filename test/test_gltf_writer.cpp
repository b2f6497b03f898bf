// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Suite `gltf_streaming` (IO/Write_gltf.h, when TinyGLTF is available): the
// Gltf_animation_writer, which writes a .glb frame by frame, against TinyGLTF's own
// serialisation of morph_animation_model(), its files, and its checks.

#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF

#include <boost/test/unit_test.hpp>

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/Write_gltf.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace SI = Shape_interpolation;
namespace fs = std::filesystem;

namespace {

// A grid of nx by ny vertices, two triangles per cell, waving over `count` frames.
struct Grid_animation
{
  Grid_animation(int nx, int ny, int count)
  {
    for(int j = 0; j + 1 < ny; ++j)
      for(int i = 0; i + 1 < nx; ++i)
      {
        const int v = j * nx + i;
        faces.push_back({v, v + 1, v + nx});
        faces.push_back({v + 1, v + nx + 1, v + nx});
      }
    for(int f = 0; f < count; ++f)
    {
      SI::Point_matrix x(nx * ny, 3);
      for(int j = 0; j < ny; ++j)
        for(int i = 0; i < nx; ++i)
        {
          const double t = 0.1 * f;
          x(j * nx + i, 0) = i * 0.37 + 1e-3 * std::sin(1.3 * j + t);
          x(j * nx + i, 1) = j * 0.29 - 0.1 * t * i;
          x(j * nx + i, 2) = std::sin(0.7 * i + t) * std::cos(0.4 * j - 2 * t) / 3.0;
        }
      frames.push_back(x);
    }
    times = SI::evenly_spaced_frame_times(frames.size());
  }
  std::size_t vertices() const { return static_cast<std::size_t>(frames[0].rows()); }

  std::vector<std::array<int, 3> > faces;
  std::vector<SI::Point_matrix> frames;
  std::vector<double> times;
};

// A file name in the temporary folder unique to this process.
std::string temporary_path(const std::string& name)
{
  return (fs::temp_directory_path() / ("shape_interpolation_gltf_" + std::to_string(::getpid()) + "_" + name))
    .string();
}

std::string file_bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_text(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

// No file at `path` nor the writer's partial files.
bool no_partial_files(const std::string& path)
{
  return !fs::exists(path + ".partial") && !fs::exists(path + ".bin.partial");
}

// The .glb of morph_animation_model(), serialised by TinyGLTF itself.
std::string tinygltf_bytes(const Grid_animation& a, const SI::Gltf_animation_options& options)
{
  const tinygltf::Model model = SI::morph_animation_model(a.faces, a.frames, a.times, options);
  tinygltf::TinyGLTF gltf;
  std::ostringstream out(std::ios::out | std::ios::binary);
  BOOST_REQUIRE(gltf.WriteGltfSceneToStream(&model, out, false, true));
  return out.str();
}

// The .glb of `a` written frame by frame to `path`.
void stream_to(const std::string& path, const Grid_animation& a, const SI::Gltf_animation_options& options)
{
  SI::Gltf_animation_writer writer(path, a.faces, a.vertices(), a.times, options);
  for(const SI::Point_matrix& x : a.frames)
  {
    writer.add_frame(x);
    BOOST_TEST(fs::exists(path + ".bin.partial")); // the frames go to the disk
  }
  writer.finish();
  BOOST_TEST(no_partial_files(path));
}

// The message of the Invalid_input that `f` throws, or "" if it throws none.
template <class F>
std::string message_of(F f)
{
  try
  {
    f();
  }
  catch(const SI::Invalid_input& e)
  {
    return e.what();
  }
  return std::string();
}

} // namespace

BOOST_AUTO_TEST_SUITE(gltf_streaming)

// The streamed file, the streamed stream and write_glb() give TinyGLTF's bytes of
// morph_animation_model(), with and without normals, for one or more frames, with a name
// that JSON must escape.
BOOST_AUTO_TEST_CASE(streamed_bytes_are_those_of_tinygltf)
{
  struct Case
  {
    int nx, ny, frames;
    bool normals;
    std::string name;
  };
  const Case cases[] = {{7, 5, 5, true, "Shape_interpolation"}, {4, 3, 1, false, "one"},
                        {6, 6, 3, true, "q\"uote \xc3\xa9 \\ end"}, {3, 2, 2, false, ""}, {20, 15, 40, true, "big"}};
  const std::string file = temporary_path("streamed.glb");
  for(const Case& c : cases)
  {
    const Grid_animation a(c.nx, c.ny, c.frames);
    SI::Gltf_animation_options options;
    options.normals = c.normals;
    options.name = c.name;
    const std::string expected = tinygltf_bytes(a, options);
    stream_to(file, a, options);
    BOOST_TEST((file_bytes(file) == expected), c.name << ": the streamed file differs");
    std::ostringstream out(std::ios::out | std::ios::binary);
    SI::Gltf_animation_writer writer(out, a.faces, a.vertices(), a.times, options);
    for(const SI::Point_matrix& x : a.frames)
      writer.add_frame(x);
    writer.finish();
    BOOST_TEST((out.str() == expected), c.name << ": the streamed stream differs");
    std::ostringstream legacy(std::ios::out | std::ios::binary);
    SI::write_glb(legacy, a.faces, a.frames, a.times, options);
    BOOST_TEST((legacy.str() == expected), c.name << ": write_glb() differs");
    SI::write_glb(file, a.faces, a.frames, a.times, options);
    BOOST_TEST((file_bytes(file) == expected), c.name << ": write_glb(path) differs");
    BOOST_TEST(no_partial_files(file));
  }
  fs::remove(file);
}

// The streamed file reads back with every frame as a morph target and the step animation.
BOOST_AUTO_TEST_CASE(streamed_file_reads_back)
{
  const Grid_animation a(9, 4, 6);
  const std::string file = temporary_path("read_back.glb");
  stream_to(file, a, SI::Gltf_animation_options());
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  BOOST_REQUIRE(loader.LoadBinaryFromFile(&model, &error, &warning, file, tinygltf::REQUIRE_ALL));
  fs::remove(file);
  BOOST_TEST(error.empty());
  const tinygltf::Primitive& primitive = model.meshes.at(0).primitives.at(0);
  BOOST_REQUIRE(primitive.targets.size() == a.frames.size() - 1);
  BOOST_REQUIRE(model.animations.size() == 1u);
  BOOST_TEST(model.accessors.at(model.animations[0].samplers.at(0).input).count == a.frames.size());
  // The last target's displacement of the last vertex.
  const tinygltf::Accessor& last = model.accessors.at(primitive.targets.back().at("POSITION"));
  const tinygltf::BufferView& view = model.bufferViews.at(last.bufferView);
  const std::size_t v = a.vertices() - 1;
  float d[3];
  std::memcpy(d, model.buffers.at(0).data.data() + view.byteOffset + 12 * v, 12);
  for(int c = 0; c < 3; ++c)
    BOOST_TEST(d[c] == static_cast<float>(static_cast<double>(static_cast<float>(a.frames.back()(v, c))) -
                                          static_cast<float>(a.frames[0](v, c))));
}

// A writer destroyed before finish() leaves no file, and a file that was at its path as it
// was; so does a finish() that fails.
BOOST_AUTO_TEST_CASE(abandoned_writer_leaves_no_file)
{
  const Grid_animation a(5, 4, 3);
  const std::string fresh = temporary_path("abandoned.glb");
  const std::string kept = temporary_path("kept.glb");
  write_text(kept, "previous");
  {
    SI::Gltf_animation_writer writer(fresh, a.faces, a.vertices(), a.times);
    writer.add_frame(a.frames[0]);
    writer.add_frame(a.frames[1]);
  }
  BOOST_TEST(!fs::exists(fresh));
  BOOST_TEST(no_partial_files(fresh));
  {
    SI::Gltf_animation_writer writer(kept, a.faces, a.vertices(), a.times);
    writer.add_frame(a.frames[0]);
    BOOST_TEST(fs::file_size(kept + ".bin.partial") == 12 * a.faces.size() + 24 * a.vertices());
  }
  BOOST_TEST(file_bytes(kept) == "previous");
  BOOST_TEST(no_partial_files(kept));
  {
    SI::Gltf_animation_writer writer(kept, a.faces, a.vertices(), a.times);
    writer.add_frame(a.frames[0]);
    BOOST_CHECK_THROW(writer.finish(), SI::Invalid_input); // too few frames
    BOOST_TEST(file_bytes(kept) == "previous");
  }
  BOOST_TEST(no_partial_files(kept));
  fs::remove(kept);
}

// write_glb() under a Cancellation_scope stops at a frame or while it copies the frames into
// the file: Cancelled, the file that was there as it was, no partial file. Stopping at the
// n-th checkpoint for every n up to the last reaches every checkpoint; past it, the file
// is written.
BOOST_AUTO_TEST_CASE(cancelled_write_leaves_the_previous_file)
{
  const Grid_animation a(300, 300, 4); // about 11 MB of data: a checkpoint per MiB of the copy
  const std::string kept = temporary_path("cancelled.glb");
  int checkpoints = 0;
  for(int stop_at = 1;; ++stop_at)
  {
    write_text(kept, "previous");
    int calls = 0;
    bool cancelled = false;
    try
    {
      const SI::Cancellation_scope scope([&] { return ++calls == stop_at; });
      SI::write_glb(kept, a.faces, a.frames, a.times);
    }
    catch(const SI::Cancelled&)
    {
      cancelled = true;
    }
    BOOST_TEST(no_partial_files(kept));
    if(!cancelled)
    {
      BOOST_TEST(file_bytes(kept).compare(0, 4, "glTF") == 0);
      checkpoints = calls;
      break;
    }
    BOOST_TEST(file_bytes(kept) == "previous", "stopped at checkpoint " << stop_at);
  }
  BOOST_TEST(checkpoints >= int(a.frames.size()) + 2); // a frame each, and every MiB of the copy
  fs::remove(kept);
}

// The size bound of a .glb, and the other checks of check_glb_animation(), come before any
// frame and any file.
BOOST_AUTO_TEST_CASE(size_bound_is_refused_before_frames)
{
  const std::string file = temporary_path("huge.glb");
  const std::vector<std::array<int, 3> > faces{{0, 1, 2}};
  auto start = [&](std::size_t vertices, const std::vector<double>& times) {
    return message_of([&] { SI::Gltf_animation_writer writer(file, faces, vertices, times); });
  };
  BOOST_TEST(start(100000000, {0.0, 1.0}).find("exceed the 4 GB") != std::string::npos);
  BOOST_TEST(start(3, SI::evenly_spaced_frame_times(40000)).find("exceed the 4 GB") != std::string::npos);
  BOOST_TEST(start(3, {0.0, 0.5, 0.5}) == message_of([] { SI::check_glb_animation(3, 1, {0.0, 0.5, 0.5}); }));
  BOOST_TEST(start(2, {0.0}).find("face 0 refers to vertex 2 of 2") != std::string::npos);
  BOOST_TEST(!fs::exists(file));
  BOOST_TEST(no_partial_files(file));
  std::ostringstream out;
  BOOST_CHECK_THROW(SI::Gltf_animation_writer(out, faces, 100000000, {0.0, 1.0}), SI::Invalid_input);
  BOOST_TEST(out.str().empty());
  BOOST_CHECK_THROW(SI::Gltf_animation_writer(temporary_path("missing_folder/x.glb"), faces, 3, {0.0}),
                    SI::Invalid_input);
}

// A frame of another vertex count, or with a coordinate that is not finite or does not fit
// a float, is refused and not added: the frames after it make the same file.
BOOST_AUTO_TEST_CASE(bad_frames_throw_and_are_not_added)
{
  const Grid_animation a(6, 3, 4);
  const std::string file = temporary_path("bad_frames.glb");
  SI::Gltf_animation_writer writer(file, a.faces, a.vertices(), a.times);
  writer.add_frame(a.frames[0]);
  SI::Point_matrix bad = a.frames[1];
  bad.conservativeResize(bad.rows() - 1, 3);
  BOOST_TEST(message_of([&] { writer.add_frame(bad); }) == "glTF export: frame 1 has " +
                                                             std::to_string(a.vertices() - 1) +
                                                             " vertices, the animation has " +
                                                             std::to_string(a.vertices()));
  bad = a.frames[1];
  bad(4, 2) = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(message_of([&] { writer.add_frame(bad); }) == "glTF export: frame 1, vertex 4 has a non-finite coordinate");
  bad(4, 2) = std::numeric_limits<double>::infinity();
  BOOST_CHECK_THROW(writer.add_frame(bad), SI::Invalid_input);
  bad(4, 2) = 1e39;
  BOOST_TEST(message_of([&] { writer.add_frame(bad); }).find("too large for a float") != std::string::npos);
  for(std::size_t f = 1; f < a.frames.size(); ++f)
    writer.add_frame(a.frames[f]);
  writer.finish();
  std::ostringstream expected(std::ios::out | std::ios::binary);
  SI::write_glb(expected, a.faces, a.frames, a.times);
  BOOST_TEST((file_bytes(file) == expected.str()));
  fs::remove(file);
}

// The writer takes exactly as many frames as times: one more throws, fewer throw at
// finish(), and a finished writer takes nothing more.
BOOST_AUTO_TEST_CASE(frame_count_is_checked)
{
  const Grid_animation a(4, 4, 2);
  std::ostringstream out(std::ios::out | std::ios::binary);
  SI::Gltf_animation_writer writer(out, a.faces, a.vertices(), a.times);
  writer.add_frame(a.frames[0]);
  BOOST_TEST(message_of([&] { writer.finish(); }) == "glTF export: 1 of the 2 frames of the animation were added");
  BOOST_TEST(out.str().empty());
  writer.add_frame(a.frames[1]);
  BOOST_TEST(message_of([&] { writer.add_frame(a.frames[1]); }) ==
             "glTF export: frame 2 is one more than the 2 frames of the animation");
  writer.finish();
  BOOST_TEST(!out.str().empty());
  BOOST_CHECK_THROW(writer.finish(), SI::Invalid_input);
  BOOST_CHECK_THROW(writer.add_frame(a.frames[0]), SI::Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()

#endif // SHAPE_INTERPOLATION_HAS_TINYGLTF
