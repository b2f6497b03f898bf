// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERNAL_NAMED_PARAMETER_CHECKS_H
#define SHAPE_INTERPOLATION_INTERNAL_NAMED_PARAMETER_CHECKS_H

// The types of the named parameters' values (the table of Named_parameters.h), checked where
// a pack is made: a value of another type fails with one static_assert that names the
// parameter and the type it takes, and the pack then holds the value under a tag that no
// function reads, so that the compiler reports nothing else. Policies and property maps are
// checked by the functions that read them.

#include <CGAL/Named_function_parameters.h>

#include <functional>
#include <optional>
#include <type_traits>

namespace Shape_interpolation {

struct Path_settings;

namespace internal_np {

/// The tag of a value of the wrong type: read by no function.
enum rejected_value_t { rejected_value };

template <class K>
struct Unwrapped_value
{
  typedef K type;
};
template <class K>
struct Unwrapped_value<std::reference_wrapper<K> >
{
  typedef std::remove_const_t<K> type;
};

/// Whether `K` (or the type a `std::reference_wrapper` `K` refers to) is a number.
template <class K>
constexpr bool is_number_value = std::is_arithmetic_v<typename Unwrapped_value<K>::type>;
/// Whether `K` (or the type a `std::reference_wrapper` `K` refers to) is `Expected`.
template <class K, class Expected>
constexpr bool is_value_of = std::is_same_v<typename Unwrapped_value<K>::type, Expected>;

/// Whether the parameter of tag `Tag` takes a value of type `K` (`accepts<K>()`); any type
/// unless specialized below.
template <class Tag>
struct Value_check
{
  template <class K>
  static constexpr bool accepts()
  {
    return true;
  }
};

#define SHAPE_INTERPOLATION_VALUE_CHECK(TAG, NAME, ACCEPTS, EXPECTED)                              \
  template <>                                                                                      \
  struct Value_check<TAG>                                                                          \
  {                                                                                                \
    template <class K>                                                                             \
    static constexpr bool accepts()                                                                \
    {                                                                                              \
      constexpr bool accepted = ACCEPTS;                                                           \
      static_assert(accepted, "Shape_interpolation::parameters::" #NAME "(value): " EXPECTED);    \
      return accepted;                                                                             \
    }                                                                                              \
  };
#define SHAPE_INTERPOLATION_NUMBER_CHECK(NAME, TYPE)                                               \
  SHAPE_INTERPOLATION_VALUE_CHECK(NAME##_t, NAME, is_number_value<K>, "the value must be a number (" TYPE ")")

#define SHAPE_INTERPOLATION_OPTIONAL_NUMBER_CHECK(NAME)                                            \
  SHAPE_INTERPOLATION_VALUE_CHECK(NAME##_t, NAME, (is_number_value<K> || is_value_of<K, std::optional<int> >), \
                                  "the value must be a number (int) or a std::optional<int>")

SHAPE_INTERPOLATION_OPTIONAL_NUMBER_CHECK(patches_per_node)
SHAPE_INTERPOLATION_OPTIONAL_NUMBER_CHECK(leaf_faces)
SHAPE_INTERPOLATION_NUMBER_CHECK(path_samples, "std::size_t")
SHAPE_INTERPOLATION_NUMBER_CHECK(path_polish_solves, "int")
SHAPE_INTERPOLATION_NUMBER_CHECK(independent_frames, "bool")
SHAPE_INTERPOLATION_VALUE_CHECK(CGAL::internal_np::random_seed_t, random_seed, is_number_value<K>,
                                "the value must be a number (unsigned int)")
template <class K>
constexpr bool is_object_value = std::is_class_v<typename Unwrapped_value<K>::type>;

SHAPE_INTERPOLATION_VALUE_CHECK(registration_policy_t, registration_policy, is_object_value<K>,
                                "the value must be a registration policy object, such as "
                                "Shape_interpolation::Williams_bennamoun_registration(4, Registration_start::Identity)")
SHAPE_INTERPOLATION_VALUE_CHECK(blending_policy_t, blending_policy, is_object_value<K>,
                                "the value must be a blending policy object")
SHAPE_INTERPOLATION_VALUE_CHECK(refinement_policy_t, refinement_policy, is_object_value<K>,
                                "the value must be a refinement policy object, such as "
                                "Shape_interpolation::Selectable_refinement(Refinement_method::Wedge); a name converts "
                                "with Selectable_refinement("
                                "Shape_interpolation::refinement_method_from_name(\"wedge\"))")
SHAPE_INTERPOLATION_VALUE_CHECK(path_settings_t, path_settings, (is_value_of<K, Path_settings>),
                                "the value must be a Shape_interpolation::Path_settings")
SHAPE_INTERPOLATION_VALUE_CHECK(progress_t, progress, (std::is_invocable_v<K, double>),
                                "the value must be callable with a double (the share of the work done)")

#undef SHAPE_INTERPOLATION_OPTIONAL_NUMBER_CHECK
#undef SHAPE_INTERPOLATION_NUMBER_CHECK
#undef SHAPE_INTERPOLATION_VALUE_CHECK

/// `Tag` when its parameter takes a value of type `K`, else `rejected_value_t` (after the
/// static_assert of `Value_check<Tag>`).
template <class Tag, class K>
using Checked_tag = std::conditional_t<Value_check<Tag>::template accepts<K>(), Tag, rejected_value_t>;

} // namespace internal_np
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTERNAL_NAMED_PARAMETER_CHECKS_H
