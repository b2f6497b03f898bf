// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REST_WEDGES_H
#define SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REST_WEDGES_H

#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>

#include <array>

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
void triangle_apex(double s, double a, double b, double& x, double& y);

/// Rest shape of the wedge (i, j, k1, k2) with target lengths `l` = (|ij|, |ik1|, |jk1|,
/// |ik2|, |jk2|) and signed dihedral angle `angle` at edge ij (see `signed_dihedral_angle()`).
/// The two triangles are repaired with `Intrinsic_coordinates::repaired_triangle()`; when a
/// repair shortens the shared edge, both triangles are repaired again with the shorter
/// shared length until they agree on it, so the wedge stays consistent.
Rest_element_shape wedge_rest_shape(const std::array<double, 5>& l, double angle);

/// Rest shape of the triangle (a, b, c) with target lengths `l` = (|ab|, |ac|, |bc|),
/// repaired with `Intrinsic_coordinates::repaired_triangle()`.
Rest_element_shape triangle_rest_shape(const std::array<double, 3>& l);

/// Local vertex pairs (from, to) of the element edges: the first three are a triangle's,
/// all five a wedge's.
constexpr int element_edge_ends[5][2] = {{0, 1}, {0, 2}, {1, 2}, {0, 3}, {1, 3}};

/// The rest edge vectors (to - from) of an element, in the order of `element_edge_ends`.
void rest_edge_vectors(const Rest_element_shape& r, Eigen::Vector3d d[5]);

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
int face_edge_between(const Triangle_connectivity& c, int f, int a, int b);

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Refinement/internal/Rest_wedges_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REFINEMENT_INTERNAL_REST_WEDGES_H
