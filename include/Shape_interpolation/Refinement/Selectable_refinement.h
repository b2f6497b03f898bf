// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_SELECTABLE_REFINEMENT_H
#define SHAPE_INTERPOLATION_REFINEMENT_SELECTABLE_REFINEMENT_H

/// \file Selectable_refinement.h
/// The default refinement policy: none, wedge local/global, Gauss-Newton, or the wedge
/// followed by Gauss-Newton on the whole mesh or near the largest residuals, chosen at run
/// time.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Refinement/Gauss_newton.h>
#include <Shape_interpolation/Refinement/Localized_gauss_newton.h>
#include <Shape_interpolation/Refinement/Wedge_local_global.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <optional>
#include <string>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRefinement
/// The refinements `Selectable_refinement` can run after the hierarchy.
enum class Refinement_method
{
  None,                   ///< the hierarchy's result is final (the paper's method)
  Wedge,                  ///< `Wedge_local_global_refinement`
  Gauss_newton,           ///< `Gauss_newton_refinement`
  Wedge_then_gauss_newton, ///< the wedge, then Gauss-Newton: on the whole mesh while a solve is predicted to take at most `Selectable_refinement::whole_mesh_solve_seconds()`, localized beyond (the default)
  Wedge_then_localized_gauss_newton ///< the wedge, then `Localized_gauss_newton_refinement` on meshes of any size
};

/// \ingroup PkgShapeInterpolationRefinement
/// Name of a refinement method as the command-line program spells it: "none", "wedge",
/// "gauss-newton", "wedge+gauss-newton", "wedge+local-gauss-newton".
const char* refinement_method_name(Refinement_method method);

/// \ingroup PkgShapeInterpolationRefinement
/// The method that `refinement_method_name()` spells `name`.
/// \throws Invalid_input if no method has that name.
Refinement_method refinement_method_from_name(const std::string& name);

/// \ingroup PkgShapeInterpolationRefinement
/// %Refinement policy (a model of `Refinement`, see doc/Concepts/Refinement.h) that runs the
/// method chosen at run time with its iteration count K (`iterations()`); the default policy
/// of `Multiscale_interpolation`, configured by passing one to its named parameter
/// `refinement_policy`.
///
/// `Refinement_method::Wedge` runs K wedge iterations, `Refinement_method::Gauss_newton` K
/// Levenberg-Marquardt solves. The probe of a start (the start safeguard of
/// `Multiscale_interpolation` compares the probed hierarchy's result and linear blend) is
/// one wedge iteration for `Refinement_method::Wedge` (the fast method), one solve for
/// Gauss-Newton, and min(`probe_iterations`, K) wedge iterations for the combined methods.
///
/// `Refinement_method::Wedge_then_gauss_newton` runs K wedge iterations (cheap, and robust
/// from poor starts), then up to `second_stage_iterations()` = ceil(K / 2)
/// Levenberg-Marquardt solves (which converge onto the minimum of the energy), stopping
/// once a solve lowers the energy by less than `combined_tolerance` times its value. Each of
/// those solves factors a sparse matrix whose fill grows faster than the mesh, so `prepare()`
/// analyses it and predicts the time of a solve from its operation count
/// (`Gauss_newton_refinement::State::predicted_solve_seconds()`): beyond
/// `whole_mesh_solve_seconds()` (`State::uses_localized_rounds()`), the second stage is
/// ceil(K / 2) rounds of `Localized_gauss_newton_refinement` (with its default settings)
/// instead, which solve only near the largest residuals. At the default,
/// `default_whole_mesh_solve_seconds`, and the nominal rates of
/// `Gauss_newton_refinement::supernodal_flops_per_second` and `simplicial_flops_per_second`,
/// whole-mesh solves are kept up to about 1e9 operations with CHOLMOD's supernodal
/// factorization and up to about 2.5e8 with Eigen's simplicial one: meshes of up to several
/// thousand vertices, depending on the fill of their factors (the counts of the benchmark
/// meshes are in \ref md_doc_benchmarks "Benchmarks", "Localized Levenberg-Marquardt rounds").
///
/// `Refinement_method::Wedge_then_localized_gauss_newton` runs K wedge iterations, then up to
/// ceil(K / 2) localized rounds, on meshes of any size.
class Selectable_refinement
{
public:
  /// The method used when none is given.
  static constexpr Refinement_method default_method = Refinement_method::Wedge_then_gauss_newton;
  /// Default iterations K of the combined methods.
  static constexpr int combined_iterations = 20;
  /// Wedge iterations of a combined method's probe (at most K): after one iteration the
  /// hierarchy's result often looks the better start and then ends in a basin of higher
  /// energy than the linear blend's (see \ref md_doc_benchmarks "Benchmarks", "The start
  /// of the refinement").
  static constexpr int probe_iterations = 3;
  /// Relative energy decrease below which the combined method's Gauss-Newton solves stop.
  static constexpr double combined_tolerance = 1e-3;
  /// Default of `whole_mesh_solve_seconds()`: ten solves, the most a second stage of the
  /// default K runs, then take about a second. Beyond it, the localized rounds end near the
  /// E of whole-mesh solves in a fraction of their time (see
  /// \ref md_doc_benchmarks "Benchmarks", "Whole-mesh solves on large meshes").
  static constexpr double default_whole_mesh_solve_seconds = 0.1;

  /// The preprocessed data of the chosen method.
  class State
  {
  public:
    /// Whether the second stage runs localized rounds rather than whole-mesh solves.
    bool uses_localized_rounds() const { return m_localized.has_value(); }

  private:
    friend class Selectable_refinement;
    std::optional<Wedge_local_global_refinement::State> m_wedge;
    std::optional<Gauss_newton_refinement::State> m_gauss_newton;
    std::optional<Localized_gauss_newton_refinement::State> m_localized;
  };

  /// What `correct()` keeps from one frame of a sequence to the next: nothing.
  struct Continuation
  {
  };

  /// \param method the refinement to run.
  /// \param iterations its iteration count K; negative selects `default_iterations(method)`.
  /// \param whole_mesh_solve_seconds the longest predicted whole-mesh solve (seconds on one
  ///        core) with which `Refinement_method::Wedge_then_gauss_newton` runs its second
  ///        stage on the whole mesh (0: never, infinity: always); the other methods ignore it.
  /// \throws Invalid_input if `method` is none of the `Refinement_method` values, or if
  ///         `whole_mesh_solve_seconds` is negative or NaN.
  explicit Selectable_refinement(Refinement_method method = default_method, int iterations = -1,
                                 double whole_mesh_solve_seconds = default_whole_mesh_solve_seconds);

  /// The iteration count K that `Selectable_refinement(method)` runs with:
  /// `combined_iterations` for the combined
  /// methods, 10 for the wedge, 5 for Gauss-Newton, 0 for `Refinement_method::None`.
  static int default_iterations(Refinement_method method);

  /// The chosen method.
  Refinement_method method() const { return m_method; }

  /// The iteration count K: wedge iterations for the wedge and the combined methods,
  /// solves for Gauss-Newton (for `Refinement_method::None` it is not used).
  int iterations() const { return m_iterations; }

  /// Gauss-Newton solves or localized rounds after the wedge iterations of a combined
  /// method: ceil(K / 2) (0 for the other methods).
  int second_stage_iterations() const { return combined(m_method) ? (m_iterations + 1) / 2 : 0; }

  /// The longest predicted whole-mesh solve with which `Refinement_method::Wedge_then_gauss_newton`
  /// solves on the whole mesh rather than in localized rounds.
  double whole_mesh_solve_seconds() const { return m_whole_mesh_solve_seconds; }

  /// Whether the policy runs Gauss-Newton solves: `Refinement_method::Gauss_newton`, or a
  /// combined method with a second stage (K > 0).
  bool uses_gauss_newton() const
  {
    return is_enabled() && (m_method == Refinement_method::Gauss_newton || combined(m_method));
  }

  /// Whether the policy refines at all: not for `Refinement_method::None` or K = 0.
  bool is_enabled() const { return m_method != Refinement_method::None && m_iterations > 0; }

  /// Prepares what the chosen method runs on `c`.
  State prepare(const Triangle_connectivity& c) const;

  /// As `prepare(c)`, the wedge's state prepared with `reference_lengths`
  /// (`Wedge_local_global_refinement::prepare(c, reference_lengths)`: its corrections then
  /// iterate with relative weights).
  /// \throws Invalid_input as `Wedge_local_global_refinement::prepare(c, reference_lengths)`.
  State prepare(const Triangle_connectivity& c, const std::vector<double>& reference_lengths) const;

  /// The probe of a start: min(`probe_iterations`, K) wedge iterations for the combined
  /// methods, one wedge iteration for the wedge, one solve for Gauss-Newton.
  void probe(const State& s, const Triangle_connectivity& c, const Intrinsic_targets& targets,
             Point_matrix& x) const;

  /// Runs the chosen method on `x`: K iterations, then the second stage of a combined method.
  void refine(const State& s, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x) const;

  /// The continuation of a sequence of frames refined with a state.
  Continuation continuation(const State&) const { return Continuation(); }

  /// Corrects `x`, a prediction close to a minimum of E for `targets` (a frame of a
  /// sequence moved towards the next one, see the `Refinement` concept): nothing for
  /// `Refinement_method::None` (or K = 0); `Gauss_newton_refinement::correct()` for
  /// `Refinement_method::Gauss_newton`; `Wedge_local_global_refinement::correct()` for the
  /// wedge and the combined methods. E does not increase.
  void correct(const State& s, Continuation& continuation, const Triangle_connectivity& c,
               const Intrinsic_targets& targets, Point_matrix& x) const;

private:
  // prepare(), with the wedge's reference lengths when not null.
  State prepared(const Triangle_connectivity& c, const std::vector<double>* reference_lengths) const;

  static bool combined(Refinement_method method)
  {
    return method == Refinement_method::Wedge_then_gauss_newton ||
           method == Refinement_method::Wedge_then_localized_gauss_newton;
  }

  Refinement_method m_method;
  int m_iterations;
  double m_whole_mesh_solve_seconds;
  Wedge_local_global_refinement m_wedge;
  Gauss_newton_refinement m_gauss_newton;
  Localized_gauss_newton_refinement m_localized;
};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Refinement/impl/Selectable_refinement_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REFINEMENT_SELECTABLE_REFINEMENT_H
