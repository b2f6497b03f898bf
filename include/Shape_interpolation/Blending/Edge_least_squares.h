// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_BLENDING_EDGE_LEAST_SQUARES_H
#define SHAPE_INTERPOLATION_BLENDING_EDGE_LEAST_SQUARES_H

/// \file Edge_least_squares.h
/// %Blending policy of equation (1) of the paper: the registered child edge vectors in least
/// squares.

#include <Shape_interpolation/Blending/internal/Edge_blending_system.h>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationBlending
/// %Blending policy (the paper's equation 1): the node's vertices solve, in least squares,
/// v_i - v_j = R_k (x_i^k - x_j^k) for every node edge (i, j) and every registered child k
/// holding it; one vertex is pinned. Unlike eq. (3) it keeps the children's edge lengths,
/// so where the children disagree the least-squares average shortens edges (the paper's
/// reason for eq. 3). Same pre-factored matrix as `Length_preserving_blending`. A model of
/// `Blending`.
/// \tparam SolverTraits a model of `SparseLinearAlgebraWithFactorTraits_d`.
template <class SolverTraits>
class Edge_least_squares_blending : public internal::Edge_vector_blending<SolverTraits, false>
{
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_BLENDING_EDGE_LEAST_SQUARES_H
