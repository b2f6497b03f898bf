// SPDX-License-Identifier: LGPL-3.0-or-later
// The shortest complete use: read two poses, make the frame halfway between them, write it.
//   minimal POSE1 POSE2 OUT      (OBJ, OFF or PLY triangle meshes with the same combinatorics)
#include <Shape_interpolation/Multiscale_interpolation.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <exception>
#include <iostream>
#include <vector>

typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3> Mesh;
namespace SI = Shape_interpolation;

int main(int argc, char* argv[])
{
  if(argc != 4) { std::cerr << "usage: minimal POSE1 POSE2 OUT\n"; return 2; }
  std::vector<Mesh> poses(2);
  for(int i = 0; i < 2; ++i)
    if(!CGAL::IO::read_polygon_mesh(argv[1 + i], poses[i])) { std::cerr << "cannot read " << argv[1 + i] << "\n"; return 1; }
  try
  {
    SI::Multiscale_interpolation<> interpolation(poses); // preprocessing, once
    Mesh frame = poses[0];
    interpolation.interpolate({0.5, 0.5}, frame);             // one weight per pose
    if(!CGAL::IO::write_polygon_mesh(argv[3], frame, CGAL::parameters::stream_precision(17))) return 1;
  }
  catch(const std::exception& e) { std::cerr << e.what() << "\n"; return 1; } // SI::Invalid_input, ...
  return 0;
}
