// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REST_WEDGES_IMPL_H
#define SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REST_WEDGES_IMPL_H

// The definitions of Refinement/internal/Rest_wedges.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Refinement/internal/Rest_wedges.h>

#include <algorithm>
#include <cmath>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE void triangle_apex(double s, double a, double b, double& x, double& y)
{
  if(!(s > 0))
  {
    x = 0;
    y = 0;
    return;
  }
  x = 0.5 * (s + (a - b) * (a + b) / s);
  std::array<double, 3> l{s, a, b};
  std::sort(l.begin(), l.end(), [](double u, double v) { return u > v; });
  const double p = (l[0] + (l[1] + l[2])) * (l[2] - (l[0] - l[1])) * (l[2] + (l[0] - l[1])) * (l[0] + (l[1] - l[2]));
  y = 0.5 * std::sqrt((std::max)(0., p)) / s;
}

SHAPE_INTERPOLATION_INLINE Rest_element_shape wedge_rest_shape(const std::array<double, 5>& l, double angle)
{
  // A repair only shortens, and at most a few passes shorten the shared edge.
  double s = l[0];
  std::array<double, 3> t1, t2;
  for(;;)
  {
    t1 = Intrinsic_coordinates::repaired_triangle({s, l[1], l[2]});
    t2 = Intrinsic_coordinates::repaired_triangle({s, l[3], l[4]});
    const double shared = (std::min)(t1[0], t2[0]);
    if(!(shared < s))
      break;
    s = shared;
  }
  Rest_element_shape r;
  r.s = s;
  triangle_apex(s, t1[1], t1[2], r.x1, r.y1);
  double y2;
  triangle_apex(s, t2[1], t2[2], r.x2, y2);
  // Flat (angle 0): k2 opposite k1 across ij; a positive angle turns k2 about ij towards -z.
  r.y2c = -y2 * std::cos(angle);
  r.y2s = -y2 * std::sin(angle);
  return r;
}

SHAPE_INTERPOLATION_INLINE Rest_element_shape triangle_rest_shape(const std::array<double, 3>& l)
{
  const std::array<double, 3> t = Intrinsic_coordinates::repaired_triangle(l);
  Rest_element_shape r;
  r.s = t[0];
  triangle_apex(t[0], t[1], t[2], r.x1, r.y1);
  return r;
}

SHAPE_INTERPOLATION_INLINE void rest_edge_vectors(const Rest_element_shape& r, Eigen::Vector3d d[5])
{
  d[0] = Eigen::Vector3d(r.s, 0, 0);
  d[1] = Eigen::Vector3d(r.x1, r.y1, 0);
  d[2] = Eigen::Vector3d(r.x1 - r.s, r.y1, 0);
  d[3] = Eigen::Vector3d(r.x2, r.y2c, r.y2s);
  d[4] = Eigen::Vector3d(r.x2 - r.s, r.y2c, r.y2s);
}

SHAPE_INTERPOLATION_INLINE int face_edge_between(const Triangle_connectivity& c, int f, int a, int b)
{
  for(int k = 0; k < 3; ++k)
  {
    const int u = c.face(f)[k], v = c.face(f)[(k + 1) % 3];
    if((u == a && v == b) || (u == b && v == a))
      return c.face_edge(f, k);
  }
  return -1; // unreachable for vertices of f
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REST_WEDGES_IMPL_H
