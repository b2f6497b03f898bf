// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_NODE_CORRESPONDENCES_H
#define SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_NODE_CORRESPONDENCES_H

// What an inner node of the hierarchy gives its policies, made once from the connectivity:
// the overlaps of its children (the registration's correspondences, paper section 3.1) and
// the occurrences of its edges in the children (the blending's stencil, section 3.2).

#include <Shape_interpolation/Blending/Blending_stencil.h>
#include <Shape_interpolation/Hierarchy/Patch_hierarchy.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Registration/Patch_overlap.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <vector>

namespace Shape_interpolation {
namespace internal {

/// The correspondences of one inner node.
struct Node_correspondences
{
  std::vector<Patch_overlap> overlaps;
  Blending_stencil stencil;
};

/// The correspondences of inner node `node` of the hierarchy `nodes` of `c`.
Node_correspondences make_node_correspondences(const Triangle_connectivity& c,
                                               const std::vector<Patch_node>& nodes, const Patch_node& node);

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Hierarchy/internal/Node_correspondences_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_NODE_CORRESPONDENCES_H
