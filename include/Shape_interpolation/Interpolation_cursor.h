// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_INTERPOLATION_CURSOR_H
#define SHAPE_INTERPOLATION_INTERPOLATION_CURSOR_H

/// \file Interpolation_cursor.h
/// A live position in the shape space of any number of poses: frames continued from one
/// weight vector to the next, as under a dragged slider.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/Pipeline_types.h>
#include <Shape_interpolation/Rigid_motion.h>
#include <Shape_interpolation/internal/Power_of_two_scaling.h>
#include <Shape_interpolation/internal/Refinement_continuation.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <string>
#include <tuple>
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
///   interpolation's refinement policy (`correct()` of the `Refinement` concept; the
///   default policy makes one Newton step with a factorization kept from an earlier move).
///   A policy that is not enabled (`Refinement_method::None`) gets the hierarchy's frame
///   (`Multiscale_interpolation::unrefined_frame()`) instead, rigidly fitted onto the last
///   frame.
/// - **A jump** (the first `move_to()`, and one farther than `jump_distance()`) follows no
///   branch from the last frame: it is the frame a path from the nearest pose (the one of
///   largest weight) reaches, continued along the straight segment from that pose to the
///   weights in moves of at most `jump_step` in every weight (the first move predicted
///   half-way towards the hierarchy's frame, `Multiscale_interpolation::unrefined_frame()`,
///   as a path's first step from a pose is), so that the moves after it continue on that
///   branch. A policy that is not enabled, or has no `correct()`, jumps to the independent
///   frame `Multiscale_interpolation::interpolate()` instead.
/// - **`settle()`** runs the refinement policy in full from the current frame (what an
///   application calls when the slider rests): the frame then has the quality of a refined
///   frame, on the cursor's branch.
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
  /// The largest change of any weight per move of a jump's continuation from a pose.
  static constexpr double jump_step = 0.025;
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
      throw Invalid_input("the jump distance of a cursor must be positive, got " + std::to_string(jump_distance));
  }

  /// The largest change of any weight that `move_to()` continues from the last frame.
  double jump_distance() const { return m_jump_distance; }
  /// Whether the cursor has a frame (after its first `move_to()`).
  bool has_frame() const { return !m_weights.empty(); }
  /// The weights of the current frame (empty before the first `move_to()`).
  const std::vector<double>& weights() const { return m_weights; }
  /// Whether the current frame was made by `settle()`, or is an independent frame (a jump
  /// without continuation), since the last move.
  bool is_settled() const { return m_settled; }

  /// The current frame. \throws Invalid_input before the first `move_to()`.
  const Point_matrix& frame() const
  {
    if(!has_frame())
      throw Invalid_input("the cursor has no frame yet: call move_to() first");
    return m_frame;
  }

  /// Moves the cursor to `weights` and returns the frame there (see the class description).
  /// When it throws, the cursor is as it was before the call.
  /// \throws Invalid_input if the weights do not match the poses or do not sum to 1.
  /// \throws Numerical_failure if the frame cannot be made finite.
  const Point_matrix& move_to(const std::vector<double>& weights)
  {
    check_weights(weights, m_interpolation->number_of_poses());
    if(!has_frame() || distance(weights, m_weights) > m_jump_distance)
    {
      const Position before{m_weights, m_x, m_frame, m_steps, m_settled};
      try
      {
        return jump(weights);
      }
      catch(...)
      {
        std::tie(m_weights, m_x, m_frame, m_steps, m_settled) =
          std::tie(before.weights, before.x, before.frame, before.steps, before.settled);
        throw;
      }
    }
    if(weights == m_weights)
      return m_frame;
    if(m_interpolation->refinement().is_enabled())
      return continue_to(weights);
    Point_matrix x = normalised(m_interpolation->unrefined_frame(weights));
    x = best_rigid_motion(x, m_x).transformed(x);
    commit(weights, std::move(x));
    m_settled = false;
    return m_frame;
  }

  /// Refines the current frame in full with the interpolation's refinement policy (nothing
  /// when it is settled already) and returns it. When it throws, the cursor is as it was.
  /// \throws Invalid_input before the first `move_to()`.
  /// \throws Numerical_failure if the frame cannot be made finite.
  const Point_matrix& settle()
  {
    if(!has_frame())
      throw Invalid_input("the cursor has no frame to settle: call move_to() first");
    if(m_settled)
      return m_frame;
    Point_matrix x = m_x;
    if(m_interpolation->refinement().is_enabled())
      m_interpolation->refinement().refine(m_interpolation->refinement_state(), m_interpolation->connectivity(),
                                           normalised_targets(m_weights), x);
    commit(m_weights, std::move(x));
    m_settled = true;
    return m_frame;
  }

private:
  // One earlier step: the change of the weights and of the (normalised) frame.
  struct Step
  {
    Eigen::VectorXd weights;
    Point_matrix frame;
  };

  // What a move changes, kept to undo a jump that throws.
  struct Position
  {
    std::vector<double> weights;
    Point_matrix x, frame;
    std::deque<Step> steps;
    bool settled;
  };

  static double distance(const std::vector<double>& a, const std::vector<double>& b)
  {
    double d = 0;
    for(std::size_t i = 0; i < a.size(); ++i)
      d = (std::max)(d, std::abs(a[i] - b[i]));
    return d;
  }

  Point_matrix normalised(Point_matrix x) const
  {
    return internal::scaled_by_power_of_two(std::move(x), -m_interpolation->normalisation_exponent());
  }

  Intrinsic_targets normalised_targets(const std::vector<double>& weights) const
  {
    Intrinsic_targets targets = m_interpolation->targets(weights);
    targets.edge_lengths =
      internal::scaled_by_power_of_two(std::move(targets.edge_lengths), -m_interpolation->normalisation_exponent());
    return targets;
  }

  // A jump: the independent frame for a policy that is not enabled or has no correct();
  // else the continuation from the nearest pose (largest weight) along the straight
  // segment to `weights`, in moves of at most `jump_step` in every weight, the first one
  // predicted half-way towards the hierarchy's frame (as a path's first step from a pose).
  const Point_matrix& jump(const std::vector<double>& weights)
  {
    m_steps.clear();
    if(!m_interpolation->refinement().is_enabled() || !internal::has_continuation<Refinement_policy>::value)
    {
      m_settled = true;
      return commit(weights, normalised(m_interpolation->interpolate(weights)));
    }
    const std::size_t pose =
      static_cast<std::size_t>(std::max_element(weights.begin(), weights.end()) - weights.begin());
    std::vector<double> from(weights.size(), 0.);
    from[pose] = 1;
    if(weights == from) // the pose itself
    {
      m_settled = true;
      return commit(weights, normalised(m_interpolation->pose_points()[pose]));
    }
    const int moves = (std::max)(1, static_cast<int>(std::ceil(distance(weights, from) / jump_step)));
    auto along = [&](int m) {
      std::vector<double> w(weights.size());
      for(std::size_t i = 0; i < w.size(); ++i)
        w[i] = m == moves ? weights[i] : from[i] + (weights[i] - from[i]) * m / moves;
      return w;
    };
    commit(from, normalised(m_interpolation->pose_points()[pose]));
    const std::vector<double> first = along(1);
    Point_matrix x = normalised(m_interpolation->unrefined_frame(first));
    x = m_x + 0.5 * (best_rigid_motion(x, m_x).transformed(x) - m_x);
    m_continuation.correct(m_interpolation->connectivity(), normalised_targets(first), x);
    Step step = step_to(first, x);
    commit(first, std::move(x));
    remember(std::move(step));
    for(int m = 2; m <= moves; ++m)
      continue_to(along(m));
    m_settled = false;
    return m_frame;
  }

  // A move by continuation (see move_to()); the cursor is unchanged when it throws.
  const Point_matrix& continue_to(const std::vector<double>& weights)
  {
    Point_matrix x = m_x + predicted_change(weights);
    m_continuation.correct(m_interpolation->connectivity(), normalised_targets(weights), x);
    Step step = step_to(weights, x);
    commit(weights, std::move(x));
    remember(std::move(step));
    m_settled = false;
    return m_frame;
  }

  // The change of the frame predicted for the move to `weights`: the combination of the
  // remembered steps' frame changes whose weight changes best reproduce the move's (least
  // squares). Only steps whose weight change is far from the span of the newer ones' (at
  // least `independent_step_share` of it orthogonal to that span) take part: nearly
  // parallel steps would give large coefficients of opposite signs, which amplify the
  // differences of their frame changes.
  Point_matrix predicted_change(const std::vector<double>& weights) const
  {
    Point_matrix change = Point_matrix::Zero(m_x.rows(), 3);
    const Eigen::Index k = static_cast<Eigen::Index>(weights.size());
    Eigen::VectorXd move(k);
    for(Eigen::Index i = 0; i < k; ++i)
      move[i] = weights[static_cast<std::size_t>(i)] - m_weights[static_cast<std::size_t>(i)];
    std::vector<std::size_t> kept;
    Eigen::MatrixXd orthonormal(k, 0);
    for(std::size_t s = 0; s < m_steps.size(); ++s)
    {
      const Eigen::VectorXd& w = m_steps[s].weights;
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
      basis.col(static_cast<Eigen::Index>(j)) = m_steps[kept[j]].weights;
    const Eigen::VectorXd coefficients = basis.colPivHouseholderQr().solve(move);
    for(std::size_t j = 0; j < kept.size(); ++j)
      change += coefficients[static_cast<Eigen::Index>(j)] * m_steps[kept[j]].frame;
    return change;
  }

  // The step from the current frame to `x` at `weights`.
  Step step_to(const std::vector<double>& weights, const Point_matrix& x) const
  {
    Step step{Eigen::VectorXd(static_cast<Eigen::Index>(weights.size())), x - m_x};
    for(std::size_t i = 0; i < weights.size(); ++i)
      step.weights[static_cast<Eigen::Index>(i)] = weights[i] - m_weights[i];
    return step;
  }

  // Remembers the newest step, and at most k - 1 for k poses.
  void remember(Step step)
  {
    m_steps.push_front(std::move(step));
    if(m_steps.size() + 1 > m_weights.size())
      m_steps.pop_back();
  }

  const Point_matrix& commit(const std::vector<double>& weights, Point_matrix x)
  {
    Point_matrix frame = internal::scaled_by_power_of_two(x, m_interpolation->normalisation_exponent());
    if(!frame.allFinite())
      throw Numerical_failure("cursor: the frame has a non-finite coordinate");
    m_weights = weights;
    m_x = std::move(x);
    m_frame = std::move(frame);
    return m_frame;
  }

  const Interpolation* m_interpolation;
  double m_jump_distance;
  internal::Refinement_continuation<Refinement_policy> m_continuation;
  std::vector<double> m_weights;
  Point_matrix m_x;     // the frame scaled by 2^-normalisation_exponent()
  Point_matrix m_frame; // in the poses' units
  std::deque<Step> m_steps; // newest first
  bool m_settled = false;
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_INTERPOLATION_CURSOR_H
