// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_BLENDING_LENGTH_PRESERVING_H
#define SHAPE_INTERPOLATION_BLENDING_LENGTH_PRESERVING_H

/// \file Length_preserving.h
/// %Blending policy of equation (3) of the paper: child edge directions at the blended target
/// lengths.

#include <Shape_interpolation/Blending/internal/Edge_blending_system.h>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationBlending
/// %Blending policy (the paper's equation 3, the default): the node's vertices solve, in
/// least squares, v_i - v_j = s_ij (x_i^k - x_j^k) / |x_i^k - x_j^k| for every node edge
/// (i, j) and every registered child k holding it, where s_ij is the blended target length;
/// one vertex is pinned. The normal matrix depends on connectivity only: `prepare()`
/// factors it once (`Node_system`), `blend()` only back-substitutes. A model of `Blending`.
/// \tparam SolverTraits a model of `SparseLinearAlgebraWithFactorTraits_d`.
template <class SolverTraits>
class Length_preserving_blending : public internal::Edge_vector_blending<SolverTraits, true>
{
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_BLENDING_LENGTH_PRESERVING_H
