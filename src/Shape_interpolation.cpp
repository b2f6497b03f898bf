// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

// The compiled library Shape_interpolation::Compiled: the non-template functions of the
// headers and the pipeline of the default policies, compiled once. Its users get
// SHAPE_INTERPOLATION_COMPILED_LIBRARY, so their translation units only declare them
// (internal/Compiled_definitions.h). Every header that has an internal/*_impl.h file is
// included here (the test compiled_library_sources checks it).

#define SHAPE_INTERPOLATION_BUILDING_LIBRARY

#include <Shape_interpolation/Blending/Vertex_averaging.h>
#include <Shape_interpolation/Blending/internal/Edge_blending_system.h>
#include <Shape_interpolation/Hierarchy/Patch_hierarchy.h>
#include <Shape_interpolation/Hierarchy/internal/Leaf_construction.h>
#include <Shape_interpolation/Hierarchy/internal/Node_correspondences.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Intrinsic/Pose_weights.h>
#include <Shape_interpolation/Intrinsic/internal/Intrinsic_energy_derivatives.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Mesh/internal/Power_of_two_scaling.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Refinement/Gauss_newton.h>
#include <Shape_interpolation/Refinement/Localized_gauss_newton.h>
#include <Shape_interpolation/Refinement/Selectable_refinement.h>
#include <Shape_interpolation/Refinement/Wedge_local_global.h>
#include <Shape_interpolation/Refinement/internal/Rest_wedges.h>
#include <Shape_interpolation/Refinement/internal/Vertex_sweep.h>
#include <Shape_interpolation/Registration/Alternating_procrustes.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/Registration/Sequential_procrustes.h>
#include <Shape_interpolation/Registration/Williams_bennamoun.h>
#include <Shape_interpolation/Registration/internal/Overlap_moments.h>
#include <Shape_interpolation/Shape_space/Interpolation_path.h>
#include <Shape_interpolation/Shape_space/Key_frame_path.h>
#include <Shape_interpolation/Solvers/internal/Sparse_cholesky.h>

namespace Shape_interpolation {

template class SHAPE_INTERPOLATION_DEFAULT_PIPELINE;

} // namespace Shape_interpolation
