// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// intrinsic_floor: how low the intrinsic energy of one frame can go. Starts from the better
// (lower energy) of the multi-scale result and the linear blend (the unrefined output of
// Multiscale_interpolation), from the linear blend, or from the vertex positions of a mesh
// file (e.g. a result written by fidelity_benchmark --write), runs Levenberg-Marquardt
// (Gauss_newton_refinement) until it converges or the iteration budget is spent, and prints
// the energy E, the edge-length and dihedral p99 and the elapsed time after 0, 1, 2, 5, 10,
// 20, 50, ... solves and at the end, then the floor with its error quantiles.
//
//   intrinsic_floor [--t T | --weights w1,..,wk] [--iterations N] [--seed S]
//                   [--start best|linear|START.obj] [--write OUT.obj] POSE1 POSE2 [...]
//
// --t T gives two poses the weights (1 - T, T) (default 0.5); --iterations caps the number
// of linear solves (default 1000); --seed is the hierarchy's random seed (default 0).

#include "Command_line.h"

#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Mesh/internal/Face_graph_io.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Refinement/Gauss_newton.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <exception>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace SI = Shape_interpolation;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

namespace {

struct Options
{
  std::vector<double> weights;
  double t = 0.5;
  int iterations = 1000;
  unsigned int seed = 0;
  std::string start = "best";
  std::string write;
  std::vector<std::string> poses;
};

[[noreturn]] void usage(const std::string& problem)
{
  throw std::invalid_argument(problem +
                              "\nusage: intrinsic_floor [--t T | --weights w1,..,wk] [--iterations N] [--seed S] "
                              "[--start best|linear|START.obj] [--write OUT.obj] POSE1 POSE2 [...]");
}

Options parse(int argc, char** argv)
{
  Options o;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if(a == "--t" && has_value)
      o.t = std::stod(argv[++i]);
    else if(a == "--weights" && has_value)
    {
      std::stringstream list(argv[++i]);
      std::string w;
      while(std::getline(list, w, ','))
        o.weights.push_back(std::stod(w));
    }
    else if(a == "--iterations" && has_value)
      o.iterations = std::stoi(argv[++i]);
    else if(a == "--seed" && has_value)
      o.seed = static_cast<unsigned int>(std::stoul(argv[++i]));
    else if(a == "--start" && has_value)
      o.start = argv[++i];
    else if(a == "--write" && has_value)
      o.write = argv[++i];
    else if(!a.empty() && a[0] == '-')
      usage("unknown option or missing value: " + a);
    else
      o.poses.push_back(a);
  }
  if(o.poses.size() < 2)
    usage("at least two pose files are needed");
  if(o.weights.empty())
  {
    if(o.poses.size() != 2)
      usage("--t needs exactly two poses; give --weights for more");
    o.weights = {1 - o.t, o.t};
  }
  return o;
}

void print_row(const std::string& label, const SI::Intrinsic_errors& e, double ms)
{
  std::printf("| %9s | %11.5g | %10.4f | %12.4f | %10.0f |\n", label.c_str(), e.energy, 100 * e.edge_length.p99,
              e.dihedral_degrees.p99, ms);
  std::fflush(stdout);
}

bool is_reported(int solves)
{
  // 1, 2, 5, 10, 20, 50, ...
  long long decade = 1;
  while(decade <= solves)
  {
    if(solves == decade || solves == 2 * decade || solves == 5 * decade)
      return true;
    decade *= 10;
  }
  return false;
}

void run(const Options& o)
{
  std::vector<Mesh> poses(o.poses.size());
  for(std::size_t p = 0; p < poses.size(); ++p)
    SI::read_pose(o.poses[p], poses[p]);

  SI::Stopwatch clock;
  const SI::Multiscale_interpolation<> interpolation(
    poses,
    SI::parameters::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None)).random_seed(o.seed));
  const double preprocessing_ms = clock.lap();
  // Unrefined: the hierarchy's result.
  const SI::Point_matrix hierarchy = interpolation.interpolate(o.weights);
  const double frame_ms = clock.lap();
  const SI::Point_matrix linear = interpolation.linear_blend(o.weights);
  const SI::Triangle_connectivity& c = interpolation.connectivity();
  const SI::Intrinsic_targets targets = interpolation.targets(o.weights);
  const double hierarchy_energy = SI::intrinsic_energy(c, targets, hierarchy);
  const double linear_energy = SI::intrinsic_energy(c, targets, linear);
  const bool from_hierarchy = o.start == "best" && hierarchy_energy <= linear_energy;
  const bool from_file = o.start != "best" && o.start != "linear";
  SI::Point_matrix x = from_hierarchy ? hierarchy : linear;
  if(from_file)
  {
    Mesh start;
    SI::read_pose(o.start, start);
    if(num_vertices(start) != c.number_of_vertices())
      throw SI::Invalid_input(o.start + ": has " + std::to_string(num_vertices(start)) + " vertices, the poses " +
                              std::to_string(c.number_of_vertices()));
    for(Mesh::Vertex_index v : vertices(start))
      x.row(v.idx()) << start.point(v).x(), start.point(v).y(), start.point(v).z();
  }

  const SI::Gauss_newton_refinement refinement(o.iterations);
  clock.lap();
  const SI::Gauss_newton_refinement::State state = refinement.prepare(c);
  const double prepare_ms = clock.lap();

  std::printf("%zu vertices, %zu faces, %zu edges; weights", c.number_of_vertices(), c.number_of_faces(),
              c.number_of_edges());
  for(double w : o.weights)
    std::printf(" %g", w);
  std::printf("\npreprocessing %.0f ms, hierarchy frame %.0f ms, Gauss-Newton prepare %.0f ms (%ld unknowns, "
              "%ld stored entries)\n",
              preprocessing_ms, frame_ms, prepare_ms, static_cast<long>(state.number_of_unknowns()),
              static_cast<long>(state.number_of_stored_entries()));
  std::printf("E of the hierarchy's result %.6g, of the linear blend %.6g; start: %s\n\n", hierarchy_energy,
              linear_energy, from_file ? o.start.c_str() : from_hierarchy ? "hierarchy" : "linear blend");
  std::printf("| solves | E | edge p99 %% | dihedral p99 deg | elapsed ms |\n|---|---|---|---|---|\n");

  print_row("0", SI::intrinsic_errors(interpolation, o.weights, x), 0);
  int solves = 0;
  double elapsed_ms = 0; // refinement time, without the time spent on the reported errors
  clock.lap();
  refinement.refine(state, c, targets, x, refinement.iterations(), [&](int s, double, const SI::Point_matrix& current) {
    elapsed_ms += clock.lap();
    solves = s;
    if(is_reported(s))
    {
      print_row(std::to_string(s), SI::intrinsic_errors(interpolation, o.weights, current), elapsed_ms);
      clock.lap();
    }
  });
  elapsed_ms += clock.lap();
  const SI::Intrinsic_errors floor = SI::intrinsic_errors(interpolation, o.weights, x);
  if(!is_reported(solves))
    print_row(std::to_string(solves), floor, elapsed_ms);
  std::printf("\nfloor E %.6g after %d solves (%s), %.0f ms per solve\n", floor.energy, solves,
              solves < o.iterations ? "converged" : "iteration budget spent",
              solves > 0 ? elapsed_ms / solves : 0.);
  std::printf("edge length error %%: p99 %.5f, p99.9 %.5f, max %.5f\n", 100 * floor.edge_length.p99,
              100 * floor.edge_length.p999, 100 * floor.edge_length.max);
  std::printf("dihedral error deg: p99 %.5f, p99.9 %.5f, max %.5f\n", floor.dihedral_degrees.p99,
              floor.dihedral_degrees.p999, floor.dihedral_degrees.max);
  if(!o.write.empty())
  {
    Mesh out = poses[0];
    SI::write_frame(x, out);
    if(!CGAL::IO::write_polygon_mesh(o.write, out, CGAL::parameters::stream_precision(17)))
      throw SI::Invalid_input(o.write + ": cannot be written");
  }
}

} // namespace

int main(int argc, char** argv)
{
  return command_line::guarded_main("intrinsic_floor", [&]() -> int {
    run(parse(argc, argv));
    return 0;
  });
}
