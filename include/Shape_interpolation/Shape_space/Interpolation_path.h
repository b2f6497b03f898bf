// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SHAPE_SPACE_INTERPOLATION_PATH_H
#define SHAPE_INTERPOLATION_SHAPE_SPACE_INTERPOLATION_PATH_H

/// \file Interpolation_path.h
/// Coherent animation paths: frames along a path in weight space, precomputed on one branch
/// of the energy's minima by continuation, then returned at any path parameter.

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Intrinsic/Metrics.h>
#include <Shape_interpolation/Intrinsic/Pose_weights.h>
#include <Shape_interpolation/Intrinsic/internal/Displacement_norms.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Mesh/internal/Power_of_two_scaling.h>
#include <Shape_interpolation/Named_parameters.h>
#include <Shape_interpolation/Refinement/Gauss_newton.h>
#include <Shape_interpolation/Refinement/Localized_gauss_newton.h>
#include <Shape_interpolation/Refinement/internal/Refinement_continuation.h>
#include <Shape_interpolation/Refinement/internal/Vertex_sweep.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/Shape_space/Key_frame_path.h>
#include <Shape_interpolation/Shape_space/internal/Evenly_spaced.h>
#include <Shape_interpolation/Shape_space/internal/Progress_report.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>
#include <Shape_interpolation/internal/Parallel_for.h>
#include <Shape_interpolation/Timings.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace Shape_interpolation {

template <class GeomTraits> class Control_polygon; // Control_polygon.h, for Weight_path::polyline()

/// \ingroup PkgShapeInterpolationRef
/// A path through weight space: a parameter interval [`begin()`, `end()`], the weight vector
/// at every parameter, and the parameters at which the path passes exactly through a pose
/// (weight 1 on one pose, 0 on the others).
///
/// Four kinds are made by the static functions: a straight segment between two weight
/// vectors (`segment()`), a `Key_frame_path` (`key_frames()`), a polyline of points in a
/// `Control_polygon` (`polyline()`), and a polyline through given weight vectors
/// (`through()`).
class Weight_path
{
public:
  /// The weights w(t) = (1 - t) `a` + t `b` for t in [`t_begin`, `t_end`]: t = 0 gives `a`
  /// and t = 1 gives `b`; outside [0, 1] the segment extrapolates.
  /// \throws Invalid_input if `a` and `b` differ in size or hold fewer than 2 weights, a
  ///         weight or bound is not finite, or `t_begin >= t_end`.
  static Weight_path segment(std::vector<double> a, std::vector<double> b, double t_begin = 0, double t_end = 1);

  /// The segment from pose 1 to pose 2 of two poses over t in [`t_begin`, `t_end`]:
  /// weights (1 - t, t).
  /// \throws Invalid_input as `segment()`.
  static Weight_path two_poses(double t_begin = 0, double t_end = 1);

  /// The key-frame path `keys` over its times [`first_time()`, `last_time()`].
  /// \throws Invalid_input if the path has a single key (its interval is empty).
  static Weight_path key_frames(const Key_frame_path& keys);

  /// The polyline through `points` in the plane of `polygon`, with parameter s in
  /// [0, points.size() - 1]: s = i is points[i], and s between i and i + 1 the point
  /// (i + 1 - s) points[i] + (s - i) points[i + 1]; weights are the polygon's mean value
  /// coordinates of that point.
  /// \throws Invalid_input for fewer than 2 points or a non-finite coordinate.
  template <class GeomTraits>
  static Weight_path polyline(const Control_polygon<GeomTraits>& polygon,
                              const std::vector<typename GeomTraits::Point_2>& points)
  {
    if(points.size() < 2)
      throw Invalid_input("a polyline path needs at least 2 points, got " + std::to_string(points.size()));
    std::vector<std::array<double, 2> > xy;
    for(const auto& q : points)
    {
      xy.push_back({CGAL::to_double(q.x()), CGAL::to_double(q.y())});
      if(!std::isfinite(xy.back()[0]) || !std::isfinite(xy.back()[1]))
        throw Invalid_input("a point of the polyline path has a non-finite coordinate");
    }
    Weight_path p;
    p.m_begin = 0;
    p.m_end = static_cast<double>(points.size() - 1);
    typedef typename GeomTraits::Point_2 Point_2;
    p.m_weights = [polygon, xy](double s) {
      const std::size_t i = (std::min)(static_cast<std::size_t>(s), xy.size() - 2);
      const double u = s - static_cast<double>(i);
      return polygon.weights(Point_2((1 - u) * xy[i][0] + u * xy[i + 1][0], (1 - u) * xy[i][1] + u * xy[i + 1][1]));
    };
    for(std::size_t i = 0; i < points.size(); ++i)
      if(is_pose(p.m_weights(static_cast<double>(i))))
        p.m_pose_parameters.push_back(static_cast<double>(i));
    return p;
  }

  /// The polyline through the weight vectors `weights` in weight space, with parameter s in
  /// [0, weights.size() - 1]: s = i is weights[i], and s between i and i + 1 the blend
  /// (i + 1 - s) weights[i] + (s - i) weights[i + 1]. An animation given as a sequence of
  /// frames' weights becomes one path through them.
  /// \throws Invalid_input for fewer than 2 weight vectors, vectors of different sizes or
  ///         fewer than 2 weights, or a weight that is not finite.
  static Weight_path through(const std::vector<std::vector<double> >& weights);

  /// The first parameter of the path.
  double begin() const { return m_begin; }
  /// The last parameter of the path.
  double end() const { return m_end; }
  /// The weights at parameter `s` in [`begin()`, `end()`].
  /// \throws Invalid_input if `s` is outside [`begin()`, `end()`] or NaN.
  std::vector<double> weights(double s) const;
  /// The parameters at which the path passes exactly through a pose, in increasing order.
  const std::vector<double>& pose_parameters() const { return m_pose_parameters; }

  /// Whether `w` is the weight vector of a pose: one weight 1, the others 0 (exactly).
  static bool is_pose(const std::vector<double>& w);

private:
  Weight_path() = default;

  static void check_interval(double begin, double end);

  double m_begin = 0, m_end = 1;
  std::function<std::vector<double>(double)> m_weights;
  std::vector<double> m_pose_parameters;
};

/// \ingroup PkgShapeInterpolationRef
/// Times of the precomputation of an `Interpolation_path`.
struct Path_timings
{
  double continuation_ms = 0; ///< the continuations from the anchors (predictor and wedge corrector)
  double anchors_ms = 0;      ///< independent frames at the ends of a path through no pose
  double hierarchy_ms = 0;    ///< the check of the hierarchy's frames against the continuation (and those frames)
  double polish_ms = 0;       ///< the polish: Levenberg-Marquardt near the largest residuals, then vertex sweeps
  double total_ms = 0;        ///< the whole precomputation
};

/// \ingroup PkgShapeInterpolationRef
/// The settings of the precomputation of an `Interpolation_path` (the steps they belong to
/// are those of its description), given as the named parameter `path_settings`. The
/// defaults are the library's; `check()` says whether a set of settings is valid.
struct Path_settings
{
  /// `samples` by default.
  static constexpr std::size_t default_samples = 41;
  /// `polish_solves` by default for a policy that refines with Gauss-Newton solves.
  static constexpr int default_polish_solves = 2;
  /// The most coordinates the samples of a path may hold: `samples` times 3 times the
  /// number of vertices is at most 2^26 (512 MiB of samples; the precomputation's work
  /// arrays add a few times that), checked before any sample is made.
  static constexpr std::size_t max_sample_coordinates = std::size_t(1) << 26;
  /// The most samples of a path of meshes of `number_of_vertices` vertices:
  /// `max_sample_coordinates` / (3 `number_of_vertices`).
  static std::size_t most_samples(std::size_t number_of_vertices)
  {
    return max_sample_coordinates / (3 * (std::max)(std::size_t(1), number_of_vertices));
  }

  /// Evenly spaced samples over the path (step 1); at least 2. The named parameter
  /// `path_samples`, when given, replaces it.
  std::size_t samples = default_samples;
  /// Levenberg-Marquardt solves of the polish per sample (step 5; 0: no polish), at least 0.
  /// Unset: `default_polish_solves` when the policy refines with Gauss-Newton solves (an
  /// enabled `Gauss_newton_refinement` or `Localized_gauss_newton_refinement`, or a
  /// `Selectable_refinement` whose `uses_gauss_newton()`), else 0. The named parameter
  /// `path_polish_solves`, when given, replaces it.
  std::optional<int> polish_solves;
  /// Corrections (`correct()` of the `Refinement` concept) of every continuation step
  /// between two anchors (step 2): few, since the secant prediction is close and the blend
  /// is corrected again. At least 0.
  int continuation_corrections = 1;
  /// Corrections of the second correction of every blended sample (step 3). At least 0.
  int blend_corrections = 2;
  /// Corrections of every continuation step beyond the first and last anchors, where no
  /// blend and no second correction follow (step 3). At least 0.
  int outward_corrections = 4;
  /// Corrections of the hierarchy's frames (step 4). At least 0.
  int hierarchy_corrections = 5;
  /// Weight of the polish's proximal term towards the blended sample (step 5); finite, at
  /// least 0.
  double polish_weight = 1e-4;
  /// Share of the residuals, largest over the whole path first, whose vertices the polish
  /// moves with `polish_rings` rings of neighbours (step 5); in (0, 1].
  double polish_seed_fraction = 0.01;
  /// The most residuals the polish seeds from (step 5; on large meshes the cost of its
  /// factorizations grows faster than the number of movable vertices, while its gain stays
  /// where few residuals are large); at least 1.
  std::size_t polish_largest_seeds = 1000;
  /// Rings of face neighbours added to the polish's seed vertices (step 5); at least 0.
  int polish_rings = 3;
  /// Vertex sweeps of every polished sample after its solves (step 5, only when the polish
  /// runs: `polish_solves` above 0); at least 0.
  int polish_sweeps = 1;
  /// The most vertices a sweep of the polish moves (step 5; on large meshes its gain, like
  /// the solves', stays where few residuals are large); at least 1.
  std::size_t polish_swept_vertices = 4000;
  /// The largest displacement per step added by a switch between two continuations, as a
  /// fraction of the continuations' own step (step 3); positive and finite.
  double transition_rate = 0.2;
  /// The hierarchy's corrected frame at the sample of largest energy must have less than
  /// this share of that sample's energy for the hierarchy's frames to be tried (step 4);
  /// finite, at least 0.
  double hierarchy_energy_ratio = 0.5;
  /// The hierarchy's frames replace a continuation of higher mean energy when their step
  /// ratios (`step_ratios()`) are no larger than the continuation's, or when they are at
  /// most `smooth_rms_step_ratio` and `smooth_largest_step_ratio` (step 4); finite, at
  /// least 1.
  double smooth_rms_step_ratio = 1.5;
  /// See `smooth_rms_step_ratio`.
  double smooth_largest_step_ratio = 2.0;
  /// Share of the way from an anchor towards the hierarchy's frame that predicts the first
  /// continuation step from that anchor (step 2); in [0, 1].
  double first_step_hierarchy_share = 0.5;

  /// \throws Invalid_input naming the first setting outside its range.
  void check() const
  {
    internal::require_at_least("path samples", static_cast<long long>(samples), 2);
    if(polish_solves)
      internal::require_at_least("path polish solves", *polish_solves, 0);
    internal::require_at_least("path continuation corrections", continuation_corrections, 0);
    internal::require_at_least("path blend corrections", blend_corrections, 0);
    internal::require_at_least("path outward corrections", outward_corrections, 0);
    internal::require_at_least("path hierarchy corrections", hierarchy_corrections, 0);
    internal::require_finite_non_negative("path polish weight", polish_weight);
    require(polish_seed_fraction > 0 && polish_seed_fraction <= 1, "path polish seed fraction", "in (0, 1]",
            polish_seed_fraction);
    internal::require_at_least("path polish largest seeds", static_cast<long long>(polish_largest_seeds), 1);
    internal::require_at_least("path polish rings", polish_rings, 0);
    internal::require_at_least("path polish sweeps", polish_sweeps, 0);
    internal::require_at_least("path polish swept vertices", static_cast<long long>(polish_swept_vertices), 1);
    require(transition_rate > 0 && std::isfinite(transition_rate), "path transition rate", "positive and finite",
            transition_rate);
    internal::require_finite_non_negative("path hierarchy energy ratio", hierarchy_energy_ratio);
    require(smooth_rms_step_ratio >= 1 && std::isfinite(smooth_rms_step_ratio), "path smooth rms step ratio",
            "finite and at least 1", smooth_rms_step_ratio);
    require(smooth_largest_step_ratio >= 1 && std::isfinite(smooth_largest_step_ratio),
            "path smooth largest step ratio", "finite and at least 1", smooth_largest_step_ratio);
    require(first_step_hierarchy_share >= 0 && first_step_hierarchy_share <= 1, "path first step hierarchy share",
            "in [0, 1]", first_step_hierarchy_share);
  }

private:
  // Throws "`what` must be `range`, got `value`" unless `valid`.
  static void require(bool valid, const char* what, const char* range, double value)
  {
    if(!valid)
    {
      std::ostringstream message;
      message.precision(17);
      message << what << " must be " << range << ", got " << value;
      throw Invalid_input(message.str());
    }
  }
};

/// \ingroup PkgShapeInterpolationRef
/// A coherent animation path: the frames of a `Multiscale_interpolation` along a
/// `Weight_path`, precomputed at samples that lie on one branch of the minima of the
/// intrinsic energy, so that neighbouring frames never jump between local minima, and then
/// returned at any path parameter (a slider).
///
/// Independent frames (`Multiscale_interpolation::interpolate()`) each pick their own local
/// minimum of the non-convex energy; along an animation neighbouring frames can land in
/// different ones, and a part of the mesh pops. This class instead follows one branch,
/// correcting its predictions with the interpolation's refinement policy
/// (`Multiscale_interpolation::refinement()`, through `correct()` of the `Refinement`
/// concept: for the default policy two wedge iterations with E checked after the last; a
/// policy without `correct()` refines in full). With a policy that is not enabled
/// (`Refinement_method::None`), the samples that are not anchors are the hierarchy's frames
/// (`Multiscale_interpolation::unrefined_frame()`), placed as in step 6; steps 2-5 are left
/// out.
///
/// 1. **Samples.** `Path_settings::samples` parameters evenly spaced over the path (default
///    `Path_settings::default_samples`), with a sample moved onto every parameter at which the path passes
///    through a pose. Those samples are the poses themselves (anchors, exact). A path
///    through no pose gets the independent frames at its two ends as anchors.
/// 2. **Continuation.** From every anchor towards its neighbour anchor (and outwards beyond
///    the first and last anchors), each sample starts from the secant prediction of the two
///    samples before it and is corrected `Path_settings::continuation_corrections` times: a local descent
///    that stays in the basin of its start. The first step, which has no secant, starts
///    from the anchor moved `Path_settings::first_step_hierarchy_share` of the way towards the hierarchy's frame
///    (`Multiscale_interpolation::unrefined_frame()`, rigidly fitted onto the anchor): from
///    the anchor alone, the continuation lags behind the motion for several steps, which
///    shows as an ease-in of its speed.
/// 3. **One branch between two anchors.** Between two anchors there are two continuations,
///    one from each. Where both reach the same minima they agree; where they do not, the
///    result is a blend (1 - b_i) F_i + b_i G_i of the two (rigidly placed) continuations
///    whose weight b goes from 0 at the first anchor to 1 at the second, towards the branch
///    of lower energy at every sample, but never faster than keeps the added displacement
///    per step within `Path_settings::transition_rate` times the natural step: the switch between branches
///    is spread over as many samples as it needs instead of happening in one step. A blend
///    of two branches lies off both, so every blended sample gets `Path_settings::blend_corrections` more
///    corrections, and these are smoothed over neighbouring samples (weights 1/4, 1/2, 1/4)
///    before they are added. Beyond the first and last anchors, where there is no blend to
///    correct, each continuation step gets `Path_settings::outward_corrections` corrections instead.
/// 4. **The hierarchy's branch, where the continuation lags.** A local corrector (the wedge):
///    a motion that turns parts by tens of degrees per step (a tube winding up into a coil)
///    it follows only slowly, and the continuation's energy stays far above the
///    minima, where the hierarchy, which registers whole patches, has no such lag. So the
///    hierarchy's frame (`Multiscale_interpolation::unrefined_frame()`) at the sample of
///    largest energy, corrected `Path_settings::hierarchy_corrections` times, is compared with that
///    sample. When its energy is below `Path_settings::hierarchy_energy_ratio` times the sample's, every
///    sample that is not an anchor gets the hierarchy's frame, corrected alike, instead,
///    but only if those frames have the
///    lower mean energy and step ratios (`step_ratios()` after rigid fits of each frame onto
///    the one before) no larger than the continuation's, or within `Path_settings::smooth_rms_step_ratio`
///    and `Path_settings::smooth_largest_step_ratio`: one branch or the other for the whole path, never a
///    mix.
///    Where the hierarchy's frames pop from one sample to the next, the check keeps the
///    continuation (see \ref md_doc_benchmarks "Benchmarks", "Coherent paths").
/// 5. **Polish** (by default for policies that refine with Gauss-Newton solves, see
///    `Path_settings::polish_solves`). The wedge corrector leaves the energy above the minima where
///    the blended lengths and angles admit no embedding, and most of it sits at few residuals. One set
///    of movable vertices serves the whole path: those of the `Path_settings::polish_seed_fraction` of the
///    residuals that are largest at some sample (at most `Path_settings::polish_largest_seeds` of them),
///    with `Path_settings::polish_rings` rings of neighbours.
///    Every sample gets `Path_settings::polish_solves` Levenberg-Marquardt solves of
///    `Gauss_newton_refinement` on them, with a `Proximal_term` of weight `Path_settings::polish_weight`
///    towards the blended sample. Since every sample accepts or rejects its steps on its own,
///    the corrections are then smoothed over neighbouring samples (weights 1/4, 1/2, 1/4),
///    so that a step taken by one sample only does not show as a jump. Last, every sample gets
///    `Path_settings::polish_sweeps` sweeps of nonlinear Gauss-Seidel on E over the quarter of its
///    vertices whose residuals weigh most, at most `Path_settings::polish_swept_vertices` of them
///    (one damped Gauss-Newton step per vertex, the others held, kept only where it lowers the
///    residuals of that vertex), which remove the high-frequency part of the residuals that the
///    continuation's corrections leave all over the mesh. These are not smoothed: a sweep's
///    correction is the same for the same sample, and it is small.
/// 6. **Placement.** Anchors keep their places (poses exactly; independent frames on the
///    linear blend of the poses). Every other sample is fitted rigidly onto its neighbour,
///    chained from the anchors, and between two anchors the rigid mismatch with which the
///    chain arrives at the second is spread over the samples in proportion to the
///    parameter: no frame turns against its neighbours. (Fitting every frame onto the linear
///    blend instead, as independent frames are placed, turns a frame by a large angle where
///    that fit switches between two near-equal rotations, so that frames whose shapes
///    change smoothly can still jump; see \ref md_doc_benchmarks "Benchmarks", "How the
///    path's settings were chosen".)
///
/// `frame(s)` returns the sample at a sample parameter and, between two samples, the cubic
/// Hermite blend of the four samples around s (each sample's velocity is the difference of
/// its neighbours, one-sided at the path's ends): smooth in s, and costing one pass over the
/// vertices. Unlike a linear blend of two samples, it follows turning parts without
/// shortening them.
///
/// \tparam Interpolation a `Multiscale_interpolation` (any template arguments).
///
/// Thread safety: after construction every member function is `const` and may be called
/// from several threads at once. With a parallel concurrency tag of the interpolation
/// (`CGAL::Parallel_tag`, TBB) the precomputation runs its independent parts in parallel:
/// the two continuations between anchors and the two outwards, the blended samples'
/// corrections, the hierarchy's frames and the polish of the samples; the samples are the
/// same as sequentially, bit for bit. Every continuation (one sequence of corrected frames)
/// has its own `Continuation` of the refinement policy.
template <class Interpolation>
class Interpolation_path
{
public:
  /// Samples of a path when neither `Path_settings::samples` nor the named parameter
  /// `path_samples` say otherwise (`Path_settings::default_samples`).
  static constexpr std::size_t default_samples = Path_settings::default_samples;
  /// The refinement policy of the interpolation, whose corrections the path makes.
  typedef typename Interpolation::Refinement_policy Refinement_policy;

  /// Precomputes the frames of `interpolation` along `path`.
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{path_settings}
  ///     \cgalParamDescription{the settings of the precomputation}
  ///     \cgalParamType{`Path_settings`}
  ///     \cgalParamDefault{`Path_settings()`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{path_samples}
  ///     \cgalParamDescription{number of evenly spaced samples over the path (replaces
  ///       `Path_settings::samples`)}
  ///     \cgalParamType{`std::size_t`, at least 2}
  ///     \cgalParamDefault{`Path_settings::samples`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{path_polish_solves}
  ///     \cgalParamDescription{Levenberg-Marquardt solves polishing every sample, 0: no polish
  ///       (replaces `Path_settings::polish_solves`)}
  ///     \cgalParamType{`int`, at least 0}
  ///     \cgalParamDefault{`Path_settings::polish_solves`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{progress}
  ///     \cgalParamDescription{told the share of the precomputation done, in [0, 1], as its
  ///       samples are continued, checked against the hierarchy's frames and polished:
  ///       each share larger than the one before, one call at a time (from the threads of the
  ///       precomputation), the last with 1 when the precomputation ends; an exception it
  ///       throws ends the precomputation}
  ///     \cgalParamType{a callable `void(double)`}
  ///     \cgalParamDefault{none}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Invalid_input if the path's weights do not match the poses (one per pose,
  ///         summing to 1) at a sample, a setting is outside its range (`Path_settings::check()`),
  ///         or the samples would hold more than `Path_settings::max_sample_coordinates`.
  /// \throws Numerical_failure if a sample cannot be made finite.
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  Interpolation_path(const Interpolation& interpolation, const Weight_path& path,
                     const NamedParameters& np = CGAL::parameters::default_values())
    : m_interpolation(&interpolation), m_path(path), m_settings(settings_of(interpolation, np))
  {
    Stopwatch total;
    place_sample_parameters(m_settings.samples);
    internal::Progress_report progress = internal::progress_report_of(np);
    m_progress = progress.is_active() ? &progress : nullptr;
    compute_samples();
    m_progress = nullptr;
    progress.finish();
    m_timings.total_ms = total.lap();
  }

  /// The path.
  const Weight_path& path() const { return m_path; }
  /// The parameters of the samples, increasing, from `path().begin()` to `path().end()`.
  const std::vector<double>& sample_parameters() const { return m_parameters; }
  /// The samples' positions (one matrix per sample, one row per vertex).
  const std::vector<Point_matrix>& samples() const { return m_samples; }
  /// The pose weights of every sample.
  const std::vector<std::vector<double> >& sample_weights() const { return m_weights; }
  /// Times of the precomputation.
  const Path_timings& timings() const { return m_timings; }
  /// The settings of the precomputation, `Path_settings::polish_solves` set.
  const Path_settings& settings() const { return m_settings; }
  /// The Levenberg-Marquardt solves of the polish per sample (step 5; 0: no polish).
  int polish_solves() const { return *m_settings.polish_solves; }

  /// The frame at path parameter `s`: the sample at a sample parameter, else the cubic
  /// Hermite blend of the samples around s (see the class's documentation).
  /// \throws Invalid_input if `s` is not finite or lies outside [`path().begin()`, `path().end()`].
  Point_matrix frame(double s) const
  {
    std::size_t i;
    double u;
    locate(s, i, u);
    if(u == 0)
      return m_samples[i];
    // Velocities m_i = (p_{i+1} - p_l) / (s_{i+1} - s_l) and m_{i+1} = (p_r - p_i) / (s_r - s_i)
    // with l = i - 1 and r = i + 2 where they exist (else i and i + 1).
    const std::size_t l = i > 0 ? i - 1 : i, r = i + 2 < m_samples.size() ? i + 2 : i + 1;
    const double h = m_parameters[i + 1] - m_parameters[i];
    const double tangent_i = h / (m_parameters[i + 1] - m_parameters[l]);
    const double tangent_next = h / (m_parameters[r] - m_parameters[i]);
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    Point_matrix x = (h00 - h11 * tangent_next) * m_samples[i] + (h01 + h10 * tangent_i) * m_samples[i + 1];
    x += (h11 * tangent_next) * m_samples[r];
    x -= (h10 * tangent_i) * m_samples[l];
    return x;
  }

  /// The frames at the parameters `s`, in order. \throws Invalid_input as `frame()`.
  std::vector<Point_matrix> frames(const std::vector<double>& s) const
  {
    std::vector<Point_matrix> out;
    out.reserve(s.size());
    for(double x : s)
      out.push_back(frame(x));
    return out;
  }

  /// The frames at `n` evenly spaced parameters from `path().begin()` to `path().end()`
  /// (both included). \throws Invalid_input if n < 2.
  std::vector<Point_matrix> frames(std::size_t n) const { return frames(evenly_spaced_parameters(n)); }

  /// `n` evenly spaced parameters from `path().begin()` to `path().end()`, both included
  /// exactly. \throws Invalid_input if n < 2.
  std::vector<double> evenly_spaced_parameters(std::size_t n) const
  {
    if(n < 2)
      throw Invalid_input("a path needs at least 2 frames, got " + std::to_string(n));
    return internal::evenly_spaced(m_path.begin(), m_path.end(), n);
  }

private:
  typedef std::vector<Point_matrix> Branch;

  // The settings of `np` (path_settings, path_samples and path_polish_solves, in that
  // order), the polish's solves set, checked.
  template <class NamedParameters>
  static Path_settings settings_of(const Interpolation& interpolation, const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Path_settings settings = choose_parameter(get_parameter(np, internal_np::path_settings), Path_settings());
    settings.samples = choose_parameter(get_parameter(np, internal_np::path_samples), settings.samples);
    if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::path_polish_solves_t>::value)
      settings.polish_solves = get_parameter(np, internal_np::path_polish_solves);
    if(!settings.polish_solves)
      settings.polish_solves =
        internal::uses_gauss_newton(interpolation.refinement()) ? Path_settings::default_polish_solves : 0;
    settings.check();
    const std::size_t most = Path_settings::most_samples(interpolation.number_of_vertices());
    if(settings.samples > most)
      throw Invalid_input("path samples: " + std::to_string(settings.samples) + " samples of " +
                          std::to_string(interpolation.number_of_vertices()) + " vertices exceed the bound of 2^26 " +
                          "sample coordinates; at most " + std::to_string(most) + " samples");
    return settings;
  }

  // The continuation of the refinement policy for one sequence of corrected frames (its
  // corrections may keep data from one frame of the sequence to the next).
  typedef internal::Refinement_continuation<Refinement_policy> Continuation;

  // Calls f(i) for i < n, in parallel when the interpolation's concurrency tag says so.
  template <class Function>
  static void for_each_index(std::size_t n, const Function& f)
  {
    internal::for_each_index<typename Interpolation::Concurrency_tag>(n, f);
  }

  // Calls first() and second(), at once when the interpolation's concurrency tag says so.
  template <class First, class Second>
  static void run_both(const First& first, const Second& second)
  {
    for_each_index(2, [&](std::size_t k) {
      if(k == 0)
        first();
      else
        second();
    });
  }

  // What the precomputation works with and the path does not keep: the samples' checked
  // weights and blended targets, and new continuations of the interpolation's refinement
  // policy. Like the interpolation's pipeline, it works in normalised units (the
  // interpolation's normalised members); the samples are brought back to the poses' units.
  struct Work
  {
    explicit Work(const Interpolation& interpolation) : m_interpolation(&interpolation) {}
    // A new continuation, for one sequence of corrected frames in one thread.
    Continuation continuation() const
    {
      return Continuation(m_interpolation->refinement(), m_interpolation->refinement_state());
    }
    std::vector<Checked_weights> weights;
    std::vector<Intrinsic_targets> targets;

  private:
    const Interpolation* m_interpolation;
  };

  // Evenly spaced parameters, the nearest inner one not yet moved moved onto every pose
  // parameter inside the path (added when there is none left); the path's ends stay.
  void place_sample_parameters(std::size_t n)
  {
    m_parameters = evenly_spaced_parameters(n);
    std::vector<char> moved(n, 0);
    moved.front() = moved.back() = 1;
    for(double p : m_path.pose_parameters())
    {
      if(p == m_path.begin() || p == m_path.end())
        continue;
      std::size_t nearest = n;
      for(std::size_t i = 0; i < n; ++i)
        if(!moved[i] && (nearest == n || std::abs(m_parameters[i] - p) < std::abs(m_parameters[nearest] - p)))
          nearest = i;
      if(nearest == n)
        m_parameters.push_back(p);
      else
      {
        m_parameters[nearest] = p;
        moved[nearest] = 1;
      }
    }
    std::sort(m_parameters.begin(), m_parameters.end());
    m_parameters.erase(std::unique(m_parameters.begin(), m_parameters.end()), m_parameters.end());
  }

  void locate(double s, std::size_t& i, double& u) const
  {
    if(!std::isfinite(s) || s < m_path.begin() || s > m_path.end())
      throw Invalid_input("path parameter " + internal::key_number(s) + " lies outside [" +
                          internal::key_number(m_path.begin()) + ", " + internal::key_number(m_path.end()) + "]");
    const auto after = std::upper_bound(m_parameters.begin(), m_parameters.end(), s);
    i = after == m_parameters.begin() ? 0 : static_cast<std::size_t>(after - m_parameters.begin()) - 1;
    if(i + 1 >= m_parameters.size())
    {
      i = m_parameters.size() - 1;
      u = 0;
      return;
    }
    u = (s - m_parameters[i]) / (m_parameters[i + 1] - m_parameters[i]);
  }

  void compute_samples()
  {
    const Interpolation& interp = *m_interpolation;
    const std::size_t n = m_parameters.size();
    m_weights.resize(n);
    Work work(interp);
    work.targets.resize(n);
    for(std::size_t i = 0; i < n; ++i)
    {
      m_weights[i] = m_path.weights(m_parameters[i]);
      work.weights.emplace_back(m_weights[i], interp.number_of_poses());
      work.targets[i] = interp.normalised_targets(work.weights[i]);
    }

    // Anchors, kept as they are: the samples at poses, exact; a path through no pose gets
    // the independent frames of its ends.
    std::vector<std::size_t> anchors;
    m_samples.assign(n, Point_matrix());
    std::vector<char> pinned(n, 0);
    for(std::size_t i = 0; i < n; ++i)
      if(Weight_path::is_pose(m_weights[i]))
      {
        m_samples[i] = interp.normalised_frame(work.weights[i]); // the pose
        pinned[i] = 1;
        anchors.push_back(i);
      }
    Stopwatch clock;
    if(anchors.empty())
    {
      for(std::size_t i : {std::size_t(0), n - 1})
      {
        m_samples[i] = interp.normalised_frame(work.weights[i]);
        pinned[i] = 1;
      }
      anchors = {0, n - 1};
      m_timings.anchors_ms = clock.lap();
    }

    const std::size_t continued = continued_samples(anchors);
    if(m_progress)
      m_progress->begin(interp.refinement().is_enabled()
                          ? continued + n + (polish_solves() > 0 ? n - anchors.size() : 0)
                          : n - anchors.size());
    if(interp.refinement().is_enabled())
    {
      // Continuations: outwards beyond the first and last anchors, both ways between anchors.
      run_both([&] { continue_branch(work, m_samples, anchors.front(), 0, m_settings.outward_corrections); },
               [&] { continue_branch(work, m_samples, anchors.back(), n - 1, m_settings.outward_corrections); });
      for(std::size_t a = 0; a + 1 < anchors.size(); ++a)
        join(work, anchors[a], anchors[a + 1]);
      m_timings.continuation_ms = clock.lap();
      follow_the_hierarchy_where_it_is_better(work, pinned);
      if(m_progress)
        m_progress->advance_to(continued + n);
      m_timings.hierarchy_ms = clock.lap();
      if(polish_solves() > 0)
      {
        polish(work, pinned);
        m_timings.polish_ms = clock.lap();
      }
    }
    else
    {
      // Without refinement, the hierarchy's frames, placed as the continued ones are.
      for(std::size_t i = 0; i < n; ++i)
        if(!pinned[i])
        {
          m_samples[i] = interp.normalised_unrefined_frame(work.weights[i]);
          advance_progress();
        }
      m_timings.hierarchy_ms = clock.lap();
    }
    place_coherently(anchors);
    for(std::size_t i = 0; i < n; ++i)
    {
      m_samples[i] = interp.in_pose_units(std::move(m_samples[i]));
      if(!m_samples[i].allFinite())
        throw Numerical_failure("the path's sample at parameter " + internal::key_number(m_parameters[i]) +
                                " is not finite");
    }
  }

  // x corrected towards sample i's targets by `corrections` corrections of `continuation`.
  void correct(Continuation& continuation, const Work& work, std::size_t i, Point_matrix& x, int corrections) const
  {
    for(int k = 0; k < corrections; ++k)
    {
      throw_if_cancelled();
      continuation.correct(m_interpolation->connectivity(), work.targets[i], x);
    }
  }

  // The hierarchy's frame of sample i, corrected `hierarchy_corrections` times.
  Point_matrix corrected_hierarchy_frame(const Work& work, std::size_t i) const
  {
    Point_matrix x = m_interpolation->normalised_unrefined_frame(work.weights[i]);
    Continuation continuation = work.continuation();
    correct(continuation, work, i, x, m_settings.hierarchy_corrections);
    return x;
  }

  // Each frame of `branch` rigidly fitted onto the fitted one before it.
  static Branch chained(Branch branch)
  {
    for(std::size_t i = 1; i < branch.size(); ++i)
      branch[i] = best_rigid_motion(branch[i], branch[i - 1]).transformed(branch[i]);
    return branch;
  }

  // Replaces the samples that are not pinned by the hierarchy's corrected frames when the
  // continuation lags behind them (see the class's documentation, step 4).
  void follow_the_hierarchy_where_it_is_better(const Work& work, const std::vector<char>& pinned)
  {
    const Triangle_connectivity& c = m_interpolation->connectivity();
    const std::size_t n = m_parameters.size();
    std::vector<double> energy(n, 0.);
    for_each_index(n, [&](std::size_t i) {
      if(!pinned[i])
        energy[i] = intrinsic_energy(c, work.targets[i], m_samples[i]);
    });
    std::size_t worst = n;
    for(std::size_t i = 0; i < n; ++i)
      if(!pinned[i] && (worst == n || energy[i] > energy[worst]))
        worst = i;
    if(worst == n || n < 3)
      return;
    Branch hierarchy(m_samples);
    hierarchy[worst] = corrected_hierarchy_frame(work, worst);
    advance_progress();
    double e_hierarchy = intrinsic_energy(c, work.targets[worst], hierarchy[worst]);
    if(!(e_hierarchy < m_settings.hierarchy_energy_ratio * energy[worst]))
      return;
    std::vector<double> hierarchy_energy(n, 0.);
    for_each_index(n, [&](std::size_t i) {
      if(pinned[i] || i == worst)
        return;
      hierarchy[i] = corrected_hierarchy_frame(work, i);
      hierarchy_energy[i] = intrinsic_energy(c, work.targets[i], hierarchy[i]);
      advance_progress();
    });
    double e_continuation = energy[worst];
    for(std::size_t i = 0; i < n; ++i)
      if(!pinned[i] && i != worst)
      {
        e_hierarchy += hierarchy_energy[i];
        e_continuation += energy[i];
      }
    const Step_ratios ours = step_ratios(chained(m_samples)), theirs = step_ratios(chained(hierarchy));
    const bool smooth = (theirs.rms <= ours.rms && theirs.largest <= ours.largest) ||
                        (theirs.rms <= m_settings.smooth_rms_step_ratio &&
                         theirs.largest <= m_settings.smooth_largest_step_ratio);
    if(e_hierarchy < e_continuation && smooth)
      m_samples.swap(hierarchy);
  }

  // Levenberg-Marquardt on one set of vertices for the whole path: those near the largest
  // residuals of any sample. Every sample's correction is computed on its own, then
  // smoothed over its neighbours' (zero at pinned samples), so that a step that one sample
  // rejects and its neighbours take does not show as a jump.
  void polish(const Work& work, const std::vector<char>& pinned)
  {
    const Triangle_connectivity& c = m_interpolation->connectivity();
    const std::size_t n = m_parameters.size();
    Eigen::VectorXd largest; // the largest residuals (a maximum: the same in any order)
    std::mutex merge;
    for_each_index(n, [&](std::size_t i) {
      if(pinned[i])
        return;
      const Eigen::VectorXd r = internal::intrinsic_residuals(c, work.targets[i], m_samples[i]).cwiseAbs();
      const std::lock_guard<std::mutex> lock(merge);
      largest = largest.size() == 0 ? r : Eigen::VectorXd(largest.cwiseMax(r));
    });
    if(largest.size() == 0)
      return;
    const Gauss_newton_refinement gauss_newton(polish_solves(), Gauss_newton_refinement::default_tolerance);
    const std::vector<bool> movable =
      internal::vertices_near_largest_residuals(c, largest, m_settings.polish_seed_fraction, m_settings.polish_rings,
                                                m_settings.polish_largest_seeds);
    const Gauss_newton_refinement::State state = gauss_newton.prepare(c, movable);
    std::vector<Point_matrix> correction(n);
    for_each_index(n, [&](std::size_t i) {
      correction[i] = Point_matrix::Zero(m_samples[i].rows(), 3);
      if(pinned[i])
        return;
      Point_matrix x = m_samples[i];
      Proximal_term proximal;
      proximal.center = &m_samples[i];
      proximal.weight = m_settings.polish_weight;
      gauss_newton.refine(state, c, work.targets[i], x, polish_solves(), proximal);
      correction[i] = x - m_samples[i];
      advance_progress();
    });
    for(std::size_t i = 0; i < n; ++i)
      if(!pinned[i])
        m_samples[i] += smoothed(correction, i);
    sweep_vertices(work, pinned);
  }

  // The polish's last part: `Path_settings::polish_sweeps` vertex sweeps of every sample but
  // the pinned ones.
  void sweep_vertices(const Work& work, const std::vector<char>& pinned)
  {
    if(m_settings.polish_sweeps == 0)
      return;
    const internal::Vertex_sweep sweep(m_interpolation->connectivity());
    for_each_index(m_parameters.size(), [&](std::size_t i) {
      if(pinned[i])
        return;
      throw_if_cancelled();
      for(int s = 0; s < m_settings.polish_sweeps; ++s)
        sweep.sweep(work.targets[i], m_samples[i], m_settings.polish_swept_vertices);
    });
  }

  // Correction i smoothed over its neighbours with weights 1/4, 1/2, 1/4 (at either end of
  // `corrections`, the missing neighbour's weight goes to i).
  static Point_matrix smoothed(const std::vector<Point_matrix>& corrections, std::size_t i)
  {
    const Point_matrix& before = i > 0 ? corrections[i - 1] : corrections[i];
    const Point_matrix& after = i + 1 < corrections.size() ? corrections[i + 1] : corrections[i];
    return 0.25 * before + 0.5 * corrections[i] + 0.25 * after;
  }

  // Places the samples without turning them from one to the next: each sample gets the
  // rigid motion that best fits it onto its placed neighbour, chained from the anchors
  // (which keep their places: exact poses, or independent frames placed on the linear
  // blend). Between two anchors the chain from the first arrives at the second with some
  // rigid mismatch; each sample between them takes the share (s - s_a) / (s_b - s_a) of
  // it (the rotation's angle scaled about the sample's centroid, the translation scaled),
  // so that the chain ends exactly on the second anchor. Placing every sample onto the
  // linear blend of the poses instead turns a frame by a large angle where the fit onto
  // that blend (which can be far from any pose) switches between two near-equal rotations.
  void place_coherently(const std::vector<std::size_t>& anchors)
  {
    const std::size_t n = m_parameters.size();
    auto fit_onto = [&](std::size_t i, std::size_t j) {
      m_samples[i] = best_rigid_motion(m_samples[i], m_samples[j]).transformed(m_samples[i]);
    };
    for(std::size_t i = anchors.front(); i-- > 0;)
      fit_onto(i, i + 1);
    for(std::size_t i = anchors.back() + 1; i < n; ++i)
      fit_onto(i, i - 1);
    for(std::size_t k = 0; k + 1 < anchors.size(); ++k)
    {
      const std::size_t a = anchors[k], b = anchors[k + 1];
      if(b <= a + 1)
        continue;
      for(std::size_t i = a + 1; i < b; ++i)
        fit_onto(i, i - 1);
      // The mismatch: the motion from the chained place of the anchor b onto its place.
      const Point_matrix chained = best_rigid_motion(m_samples[b], m_samples[b - 1]).transformed(m_samples[b]);
      const Rigid_motion mismatch = best_rigid_motion(chained, m_samples[b]);
      const Eigen::AngleAxisd turn(mismatch.rotation);
      const Eigen::RowVector3d from = chained.colwise().mean(), to = m_samples[b].colwise().mean();
      for(std::size_t i = a + 1; i < b; ++i)
      {
        const double u = (m_parameters[i] - m_parameters[a]) / (m_parameters[b] - m_parameters[a]);
        const Eigen::Matrix3d R = Eigen::AngleAxisd(u * turn.angle(), turn.axis()).toRotationMatrix();
        const Eigen::RowVector3d centroid = m_samples[i].colwise().mean();
        m_samples[i] = ((m_samples[i].rowwise() - centroid) * R.transpose()).rowwise() + (centroid + u * (to - from));
      }
    }
  }

  // Sample i continued from the samples `previous` (next to i) and `before` (next to
  // `previous`, or an invalid index) of `branch`, corrected `corrections` times.
  Point_matrix continued(Continuation& continuation, const Work& work, const Branch& branch, std::size_t i,
                         std::size_t previous, std::size_t before, int corrections) const
  {
    Point_matrix x = branch[previous];
    if(before < branch.size())
    {
      // Secant prediction in the parameter.
      const double h = m_parameters[i] - m_parameters[previous], g = m_parameters[previous] - m_parameters[before];
      x += (h / g) * (branch[previous] - branch[before]);
    }
    else
    {
      // The first step from an anchor has no secant: it goes `first_step_hierarchy_share` of
      // the way towards the hierarchy's frame, rigidly fitted onto the anchor.
      const Point_matrix h = m_interpolation->normalised_unrefined_frame(work.weights[i]);
      x += m_settings.first_step_hierarchy_share * (best_rigid_motion(h, x).transformed(h) - x);
    }
    correct(continuation, work, i, x, corrections);
    return x;
  }

  // Continues `branch` from its sample `from` (given) to its sample `to`, one sample at a
  // time (see continued()).
  void continue_branch(const Work& work, Branch& branch, std::size_t from, std::size_t to, int corrections) const
  {
    const bool up = to > from;
    Continuation continuation = work.continuation();
    for(std::size_t i = from; i != to;)
    {
      const std::size_t previous = i;
      i = up ? i + 1 : i - 1;
      const std::size_t before = previous == from ? branch.size() : up ? previous - 1 : previous + 1;
      branch[i] = continued(continuation, work, branch, i, previous, before, corrections);
      advance_progress();
    }
  }

  // The samples that the continuations make (step 2) for `anchors`: those beyond the first
  // and last anchors once, those between two anchors three times (two continuations and
  // their blend's correction).
  std::size_t continued_samples(const std::vector<std::size_t>& anchors) const
  {
    std::size_t count = anchors.front() + (m_parameters.size() - 1 - anchors.back());
    for(std::size_t a = 0; a + 1 < anchors.size(); ++a)
      count += 3 * (anchors[a + 1] - anchors[a] - 1);
    return count;
  }

  // One more unit of the precomputation's work is done (see the named parameter `progress`).
  void advance_progress() const
  {
    if(m_progress)
      m_progress->advance();
  }

  // The samples strictly between anchors a < b: one branch from the two continuations.
  void join(const Work& work, std::size_t a, std::size_t b)
  {
    if(b <= a + 1)
      return;
    const std::size_t n = m_parameters.size();
    Branch forward(n), backward(n);
    forward[a] = m_samples[a];
    backward[b] = m_samples[b];
    run_both([&] { continue_branch(work, forward, a, b, m_settings.continuation_corrections); },
             [&] { continue_branch(work, backward, b, a, m_settings.continuation_corrections); });
    for_each_index(b - a + 1, [&](std::size_t k) {
      const std::size_t i = a + k;
      const Point_matrix linear = m_interpolation->normalised_linear_blend(work.weights[i]);
      forward[i] = best_rigid_motion(forward[i], linear).transformed(forward[i]);
      backward[i] = best_rigid_motion(backward[i], linear).transformed(backward[i]);
    });
    const std::vector<double> weight = transition_weights(work, forward, backward, a, b);
    // The blend of two branches lies off both: each blended sample is corrected once more,
    // and the corrections are smoothed over neighbouring samples (none at the anchors), so
    // that a sample whose correction slides further than its neighbours' does not jump.
    std::vector<Point_matrix> correction(b - a + 1);
    correction.front() = correction.back() = Point_matrix::Zero(m_samples[a].rows(), 3);
    for_each_index(b - a - 1, [&](std::size_t k) {
      const std::size_t i = a + 1 + k;
      m_samples[i] = (1 - weight[i - a]) * forward[i] + weight[i - a] * backward[i];
      Point_matrix x = m_samples[i];
      Continuation continuation = work.continuation();
      correct(continuation, work, i, x, m_settings.blend_corrections);
      correction[i - a] = x - m_samples[i];
      advance_progress();
    });
    for(std::size_t i = a + 1; i < b; ++i)
      m_samples[i] += smoothed(correction, i - a);
  }


  // The blend weights b (0 at a, 1 at b) of the backward continuation: towards the branch of
  // lower energy at each sample, changing per step by at most the rate that keeps the added
  // displacement within `transition_rate` times the continuations' own step.
  std::vector<double> transition_weights(const Work& work, const Branch& forward, const Branch& backward,
                                         std::size_t a, std::size_t b) const
  {
    const Triangle_connectivity& c = m_interpolation->connectivity();
    const std::size_t m = b - a; // steps
    std::vector<double> target(m + 1, 0.), rate(m);
    target[m] = 1;
    for_each_index(m - 1, [&](std::size_t j) {
      const std::size_t i = a + 1 + j;
      if(intrinsic_energy(c, work.targets[i], backward[i]) < intrinsic_energy(c, work.targets[i], forward[i]))
        target[j + 1] = 1;
    });
    for_each_index(m, [&](std::size_t k) {
      const std::size_t i = a + k;
      const Point_matrix df = forward[i + 1] - forward[i], db = backward[i + 1] - backward[i];
      const Point_matrix g0 = backward[i] - forward[i], g1 = backward[i + 1] - forward[i + 1];
      const double gap_rms = (std::max)(internal::rms_norm(g0), internal::rms_norm(g1));
      const double gap_max = (std::max)(internal::largest_norm(g0), internal::largest_norm(g1));
      const double step_rms = (std::min)(internal::rms_norm(df), internal::rms_norm(db));
      const double step_max = (std::min)(internal::largest_norm(df), internal::largest_norm(db));
      double r = std::numeric_limits<double>::infinity();
      if(gap_rms > 0)
        r = (std::min)(r, m_settings.transition_rate * step_rms / gap_rms);
      if(gap_max > 0)
        r = (std::min)(r, m_settings.transition_rate * step_max / gap_max);
      rate[k] = r;
    });
    // Capacity: the weight can rise from 0 by at most the summed rates so far, and must still
    // reach 1 with the rates left.
    std::vector<double> up(m + 1, 0.), left(m + 1, 0.);
    for(std::size_t k = 0; k < m; ++k)
      up[k + 1] = up[k] + rate[k];
    for(std::size_t k = m; k-- > 0;)
      left[k] = left[k + 1] + rate[k];
    std::vector<double> w(m + 1);
    if(!(up[m] >= 1))
    {
      // Not enough samples for a switch at the allowed rate: spread it over the whole span,
      // in proportion to the rates.
      for(std::size_t k = 0; k <= m; ++k)
        w[k] = up[m] > 0 && std::isfinite(up[m]) ? up[k] / up[m] : static_cast<double>(k) / static_cast<double>(m);
      return w;
    }
    for(std::size_t k = 0; k <= m; ++k)
      w[k] = (std::min)((std::min)(1., up[k]), (std::max)((std::max)(0., 1 - left[k]), target[k]));
    for(std::size_t k = 1; k <= m; ++k)
      w[k] = (std::min)(w[k], w[k - 1] + rate[k - 1]);
    for(std::size_t k = m; k-- > 0;)
      w[k] = (std::max)(w[k], w[k + 1] - rate[k]);
    w[0] = 0;
    w[m] = 1;
    return w;
  }

  const Interpolation* m_interpolation;
  Weight_path m_path;
  Path_settings m_settings;
  std::vector<double> m_parameters;
  std::vector<std::vector<double> > m_weights;
  std::vector<Point_matrix> m_samples;
  Path_timings m_timings;
  internal::Progress_report* m_progress = nullptr; // during the precomputation only
};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Shape_space/impl/Interpolation_path_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_SHAPE_SPACE_INTERPOLATION_PATH_H
