// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_PIPELINE_INTERNAL_POLICY_FROM_PARAMETERS_H
#define SHAPE_INTERPOLATION_PIPELINE_INTERNAL_POLICY_FROM_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <optional>
#include <type_traits>

namespace Shape_interpolation {
namespace internal {

/// The policy of the pack `np`: the object passed with `object_tag`, else `Policy()`.
template <class Policy, class ObjectTag, class NamedParameters>
Policy make_policy(const NamedParameters& np, ObjectTag object_tag)
{
  if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, ObjectTag>::value)
    return Policy();
  else
  {
    typedef std::decay_t<decltype(CGAL::parameters::get_parameter(np, object_tag))> Given;
    static_assert(std::is_convertible<Given, Policy>::value,
                  "the policy object given as a named parameter (registration_policy, blending_policy or "
                  "refinement_policy) is not of the interpolation's policy type: choose the type in "
                  "Interpolation_policies");
    if constexpr(std::is_convertible<Given, Policy>::value)
      return CGAL::parameters::get_parameter(np, object_tag);
    else
      return Policy();
  }
}

/// The value of the parameter `tag` of `np`: empty if it is not given, or given as an empty
/// `std::optional`.
template <class T, class Tag, class NamedParameters>
std::optional<T> optional_parameter(const NamedParameters& np, Tag tag)
{
  if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value)
    return std::nullopt;
  else
    return std::optional<T>(CGAL::parameters::get_parameter(np, tag));
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_PIPELINE_INTERNAL_POLICY_FROM_PARAMETERS_H
