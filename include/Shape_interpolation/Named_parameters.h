// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_NAMED_PARAMETERS_H
#define SHAPE_INTERPOLATION_NAMED_PARAMETERS_H

/// \file Named_parameters.h
/// Named parameters of Shape_interpolation, chainable with the CGAL ones it uses.
///
/// An out-of-tree library cannot add members to CGAL's `Named_function_parameters`, so
/// Shape_interpolation has a thin derived pack of its own. Start a chain with a function of
/// `Shape_interpolation::parameters` and chain members from there:
/// \code
/// namespace SIP = Shape_interpolation::parameters;
/// auto np = SIP::patches_per_node(8).registration_sweeps(2).random_seed(7);
/// \endcode
/// Every function that takes named parameters also accepts plain CGAL packs such as
/// `CGAL::parameters::random_seed(7)`, for the CGAL parameters it reads.

#include <CGAL/Named_function_parameters.h>

namespace Shape_interpolation {

/// How the multi-registration of a node's children is started.
enum class Registration_start
{
  /// Pairwise Kabsch alignments along a maximum-overlap spanning tree of the children,
  /// then Williams-Bennamoun sweeps (default; exact reproduction of the input poses).
  Spanning_tree,
  /// All rotations start as the identity, as in the paper (needs many more sweeps).
  Identity
};

namespace internal_np {
enum patches_per_node_t { patches_per_node };
enum leaf_faces_t { leaf_faces };
enum registration_sweeps_t { registration_sweeps };
enum registration_start_t { registration_start };
enum refinement_t { refinement };
enum refinement_iterations_t { refinement_iterations };
enum registration_policy_t { registration_policy };
enum blending_policy_t { blending_policy };
enum edge_length_scale_t { edge_length_scale };
enum path_samples_t { path_samples };
enum path_polish_solves_t { path_polish_solves };
enum independent_frames_t { independent_frames };
} // namespace internal_np

/// A pack of named parameters (a `CGAL::Named_function_parameters`) whose members also
/// chain the Shape_interpolation parameters.
template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// The CGAL pack this one is.
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_pack;
  /// This pack.
  typedef Named_function_parameters<T, Tag, Base> Self;

  /// A pack of one parameter.
  Named_function_parameters(const T& v) : Cgal_pack(v) {}
  /// The parameter `v` chained before the pack `b`.
  Named_function_parameters(const T& v, const Base& b) : Cgal_pack(v, b) {}

  // Each member returns this pack with one more parameter, of the same name and meaning
  // as the function of `Shape_interpolation::parameters` that starts a chain.

#define SHAPE_INTERPOLATION_NP_MEMBER(TAG, NAME)                                   \
  template <class K>                                                               \
  Named_function_parameters<K, TAG, Self> NAME(const K& k) const                   \
  {                                                                                \
    return Named_function_parameters<K, TAG, Self>(k, *this);                      \
  }
  /// This pack and `patches_per_node`: see `parameters::patches_per_node()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::patches_per_node_t, patches_per_node)
  /// This pack and `leaf_faces`: see `parameters::leaf_faces()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::leaf_faces_t, leaf_faces)
  /// This pack and `registration_sweeps`: see `parameters::registration_sweeps()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::registration_sweeps_t, registration_sweeps)
  /// This pack and `registration_start`: see `parameters::registration_start()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::registration_start_t, registration_start)
  /// This pack and `refinement`: see `parameters::refinement()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::refinement_t, refinement)
  /// This pack and `refinement_iterations`: see `parameters::refinement_iterations()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::refinement_iterations_t, refinement_iterations)
  /// This pack and `registration_policy`: see `parameters::registration_policy()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::registration_policy_t, registration_policy)
  /// This pack and `blending_policy`: see `parameters::blending_policy()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::blending_policy_t, blending_policy)
  /// This pack and `edge_length_scale`: see `parameters::edge_length_scale()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::edge_length_scale_t, edge_length_scale)
  /// This pack and `path_samples`: see `parameters::path_samples()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::path_samples_t, path_samples)
  /// This pack and `path_polish_solves`: see `parameters::path_polish_solves()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::path_polish_solves_t, path_polish_solves)
  /// This pack and `independent_frames`: see `parameters::independent_frames()`.
  SHAPE_INTERPOLATION_NP_MEMBER(internal_np::independent_frames_t, independent_frames)
  /// This pack and `random_seed`: see `parameters::random_seed()`.
  SHAPE_INTERPOLATION_NP_MEMBER(CGAL::internal_np::random_seed_t, random_seed)
  /// This pack and `vertex_point_map`: see `parameters::vertex_point_map()`.
  SHAPE_INTERPOLATION_NP_MEMBER(CGAL::internal_np::vertex_point_t, vertex_point_map)
#undef SHAPE_INTERPOLATION_NP_MEMBER
};

/// Functions that start a chain of named parameters.
namespace parameters {

#define SHAPE_INTERPOLATION_NP_FUNCTION(TAG, NAME)                                 \
  template <class K>                                                               \
  Named_function_parameters<K, TAG> NAME(const K& k)                               \
  {                                                                                \
    return Named_function_parameters<K, TAG>(k);                                   \
  }
/// Number of seed patches a node is split into (`int`, default 6, at least 2).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::patches_per_node_t, patches_per_node)
/// Patches of fewer faces than this (or than `patches_per_node`) are leaves (`int`, default 0).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::leaf_faces_t, leaf_faces)
/// Sweeps per registration (`int`, default 4, at least 0; Williams-Bennamoun and alternating Procrustes).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::registration_sweeps_t, registration_sweeps)
/// Start of the registration (`Registration_start`, default `Spanning_tree`).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::registration_start_t, registration_start)
/// Refinement after the hierarchy (`Refinement_method`, default `Wedge_then_gauss_newton`; default
/// refinement policy only).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::refinement_t, refinement)
/// Iterations of the refinement (`int`, at least 0; default: the method's own default).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::refinement_iterations_t, refinement_iterations)
/// A configured registration policy object (default: built from `registration_sweeps` and
/// `registration_start`, or default-constructed).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::registration_policy_t, registration_policy)
/// A configured blending policy object (default: default-constructed).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::blending_policy_t, blending_policy)
/// Per-edge factors multiplying the blended target lengths of a frame (constrained
/// interpolation, paper section 3.2 and figure 12): a readable property map from the output
/// mesh's `edge_descriptor` to a positive, finite `double` (default: no scaling; frame
/// functions only).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::edge_length_scale_t, edge_length_scale)
/// Number of evenly spaced samples of an `Interpolation_path` (`std::size_t`, at least 2,
/// default `Interpolation_path::default_samples`).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::path_samples_t, path_samples)
/// Levenberg-Marquardt solves polishing every sample of an `Interpolation_path` (`int`, at
/// least 0, default `Interpolation_path::default_polish_solves`).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::path_polish_solves_t, path_polish_solves)
/// Whether `Multiscale_interpolation::interpolate_frames()` solves every frame on its own
/// instead of taking the frames from one coherent path through them (`bool`, default false).
SHAPE_INTERPOLATION_NP_FUNCTION(internal_np::independent_frames_t, independent_frames)
/// Seed of the random seed faces of the hierarchy (`unsigned int`, default 0).
SHAPE_INTERPOLATION_NP_FUNCTION(CGAL::internal_np::random_seed_t, random_seed)
/// Vertex point map of the meshes (default `get(CGAL::vertex_point, mesh)`).
SHAPE_INTERPOLATION_NP_FUNCTION(CGAL::internal_np::vertex_point_t, vertex_point_map)
#undef SHAPE_INTERPOLATION_NP_FUNCTION

/// The empty pack: every parameter at its default.
inline CGAL::parameters::Default_named_parameters default_values()
{
  return CGAL::parameters::default_values();
}

} // namespace parameters
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_NAMED_PARAMETERS_H
