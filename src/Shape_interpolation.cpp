// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

// The compiled library Shape_interpolation::Compiled: the non-template functions of the
// headers and the pipeline of the default policies, compiled once. Its users get
// SHAPE_INTERPOLATION_COMPILED_LIBRARY, so their translation units only declare them
// (internal/Compiled_definitions.h). Every header that has an internal/*_impl.h file is
// included here (the test compiled_library_sources checks it).

#define SHAPE_INTERPOLATION_BUILDING_LIBRARY

#include <Shape_interpolation/Blending/Vertex_averaging.h>
#include <Shape_interpolation/Interpolation_path.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/Key_frame_path.h>
#include <Shape_interpolation/Metrics.h>
#include <Shape_interpolation/Multiscale_interpolation.h>
#include <Shape_interpolation/Patch_hierarchy.h>
#include <Shape_interpolation/Pipeline_types.h>
#include <Shape_interpolation/Refinement/Gauss_newton.h>
#include <Shape_interpolation/Refinement/Localized_gauss_newton.h>
#include <Shape_interpolation/Refinement/Selectable_refinement.h>
#include <Shape_interpolation/Refinement/Wedge_local_global.h>
#include <Shape_interpolation/Registration/Alternating_procrustes.h>
#include <Shape_interpolation/Registration/Sequential_procrustes.h>
#include <Shape_interpolation/Registration/Williams_bennamoun.h>
#include <Shape_interpolation/Rigid_motion.h>
#include <Shape_interpolation/Triangle_connectivity.h>
#include <Shape_interpolation/internal/Edge_blending_system.h>
#include <Shape_interpolation/internal/Intrinsic_energy_derivatives.h>
#include <Shape_interpolation/internal/Leaf_construction.h>
#include <Shape_interpolation/internal/Node_correspondences.h>
#include <Shape_interpolation/internal/Overlap_moments.h>
#include <Shape_interpolation/internal/Power_of_two_scaling.h>
#include <Shape_interpolation/internal/Rest_wedges.h>
#include <Shape_interpolation/internal/Sparse_cholesky.h>

namespace Shape_interpolation {

template class SHAPE_INTERPOLATION_DEFAULT_PIPELINE;

} // namespace Shape_interpolation
