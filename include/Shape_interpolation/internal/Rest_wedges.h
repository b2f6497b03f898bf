// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERNAL_REST_WEDGES_H
#define SHAPE_INTERPOLATION_INTERNAL_REST_WEDGES_H

#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/Triangle_connectivity.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>

namespace Shape_interpolation {
namespace internal {

/// The rest shape of one element in its local frame: vertex 0 at the origin, vertex 1 at
/// (s, 0, 0), vertex 2 at (x1, y1, 0) and, for a wedge, vertex 3 at (x2, y2c, y2s).
struct Rest_element_shape
{
  double s = 0, x1 = 0, y1 = 0, x2 = 0, y2c = 0, y2s = 0;
};

/// Apex (x, y >= 0) of the triangle with base from (0, 0) to (s, 0) and the distances
/// `a` to the base's start and `b` to its end; the lengths are assumed to form a triangle.
/// y is twice the area over s, the area from Kahan's cancellation-free form of Heron's formula.
inline void triangle_apex(double s, double a, double b, double& x, double& y)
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

/// Rest shape of the wedge (i, j, k1, k2) with target lengths `l` = (|ij|, |ik1|, |jk1|,
/// |ik2|, |jk2|) and signed dihedral angle `angle` at edge ij (see `signed_dihedral_angle()`).
/// The two triangles are repaired with `Intrinsic_coordinates::repaired_triangle()`; when a
/// repair shortens the shared edge, both triangles are repaired again with the shorter
/// shared length until they agree on it, so the wedge stays consistent.
inline Rest_element_shape wedge_rest_shape(const std::array<double, 5>& l, double angle)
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

/// Rest shape of the triangle (a, b, c) with target lengths `l` = (|ab|, |ac|, |bc|),
/// repaired with `Intrinsic_coordinates::repaired_triangle()`.
inline Rest_element_shape triangle_rest_shape(const std::array<double, 3>& l)
{
  const std::array<double, 3> t = Intrinsic_coordinates::repaired_triangle(l);
  Rest_element_shape r;
  r.s = t[0];
  triangle_apex(t[0], t[1], t[2], r.x1, r.y1);
  return r;
}

/// Local vertex pairs (from, to) of the element edges: the first three are a triangle's,
/// all five a wedge's.
constexpr int element_edge_ends[5][2] = {{0, 1}, {0, 2}, {1, 2}, {0, 3}, {1, 3}};

/// The rest edge vectors (to - from) of an element, in the order of `element_edge_ends`.
inline void rest_edge_vectors(const Rest_element_shape& r, Eigen::Vector3d d[5])
{
  d[0] = Eigen::Vector3d(r.s, 0, 0);
  d[1] = Eigen::Vector3d(r.x1, r.y1, 0);
  d[2] = Eigen::Vector3d(r.x1 - r.s, r.y1, 0);
  d[3] = Eigen::Vector3d(r.x2, r.y2c, r.y2s);
  d[4] = Eigen::Vector3d(r.x2 - r.s, r.y2c, r.y2s);
}

/// One element: a wedge (4 vertices, 5 edges, `angle` its interior-edge index) or a
/// border triangle (3 vertices, 3 edges, `angle` -1).
struct Refinement_element
{
  std::array<int, 4> vertices;
  std::array<int, 5> edges; // edge ids of `element_edge_ends`
  int angle;
  int number_of_edges() const { return angle >= 0 ? 5 : 3; }
};

/// The edge of face `f` joining vertices `a` and `b`.
inline int face_edge_between(const Triangle_connectivity& c, int f, int a, int b)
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

#endif // SHAPE_INTERPOLATION_INTERNAL_REST_WEDGES_H
