// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// constrained_scaling: constrained interpolation (paper section 3.2 end, Fig. 12). The
// edges of a region (both vertices within a radius r of a centre, in pose 1) have their
// target lengths multiplied by 1 + t, so the region grows from its size in pose 1 to
// twice its size at t = 1 while the rest interpolates as usual. Between r and
// (1 + falloff) r the factor fades smoothly to 1, which spreads the conflict between
// scaled and unscaled edges over a band instead of a seam.
//
//   constrained_scaling [--centre x,y,z] [--radius r] [--falloff f] [-o DIR] [POSE1 POSE2]
//
// Without poses it uses a generated tube and the tube wound half a turn, with the region
// at the tube's start. It writes DIR/scaled_T.obj for t = 0.25, 0.5, 0.75, 1 and prints
// how much the region's edges grew against the requested factor, and the rest's errors.

#include "Command_line.h"

#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace SI = Shape_interpolation;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace {

struct Options
{
  Point centre{0, 0, 0};
  double radius = 2;
  double falloff = 0.5;
  std::filesystem::path dir = "constrained_scaling_output";
  std::vector<std::string> files;
};

Point parse_point(const std::string& text)
{
  std::istringstream in(text);
  double x, y, z;
  char c1, c2;
  if(!(in >> x >> c1 >> y >> c2 >> z) || c1 != ',' || c2 != ',')
    throw std::runtime_error("--centre takes x,y,z, got " + text);
  return Point(x, y, z);
}

// Relative length errors of the frame `x` of weights (1 - t, t), away from where the
// factor changes: of the edges where it is 1 + t against (1 + t) times the blended
// length, of the edges where it is 1 against the blended length. `weight` is the fading
// weight of each vertex (1 in the region, 0 beyond the band).
void report(const SI::Multiscale_interpolation<>& interpolation, const std::vector<double>& weight, double t,
            const SI::Point_matrix& x)
{
  const SI::Triangle_connectivity& c = interpolation.connectivity();
  std::vector<char> near_change(weight.size(), 0); // a vertex with a neighbour of another weight
  for(std::size_t e = 0; e < c.number_of_edges(); ++e)
  {
    const std::array<int, 2>& ij = c.edge(static_cast<int>(e));
    if(weight[ij[0]] != weight[ij[1]])
      near_change[ij[0]] = near_change[ij[1]] = 1;
  }
  const SI::Intrinsic_targets blended = interpolation.targets({1 - t, t});
  const std::vector<double> l = SI::Intrinsic_coordinates::edge_lengths(c, x);
  std::vector<double> region, rest;
  for(std::size_t e = 0; e < l.size(); ++e)
  {
    const std::array<int, 2>& ij = c.edge(static_cast<int>(e));
    if(near_change[ij[0]] || near_change[ij[1]])
      continue;
    if(weight[ij[0]] == 1)
      region.push_back(std::abs(l[e] / ((1 + t) * blended.edge_lengths[e]) - 1));
    else if(weight[ij[0]] == 0)
      rest.push_back(std::abs(l[e] / blended.edge_lengths[e] - 1));
  }
  std::printf("t = %.2f: factor %.2f on %zu region edges: error median %.3f %%, p99 %.3f %%; %zu unscaled edges: "
              "p99 %.3f %%\n",
              t, 1 + t, region.size(), 100 * SI::quantile(region, 0.5), 100 * SI::quantile(region, 0.99),
              rest.size(), 100 * SI::quantile(rest, 0.99));
}

int run(const Options& o)
{
  std::vector<Mesh> poses(2);
  if(o.files.empty())
  {
    poses = SI::tube_and_helix<Mesh>(SI::Tube_parameters(), 0.5);
  }
  else
    for(int k = 0; k < 2; ++k)
      SI::read_pose(o.files[k], poses[k]);

  //! [region]
  // Per vertex of pose 1: 1 within the radius, fading smoothly to 0 at (1 + falloff) radius.
  const Mesh& mesh = poses[0];
  std::vector<double> weight(num_vertices(mesh), 0.);
  for(Mesh::Vertex_index v : vertices(mesh))
  {
    const double d = std::sqrt(CGAL::squared_distance(mesh.point(v), o.centre));
    const double u = o.falloff > 0 ? std::clamp((d - o.radius) / (o.falloff * o.radius), 0., 1.) : (d <= o.radius ? 0. : 1.);
    weight[v.idx()] = 1 - u * u * (3 - 2 * u);
  }
  //! [region]

  const SI::Multiscale_interpolation<> interpolation(poses);
  std::filesystem::create_directories(o.dir);
  for(double t : {0.25, 0.5, 0.75, 1.0})
  {
    //! [scaled]
    // The factor depends on the weights: 1 + t on the region's edges, 1 far from it.
    const auto scale = boost::make_function_property_map<Mesh::Edge_index, double>([&](Mesh::Edge_index e) {
      return 1 + t * 0.5 * (weight[source(e, mesh).idx()] + weight[target(e, mesh).idx()]);
    });
    Mesh frame = mesh;
    interpolation.interpolate({1 - t, t}, frame, SI::parameters::edge_length_scale(scale));
    //! [scaled]
    const std::filesystem::path file = o.dir / ("scaled_" + std::to_string(static_cast<int>(100 * t)) + ".obj");
    if(!CGAL::IO::write_polygon_mesh(file.string(), frame, CGAL::parameters::stream_precision(10)))
      throw std::runtime_error("cannot write " + file.string());
    SI::Point_matrix x(num_vertices(frame), 3);
    for(Mesh::Vertex_index v : vertices(frame))
      x.row(v.idx()) << frame.point(v).x(), frame.point(v).y(), frame.point(v).z();
    report(interpolation, weight, t, x);
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  return command_line::guarded_main("constrained_scaling", [&]() -> int {
    for(int a = 1; a < argc; ++a)
    {
      const std::string arg = argv[a];
      if(arg == "--centre" && a + 1 < argc)
        o.centre = parse_point(argv[++a]);
      else if(arg == "--radius" && a + 1 < argc)
        o.radius = std::stod(argv[++a]);
      else if(arg == "--falloff" && a + 1 < argc)
        o.falloff = std::stod(argv[++a]);
      else if(arg == "-o" && a + 1 < argc)
        o.dir = argv[++a];
      else if(!arg.empty() && arg[0] == '-')
        throw std::runtime_error(
          "usage: constrained_scaling [--centre x,y,z] [--radius r] [--falloff f] [-o DIR] [POSE1 POSE2]");
      else
        o.files.push_back(arg);
    }
    if(o.files.size() != 0 && o.files.size() != 2)
      throw std::runtime_error("give two poses or none");
    if(!(o.radius > 0) || !(o.falloff >= 0))
      throw std::runtime_error("--radius must be positive and --falloff at least 0");
    return run(o);
  });
}
