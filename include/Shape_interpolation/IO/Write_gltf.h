// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_WRITE_GLTF_H
#define SHAPE_INTERPOLATION_IO_WRITE_GLTF_H

/// \file Write_gltf.h
/// Export of interpolated frames as one animated glTF 2.0 binary file (.glb): the first
/// frame is the mesh, every further frame a morph target, and a STEP animation shows the
/// frames one after the other in any glTF viewer (Blender, three.js, Babylon.js, ...).
/// `write_glb()` writes frames that are all in memory; `Gltf_animation_writer` writes the
/// same file from frames given one at a time, each as it is made, keeping their data on
/// disk until the file is complete.
///
/// This header needs TinyGLTF (https://github.com/syoyo/tinygltf, 2.x). Debian and Ubuntu
/// ship it as the shared library of `libtinygltf-dev`, which contains the implementation:
/// link it (CMake: `find_package(TinyGLTF)` and `TinyGLTF::TinyGLTF`, or `-ltinygltf`) and
/// define nothing. With upstream's header-only tiny_gltf.h instead, define
/// `TINYGLTF_IMPLEMENTATION` (and, since no images are written, optionally
/// `TINYGLTF_NO_STB_IMAGE` and `TINYGLTF_NO_STB_IMAGE_WRITE`) in exactly one translation
/// unit before including tiny_gltf.h or this header, with nlohmann/json available.
/// The Shape_interpolation build enables it with `SHAPE_INTERPOLATION_WITH_TINYGLTF`, which
/// defines `SHAPE_INTERPOLATION_HAS_TINYGLTF` when TinyGLTF is found.
///
/// Precision: glTF stores positions as 32-bit floats. Every coordinate is rounded to the
/// nearest float; the displacement of a morph target is the difference of the rounded
/// positions, rounded to float, so a viewer showing target i reproduces frame i to float
/// precision (a relative error of about 1e-7 of the coordinates' magnitude). Times are
/// rounded to float too.

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>

#if defined(__has_include)
#if !__has_include(<tiny_gltf.h>)
#error "Shape_interpolation/IO/Write_gltf.h needs TinyGLTF's tiny_gltf.h (Debian: libtinygltf-dev)"
#endif
#endif
#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// Options of the glTF export.
struct Gltf_animation_options
{
  /// Write per-vertex normals (area-weighted averages of the face normals) for the base
  /// mesh and, as morph-target displacements, for every further frame, so that shading
  /// follows the frames. Without them viewers compute flat normals themselves.
  bool normals = true;
  /// The name of the node, mesh and animation.
  std::string name = "Shape_interpolation";
};

/// \ingroup PkgShapeInterpolationRef
/// `n` frame times in seconds, `1 / frames_per_second` apart, starting at 0.
/// \throws Invalid_input if `frames_per_second` is not positive and finite.
inline std::vector<double> evenly_spaced_frame_times(std::size_t n, double frames_per_second = 24)
{
  if(!(frames_per_second > 0) || !std::isfinite(frames_per_second))
    throw Invalid_input("frames per second must be positive and finite");
  std::vector<double> times(n);
  for(std::size_t i = 0; i < n; ++i)
    times[i] = static_cast<double>(i) / frames_per_second;
  return times;
}

namespace internal {

// `values` (4-byte floats or unsigned integers) appended to `out` as little-endian bytes.
template <class T>
void append_little_endian(std::vector<unsigned char>& out, const std::vector<T>& values)
{
  static_assert(sizeof(T) == 4, "glTF data are written as 4-byte values");
  out.reserve(out.size() + 4 * values.size());
  for(const T& v : values)
  {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    for(int b = 0; b < 4; ++b)
      out.push_back(static_cast<unsigned char>((bits >> (8 * b)) & 0xffu));
  }
}

// The `min` and `max` of a glTF accessor, one per component.
struct Gltf_bounds
{
  std::vector<double> min, max;
};

// The bounds of `values`, `components` interleaved components.
inline Gltf_bounds float_bounds(const std::vector<float>& values, int components)
{
  Gltf_bounds bounds;
  bounds.min.assign(components, std::numeric_limits<double>::infinity());
  bounds.max.assign(components, -std::numeric_limits<double>::infinity());
  for(std::size_t i = 0; i < values.size(); ++i)
  {
    const std::size_t c = i % static_cast<std::size_t>(components);
    bounds.min[c] = std::min(bounds.min[c], static_cast<double>(values[i]));
    bounds.max[c] = std::max(bounds.max[c], static_cast<double>(values[i]));
  }
  return bounds;
}

// The views and accessors of a glTF model's one buffer, without its data: each view holds
// 4-byte values and starts where the previous one ends (so at a multiple of 4).
class Gltf_layout_builder
{
public:
  explicit Gltf_layout_builder(tinygltf::Model& model) : m_model(model)
  {
    m_model.buffers.resize(1);
  }

  // Appends a view of `count` elements of `type` (TINYGLTF_TYPE_*) of `components` float
  // or uint32 components for `target`, and its accessor with `bounds` if not null; returns
  // the accessor's index.
  int add(std::size_t count, int type, int components, bool is_float, int target, const Gltf_bounds* bounds)
  {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = m_byte_length;
    view.byteLength = count * static_cast<std::size_t>(components) * 4;
    view.target = target;
    m_byte_length += view.byteLength;
    m_model.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(m_model.bufferViews.size()) - 1;
    accessor.byteOffset = 0;
    accessor.componentType = is_float ? TINYGLTF_COMPONENT_TYPE_FLOAT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.count = count;
    accessor.type = type;
    if(bounds)
    {
      accessor.minValues = bounds->min;
      accessor.maxValues = bounds->max;
    }
    m_model.accessors.push_back(accessor);
    return static_cast<int>(m_model.accessors.size()) - 1;
  }

  // The bytes of all views so far.
  std::size_t byte_length() const { return m_byte_length; }

private:
  tinygltf::Model& m_model;
  std::size_t m_byte_length = 0;
};

// The rows of `x` rounded to float, row-major; throws if one does not fit a float.
inline std::vector<float> float_rows(const Point_matrix& x, std::size_t frame)
{
  std::vector<float> out(static_cast<std::size_t>(x.rows()) * 3);
  for(Eigen::Index v = 0; v < x.rows(); ++v)
    for(int c = 0; c < 3; ++c)
    {
      const double value = x(v, c);
      if(!std::isfinite(value))
        throw Invalid_input("glTF export: frame " + std::to_string(frame) + ", vertex " + std::to_string(v) +
                            " has a non-finite coordinate");
      if(std::abs(value) > static_cast<double>(std::numeric_limits<float>::max()))
        throw Invalid_input("glTF export: frame " + std::to_string(frame) + ", vertex " + std::to_string(v) +
                            " has a coordinate too large for a float");
      out[static_cast<std::size_t>(v) * 3 + static_cast<std::size_t>(c)] = static_cast<float>(value);
    }
  return out;
}

// Unit area-weighted vertex normals of the float positions `p` (row-major); (0, 0, 1) at
// vertices whose faces have no area.
inline std::vector<float> vertex_normals(const std::vector<std::array<int, 3> >& faces, const std::vector<float>& p)
{
  const std::size_t n = p.size() / 3;
  std::vector<double> sum(n * 3, 0.0);
  for(const std::array<int, 3>& f : faces)
  {
    double e1[3], e2[3];
    for(int c = 0; c < 3; ++c)
    {
      e1[c] = static_cast<double>(p[3 * static_cast<std::size_t>(f[1]) + c]) - p[3 * static_cast<std::size_t>(f[0]) + c];
      e2[c] = static_cast<double>(p[3 * static_cast<std::size_t>(f[2]) + c]) - p[3 * static_cast<std::size_t>(f[0]) + c];
    }
    const double cross[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                             e1[0] * e2[1] - e1[1] * e2[0]};
    for(int corner = 0; corner < 3; ++corner)
      for(int c = 0; c < 3; ++c)
        sum[3 * static_cast<std::size_t>(f[corner]) + c] += cross[c];
  }
  std::vector<float> normals(n * 3);
  for(std::size_t v = 0; v < n; ++v)
  {
    const double length = std::sqrt(sum[3 * v] * sum[3 * v] + sum[3 * v + 1] * sum[3 * v + 1] +
                                    sum[3 * v + 2] * sum[3 * v + 2]);
    for(int c = 0; c < 3; ++c)
      normals[3 * v + c] = length > 0 && std::isfinite(length) ? static_cast<float>(sum[3 * v + c] / length)
                                                               : (c == 2 ? 1.0f : 0.0f);
  }
  return normals;
}

// b - a, element-wise, rounded to float.
inline std::vector<float> float_difference(const std::vector<float>& b, const std::vector<float>& a)
{
  std::vector<float> d(a.size());
  for(std::size_t i = 0; i < a.size(); ++i)
    d[i] = static_cast<float>(static_cast<double>(b[i]) - static_cast<double>(a[i]));
  return d;
}

// The number of vertices of `frames`, after the checks of `morph_animation_model()` on the
// frames: at least one, one time each, all of one vertex count.
inline Eigen::Index checked_vertex_count(const std::vector<Point_matrix>& frames, const std::vector<double>& times)
{
  if(frames.empty())
    throw Invalid_input("glTF export: no frames");
  if(times.size() != frames.size())
    throw Invalid_input("glTF export: " + std::to_string(times.size()) + " times for " +
                        std::to_string(frames.size()) + " frames");
  const Eigen::Index n = frames[0].rows();
  for(std::size_t f = 1; f < frames.size(); ++f)
    if(frames[f].rows() != n)
      throw Invalid_input("glTF export: frame " + std::to_string(f) + " has " + std::to_string(frames[f].rows()) +
                          " vertices, frame 0 has " + std::to_string(n));
  return n;
}

// The vertex indices of `faces`, checked against `n` vertices.
inline std::vector<std::uint32_t> triangle_indices(const std::vector<std::array<int, 3> >& faces, Eigen::Index n)
{
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * faces.size());
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(int v : faces[f])
    {
      if(v < 0 || v >= n)
        throw Invalid_input("glTF export: face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                            " of " + std::to_string(n));
      indices.push_back(static_cast<std::uint32_t>(v));
    }
  return indices;
}

// `times` as floats, after the checks of `check_glb_animation()`.
inline std::vector<float> checked_float_times(std::size_t vertices, std::size_t faces, const std::vector<double>& times,
                                              const Gltf_animation_options& options)
{
  if(times.empty())
    throw Invalid_input("glTF export: no frames");
  if(vertices == 0)
    throw Invalid_input("glTF export: the frames have no vertices");
  if(faces == 0)
    throw Invalid_input("glTF export: no faces");
  // One vertex attribute per frame (two with normals) of 12 bytes per vertex, the indices,
  // the animation, and the JSON (under 1 kB per frame); a .glb holds at most 2^32 - 1 bytes
  // in all.
  const double frames = static_cast<double>(times.size());
  const double bytes = 12.0 * static_cast<double>(vertices) * frames * (options.normals ? 2 : 1) +
                       12.0 * static_cast<double>(faces) + 4.0 * frames * frames + 1024.0 * frames + 1e6;
  if(bytes > 4294967295.0)
    throw Invalid_input("glTF export: " + std::to_string(times.size()) + " frames of " + std::to_string(vertices) +
                        " vertices exceed the 4 GB of a .glb");
  // "glTF export: the time of frame i, t s," (frames by index, times in seconds).
  auto time = [&](std::size_t i) {
    return "glTF export: the time of frame " + std::to_string(i) + ", " + exact_number(times[i]) + " s,";
  };
  std::vector<float> result(times.size());
  for(std::size_t i = 0; i < times.size(); ++i)
  {
    if(!std::isfinite(times[i]) || times[i] < 0)
      throw Invalid_input(time(i) +
                          (std::isfinite(times[i]) ? " is negative (animations start at 0)" : " is not finite"));
    if(times[i] > static_cast<double>(std::numeric_limits<float>::max()))
      throw Invalid_input(time(i) + " does not fit a float");
    result[i] = static_cast<float>(times[i]);
    if(i > 0 && !(result[i] > result[i - 1]))
      throw Invalid_input(time(i) + " is not after that of frame " + std::to_string(i - 1) + ", " +
                          exact_number(times[i - 1]) + " s" +
                          (times[i] > times[i - 1] ? ", once both are rounded to float" : "") +
                          " (frame times must increase strictly)");
  }
  return result;
}

// The data of the frames in the buffer, one frame at a time: frame 0's positions (and
// normals), then every further frame's displacements from frame 0's (and those of its
// normals). Keeps frame 0's positions and normals only.
class Morph_frame_encoder
{
public:
  Morph_frame_encoder(const std::vector<std::array<int, 3> >& faces, bool normals) : m_faces(faces), m_normals(normals)
  {}

  // The bytes of frame `index` (0 first, then in any order); `bounds` receives those of
  // its positions (frame 0) or position displacements.
  std::vector<unsigned char> encode(const Point_matrix& x, std::size_t index, Gltf_bounds& bounds)
  {
    const std::vector<float> p = float_rows(x, index);
    std::vector<unsigned char> bytes;
    if(index == 0)
    {
      m_base = p;
      if(m_normals)
        m_base_normals = vertex_normals(m_faces, p);
    }
    const std::vector<float> positions = index == 0 ? p : float_difference(p, m_base);
    bounds = float_bounds(positions, 3);
    append_little_endian(bytes, positions);
    if(m_normals)
      append_little_endian(bytes, index == 0 ? m_base_normals
                                             : float_difference(vertex_normals(m_faces, p), m_base_normals));
    return bytes;
  }

private:
  std::vector<std::array<int, 3> > m_faces;
  bool m_normals;
  std::vector<float> m_base, m_base_normals;
};

// The data of the step animation, after the frames': the times, then row by row the
// weights (row i: 1 for target i - 1, 0 elsewhere), each passed to `sink` as bytes. None
// for a single frame.
template <class Sink>
void step_animation_data(const std::vector<float>& times, Sink&& sink)
{
  if(times.size() < 2)
    return;
  std::vector<unsigned char> bytes;
  append_little_endian(bytes, times);
  sink(bytes);
  std::vector<float> row(times.size() - 1);
  for(std::size_t i = 0; i < times.size(); ++i)
  {
    std::fill(row.begin(), row.end(), 0.0f);
    if(i >= 1)
      row[i - 1] = 1.0f;
    bytes.clear();
    append_little_endian(bytes, row);
    sink(bytes);
  }
}

// The material, mesh, node and scene of `primitive` with `targets` morph targets.
inline void add_scene(tinygltf::Model& model, tinygltf::Primitive primitive, std::size_t targets,
                      const std::string& name)
{
  tinygltf::Material material;
  material.name = name;
  material.doubleSided = true;
  material.pbrMetallicRoughness.baseColorFactor = {0.8, 0.8, 0.8, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.6;
  model.materials.push_back(material);
  primitive.material = 0;

  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(primitive);
  mesh.weights.assign(targets, 0.0);
  model.meshes.push_back(mesh);

  tinygltf::Node node;
  node.name = name;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
}

// The step animation of the node's weights: at time i, 1 for target i - 1 (all 0 at i = 0).
inline void add_step_animation(tinygltf::Model& model, Gltf_layout_builder& layout, const std::vector<float>& times,
                               const std::string& name)
{
  const Gltf_bounds time_bounds = float_bounds(times, 1);
  tinygltf::AnimationSampler sampler;
  sampler.input = layout.add(times.size(), TINYGLTF_TYPE_SCALAR, 1, true, 0, &time_bounds);
  sampler.output = layout.add(times.size() * (times.size() - 1), TINYGLTF_TYPE_SCALAR, 1, true, 0, nullptr);
  sampler.interpolation = "STEP";
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  tinygltf::Animation animation;
  animation.name = name;
  animation.samplers.push_back(sampler);
  animation.channels.push_back(channel);
  model.animations.push_back(animation);
}

// The model of `morph_animation_model()` without its buffer's data, whose bytes are
// `byte_length`: the indices of `faces` triangles, then the data of every frame (see
// Morph_frame_encoder; `bounds[f]` the bounds of frame f's), then the step animation's.
inline tinygltf::Model morph_model_structure(std::size_t vertices, std::size_t faces, const std::vector<float>& times,
                                             const std::vector<Gltf_bounds>& bounds,
                                             const Gltf_animation_options& options, std::size_t& byte_length)
{
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "Shape_interpolation";
  Gltf_layout_builder layout(model);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.indices =
    layout.add(3 * faces, TINYGLTF_TYPE_SCALAR, 1, false, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, nullptr);
  for(std::size_t f = 0; f < times.size(); ++f)
  {
    std::map<std::string, int> attributes;
    attributes["POSITION"] = layout.add(vertices, TINYGLTF_TYPE_VEC3, 3, true, TINYGLTF_TARGET_ARRAY_BUFFER, &bounds[f]);
    if(options.normals)
      attributes["NORMAL"] = layout.add(vertices, TINYGLTF_TYPE_VEC3, 3, true, TINYGLTF_TARGET_ARRAY_BUFFER, nullptr);
    if(f == 0)
      primitive.attributes = attributes;
    else
      primitive.targets.push_back(attributes);
  }
  add_scene(model, primitive, times.size() - 1, options.name);
  if(times.size() >= 2)
    add_step_animation(model, layout, times, options.name);
  model.buffers[0].name = options.name;
  byte_length = layout.byte_length();
  return model;
}

// The JSON chunk's text of the .glb of `model`, as TinyGLTF writes it, with `byte_length`
// as the byteLength of buffer 0, which holds no data (TinyGLTF takes a buffer's byteLength
// from its data; the JSON cannot name the buffer otherwise, since "buffers" is a key
// nowhere else).
inline std::string glb_json(const tinygltf::Model& model, std::size_t byte_length)
{
  tinygltf::TinyGLTF gltf;
  std::ostringstream glb(std::ios::out | std::ios::binary);
  if(!gltf.WriteGltfSceneToStream(&model, glb, false, true) || !glb)
    throw Invalid_input("glTF export: TinyGLTF could not serialise the model");
  // Without data there is no BIN chunk: the 12-byte header, the chunk's 8, the JSON padded
  // with spaces.
  std::string json = glb.str();
  json.erase(0, (std::min)(json.size(), std::size_t(20)));
  json.erase(json.find_last_not_of(' ') + 1);
  const std::string empty = "\"buffers\":[{\"byteLength\":0";
  const std::size_t at = json.find(empty);
  if(at == std::string::npos || json.find(empty, at + 1) != std::string::npos)
    throw Invalid_input("glTF export: unexpected JSON from TinyGLTF (no single empty buffer)");
  json.replace(at, empty.size(), "\"buffers\":[{\"byteLength\":" + std::to_string(byte_length));
  return json;
}

// `value` as 4 little-endian bytes on `out`.
inline void write_uint32(std::ostream& out, std::uint32_t value)
{
  char bytes[4];
  for(int b = 0; b < 4; ++b)
    bytes[b] = static_cast<char>((value >> (8 * b)) & 0xffu);
  out.write(bytes, 4);
}

// The 12-byte header of a .glb and its JSON chunk (`json` padded with spaces to a multiple
// of 4), and the 8 bytes that start a BIN chunk of `bin_length` bytes (a multiple of 4).
// \throws Invalid_input if the file would exceed 2^32 - 1 bytes.
inline void write_glb_start(std::ostream& out, const std::string& json, std::size_t bin_length)
{
  const std::size_t json_length = (json.size() + 3) / 4 * 4;
  const std::uint64_t total = 12 + 8 + static_cast<std::uint64_t>(json_length) + 8 + bin_length;
  if(total > 0xffffffffu)
    throw Invalid_input("glTF export: the file would have " + std::to_string(total) + " bytes, more than the 4 GB of a .glb");
  out.write("glTF", 4);
  write_uint32(out, 2);
  write_uint32(out, static_cast<std::uint32_t>(total));
  write_uint32(out, static_cast<std::uint32_t>(json_length));
  write_uint32(out, 0x4E4F534Au); // "JSON"
  out << json << std::string(json_length - json.size(), ' ');
  write_uint32(out, static_cast<std::uint32_t>(bin_length));
  write_uint32(out, 0x004E4942u); // "BIN"
}

// Copies the first `length` bytes of `in` to `out`, a cancellation checkpoint every MiB;
// false if `in` has fewer.
inline bool copy_bytes(std::istream& in, std::ostream& out, std::size_t length)
{
  std::vector<char> block(std::size_t(1) << 20);
  while(length > 0)
  {
    throw_if_cancelled();
    const std::size_t n = (std::min)(length, block.size());
    in.read(block.data(), static_cast<std::streamsize>(n));
    if(static_cast<std::size_t>(in.gcount()) != n)
      return false;
    out.write(block.data(), static_cast<std::streamsize>(n));
    length -= n;
  }
  return true;
}

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// Checks what `morph_animation_model()`, `write_glb()` and `Gltf_animation_writer` require
/// of an animation of `times.size()` frames of `vertices` vertices and `faces` faces at
/// `times` (seconds) before any frame exists, so that a program can refuse a bad animation
/// before it computes the frames: at least one frame, a vertex and a face; times finite,
/// non-negative, fitting a float and increasing strictly once rounded to float; at most the
/// 4 GB of a .glb. The frames' coordinates are checked by `write_glb()` and
/// `Gltf_animation_writer::add_frame()` only.
/// \throws Invalid_input naming the frame by its index and its time in seconds, e.g.
///         "glTF export: the time of frame 2, 0.5 s, is not after that of frame 1, 0.5 s
///         (frame times must increase strictly)".
inline void check_glb_animation(std::size_t vertices, std::size_t faces, const std::vector<double>& times,
                                const Gltf_animation_options& options = Gltf_animation_options())
{
  internal::checked_float_times(vertices, faces, times, options);
}

/// \ingroup PkgShapeInterpolationRef
/// The glTF 2.0 model of an animation of `frames` (one `Point_matrix` per frame, the
/// vertices of `faces`) shown at `times` (seconds):
/// - one scene, one node, one mesh with one triangle primitive: `POSITION` (float, with
///   `min` and `max`), `NORMAL` if `options.normals`, and the `faces` as unsigned 32-bit
///   indices; the positions are those of frame 0;
/// - for every frame i >= 1 a morph target with the `POSITION` displacement from frame 0
///   (with `min` and `max`) and, if `options.normals`, the `NORMAL` displacement; the
///   mesh's default `weights` are all 0 (frame 0 shows without animation);
/// - with two or more frames one animation with one channel on the node's `weights`:
///   a `STEP` sampler whose input is `times` and whose output at time i is the weight
///   vector with 1 for target i - 1 and 0 elsewhere (all 0 at i = 0).
///
/// A double-sided grey material is attached, so open surfaces show both sides.
/// Positions, displacements and times are rounded to float (see the file description).
/// \throws Invalid_input if `frames` is empty, the frames have different or zero vertex
///         counts, `faces` is empty or refers to a vertex outside the frames,
///         `times.size() != frames.size()`, a time is negative or not finite, the times
///         (rounded to float) do not increase strictly, a coordinate is not finite or does
///         not fit a float, or the data exceed what a .glb can hold (4 GB); every check
///         that needs no coordinate is that of `check_glb_animation()`.
inline tinygltf::Model morph_animation_model(const std::vector<std::array<int, 3> >& faces,
                                             const std::vector<Point_matrix>& frames,
                                             const std::vector<double>& times,
                                             const Gltf_animation_options& options = Gltf_animation_options())
{
  const Eigen::Index n = internal::checked_vertex_count(frames, times);
  const std::vector<float> float_times =
    internal::checked_float_times(static_cast<std::size_t>(n), faces.size(), times, options);
  std::vector<unsigned char> data;
  internal::append_little_endian(data, internal::triangle_indices(faces, n));
  internal::Morph_frame_encoder encoder(faces, options.normals);
  std::vector<internal::Gltf_bounds> bounds(frames.size());
  auto append = [&data](const std::vector<unsigned char>& bytes) { data.insert(data.end(), bytes.begin(), bytes.end()); };
  for(std::size_t f = 0; f < frames.size(); ++f)
    append(encoder.encode(frames[f], f, bounds[f]));
  internal::step_animation_data(float_times, append);
  std::size_t byte_length = 0;
  tinygltf::Model model =
    internal::morph_model_structure(static_cast<std::size_t>(n), faces.size(), float_times, bounds, options, byte_length);
  model.buffers[0].data = std::move(data);
  return model;
}

/// \ingroup PkgShapeInterpolationRef
/// Writes the glTF 2.0 binary (.glb) of `morph_animation_model()` one frame at a time, so
/// that its memory does not grow with the number of frames: the vertex and face counts and
/// the frame times are given first and checked as by `check_glb_animation()`, before any
/// frame exists; `add_frame()` then takes the frames in order, and `finish()` writes the
/// file. The bytes are those of `write_glb()` of the same frames.
///
/// Written to a file (the constructor with a `path`), the frames' data go to
/// `path + ".bin.partial"` as they come; `finish()` writes the .glb to `path + ".partial"`,
/// which then replaces `path`, and removes the data file. The writer keeps frame 0's
/// positions and normals, the faces, and the bounds of each frame's positions, and
/// `finish()` builds the JSON (under 1 kB per frame): beyond these, its memory does not
/// depend on the number of frames. Written to a stream, the frames' data are kept in
/// memory until `finish()` writes the .glb to the stream (its JSON, which comes first,
/// needs every frame's bounds).
///
/// A writer destroyed without a `finish()` that succeeded removes the files it made and
/// leaves a file that was at `path` as it was; so does a `finish()` that throws.
///
/// Typical use, the frames of an `Interpolation_path` `coherent`:
/// \code
/// Shape_interpolation::Gltf_animation_writer glb("out.glb", faces, vertices, times);
/// for(double t : parameters)
///   glb.add_frame(coherent.frame(t));
/// glb.finish();
/// \endcode
class Gltf_animation_writer
{
public:
  /// Starts the animation of `times.size()` frames of `vertices` vertices with `faces`,
  /// shown at `times` (seconds), in the file `path`.
  /// \throws Invalid_input as `check_glb_animation()`, if `faces` refers to a vertex
  ///         outside `vertices`, if `path` is empty, or naming `path` if the data file
  ///         cannot be written.
  Gltf_animation_writer(const std::string& path, const std::vector<std::array<int, 3> >& faces, std::size_t vertices,
                        const std::vector<double>& times,
                        const Gltf_animation_options& options = Gltf_animation_options())
    : Gltf_animation_writer(nullptr, path, faces, vertices, times, options)
  {}

  /// Starts the same animation on `out`, written by `finish()`.
  /// \throws Invalid_input as the constructor with a path.
  Gltf_animation_writer(std::ostream& out, const std::vector<std::array<int, 3> >& faces, std::size_t vertices,
                        const std::vector<double>& times,
                        const Gltf_animation_options& options = Gltf_animation_options())
    : Gltf_animation_writer(&out, std::string(), faces, vertices, times, options)
  {}

  Gltf_animation_writer(const Gltf_animation_writer&) = delete;
  Gltf_animation_writer& operator=(const Gltf_animation_writer&) = delete;

  /// Removes the data file of an animation that `finish()` did not write.
  ~Gltf_animation_writer()
  {
    if(!m_out && !m_finished)
    {
      m_data.reset();
      std::remove(data_path().c_str());
    }
  }

  /// Appends the next frame, the positions of the vertices (`frame.rows()` of them).
  /// \throws Invalid_input if the frame has another number of vertices or a coordinate
  ///         that is not finite or does not fit a float (the frame is then not added), if
  ///         all frames were added, or naming `path` if the data cannot be written.
  /// \throws Cancelled if a `Cancellation_scope` asks to stop (the frame is then not added).
  void add_frame(const Point_matrix& frame)
  {
    check_open();
    throw_if_cancelled();
    const std::size_t f = m_bounds.size();
    if(f == m_times.size())
      throw Invalid_input("glTF export: frame " + std::to_string(f) + " is one more than the " +
                          std::to_string(m_times.size()) + " frames of the animation");
    if(static_cast<std::size_t>(frame.rows()) != m_vertices)
      throw Invalid_input("glTF export: frame " + std::to_string(f) + " has " + std::to_string(frame.rows()) +
                          " vertices, the animation has " + std::to_string(m_vertices));
    internal::Gltf_bounds bounds;
    append(m_encoder.encode(frame, f, bounds));
    m_bounds.push_back(std::move(bounds));
  }

  /// Writes the .glb once every frame is added: to the stream, or to `path` (through
  /// `path + ".partial"`).
  /// \throws Invalid_input if fewer frames than times were added, or if writing fails
  ///         (naming `path`); the file at `path` is then as it was.
  /// \throws Cancelled if a `Cancellation_scope` asks to stop while the file is written (it
  ///         checks every MiB); the file at `path` is then as it was.
  void finish()
  {
    check_open();
    if(m_bounds.size() != m_times.size())
      throw Invalid_input("glTF export: " + std::to_string(m_bounds.size()) + " of the " +
                          std::to_string(m_times.size()) + " frames of the animation were added");
    std::size_t byte_length = 0;
    const tinygltf::Model model =
      internal::morph_model_structure(m_vertices, m_face_count, m_times, m_bounds, m_options, byte_length);
    const std::string json = internal::glb_json(model, byte_length);
    m_data->flush();
    if(!*m_data)
      throw write_error();
    m_data->seekg(0);
    if(m_out)
    {
      write(*m_out, json, byte_length);
      m_out->flush();
      if(!*m_out)
        throw Invalid_input("glTF export: write error");
    }
    else
      write_file(json, byte_length);
    m_finished = true;
    m_data.reset();
    if(!m_out)
      std::remove(data_path().c_str());
  }

private:
  Gltf_animation_writer(std::ostream* out, const std::string& path, const std::vector<std::array<int, 3> >& faces,
                        std::size_t vertices, const std::vector<double>& times, const Gltf_animation_options& options)
    : m_out(out), m_path(path), m_vertices(vertices), m_face_count(faces.size()), m_options(options),
      m_times(internal::checked_float_times(vertices, faces.size(), times, options)),
      m_encoder(faces, options.normals)
  {
    std::vector<unsigned char> indices;
    internal::append_little_endian(indices, internal::triangle_indices(faces, static_cast<Eigen::Index>(vertices)));
    if(m_out)
      m_data.reset(new std::stringstream(std::ios::in | std::ios::out | std::ios::binary));
    else
    {
      if(m_path.empty())
        throw Invalid_input("glTF export: the path of the file is empty");
      m_data.reset(new std::fstream(data_path(), std::ios::in | std::ios::out | std::ios::binary | std::ios::trunc));
      if(!*m_data)
        throw Invalid_input(m_path + ": cannot be written (cannot open " + data_path() + ")");
    }
    m_bounds.reserve(m_times.size());
    try
    {
      append(indices);
    }
    catch(...)
    {
      m_data.reset();
      if(!m_out)
        std::remove(data_path().c_str());
      throw;
    }
  }

  std::string data_path() const { return m_path + ".bin.partial"; }

  Invalid_input write_error() const
  {
    return Invalid_input(m_out ? std::string("glTF export: write error") : m_path + ": cannot be written (write error)");
  }

  void check_open() const
  {
    if(m_finished)
      throw Invalid_input("glTF export: the animation is already written");
  }

  // `bytes` after the data so far.
  void append(const std::vector<unsigned char>& bytes)
  {
    m_data->write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if(!m_out)
      m_data->flush(); // so that a full disk is reported by the frame that fills it
    if(!*m_data)
      throw write_error();
    m_data_bytes += bytes.size();
  }

  // The .glb of `json` and the buffer of `byte_length` bytes on `out`: the data so far,
  // then the step animation's.
  void write(std::ostream& out, const std::string& json, std::size_t byte_length)
  {
    internal::write_glb_start(out, json, byte_length);
    if(!internal::copy_bytes(*m_data, out, m_data_bytes))
      throw write_error();
    internal::step_animation_data(m_times, [&out](const std::vector<unsigned char>& bytes) {
      out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    });
  }

  // Writes the .glb to `path + ".partial"` and renames that onto `path`.
  void write_file(const std::string& json, std::size_t byte_length)
  {
    const std::string partial = m_path + ".partial";
    std::ofstream file(partial, std::ios::out | std::ios::binary | std::ios::trunc);
    if(!file)
      throw Invalid_input(m_path + ": cannot be written (cannot open " + partial + ")");
    try
    {
      write(file, json, byte_length);
    }
    catch(...)
    {
      file.close();
      std::remove(partial.c_str());
      throw;
    }
    file.close();
    if(!file || std::rename(partial.c_str(), m_path.c_str()) != 0)
    {
      std::remove(partial.c_str());
      throw Invalid_input(m_path + ": cannot be written (" + (file ? "cannot replace the file" : "write error") + ")");
    }
  }

  std::ostream* m_out;  // the stream written to, or null for the file at m_path
  std::string m_path;   // the file written to, or empty for m_out
  std::size_t m_vertices, m_face_count;
  Gltf_animation_options m_options;
  std::vector<float> m_times;
  internal::Morph_frame_encoder m_encoder;
  std::vector<internal::Gltf_bounds> m_bounds; // of the frames added
  std::unique_ptr<std::iostream> m_data;       // the buffer's data so far: indices, frames
  std::size_t m_data_bytes = 0;
  bool m_finished = false;
};

/// \ingroup PkgShapeInterpolationRef
/// Writes `morph_animation_model(faces, frames, times, options)` to `out` as a glTF 2.0
/// binary (.glb), through a `Gltf_animation_writer` on `out`.
/// \throws Invalid_input as `morph_animation_model()`, or if serialising or writing fails.
inline void write_glb(std::ostream& out, const std::vector<std::array<int, 3> >& faces,
                      const std::vector<Point_matrix>& frames, const std::vector<double>& times,
                      const Gltf_animation_options& options = Gltf_animation_options())
{
  const Eigen::Index n = internal::checked_vertex_count(frames, times);
  Gltf_animation_writer writer(out, faces, static_cast<std::size_t>(n), times, options);
  for(const Point_matrix& frame : frames)
    writer.add_frame(frame);
  writer.finish();
}

/// \ingroup PkgShapeInterpolationRef
/// Writes `morph_animation_model(faces, frames, times, options)` to the file `path` as a
/// glTF 2.0 binary (.glb), through a `Gltf_animation_writer` on `path`: the frames' data go
/// to `path + ".bin.partial"`, the file to `path + ".partial"`, which then replaces `path`;
/// if anything fails, a file that was at `path` before is left as it was, and the partial
/// files are removed.
/// \throws Invalid_input as `morph_animation_model()`, or naming `path` if the file cannot
///         be written (Errors.h has no I/O exception).
/// \throws Cancelled if a `Cancellation_scope` asks to stop (checked at every frame and every
///         MiB of the file); the file at `path` is then as it was.
inline void write_glb(const std::string& path, const std::vector<std::array<int, 3> >& faces,
                      const std::vector<Point_matrix>& frames, const std::vector<double>& times,
                      const Gltf_animation_options& options = Gltf_animation_options())
{
  const Eigen::Index n = internal::checked_vertex_count(frames, times);
  Gltf_animation_writer writer(path, faces, static_cast<std::size_t>(n), times, options);
  for(const Point_matrix& frame : frames)
    writer.add_frame(frame);
  writer.finish();
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_WRITE_GLTF_H
