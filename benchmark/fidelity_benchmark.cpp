// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// fidelity_benchmark: intrinsic errors and times of the multi-scale interpolation against
// the linear blend, for the built-in tube -> 3-turn helix and for pose pairs given by path.
//
//   fidelity_benchmark [--t T] [--frames N] [--write DIR] [NAME=A.obj,B.obj ...]
//
// Per pair: edge-length error p99 / p99.9 / max (%), dihedral error p99 / p99.9 / max (deg),
// volume error (%), the energy E, preprocessing (splitting + factorizing) and the median
// per-frame time of N frames (default 5), each at the same T. Prints a Markdown table.

#include <Shape_interpolation/Generators.h>
#include <Shape_interpolation/Metrics.h>
#include <Shape_interpolation/Multiscale_interpolation.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace SI = Shape_interpolation;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

namespace {

void print_errors(const char* method, const SI::Intrinsic_errors& e)
{
  std::printf("| %-7s | %7.3f | %7.3f | %7.3f | %7.3f | %7.3f | %7.2f | %7.3f | %9.3g |", method,
              100 * e.edge_length.p99, 100 * e.edge_length.p999, 100 * e.edge_length.max, e.dihedral_degrees.p99,
              e.dihedral_degrees.p999, e.dihedral_degrees.max, 100 * e.volume_relative, e.energy);
}

void run(const std::string& name, const std::vector<Mesh>& poses, double t, int frames, const std::string& write_dir)
{
  SI::internal::Stopwatch clock;
  const SI::Multiscale_interpolation<Mesh> interpolation(poses);
  const double preprocessing = clock.lap();
  const std::vector<double> w{1 - t, t};
  std::vector<double> totals;
  SI::Point_matrix x;
  for(int f = 0; f < frames; ++f)
  {
    SI::Frame_timings timings;
    x = interpolation.interpolate(w, &timings);
    totals.push_back(timings.total_ms);
  }
  std::sort(totals.begin(), totals.end());
  const SI::Intrinsic_errors ours = SI::intrinsic_errors(interpolation, w, x);
  const SI::Intrinsic_errors linear = SI::intrinsic_errors(interpolation, w, interpolation.linear_blend(w));
  const SI::Preprocessing_timings& p = interpolation.preprocessing_timings();
  std::printf("| %-16s ", name.c_str());
  print_errors("ours", ours);
  std::printf(" %8.0f (%0.0f + %0.0f) | %8.1f | %zu |\n", preprocessing, p.splitting_ms, p.factorizing_ms,
              totals[totals.size() / 2], ours.nonfinite_coordinates);
  std::printf("| %-16s ", name.c_str());
  print_errors("linear", linear);
  std::printf(" | | |\n");
  std::fflush(stdout);
  if(!write_dir.empty())
  {
    Mesh out = poses[0];
    interpolation.interpolate(w, out);
    CGAL::IO::write_polygon_mesh(write_dir + "/" + name + ".obj", out, CGAL::parameters::stream_precision(17));
  }
}

} // namespace

int main(int argc, char** argv)
{
  double t = 0.5;
  int frames = 5;
  std::string write_dir;
  std::vector<std::string> pairs;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--t" && i + 1 < argc)
      t = std::stod(argv[++i]);
    else if(a == "--frames" && i + 1 < argc)
      frames = std::max(1, std::stoi(argv[++i]));
    else if(a == "--write" && i + 1 < argc)
      write_dir = argv[++i];
    else
      pairs.push_back(a);
  }
  std::printf("t = %g, per-frame time = median of %d frames, one thread\n\n", t, frames);
  std::printf("| pair | method | edge p99 %% | p99.9 %% | max %% | dihedral p99 deg | p99.9 deg | max deg | volume %% "
              "| E | preprocessing ms (split + factor) | frame ms | non-finite |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  try
  {
    std::vector<Mesh> tube(2);
    SI::Tube_parameters p;
    SI::make_tube(tube[0], p);
    p.helix_turns = 3;
    SI::make_tube(tube[1], p);
    run("tube-helix", tube, t, frames, write_dir);
    for(const std::string& spec : pairs)
    {
      const std::size_t eq = spec.find('='), comma = spec.find(',');
      if(eq == std::string::npos || comma == std::string::npos || comma < eq)
        throw SI::Invalid_input(spec + ": expected NAME=A.obj,B.obj");
      std::vector<Mesh> poses(2);
      const std::string files[2] = {spec.substr(eq + 1, comma - eq - 1), spec.substr(comma + 1)};
      for(int k = 0; k < 2; ++k)
        if(!CGAL::IO::read_polygon_mesh(files[k], poses[k]))
          throw SI::Invalid_input(files[k] + ": cannot be read");
      run(spec.substr(0, eq), poses, t, frames, write_dir);
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "fidelity_benchmark: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
