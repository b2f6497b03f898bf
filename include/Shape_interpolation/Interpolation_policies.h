// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERPOLATION_POLICIES_H
#define SHAPE_INTERPOLATION_INTERPOLATION_POLICIES_H

/// \file Interpolation_policies.h
/// The policy bundle of `Multiscale_interpolation`: which registration, blending and
/// refinement its frames are made with.

#include <Shape_interpolation/Blending/Length_preserving.h>
#include <Shape_interpolation/Refinement/Selectable_refinement.h>
#include <Shape_interpolation/Registration/Williams_bennamoun.h>

#include <CGAL/Eigen_solver_traits.h>

#include <Eigen/SparseCholesky>

#include <type_traits>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// The default sparse solver: Eigen's `SimplicialLDLT` behind CGAL's
/// `SparseLinearAlgebraWithFactorTraits_d` interface.
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >
  Default_solver_traits;

/// \ingroup PkgShapeInterpolationRef
/// The policies of a `Multiscale_interpolation`: the one place where a policy is chosen.
/// A policy's type is chosen here; a policy is configured by passing the configured object
/// to the constructor of `Multiscale_interpolation` (named parameters `registration_policy`,
/// `blending_policy`, `refinement_policy`), else it is default-constructed. Change one
/// policy of the defaults with the `with_*` members:
///
/// ```cpp
/// typedef Shape_interpolation::Default_policies::with_refinement<Shape_interpolation::Gauss_newton_refinement>
///   Policies;
/// Shape_interpolation::Multiscale_interpolation<Policies> interpolation(poses);
/// ```
///
/// \tparam Registration a model of `MultiRegistration` (also: `Sequential_procrustes_registration`,
///         `Alternating_procrustes_registration`).
/// \tparam Blending a model of `Blending`, which names its sparse solver (also:
///         `Length_preserving_blending<Cholmod_solver_traits>`, `Edge_least_squares_blending<S>`,
///         `Vertex_averaging_blending`).
/// \tparam Refinement a model of `Refinement` (also: `Wedge_local_global_refinement`,
///         `Gauss_newton_refinement`, `Localized_gauss_newton_refinement`). The default,
///         `Selectable_refinement`, chooses among them at run time: the policy of a program
///         whose user picks the method (a command line, a slider panel).
template <class Registration = Williams_bennamoun_registration,
          class Blending = Length_preserving_blending<Default_solver_traits>,
          class Refinement = Selectable_refinement>
struct Interpolation_policies
{
  /// The registration policy.
  typedef Registration Registration_policy;
  /// The blending policy.
  typedef Blending Blending_policy;
  /// The refinement policy.
  typedef Refinement Refinement_policy;
  /// These policies with the registration `R`.
  template <class R>
  using with_registration = Interpolation_policies<R, Blending, Refinement>;
  /// These policies with the blending `B`.
  template <class B>
  using with_blending = Interpolation_policies<Registration, B, Refinement>;
  /// These policies with the refinement `F`.
  template <class F>
  using with_refinement = Interpolation_policies<Registration, Blending, F>;
};

/// \ingroup PkgShapeInterpolationRef
/// The default policies: Williams-Bennamoun registration, length-preserving blending with
/// `Default_solver_traits`, `Selectable_refinement`.
typedef Interpolation_policies<> Default_policies;

namespace internal {

/// Whether `T` is an `Interpolation_policies`.
template <class T>
struct is_interpolation_policies : std::false_type
{
};
template <class R, class B, class F>
struct is_interpolation_policies<Interpolation_policies<R, B, F> > : std::true_type
{
};

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTERPOLATION_POLICIES_H
