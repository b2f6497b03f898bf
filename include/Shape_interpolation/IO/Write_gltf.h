// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_IO_WRITE_GLTF_H
#define SHAPE_INTERPOLATION_IO_WRITE_GLTF_H

/// \file Write_gltf.h
/// Export of interpolated frames as one animated glTF 2.0 binary file (.glb): the first
/// frame is the mesh, every further frame a morph target, and a STEP animation shows the
/// frames one after the other in any glTF viewer (Blender, three.js, Babylon.js, ...).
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

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>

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
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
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

// Little-endian binary data of one glTF buffer, each view 4-byte aligned.
class Gltf_buffer_builder
{
public:
  explicit Gltf_buffer_builder(tinygltf::Model& model) : m_model(model)
  {
    m_model.buffers.resize(1);
  }

  // Appends one float or uint32 view of `count` elements of `type` (TINYGLTF_TYPE_*) and
  // its accessor; returns the accessor index. `min_max`: set the accessor's bounds.
  template <class T>
  int add(const std::vector<T>& values, int type, int components, int target, bool min_max)
  {
    static_assert(sizeof(T) == 4, "glTF data are written as 4-byte values");
    std::vector<unsigned char>& data = m_model.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * 4;
    view.target = target;
    for(const T& v : values)
    {
      std::uint32_t bits;
      std::memcpy(&bits, &v, 4);
      for(int b = 0; b < 4; ++b)
        data.push_back(static_cast<unsigned char>((bits >> (8 * b)) & 0xffu));
    }
    m_model.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(m_model.bufferViews.size()) - 1;
    accessor.byteOffset = 0;
    accessor.componentType = std::is_same<T, float>::value ? TINYGLTF_COMPONENT_TYPE_FLOAT
                                                           : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.count = values.size() / static_cast<std::size_t>(components);
    accessor.type = type;
    if(min_max)
    {
      accessor.minValues.assign(components, std::numeric_limits<double>::infinity());
      accessor.maxValues.assign(components, -std::numeric_limits<double>::infinity());
      for(std::size_t i = 0; i < values.size(); ++i)
      {
        const std::size_t c = i % static_cast<std::size_t>(components);
        accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(values[i]));
        accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(values[i]));
      }
    }
    m_model.accessors.push_back(accessor);
    return static_cast<int>(m_model.accessors.size()) - 1;
  }

private:
  tinygltf::Model& m_model;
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
  // and the animation; a .glb holds at most 2^32 - 1 bytes in all.
  const double frames = static_cast<double>(times.size());
  const double bytes = 12.0 * static_cast<double>(vertices) * frames * (options.normals ? 2 : 1) +
                       12.0 * static_cast<double>(faces) + 4.0 * frames * frames + 1e6;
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

// The triangle primitive: the indices, frame 0's positions (and normals), and one morph
// target per further frame.
inline tinygltf::Primitive morph_primitive(Gltf_buffer_builder& buffer, const std::vector<std::uint32_t>& indices,
                                           const std::vector<std::array<int, 3> >& faces,
                                           const std::vector<Point_matrix>& frames, bool normals)
{
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.indices = buffer.add(indices, TINYGLTF_TYPE_SCALAR, 1, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false);
  const std::vector<float> base = float_rows(frames[0], 0);
  primitive.attributes["POSITION"] = buffer.add(base, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  std::vector<float> base_normals;
  if(normals)
  {
    base_normals = vertex_normals(faces, base);
    primitive.attributes["NORMAL"] = buffer.add(base_normals, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  for(std::size_t f = 1; f < frames.size(); ++f)
  {
    const std::vector<float> p = float_rows(frames[f], f);
    std::map<std::string, int> target;
    target["POSITION"] = buffer.add(float_difference(p, base), TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    if(normals)
      target["NORMAL"] = buffer.add(float_difference(vertex_normals(faces, p), base_normals), TINYGLTF_TYPE_VEC3, 3,
                                    TINYGLTF_TARGET_ARRAY_BUFFER, false);
    primitive.targets.push_back(target);
  }
  return primitive;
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
inline void add_step_animation(tinygltf::Model& model, Gltf_buffer_builder& buffer, const std::vector<float>& times,
                               const std::string& name)
{
  const std::size_t targets = times.size() - 1;
  std::vector<float> weights(times.size() * targets, 0.0f);
  for(std::size_t i = 1; i < times.size(); ++i)
    weights[i * targets + (i - 1)] = 1.0f;
  tinygltf::AnimationSampler sampler;
  sampler.input = buffer.add(times, TINYGLTF_TYPE_SCALAR, 1, 0, true);
  sampler.output = buffer.add(weights, TINYGLTF_TYPE_SCALAR, 1, 0, false);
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

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// Checks what `morph_animation_model()` and `write_glb()` require of an animation of
/// `times.size()` frames of `vertices` vertices and `faces` faces at `times` (seconds)
/// before any frame exists, so that a program can refuse a bad animation before it
/// computes the frames: at least one frame, a vertex and a face; times finite,
/// non-negative, fitting a float and increasing strictly once rounded to float; at most
/// the 4 GB of a .glb. The frames' coordinates are checked by `write_glb()` only.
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
  const std::vector<std::uint32_t> indices = internal::triangle_indices(faces, n);
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "Shape_interpolation";
  internal::Gltf_buffer_builder buffer(model);
  internal::add_scene(model, internal::morph_primitive(buffer, indices, faces, frames, options.normals),
                      frames.size() - 1, options.name);
  if(frames.size() >= 2)
    internal::add_step_animation(model, buffer, float_times, options.name);
  model.buffers[0].name = options.name;
  return model;
}

/// \ingroup PkgShapeInterpolationRef
/// Writes `morph_animation_model(faces, frames, times, options)` to `out` as a glTF 2.0
/// binary (.glb).
/// \throws Invalid_input as `morph_animation_model()`, or if serialising or writing fails.
inline void write_glb(std::ostream& out, const std::vector<std::array<int, 3> >& faces,
                      const std::vector<Point_matrix>& frames, const std::vector<double>& times,
                      const Gltf_animation_options& options = Gltf_animation_options())
{
  const tinygltf::Model model = morph_animation_model(faces, frames, times, options);
  tinygltf::TinyGLTF gltf;
  std::ostringstream bytes(std::ios::out | std::ios::binary);
  if(!gltf.WriteGltfSceneToStream(&model, bytes, false, true) || !bytes)
    throw Invalid_input("glTF export: TinyGLTF could not serialise the model");
  const std::string data = bytes.str();
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  out.flush();
  if(!out)
    throw Invalid_input("glTF export: write error");
}

/// \ingroup PkgShapeInterpolationRef
/// Writes `morph_animation_model(faces, frames, times, options)` to the file `path` as a
/// glTF 2.0 binary (.glb). The whole file is assembled in memory first and written to
/// `path` + ".partial", which then replaces `path`: if anything fails, a file that was at
/// `path` before is left as it was, and the partial file is removed.
/// \throws Invalid_input as `morph_animation_model()`, or naming `path` if the file cannot
///         be written (Errors.h has no I/O exception).
inline void write_glb(const std::string& path, const std::vector<std::array<int, 3> >& faces,
                      const std::vector<Point_matrix>& frames, const std::vector<double>& times,
                      const Gltf_animation_options& options = Gltf_animation_options())
{
  std::ostringstream bytes(std::ios::out | std::ios::binary);
  write_glb(bytes, faces, frames, times, options);
  const std::string data = bytes.str();
  const std::string partial = path + ".partial";
  std::ofstream file(partial, std::ios::out | std::ios::binary | std::ios::trunc);
  if(!file)
    throw Invalid_input(path + ": cannot be written (cannot open " + partial + ")");
  file.write(data.data(), static_cast<std::streamsize>(data.size()));
  file.close();
  if(!file || std::rename(partial.c_str(), path.c_str()) != 0)
  {
    std::remove(partial.c_str());
    throw Invalid_input(path + ": cannot be written (" + (file ? "cannot replace the file" : "write error") + ")");
  }
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_IO_WRITE_GLTF_H
