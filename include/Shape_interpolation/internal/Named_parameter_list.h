// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors
//
// The one list of the named parameters of Shape_interpolation (no include guard: included
// with different definitions of the two macros). SHAPE_INTERPOLATION_PARAMETER(name): a
// parameter of this library, tag `internal_np::name_t`. SHAPE_INTERPOLATION_CGAL_PARAMETER(
// tag, name): a CGAL parameter that the library reads, tag `CGAL::internal_np::tag`.

SHAPE_INTERPOLATION_PARAMETER(patches_per_node)
SHAPE_INTERPOLATION_PARAMETER(leaf_faces)
SHAPE_INTERPOLATION_PARAMETER(registration_policy)
SHAPE_INTERPOLATION_PARAMETER(blending_policy)
SHAPE_INTERPOLATION_PARAMETER(refinement_policy)
SHAPE_INTERPOLATION_PARAMETER(edge_length_scale)
SHAPE_INTERPOLATION_PARAMETER(path_settings)
SHAPE_INTERPOLATION_PARAMETER(path_samples)
SHAPE_INTERPOLATION_PARAMETER(path_polish_solves)
SHAPE_INTERPOLATION_PARAMETER(independent_frames)
SHAPE_INTERPOLATION_PARAMETER(progress)
SHAPE_INTERPOLATION_CGAL_PARAMETER(random_seed_t, random_seed)
SHAPE_INTERPOLATION_CGAL_PARAMETER(vertex_point_t, vertex_point_map)
