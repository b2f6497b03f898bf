// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_IMPL_ALTERNATING_PROCRUSTES_IMPL_H
#define SHAPE_INTERPOLATION_REGISTRATION_IMPL_ALTERNATING_PROCRUSTES_IMPL_H

// The definitions of Registration/Alternating_procrustes.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Registration/Alternating_procrustes.h>

#include <algorithm>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE void
Alternating_procrustes_registration::operator()(const std::vector<const Point_matrix*>& patches,
                                                const std::vector<Patch_overlap>& overlaps,
                                                std::vector<Rigid_motion>& motions) const
{
  const int m = static_cast<int>(patches.size());
  const std::vector<internal::Overlap_moments> moments = internal::start_registration(patches, overlaps, true, motions);
  for(int sweep = 0; sweep < m_sweeps; ++sweep)
  {
    double change = 0;
    for(int i = 1; i < m; ++i)
    {
      // Moments of patch i's shared vertices p and their partners' current positions q.
      Eigen::Matrix3d Spq = Eigen::Matrix3d::Zero(); // sum p q^T
      Eigen::Vector3d sp = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
      double count = 0;
      for(std::size_t k = 0; k < overlaps.size(); ++k)
      {
        const internal::Overlap_moments& o = moments[k];
        const bool first = overlaps[k].first == i;
        if(!first && overlaps[k].second != i)
          continue;
        const Rigid_motion& partner = motions[first ? overlaps[k].second : overlaps[k].first];
        const Eigen::Matrix3d Sp_partner = first ? o.Sab : Eigen::Matrix3d(o.Sab.transpose()); // sum p r^T
        const Eigen::Vector3d& p_sum = first ? o.sa : o.sb;
        const Eigen::Vector3d& r_sum = first ? o.sb : o.sa;
        // q = R r + t: sum p q^T = (sum p r^T) R^T + (sum p) t^T.
        Spq += Sp_partner * partner.rotation.transpose() + p_sum * partner.translation.transpose();
        sp += p_sum;
        sq += partner.rotation * r_sum + o.count * partner.translation;
        count += o.count;
      }
      const Eigen::Vector3d cp = sp / count, cq = sq / count;
      Rigid_motion fit;
      fit.rotation = closest_rotation_maximizing_trace(Spq - count * cp * cq.transpose());
      fit.translation = cq - fit.rotation * cp;
      const double scale = (std::max)(1.0, cq.norm());
      change = (std::max)({change, (fit.rotation - motions[i].rotation).cwiseAbs().maxCoeff(),
                           (fit.translation - motions[i].translation).cwiseAbs().maxCoeff() / scale});
      motions[i] = fit;
    }
    if(change <= convergence_tolerance)
      break;
  }
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REGISTRATION_IMPL_ALTERNATING_PROCRUSTES_IMPL_H
