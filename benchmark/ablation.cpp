// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// ablation: the hierarchy (no refinement) with its stages swapped, and the refinements
// along a coherent path, on the built-in tube -> 3-turn helix and on pose pairs given by path.
//
//   ablation [--t T] [--frames N] [--study NAME] [--markdown FILE] [--csv FILE] [NAME=A.obj,B.obj ...]
//
// Studies per pair, at weight T (default 0.5):
//   policies   every registration x blending model (m = 6, 4 sweeps, spanning-tree start);
//   m          patches per node in {4, 6, 8, 10} (default policies);
//   sweeps     Williams-Bennamoun sweeps in {1, 2, 4, 8, 16}, from the spanning-tree start and
//              from the identity (the paper's start);
//   solver     Eigen's SimplicialLDLT against CHOLMOD's supernodal LL^T (when built with it);
//   refinement every Refinement_method of the default policy (default policies otherwise),
//              with the step ratios (RMS / largest vertex) and the mean E of the 41 frames of
//              a coherent path from pose 1 to pose 2 (Interpolation_path, which corrects its
//              samples with the refinement).
// Per run: edge-length error p99 / p99.9 / max (%), dihedral error p99 / p99.9 / max (deg),
// volume error (%), the energy E, preprocessing ms and the median per-frame ms of N frames
// (default 5), one thread. --study runs one study only. Writes a Markdown table (stdout, or
// FILE) and a CSV.

#include "Benchmark_inputs.h"
#include "Command_line.h"

#include <Shape_interpolation/Blending/Edge_least_squares.h>
#include <Shape_interpolation/Blending/Length_preserving.h>
#include <Shape_interpolation/Blending/Vertex_averaging.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Registration/Alternating_procrustes.h>
#include <Shape_interpolation/Registration/Sequential_procrustes.h>
#include <Shape_interpolation/Registration/Williams_bennamoun.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>
#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
#include <Shape_interpolation/Solvers/Cholmod_solver_traits.h>
#endif

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace SI = Shape_interpolation;
namespace SIP = Shape_interpolation::parameters;
typedef benchmark::Mesh Mesh;
typedef SI::Default_solver_traits Ldlt;

namespace {

struct Row
{
  std::string pair, study, registration, blending, solver, start, refinement = "none";
  int m = 6, sweeps = 4;
  SI::Intrinsic_errors errors;
  double preprocessing_ms = 0, frame_ms = 0;
  bool has_path = false;
  SI::Step_ratios path_ratios;
  double path_energy = 0;
};

struct Settings
{
  double t = 0.5;
  int frames = 5;
  std::string study; // empty: all
};

bool runs(const Settings& s, const char* study) { return s.study.empty() || s.study == study; }

// The parameters of a row: the paper's leaves on every mesh, and the registration configured
// with the row's sweeps and start where it has them.
template <class Registration>
auto row_parameters(const Row& row)
{
  const auto common = SIP::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None))
                        .patches_per_node(row.m)
                        .leaf_faces(0);
  if constexpr(std::is_same<Registration, SI::Williams_bennamoun_registration>::value)
    return common.registration_policy(SI::Williams_bennamoun_registration(
      row.sweeps, row.start == "identity" ? SI::Registration_start::Identity : SI::Registration_start::Spanning_tree));
  else if constexpr(std::is_same<Registration, SI::Alternating_procrustes_registration>::value)
    return common.registration_policy(SI::Alternating_procrustes_registration(row.sweeps));
  else
    return common;
}

Row with(const std::string& study, const std::string& registration, const std::string& blending, int m, int sweeps,
         const std::string& start = "spanning-tree", const std::string& solver = "SimplicialLDLT");

template <class Interpolation>
Row measure_frames(const Interpolation& interpolation, const Settings& settings, Row row)
{
  const std::vector<double> w{1 - settings.t, settings.t};
  std::vector<double> totals;
  SI::Point_matrix x;
  for(int f = 0; f < settings.frames; ++f)
  {
    SI::Frame_timings timings;
    x = interpolation.interpolate(w, &timings);
    totals.push_back(timings.total_ms);
  }
  row.frame_ms = benchmark::median(totals);
  row.errors = SI::intrinsic_errors(interpolation, w, x);
  return row;
}

template <class Registration, class Blending>
Row measure(const benchmark::Named_pair& pair, const Settings& settings, Row row)
{
  SI::Stopwatch clock;
  typedef SI::Interpolation_policies<Registration, Blending> Policies;
  const SI::Multiscale_interpolation<Policies> interpolation(pair.poses, row_parameters<Registration>(row));
  row.preprocessing_ms = clock.lap();
  row.pair = pair.name;
  return measure_frames(interpolation, settings, row);
}

// The default policies with refinement `method`, the paper's hierarchy, and its path.
Row measure_refinement(const benchmark::Named_pair& pair, const Settings& settings, SI::Refinement_method method)
{
  Row row = with("refinement", "Williams-Bennamoun", "length-preserving (eq. 3)", 6, 4);
  row.pair = pair.name;
  row.refinement = SI::refinement_method_name(method);
  SI::Stopwatch clock;
  const SI::Multiscale_interpolation<> interpolation(
    pair.poses, SIP::refinement_policy(SI::Selectable_refinement(method)).patches_per_node(6).leaf_faces(0));
  row.preprocessing_ms = clock.lap();
  row = measure_frames(interpolation, settings, row);
  const SI::Interpolation_path<SI::Multiscale_interpolation<> > path(interpolation, SI::Weight_path::two_poses());
  const std::vector<SI::Point_matrix> frames = path.frames(41);
  row.has_path = true;
  row.path_ratios = SI::step_ratios(frames);
  const std::vector<double> t = path.evenly_spaced_parameters(41);
  for(std::size_t i = 0; i < frames.size(); ++i)
    row.path_energy += SI::intrinsic_energy(interpolation.connectivity(), interpolation.targets({1 - t[i], t[i]}),
                                            frames[i]) / static_cast<double>(frames.size());
  return row;
}

Row with(const std::string& study, const std::string& registration, const std::string& blending, int m, int sweeps,
         const std::string& start, const std::string& solver)
{
  Row row;
  row.study = study;
  row.registration = registration;
  row.blending = blending;
  row.m = m;
  row.sweeps = sweeps;
  row.start = start;
  row.solver = solver;
  return row;
}

template <class Registration>
void all_blendings(const benchmark::Named_pair& pair, const Settings& s, const std::string& name, int sweeps,
                   std::vector<Row>& rows)
{
  rows.push_back(measure<Registration, SI::Length_preserving_blending<Ldlt>>(
    pair, s, with("policies", name, "length-preserving (eq. 3)", 6, sweeps)));
  rows.push_back(measure<Registration, SI::Edge_least_squares_blending<Ldlt>>(
    pair, s, with("policies", name, "edge least squares (eq. 1)", 6, sweeps)));
  rows.push_back(measure<Registration, SI::Vertex_averaging_blending>(
    pair, s, with("policies", name, "vertex averaging", 6, sweeps)));
}

void run_pair(const benchmark::Named_pair& pair, const Settings& s, std::vector<Row>& rows)
{
  typedef SI::Williams_bennamoun_registration Wb;
  typedef SI::Length_preserving_blending<Ldlt> Eq3;
  measure<Wb, Eq3>(pair, s, with("warm-up", "", "", 6, 4)); // first runs pay page faults: discarded
  if(runs(s, "policies"))
  {
    all_blendings<Wb>(pair, s, "Williams-Bennamoun", 4, rows);
    all_blendings<SI::Sequential_procrustes_registration>(pair, s, "sequential Procrustes", 0, rows);
    all_blendings<SI::Alternating_procrustes_registration>(pair, s, "alternating Procrustes", 4, rows);
  }
  if(runs(s, "m"))
    for(int m : {4, 6, 8, 10})
      rows.push_back(measure<Wb, Eq3>(pair, s, with("m", "Williams-Bennamoun", "length-preserving (eq. 3)", m, 4)));
  if(runs(s, "sweeps"))
    for(const char* start : {"spanning-tree", "identity"})
      for(int sweeps : {1, 2, 4, 8, 16})
        rows.push_back(measure<Wb, Eq3>(
          pair, s, with("sweeps", "Williams-Bennamoun", "length-preserving (eq. 3)", 6, sweeps, start)));
  if(runs(s, "solver"))
  {
    rows.push_back(measure<Wb, Eq3>(pair, s, with("solver", "Williams-Bennamoun", "length-preserving (eq. 3)", 6, 4)));
#ifdef SHAPE_INTERPOLATION_HAS_CHOLMOD
    typedef SI::Cholmod_solver_traits Cholmod;
    rows.push_back(measure<Wb, SI::Length_preserving_blending<Cholmod>>(
      pair, s,
      with("solver", "Williams-Bennamoun", "length-preserving (eq. 3)", 6, 4, "spanning-tree", "CHOLMOD supernodal")));
#endif
  }
  if(runs(s, "refinement"))
    for(SI::Refinement_method method :
        {SI::Refinement_method::None, SI::Refinement_method::Wedge, SI::Refinement_method::Gauss_newton,
         SI::Refinement_method::Wedge_then_gauss_newton, SI::Refinement_method::Wedge_then_localized_gauss_newton})
      rows.push_back(measure_refinement(pair, s, method));
}

// The path's columns of a row: step ratios and mean E, or dashes.
std::string path_cells(const Row& r, const char* separator)
{
  if(!r.has_path)
    return std::string("-") + separator + "-";
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "%.2f / %.2f%s%.3g", r.path_ratios.rms, r.path_ratios.largest, separator,
                r.path_energy);
  return buffer;
}

std::string markdown(const std::vector<Row>& rows)
{
  std::ostringstream out;
  out << "| pair | study | registration | blending | m | sweeps | start | solver | refinement | edge p99 % | p99.9 % "
         "| max % | dihedral p99 deg | p99.9 deg | max deg | volume % | E | preprocessing ms | frame ms "
         "| path step ratios | path mean E |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  char buffer[512];
  for(const Row& r : rows)
  {
    const SI::Intrinsic_errors& e = r.errors;
    std::snprintf(buffer, sizeof buffer,
                  "| %s | %s | %s | %s | %d | %d | %s | %s | %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f | %.3f "
                  "| %.3g | %.0f | %.1f | %s |\n",
                  r.pair.c_str(), r.study.c_str(), r.registration.c_str(), r.blending.c_str(), r.m, r.sweeps,
                  r.start.c_str(), r.solver.c_str(), r.refinement.c_str(), 100 * e.edge_length.p99,
                  100 * e.edge_length.p999, 100 * e.edge_length.max, e.dihedral_degrees.p99, e.dihedral_degrees.p999,
                  e.dihedral_degrees.max, 100 * e.volume_relative, e.energy, r.preprocessing_ms, r.frame_ms,
                  path_cells(r, " | ").c_str());
    out << buffer;
  }
  return out.str();
}

std::string csv(const std::vector<Row>& rows)
{
  std::ostringstream out;
  out.precision(9);
  out << "pair,study,registration,blending,m,sweeps,start,solver,refinement,edge_p99,edge_p999,edge_max,"
         "dihedral_p99_deg,dihedral_p999_deg,dihedral_max_deg,volume_relative,energy,preprocessing_ms,frame_ms,"
         "path_step_ratios,path_mean_energy\n";
  for(const Row& r : rows)
  {
    const SI::Intrinsic_errors& e = r.errors;
    out << r.pair << ',' << r.study << ",\"" << r.registration << "\",\"" << r.blending << "\"," << r.m << ','
        << r.sweeps << ',' << r.start << ',' << r.solver << ',' << r.refinement << ',' << e.edge_length.p99 << ','
        << e.edge_length.p999
        << ',' << e.edge_length.max << ',' << e.dihedral_degrees.p99 << ',' << e.dihedral_degrees.p999 << ','
        << e.dihedral_degrees.max << ',' << e.volume_relative << ',' << e.energy << ',' << r.preprocessing_ms << ','
        << r.frame_ms << ',' << path_cells(r, ",") << '\n';
  }
  return out.str();
}

} // namespace

int main(int argc, char** argv)
{
  Settings settings;
  std::string markdown_file, csv_file;
  std::vector<std::string> pairs;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--t" && i + 1 < argc)
      settings.t = std::stod(argv[++i]);
    else if(a == "--frames" && i + 1 < argc)
      settings.frames = std::max(1, std::stoi(argv[++i]));
    else if(a == "--markdown" && i + 1 < argc)
      markdown_file = argv[++i];
    else if(a == "--csv" && i + 1 < argc)
      csv_file = argv[++i];
    else if(a == "--study" && i + 1 < argc)
      settings.study = argv[++i];
    else if(a.rfind("--", 0) == 0)
    {
      std::cerr << "usage: ablation [--t T] [--frames N] [--study NAME] [--markdown FILE] [--csv FILE] "
                   "[NAME=A.obj,B.obj ...]\n";
      return 2;
    }
    else
      pairs.push_back(a);
  }
  return command_line::guarded_main("ablation", [&]() -> int {
    if(!settings.study.empty() && settings.study != "policies" && settings.study != "m" && settings.study != "sweeps" &&
       settings.study != "solver" && settings.study != "refinement")
      throw SI::Invalid_input("--study: unknown study '" + settings.study +
                              "': expected policies, m, sweeps, solver or refinement");
    std::vector<Row> rows;
    run_pair(benchmark::tube_helix_pair(), settings, rows);
    std::cerr << "ablation: tube-helix done" << std::endl;
    for(const std::string& spec : pairs)
    {
      run_pair(benchmark::read_pair(spec), settings, rows);
      std::cerr << "ablation: " << spec << " done" << std::endl;
    }
    const std::string table = markdown(rows);
    if(markdown_file.empty())
      std::cout << table;
    else
      std::ofstream(markdown_file) << table;
    if(!csv_file.empty())
      std::ofstream(csv_file) << csv(rows);
    return 0;
  });
}
