// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// path_benchmark: coherence, fidelity and speed of Interpolation_path against independent
// frames and the deformation-gradient peer, measured in the same run.
//
//   path_benchmark [--frames N] [--t0 T0] [--t1 T1] [--samples S] [--polish K] [--setting NAME=VALUE]
//                  [--no-independent] [--parallel] [--refinement METHOD] [--subdivide L] [--patches M]
//                  [--leaf-faces F] [--write DIR] [NAME=A.obj,B.obj ...]
//
// For every pair (default: the generated tube -> 3-turn helix), one JSON object per line:
//   pair, vertices, frames           the pair and N (default 41) frames at t = T0 .. T1
//                                    (default 0 .. 1), evenly spaced
//   rms_step_ratio, max_step_ratio   coherence of the path's frames: the largest per-step RMS
//                                    vertex displacement over its median over the steps, and
//                                    the same for the largest single-vertex displacement
//   end_error                        largest |frame - pose| / bounding-box diagonal at t = 0
//                                    and t = 1 (when both are frames)
//   e_mean_path                      the intrinsic energy E averaged over the path's frames
//   e_mean_independent               the same for independent default frames at the same t
//   independent_rms_step_ratio, independent_max_step_ratio
//                                    their coherence
//   refinement                       the interpolation's refinement (METHOD as shape_interpolate
//                                    names it, default the library's), which the path's
//                                    corrections use and the independent frames too
//   precompute_ms                    the path's construction (S samples, default 41; K
//                                    polish solves per sample, default the library's for the
//                                    refinement: polish_solves; and polish_sweeps vertex sweeps)
//   frame_ms                         median time of a frame at the midpoints between samples
//   e_mean_between                   E averaged over those frames
//   independent_frame_ms             median time of an independent default frame
//   dg_frame_ms                      median frame time of the deformation-gradient peer
//   parallel_precompute_ms, parallel_speedup, parallel_same_samples
//                                    with --parallel: the same path's construction with
//                                    CGAL::Parallel_if_available_tag (TBB), precompute_ms over
//                                    it, and whether its samples equal the sequential ones
// --parallel adds the parallel keys; --setting NAME=VALUE sets a number field of
// Path_settings (repeatable; e.g. --setting blend_corrections=10); --no-independent skips the
// independent frames (their keys are then absent); --subdivide L Loop-subdivides every pair
// L times first (default 0: as read); --patches and --leaf-faces set the hierarchy as in
// fidelity_benchmark (default: the library's for the mesh); --write DIR writes the path's frames as DIR/NAME_%d.obj (for an
// outside check of the ratios; DIR is created if missing).

#include "Benchmark_inputs.h"
#include "Command_line.h"
#include "Deformation_gradient_peer.h"

#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace SI = Shape_interpolation;
typedef benchmark::Mesh Mesh;
typedef SI::Multiscale_interpolation<> Interpolation;
typedef SI::Multiscale_interpolation<SI::Default_policies, CGAL::Parallel_if_available_tag> Parallel_interpolation;

namespace {

double mean_energy(const Interpolation& interpolation, const std::vector<std::vector<double> >& weights,
                   const std::vector<SI::Point_matrix>& frames)
{
  double sum = 0;
  for(std::size_t i = 0; i < frames.size(); ++i)
    sum += SI::intrinsic_energy(interpolation.connectivity(), interpolation.targets(weights[i]), frames[i]);
  return sum / static_cast<double>(frames.size());
}

void write_frames(const std::string& dir, const std::string& name, const Mesh& pose,
                  const std::vector<SI::Point_matrix>& frames)
{
  for(std::size_t f = 0; f < frames.size(); ++f)
  {
    Mesh m = pose;
    for(Mesh::Vertex_index v : vertices(m))
      m.point(v) = benchmark::Kernel::Point_3(frames[f](v.idx(), 0), frames[f](v.idx(), 1), frames[f](v.idx(), 2));
    const std::string path = dir + "/" + name + "_" + std::to_string(f) + ".obj";
    if(!CGAL::IO::write_polygon_mesh(path, m, CGAL::parameters::stream_precision(17)))
      throw SI::Invalid_input(path + ": cannot be written");
  }
}

struct Path_options
{
  int frames = 41;
  double t0 = 0, t1 = 1;
  SI::Path_settings settings; // --samples, --polish and --setting
  bool independent = true;
  bool parallel = false;
  SI::Refinement_method refinement = SI::Selectable_refinement::default_method;
  std::string write_dir;
};

// Sets the field of `settings` that "NAME=VALUE" names (a number field of Path_settings).
void set_path_setting(SI::Path_settings& settings, const std::string& spec)
{
  const std::size_t eq = spec.find('=');
  const std::string name = spec.substr(0, eq);
  const std::map<std::string, std::function<void(double)> > fields{
    {"continuation_corrections", [&](double v) { settings.continuation_corrections = static_cast<int>(v); }},
    {"blend_corrections", [&](double v) { settings.blend_corrections = static_cast<int>(v); }},
    {"outward_corrections", [&](double v) { settings.outward_corrections = static_cast<int>(v); }},
    {"hierarchy_corrections", [&](double v) { settings.hierarchy_corrections = static_cast<int>(v); }},
    {"polish_weight", [&](double v) { settings.polish_weight = v; }},
    {"polish_seed_fraction", [&](double v) { settings.polish_seed_fraction = v; }},
    {"polish_largest_seeds", [&](double v) { settings.polish_largest_seeds = static_cast<std::size_t>(v); }},
    {"polish_rings", [&](double v) { settings.polish_rings = static_cast<int>(v); }},
    {"polish_sweeps", [&](double v) { settings.polish_sweeps = static_cast<int>(v); }},
    {"polish_swept_vertices", [&](double v) { settings.polish_swept_vertices = static_cast<std::size_t>(v); }},
    {"transition_rate", [&](double v) { settings.transition_rate = v; }},
    {"hierarchy_energy_ratio", [&](double v) { settings.hierarchy_energy_ratio = v; }},
    {"smooth_rms_step_ratio", [&](double v) { settings.smooth_rms_step_ratio = v; }},
    {"smooth_largest_step_ratio", [&](double v) { settings.smooth_largest_step_ratio = v; }},
    {"first_step_hierarchy_share", [&](double v) { settings.first_step_hierarchy_share = v; }}};
  const auto field = fields.find(name);
  if(eq == std::string::npos || field == fields.end())
    throw SI::Invalid_input("--setting expects NAME=VALUE with NAME a number field of Path_settings, got " + spec);
  field->second(command_line::parse_number("--setting " + name, spec.substr(eq + 1)));
}

template <class Interp>
SI::Interpolation_path<Interp> make_path(const Interp& interpolation, const Path_options& o)
{
  return SI::Interpolation_path<Interp>(interpolation, SI::Weight_path::two_poses(o.t0, o.t1),
                                        SI::parameters::path_settings(o.settings));
}

// Prints the parallel keys: the same path with a parallel interpolation of the same poses.
void print_parallel(const benchmark::Named_pair& pair, const benchmark::Hierarchy_settings& hierarchy,
                    const Path_options& o, const SI::Interpolation_path<Interpolation>& sequential,
                    double sequential_ms)
{
  const Parallel_interpolation interpolation(pair.poses,
                                             hierarchy.parameters(SI::Selectable_refinement(o.refinement)));
  SI::Stopwatch clock;
  const SI::Interpolation_path<Parallel_interpolation> path = make_path(interpolation, o);
  const double ms = clock.lap();
  std::printf(", \"parallel_precompute_ms\": %.1f, \"parallel_speedup\": %.2f, \"parallel_same_samples\": %s", ms,
              sequential_ms / ms, path.samples() == sequential.samples() ? "true" : "false");
}

void run(const benchmark::Named_pair& pair, const benchmark::Hierarchy_settings& hierarchy, const Path_options& o)
{
  const int frames = o.frames;
  const double t0 = o.t0, t1 = o.t1;
  const Interpolation interpolation(pair.poses,
                                    hierarchy.parameters(SI::Selectable_refinement(o.refinement)));
  std::vector<double> ts(static_cast<std::size_t>(frames));
  std::vector<std::vector<double> > weights;
  for(int f = 0; f < frames; ++f)
  {
    ts[f] = f + 1 == frames ? t1 : t0 + (t1 - t0) * f / (frames - 1);
    weights.push_back({1 - ts[f], ts[f]});
  }

  SI::Stopwatch clock;
  const SI::Interpolation_path<Interpolation> path = make_path(interpolation, o);
  const double precompute_ms = clock.lap();
  const std::vector<SI::Point_matrix> path_frames = path.frames(ts);
  const SI::Step_ratios path_coherence = SI::step_ratios(path_frames);
  const double e_path = mean_energy(interpolation, weights, path_frames);

  // Random access between samples.
  std::vector<double> between_ms, between_energy;
  const std::vector<double>& sp = path.sample_parameters();
  for(std::size_t i = 0; i + 1 < sp.size(); ++i)
  {
    const double s = 0.5 * (sp[i] + sp[i + 1]);
    clock.lap();
    const SI::Point_matrix x = path.frame(s);
    between_ms.push_back(clock.lap());
    between_energy.push_back(SI::intrinsic_energy(interpolation.connectivity(), interpolation.targets({1 - s, s}), x));
  }
  double e_between = 0;
  for(double e : between_energy)
    e_between += e / static_cast<double>(between_energy.size());

  const benchmark::Deformation_gradient_peer peer(interpolation.connectivity(), interpolation.pose_points()[0],
                                                  interpolation.pose_points()[1]);
  std::vector<double> dg_ms;
  for(int f = 0; f < frames; ++f)
  {
    clock.lap();
    const SI::Point_matrix x = peer.interpolate(ts[f]);
    dg_ms.push_back(clock.lap());
  }

  const SI::Point_matrix& a = interpolation.pose_points()[0];
  const double diagonal = (a.colwise().maxCoeff() - a.colwise().minCoeff()).norm();
  std::printf("{\"pair\": \"%s\", \"vertices\": %zu, \"frames\": %d, \"t0\": %g, \"t1\": %g, \"samples\": %zu, "
              "\"refinement\": \"%s\", \"polish_solves\": %d, \"polish_sweeps\": %d, \"rms_step_ratio\": %.4f, "
              "\"max_step_ratio\": %.4f, ",
              pair.name.c_str(), interpolation.number_of_vertices(), frames, t0, t1, sp.size(),
              SI::refinement_method_name(o.refinement), path.polish_solves(), path.settings().polish_sweeps,
              path_coherence.rms, path_coherence.largest);
  if(t0 == 0 && t1 == 1)
    std::printf("\"end_error\": %.3e, ",
                (std::max)((path_frames.front() - interpolation.pose_points()[0]).cwiseAbs().maxCoeff(),
                           (path_frames.back() - interpolation.pose_points()[1]).cwiseAbs().maxCoeff()) /
                  diagonal);
  std::printf("\"e_mean_path\": %.4e, \"e_mean_between\": %.4e, \"precompute_ms\": %.1f, "
              "\"precompute_continuation_ms\": %.1f, \"precompute_hierarchy_ms\": %.1f, \"precompute_polish_ms\": %.1f, "
              "\"frame_ms\": %.4f, \"dg_frame_ms\": %.3f",
              e_path, e_between, precompute_ms, path.timings().continuation_ms, path.timings().hierarchy_ms,
              path.timings().polish_ms,
              benchmark::median(between_ms), benchmark::median(dg_ms));
  if(o.independent)
  {
    std::vector<SI::Point_matrix> independent_frames;
    std::vector<double> independent_ms;
    for(int f = 0; f < frames; ++f)
    {
      clock.lap();
      independent_frames.push_back(interpolation.interpolate(weights[f]));
      independent_ms.push_back(clock.lap());
    }
    const SI::Step_ratios c = SI::step_ratios(independent_frames);
    std::printf(", \"e_mean_independent\": %.4e, \"independent_rms_step_ratio\": %.4f, "
                "\"independent_max_step_ratio\": %.4f, \"independent_frame_ms\": %.1f",
                mean_energy(interpolation, weights, independent_frames), c.rms, c.largest,
                benchmark::median(independent_ms));
  }
  if(o.parallel)
    print_parallel(pair, hierarchy, o, path, precompute_ms);
  std::printf("}\n");
  std::fflush(stdout);
  if(!o.write_dir.empty())
    write_frames(o.write_dir, pair.name, pair.poses[0], path_frames);
}

} // namespace

int main(int argc, char** argv)
{
  return command_line::guarded_main("path_benchmark", [&]() -> int {
    Path_options o;
    int subdivisions = 0;
    benchmark::Hierarchy_settings hierarchy;
    std::vector<benchmark::Named_pair> pairs;
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if(hierarchy.parse(argc, argv, i))
        continue;
      if(a == "--frames" && i + 1 < argc)
        o.frames = std::stoi(argv[++i]);
      else if(a == "--t0" && i + 1 < argc)
        o.t0 = std::stod(argv[++i]);
      else if(a == "--t1" && i + 1 < argc)
        o.t1 = std::stod(argv[++i]);
      else if(a == "--samples" && i + 1 < argc)
        o.settings.samples = static_cast<std::size_t>(std::stoul(argv[++i]));
      else if(a == "--polish" && i + 1 < argc)
        o.settings.polish_solves = std::stoi(argv[++i]);
      else if(a == "--setting" && i + 1 < argc)
        set_path_setting(o.settings, argv[++i]);
      else if(a == "--no-independent")
        o.independent = false;
      else if(a == "--parallel")
        o.parallel = true;
      else if(a == "--refinement" && i + 1 < argc)
        o.refinement = SI::refinement_method_from_name(argv[++i]);
      else if(a == "--subdivide" && i + 1 < argc)
        subdivisions = std::stoi(argv[++i]);
      else if(a == "--write" && i + 1 < argc)
        o.write_dir = argv[++i];
      else if(!a.empty() && a[0] == '-')
        throw SI::Invalid_input("unknown option " + a);
      else
        pairs.push_back(benchmark::read_pair(a));
    }
    if(o.frames < 3)
      throw SI::Invalid_input("--frames needs at least 3 frames");
    if(subdivisions < 0)
      throw SI::Invalid_input("--subdivide needs a count of at least 0");
    if(pairs.empty())
      pairs.push_back(benchmark::tube_helix_pair());
    if(!o.write_dir.empty())
      std::filesystem::create_directories(o.write_dir);
    for(benchmark::Named_pair& pair : pairs)
    {
      for(int k = 0; k < subdivisions; ++k)
        pair.poses = benchmark::subdivided(pair.poses);
      run(pair, hierarchy, o);
    }
    return 0;
  });
}
