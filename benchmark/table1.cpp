// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// table1: the paper's Table 1 on real meshes, with the peers timed in the same process,
// the horse-gallop ground truth, and the data of Figs. 7-9.
//
//   table1 [--frames N] [--subdivide K] [--refinement METHOD] [--patches M] [--leaf-faces F] [--json FILE]
//          [--markdown FILE]
//          [--horse-gallop DIR] [--envelopes FILE.csv] [NAME=A.obj,B.obj ...]
//
// Timing: for each pair, and for the last pair Loop-subdivided 1..K times (default K = 2;
// CGAL's Subdivision_method_3, both poses alike), preprocessing (splitting, factorizing) and
// per frame interpolation, registration, blending, refinement and total (median of N frames,
// default 5, at t = 0.1, 0.3, 0.5, 0.7, 0.9, ...), peak resident memory of the
// preprocessing and then of the frames (VmHWM, reset before each), and the per-frame times of the
// linear-blend and deformation-gradient peers measured in the same run, interpolate_frames()
// over the N frames (a batch), and the same with CGAL::Parallel_if_available_tag (TBB):
// preprocessing, one frame, the batch, and the batch's speed-up over the sequential one. The pipeline runs with refinement METHOD (default none: the paper's
// method; also wedge, gauss-newton, wedge+gauss-newton, wedge+local-gauss-newton) and the named parameters
// patches_per_node M and leaf_faces F (default: the library's for the mesh, see
// Patch_hierarchy_settings::defaults_for; --patches 6 --leaf-faces 0 is the paper's hierarchy on
// every mesh); each row names the settings it ran.
// Ground truth (--horse-gallop DIR): for k = 1..20, frames k and k+4 at t = 0.5 against
// frame k+2: RMS distance after rigid alignment / bounding-box diagonal of frame k+2, for
// ours (hierarchy only and default refinement) and both peers.
// Envelopes (--envelopes): for the first pair, t = 0, 0.05, ..., 1: edge-length error
// (p99, p99.9, max), dihedral error and volume error of ours (default refinement and
// hierarchy only) and the peers, as CSV (plotted by benchmark/plot_envelopes.py). Both use
// the hierarchy settings above.

#include "Benchmark_inputs.h"
#include "Command_line.h"
#include "Deformation_gradient_peer.h"

#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Multiscale_interpolation.h>

#include <malloc.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace SI = Shape_interpolation;
typedef benchmark::Mesh Mesh;
typedef SI::Multiscale_interpolation<> Interpolation;
typedef SI::Multiscale_interpolation<SI::Default_policies, CGAL::Parallel_if_available_tag> Parallel_interpolation;

namespace {

// Peak resident memory since the last reset, in MiB (Linux: VmHWM; reset with clear_refs 5).
double peak_resident_mib()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while(std::getline(status, line))
    if(line.rfind("VmHWM:", 0) == 0)
      return std::stod(line.substr(6)) / 1024;
  return 0;
}

// Returns freed heap memory to the system first, so that earlier meshes do not count.
void reset_peak_resident()
{
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
}

struct Timing_row
{
  std::string mesh;
  std::size_t vertices = 0, faces = 0;
  SI::Patch_hierarchy_settings hierarchy;
  SI::Preprocessing_timings preprocessing;
  SI::Frame_timings frame; // medians
  double peak_preprocessing_mib = 0, peak_mib = 0; // after preprocessing; then while making frames
  double linear_ms = 0, dg_preprocessing_ms = 0, dg_ms = 0;
  // The time per frame of interpolate_frames() over all frames at once, sequential.
  double batch_ms = 0;
  // With CGAL::Parallel_if_available_tag: preprocessing, one frame (median), and the time per
  // frame of the same batch.
  double parallel_preprocessing_ms = 0, parallel_frame_ms = 0, parallel_batch_ms = 0;
};

// Meshes above this many faces are not timed in parallel.
constexpr std::size_t parallel_face_limit = 500000;

std::vector<double> frame_weights(int f)
{
  const double t = (0.5 + f % 5) / 5; // 0.1, 0.3, ..., 0.9, then again
  return {1 - t, t};
}

// The weights of frames 0 .. frames - 1, for interpolate_frames().
std::vector<std::vector<double> > all_frame_weights(int frames)
{
  std::vector<std::vector<double> > weights;
  for(int f = 0; f < frames; ++f)
    weights.push_back(frame_weights(f));
  return weights;
}

void measure_parallel(const std::vector<Mesh>& poses, int frames, SI::Refinement_method method,
                      const benchmark::Hierarchy_settings& hierarchy, Timing_row& row)
{
  SI::Stopwatch clock;
  const Parallel_interpolation interpolation(poses, hierarchy.parameters(SI::Selectable_refinement(method)));
  row.parallel_preprocessing_ms = clock.lap();
  std::vector<double> totals;
  for(int f = 0; f < frames; ++f)
  {
    SI::Frame_timings timings;
    interpolation.interpolate(frame_weights(f), &timings);
    totals.push_back(timings.total_ms);
  }
  row.parallel_frame_ms = benchmark::median(totals);
  clock.lap();
  interpolation.interpolate_frames(all_frame_weights(frames), SI::parameters::independent_frames(true));
  row.parallel_batch_ms = clock.lap() / frames;
}

Timing_row time_pair(const std::string& name, const std::vector<Mesh>& poses, int frames, SI::Refinement_method method,
                     const benchmark::Hierarchy_settings& hierarchy)
{
  Timing_row row;
  row.mesh = name;
  row.vertices = num_vertices(poses[0]);
  row.faces = num_faces(poses[0]);
  reset_peak_resident();
  {
    const Interpolation interpolation(poses, hierarchy.parameters(SI::Selectable_refinement(method)));
    row.preprocessing = interpolation.preprocessing_timings();
    row.hierarchy = interpolation.hierarchy().settings();
    row.peak_preprocessing_mib = peak_resident_mib();
    reset_peak_resident();
    std::vector<double> interp, reg, blend, refine, total, linear, dg;
    for(int f = 0; f < frames; ++f)
    {
      SI::Frame_timings timings;
      interpolation.interpolate(frame_weights(f), &timings);
      interp.push_back(timings.targets_and_leaves_ms);
      reg.push_back(timings.registration_ms);
      blend.push_back(timings.blending_ms);
      refine.push_back(timings.refinement_ms);
      total.push_back(timings.total_ms);
  }
  row.peak_mib = peak_resident_mib();
  row.frame.targets_and_leaves_ms = benchmark::median(interp);
  row.frame.registration_ms = benchmark::median(reg);
  row.frame.blending_ms = benchmark::median(blend);
  row.frame.refinement_ms = benchmark::median(refine);
  row.frame.total_ms = benchmark::median(total);

  SI::Stopwatch clock;
  interpolation.interpolate_frames(all_frame_weights(frames), SI::parameters::independent_frames(true));
  row.batch_ms = clock.lap() / frames;
  const benchmark::Deformation_gradient_peer peer(interpolation.connectivity(), interpolation.pose_points()[0],
                                                  interpolation.pose_points()[1]);
  row.dg_preprocessing_ms = clock.lap();
  for(int f = 0; f < frames; ++f)
  {
    const double t = frame_weights(f)[1];
    clock.lap();
    const SI::Point_matrix x = interpolation.linear_blend({1 - t, t});
    linear.push_back(clock.lap());
    const SI::Point_matrix y = peer.interpolate(t);
    dg.push_back(clock.lap());
    if(!x.allFinite() || !y.allFinite())
      throw SI::Numerical_failure("a peer gave a non-finite frame");
  }
  row.linear_ms = benchmark::median(linear);
  row.dg_ms = benchmark::median(dg);
  }
  if(row.faces <= parallel_face_limit) // two interpolators of the largest mesh need too much memory
    measure_parallel(poses, frames, method, hierarchy, row);
  std::cerr << "table1: " << name << " done" << std::endl;
  return row;
}

std::string markdown(const std::vector<Timing_row>& rows, SI::Refinement_method method)
{
  std::ostringstream out;
  out << "Refinement: " << SI::refinement_method_name(method) << "\n\n"
      << "| mesh | vertices | faces | patches per node, leaf faces | splitting ms | factorizing ms | interpolation ms | registration ms | blending ms "
         "| refinement ms | frame ms | peak MiB (preprocessing, frames) | linear ms | deformation gradient ms (pre) | frame / DG "
         "| batch ms per frame | parallel: preprocessing ms, frame ms, batch ms per frame | batch speed-up |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  char buffer[512];
  for(const Timing_row& r : rows)
  {
    std::snprintf(buffer, sizeof buffer,
                  "| %s | %zu | %zu | %d, %d | %.0f | %.0f | %.1f | %.1f | %.1f | %.1f | %.1f | %.0f, %.0f | %.2f | %.1f (%.0f) | %.1f "
                  "| %.1f | %.0f, %.1f, %.1f | %.2f |\n",
                  r.mesh.c_str(), r.vertices, r.faces, r.hierarchy.patches_per_node, r.hierarchy.leaf_faces,
                  r.preprocessing.splitting_ms, r.preprocessing.factorizing_ms,
                  r.frame.targets_and_leaves_ms, r.frame.registration_ms, r.frame.blending_ms, r.frame.refinement_ms,
                  r.frame.total_ms, r.peak_preprocessing_mib, r.peak_mib, r.linear_ms, r.dg_ms, r.dg_preprocessing_ms, r.frame.total_ms / r.dg_ms,
                  r.batch_ms, r.parallel_preprocessing_ms, r.parallel_frame_ms, r.parallel_batch_ms,
                  r.parallel_batch_ms > 0 ? r.batch_ms / r.parallel_batch_ms : 0.);
    out << buffer;
  }
  return out.str();
}

std::string json(const std::vector<Timing_row>& rows, SI::Refinement_method method)
{
  std::ostringstream out;
  out << "{\"refinement\": \"" << SI::refinement_method_name(method) << "\", \"meshes\": [";
  for(std::size_t i = 0; i < rows.size(); ++i)
  {
    const Timing_row& r = rows[i];
    out << (i ? ", " : "") << "{\"mesh\": \"" << r.mesh << "\", \"vertices\": " << r.vertices
        << ", \"faces\": " << r.faces << ", \"patches_per_node\": " << r.hierarchy.patches_per_node
        << ", \"leaf_faces\": " << r.hierarchy.leaf_faces << ", \"splitting_ms\": " << r.preprocessing.splitting_ms
        << ", \"factorizing_ms\": " << r.preprocessing.factorizing_ms
        << ", \"targets_and_leaves_ms\": " << r.frame.targets_and_leaves_ms << ", \"registration_ms\": " << r.frame.registration_ms
        << ", \"blending_ms\": " << r.frame.blending_ms << ", \"refinement_ms\": " << r.frame.refinement_ms
        << ", \"frame_ms\": " << r.frame.total_ms << ", \"peak_preprocessing_mib\": " << r.peak_preprocessing_mib
        << ", \"peak_frames_mib\": " << r.peak_mib
        << ", \"linear_ms\": " << r.linear_ms << ", \"deformation_gradient_ms\": " << r.dg_ms
        << ", \"deformation_gradient_preprocessing_ms\": " << r.dg_preprocessing_ms
        << ", \"batch_ms_per_frame\": " << r.batch_ms << ", \"parallel_preprocessing_ms\": " << r.parallel_preprocessing_ms
        << ", \"parallel_frame_ms\": " << r.parallel_frame_ms << ", \"parallel_batch_ms_per_frame\": " << r.parallel_batch_ms
        << "}";
  }
  out << "]}\n";
  return out.str();
}

// RMS after rigid alignment, relative to the reference's bounding-box diagonal.
double relative_rms(const SI::Point_matrix& x, const SI::Point_matrix& reference)
{
  const double diagonal = (reference.colwise().maxCoeff() - reference.colwise().minCoeff()).norm();
  return SI::aligned_rms_distance(x, reference) / diagonal;
}

std::string ground_truth(const std::string& dir, const benchmark::Hierarchy_settings& settings)
{
  std::ostringstream out;
  out << "| k | hierarchy | default refinement | linear | deformation gradient |\n|---|---|---|---|---|\n";
  std::vector<std::vector<double> > columns(4);
  char buffer[256];
  auto frame_path = [&](int k) {
    std::snprintf(buffer, sizeof buffer, "%s/%02d.obj", dir.c_str(), k);
    return std::string(buffer);
  };
  for(int k = 1; k <= 20; ++k)
  {
    const benchmark::Named_pair pair = benchmark::read_pair("gt=" + frame_path(k) + "," + frame_path(k + 4));
    const SI::Point_matrix reference = benchmark::points_of(benchmark::read_mesh(frame_path(k + 2)));
    const Interpolation hierarchy(pair.poses,
                                  settings.parameters(SI::Selectable_refinement(SI::Refinement_method::None)));
    const Interpolation refined(pair.poses, settings.parameters(SI::Selectable_refinement()));
    const benchmark::Deformation_gradient_peer peer(hierarchy.connectivity(), hierarchy.pose_points()[0],
                                                    hierarchy.pose_points()[1]);
    const double values[4] = {relative_rms(hierarchy.interpolate({0.5, 0.5}), reference),
                              relative_rms(refined.interpolate({0.5, 0.5}), reference),
                              relative_rms(hierarchy.linear_blend({0.5, 0.5}), reference),
                              relative_rms(peer.interpolate(0.5), reference)};
    std::snprintf(buffer, sizeof buffer, "| %d | %.5f | %.5f | %.5f | %.5f |\n", k, values[0], values[1], values[2],
                  values[3]);
    out << buffer;
    for(int c = 0; c < 4; ++c)
      columns[c].push_back(values[c]);
  }
  std::snprintf(buffer, sizeof buffer, "| median | %.5f | %.5f | %.5f | %.5f |\n", benchmark::median(columns[0]),
                benchmark::median(columns[1]), benchmark::median(columns[2]), benchmark::median(columns[3]));
  out << buffer;
  std::cerr << "table1: ground truth done" << std::endl;
  return out.str();
}

std::string envelopes(const benchmark::Named_pair& pair, const benchmark::Hierarchy_settings& settings)
{
  std::ostringstream out;
  out.precision(9);
  out << "method,t,edge_p99,edge_p999,edge_max,dihedral_p99_deg,dihedral_p999_deg,dihedral_max_deg,volume_relative,energy\n";
  const Interpolation hierarchy(pair.poses,
                                settings.parameters(SI::Selectable_refinement(SI::Refinement_method::None)));
  const Interpolation refined(pair.poses, settings.parameters(SI::Selectable_refinement()));
  const benchmark::Deformation_gradient_peer peer(hierarchy.connectivity(), hierarchy.pose_points()[0],
                                                  hierarchy.pose_points()[1]);
  for(int i = 0; i <= 20; ++i)
  {
    const double t = i / 20.;
    const std::vector<double> w{1 - t, t};
    const std::pair<const char*, SI::Point_matrix> results[] = {{"ours (default refinement)", refined.interpolate(w)},
                                                               {"ours (hierarchy only)", hierarchy.interpolate(w)},
                                                               {"linear", hierarchy.linear_blend(w)},
                                                               {"deformation gradient", peer.interpolate(t)}};
    for(const auto& result : results)
    {
      const SI::Intrinsic_errors e = SI::intrinsic_errors(hierarchy, w, result.second);
      out << result.first << ',' << t << ',' << e.edge_length.p99 << ',' << e.edge_length.p999 << ','
          << e.edge_length.max << ',' << e.dihedral_degrees.p99 << ',' << e.dihedral_degrees.p999 << ','
          << e.dihedral_degrees.max << ',' << e.volume_relative << ',' << e.energy << '\n';
    }
  }
  std::cerr << "table1: envelopes done" << std::endl;
  return out.str();
}

void write_or_print(const std::string& file, const std::string& text)
{
  if(file.empty())
    std::cout << text << '\n';
  else
    std::ofstream(file) << text;
}

} // namespace

int main(int argc, char** argv)
{
  int frames = 5, subdivisions = 2;
  benchmark::Hierarchy_settings hierarchy;
  SI::Refinement_method method = SI::Refinement_method::None;
  std::string json_file, markdown_file, horse_dir, envelope_file;
  std::vector<std::string> pairs;
  return command_line::guarded_main("table1", [&]() -> int {
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      const bool has_value = i + 1 < argc;
      if(hierarchy.parse(argc, argv, i))
        continue;
      if(a == "--frames" && has_value)
        frames = std::max(1, std::stoi(argv[++i]));
      else if(a == "--subdivide" && has_value)
        subdivisions = std::max(0, std::stoi(argv[++i]));
      else if(a == "--refinement" && has_value)
        method = SI::refinement_method_from_name(argv[++i]);
      else if(a == "--json" && has_value)
        json_file = argv[++i];
      else if(a == "--markdown" && has_value)
        markdown_file = argv[++i];
      else if(a == "--horse-gallop" && has_value)
        horse_dir = argv[++i];
      else if(a == "--envelopes" && has_value)
        envelope_file = argv[++i];
      else if(a.rfind("--", 0) == 0)
      {
        std::cerr << "table1: unknown option " << a << std::endl;
        return 2;
      }
      else
        pairs.push_back(a);
    }
    std::vector<benchmark::Named_pair> inputs;
    for(const std::string& spec : pairs)
      inputs.push_back(benchmark::read_pair(spec));
    if(!envelope_file.empty() && !inputs.empty())
      std::ofstream(envelope_file) << envelopes(inputs.front(), hierarchy);
    std::vector<Timing_row> rows;
    for(const benchmark::Named_pair& pair : inputs)
      rows.push_back(time_pair(pair.name, pair.poses, frames, method, hierarchy));
    if(!inputs.empty())
    {
      std::vector<Mesh> poses = inputs.back().poses;
      for(int s = 1; s <= subdivisions; ++s)
      {
        poses = benchmark::subdivided(poses);
        rows.push_back(time_pair(inputs.back().name + " x" + std::to_string(s), poses, frames, method, hierarchy));
      }
    }
    std::string text = markdown(rows, method);
    if(!horse_dir.empty())
      text += "\nGround truth (horse-gallop, RMS after rigid alignment / bbox diagonal)\n\n" + ground_truth(horse_dir, hierarchy);
    write_or_print(markdown_file, text);
    if(!json_file.empty())
      std::ofstream(json_file) << json(rows, method);
    return 0;
  });
}
