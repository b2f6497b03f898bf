// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REGISTRATION_PATCH_OVERLAP_H
#define SHAPE_INTERPOLATION_REGISTRATION_PATCH_OVERLAP_H

/// \file Patch_overlap.h
/// The correspondences a registration policy aligns: the vertices two children of a node
/// share.

#include <array>
#include <vector>

namespace Shape_interpolation {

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

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REGISTRATION_PATCH_OVERLAP_H
