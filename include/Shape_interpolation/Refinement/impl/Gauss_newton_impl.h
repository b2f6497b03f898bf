// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_IMPL_GAUSS_NEWTON_IMPL_H
#define SHAPE_INTERPOLATION_REFINEMENT_IMPL_GAUSS_NEWTON_IMPL_H

// The definitions of Refinement/Gauss_newton.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Refinement/Gauss_newton.h>

#include <array>
#include <string>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE bool has_supernodal_cholesky() { return internal::has_supernodal_factorization(); }

SHAPE_INTERPOLATION_INLINE
Gauss_newton_refinement::Gauss_newton_refinement(int iterations, double tolerance,
                                                 Cholesky_factorization factorization, double initial_damping)
  : internal::Counted_refinement<Gauss_newton_refinement>("the number of refinement iterations", iterations),
    m_tolerance(tolerance), m_factorization(factorization), m_initial_damping(initial_damping)
{
  internal::require_finite_non_negative("the refinement tolerance", tolerance);
  if(!(initial_damping > 0) || !std::isfinite(initial_damping))
    throw Invalid_input("Gauss-Newton refinement: the initial damping must be positive and finite, got " +
                        internal::exact_number(initial_damping));
  if(factorization == Cholesky_factorization::Supernodal && !has_supernodal_cholesky())
    throw Invalid_input("Gauss-Newton refinement: the supernodal Cholesky factorization needs a build with "
                        "CHOLMOD (SHAPE_INTERPOLATION_HAS_CHOLMOD)");
}

SHAPE_INTERPOLATION_INLINE Cholesky_factorization
Gauss_newton_refinement::resolved_factorization(Cholesky_factorization factorization, Eigen::Index unknowns)
{
  if(factorization == Cholesky_factorization::Automatic)
    return has_supernodal_cholesky() && unknowns >= supernodal_unknowns ? Cholesky_factorization::Supernodal
                                                                         : Cholesky_factorization::Simplicial;
  return factorization;
}

SHAPE_INTERPOLATION_INLINE Gauss_newton_refinement::State
Gauss_newton_refinement::prepare(const Triangle_connectivity& c, const std::vector<bool>& movable) const
{
  if(movable.size() != c.number_of_vertices())
    throw Invalid_input("Gauss-Newton refinement: got " + std::to_string(movable.size()) +
                        " movable flags for " + std::to_string(c.number_of_vertices()) + " vertices");
  return prepare_movable(c, &movable);
}

SHAPE_INTERPOLATION_INLINE void
Gauss_newton_refinement::refine(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
                                Point_matrix& x, int iterations) const
{
  refine(state, c, targets, x, iterations, No_observer());
}

SHAPE_INTERPOLATION_INLINE void
Gauss_newton_refinement::refine(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
                                Point_matrix& x, int iterations, const Proximal_term& proximal) const
{
  minimise(state, c, targets, x, iterations, proximal, No_observer());
}

SHAPE_INTERPOLATION_INLINE bool
Gauss_newton_refinement::assemble_damped_system(const State& state, const Triangle_connectivity& c,
                                                const Intrinsic_targets& targets, const Point_matrix& x,
                                                const Proximal_term& proximal, double proximal_weight,
                                                double squared_residuals, Eigen::SparseMatrix<double>& matrix,
                                                Damped_system& system)
{
  double* values = matrix.valuePtr();
  std::fill(values, values + matrix.nonZeros(), 0.);
  assemble(state, c, targets, x, values, system.gradient);
  if(proximal_weight > 0)
    add_proximal_term(state, x, *proximal.center, proximal_weight, values, system.gradient);
  const Eigen::Index size = state.number_of_unknowns();
  double mean = 0;
  for(Eigen::Index u = 0; u < size; ++u)
    mean += system.diagonal[u] = values[state.m_diagonal[u]];
  mean /= static_cast<double>(size);
  for(Eigen::Index u = 0; u < size; u += 3)
    system.damping.segment<3>(u).setConstant(system.diagonal.segment<3>(u).sum() / 3 + 1e-12 * mean);
  return mean > 0 && !converged(system.gradient, system.damping, squared_residuals);
}

SHAPE_INTERPOLATION_INLINE Gauss_newton_refinement::State
Gauss_newton_refinement::prepare_movable(const Triangle_connectivity& c, const std::vector<bool>* movable) const
{
  State s;
  s.m_edges = c.number_of_edges();
  s.m_interior = c.interior_edges().size();
  const int m = rank_movable_vertices(c, movable, s);
  if(m == 0)
    return s;
  std::vector<std::pair<int, int> > pairs = list_residuals(c, s);
  // Reorder the unknowns by approximate minimum degree.
  const std::vector<int> position = vertex_order(m, pairs);
  throw_if_cancelled();
  for(int& r : s.m_rank)
    if(r >= 0)
      r = position[static_cast<std::size_t>(r)];
  for(std::pair<int, int>& p : pairs)
    p = std::make_pair(position[static_cast<std::size_t>(p.first)], position[static_cast<std::size_t>(p.second)]);
  const Block_pattern pattern(m, pairs);
  place_value_slots(c, pattern, s);
  throw_if_cancelled();
  s.m_factorization = resolved_factorization(m_factorization, s.number_of_unknowns());
  const bool supernodal = s.m_factorization == Cholesky_factorization::Supernodal;
  s.m_pool = internal::Analysed_solver_pool<Solver>(pattern.matrix(), [supernodal] {
    return internal::make_sparse_cholesky(supernodal);
  });
  s.m_factorization_flops = s.m_pool.acquire().solver().factorization_flops();
  return s;
}

SHAPE_INTERPOLATION_INLINE int
Gauss_newton_refinement::rank_movable_vertices(const Triangle_connectivity& c, const std::vector<bool>* movable,
                                               State& s)
{
  const int n = static_cast<int>(c.number_of_vertices());
  s.m_rank.assign(static_cast<std::size_t>(n), -1);
  int m = 0;
  for(int v = 0; v < n; ++v)
  {
    const bool in_face = c.vertex_faces_begin(v) != c.vertex_faces_end(v);
    if(in_face && (movable == nullptr || (*movable)[static_cast<std::size_t>(v)]))
      s.m_rank[static_cast<std::size_t>(v)] = m++;
    else if(in_face)
      s.m_all_movable = false;
  }
  s.m_movable = static_cast<std::size_t>(m);
  return m;
}

SHAPE_INTERPOLATION_INLINE std::vector<std::pair<int, int> >
Gauss_newton_refinement::list_residuals(const Triangle_connectivity& c, State& s)
{
  auto is_movable = [&](int v) { return s.m_rank[static_cast<std::size_t>(v)] >= 0; };
  std::vector<std::pair<int, int> > pairs;
  auto couple = [&](int a, int b) {
    if(a != b && is_movable(a) && is_movable(b))
      pairs.emplace_back((std::min)(s.m_rank[a], s.m_rank[b]), (std::max)(s.m_rank[a], s.m_rank[b]));
  };
  for(std::size_t e = 0; e < s.m_edges; ++e)
  {
    const std::array<int, 2>& ab = c.edge(static_cast<int>(e));
    if(is_movable(ab[0]) || is_movable(ab[1]))
      s.m_edge_list.push_back(static_cast<int>(e));
    couple(ab[0], ab[1]);
  }
  for(std::size_t k = 0; k < s.m_interior; ++k)
  {
    const Interior_edge& ie = c.interior_edges()[k];
    if(is_movable(ie.i) || is_movable(ie.j) || is_movable(ie.k1) || is_movable(ie.k2))
      s.m_hinge_list.push_back(static_cast<int>(k));
    couple(ie.k1, ie.k2);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

SHAPE_INTERPOLATION_INLINE
Gauss_newton_refinement::Block_pattern::Block_pattern(int m, const std::vector<std::pair<int, int> >& pairs)
  : rows(static_cast<std::size_t>(m)), start(static_cast<std::size_t>(m) + 1, 0)
{
  for(int b = 0; b < m; ++b)
    rows[b].push_back(b);
  for(const std::pair<int, int>& p : pairs)
    rows[(std::max)(p.first, p.second)].push_back((std::min)(p.first, p.second));
  for(int b = 0; b < m; ++b)
  {
    std::sort(rows[b].begin(), rows[b].end());
    start[b + 1] = start[b] + 9 * static_cast<int>(rows[b].size());
  }
}

SHAPE_INTERPOLATION_INLINE void
Gauss_newton_refinement::Block_pattern::block(int a, int b, int& base, int& stride) const
{
  const std::vector<int>& rb = rows[b];
  base = start[b] + 3 * static_cast<int>(std::lower_bound(rb.begin(), rb.end(), a) - rb.begin());
  stride = 3 * static_cast<int>(rb.size());
}

SHAPE_INTERPOLATION_INLINE Eigen::SparseMatrix<double> Gauss_newton_refinement::Block_pattern::matrix() const
{
  const int m = static_cast<int>(rows.size());
  const Eigen::Index size = 3 * static_cast<Eigen::Index>(m);
  std::vector<int> outer(static_cast<std::size_t>(size) + 1), inner(static_cast<std::size_t>(start[m]));
  for(int b = 0; b < m; ++b)
    for(int col = 0; col < 3; ++col)
    {
      int slot = outer[3 * b + col] = start[b] + 3 * col * static_cast<int>(rows[b].size());
      for(int a : rows[b])
        for(int r = 0; r < 3; ++r)
          inner[slot++] = 3 * a + r;
    }
  outer.back() = start[m];
  const std::vector<double> zeros(inner.size(), 0.);
  return Eigen::Map<const Eigen::SparseMatrix<double> >(size, size, start[m], outer.data(), inner.data(),
                                                        zeros.data());
}

SHAPE_INTERPOLATION_INLINE void
Gauss_newton_refinement::place_value_slots(const Triangle_connectivity& c, const Block_pattern& pattern, State& s)
{
  auto slot = [&](int vp, int vq) {
    const int a = s.m_rank[vp], b = s.m_rank[vq];
    State::Slot sl{-1, 0, 0};
    int stride;
    if(a < 0 || b < 0)
      return sl;
    if(a <= b)
    {
      pattern.block(a, b, sl.base, stride);
      sl.row_step = 1;
      sl.col_step = stride;
    }
    else
    {
      pattern.block(b, a, sl.base, stride);
      sl.row_step = stride;
      sl.col_step = 1;
    }
    return sl;
  };
  s.m_edge_slots.reserve(3 * s.m_edge_list.size());
  for(int e : s.m_edge_list)
  {
    const std::array<int, 2>& ab = c.edge(e);
    s.m_edge_slots.push_back(slot(ab[0], ab[0]));
    s.m_edge_slots.push_back(slot(ab[1], ab[1]));
    s.m_edge_slots.push_back(slot(ab[0], ab[1]));
  }
  s.m_hinge_slots.reserve(10 * s.m_hinge_list.size());
  for(int k : s.m_hinge_list)
  {
    const Interior_edge& ie = c.interior_edges()[static_cast<std::size_t>(k)];
    const int v[4] = {ie.i, ie.j, ie.k1, ie.k2};
    for(int p = 0; p < 4; ++p)
      for(int q = p; q < 4; ++q)
        s.m_hinge_slots.push_back(slot(v[p], v[q]));
  }
  const int m = static_cast<int>(s.m_movable);
  s.m_diagonal.resize(3 * static_cast<std::size_t>(m));
  for(int b = 0; b < m; ++b)
  {
    int base, stride;
    pattern.block(b, b, base, stride);
    for(int k = 0; k < 3; ++k)
      s.m_diagonal[3 * b + k] = base + k + k * stride;
  }
}

SHAPE_INTERPOLATION_INLINE std::vector<int>
Gauss_newton_refinement::vertex_order(int n, const std::vector<std::pair<int, int> >& pairs)
{
  std::vector<Eigen::Triplet<double> > triplets;
  triplets.reserve(2 * pairs.size() + static_cast<std::size_t>(n));
  for(int v = 0; v < n; ++v)
    triplets.emplace_back(v, v, 1.);
  for(const std::pair<int, int>& p : pairs)
  {
    triplets.emplace_back(p.first, p.second, 1.);
    triplets.emplace_back(p.second, p.first, 1.);
  }
  Eigen::SparseMatrix<double> graph(n, n);
  graph.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  Eigen::AMDOrdering<int>()(graph, order);
  std::vector<int> rank(static_cast<std::size_t>(n));
  for(int k = 0; k < n; ++k)
    rank[order.indices()[k]] = k;
  return rank;
}

SHAPE_INTERPOLATION_INLINE void
Gauss_newton_refinement::check(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
                               const Point_matrix& x)
{
  if(state.m_rank.size() != c.number_of_vertices() || state.m_edges != c.number_of_edges() ||
     state.m_interior != c.interior_edges().size())
    throw Invalid_input("Gauss-Newton refinement: the state was prepared for another connectivity");
  internal::check_refinement_input("Gauss-Newton refinement", c, targets, x);
}

SHAPE_INTERPOLATION_INLINE void
Gauss_newton_refinement::assemble(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
                                  const Point_matrix& x, double* values, Eigen::VectorXd& gradient)
{
  gradient.setZero();
  const std::vector<int>& rank = state.m_rank;
  auto add = [values](const State::Slot& s, const Eigen::Vector3d& gp, const Eigen::Vector3d& gq, double sign) {
    if(s.base < 0)
      return;
    for(int col = 0; col < 3; ++col)
    {
      const double w = sign * gq[col];
      double* v = values + s.base + col * s.col_step;
      for(int row = 0; row < 3; ++row)
        v[row * s.row_step] += w * gp[row];
    }
  };
  auto add_gradient = [&](int v, const Eigen::Vector3d& g) {
    if(rank[v] >= 0)
      gradient.segment<3>(3 * rank[v]) += g;
  };
  const State::Slot* edge_slot = state.m_edge_slots.data();
  const State::Slot* hinge_slot = state.m_hinge_slots.data();
  internal::visit_intrinsic_residuals_at(
    c, targets, x, state.m_edge_list.size(), [&](std::size_t n) { return state.m_edge_list[n]; },
    state.m_hinge_list.size(), [&](std::size_t n) { return state.m_hinge_list[n]; },
    [&](int e, double r, const Eigen::Vector3d& g) {
      const std::array<int, 2>& ab = c.edge(e);
      add_gradient(ab[0], r * g);
      add_gradient(ab[1], -r * g);
      add(edge_slot[0], g, g, 1);
      add(edge_slot[1], g, g, 1);
      add(edge_slot[2], g, g, -1);
      edge_slot += 3;
    },
    [&](int k, double r, std::array<Eigen::Vector3d, 4>& g) {
      const Interior_edge& ie = c.interior_edges()[static_cast<std::size_t>(k)];
      if(ie.k1 == ie.k2) // both tips are one vertex: it gets the sum of their gradients
      {
        g[2] += g[3];
        g[3].setZero();
      }
      const int v[4] = {ie.i, ie.j, ie.k1, ie.k2};
      for(int p = 0; p < 4; ++p)
        add_gradient(v[p], r * g[p]);
      for(int p = 0; p < 4; ++p)
        for(int q = p; q < 4; ++q)
          add(*hinge_slot++, g[p], g[q], 1);
    });
}

SHAPE_INTERPOLATION_INLINE double
Gauss_newton_refinement::proximal_weight_per_unknown(const State& state, const Triangle_connectivity& c,
                                                     const Intrinsic_targets& targets, const Point_matrix& x,
                                                     const Proximal_term& proximal)
{
  if(!(proximal.weight >= 0) || !std::isfinite(proximal.weight))
    throw Invalid_input("Gauss-Newton refinement: the proximal weight must be finite and non-negative");
  if(proximal.center == nullptr || proximal.weight == 0 || state.m_movable == 0 || c.number_of_edges() == 0)
    return 0;
  if(proximal.center->rows() != x.rows() || !proximal.center->allFinite())
    throw Invalid_input("Gauss-Newton refinement: the proximal center needs one finite row per vertex");
  double mean_length = 0;
  for(double l : targets.edge_lengths)
    mean_length += l;
  mean_length /= static_cast<double>(targets.edge_lengths.size());
  return proximal.weight * static_cast<double>(c.number_of_edges()) /
         (static_cast<double>(state.m_movable) * mean_length * mean_length);
}

SHAPE_INTERPOLATION_INLINE double
Gauss_newton_refinement::proximal_distance(const State& state, const Point_matrix& y, const Point_matrix& center)
{
  double sum = 0;
  for(Eigen::Index v = 0; v < y.rows(); ++v)
    if(state.m_rank[static_cast<std::size_t>(v)] >= 0)
      sum += (y.row(v) - center.row(v)).squaredNorm();
  return sum;
}

SHAPE_INTERPOLATION_INLINE void
Gauss_newton_refinement::add_proximal_term(const State& state, const Point_matrix& x, const Point_matrix& center,
                                           double weight, double* values, Eigen::VectorXd& gradient)
{
  for(Eigen::Index v = 0; v < x.rows(); ++v)
  {
    const int r = state.m_rank[static_cast<std::size_t>(v)];
    if(r < 0)
      continue;
    gradient.segment<3>(3 * r) += weight * (x.row(v) - center.row(v)).transpose();
    for(int k = 0; k < 3; ++k)
      values[state.m_diagonal[static_cast<std::size_t>(3 * r + k)]] += weight;
  }
}

SHAPE_INTERPOLATION_INLINE double
Gauss_newton_refinement::listed_energy(const State& state, const Triangle_connectivity& c,
                                       const Intrinsic_targets& targets, const Point_matrix& x)
{
  double sum = 0;
  for(int e : state.m_edge_list)
    sum += internal::squared_edge_residual(c, targets, x, static_cast<std::size_t>(e));
  for(int k : state.m_hinge_list)
    sum += internal::squared_hinge_residual(c, targets, x, static_cast<std::size_t>(k));
  return sum / static_cast<double>(c.number_of_edges());
}

SHAPE_INTERPOLATION_INLINE bool
Gauss_newton_refinement::converged(const Eigen::VectorXd& gradient, const Eigen::VectorXd& diagonal,
                                   double squared_residual)
{
  const double scale = 1e-14 * std::sqrt(squared_residual);
  for(Eigen::Index u = 0; u < gradient.size(); ++u)
    if(std::abs(gradient[u]) > scale * std::sqrt(diagonal[u]))
      return false;
  return true;
}

SHAPE_INTERPOLATION_INLINE void
Gauss_newton_refinement::apply(const State& state, const Point_matrix& x, const Eigen::VectorXd& step,
                               Point_matrix& trial)
{
  for(Eigen::Index v = 0; v < x.rows(); ++v)
  {
    const int r = state.m_rank[static_cast<std::size_t>(v)];
    if(r >= 0)
      trial.row(v) = x.row(v) + step.segment<3>(3 * r).transpose();
  }
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_IMPL_GAUSS_NEWTON_IMPL_H
