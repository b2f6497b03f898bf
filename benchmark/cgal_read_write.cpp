// SPDX-License-Identifier: LGPL-3.0-or-later
// The baseline of benchmark/compile_time.sh: a CGAL-only program that reads a mesh and
// writes it, with the same CGAL headers and I/O calls as examples/minimal.cpp.
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3> Mesh;

int main(int argc, char* argv[])
{
  if(argc != 3) { std::cerr << "usage: cgal_read_write IN OUT\n"; return 2; }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh)) { std::cerr << "cannot read " << argv[1] << "\n"; return 1; }
  return CGAL::IO::write_polygon_mesh(argv[2], mesh, CGAL::parameters::stream_precision(17)) ? 0 : 1;
}
