// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_LEAF_CONSTRUCTION_H
#define SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_LEAF_CONSTRUCTION_H

// The leaves of the hierarchy built from the blended intrinsic coordinates (paper
// section 3.3): a plan made once per leaf from the connectivity, and per frame the leaf's
// coordinates laid out by that plan.

#include <Shape_interpolation/Hierarchy/Patch_hierarchy.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <array>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// Greedy construction of one leaf: the first triangle from its three lengths, every next
/// one across an edge of a placed triangle from its two other lengths and the dihedral angle
/// at that edge, breadth first. Vertex indices are node-local.
struct Leaf_plan
{
  struct Step
  {
    int a, b, c, d;           // halfedge a->b of a placed face (a, b, c); d is new
    std::array<int, 3> edges; // global edges ab, ad, db of the new face
    int interior;             // interior index of edge ab (its dihedral angle)
  };
  int node = -1;                  // the leaf's node in the hierarchy
  std::array<int, 3> first;       // vertices of the first face
  std::array<int, 3> first_edges; // its global edges ab, bc, ca
  std::vector<Step> steps;
};

/// The plan of leaf `node` (of index `node_index` in the hierarchy) of `c`.
Leaf_plan make_leaf_plan(const Triangle_connectivity& c, const Patch_node& node, int node_index);

/// The coordinates `x` of a leaf (one row per leaf vertex) from the blended `targets`.
void build_leaf(const Leaf_plan& plan, const Intrinsic_targets& targets, Point_matrix& x);

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Hierarchy/internal/Leaf_construction_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_LEAF_CONSTRUCTION_H
