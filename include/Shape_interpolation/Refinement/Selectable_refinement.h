// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_SELECTABLE_REFINEMENT_H
#define SHAPE_INTERPOLATION_REFINEMENT_SELECTABLE_REFINEMENT_H

/// \file Selectable_refinement.h
/// The default refinement policy: none, wedge local/global or Gauss-Newton, chosen at run time.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/Refinement/Gauss_newton.h>
#include <Shape_interpolation/Refinement/Wedge_local_global.h>
#include <Shape_interpolation/internal/Triangle_connectivity.h>

#include <optional>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRefinement
/// The refinements `Selectable_refinement` can run after the hierarchy.
enum class Refinement_method
{
  None,        ///< the hierarchy's result (after the start safeguard) is final
  Wedge,       ///< `Wedge_local_global_refinement` (the default)
  Gauss_newton ///< `Gauss_newton_refinement`
};

/// \ingroup PkgShapeInterpolationRefinement
/// Name of a refinement method as the command-line program spells it: "none", "wedge",
/// "gauss-newton".
inline const char* refinement_method_name(Refinement_method method)
{
  switch(method)
  {
  case Refinement_method::None: return "none";
  case Refinement_method::Wedge: return "wedge";
  default: return "gauss-newton";
  }
}

/// \ingroup PkgShapeInterpolationRefinement
/// Refinement policy (a model of `Refinement`) that runs the method chosen at run time with
/// its iteration count; the default policy of `Multiscale_interpolation`, configured by the
/// named parameters `refinement` and `refinement_iterations`.
class Selectable_refinement
{
public:
  /// The method used when none is given.
  static constexpr Refinement_method default_method = Refinement_method::Wedge;

  /// The preprocessed data of the chosen method.
  class State
  {
  private:
    friend class Selectable_refinement;
    std::optional<Wedge_local_global_refinement::State> m_wedge;
    std::optional<Gauss_newton_refinement::State> m_gauss_newton;
  };

  /// \param method the refinement to run.
  /// \param iterations its iteration count; negative selects the method's default.
  explicit Selectable_refinement(Refinement_method method = default_method, int iterations = -1)
    : m_method(method),
      m_wedge(iterations < 0 ? Wedge_local_global_refinement() : Wedge_local_global_refinement(iterations)),
      m_gauss_newton(iterations < 0 ? Gauss_newton_refinement() : Gauss_newton_refinement(iterations))
  {
  }

  Refinement_method method() const { return m_method; }

  /// Iterations of the chosen method (0 for `Refinement_method::None`).
  int iterations() const
  {
    switch(m_method)
    {
    case Refinement_method::None: return 0;
    case Refinement_method::Wedge: return m_wedge.iterations();
    default: return m_gauss_newton.iterations();
    }
  }

  /// Prepares the chosen method only.
  State prepare(const internal::Triangle_connectivity& c) const
  {
    State s;
    if(m_method == Refinement_method::Wedge)
      s.m_wedge.emplace(m_wedge.prepare(c));
    else if(m_method == Refinement_method::Gauss_newton)
      s.m_gauss_newton.emplace(m_gauss_newton.prepare(c));
    return s;
  }

  /// Runs the chosen method on `x` with `iterations()` iterations.
  void refine(const State& s, const internal::Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x) const
  {
    refine(s, c, targets, x, iterations());
  }

  /// Runs the chosen method on `x` with at most `iterations` iterations.
  void refine(const State& s, const internal::Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x, int iterations) const
  {
    if(m_method == Refinement_method::Wedge)
      m_wedge.refine(*s.m_wedge, c, targets, x, iterations);
    else if(m_method == Refinement_method::Gauss_newton)
      m_gauss_newton.refine(*s.m_gauss_newton, c, targets, x, iterations);
  }

private:
  Refinement_method m_method;
  Wedge_local_global_refinement m_wedge;
  Gauss_newton_refinement m_gauss_newton;
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_SELECTABLE_REFINEMENT_H
