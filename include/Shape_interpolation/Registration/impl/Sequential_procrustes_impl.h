// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_IMPL_SEQUENTIAL_PROCRUSTES_IMPL_H
#define SHAPE_INTERPOLATION_REGISTRATION_IMPL_SEQUENTIAL_PROCRUSTES_IMPL_H

// The definitions of Registration/Sequential_procrustes.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Registration/Sequential_procrustes.h>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE void spanning_tree_registration(const std::vector<Patch_overlap>& overlaps,
                                                           const std::vector<Overlap_moments>& moments,
                                                           std::vector<Rigid_motion>& motions)
{
  const int m = static_cast<int>(motions.size());
  std::vector<char> placed(m, 0);
  placed[0] = 1;
  for(int added = 1; added < m; ++added)
  {
    int best = -1;
    for(std::size_t k = 0; k < overlaps.size(); ++k)
      if(placed[overlaps[k].first] != placed[overlaps[k].second] &&
         (best == -1 || moments[k].count > moments[best].count))
        best = static_cast<int>(k);
    if(best == -1)
      throw Numerical_failure("registration: the overlap graph of a node is not connected");
    const Overlap_moments& o = moments[best];
    // Kabsch of the moving patch's copies onto the placed patch's (already moved) ones:
    // H = sum (from - cf)(to - ct)^T, from the moments of the pair.
    const bool forward = placed[overlaps[best].first] != 0; // first is placed, second is new
    const int fixed = forward ? overlaps[best].first : overlaps[best].second;
    const int moving = forward ? overlaps[best].second : overlaps[best].first;
    const Eigen::Vector3d cf = (forward ? o.sb : o.sa) / o.count, ct = (forward ? o.sa : o.sb) / o.count;
    const Eigen::Matrix3d H = (forward ? Eigen::Matrix3d(o.Sab.transpose()) : o.Sab) - o.count * cf * ct.transpose();
    // The placed patch moves by (Rf, tf): fit onto Rf to + tf, i.e. H' = H Rf^T.
    const Rigid_motion& placed_motion = motions[fixed];
    Rigid_motion& motion = motions[moving];
    motion.rotation = closest_rotation_maximizing_trace(H * placed_motion.rotation.transpose());
    motion.translation = placed_motion.rotation * ct + placed_motion.translation - motion.rotation * cf;
    placed[moving] = 1;
  }
}

SHAPE_INTERPOLATION_INLINE std::vector<Overlap_moments>
start_registration(const std::vector<const Point_matrix*>& patches, const std::vector<Patch_overlap>& overlaps,
                   bool spanning_tree_start, std::vector<Rigid_motion>& motions)
{
  motions.assign(patches.size(), Rigid_motion());
  if(patches.size() < 2)
    return {};
  std::vector<Overlap_moments> moments = overlap_moments(patches, overlaps);
  if(spanning_tree_start)
    spanning_tree_registration(overlaps, moments, motions);
  return moments;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REGISTRATION_IMPL_SEQUENTIAL_PROCRUSTES_IMPL_H
