// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// custom_registration: write a registration policy of your own and plug it into the
// pipeline, next to the library's models.
//
//   custom_registration [A.off B.off]
//
// Without arguments it uses a generated tube and the same tube wound into a 3-turn helix.
// It prints, for each registration, the intrinsic errors of the frame at t = 0.5 (hierarchy
// only, no refinement) and the time per frame.

#include "Command_line.h"

#include <Shape_interpolation/IO/Read_pose.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Mesh/Generators.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Registration/Sequential_procrustes.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace SI = Shape_interpolation;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

//! [policy]
/// A model of the `MultiRegistration` concept: incremental multi-view registration. Patches
/// are placed one at a time in breadth-first order of the overlap graph, starting from patch
/// 0; each newly placed patch is fitted (weighted Kabsch, `SI::best_rigid_motion`) onto the
/// copies of its shared vertices in *all* patches placed so far, not only onto one of them
/// as sequential pairwise Procrustes does.
class Incremental_registration
{
public:
  void operator()(const std::vector<const SI::Point_matrix*>& patches, const std::vector<SI::Patch_overlap>& overlaps,
                  std::vector<SI::Rigid_motion>& motions) const
  {
    const std::size_t m = patches.size();
    motions.assign(m, SI::Rigid_motion());
    std::vector<char> placed(m, 0);
    std::vector<std::size_t> queue{0};
    placed[0] = 1;
    for(std::size_t q = 0; q < queue.size(); ++q)
      for(const SI::Patch_overlap& o : overlaps)
      {
        if(o.first != static_cast<int>(queue[q]) && o.second != static_cast<int>(queue[q]))
          continue;
        const int next = o.first == static_cast<int>(queue[q]) ? o.second : o.first;
        if(placed[next])
          continue;
        place(next, patches, overlaps, placed, motions);
        placed[next] = 1;
        queue.push_back(next);
      }
    if(queue.size() != m)
      throw SI::Numerical_failure("Incremental_registration: the overlaps do not connect the patches");
  }
//! [policy]

private:
  // Fits patch `k` onto the moved copies of its vertices in every placed patch.
  static void place(int k, const std::vector<const SI::Point_matrix*>& patches,
                    const std::vector<SI::Patch_overlap>& overlaps, const std::vector<char>& placed,
                    std::vector<SI::Rigid_motion>& motions)
  {
    std::vector<Eigen::RowVector3d> from, to;
    for(const SI::Patch_overlap& o : overlaps)
    {
      const bool k_first = o.first == k;
      if(!k_first && o.second != k)
        continue;
      const int other = k_first ? o.second : o.first;
      if(!placed[other])
        continue;
      for(const std::array<int, 2>& pair : o.vertex_pairs)
      {
        from.push_back(patches[k]->row(k_first ? pair[0] : pair[1]));
        const Eigen::Vector3d p = patches[other]->row(k_first ? pair[1] : pair[0]).transpose();
        to.push_back((motions[other].rotation * p + motions[other].translation).transpose());
      }
    }
    SI::Point_matrix a(from.size(), 3), b(to.size(), 3);
    for(std::size_t i = 0; i < from.size(); ++i)
    {
      a.row(i) = from[i];
      b.row(i) = to[i];
    }
    motions[k] = SI::best_rigid_motion(a, b);
  }
};

// Interpolates at t = 0.5 with registration policy `Registration` and prints the errors.
template <class Registration>
void report(const char* name, const std::vector<Mesh>& poses)
{
  //! [swap]
  const SI::Multiscale_interpolation<SI::Default_policies::with_registration<Registration> > interpolation(
    poses, SI::parameters::refinement_policy(SI::Selectable_refinement(SI::Refinement_method::None)));
  //! [swap]
  const std::vector<double> w{0.5, 0.5};
  SI::Frame_timings timings;
  const SI::Point_matrix x = interpolation.interpolate(w, &timings);
  const SI::Intrinsic_errors e = SI::intrinsic_errors(interpolation, w, x);
  std::printf("%-22s edge p99 %7.3f %%  dihedral p99 %7.3f deg  E %9.3g  registration %6.1f ms  frame %6.1f ms\n",
              name, 100 * e.edge_length.p99, e.dihedral_degrees.p99, e.energy, timings.registration_ms,
              timings.total_ms);
}

int main(int argc, char** argv)
{
  std::vector<Mesh> poses(2);
  if(argc == 3)
  {
    for(int k = 0; k < 2; ++k)
      SI::read_pose(argv[k + 1], poses[k]);
  }
  else if(argc == 1)
  {
    poses = SI::tube_and_helix<Mesh>();
  }
  else
  {
    std::cerr << "usage: custom_registration [A.off B.off]" << std::endl;
    return 2;
  }
  return command_line::guarded_main("custom_registration", [&]() -> int {
    //! [models]
    report<SI::Williams_bennamoun_registration>("Williams-Bennamoun", poses);
    report<SI::Sequential_procrustes_registration>("sequential Procrustes", poses);
    report<Incremental_registration>("incremental (custom)", poses);
    //! [models]
    return 0;
  });
}
