// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Inputs shared by the benchmark programs: the generated tube -> 3-turn helix pair, pose
// pairs given on the command line as NAME=A.obj,B.obj, and the hierarchy's settings.

#ifndef SHAPE_INTERPOLATION_BENCHMARK_INPUTS_H
#define SHAPE_INTERPOLATION_BENCHMARK_INPUTS_H

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Hierarchy/Patch_hierarchy.h>
#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Refinement/Selectable_refinement.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace benchmark {

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

/// The hierarchy's named parameters set by `--patches M` and `--leaf-faces F`; a setting not
/// given is the library's default (`Patch_hierarchy_settings::defaults_for`).
struct Hierarchy_settings
{
  std::optional<int> patches_per_node, leaf_faces;

  /// Reads `--patches` or `--leaf-faces` at argv[i] (and its value, advancing i); false for
  /// any other argument.
  bool parse(int argc, char** argv, int& i)
  {
    const std::string a = argv[i];
    if(i + 1 >= argc || (a != "--patches" && a != "--leaf-faces"))
      return false;
    (a == "--patches" ? patches_per_node : leaf_faces) = std::stoi(argv[++i]);
    return true;
  }

  /// The named parameters of these settings, with `refinement` as the refinement policy (a
  /// setting not given is the library's default for the poses).
  auto parameters(const Shape_interpolation::Selectable_refinement& refinement) const
  {
    return Shape_interpolation::parameters::refinement_policy(refinement)
      .patches_per_node(patches_per_node)
      .leaf_faces(leaf_faces);
  }
};

struct Named_pair
{
  std::string name;
  std::vector<Mesh> poses;
};

/// The default tube wound into a 3-turn helix.
inline Named_pair tube_helix_pair()
{
  return Named_pair{"tube-helix", Shape_interpolation::tube_and_helix<Mesh>()};
}

/// Reads one mesh (`Shape_interpolation::read_pose()`).
inline Mesh read_mesh(const std::string& file)
{
  Mesh mesh;
  Shape_interpolation::read_pose(file, mesh);
  return mesh;
}

/// The vertex positions of `mesh`, one row per vertex in index order.
inline Shape_interpolation::Point_matrix points_of(const Mesh& mesh)
{
  Shape_interpolation::Point_matrix x(static_cast<Eigen::Index>(num_vertices(mesh)), 3);
  for(Mesh::Vertex_index v : vertices(mesh))
    x.row(v.idx()) << mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z();
  return x;
}

/// Reads NAME=A.obj,B.obj[,C.obj ...]: a set of at least two poses.
/// \throws Shape_interpolation::Invalid_input if malformed or unreadable.
inline Named_pair read_set(const std::string& spec)
{
  const std::size_t eq = spec.find('=');
  if(eq == std::string::npos || spec.find(',', eq) == std::string::npos)
    throw Shape_interpolation::Invalid_input(spec + ": expected NAME=A.obj,B.obj[,C.obj ...]");
  Named_pair set{spec.substr(0, eq), {}};
  for(std::size_t begin = eq + 1;;)
  {
    const std::size_t comma = spec.find(',', begin);
    set.poses.push_back(read_mesh(spec.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin)));
    if(comma == std::string::npos)
      return set;
    begin = comma + 1;
  }
}

/// Reads NAME=A.obj,B.obj. \throws Shape_interpolation::Invalid_input if malformed or unreadable.
inline Named_pair read_pair(const std::string& spec)
{
  Named_pair pair = read_set(spec);
  if(pair.poses.size() != 2)
    throw Shape_interpolation::Invalid_input(spec + ": expected NAME=A.obj,B.obj");
  return pair;
}

/// The poses Loop-subdivided once (CGAL's Subdivision_method_3): poses with identical
/// combinatorics keep them identical.
inline std::vector<Mesh> subdivided(const std::vector<Mesh>& poses)
{
  std::vector<Mesh> out = poses;
  for(Mesh& m : out)
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
  return out;
}

/// The median of `values` (the upper one of an even count).
inline double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values.empty() ? 0. : values[values.size() / 2];
}

} // namespace benchmark

#endif // SHAPE_INTERPOLATION_BENCHMARK_INPUTS_H
