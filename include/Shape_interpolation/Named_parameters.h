// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_NAMED_PARAMETERS_H
#define SHAPE_INTERPOLATION_NAMED_PARAMETERS_H

/// \file Named_parameters.h
/// Named parameters of Shape_interpolation, chainable with the CGAL ones it uses.
///
/// An out-of-tree library cannot add members to CGAL's `Named_function_parameters`, so
/// Shape_interpolation has a thin derived pack of its own. Start a chain with a function of
/// `Shape_interpolation::parameters` and chain members of the same names from there:
/// \code
/// namespace SIP = Shape_interpolation::parameters;
/// auto np = SIP::patches_per_node(8).random_seed(7).refinement_policy(
///   Shape_interpolation::Selectable_refinement(Shape_interpolation::Refinement_method::Wedge));
/// \endcode
/// Every function that takes named parameters also accepts plain CGAL packs such as
/// `CGAL::parameters::random_seed(7)`, for the CGAL parameters it reads.
///
/// | parameter | value | read by |
/// |-----------|-------|---------|
/// | `patches_per_node` | `int` >= 2 or `std::optional<int>` (default 6; 24 on refined meshes of >= 20,000 faces) | `Multiscale_interpolation` |
/// | `leaf_faces` | `int` >= 0 or `std::optional<int>` (default 0; 192 on refined meshes of >= 20,000 faces) | `Multiscale_interpolation` |
/// | `random_seed` | `unsigned int` (default 0) | `Multiscale_interpolation` |
/// | `vertex_point_map` | a vertex point map | `Multiscale_interpolation`, its `interpolate()` into a mesh, `interpolate()` |
/// | `registration_policy` | the registration policy, configured (its type: `Interpolation_policies`) | `Multiscale_interpolation` |
/// | `blending_policy` | the blending policy, configured | `Multiscale_interpolation` |
/// | `refinement_policy` | the refinement policy, configured: `Selectable_refinement(Refinement_method::Wedge)` | `Multiscale_interpolation` |
/// | `edge_length_scale` | a property map from edges to positive factors | `Multiscale_interpolation::interpolate()` into a mesh |
/// | `path_settings` | `Path_settings` (default `Path_settings()`) | `Interpolation_path` |
/// | `path_samples` | `std::size_t`, at least 2 | `Interpolation_path` |
/// | `path_polish_solves` | `int`, at least 0 | `Interpolation_path` |
/// | `independent_frames` | `bool` (default false) | `Multiscale_interpolation::interpolate_frames()` |
/// | `progress` | a callable `void(double)`, told the share of the work done | `Interpolation_path` |
///
/// The functions and members that take them are generated from one list; the documentation
/// of the functions that read them gives their meaning. A value of another type than the
/// table's fails to compile with one `static_assert` that names the parameter and its type.

#include <CGAL/Named_function_parameters.h>

namespace Shape_interpolation {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
#define SHAPE_INTERPOLATION_PARAMETER(NAME) enum NAME##_t { NAME };
#define SHAPE_INTERPOLATION_CGAL_PARAMETER(TAG, NAME)
#include <Shape_interpolation/internal/Named_parameter_list.h>
#undef SHAPE_INTERPOLATION_PARAMETER
#undef SHAPE_INTERPOLATION_CGAL_PARAMETER
} // namespace internal_np
/// \endcond
} // namespace Shape_interpolation

#include <Shape_interpolation/internal/Named_parameter_checks.h>

namespace Shape_interpolation {

/// A pack of named parameters (a `CGAL::Named_function_parameters`) whose members also
/// chain the Shape_interpolation parameters: every parameter of the table of
/// Named_parameters.h is a member function of the same name that returns this pack with
/// one more parameter.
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

  /// \cond SKIP_IN_MANUAL
#define SHAPE_INTERPOLATION_MEMBER(TAG, NAME)                                      \
  template <class K>                                                               \
  Named_function_parameters<K, internal_np::Checked_tag<TAG, K>, Self> NAME(const K& k) const \
  {                                                                                \
    return Named_function_parameters<K, internal_np::Checked_tag<TAG, K>, Self>(k, *this); \
  }
#define SHAPE_INTERPOLATION_PARAMETER(NAME) SHAPE_INTERPOLATION_MEMBER(internal_np::NAME##_t, NAME)
#define SHAPE_INTERPOLATION_CGAL_PARAMETER(TAG, NAME) SHAPE_INTERPOLATION_MEMBER(CGAL::internal_np::TAG, NAME)
#include <Shape_interpolation/internal/Named_parameter_list.h>
#undef SHAPE_INTERPOLATION_PARAMETER
#undef SHAPE_INTERPOLATION_CGAL_PARAMETER
#undef SHAPE_INTERPOLATION_MEMBER
  /// \endcond
};

/// Functions that start a chain of named parameters: one per parameter of the table of
/// Named_parameters.h, of the same name.
namespace parameters {

/// \cond SKIP_IN_MANUAL
#define SHAPE_INTERPOLATION_FUNCTION(TAG, NAME)                                    \
  template <class K>                                                               \
  Named_function_parameters<K, internal_np::Checked_tag<TAG, K> > NAME(const K& k) \
  {                                                                                \
    return Named_function_parameters<K, internal_np::Checked_tag<TAG, K> >(k);     \
  }
#define SHAPE_INTERPOLATION_PARAMETER(NAME) SHAPE_INTERPOLATION_FUNCTION(internal_np::NAME##_t, NAME)
#define SHAPE_INTERPOLATION_CGAL_PARAMETER(TAG, NAME) SHAPE_INTERPOLATION_FUNCTION(CGAL::internal_np::TAG, NAME)
#include <Shape_interpolation/internal/Named_parameter_list.h>
#undef SHAPE_INTERPOLATION_PARAMETER
#undef SHAPE_INTERPOLATION_CGAL_PARAMETER
#undef SHAPE_INTERPOLATION_FUNCTION
/// \endcond

/// The empty pack: every parameter at its default.
inline CGAL::parameters::Default_named_parameters default_values()
{
  return CGAL::parameters::default_values();
}

} // namespace parameters
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_NAMED_PARAMETERS_H
