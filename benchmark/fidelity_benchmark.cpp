// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// fidelity_benchmark: intrinsic errors and times of the multi-scale interpolation against
// the linear blend, for the built-in tube -> 3-turn helix and for pose pairs given by path.
//
//   fidelity_benchmark [--t T] [--frames N] [--write DIR] [--patches M] [--leaf-faces F]
//                      [--whole-mesh-seconds S] [--refinement METHOD[:K] ...] [NAME=A.obj,B.obj ...]
//
// METHOD is none, wedge, gauss-newton, wedge+gauss-newton or wedge+local-gauss-newton, with
// K iterations (the named parameter refinement_iterations; default: the method's own); the
// table names each configuration METHOD:K. Repeat --refinement for several configurations
// (default: none, wedge, wedge+gauss-newton). --whole-mesh-seconds S sets the longest
// predicted whole-mesh solve with which wedge+gauss-newton solves on the whole mesh (default:
// Selectable_refinement::default_whole_mesh_solve_seconds; inf: always).
// Per pair: edge-length error p99 / p99.9 / max (%), dihedral error p99 / p99.9 / max (deg),
// volume error (%), the energy E, preprocessing (splitting + factorizing) and the median
// per-frame time of N frames (default 5), each at the same T, and the hierarchy's settings.
// Prints a Markdown table.
// --patches M and --leaf-faces F set the named parameters patches_per_node and leaf_faces
// (default: the library's for the mesh, see Patch_hierarchy_settings::defaults_for;
// --patches 6 --leaf-faces 0 is the paper's hierarchy on every mesh).

#include "Benchmark_inputs.h"
#include "Command_line.h"

#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Multiscale_interpolation.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace SI = Shape_interpolation;
typedef benchmark::Kernel Kernel;
typedef benchmark::Mesh Mesh;

namespace {

void print_errors(const std::string& method, const SI::Intrinsic_errors& e)
{
  std::printf("| %-16s | %7.3f | %7.3f | %7.3f | %7.3f | %7.3f | %7.2f | %7.3f | %9.3g |", method.c_str(),
              100 * e.edge_length.p99, 100 * e.edge_length.p999, 100 * e.edge_length.max, e.dihedral_degrees.p99,
              e.dihedral_degrees.p999, e.dihedral_degrees.max, 100 * e.volume_relative, e.energy);
}

struct Configuration
{
  SI::Refinement_method method;
  int iterations; // -1: the method's default
};

void run(const std::string& name, const std::vector<Mesh>& poses, double t, int frames,
         const benchmark::Hierarchy_settings& hierarchy, double whole_mesh_solve_seconds,
         const std::vector<Configuration>& configurations, const std::string& write_dir)
{
  const std::vector<double> w{1 - t, t};
  for(const Configuration& configuration : configurations)
  {
    const int iterations = configuration.iterations >= 0
                             ? configuration.iterations
                             : SI::Selectable_refinement::default_iterations(configuration.method);
    SI::Stopwatch clock;
    const SI::Multiscale_interpolation<> interpolation(
      poses,
      hierarchy.parameters(SI::Selectable_refinement(configuration.method, iterations, whole_mesh_solve_seconds)));
    const double preprocessing = clock.lap();
    std::vector<double> totals;
    SI::Point_matrix x;
    for(int f = 0; f < frames; ++f)
    {
      SI::Frame_timings timings;
      x = interpolation.interpolate(w, &timings);
      totals.push_back(timings.total_ms);
    }
    const SI::Intrinsic_errors ours = SI::intrinsic_errors(interpolation, w, x);
    const SI::Preprocessing_timings& p = interpolation.preprocessing_timings();
    const std::string method = std::string(SI::refinement_method_name(configuration.method)) +
                               (configuration.method == SI::Refinement_method::None
                                  ? std::string()
                                  : ":" + std::to_string(iterations));
    std::printf("| %-16s ", name.c_str());
    print_errors(method, ours);
    const SI::Patch_hierarchy_settings settings = interpolation.hierarchy().settings();
    std::printf(" %8.0f (%0.0f + %0.0f) | %8.1f | %zu | %d, %d |\n", preprocessing, p.splitting_ms, p.factorizing_ms,
                benchmark::median(totals), ours.nonfinite_coordinates, settings.patches_per_node, settings.leaf_faces);
    std::fflush(stdout);
    if(!write_dir.empty())
    {
      Mesh out = poses[0];
      for(Mesh::Vertex_index v : vertices(out))
        out.point(v) = Kernel::Point_3(x(v.idx(), 0), x(v.idx(), 1), x(v.idx(), 2));
      const std::string file =
        write_dir + "/" + name + "_" + SI::refinement_method_name(configuration.method) + ".obj";
      if(!CGAL::IO::write_polygon_mesh(file, out, CGAL::parameters::stream_precision(17)))
        throw std::runtime_error("cannot write " + file);
    }
    if(&configuration == &configurations.back())
    {
      std::printf("| %-16s ", name.c_str());
      print_errors("linear blend", SI::intrinsic_errors(interpolation, w, interpolation.linear_blend(w)));
      std::printf(" | | | |\n");
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  double t = 0.5;
  int frames = 5;
  double whole_mesh_solve_seconds = SI::Selectable_refinement::default_whole_mesh_solve_seconds;
  benchmark::Hierarchy_settings hierarchy;
  std::string write_dir;
  std::vector<std::string> pairs;
  std::vector<Configuration> configurations;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(hierarchy.parse(argc, argv, i))
      continue;
    if(a == "--t" && i + 1 < argc)
      t = std::stod(argv[++i]);
    else if(a == "--frames" && i + 1 < argc)
      frames = std::max(1, std::stoi(argv[++i]));
    else if(a == "--write" && i + 1 < argc)
      write_dir = argv[++i];
    else if(a == "--whole-mesh-seconds" && i + 1 < argc)
      whole_mesh_solve_seconds = std::stod(argv[++i]);
    else if(a == "--refinement" && i + 1 < argc)
    {
      // METHOD or METHOD:ITERATIONS, repeatable
      const std::string spec = argv[++i];
      const std::size_t colon = spec.find(':');
      const std::string method = spec.substr(0, colon);
      try
      {
        configurations.push_back(Configuration{SI::refinement_method_from_name(method),
                                               colon == std::string::npos ? -1 : std::stoi(spec.substr(colon + 1))});
      }
      catch(const SI::Invalid_input& e)
      {
        std::cerr << "fidelity_benchmark: " << e.what() << std::endl;
        return 2;
      }
    }
    else
      pairs.push_back(a);
  }
  if(configurations.empty())
    configurations = {{SI::Refinement_method::None, -1}, {SI::Refinement_method::Wedge, -1},
                      {SI::Refinement_method::Wedge_then_gauss_newton, -1}};
  std::printf("t = %g, per-frame time = median of %d frames, one thread\n\n", t, frames);
  std::printf("| pair | method | edge p99 %% | p99.9 %% | max %% | dihedral p99 deg | p99.9 deg | max deg | volume %% "
              "| E | preprocessing ms (split + factor) | frame ms | non-finite | patches per node, leaf faces |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  return command_line::guarded_main("fidelity_benchmark", [&]() -> int {
    if(!write_dir.empty())
      std::filesystem::create_directories(write_dir);
    const benchmark::Named_pair tube = benchmark::tube_helix_pair();
    run(tube.name, tube.poses, t, frames, hierarchy, whole_mesh_solve_seconds, configurations, write_dir);
    for(const std::string& spec : pairs)
    {
      const benchmark::Named_pair pair = benchmark::read_pair(spec);
      run(pair.name, pair.poses, t, frames, hierarchy, whole_mesh_solve_seconds, configurations, write_dir);
    }
    return 0;
  });
}
