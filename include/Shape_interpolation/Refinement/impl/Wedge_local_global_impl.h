// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_IMPL_WEDGE_LOCAL_GLOBAL_IMPL_H
#define SHAPE_INTERPOLATION_REFINEMENT_IMPL_WEDGE_LOCAL_GLOBAL_IMPL_H

// The definitions of Refinement/Wedge_local_global.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Cancellation.h>
#include <Shape_interpolation/Refinement/Wedge_local_global.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE Wedge_local_global_refinement::State
Wedge_local_global_refinement::prepare(const Triangle_connectivity& c) const
{
  State state;
  const int n = static_cast<int>(c.number_of_vertices());
  state.m_vertices = c.number_of_vertices();
  state.m_faces = c.number_of_faces();
  state.m_edges = c.number_of_edges();

  state.m_elements.reserve(c.interior_edges().size());
  for(const Interior_edge& ie : c.interior_edges())
  {
    internal::Refinement_element el;
    el.vertices = {ie.i, ie.j, ie.k1, ie.k2};
    el.edges = {ie.edge, internal::face_edge_between(c, ie.f1, ie.i, ie.k1),
                internal::face_edge_between(c, ie.f1, ie.j, ie.k1), internal::face_edge_between(c, ie.f2, ie.i, ie.k2),
                internal::face_edge_between(c, ie.f2, ie.j, ie.k2)};
    el.angle = c.interior_index(ie.edge);
    state.m_elements.push_back(el);
  }
  for(std::size_t f = 0; f < c.number_of_faces(); ++f)
  {
    const int fi = static_cast<int>(f);
    if(c.face_neighbor(fi, 0) != -1 && c.face_neighbor(fi, 1) != -1 && c.face_neighbor(fi, 2) != -1)
      continue;
    const std::array<int, 3>& t = c.face(fi);
    internal::Refinement_element el;
    el.vertices = {t[0], t[1], t[2], -1};
    el.edges = {c.face_edge(fi, 0), c.face_edge(fi, 2), c.face_edge(fi, 1), -1, -1};
    el.angle = -1;
    state.m_elements.push_back(el);
  }

  // Vertex-connected components (union-find over the faces' vertices).
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int v) {
    while(parent[v] != v)
      v = parent[v] = parent[parent[v]];
    return v;
  };
  for(const std::array<int, 3>& t : c.faces())
    for(int k = 1; k < 3; ++k)
    {
      const int a = find(t[0]), b = find(t[k]);
      parent[(std::max)(a, b)] = (std::min)(a, b);
    }
  state.m_component.assign(n, -1);
  state.m_column.assign(n, -1);
  for(int v = 0; v < n; ++v)
  {
    if(c.vertex_faces_begin(v) == c.vertex_faces_end(v))
      continue;
    const int root = find(v);
    if(root == v) // the smallest vertex of its component
    {
      state.m_component[v] = static_cast<int>(state.m_pinned.size());
      state.m_pinned.push_back(v);
    }
    else
    {
      state.m_component[v] = state.m_component[root];
      state.m_column[v] = state.m_unknowns++;
    }
  }
  for(int v : state.m_pinned)
    state.m_column[v] = state.m_unknowns;

  state.m_solver = factored_matrix(state, c, {});
  return state;
}

SHAPE_INTERPOLATION_INLINE Wedge_local_global_refinement::State
Wedge_local_global_refinement::prepare(const Triangle_connectivity& c, const std::vector<double>& reference_lengths) const
{
  if(reference_lengths.size() != c.number_of_edges())
    throw Invalid_input("wedge refinement: " + std::to_string(reference_lengths.size()) + " reference lengths for " +
                        std::to_string(c.number_of_edges()) + " edges");
  for(std::size_t e = 0; e < reference_lengths.size(); ++e)
    if(!(reference_lengths[e] > 0) || !std::isfinite(reference_lengths[e]))
      throw Invalid_input("wedge refinement: the reference length of edge " + std::to_string(e) + " is " +
                          internal::exact_number(reference_lengths[e]) + ", not a positive finite length");
  State state = prepare(c);
  std::vector<double> sorted(reference_lengths);
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  state.m_relative_weights.resize(reference_lengths.size());
  for(std::size_t e = 0; e < reference_lengths.size(); ++e)
  {
    const double ratio = median / reference_lengths[e];
    state.m_relative_weights[e] =
      (std::max)(1 / relative_weight_range, (std::min)(ratio * ratio, relative_weight_range));
  }
  state.m_relative_solver = factored_matrix(state, c, state.m_relative_weights);
  return state;
}

SHAPE_INTERPOLATION_INLINE std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > >
Wedge_local_global_refinement::factored_matrix(const State& state, const Triangle_connectivity& c,
                                               const std::vector<double>& weights)
{
  if(state.m_unknowns == 0)
    return nullptr;
  // Entry of an edge: minus the summed weights of the elements holding it; only the lower
  // triangle is given, the only part SimplicialLDLT reads.
  std::vector<double> multiplicity(c.number_of_edges(), 0.);
  for(const internal::Refinement_element& el : state.m_elements)
    for(int k = 0; k < el.number_of_edges(); ++k)
      multiplicity[el.edges[k]] += weights.empty() ? 1. : weights[el.edges[k]];
  std::vector<double> diagonal(state.m_unknowns + 1, 0.);
  std::vector<Eigen::Triplet<double> > entries;
  entries.reserve(c.number_of_edges() + state.m_unknowns);
  for(std::size_t e = 0; e < c.number_of_edges(); ++e)
  {
    const int a = state.m_column[c.edge(static_cast<int>(e))[0]], b = state.m_column[c.edge(static_cast<int>(e))[1]];
    diagonal[a] += multiplicity[e];
    diagonal[b] += multiplicity[e];
    if(a < state.m_unknowns && b < state.m_unknowns)
      entries.emplace_back((std::max)(a, b), (std::min)(a, b), -multiplicity[e]);
  }
  for(int u = 0; u < state.m_unknowns; ++u)
    entries.emplace_back(u, u, diagonal[u]);
  Eigen::SparseMatrix<double> matrix(state.m_unknowns, state.m_unknowns);
  matrix.setFromTriplets(entries.begin(), entries.end());
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > solver(
    new Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> >(matrix));
  if(solver->info() != Eigen::Success)
    throw Numerical_failure("wedge refinement: factorization of the global matrix failed");
  return solver;
}

SHAPE_INTERPOLATION_INLINE void
Wedge_local_global_refinement::refine(const State& state, const Triangle_connectivity& c,
                                      const Intrinsic_targets& targets, Point_matrix& x, int iterations,
                                      Energy_checks checks) const
{
  iterate(state, Weighting::uniform, c, targets, x, iterations, checks);
}

SHAPE_INTERPOLATION_INLINE void
Wedge_local_global_refinement::iterate(const State& state, Weighting weighting, const Triangle_connectivity& c,
                                       const Intrinsic_targets& targets, Point_matrix& x, int iterations,
                                       Energy_checks checks) const
{
  if(state.m_vertices != c.number_of_vertices() || state.m_faces != c.number_of_faces() ||
     state.m_edges != c.number_of_edges())
    throw Invalid_input("wedge refinement: the state was prepared for another connectivity");
  if(targets.edge_lengths.size() != c.number_of_edges() ||
     targets.dihedral_angles.size() != c.interior_edges().size())
    throw Invalid_input("wedge refinement: the targets do not match the connectivity");
  if(static_cast<std::size_t>(x.rows()) != c.number_of_vertices())
    throw Invalid_input("wedge refinement: the positions do not match the connectivity");
  if(iterations <= 0 || state.m_unknowns == 0)
    return;

  const bool relative = weighting == Weighting::relative;
  const std::vector<double> uniform;
  const std::vector<double>& weights = relative ? state.m_relative_weights : uniform;
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> >& solver = relative ? *state.m_relative_solver : *state.m_solver;
  const std::vector<internal::Rest_element_shape> rest = rest_shapes(state, targets);
  double best_energy = intrinsic_energy(c, targets, x), previous = best_energy;
  Point_matrix current = x, best;
  Row_points rows = x;
  Row_points rhs(state.m_unknowns + 1, 3);
  Eigen::Matrix<double, Eigen::Dynamic, 3> solution(state.m_unknowns, 3);
  for(int it = 0; it < iterations; ++it)
  {
    throw_if_cancelled();
    assemble_right_hand_side(state, rest, weights, rows, rhs);
    solution = rhs.topRows(state.m_unknowns);
    solve_three_columns(solver, solution);
    for(std::size_t v = 0; v < state.m_column.size(); ++v)
    {
      const int col = state.m_column[v];
      if(col == state.m_unknowns)
        rows.row(v).setZero();
      else if(col >= 0)
        rows.row(v) = solution.row(col);
    }
    if(checks == Energy_checks::last_iteration && it + 1 < iterations)
      continue;
    current = rows;
    const double energy = intrinsic_energy(c, targets, current);
    if(energy < best_energy)
    {
      best_energy = energy;
      best = current;
    }
    if(!(energy < previous))
      break;
    previous = energy;
  }
  if(best.rows() == 0)
    return;
  // A rigid motion per component leaves E as it is (up to rounding): best stays below
  // the start.
  align_components(state, x, best);
  x.swap(best);
}

SHAPE_INTERPOLATION_INLINE Eigen::Matrix<double, 4, 3>
Wedge_local_global_refinement::rest_wedge(const std::array<double, 5>& lengths, double angle)
{
  const internal::Rest_element_shape r = internal::wedge_rest_shape(lengths, angle);
  Eigen::Matrix<double, 4, 3> p;
  p << 0, 0, 0, r.s, 0, 0, r.x1, r.y1, 0, r.x2, r.y2c, r.y2s;
  return p;
}

SHAPE_INTERPOLATION_INLINE std::vector<internal::Rest_element_shape>
Wedge_local_global_refinement::rest_shapes(const State& state, const Intrinsic_targets& targets)
{
  std::vector<internal::Rest_element_shape> rest(state.m_elements.size());
  const std::vector<double>& l = targets.edge_lengths;
  for(std::size_t k = 0; k < rest.size(); ++k)
  {
    const internal::Refinement_element& el = state.m_elements[k];
    const std::array<int, 5>& e = el.edges;
    rest[k] = el.angle >= 0
                ? internal::wedge_rest_shape({l[e[0]], l[e[1]], l[e[2]], l[e[3]], l[e[4]]},
                                             targets.dihedral_angles[el.angle])
                : internal::triangle_rest_shape({l[e[0]], l[e[1]], l[e[2]]});
  }
  return rest;
}

SHAPE_INTERPOLATION_INLINE void
Wedge_local_global_refinement::assemble_right_hand_side(const State& state,
                                                        const std::vector<internal::Rest_element_shape>& rest,
                                                        const std::vector<double>& weights, const Row_points& x,
                                                        Row_points& rhs)
{
  rhs.setZero();
  Eigen::Vector3d d[5], e[5];
  for(std::size_t k = 0; k < rest.size(); ++k)
  {
    const internal::Refinement_element& el = state.m_elements[k];
    const int ne = el.number_of_edges();
    internal::rest_edge_vectors(rest[k], d);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    double dd = 0, ee = 0, w[5] = {1, 1, 1, 1, 1};
    for(int q = 0; q < ne; ++q)
    {
      if(!weights.empty())
        w[q] = weights[el.edges[q]];
      e[q] = (x.row(el.vertices[internal::element_edge_ends[q][1]]) -
              x.row(el.vertices[internal::element_edge_ends[q][0]])).transpose();
      covariance.noalias() += w[q] * d[q] * e[q].transpose();
      dd += w[q] * d[q].squaredNorm();
      ee += w[q] * e[q].squaredNorm();
    }
    // sqrt(sum w |d|^2 sum w |e|^2) >= sum w |d| |e| >= trace(R covariance) for every rotation R
    const Eigen::Matrix3d R = internal::closest_rotation_from_trace_bound(covariance, std::sqrt(dd * ee));
    for(int q = 0; q < ne; ++q)
    {
      const Eigen::RowVector3d v = w[q] * (R * d[q]).transpose();
      rhs.row(state.m_column[el.vertices[internal::element_edge_ends[q][1]]]) += v;
      rhs.row(state.m_column[el.vertices[internal::element_edge_ends[q][0]]]) -= v;
    }
  }
}

SHAPE_INTERPOLATION_INLINE void
Wedge_local_global_refinement::align_components(const State& state, const Point_matrix& x, Point_matrix& y)
{
  const std::size_t nc = state.m_pinned.size();
  std::vector<Eigen::Vector3d> cx(nc, Eigen::Vector3d::Zero()), cy(nc, Eigen::Vector3d::Zero());
  std::vector<double> count(nc, 0.);
  std::vector<Eigen::Matrix3d> covariance(nc, Eigen::Matrix3d::Zero());
  for(std::size_t v = 0; v < state.m_component.size(); ++v)
    if(state.m_component[v] >= 0)
    {
      const int k = state.m_component[v];
      cx[k] += x.row(v).transpose();
      cy[k] += y.row(v).transpose();
      count[k] += 1;
    }
  for(std::size_t k = 0; k < nc; ++k)
  {
    cx[k] /= count[k];
    cy[k] /= count[k];
  }
  for(std::size_t v = 0; v < state.m_component.size(); ++v)
    if(state.m_component[v] >= 0)
    {
      const int k = state.m_component[v];
      covariance[k].noalias() += (y.row(v).transpose() - cy[k]) * (x.row(v) - cx[k].transpose());
    }
  std::vector<Eigen::Matrix3d> rotation(nc);
  for(std::size_t k = 0; k < nc; ++k)
    rotation[k] = closest_rotation_maximizing_trace(covariance[k]);
  for(std::size_t v = 0; v < state.m_component.size(); ++v)
    if(state.m_component[v] >= 0)
    {
      const int k = state.m_component[v];
      y.row(v) = (rotation[k] * (y.row(v).transpose() - cy[k]) + cx[k]).transpose();
    }
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_IMPL_WEDGE_LOCAL_GLOBAL_IMPL_H
