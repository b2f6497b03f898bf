// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MESH_POINT_MATRIX_H
#define SHAPE_INTERPOLATION_MESH_POINT_MATRIX_H

/// \file Point_matrix.h
/// Vertex positions, `Point_matrix`: the type every stage of the pipeline hands on.

#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>

#include <vector>

namespace Shape_interpolation {

/// Vertex positions of one pose, one row per vertex.
typedef Eigen::Matrix<double, Eigen::Dynamic, 3> Point_matrix;

namespace internal {

/// The weighted sum of `points` (one matrix per pose, all of the same size).
Point_matrix weighted_sum(const std::vector<Point_matrix>& points, const std::vector<double>& weights);

} // namespace internal
} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Mesh/impl/Point_matrix_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_MESH_POINT_MATRIX_H
