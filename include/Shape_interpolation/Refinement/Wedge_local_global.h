// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_WEDGE_LOCAL_GLOBAL_H
#define SHAPE_INTERPOLATION_REFINEMENT_WEDGE_LOCAL_GLOBAL_H

/// \file Wedge_local_global.h
/// %Refinement policy: local/global ("as-rigid-as-possible") alignment of rest wedges built
/// from the blended intrinsic targets.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Refinement/internal/Counted_refinement.h>
#include <Shape_interpolation/Refinement/internal/Rest_wedges.h>
#include <Shape_interpolation/Registration/Rigid_motion.h>
#include <Shape_interpolation/Solvers/Three_column_solve.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRefinement
/// %Refinement policy: a local/global iteration aligning rest wedges built from the frame's
/// intrinsic targets (the "align all wedges" objective of the paper), which drives the
/// result towards the minimum of `intrinsic_energy()`.
///
/// Elements: the wedge of every interior edge (its two triangles: vertices i, j, k1, k2 and
/// edges ij, ik1, jk1, ik2, jk2), built in a local frame from the five target lengths and
/// the target dihedral angle, and every face with a border edge as a one-triangle element,
/// so that every face edge of the mesh, borders included, is constrained. Target lengths
/// that violate the triangle inequality are repaired as by
/// `Intrinsic_coordinates::repaired_triangle()`. The rest shapes depend on the targets and
/// are rebuilt (in closed form) at every call of `refine()`.
///
/// One iteration: the local step gives every element the rotation R best aligning its rest
/// edge vectors d onto the current ones e (Kabsch, `closest_rotation_maximizing_trace()` of
/// their 3x3 covariance, its Newton iteration started from sqrt(sum |d|^2 sum |e|^2), which
/// bounds the trace and is nearly reached when the element is nearly rigid); the global step
/// minimises sum_elements sum_element-edges (a, b) |(x_b - x_a) - R (p_b - p_a)|^2
/// over the positions x. Every element edge has weight 1, so the matrix (a graph Laplacian
/// whose entries count how many elements hold an edge) depends on the connectivity only and
/// `prepare()` factors it once (Eigen `SimplicialLDLT`); an iteration then costs one
/// assembly of the right-hand side and one back-substitution of its three columns
/// together.
///
/// Relative weights for continuations: a state prepared with reference lengths L
/// (`prepare(c, reference_lengths)`, which `Multiscale_interpolation` calls with the mean of
/// the poses' lengths) also factors the matrix with the weight (m / L_e)^2 on every element
/// edge e (m the median of L; clamped to `relative_weight_range`), so that the global step
/// minimises relative residuals like E's edge term, and `correct()` (the continuation of
/// cursors and paths) iterates with it: its fixed point lies closer to the minimum of E on
/// meshes whose edge lengths vary. `refine()` and `probe()` keep the uniform weights of the
/// paper. Weights from the frame's own targets would need a factorization per frame; the
/// reference lengths are those of near-isometric poses, so the weights fit every frame.
///
/// Gauge: the energy is invariant under translating a connected piece of the mesh, so
/// `prepare()` pins one vertex (the smallest index) of every vertex-connected component
/// (the face-connected components, merged where they share a vertex) at the origin.
/// The iterate of lowest E is finally moved, per component, by the rigid motion that best
/// fits it onto the input positions (Kabsch with unit vertex weights), so the refinement
/// does not move or turn the mesh.
///
/// E is evaluated after every iteration; `refine()` stops early when E stops decreasing and
/// returns the iterate of lowest E, the start included, so E never increases (the final
/// rigid placement changes it by rounding only). With `Energy_checks::last_iteration`, E
/// is evaluated only at the start and after the last iteration, which is kept if its E is
/// lower: fewer evaluations (each costs about a third of an iteration) for callers that
/// give few iterations from a good start.
///
/// Thread safety: `refine()` only reads the `State` (the back-substitution reads the
/// factorization and writes a buffer of its thread) and keeps its per-call buffers local,
/// so several threads may refine with one `State`.
class Wedge_local_global_refinement : public internal::Counted_refinement<Wedge_local_global_refinement>
{
public:
  /// The connectivity-dependent part: elements, unknown numbering, pinned vertices and the
  /// factored matrix of the global step. Movable, not copyable.
  class State
  {
  public:
    /// Number of elements (wedges and border triangles).
    std::size_t number_of_elements() const { return m_elements.size(); }
    /// Number of vertex-connected components (one pinned vertex each).
    std::size_t number_of_components() const { return m_pinned.size(); }

  private:
    friend class Wedge_local_global_refinement;
    std::size_t m_vertices = 0, m_faces = 0, m_edges = 0;
    std::vector<internal::Refinement_element> m_elements;
    // Per vertex: its unknown, m_unknowns for a pinned vertex, -1 for a vertex in no face.
    std::vector<int> m_column;
    // Per vertex: its component, -1 for a vertex in no face.
    std::vector<int> m_component;
    std::vector<int> m_pinned; // per component
    int m_unknowns = 0;
    // The factored global matrix, uniform weights.
    std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > m_solver;
    // With reference lengths: the relative weight of every edge and the matrix factored with them.
    std::vector<double> m_relative_weights;
    std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > m_relative_solver;

  public:
    /// Whether the state was prepared with reference lengths (`correct()` then iterates
    /// with relative weights).
    bool has_relative_weights() const { return m_relative_solver != nullptr; }
  };

  /// When `refine()` evaluates E (see the class description).
  enum class Energy_checks
  {
    every_iteration, ///< after every iteration, stopping when E stops decreasing
    last_iteration   ///< at the start and after the last iteration only
  };

  /// A refinement of at most `iterations` local/global iterations per call (`iterations()`;
  /// `probe()` runs one, `refine()` without a count runs `iterations()`).
  /// \throws Invalid_input if `iterations < 0`.
  explicit Wedge_local_global_refinement(int iterations = 10)
    : internal::Counted_refinement<Wedge_local_global_refinement>("the number of refinement iterations", iterations)
  {
  }

  /// The range of the relative weights: they are clamped to [1 / r, r] (edges shorter than
  /// a hundredth of the median length, or longer than a hundred times it, all get the
  /// weight of that length), which keeps the matrix well conditioned.
  static constexpr double relative_weight_range = 1e4;

  /// Builds the elements of `c`, numbers the unknowns and factors the matrix of the global step.
  /// \throws Numerical_failure if the factorization fails.
  State prepare(const Triangle_connectivity& c) const;

  /// As `prepare(c)`, and also factors the global matrix with the relative weights of
  /// `reference_lengths` (one per edge of `c`, as `c` numbers them), which `correct()` then
  /// uses (see the class description).
  /// \throws Invalid_input if there is not one positive finite length per edge.
  /// \throws Numerical_failure if a factorization fails.
  State prepare(const Triangle_connectivity& c, const std::vector<double>& reference_lengths) const;

  using internal::Counted_refinement<Wedge_local_global_refinement>::refine;

  /// Improves `x` in place towards the minimum of `intrinsic_energy(c, targets, x)` by at
  /// most `iterations` local/global iterations (`iterations()` when not given), E evaluated
  /// as `checks` says; E does not increase, rows of vertices in no face are not touched,
  /// and the mesh keeps its place (see the class description).
  /// \throws Invalid_input if `state` was not prepared for `c`, or `targets` or `x` do not
  ///         match `c`.
  void refine(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x, int iterations, Energy_checks checks = Energy_checks::every_iteration) const;

  /// Iterations of `correct()`.
  static constexpr int correction_iterations = 2;

  /// Corrects `x`, a prediction close to a minimum of E for `targets` (a frame of a
  /// sequence moved towards the next one): `correction_iterations` iterations, with the
  /// relative weights when the state has them, E checked after the last one only
  /// (`Energy_checks::last_iteration`). E does not increase.
  /// \throws Invalid_input as `refine()`.
  void correct(const State& state, Continuation&, const Triangle_connectivity& c, const Intrinsic_targets& targets,
               Point_matrix& x) const
  {
    iterate(state, state.has_relative_weights() ? Weighting::relative : Weighting::uniform, c, targets, x,
            correction_iterations, Energy_checks::last_iteration);
  }

  /// The rest wedge of the interior edge from i to j with target lengths `lengths` =
  /// (|ij|, |ik1|, |jk1|, |ik2|, |jk2|) and target dihedral angle `angle` (radians, the
  /// convention of `signed_dihedral_angle()`): the rows are i, j, k1 and k2 in the local
  /// frame (i at the origin, j on the x axis, k1 in the xy plane, y > 0).
  static Eigen::Matrix<double, 4, 3> rest_wedge(const std::array<double, 5>& lengths, double angle);

private:
  // Positions with the coordinates of a vertex next to each other in memory, for the local
  // step's reads and writes by vertex.
  typedef Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> Row_points;

  enum class Weighting
  {
    uniform,
    relative
  };

  // The iterations of refine() with the matrix of `weighting`.
  void iterate(const State& state, Weighting weighting, const Triangle_connectivity& c,
               const Intrinsic_targets& targets, Point_matrix& x, int iterations, Energy_checks checks) const;

  // The global matrix with weight `weights[e]` on every element edge e (1 when empty), factored.
  static std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > >
  factored_matrix(const State& state, const Triangle_connectivity& c, const std::vector<double>& weights);

  static std::vector<internal::Rest_element_shape> rest_shapes(const State& state, const Intrinsic_targets& targets);

  // Local step (a rotation per element) fused with the assembly of the global step's
  // right-hand side, every element edge e weighted by `weights[e]` (1 when empty); row
  // m_unknowns collects the pinned vertices' terms and is dropped.
  static void assemble_right_hand_side(const State& state, const std::vector<internal::Rest_element_shape>& rest,
                                       const std::vector<double>& weights, const Row_points& x, Row_points& rhs);

  // Moves every component of `y` by the rigid motion best fitting it onto `x`.
  static void align_components(const State& state, const Point_matrix& x, Point_matrix& y);

};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Refinement/impl/Wedge_local_global_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REFINEMENT_WEDGE_LOCAL_GLOBAL_H
