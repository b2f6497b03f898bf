// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_INTERNAL_OVERLAP_MOMENTS_IMPL_H
#define SHAPE_INTERPOLATION_REGISTRATION_INTERNAL_OVERLAP_MOMENTS_IMPL_H

// The definitions of Registration/internal/Overlap_moments.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Registration/internal/Overlap_moments.h>

#include <array>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE Overlap_moments::Overlap_moments(const Point_matrix& a, const Point_matrix& b,
                                                            const Patch_overlap& o)
{
  // Plain scalar sums: the distinct entries of Saa and Sbb, all of Sab, sa and sb.
  double m[27] = {0};
  for(const std::array<int, 2>& p : o.vertex_pairs)
  {
    const double ax = a(p[0], 0), ay = a(p[0], 1), az = a(p[0], 2);
    const double bx = b(p[1], 0), by = b(p[1], 1), bz = b(p[1], 2);
    m[0] += ax * ax, m[1] += ax * ay, m[2] += ax * az, m[3] += ay * ay, m[4] += ay * az, m[5] += az * az;
    m[6] += bx * bx, m[7] += bx * by, m[8] += bx * bz, m[9] += by * by, m[10] += by * bz, m[11] += bz * bz;
    m[12] += ax * bx, m[13] += ax * by, m[14] += ax * bz;
    m[15] += ay * bx, m[16] += ay * by, m[17] += ay * bz;
    m[18] += az * bx, m[19] += az * by, m[20] += az * bz;
    m[21] += ax, m[22] += ay, m[23] += az, m[24] += bx, m[25] += by, m[26] += bz;
  }
  Saa << m[0], m[1], m[2], m[1], m[3], m[4], m[2], m[4], m[5];
  Sbb << m[6], m[7], m[8], m[7], m[9], m[10], m[8], m[10], m[11];
  Sab << m[12], m[13], m[14], m[15], m[16], m[17], m[18], m[19], m[20];
  sa << m[21], m[22], m[23];
  sb << m[24], m[25], m[26];
  count = static_cast<double>(o.vertex_pairs.size());
}

SHAPE_INTERPOLATION_INLINE std::vector<Overlap_moments> overlap_moments(const std::vector<const Point_matrix*>& patches,
                                                                        const std::vector<Patch_overlap>& overlaps)
{
  std::vector<Overlap_moments> moments(overlaps.size());
  for(std::size_t o = 0; o < overlaps.size(); ++o)
    moments[o] = Overlap_moments(*patches[overlaps[o].first], *patches[overlaps[o].second], overlaps[o]);
  return moments;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REGISTRATION_INTERNAL_OVERLAP_MOMENTS_IMPL_H
