// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_PIPELINE_TYPES_H
#define SHAPE_INTERPOLATION_PIPELINE_TYPES_H

/// \file Pipeline_types.h
/// The types the stages of the pipeline hand to each other and to the policies: vertex
/// positions (`Point_matrix`), the correspondences that a registration policy aligns
/// (`Patch_overlap`) and the node connectivity that a blending policy solves on
/// (`Blending_stencil`). Every other header of the library builds on this one.

#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>

#include <array>
#include <string>
#include <vector>

namespace Shape_interpolation {

/// Vertex positions of one pose, one row per vertex.
typedef Eigen::Matrix<double, Eigen::Dynamic, 3> Point_matrix;

/// \ingroup PkgShapeInterpolationRegistration
/// The vertices two children of a node have in common, as pairs of child-local indices
/// (index in `first`'s vertex list, index in `second`'s vertex list).
struct Patch_overlap
{
  int first = 0;  ///< the first child (index among the node's children), smaller than `second`
  int second = 0; ///< the second child
  /// For every shared vertex: (index in `first`'s vertex list, index in `second`'s).
  std::vector<std::array<int, 2> > vertex_pairs;
};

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

namespace internal {

/// The largest magnitude of a pose weight: beyond it, blends of coordinates up to 1e50 and
/// of dihedral angles lose all their digits to cancellation (an extrapolation as far as
/// t = 1e6 along two poses, weights 1 - t and t, is inside).
constexpr double max_weight_magnitude = 1e7;

/// What is wrong with the pose weights `weights` (empty if nothing): every weight must be
/// finite and of magnitude at most `max_weight_magnitude`, and their sum 1 within 1e-9.
std::string weights_problem(const std::vector<double>& weights);

/// The weighted sum of `points` (one matrix per pose, all of the same size).
Point_matrix weighted_sum(const std::vector<Point_matrix>& points, const std::vector<double>& weights);

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/internal/Pipeline_types_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_PIPELINE_TYPES_H
