// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_BLENDING_BLENDING_STENCIL_H
#define SHAPE_INTERPOLATION_BLENDING_BLENDING_STENCIL_H

/// \file Blending_stencil.h
/// The connectivity a blending policy sees at one node of the hierarchy.

#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationBlending
/// One occurrence of a node edge in a child patch: the node edge (i, j) (node-local vertex
/// indices) appears in child `patch` as (pi, pj) (child-local indices); `edge` is the
/// edge's global index, which selects its target length.
struct Blending_row
{
  int i, j;
  int patch;
  int pi, pj;
  int edge;
};

/// \ingroup PkgShapeInterpolationBlending
/// All edge occurrences of one node: what eq. (1) and eq. (3) of the paper constrain.
/// The matrix built from it depends on connectivity only.
struct Blending_stencil
{
  int number_of_vertices = 0;
  /// Node-local index of each child vertex: `to_node[k][pi]` for child k.
  std::vector<std::vector<int> > to_node;
  std::vector<Blending_row> rows;
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_BLENDING_BLENDING_STENCIL_H
