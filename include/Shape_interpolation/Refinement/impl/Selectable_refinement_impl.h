// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_IMPL_SELECTABLE_REFINEMENT_IMPL_H
#define SHAPE_INTERPOLATION_REFINEMENT_IMPL_SELECTABLE_REFINEMENT_IMPL_H

// The definitions of Refinement/Selectable_refinement.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Refinement/Selectable_refinement.h>

#include <algorithm>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE const char* refinement_method_name(Refinement_method method)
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

SHAPE_INTERPOLATION_INLINE Refinement_method refinement_method_from_name(const std::string& name)
{
  for(Refinement_method m : {Refinement_method::None, Refinement_method::Wedge, Refinement_method::Gauss_newton,
                             Refinement_method::Wedge_then_gauss_newton,
                             Refinement_method::Wedge_then_localized_gauss_newton})
    if(name == refinement_method_name(m))
      return m;
  throw Invalid_input("unknown refinement '" + name +
                      "': expected none, wedge, gauss-newton, wedge+gauss-newton or wedge+local-gauss-newton");
}

SHAPE_INTERPOLATION_INLINE Selectable_refinement::Selectable_refinement(Refinement_method method, int iterations,
                                                                        double whole_mesh_solve_seconds)
  : m_method(method), m_iterations(iterations < 0 ? default_iterations(method) : iterations),
    m_whole_mesh_solve_seconds(whole_mesh_solve_seconds),
    m_wedge(method == Refinement_method::Wedge || combined(method) ? m_iterations
                                                                    : Wedge_local_global_refinement().iterations()),
    m_gauss_newton(method == Refinement_method::Gauss_newton              ? m_iterations
                   : method == Refinement_method::Wedge_then_gauss_newton ? second_stage_iterations()
                                                                          : Gauss_newton_refinement::default_iterations,
                   method == Refinement_method::Wedge_then_gauss_newton ? combined_tolerance
                                                                        : Gauss_newton_refinement::default_tolerance),
    m_localized(combined(method) ? second_stage_iterations() : 0)
{
  if(!(method == Refinement_method::None || method == Refinement_method::Wedge ||
       method == Refinement_method::Gauss_newton || combined(method)))
    throw Invalid_input("unknown refinement method " + std::to_string(static_cast<int>(method)));
  if(!(whole_mesh_solve_seconds >= 0))
    throw Invalid_input("whole_mesh_solve_seconds must be at least 0, got " +
                        internal::exact_number(whole_mesh_solve_seconds));
}

SHAPE_INTERPOLATION_INLINE int Selectable_refinement::default_iterations(Refinement_method method)
{
  switch(method)
  {
  case Refinement_method::None: return 0;
  case Refinement_method::Wedge: return Wedge_local_global_refinement().iterations();
  case Refinement_method::Gauss_newton: return Gauss_newton_refinement::default_iterations;
  default: return combined_iterations;
  }
}

SHAPE_INTERPOLATION_INLINE Selectable_refinement::State
Selectable_refinement::prepare(const Triangle_connectivity& c) const
{
  return prepared(c, nullptr);
}

SHAPE_INTERPOLATION_INLINE Selectable_refinement::State
Selectable_refinement::prepare(const Triangle_connectivity& c, const std::vector<double>& reference_lengths) const
{
  return prepared(c, &reference_lengths);
}

SHAPE_INTERPOLATION_INLINE Selectable_refinement::State
Selectable_refinement::prepared(const Triangle_connectivity& c, const std::vector<double>* reference_lengths) const
{
  State s;
  if(m_method == Refinement_method::Wedge || combined(m_method))
    s.m_wedge.emplace(reference_lengths == nullptr ? m_wedge.prepare(c) : m_wedge.prepare(c, *reference_lengths));
  throw_if_cancelled();
  if(m_method == Refinement_method::Gauss_newton)
    s.m_gauss_newton.emplace(m_gauss_newton.prepare(c));
  else if(m_method == Refinement_method::Wedge_then_gauss_newton && second_stage_iterations() > 0)
  {
    s.m_gauss_newton.emplace(m_gauss_newton.prepare(c));
    if(s.m_gauss_newton->predicted_solve_seconds() > m_whole_mesh_solve_seconds)
    {
      s.m_gauss_newton.reset();
      s.m_localized.emplace(m_localized.prepare(c));
    }
  }
  else if(m_method == Refinement_method::Wedge_then_localized_gauss_newton && second_stage_iterations() > 0)
    s.m_localized.emplace(m_localized.prepare(c));
  return s;
}

SHAPE_INTERPOLATION_INLINE void Selectable_refinement::probe(const State& s, const Triangle_connectivity& c,
                                                             const Intrinsic_targets& targets, Point_matrix& x) const
{
  if(s.m_wedge && combined(m_method))
    m_wedge.refine(*s.m_wedge, c, targets, x, (std::min)(probe_iterations, m_iterations));
  else if(s.m_wedge)
    m_wedge.probe(*s.m_wedge, c, targets, x);
  else if(m_method == Refinement_method::Gauss_newton)
    m_gauss_newton.probe(*s.m_gauss_newton, c, targets, x);
}

SHAPE_INTERPOLATION_INLINE void Selectable_refinement::refine(const State& s, const Triangle_connectivity& c,
                                                              const Intrinsic_targets& targets, Point_matrix& x) const
{
  if(s.m_wedge)
    m_wedge.refine(*s.m_wedge, c, targets, x);
  if(s.m_gauss_newton)
    m_gauss_newton.refine(*s.m_gauss_newton, c, targets, x);
  else if(s.m_localized)
    m_localized.refine(*s.m_localized, c, targets, x);
}

SHAPE_INTERPOLATION_INLINE void Selectable_refinement::correct(const State& s, Continuation&,
                                                               const Triangle_connectivity& c,
                                                               const Intrinsic_targets& targets, Point_matrix& x) const
{
  if(!is_enabled())
    return;
  if(m_method == Refinement_method::Gauss_newton)
  {
    Gauss_newton_refinement::Continuation none;
    m_gauss_newton.correct(*s.m_gauss_newton, none, c, targets, x);
  }
  else if(s.m_wedge)
  {
    Wedge_local_global_refinement::Continuation none;
    m_wedge.correct(*s.m_wedge, none, c, targets, x);
  }
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_IMPL_SELECTABLE_REFINEMENT_IMPL_H
