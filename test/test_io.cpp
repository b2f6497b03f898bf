// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Input and output (IO/): meshes as scanners and modelling programs write them (faces of
// more than 3 vertices, non-manifold vertices), and, when TinyGLTF is available, animated
// .glb files (Write_gltf.h): the
// frames read back with TinyGLTF, and the Gltf_animation_writer, which streams a .glb frame
// by frame, against TinyGLTF's own serialisation of morph_animation_model().

#include <boost/test/unit_test.hpp>

#include "Mesh_file_checks.h"
#include "Test_helpers.h"
#include "fuzz/Fuzz_input.h"

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Shape_space/Key_frame_path.h>
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
#include <Shape_interpolation/IO/Write_gltf.h>
#endif

#include <CGAL/IO/polygon_soup_io.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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
namespace SIP = Shape_interpolation::parameters;
namespace SF = Shape_interpolation::fuzz;
namespace fs = std::filesystem;

namespace {

typedef SF::Mesh Mesh;
typedef SI::Point_matrix Point_matrix;

} // namespace

// Meshes as scanners and modelling programs write them: faces of more than 3 vertices,
// triangulated by the fan of their first vertex, and non-manifold vertices, split, read,
// interpolated and written back with the file's vertices and faces.
BOOST_AUTO_TEST_SUITE(real_world_meshes)

namespace {

typedef std::vector<std::array<double, 3> > Points;
typedef std::vector<std::vector<std::size_t> > Polygons;

// An OBJ (`obj`) or OFF file of `points` and `polygons`.
std::string mesh_text(const Points& points, const Polygons& polygons, bool obj)
{
  std::ostringstream text;
  text.precision(17);
  if(!obj)
    text << "OFF\n" << points.size() << " " << polygons.size() << " 0\n";
  for(const std::array<double, 3>& p : points)
    text << (obj ? "v " : "") << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const std::vector<std::size_t>& polygon : polygons)
  {
    text << (obj ? "f" : std::to_string(polygon.size()));
    for(std::size_t v : polygon)
      text << " " << v + (obj ? 1 : 0);
    text << "\n";
  }
  return text.str();
}

// Two tetrahedra sharing vertex 0, a vertex whose faces form two fans; in `bent` the
// second one turned by 40 degrees about the y axis through the shared vertex and the
// first one stretched.
Points pinch_points(bool bent)
{
  Points p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  if(!bent)
    return p;
  const double c = std::cos(0.7), s = std::sin(0.7);
  for(std::size_t v = 4; v < 7; ++v)
    p[v] = {c * p[v][0] + s * p[v][2], p[v][1], -s * p[v][0] + c * p[v][2]};
  p[3][2] = 1.5;
  return p;
}
const Polygons pinch_faces{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};

// A grid of `n` x `n` quads in the plane z = 0, or bent into z = 0.4 x^2.
Points grid_points(int n, bool bent)
{
  Points p;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      const double x = double(i) / n, y = double(j) / n;
      p.push_back({x, y, bent ? 0.4 * x * x : 0.});
    }
  return p;
}
Polygons grid_faces(int n)
{
  Polygons f;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      const std::size_t v = std::size_t(j * (n + 1) + i);
      f.push_back({v, v + 1, v + std::size_t(n) + 2, v + std::size_t(n) + 1});
    }
  return f;
}

// A closed prism over a regular `n`-gon: two n-gon caps and n quads; in `bent` its top
// turned by 20 degrees and raised.
Points prism_points(std::size_t n, bool bent)
{
  Points p;
  for(int level = 0; level < 2; ++level)
    for(std::size_t k = 0; k < n; ++k)
    {
      const double a = 2 * 3.14159265358979323846 * double(k) / double(n) + (bent && level == 1 ? 0.35 : 0.);
      p.push_back({std::cos(a), std::sin(a), level * (bent ? 1.4 : 1.)});
    }
  return p;
}
Polygons prism_faces(std::size_t n)
{
  Polygons f(2);
  for(std::size_t k = 0; k < n; ++k)
  {
    f[0].push_back(n - 1 - k); // the bottom, seen from below
    f[1].push_back(n + k);
    f.push_back({k, (k + 1) % n, n + (k + 1) % n, n + k});
  }
  return f;
}

Point_matrix points_of(const Mesh& mesh)
{
  Point_matrix x(static_cast<Eigen::Index>(num_vertices(mesh)), 3);
  for(Mesh::Vertex_index v : vertices(mesh))
    x.row(v.idx()) << mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z();
  return x;
}

// Reads the two poses `a` and `b` of `polygons`, written as OBJ and as OFF files, checks what
// read_pose() made of them (`copies` copies of split vertices), interpolates them, and
// checks the frames: the weights of a pose give it exactly, a middle frame is finite and,
// written with the file's vertices and faces, reads back with as many.
void check_poses(const Points& a, const Points& b, const Polygons& polygons, const std::string& name,
                 std::size_t copies)
{
  const test_helpers::Mesh_files files("real_world_meshes");
  for(const bool obj : {true, false})
  {
    const std::string extension = obj ? ".obj" : ".off";
    std::vector<Mesh> poses(2);
    SI::Pose_file_faces faces;
    SI::read_pose(files.write(name + "_a" + extension, mesh_text(a, polygons, obj)), poses[0], faces);
    SI::read_pose(files.write(name + "_b" + extension, mesh_text(b, polygons, obj)), poses[1]);
    BOOST_TEST(faces.polygons == polygons, name);
    BOOST_TEST(faces.vertex_count == a.size(), name);
    BOOST_TEST(faces.copied_vertices.size() == copies, name);
    BOOST_TEST(num_vertices(poses[0]) == a.size() + copies, name);
    const SI::Multiscale_interpolation<> interpolation(poses);
    for(std::size_t p = 0; p < 2; ++p)
    {
      const Points& pose = p == 0 ? a : b;
      const Point_matrix x = interpolation.interpolate({p == 0 ? 1. : 0., p == 0 ? 0. : 1.});
      BOOST_TEST(x.rows() == static_cast<Eigen::Index>(a.size() + copies), name);
      for(std::size_t v = 0; v < pose.size(); ++v)
        for(int k = 0; k < 3; ++k)
          BOOST_TEST(x(static_cast<Eigen::Index>(v), k) == pose[v][k], name << " pose " << p << " vertex " << v);
      for(std::size_t c = 0; c < copies; ++c)
        BOOST_TEST((x.row(static_cast<Eigen::Index>(a.size() + c)) ==
                    x.row(static_cast<Eigen::Index>(faces.copied_vertices[c]))), name);
    }
    const Point_matrix middle = interpolation.interpolate({0.5, 0.5});
    BOOST_TEST(middle.allFinite(), name);
    BOOST_TEST(test_helpers::max_distance(middle, points_of(poses[0])) > 0.01, name);
    std::vector<test_helpers::K::Point_3> points;
    for(std::size_t v = 0; v < faces.vertex_count; ++v)
      points.emplace_back(middle(Eigen::Index(v), 0), middle(Eigen::Index(v), 1), middle(Eigen::Index(v), 2));
    const std::string written = (files.folder / (name + "_middle" + extension)).string();
    BOOST_TEST(CGAL::IO::write_polygon_soup(written, points, faces.polygons, CGAL::parameters::stream_precision(17)));
    SI::internal::Polygon_soup soup;
    SI::internal::read_pose_file(written, soup);
    BOOST_TEST(soup.points.size() == a.size(), name);
    BOOST_TEST(soup.polygons == polygons, name);
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(pinch_vertex_is_split_and_written_back)
{
  check_poses(pinch_points(false), pinch_points(true), pinch_faces, "pinch", 1);
}

BOOST_AUTO_TEST_CASE(quads_are_triangulated_and_written_back)
{
  check_poses(grid_points(4, false), grid_points(4, true), grid_faces(4), "quad_grid", 0);
}

BOOST_AUTO_TEST_CASE(pentagons_and_hexagons_are_triangulated_and_written_back)
{
  check_poses(prism_points(5, false), prism_points(5, true), prism_faces(5), "pentagonal_prism", 0);
  check_poses(prism_points(6, false), prism_points(6, true), prism_faces(6), "hexagonal_prism", 0);
}

// A face of n vertices gives the n - 2 triangles of the fan of its first vertex, in order,
// in every format.
BOOST_AUTO_TEST_CASE(fan_of_the_first_vertex)
{
  const test_helpers::Mesh_files files("real_world_meshes");
  Points hexagon = prism_points(6, false);
  hexagon.resize(6);
  const Polygons face{{2, 3, 4, 5, 0, 1}};
  std::string ply = "ply\nformat ascii 1.0\nelement vertex 6\nproperty double x\nproperty double y\n"
                    "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  ply += mesh_text(hexagon, face, false).substr(std::string("OFF\n6 1 0\n").size());
  const std::vector<std::array<std::size_t, 3> > fan{{2, 3, 4}, {2, 4, 5}, {2, 5, 0}, {2, 0, 1}};
  for(const std::string& path : {files.write("hexagon.obj", mesh_text(hexagon, face, true)),
                                 files.write("hexagon.off", mesh_text(hexagon, face, false)),
                                 files.write("hexagon.ply", ply)})
  {
    SI::Triangle_soup soup;
    SI::internal::read_pose_file(path, soup);
    BOOST_TEST((soup.triangles == fan), path);
  }
}

// Non-manifold edges are refused naming their vertices as the file numbers them; a
// non-manifold vertex is refused by the soup reader that does not split (Python's arrays).
BOOST_AUTO_TEST_CASE(non_manifold_edges_are_named)
{
  const test_helpers::Mesh_files files("real_world_meshes");
  const Points points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  const Polygons fin{{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  test_helpers::check_refused(files.write("fin.obj", mesh_text(points, fin, true)),
                              {"non-manifold edge", "the edge of vertices 1 and 2"});
  test_helpers::check_refused(files.write("fin.off", mesh_text(points, fin, false)),
                              {"non-manifold edge", "the edge of vertices 0 and 1"});
  const Polygons flipped{{0, 1, 2}, {0, 1, 3}};
  const Points four(points.begin(), points.begin() + 4);
  test_helpers::check_refused(files.write("flipped.obj", mesh_text(four, flipped, true)),
                              {"inconsistent orientation", "the edge of vertices 1 and 2"});
  SI::Triangle_soup soup;
  soup.points = pinch_points(false);
  for(const std::vector<std::size_t>& f : pinch_faces)
    soup.triangles.push_back({f[0], f[1], f[2]});
  Mesh mesh;
  try
  {
    SI::triangle_soup_to_pose(soup, "pinch", mesh);
    BOOST_ERROR("a non-manifold vertex was accepted");
  }
  catch(const SI::Invalid_input& e)
  {
    BOOST_TEST(std::string(e.what()) == "pinch: not an oriented manifold surface (non-manifold vertex 0: its faces "
                                        "form several fans)");
  }
  test_helpers::check_refused(files.write("segment.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1 # a segment\n"),
                              {"face 0 has 2 vertices, fewer than 3", "line 6"});
}

BOOST_AUTO_TEST_SUITE_END()

#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF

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

namespace {

using test_helpers::key;

} // namespace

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
    const SI::Multiscale_interpolation<> interpolation(poses);
    faces = interpolation.connectivity().faces();
    const SI::Key_frame_path path({key(0, {1, 0}), key(2, {0, 1})});
    times = path.sample_times(5);
    frames = interpolation.interpolate_frames(path.sample(5));
  }
  std::vector<std::array<int, 3> > faces;
  std::vector<SI::Point_matrix> frames;
  std::vector<double> times;
};

// The STEP animation of the node's weights in `model` (of `data`): frame i shows target i - 1
// alone, at the frame's time.
void check_step_animation(const tinygltf::Model& model, const Five_frames& data)
{
  const std::size_t nf = data.frames.size();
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

  check_step_animation(model, data);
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
