// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// Documentation only: this header is never included.

/// \ingroup PkgShapeInterpolationConcepts
/// \cgalConcept
///
/// A multi-registration policy finds, at one inner node of the patch hierarchy, one rigid
/// motion per child patch such that the moved children agree where they overlap (paper
/// section 3.1). `Multiscale_interpolation` calls it once per inner node and frame, bottom-up.
///
/// A policy is chosen by its type in `Interpolation_policies` and configured by passing the
/// configured object with the named parameter `registration_policy`.
///
/// Requirements: copy-constructible; default-constructible unless an object is passed with
/// the named parameter `registration_policy`; `operator()` is `const` and safe to call from
/// several threads at once.
///
/// \cgalHasModel `Shape_interpolation::Williams_bennamoun_registration` (default)
/// \cgalHasModel `Shape_interpolation::Sequential_procrustes_registration`
/// \cgalHasModel `Shape_interpolation::Alternating_procrustes_registration`
class MultiRegistration
{
public:
  /// Registers the m children of a node.
  ///
  /// \param patches `*patches[k]` holds the coordinates of child k in its own frame, one row
  ///        per child vertex (child-local indices, m >= 2).
  /// \param overlaps the correspondences: for each pair of children (`first` < `second`)
  ///        sharing vertices, the pairs (row in `first`, row in `second`) of every shared
  ///        vertex. They connect all children.
  /// \param motions output, resized to m: motion k moves child k into the node's frame.
  ///        Any common frame will do; the blending and the final rigid placement make the
  ///        result independent of it. Every rotation must be proper (det = +1) and every
  ///        entry finite.
  void operator()(const std::vector<const Shape_interpolation::Point_matrix*>& patches,
                  const std::vector<Shape_interpolation::Patch_overlap>& overlaps,
                  std::vector<Shape_interpolation::Rigid_motion>& motions) const;
};
