// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_LEAF_CONSTRUCTION_IMPL_H
#define SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_LEAF_CONSTRUCTION_IMPL_H

// The definitions of Hierarchy/internal/Leaf_construction.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Hierarchy/internal/Leaf_construction.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE Leaf_plan
make_leaf_plan(const Triangle_connectivity& c, const Patch_node& node, int node_index)
{
  const std::vector<int>& faces = node.faces;
  auto local = [&](int v) { return local_index(node.vertices, v); };
  Leaf_plan plan;
  plan.node = node_index;
  const std::array<int, 3>& f0 = c.face(faces.front());
  plan.first = {local(f0[0]), local(f0[1]), local(f0[2])};
  plan.first_edges = {c.face_edge(faces.front(), 0), c.face_edge(faces.front(), 1), c.face_edge(faces.front(), 2)};
  std::vector<char> visited(faces.size(), 0), placed(node.vertices.size(), 0);
  for(int v : plan.first)
    placed[v] = 1;
  visited[0] = 1;
  std::vector<int> queue(1, faces.front());
  for(std::size_t q = 0; q < queue.size(); ++q)
  {
    const int f = queue[q];
    const std::array<int, 3>& fv = c.face(f);
    for(int k = 0; k < 3; ++k)
    {
      const int g = c.face_neighbor(f, k);
      if(g == -1)
        continue;
      const int slot = local_index(faces, g);
      if(slot == static_cast<int>(faces.size()) || faces[slot] != g || visited[slot])
        continue;
      visited[slot] = 1;
      queue.push_back(g);
      const int a = fv[k], b = fv[(k + 1) % 3];
      const std::array<int, 3>& gv = c.face(g);
      int s = 0; // side of g holding halfedge b->a
      while(gv[s] != b)
        ++s;
      const int d = gv[(s + 2) % 3];
      if(placed[local(d)])
        continue; // a fan closes here: blending smooths the gap
      placed[local(d)] = 1;
      Leaf_plan::Step step;
      step.a = local(a);
      step.b = local(b);
      step.c = local(fv[(k + 2) % 3]);
      step.d = local(d);
      step.edges = {c.face_edge(g, s), c.face_edge(g, (s + 1) % 3), c.face_edge(g, (s + 2) % 3)};
      step.interior = c.interior_index(c.face_edge(f, k));
      plan.steps.push_back(step);
    }
  }
  return plan;
}

SHAPE_INTERPOLATION_INLINE void build_leaf(const Leaf_plan& plan, const Intrinsic_targets& targets, Point_matrix& x)
{
  const std::vector<double>& l = targets.edge_lengths;
  // Every vertex of a leaf is placed once: by the first face or by one step.
  x.setZero(static_cast<Eigen::Index>(plan.steps.size() + 3), 3);
  const std::array<double, 3> t0 =
    Intrinsic_coordinates::repaired_triangle({l[plan.first_edges[0]], l[plan.first_edges[1]], l[plan.first_edges[2]]});
  const double ab = t0[0], bc = t0[1], ca = t0[2];
  const double cx = ab > 0 ? (ab * ab + ca * ca - bc * bc) / (2 * ab) : 0.;
  x.row(plan.first[1]) << ab, 0, 0;
  x.row(plan.first[2]) << cx, std::sqrt((std::max)(0., ca * ca - cx * cx)), 0;
  for(const Leaf_plan::Step& s : plan.steps)
  {
    const std::array<double, 3> t =
      Intrinsic_coordinates::repaired_triangle({l[s.edges[0]], l[s.edges[1]], l[s.edges[2]]});
    const double ad = t[1], bd = t[2];
    const Eigen::Vector3d a = x.row(s.a).transpose(), b = x.row(s.b).transpose(), c = x.row(s.c).transpose();
    const double len = (b - a).norm();
    // Degenerate placed geometry (zero-length edge, needle face) gets an arbitrary but
    // finite frame instead of a division by zero.
    const Eigen::Vector3d e = len > 0 ? Eigen::Vector3d((b - a) / len) : Eigen::Vector3d::UnitX();
    Eigen::Vector3d u = (c - a) - (c - a).dot(e) * e;
    const double un = u.norm();
    u = un > 0 ? Eigen::Vector3d(u / un) : Eigen::Vector3d(e.unitOrthogonal());
    const Eigen::Vector3d n = e.cross(u);
    const double theta = targets.dihedral_angles[s.interior];
    const double along = len > 0 ? (ad * ad - bd * bd + len * len) / (2 * len) : 0.;
    const double height = std::sqrt((std::max)(0., ad * ad - along * along));
    x.row(s.d) = (a + along * e + height * (-std::cos(theta) * u - std::sin(theta) * n)).transpose();
  }
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_LEAF_CONSTRUCTION_IMPL_H
