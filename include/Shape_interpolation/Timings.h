// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_TIMINGS_H
#define SHAPE_INTERPOLATION_TIMINGS_H

/// \file Timings.h
/// The stage times that `Multiscale_interpolation` reports for preprocessing and frames.

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// Wall-clock times of preprocessing, in milliseconds (paper Table 1).
struct Preprocessing_timings
{
  double splitting_ms = 0;   ///< hierarchy, leaf plans, correspondences
  double factorizing_ms = 0; ///< factorization of every node's blending system and the refinement's
};

/// \ingroup PkgShapeInterpolationRef
/// Wall-clock times of one frame, in milliseconds (paper Table 1).
struct Frame_timings
{
  double targets_and_leaves_ms = 0; ///< blending lengths and angles into the targets, building the leaves
  double registration_ms = 0;       ///< multi-registration at every inner node
  double blending_ms = 0;           ///< least-squares blending at every inner node, final placement
  double refinement_ms = 0;         ///< start safeguard and refinement
  double total_ms = 0;              ///< the whole frame
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_TIMINGS_H
