// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// shape_space: the shape space of k >= 3 poses (paper section 3.4, Fig. 5). The poses sit
// at the corners of a regular k-gon; every point of a grid inside the polygon gets its
// mean value coordinates as pose weights, and its frame is written.
//
//   shape_space [--grid N] [-o DIR] [POSE1 POSE2 POSE3 ...]
//
// Without poses it uses four generated ones: a tube, and the tube wound into helices of
// half a turn, one turn and one and a half turns. It writes DIR/frame_I_J.obj for the grid
// points (I, J) inside the polygon and DIR/weights.csv (grid point, position, weights), and
// the frames of a coherent path (Interpolation_path) along the straight segment from the
// corner of pose 1 to the corner of pose k/2 + 1, as DIR/segment_0.obj .. segment_10.obj.
// Then it drags a live cursor (Interpolation_cursor) once around the circle of radius 1/2
// about the polygon's centre in 120 moves, as a slider would, writes every 20th moved frame
// as DIR/cursor_0.obj .. cursor_5.obj, settles the last one (the slider rests) and writes it
// as DIR/cursor_settled.obj.

#include "Command_line.h"

#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Shape_space/Control_polygon.h>
#include <Shape_interpolation/Shape_space/Interpolation_cursor.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace SI = Shape_interpolation;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef SI::Control_polygon<Kernel> Control_polygon;

namespace {

std::vector<Mesh> generated_poses()
{
  std::vector<Mesh> poses(4);
  SI::Tube_parameters p;
  for(std::size_t i = 0; i < poses.size(); ++i)
  {
    p.helix_turns = 0.5 * static_cast<double>(i);
    SI::make_tube(poses[i], p);
  }
  return poses;
}

// The corners of a regular k-gon on the unit circle, the first at the top.
std::vector<Kernel::Point_2> regular_polygon(std::size_t k)
{
  std::vector<Kernel::Point_2> corners;
  for(std::size_t i = 0; i < k; ++i)
  {
    const double a = M_PI / 2 + 2 * M_PI * static_cast<double>(i) / static_cast<double>(k);
    corners.emplace_back(std::cos(a), std::sin(a));
  }
  return corners;
}

void write_frame(const std::filesystem::path& file, Mesh& mesh, const SI::Point_matrix& x)
{
  for(Mesh::Vertex_index v : vertices(mesh))
    mesh.point(v) = Kernel::Point_3(x(v.idx(), 0), x(v.idx(), 1), x(v.idx(), 2));
  if(!CGAL::IO::write_polygon_mesh(file.string(), mesh, CGAL::parameters::stream_precision(10)))
    throw std::runtime_error("cannot write " + file.string());
}

// The live cursor dragged once around the circle of radius 1/2 about the polygon's centre;
// prints the median time of a move and the time of settle().
void drag_cursor(const SI::Multiscale_interpolation<>& interpolation, const Control_polygon& polygon,
                 const std::filesystem::path& dir, Mesh& mesh)
{
  const int moves = 120;
  std::vector<double> move_seconds;
  SI::Interpolation_cursor<SI::Multiscale_interpolation<> > cursor(interpolation);
  for(int m = 0; m <= moves; ++m)
  {
    const double a = 2 * M_PI * m / moves;
    const std::vector<double> w = polygon.weights(Kernel::Point_2(0.5 * std::cos(a), 0.5 * std::sin(a)));
    const auto start = std::chrono::steady_clock::now();
    const SI::Point_matrix& frame = cursor.move_to(w); // the first move jumps; then continued
    move_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if(m % 20 == 0 && m < moves)
      write_frame(dir / ("cursor_" + std::to_string(m / 20) + ".obj"), mesh, frame);
  }
  const auto start = std::chrono::steady_clock::now();
  const SI::Point_matrix& settled = cursor.settle(); // the slider rests
  const double settle_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_frame(dir / "cursor_settled.obj", mesh, settled);
  std::nth_element(move_seconds.begin() + 1, move_seconds.begin() + 1 + moves / 2, move_seconds.end());
  std::cout << "a cursor dragged around the polygon in " << moves << " moves: " << move_seconds[1 + moves / 2] * 1000
            << " ms per move (median; the first move, a jump, " << move_seconds[0] << " s), settle() "
            << settle_seconds << " s; frames in " << dir.string() << "/cursor_*.obj" << std::endl;
}

int run(int grid, const std::filesystem::path& dir, std::vector<Mesh> poses)
{
  const auto start = std::chrono::steady_clock::now();
  //! [polygon]
  const SI::Multiscale_interpolation<> interpolation(poses);
  const Control_polygon polygon(regular_polygon(poses.size()));
  //! [polygon]
  const double preprocessing =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::filesystem::create_directories(dir);
  std::ofstream csv(dir / "weights.csv");
  csv << "i,j,x,y";
  for(std::size_t p = 0; p < poses.size(); ++p)
    csv << ",w" << p + 1;
  csv << "\n";
  Mesh frame = poses.front();
  int written = 0;
  const auto frames_start = std::chrono::steady_clock::now();
  for(int i = 0; i < grid; ++i)
    for(int j = 0; j < grid; ++j)
    {
      //! [grid]
      const Kernel::Point_2 q(-1 + 2. * i / (grid - 1), -1 + 2. * j / (grid - 1));
      if(!polygon.contains(q))
        continue;
      const std::vector<double> w = polygon.weights(q);
      interpolation.interpolate(w, frame);
      //! [grid]
      const std::filesystem::path file = dir / ("frame_" + std::to_string(i) + "_" + std::to_string(j) + ".obj");
      if(!CGAL::IO::write_polygon_mesh(file.string(), frame, CGAL::parameters::stream_precision(10)))
        throw std::runtime_error("cannot write " + file.string());
      csv << i << "," << j << "," << q.x() << "," << q.y();
      for(double wp : w)
        csv << "," << wp;
      csv << "\n";
      ++written;
    }
  const double frames = std::chrono::duration<double>(std::chrono::steady_clock::now() - frames_start).count();

  //! [segment]
  // A coherent path across the polygon: corner 1 to corner k/2 + 1, through the middle.
  const std::vector<Kernel::Point_2>& corners = polygon.corners();
  const SI::Interpolation_path<SI::Multiscale_interpolation<> > segment(
    interpolation, SI::Weight_path::polyline(polygon, {corners.front(), corners[corners.size() / 2]}));
  const std::vector<SI::Point_matrix> path_frames = segment.frames(11);
  //! [segment]
  for(std::size_t f = 0; f < path_frames.size(); ++f)
    write_frame(dir / ("segment_" + std::to_string(f) + ".obj"), frame, path_frames[f]);
  std::cout << "shape space of " << poses.size() << " poses (" << num_vertices(poses.front()) << " vertices): "
            << written << " frames of a " << grid << " x " << grid << " grid inside the polygon written to "
            << dir.string() << "; preprocessing " << preprocessing << " s, " << frames / written
            << " s per frame; a coherent path from pose 1 to pose " << corners.size() / 2 + 1 << " in "
            << segment.timings().total_ms / 1000 << " s, its 11 frames in " << dir.string() << "/segment_*.obj"
            << std::endl;
  drag_cursor(interpolation, polygon, dir, frame);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  int grid = 5;
  std::filesystem::path dir = "shape_space_output";
  std::vector<std::string> files;
  for(int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if(arg == "--grid" && a + 1 < argc)
      grid = std::atoi(argv[++a]);
    else if(arg == "-o" && a + 1 < argc)
      dir = argv[++a];
    else if(!arg.empty() && arg[0] == '-')
    {
      std::cerr << "usage: shape_space [--grid N] [-o DIR] [POSE1 POSE2 POSE3 ...]" << std::endl;
      return 2;
    }
    else
      files.push_back(arg);
  }
  if(grid < 2 || (!files.empty() && files.size() < 3))
  {
    std::cerr << "shape_space: need --grid of at least 2 and at least 3 poses (or none)" << std::endl;
    return 2;
  }
  return command_line::guarded_main("shape_space", [&]() -> int {
    std::vector<Mesh> poses;
    if(files.empty())
      poses = generated_poses();
    for(const std::string& f : files)
    {
      poses.emplace_back();
      SI::read_pose(f, poses.back());
    }
    return run(grid, dir, std::move(poses));
  });
}
