// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Documentation only: this header is never included.

/// \ingroup PkgShapeInterpolationConcepts
/// \cgalConcept
///
/// A blending policy merges the registered children of an inner node into one set of node
/// coordinates (paper section 3.2). At preprocessing `Multiscale_interpolation` calls
/// `prepare()` once per inner node with the node's connectivity (its `Blending_stencil`:
/// node vertices, where each child vertex lies in the node, and every occurrence of a node
/// edge in a child) and keeps what it returns; per frame it calls `blend()`.
///
/// A policy is chosen by its type in `Interpolation_policies` (it names its sparse solver,
/// e.g. `Length_preserving_blending<Cholmod_solver_traits>`) and configured by passing the
/// configured object with the named parameter `blending_policy`.
///
/// Requirements: copy-constructible; default-constructible unless an object is passed with
/// the named parameter `blending_policy`; `blend()` is `const` and safe to call from several
/// threads at once with the same `Node_system`.
///
/// \cgalHasModel `Shape_interpolation::Length_preserving_blending<SolverTraits>` (eq. 3, default)
/// \cgalHasModel `Shape_interpolation::Edge_least_squares_blending<SolverTraits>` (eq. 1)
/// \cgalHasModel `Shape_interpolation::Vertex_averaging_blending` (section 3.2's first attempt)
class Blending
{
public:
  /// What is built once per node: typically a factored sparse system whose matrix depends on
  /// the connectivity only. Move-constructible.
  class Node_system;

  /// Builds (and factors) what the node needs.
  Node_system prepare(const Shape_interpolation::Blending_stencil& stencil) const;

  /// Writes the node's coordinates into `out`, one row per node vertex
  /// (`stencil.number_of_vertices` rows, any frame).
  /// \param system what `prepare()` returned for this node.
  /// \param stencil the node's connectivity, the one given to `prepare()`.
  /// \param patches the children's coordinates, as given to the registration.
  /// \param motions the registration's rigid motion of every child.
  /// \param target_lengths the blended length of every edge of the mesh, by global edge
  ///        index (`Blending_row::edge`).
  /// \param out output: the node's coordinates, one row per node vertex.
  void blend(const Node_system& system, const Shape_interpolation::Blending_stencil& stencil,
             const std::vector<const Shape_interpolation::Point_matrix*>& patches,
             const std::vector<Shape_interpolation::Rigid_motion>& motions,
             const std::vector<double>& target_lengths, Shape_interpolation::Point_matrix& out) const;
};
