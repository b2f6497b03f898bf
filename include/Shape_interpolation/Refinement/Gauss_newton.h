// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_GAUSS_NEWTON_H
#define SHAPE_INTERPOLATION_REFINEMENT_GAUSS_NEWTON_H

/// \file Gauss_newton.h
/// %Refinement policy minimising the intrinsic energy by Levenberg-Marquardt steps on the
/// edge-length and dihedral-angle residuals, with a sparse Cholesky factorization whose
/// symbolic analysis is done once per connectivity.

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic/Intrinsic_coordinates.h>
#include <Shape_interpolation/Intrinsic/internal/Intrinsic_energy_derivatives.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/Refinement/internal/Counted_refinement.h>
#include <Shape_interpolation/Solvers/internal/Analysed_solver_pool.h>
#include <Shape_interpolation/Solvers/internal/Sparse_cholesky.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRefinement
/// The sparse Cholesky factorization of the Levenberg-Marquardt systems of
/// `Gauss_newton_refinement`.
enum class Cholesky_factorization
{
  /// `Supernodal` when it is available and the system has at least
  /// `Gauss_newton_refinement::supernodal_unknowns` unknowns, `Simplicial` otherwise.
  Automatic,
  /// Eigen's `SimplicialLDLT`, always available.
  Simplicial,
  /// A supernodal LL^T on CHOLMOD's symbolic analysis (SuiteSparse), whose numeric phase and
  /// solves run on Eigen's dense kernels (no BLAS, no OpenMP; reentrant), available when
  /// `has_supernodal_cholesky()`.
  Supernodal
};

/// \ingroup PkgShapeInterpolationRefinement
/// Whether `Cholesky_factorization::Supernodal` is available: the compiled library (for the
/// users of Shape_interpolation::Compiled) or the program (header-only) was built with
/// SHAPE_INTERPOLATION_HAS_CHOLMOD and is linked with CHOLMOD.
bool has_supernodal_cholesky();

/// \ingroup PkgShapeInterpolationRefinement
/// A term that `Gauss_newton_refinement::refine()` can add to the energy to keep its result
/// near `center`: `weight` times the mean over the movable vertices v of
/// |x_v - center_v|^2 / l^2, with l the mean target edge length, so that the term, like the
/// energy, does not change when the mesh and its targets are scaled. A vertex moved from
/// its center by one mean edge length adds weight / (number of movable vertices) to E.
/// With a null `center` or a zero `weight` there is no term.
struct Proximal_term
{
  /// The positions the term pulls towards, one row per vertex (not owned).
  const Point_matrix* center = nullptr;
  /// The weight of the term (non-negative).
  double weight = 0;
};

/// \ingroup PkgShapeInterpolationRefinement
/// %Refinement policy: Levenberg-Marquardt minimisation of `intrinsic_energy()`.
///
/// The residuals are r_e = (l_e - l*_e) / l*_e for every edge and
/// r_k = wrap(theta_k - theta*_k) / 2 for every interior edge, so that |r|^2 / \#edges is
/// the energy. Each iteration solves (J^T J + lambda D) dx = -J^T r, with J the analytic
/// Jacobian (see `Intrinsic_energy_derivatives.h`) and D the diagonal of J^T J averaged
/// over each vertex's three coordinates (so that steps do not depend on the mesh's
/// orientation in space) plus a tiny floor (for the rigid motions and for unknowns no
/// residual depends on). A step is accepted
/// if it lowers the energy; lambda then shrinks by max(1/10, 1 - (2 rho - 1)^3), rho the
/// ratio of actual to predicted decrease (Nielsen). Otherwise the step is halved up to
/// `step_halvings` times, and the first shorter step that lowers the energy is accepted;
/// lambda grows by 2, 4, 8, ... both then and when no step is accepted. `refine()` stops
/// before its budget of linear solves when a full step lowers the energy by less than
/// `tolerance()` times its value, when every component of J^T r is negligible against its
/// column of J times |r| (a stationary point), when the energy reaches `negligible_energy`,
/// or when lambda exceeds 1e16 without an improving step.
///
/// `prepare()` builds the pattern of J^T J (3 x 3 blocks between the vertices of every
/// edge and of every interior edge's four-vertex stencil), orders it by approximate
/// minimum degree on the vertex graph, precomputes where every Jacobian product lands in
/// the compressed matrix, and analyses one `Solver` on it. `refine()` then only fills
/// values and factorizes numerically. The factorization is Eigen's simplicial LDL^T or,
/// in a build with CHOLMOD (`has_supernodal_cholesky()`), a supernodal LL^T on CHOLMOD's
/// symbolic analysis whose dense blocks are factorized with Eigen's kernels, in buffers of
/// the solver: `Cholesky_factorization::Automatic` takes it from `supernodal_unknowns`
/// unknowns on. Both factorizations are reentrant: concurrent calls (each with its own
/// solver from the state's pool) run in parallel, and give the same results as one call.
///
/// A state prepared for a subset of movable vertices keeps the others fixed: its system has
/// only their unknowns and only the residuals that involve them, so that a small region is
/// refined at the cost of its size (see `Localized_gauss_newton_refinement`).
///
/// Thread safety: `refine()` may be called concurrently with one `State`; each call takes
/// its own analysed solver from the state's pool (analysing a new one only when all are
/// busy).
class Gauss_newton_refinement : public internal::Counted_refinement<Gauss_newton_refinement>
{
public:
  /// The sparse Cholesky solver, of the kind `factorization()` says. The matrix is
  /// pre-permuted by `prepare()`, so the solver keeps its order and reads the upper triangle
  /// in place.
  typedef internal::Sparse_cholesky Solver;

  /// Default number of linear solves per `refine()`.
  static constexpr int default_iterations = 5;
  /// Default convergence tolerance on the relative decrease of the energy.
  static constexpr double default_tolerance = 1e-10;
  /// Default damping lambda of the first solve of every `refine()`: small, as starts from
  /// the hierarchy and the wedge are close to a minimum on most of the mesh, where
  /// Gauss-Newton steps converge fastest (`Localized_gauss_newton_refinement`, which solves
  /// around the largest residuals, starts at `Localized_gauss_newton_refinement::initial_damping`).
  static constexpr double default_initial_damping = 1e-6;
  /// Number of times a step that does not lower the energy is halved before the solve
  /// counts as rejected.
  static constexpr int step_halvings = 3;
  /// Energy at which `refine()` stops: residuals at the level of rounding errors.
  static constexpr double negligible_energy = 1e-30;

  /// The preprocessed data of one connectivity: the vertex ordering, the value slots of
  /// the Jacobian products in the compressed matrix, and a pool of analysed solvers.
  /// Movable, not copyable.
  class State
  {
  public:
    /// An empty state; only the result of `prepare()` can be refined with.
    State() = default;
    /// Moves a state.
    State(State&&) = default;
    /// Move-assigns a state.
    State& operator=(State&&) = default;

    /// Number of unknowns (three per movable vertex).
    Eigen::Index number_of_unknowns() const { return 3 * static_cast<Eigen::Index>(m_movable); }
    /// Number of stored entries of the (upper, block-padded) matrix.
    Eigen::Index number_of_stored_entries() const
    {
      return m_movable == 0 ? 0 : m_pool.pattern().nonZeros();
    }
    /// The factorization of its systems: `Simplicial` or `Supernodal`.
    Cholesky_factorization factorization() const { return m_factorization; }
    /// The floating-point operations of one factorization, from the symbolic analysis
    /// (0 without unknowns).
    double factorization_flops() const { return m_factorization_flops; }
    /// The predicted time of one linear solve on one core: `factorization_flops()` at the
    /// nominal rate of the factorization (`simplicial_flops_per_second` or
    /// `supernodal_flops_per_second`). Deterministic: it does not time anything.
    double predicted_solve_seconds() const
    {
      return m_factorization_flops / (m_factorization == Cholesky_factorization::Supernodal
                                        ? supernodal_flops_per_second
                                        : simplicial_flops_per_second);
    }

  private:
    friend class Gauss_newton_refinement;

    // Entry (r, c) of the 3 x 3 product g_p g_q^T goes to value base + r row_step + c col_step;
    // base < 0 when p or q is fixed.
    struct Slot
    {
      int base;
      int row_step;
      int col_step;
    };

    std::size_t m_edges = 0;
    std::size_t m_interior = 0;
    std::size_t m_movable = 0;          // number of movable vertices
    bool m_all_movable = true;          // every vertex in a face is movable
    std::vector<int> m_rank;            // block position of every vertex in the solver's order, -1 if fixed
    std::vector<int> m_edge_list;       // the edges with a movable vertex, in increasing order
    std::vector<int> m_hinge_list;      // the interior edges with a movable vertex, in increasing order
    std::vector<Slot> m_edge_slots;     // 3 per listed edge: pairs (0,0), (1,1), (0,1)
    std::vector<Slot> m_hinge_slots;    // 10 per listed interior edge: pairs (p,q), p <= q, of (i,j,k1,k2)
    std::vector<int> m_diagonal;        // value index of the diagonal entry of every unknown
    Cholesky_factorization m_factorization = Cholesky_factorization::Simplicial;
    double m_factorization_flops = 0;
    internal::Analysed_solver_pool<Solver> m_pool;
  };

  /// A policy making at most `iterations` linear solves per `refine()` (accepted or not;
  /// `iterations()`, and one for `probe()`), stopping earlier once an accepted step lowers
  /// the energy by less than `tolerance` times its value, factorizing its systems with
  /// `factorization`, from the damping `initial_damping`. Use many iterations (e.g. 1000) to
  /// run to convergence.
  /// \throws Invalid_input if `iterations < 0`, if `tolerance` is negative or not finite, if
  ///         `initial_damping` is not positive and finite, or if `factorization` is
  ///         `Supernodal` and `has_supernodal_cholesky()` is false.
  explicit Gauss_newton_refinement(int iterations = default_iterations, double tolerance = default_tolerance,
                                   Cholesky_factorization factorization = Cholesky_factorization::Automatic,
                                   double initial_damping = default_initial_damping);

  /// The relative decrease of the energy below which `refine()` stops.
  double tolerance() const { return m_tolerance; }

  /// The damping lambda of the first solve of every `refine()`.
  double initial_damping() const { return m_initial_damping; }

  /// The factorization asked for (`State::factorization()` tells which one a state uses).
  Cholesky_factorization factorization() const { return m_factorization; }

  /// The factorization that `factorization` (the value asked for) resolves to on a system of
  /// `unknowns` unknowns: `Supernodal` for `Automatic` when it is available and `unknowns`
  /// is at least `supernodal_unknowns`.
  static Cholesky_factorization resolved_factorization(Cholesky_factorization factorization, Eigen::Index unknowns);

  /// Smallest system (unknowns) that `Cholesky_factorization::Automatic` factorizes with
  /// CHOLMOD's supernodal LL^T when it is available: 1000 vertices. Smaller systems, such
  /// as most regions of `Localized_gauss_newton_refinement`, factorize faster with the
  /// simplicial factorization, which concurrent calls also run in parallel.
  static constexpr Eigen::Index supernodal_unknowns = 3000;
  /// Nominal rate (floating-point operations per second, one core) of the simplicial
  /// factorization in `State::predicted_solve_seconds()`: a round figure of the rates of
  /// the benchmark meshes (see \ref md_doc_benchmarks "Benchmarks", "Localized
  /// Levenberg-Marquardt rounds").
  static constexpr double simplicial_flops_per_second = 2.5e9;
  /// Nominal rate of the supernodal factorization, that of large meshes: its dense blocks
  /// run faster the larger the supernodes, so that smaller meshes, whose supernodes are
  /// smaller, factorize at a lower rate (same section).
  static constexpr double supernodal_flops_per_second = 1e10;

  /// Builds the sparsity pattern of J^T J for `c`, its fill-reducing ordering and value
  /// slots, and analyses one solver on it. Every vertex in a face is movable.
  State prepare(const Triangle_connectivity& c) const { return prepare_movable(c, nullptr); }

  /// As `prepare(c)`, for moving only the vertices v with `movable[v]` (and in a face):
  /// `refine()` leaves the others where they are, and its system holds only the residuals
  /// of the edges and interior edges with a movable vertex.
  /// \throws Invalid_input if `movable` does not have one entry per vertex of `c`.
  State prepare(const Triangle_connectivity& c, const std::vector<bool>& movable) const;

  using internal::Counted_refinement<Gauss_newton_refinement>::refine;

  /// Linear solves of `correct()`.
  static constexpr int correction_solves = 1;

  /// Corrects `x`, a prediction close to a minimum of E for `targets` (a frame of a
  /// sequence moved towards the next one): `correction_solves` Levenberg-Marquardt solves
  /// with the state's analysed solvers. E does not increase.
  /// \throws Invalid_input as `refine()`.
  void correct(const State& state, Continuation&, const Triangle_connectivity& c, const Intrinsic_targets& targets,
               Point_matrix& x) const
  {
    refine(state, c, targets, x, correction_solves);
  }

  /// Improves `x` in place towards the minimum of `intrinsic_energy(c, targets, x)` by at
  /// most `iterations` linear solves (`iterations()` when not given); the energy never
  /// increases (only improving steps are taken) and vertices in no face are not moved.
  /// \throws Invalid_input if `iterations < 0`, if `state`, `targets` or `x` do not match
  ///         `c`, if a target length is not positive or if `x` is not finite.
  /// \throws Numerical_failure if the damped system cannot be factorized at all.
  void refine(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x, int iterations) const;

  /// As the other overloads, with at most `iterations` linear solves, and calls
  /// `observer(solves, energy, x)` after every linear solve, with the number of solves so
  /// far, the energy of the best iterate and that iterate (the current `x`).
  ///
  /// With a state of fixed vertices, the relative decrease compared to `tolerance()` is
  /// that of the energy of the residuals with a movable vertex (the others are constant).
  template <class Observer,
            class = std::enable_if_t<!std::is_same<std::decay_t<Observer>, Proximal_term>::value> >
  void refine(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x, int iterations, Observer&& observer) const
  {
    minimise(state, c, targets, x, iterations, Proximal_term(), observer);
  }

  /// As the other overloads, with at most `iterations` linear solves, minimising
  /// `intrinsic_energy(c, targets, x)` plus the proximal term `proximal` (see
  /// `Proximal_term`) instead of the energy alone: the sum never increases.
  /// \throws Invalid_input also if the term's weight is negative or not finite, or its
  ///         center does not have one finite row per vertex.
  void refine(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x, int iterations, const Proximal_term& proximal) const;

private:
  // The observer of the overloads without one: minimise() then skips the energy it would report.
  struct No_observer
  {
    void operator()(int, double, const Point_matrix&) const {}
  };

  // The damped normal equations of one Levenberg-Marquardt run at the current iterate:
  // J^T J (in the leased matrix) and J^T r, with the diagonal of J^T J and the damping.
  struct Damped_system
  {
    Eigen::VectorXd gradient, diagonal, damping;
  };

  // The damping lambda and its growth factor nu (Nielsen's update).
  struct Damping
  {
    explicit Damping(double first) : lambda(first) {}
    double lambda, nu = 2;
    // After an accepted full step of gain ratio rho (actual over predicted decrease).
    void accepted(double rho)
    {
      lambda *= (std::max)(0.1, 1 - std::pow(2 * rho - 1, 3));
      nu = 2;
    }
    // After a rejected or shortened step.
    void increase()
    {
      lambda *= nu;
      nu *= 2;
    }
  };

  template <class Observer>
  void minimise(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
                Point_matrix& x, int iterations, const Proximal_term& proximal, Observer&& observer) const
  {
    internal::require_at_least("the number of refinement iterations", iterations, 0);
    check(state, c, targets, x);
    const double proximal_weight = proximal_weight_per_unknown(state, c, targets, x, proximal);
    if(iterations <= 0 || c.number_of_edges() == 0 || state.m_movable == 0)
      return;
    typename internal::Analysed_solver_pool<Solver>::Lease lease = state.m_pool.acquire();
    Eigen::SparseMatrix<double>& matrix = lease.matrix();
    Solver& solver = lease.solver();
    const Eigen::Index size = state.number_of_unknowns();
    const double edges = static_cast<double>(c.number_of_edges());

    Damped_system system{Eigen::VectorXd(size), Eigen::VectorXd(size), Eigen::VectorXd(size)};
    Eigen::VectorXd step(size);
    Point_matrix trial = x; // its fixed rows stay those of x
    // The energy of the listed residuals (plus the proximal term); with fixed vertices the
    // others add a constant.
    auto objective = [&](const Point_matrix& y) {
      double e = listed_energy(state, c, targets, y);
      if(proximal_weight > 0)
        e += proximal_weight * proximal_distance(state, y, *proximal.center) / edges;
      return e;
    };
    double energy = objective(x);
    // The energy of the other residuals, for the observer (an evaluation of E on the whole mesh).
    const double constant = state.m_all_movable || std::is_same<std::decay_t<Observer>, No_observer>::value
                              ? 0.
                              : intrinsic_energy(c, targets, x) - listed_energy(state, c, targets, x);
    Damping schedule(m_initial_damping);
    int solves = 0;
    bool assembled = false;
    while(solves < iterations && energy > negligible_energy)
    {
      if(!assembled)
      {
        if(!assemble_damped_system(state, c, targets, x, proximal, proximal_weight, energy * edges, matrix, system))
          return;
        assembled = true;
      }
      for(Eigen::Index u = 0; u < size; ++u)
        matrix.valuePtr()[state.m_diagonal[u]] = system.diagonal[u] + schedule.lambda * system.damping[u];
      throw_if_cancelled();
      solver.factorize(matrix);
      throw_if_cancelled();
      ++solves;
      const bool factorized = solver.info() == Eigen::Success;
      bool full_step = false;
      double candidate = energy;
      if(factorized)
      {
        step = solver.solve(-system.gradient);
        if(step.allFinite())
          candidate = shortened_step(state, x, objective, energy, step, trial, full_step);
      }
      if(candidate < energy)
      {
        const double decrease = (energy - candidate) / energy;
        if(full_step)
        {
          // Gain ratio: actual over predicted decrease of |r|^2.
          const double predicted = step.dot(schedule.lambda * system.damping.cwiseProduct(step) - system.gradient);
          schedule.accepted(predicted > 0 ? (energy - candidate) * edges / predicted : 1.);
        }
        else
          schedule.increase();
        x.swap(trial);
        energy = candidate;
        assembled = false;
        observer(solves, constant + energy, static_cast<const Point_matrix&>(x));
        if(full_step && decrease < m_tolerance)
          return;
        continue;
      }
      observer(solves, constant + energy, static_cast<const Point_matrix&>(x));
      schedule.increase();
      if(schedule.lambda > 1e16)
      {
        if(!factorized)
          throw Numerical_failure("Gauss-Newton refinement: the damped normal equations cannot be factorized");
        return;
      }
    }
  }

  // Assembles J^T J (into `matrix`) and J^T r at `x`, with the proximal term, and the
  // isotropic damping per vertex (the mean of its three diagonal entries), so that the steps
  // do not depend on the orientation of the mesh in space. False when no step is worth
  // solving for: a zero matrix, or a stationary point of the residuals `squared_residuals`.
  static bool assemble_damped_system(const State& state, const Triangle_connectivity& c,
                                     const Intrinsic_targets& targets, const Point_matrix& x,
                                     const Proximal_term& proximal, double proximal_weight, double squared_residuals,
                                     Eigen::SparseMatrix<double>& matrix, Damped_system& system);

  // The objective of x + step in `trial`, the step halved (up to `step_halvings` times: cheap,
  // energy evaluations only) until it goes below `energy`; `full_step` tells whether the
  // whole step did.
  template <class Objective>
  static double shortened_step(const State& state, const Point_matrix& x, const Objective& objective, double energy,
                               Eigen::VectorXd& step, Point_matrix& trial, bool& full_step)
  {
    apply(state, x, step, trial);
    double candidate = objective(trial);
    full_step = candidate < energy;
    for(int halving = 0; halving < step_halvings && !(candidate < energy); ++halving)
    {
      step *= 0.5;
      apply(state, x, step, trial);
      candidate = objective(trial);
    }
    return candidate;
  }

  State prepare_movable(const Triangle_connectivity& c, const std::vector<bool>* movable) const;

  // Gives the movable vertices (those in a face, and in `movable` if given) consecutive
  // ranks in `s.m_rank` (-1 for the others) and returns their number.
  static int rank_movable_vertices(const Triangle_connectivity& c, const std::vector<bool>* movable, State& s);

  // Lists the residuals with a movable vertex (`s.m_edge_list`, `s.m_hinge_list`) and
  // returns the pairs of movable vertices they couple, each once as (smaller, larger) rank.
  static std::vector<std::pair<int, int> > list_residuals(const Triangle_connectivity& c, State& s);

  // The upper block pattern of J^T J in solver order: block column b holds the 3 x 3 blocks
  // of rows `rows[b]` (sorted, ending with b); its values start at `start[b]`, column by column.
  struct Block_pattern
  {
    std::vector<std::vector<int> > rows;
    std::vector<int> start;

    Block_pattern(int m, const std::vector<std::pair<int, int> >& pairs);

    // The value slot of block (a, b), a <= b: its first value, and the stride of its columns.
    void block(int a, int b, int& base, int& stride) const;

    // The compressed upper triangle with zero values.
    Eigen::SparseMatrix<double> matrix() const;
  };

  // Where every Jacobian product of the listed residuals lands in the values of `pattern`,
  // and the value of every diagonal entry.
  static void place_value_slots(const Triangle_connectivity& c, const Block_pattern& pattern, State& s);

  // Approximate minimum degree ordering of the vertex graph: position of every vertex.
  static std::vector<int> vertex_order(int n, const std::vector<std::pair<int, int> >& pairs);

  static void check(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
                    const Point_matrix& x);

  // Fills the upper triangle of J^T J into `values` (zeroed) and J^T r into `gradient`,
  // both in the solver's order, from the listed residuals.
  static void assemble(const State& state, const Triangle_connectivity& c,
                       const Intrinsic_targets& targets, const Point_matrix& x, double* values,
                       Eigen::VectorXd& gradient);

  // The proximal weight in units of the squared residual norm, per unknown (0 for no term).
  static double proximal_weight_per_unknown(const State& state, const Triangle_connectivity& c,
                                            const Intrinsic_targets& targets, const Point_matrix& x,
                                            const Proximal_term& proximal);

  // Sum over the movable vertices of |y_v - center_v|^2.
  static double proximal_distance(const State& state, const Point_matrix& y, const Point_matrix& center);

  // Adds the proximal term's Gauss-Newton part: `weight` on the diagonal and
  // weight (x - center) to the gradient.
  static void add_proximal_term(const State& state, const Point_matrix& x, const Point_matrix& center, double weight,
                                double* values, Eigen::VectorXd& gradient);

  // The energy of the listed residuals (all of them for a state without fixed vertices).
  static double listed_energy(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
                              const Point_matrix& x);

  // Stationary: every unknown's gradient is negligible against its column norm times |r|.
  static bool converged(const Eigen::VectorXd& gradient, const Eigen::VectorXd& diagonal, double squared_residual);

  // The movable rows of trial = x + step (step in solver order); the fixed rows of trial are
  // those of x already.
  static void apply(const State& state, const Point_matrix& x, const Eigen::VectorXd& step, Point_matrix& trial);

  double m_tolerance;
  Cholesky_factorization m_factorization;
  double m_initial_damping;
};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Refinement/impl/Gauss_newton_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_REFINEMENT_GAUSS_NEWTON_H
