// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// animation: the frames of two poses as one animation, and beyond the poses.
//
//   animation [-o DIR] [POSE1 POSE2]
//
// Without poses it uses a generated tube and the same tube wound into a helix of three
// turns. It writes into DIR (default animation_output):
// - frame_000.obj .. frame_024.obj, a coherent path over t in [0, 1] (weights (1 - t, t));
// - animation.glb, the same frames as one animated glTF file, when built with TinyGLTF;
// - extrapolated_a.obj and extrapolated_b.obj, the single frames of weights (1.5, -0.5)
//   and (-0.5, 1.5);
// - beyond_000.obj .. beyond_024.obj, a coherent path over t in [-0.5, 1.5].

#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF // defined by the target shape_interpolation_tinygltf
#include <Shape_interpolation/IO/Write_gltf.h>
#endif

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace SI = Shape_interpolation;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef SI::Multiscale_interpolation<> Interpolation;

namespace {

//! [write_frame]
// Writes the positions `x` (one row per vertex) into a copy of `pose` and saves it as `file`.
void write_frame(Mesh pose, const SI::Point_matrix& x, const std::filesystem::path& file)
{
  for(Mesh::Vertex_index v : vertices(pose))
    pose.point(v) = Kernel::Point_3(x(v.idx(), 0), x(v.idx(), 1), x(v.idx(), 2));
  if(!CGAL::IO::write_polygon_mesh(file.string(), pose, CGAL::parameters::stream_precision(10)))
    throw std::runtime_error("cannot write " + file.string());
}
//! [write_frame]

// DIR/PREFIX_III.obj, for frame `i`.
std::filesystem::path numbered(const std::filesystem::path& dir, const char* prefix, std::size_t i)
{
  char name[64];
  std::snprintf(name, sizeof(name), "%s_%03zu.obj", prefix, i);
  return dir / name;
}

} // namespace

int main(int argc, char* argv[])
{
  std::filesystem::path dir = "animation_output";
  std::vector<std::string> files;
  bool bad_option = false;
  for(int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if(arg == "-o" && a + 1 < argc)
      dir = argv[++a];
    else if(arg.empty() || arg[0] == '-')
      bad_option = true;
    else
      files.push_back(arg);
  }
  if(bad_option || (files.size() != 0 && files.size() != 2))
  {
    std::cerr << "usage: animation [-o DIR] [POSE1 POSE2]\n";
    return 2;
  }
  try
  {
    std::vector<Mesh> poses(2);
    if(files.empty())
      poses = SI::tube_and_helix<Mesh>(); // a straight tube and the tube wound 3 times
    else
      for(int i = 0; i < 2; ++i)
        SI::read_pose(files[i], poses[i]);
    std::filesystem::create_directories(dir);

    //! [path]
    const Interpolation interpolation(poses);
    // The weights (1 - t, t) for t in [0, 1], followed on one branch of the energy's minima.
    const SI::Interpolation_path<Interpolation> path(interpolation, SI::Weight_path::two_poses());
    const std::vector<SI::Point_matrix> frames = path.frames(25); // t = 0, 1/24, ..., 1
    for(std::size_t i = 0; i < frames.size(); ++i)
      write_frame(poses[0], frames[i], numbered(dir, "frame", i));
    //! [path]
    std::cout << frames.size() << " frames of a coherent path (" << path.timings().total_ms / 1000
              << " s) written to " << (dir / "frame_*.obj").string() << std::endl;

    //! [glb]
#ifdef SHAPE_INTERPOLATION_HAS_TINYGLTF
    // One .glb: frame 0 is the mesh, the others morph targets shown one after the other.
    SI::write_glb((dir / "animation.glb").string(), interpolation.connectivity().faces(), frames,
                  SI::evenly_spaced_frame_times(frames.size(), 24)); // 24 frames per second
    std::cout << "animation written to " << (dir / "animation.glb").string() << std::endl;
#endif
    //! [glb]

    //! [extrapolation]
    // Single frames: weights outside [0, 1] that still sum to 1 exaggerate the change.
    write_frame(poses[0], interpolation.interpolate({1.5, -0.5}), dir / "extrapolated_a.obj");
    write_frame(poses[0], interpolation.interpolate({-0.5, 1.5}), dir / "extrapolated_b.obj");
    // A coherent path beyond both poses: t in [-0.5, 1.5], passing through them at t = 0, 1.
    const SI::Interpolation_path<Interpolation> beyond(interpolation, SI::Weight_path::two_poses(-0.5, 1.5));
    const std::vector<SI::Point_matrix> beyond_frames = beyond.frames(25); // t = -0.5, -5/12, ..., 1.5
    for(std::size_t i = 0; i < beyond_frames.size(); ++i)
      write_frame(poses[0], beyond_frames[i], numbered(dir, "beyond", i));
    //! [extrapolation]
    std::cout << beyond_frames.size() << " frames over t in [-0.5, 1.5] (" << beyond.timings().total_ms / 1000
              << " s) written to " << (dir / "beyond_*.obj").string() << std::endl;
  }
  catch(const std::exception& e) // SI::Invalid_input (bad poses), SI::Numerical_failure, ...
  {
    std::cerr << "animation: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
