// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SHAPE_SPACE_INTERPOLATION_CURSOR_H
#define SHAPE_INTERPOLATION_SHAPE_SPACE_INTERPOLATION_CURSOR_H

/// \file Interpolation_cursor.h
/// A live position in the shape space of any number of poses: frames continued from one
/// weight vector to the next, as under a dragged slider.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Intrinsic/Pose_weights.h>
#include <Shape_interpolation/Intrinsic/internal/Displacement_norms.h>
#include <Shape_interpolation/Mesh/Point_matrix.h>
#include <Shape_interpolation/Mesh/internal/Power_of_two_scaling.h>
#include <Shape_interpolation/Refinement/internal/Refinement_continuation.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// A live position in the shape space of the poses of a `Multiscale_interpolation`: the
/// frame at the weights of the last `move_to()`, continued from the frame before, so that a
/// slider dragged over the weights moves the mesh at interactive cost and along one branch
/// of the minima of the intrinsic energy (neighbouring weights never pop between minima).
///
/// - **A move** (`move_to()` to weights that differ from the last ones by at most
///   `jump_distance()` in every weight) predicts the frame from the last ones (the
///   least-squares combination of the last frames' differences that best reproduces the
///   change of the weights: a secant step) and corrects the prediction with the
///   interpolation's refinement policy (`correct()` of the `Refinement` concept; for the
///   default policy two wedge iterations).
///   A policy that is not enabled (`Refinement_method::None`) gets the hierarchy's frame
///   (`Multiscale_interpolation::unrefined_frame()`) instead, rigidly fitted onto the last
///   frame.
/// - **A jump** (the first `move_to()`, and one farther than `jump_distance()`) follows no
///   branch from the last frame: it returns the independent frame
///   `Multiscale_interpolation::interpolate()` of the weights, settled (`is_settled()`).
///   The moves after it continue from the start that frame's refinement ran from
///   (`Multiscale_interpolation::interpolate_with_start()`), corrected `jump_corrections`
///   times by the policy at the jump's weights, and release the difference to the
///   independent frame as after `settle()`; with a policy that has no `correct()` they
///   continue from the independent frame itself. The first move after the jump makes these
///   corrections, so that a jump costs one independent frame and that move costs
///   `jump_corrections` corrections more than the others.
/// - **`settle()`** (what an application calls when the slider rests) gives the current
///   weights their independent frame, `Multiscale_interpolation::interpolate()`, rigidly
///   fitted onto the current frame: a settled frame has the energy of the independent frame
///   (up to rounding), whichever branch the moves followed. For a policy that is not enabled
///   the current frame is the hierarchy's already and stays as it is.
///   The moves keep continuing from the frames of their own corrections (whose fixed points
///   lie above the refined minima: a move from a refined frame would relax towards them at
///   once, a pop), and release the settled frame's correction (the settled frame minus the
///   moves' frame there) gradually: each move releases `release_rate` times its own step
///   (root mean square and largest vertex displacement, the smaller share) of it, and at
///   least 1 / `release_moves` of it, so that the frames after a rest do not jump back at
///   once (also when the independent frame lies on another branch than the moves) and the
///   release ends within `release_moves` moves.
///
/// Weights outside [0, 1] extrapolate, as for `Multiscale_interpolation::interpolate()`.
/// Frames are in the poses' units and vertex order; their placement follows the frames
/// before them (continued frames are not placed on the linear blend of the poses again).
///
/// \tparam Interpolation a `Multiscale_interpolation` (any template arguments).
///
/// Thread safety: a cursor is used by one thread at a time; several cursors, in several
/// threads, may share one interpolation, which must outlive them.
template <class Interpolation>
class Interpolation_cursor
{
public:
  /// The refinement policy of the interpolation.
  typedef typename Interpolation::Refinement_policy Refinement_policy;

  /// The share of a remembered step's weight change that must be orthogonal to the newer
  /// steps' for the prediction of a move to use it (see the class description).
  static constexpr double independent_step_share = 0.5;
  /// The policy's corrections of a jump's refinement start, from which the moves after the
  /// jump continue.
  static constexpr int jump_corrections = 1;
  /// The largest displacement per move added by releasing a settled frame's correction, as a
  /// fraction of the move's own step, unless `release_moves` needs more (see the class
  /// description).
  static constexpr double release_rate = 0.1;
  /// The most moves over which a settled frame's correction is released.
  static constexpr int release_moves = 20;
  /// `jump_distance()` when the constructor is not given one.
  static constexpr double default_jump_distance = 0.25;

  /// A cursor on `interpolation`, with no frame yet: the first `move_to()` is a jump.
  /// \param interpolation the interpolation the cursor moves in (not copied: it must outlive
  ///        the cursor).
  /// \param jump_distance the largest change of any weight that `move_to()` continues.
  /// \throws Invalid_input if `jump_distance` is not positive or is NaN.
  explicit Interpolation_cursor(const Interpolation& interpolation, double jump_distance = default_jump_distance)
    : m_interpolation(&interpolation), m_jump_distance(jump_distance),
      m_continuation(interpolation.refinement(), interpolation.refinement_state())
  {
    if(!(jump_distance > 0))
      throw Invalid_input("the jump distance of a cursor must be positive, got " +
                          internal::exact_number(jump_distance));
  }

  /// The largest change of any weight that `move_to()` continues from the last frame.
  double jump_distance() const { return m_jump_distance; }
  /// Whether the cursor has a frame (after its first `move_to()`).
  bool has_frame() const { return !m_at.weights.empty(); }
  /// The weights of the current frame (empty before the first `move_to()`).
  const std::vector<double>& weights() const { return m_at.weights; }
  /// Whether the current frame was made by `settle()` or a jump since the last move.
  bool is_settled() const { return m_at.settled; }

  /// The current frame. \throws Invalid_input before the first `move_to()`.
  const Point_matrix& frame() const
  {
    if(!has_frame())
      throw Invalid_input("the cursor has no frame yet: call move_to() first");
    return m_at.frame;
  }

  /// Moves the cursor to `weights` and returns the frame there (see the class description).
  /// When it throws, the cursor is as it was before the call.
  /// \throws Invalid_input if the weights do not match the poses or do not sum to 1.
  /// \throws Numerical_failure if the frame cannot be made finite.
  const Point_matrix& move_to(const std::vector<double>& weights)
  {
    const Checked_weights checked(weights, m_interpolation->number_of_poses());
    if(!has_frame() || distance(weights, m_at.weights) > m_jump_distance)
      return unchanged_on_throw([&]() -> const Point_matrix& { return jump(checked); });
    if(weights == m_at.weights)
      return m_at.frame;
    if(m_at.deferred_corrections > 0)
      return unchanged_on_throw([&]() -> const Point_matrix& {
        make_deferred_corrections();
        return continue_with(checked, m_at.x + predicted_change(weights));
      });
    if(m_interpolation->refinement().is_enabled())
      return continue_with(checked, m_at.x + predicted_change(weights));
    Point_matrix x = m_interpolation->normalised_unrefined_frame(checked);
    return advance(weights, best_rigid_motion(x, m_at.x).transformed(x));
  }

  /// Refines the current frame in full with the interpolation's refinement policy (nothing
  /// when it is settled already) and returns it. When it throws, the cursor is as it was.
  /// \throws Invalid_input before the first `move_to()`.
  /// \throws Numerical_failure if the frame cannot be made finite.
  const Point_matrix& settle()
  {
    if(!has_frame())
      throw Invalid_input("the cursor has no frame to settle: call move_to() first");
    if(m_at.settled)
      return m_at.frame;
    if(!m_interpolation->refinement().is_enabled())
    {
      m_at.settled = true;
      return m_at.frame;
    }
    const Point_matrix independent = m_interpolation->interpolate(m_at.weights);
    rest_at(m_interpolation->in_normalised_units(best_rigid_motion(independent, m_at.frame).transformed(independent)));
    return m_at.frame;
  }

private:
  // One earlier step: the change of the weights and of the (normalised) frame.
  struct Step
  {
    Eigen::VectorXd weights;
    Point_matrix frame;
  };

  // What a move changes (kept to undo a jump that throws). The frame is x plus
  // `release` times the settled correction (all scaled by 2^-normalisation_exponent()
  // but `frame`, which is in the poses' units).
  struct Position
  {
    std::vector<double> weights;
    Point_matrix x;           // the frame of the moves' corrections
    Point_matrix correction;  // the last settled frame minus x there
    double release = 0;       // the share of `correction` in the frame
    Point_matrix frame;
    std::deque<Step> steps;   // newest first
    bool settled = false;
    int deferred_corrections = 0; // corrections of x a jump left to the next move
  };

  // Calls `f` (which returns the new frame), leaving the cursor as it was when it throws.
  template <class Function>
  const Point_matrix& unchanged_on_throw(Function f)
  {
    const Position before = m_at;
    try
    {
      return f();
    }
    catch(...)
    {
      m_at = before;
      throw;
    }
  }

  static double distance(const std::vector<double>& a, const std::vector<double>& b)
  {
    double d = 0;
    for(std::size_t i = 0; i < a.size(); ++i)
      d = (std::max)(d, std::abs(a[i] - b[i]));
    return d;
  }

  // A jump: the independent frame, settled; the moves' frame is its refinement's start,
  // to be corrected `jump_corrections` times by the next move when the policy has
  // corrections of its own, else the frame itself (see the class description).
  const Point_matrix& jump(const Checked_weights& weights)
  {
    m_at = Position();
    Point_matrix start;
    Point_matrix frame = m_interpolation->normalised_frame_with_start(weights, start);
    if(!m_interpolation->refinement().is_enabled() || !internal::has_continuation<Refinement_policy>::value)
    {
      advance(weights.values(), frame);
      m_at.settled = true;
      return m_at.frame;
    }
    advance(weights.values(), std::move(start));
    rest_at(std::move(frame));
    m_at.deferred_corrections = jump_corrections;
    return m_at.frame;
  }

  // The corrections a jump left to the next move: the moves' frame corrected at the jump's
  // weights, the settled correction taken from the corrected frame.
  void make_deferred_corrections()
  {
    const Intrinsic_targets targets =
      m_interpolation->normalised_targets(Checked_weights(m_at.weights, m_interpolation->number_of_poses()));
    for(int i = 0; i < m_at.deferred_corrections; ++i)
      m_continuation.correct(m_interpolation->connectivity(), targets, m_at.x);
    m_at.correction = m_interpolation->in_normalised_units(m_at.frame) - m_at.x;
    m_at.deferred_corrections = 0;
  }

  // Makes `x` (normalised) the settled frame at the current weights, its correction of the
  // moves' frame released from now on.
  void rest_at(Point_matrix x)
  {
    Point_matrix frame = scaled(x);
    m_at.correction = x - m_at.x;
    m_at.release = 1;
    m_at.frame = std::move(frame);
    m_at.settled = true;
  }

  // A move by continuation from the prediction `x` of the frame at `weights` (see move_to()).
  const Point_matrix& continue_with(const Checked_weights& weights, Point_matrix x)
  {
    m_continuation.correct(m_interpolation->connectivity(), m_interpolation->normalised_targets(weights), x);
    Step step = step_to(weights.values(), x);
    advance(weights.values(), std::move(x));
    remember(std::move(step));
    return m_at.frame;
  }

  // Makes `x` the moves' frame at `weights`, releasing the settled correction by as much as
  // `release_rate` allows; the cursor is unchanged when it throws.
  const Point_matrix& advance(const std::vector<double>& weights, Point_matrix x)
  {
    double release = 0;
    if(m_at.release > 0 && internal::largest_norm(m_at.correction) > 0)
    {
      const Point_matrix step = x - m_at.x;
      const double share = (std::min)(internal::rms_norm(step) / internal::rms_norm(m_at.correction),
                                      internal::largest_norm(step) / internal::largest_norm(m_at.correction));
      release = (std::max)(0., m_at.release - (std::max)(release_rate * share, 1. / release_moves));
    }
    Point_matrix frame = scaled(release > 0 ? Point_matrix(x + release * m_at.correction) : x);
    m_at.weights = weights;
    m_at.x = std::move(x);
    m_at.release = release;
    if(release == 0)
      m_at.correction.resize(0, 3);
    m_at.frame = std::move(frame);
    m_at.settled = false;
    return m_at.frame;
  }

  // The change of the frame predicted for the move to `weights`: the combination of the
  // remembered steps' frame changes whose weight changes best reproduce the move's (least
  // squares). Only steps whose weight change is far from the span of the newer ones' (at
  // least `independent_step_share` of it orthogonal to that span) take part: nearly
  // parallel steps would give large coefficients of opposite signs, which amplify the
  // differences of their frame changes.
  Point_matrix predicted_change(const std::vector<double>& weights) const
  {
    Point_matrix change = Point_matrix::Zero(m_at.x.rows(), 3);
    const Eigen::Index k = static_cast<Eigen::Index>(weights.size());
    Eigen::VectorXd move(k);
    for(Eigen::Index i = 0; i < k; ++i)
      move[i] = weights[static_cast<std::size_t>(i)] - m_at.weights[static_cast<std::size_t>(i)];
    std::vector<std::size_t> kept;
    Eigen::MatrixXd orthonormal(k, 0);
    for(std::size_t s = 0; s < m_at.steps.size(); ++s)
    {
      const Eigen::VectorXd& w = m_at.steps[s].weights;
      const Eigen::VectorXd rest = w - orthonormal * (orthonormal.transpose() * w);
      if(!(rest.norm() >= independent_step_share * w.norm()))
        continue;
      kept.push_back(s);
      orthonormal.conservativeResize(Eigen::NoChange, orthonormal.cols() + 1);
      orthonormal.col(orthonormal.cols() - 1) = rest.normalized();
    }
    if(kept.empty())
      return change;
    Eigen::MatrixXd basis(k, static_cast<Eigen::Index>(kept.size()));
    for(std::size_t j = 0; j < kept.size(); ++j)
      basis.col(static_cast<Eigen::Index>(j)) = m_at.steps[kept[j]].weights;
    const Eigen::VectorXd coefficients = basis.colPivHouseholderQr().solve(move);
    for(std::size_t j = 0; j < kept.size(); ++j)
      change += coefficients[static_cast<Eigen::Index>(j)] * m_at.steps[kept[j]].frame;
    return change;
  }

  // The step from the moves' current frame to `x` at `weights`.
  Step step_to(const std::vector<double>& weights, const Point_matrix& x) const
  {
    Step step{Eigen::VectorXd(static_cast<Eigen::Index>(weights.size())), x - m_at.x};
    for(std::size_t i = 0; i < weights.size(); ++i)
      step.weights[static_cast<Eigen::Index>(i)] = weights[i] - m_at.weights[i];
    return step;
  }

  // Remembers the newest step, and at most k - 1 for k poses.
  void remember(Step step)
  {
    m_at.steps.push_front(std::move(step));
    if(m_at.steps.size() + 1 > m_at.weights.size())
      m_at.steps.pop_back();
  }

  // `x` in the poses' units. \throws Numerical_failure if a coordinate is not finite.
  Point_matrix scaled(const Point_matrix& x) const
  {
    Point_matrix frame = m_interpolation->in_pose_units(x);
    if(!frame.allFinite())
      throw Numerical_failure("cursor: the frame has a non-finite coordinate");
    return frame;
  }


  const Interpolation* m_interpolation;
  double m_jump_distance;
  internal::Refinement_continuation<Refinement_policy> m_continuation;
  Position m_at;
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SHAPE_SPACE_INTERPOLATION_CURSOR_H
