// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_SELECTABLE_REFINEMENT_H
#define SHAPE_INTERPOLATION_REFINEMENT_SELECTABLE_REFINEMENT_H

/// \file Selectable_refinement.h
/// The default refinement policy: none, wedge local/global, Gauss-Newton, or the wedge
/// followed by Gauss-Newton on the whole mesh or near the largest residuals, chosen at run
/// time.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/Refinement/Gauss_newton.h>
#include <Shape_interpolation/Refinement/Localized_gauss_newton.h>
#include <Shape_interpolation/Refinement/Wedge_local_global.h>
#include <Shape_interpolation/Triangle_connectivity.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRefinement
/// The refinements `Selectable_refinement` can run after the hierarchy.
enum class Refinement_method
{
  None,                   ///< the hierarchy's result is final (the paper's method)
  Wedge,                  ///< `Wedge_local_global_refinement`
  Gauss_newton,           ///< `Gauss_newton_refinement`
  Wedge_then_gauss_newton, ///< the wedge, then Gauss-Newton: on the whole mesh up to `Selectable_refinement::gauss_newton_vertex_limit` vertices, localized above (the default)
  Wedge_then_localized_gauss_newton ///< the wedge, then `Localized_gauss_newton_refinement` on meshes of any size
};

/// \ingroup PkgShapeInterpolationRefinement
/// Name of a refinement method as the command-line program spells it: "none", "wedge",
/// "gauss-newton", "wedge+gauss-newton", "wedge+local-gauss-newton".
inline const char* refinement_method_name(Refinement_method method)
{
  switch(method)
  {
  case Refinement_method::None: return "none";
  case Refinement_method::Wedge: return "wedge";
  case Refinement_method::Gauss_newton: return "gauss-newton";
  case Refinement_method::Wedge_then_gauss_newton: return "wedge+gauss-newton";
  default: return "wedge+local-gauss-newton";
  }
}

/// \ingroup PkgShapeInterpolationRefinement
/// The method that `refinement_method_name()` spells `name`.
/// \throws Invalid_input if no method has that name.
inline Refinement_method refinement_method_from_name(const std::string& name)
{
  for(Refinement_method m : {Refinement_method::None, Refinement_method::Wedge, Refinement_method::Gauss_newton,
                             Refinement_method::Wedge_then_gauss_newton,
                             Refinement_method::Wedge_then_localized_gauss_newton})
    if(name == refinement_method_name(m))
      return m;
  throw Invalid_input("unknown refinement '" + name +
                      "': expected none, wedge, gauss-newton, wedge+gauss-newton or wedge+local-gauss-newton");
}

/// \ingroup PkgShapeInterpolationRefinement
/// Refinement policy (a model of `Refinement`, see doc/Concepts/Refinement.h) that runs the
/// method chosen at run time with its iteration count; the default policy of
/// `Multiscale_interpolation`, configured by the named parameters `refinement` and
/// `refinement_iterations`.
///
/// `Refinement_method::Wedge_then_gauss_newton` with K iterations runs K wedge iterations
/// (cheap, and robust from poor starts), then up to ceil(K / 2) Levenberg-Marquardt solves
/// (which converge onto the minimum of the energy), stopping once a solve lowers the energy
/// by less than `combined_tolerance` times its value. Each of those solves factors a sparse
/// matrix whose fill grows faster than the mesh: meshes of more than
/// `gauss_newton_vertex_limit` vertices get up to ceil(K / 2) rounds of
/// `Localized_gauss_newton_refinement` (with its default settings) instead, which solve
/// only near the largest residuals.
///
/// `Refinement_method::Wedge_then_localized_gauss_newton` with K iterations runs K wedge
/// iterations, then up to ceil(K / 2) localized rounds, on meshes of any size.
class Selectable_refinement
{
public:
  /// The method used when none is given.
  static constexpr Refinement_method default_method = Refinement_method::Wedge_then_gauss_newton;
  /// Default iterations of the combined method.
  static constexpr int combined_iterations = 20;
  /// Relative energy decrease below which the combined method's Gauss-Newton solves stop.
  static constexpr double combined_tolerance = 1e-3;
  /// Largest mesh (vertices) on which the combined method runs Gauss-Newton solves on the
  /// whole mesh (one solve takes about 0.3 s at 8k vertices and 10 s at 42k vertices on one
  /// core); larger meshes get localized rounds.
  static constexpr std::size_t gauss_newton_vertex_limit = 20000;

  /// The preprocessed data of the chosen method.
  class State
  {
  private:
    friend class Selectable_refinement;
    std::optional<Wedge_local_global_refinement::State> m_wedge;
    std::optional<Gauss_newton_refinement::State> m_gauss_newton;
    std::optional<Localized_gauss_newton_refinement::State> m_localized;
  };

  /// \param method the refinement to run.
  /// \param iterations its iteration count; negative selects the method's default.
  explicit Selectable_refinement(Refinement_method method = default_method, int iterations = -1)
    : m_method(method), m_wedge(wedge_iterations(method, iterations)),
      m_gauss_newton(gauss_newton_iterations(method, iterations),
                     method == Refinement_method::Wedge_then_gauss_newton ? combined_tolerance
                                                                          : Gauss_newton_refinement::default_tolerance),
      m_localized(combined(method) ? second_stage_iterations(method, iterations) : 0)
  {
  }

  /// The iteration count K that `Selectable_refinement(method)` runs with, the default of
  /// the named parameter `refinement_iterations`: `combined_iterations` for the combined
  /// methods, 10 for the wedge, 5 for Gauss-Newton, 0 for `Refinement_method::None`.
  /// For a combined method this K is not `iterations()`, which counts both stages.
  static int default_iterations(Refinement_method method)
  {
    switch(method)
    {
    case Refinement_method::None: return 0;
    case Refinement_method::Wedge: return Wedge_local_global_refinement().iterations();
    case Refinement_method::Gauss_newton: return Gauss_newton_refinement::default_iterations;
    default: return combined_iterations;
    }
  }

  /// The chosen method.
  Refinement_method method() const { return m_method; }

  /// Iterations of the chosen method (0 for `Refinement_method::None`); for the combined
  /// methods wedge iterations plus Gauss-Newton solves or localized rounds, K + ceil(K / 2)
  /// for the constructor's K (pass K, not this count, to rebuild the same policy).
  int iterations() const
  {
    switch(m_method)
    {
    case Refinement_method::None: return 0;
    case Refinement_method::Wedge: return m_wedge.iterations();
    case Refinement_method::Gauss_newton: return m_gauss_newton.iterations();
    default: return m_wedge.iterations() + m_localized.iterations();
    }
  }

  /// Prepares what the chosen method runs on `c`.
  State prepare(const Triangle_connectivity& c) const
  {
    State s;
    if(m_method == Refinement_method::Wedge || combined(m_method))
      s.m_wedge.emplace(m_wedge.prepare(c));
    const bool small = c.number_of_vertices() <= gauss_newton_vertex_limit;
    if(m_method == Refinement_method::Gauss_newton ||
       (m_method == Refinement_method::Wedge_then_gauss_newton && m_gauss_newton.iterations() > 0 && small))
      s.m_gauss_newton.emplace(m_gauss_newton.prepare(c));
    else if(combined(m_method) && m_localized.iterations() > 0)
      s.m_localized.emplace(m_localized.prepare(c));
    return s;
  }

  /// Runs the chosen method on `x` with `iterations()` iterations.
  void refine(const State& s, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x) const
  {
    refine(s, c, targets, x, iterations());
  }

  /// Runs the chosen method on `x` with at most `iterations` iterations; the combined
  /// methods spend them on wedge iterations first.
  void refine(const State& s, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x, int iterations) const
  {
    int wedge = 0, second = 0; // wedge iterations, then Gauss-Newton solves or localized rounds
    if(m_method == Refinement_method::Wedge)
      wedge = iterations;
    else if(m_method == Refinement_method::Gauss_newton)
      second = iterations;
    else if(combined(m_method))
    {
      wedge = (std::min)(iterations, m_wedge.iterations());
      second = iterations - wedge;
    }
    if(wedge > 0)
      m_wedge.refine(*s.m_wedge, c, targets, x, wedge);
    if(second > 0 && s.m_gauss_newton)
      m_gauss_newton.refine(*s.m_gauss_newton, c, targets, x, second);
    else if(second > 0 && s.m_localized)
      m_localized.refine(*s.m_localized, c, targets, x, second);
  }

private:
  static bool combined(Refinement_method method)
  {
    return method == Refinement_method::Wedge_then_gauss_newton ||
           method == Refinement_method::Wedge_then_localized_gauss_newton;
  }

  static int given_or_default(Refinement_method method, int iterations)
  {
    return iterations < 0 ? default_iterations(method) : iterations;
  }

  static int wedge_iterations(Refinement_method method, int iterations)
  {
    if(combined(method) || method == Refinement_method::Wedge)
      return given_or_default(method, iterations);
    return Wedge_local_global_refinement().iterations(); // not run by the other methods
  }

  // Gauss-Newton solves or localized rounds after the wedge of a combined method.
  static int second_stage_iterations(Refinement_method method, int iterations)
  {
    return (wedge_iterations(method, iterations) + 1) / 2;
  }

  static int gauss_newton_iterations(Refinement_method method, int iterations)
  {
    if(method == Refinement_method::Wedge_then_gauss_newton)
      return second_stage_iterations(method, iterations);
    if(method == Refinement_method::Gauss_newton)
      return given_or_default(method, iterations);
    return Gauss_newton_refinement::default_iterations; // not run by the other methods
  }

  Refinement_method m_method;
  Wedge_local_global_refinement m_wedge;
  Gauss_newton_refinement m_gauss_newton;
  Localized_gauss_newton_refinement m_localized;
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_SELECTABLE_REFINEMENT_H
