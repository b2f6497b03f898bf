// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_PIPELINE_INTERNAL_POLICY_FROM_PARAMETERS_H
#define SHAPE_INTERPOLATION_PIPELINE_INTERNAL_POLICY_FROM_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <type_traits>
#include <utility>

namespace Shape_interpolation {
namespace internal {

/// Whether `Policy` has `static Policy from_named_parameters(const NamedParameters&)`.
template <class Policy, class NamedParameters, class = void>
struct Has_from_named_parameters : std::false_type
{
};

template <class Policy, class NamedParameters>
struct Has_from_named_parameters<
  Policy, NamedParameters, std::void_t<decltype(Policy::from_named_parameters(std::declval<const NamedParameters&>()))> >
  : std::true_type
{
};

/// Whether none of the parameters `Tags` is in the pack `NamedParameters`.
template <class NamedParameters, class... Tags>
constexpr bool none_of_parameters_given = (CGAL::parameters::is_default_parameter<NamedParameters, Tags>::value && ...);

/// The policy of the pack `np`: the object passed with `object_tag`, else
/// `Policy::from_named_parameters(np)` when it exists, else `Policy()`. The parameters
/// `ReadTags`, which only `from_named_parameters()` reads, must then not be given to a
/// policy without it.
template <class Policy, class ObjectTag, class... ReadTags, class NamedParameters>
Policy make_policy(const NamedParameters& np, ObjectTag object_tag)
{
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, ObjectTag>::value)
    return CGAL::parameters::get_parameter(np, object_tag);
  else if constexpr(Has_from_named_parameters<Policy, NamedParameters>::value)
    return Policy::from_named_parameters(np);
  else
  {
    static_assert(none_of_parameters_given<NamedParameters, ReadTags...>,
                  "a named parameter of the policy was given, but the policy has no from_named_parameters() "
                  "to read it: pass a configured policy object instead");
    return Policy();
  }
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_PIPELINE_INTERNAL_POLICY_FROM_PARAMETERS_H
