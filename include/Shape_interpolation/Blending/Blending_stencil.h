// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_BLENDING_BLENDING_STENCIL_H
#define SHAPE_INTERPOLATION_BLENDING_BLENDING_STENCIL_H

/// \file Blending_stencil.h
/// The node connectivity a blending policy solves on: every occurrence of every edge of a
/// node in its children.

#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationBlending
/// One occurrence of a node edge in a child patch: the node edge (i, j) (node-local vertex
/// indices) appears in child `patch` as (pi, pj) (child-local indices); `edge` is the
/// edge's global index, which selects its target length.
struct Blending_row
{
  ///@{
  /// The vertices of the node edge (node-local indices).
  int i, j;
  ///@}
  /// The child holding the edge (its index among the node's children).
  int patch;
  ///@{
  /// Vertices `i` and `j` in child `patch` (child-local indices).
  int pi, pj;
  ///@}
  /// The global index of the edge: the index of its target length in
  /// `Intrinsic_targets::edge_lengths`.
  int edge;
};

/// \ingroup PkgShapeInterpolationBlending
/// All edge occurrences of one node: what equations (1) and (3) of the paper constrain.
/// The matrix built from it depends on connectivity only.
struct Blending_stencil
{
  /// Number of vertices of the node (the rows of the blended coordinates).
  int number_of_vertices = 0;
  /// Node-local index of each child vertex: `to_node[k][pi]` for child k.
  std::vector<std::vector<int> > to_node;
  /// Every occurrence of every node edge in every child.
  std::vector<Blending_row> rows;
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_BLENDING_BLENDING_STENCIL_H
