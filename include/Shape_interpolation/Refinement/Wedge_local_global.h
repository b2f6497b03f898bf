// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_REFINEMENT_WEDGE_LOCAL_GLOBAL_H
#define SHAPE_INTERPOLATION_REFINEMENT_WEDGE_LOCAL_GLOBAL_H

/// \file Wedge_local_global.h
/// %Refinement policy: local/global ("as-rigid-as-possible") alignment of rest wedges built
/// from the blended intrinsic targets.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Intrinsic_coordinates.h>
#include <Shape_interpolation/internal/Rest_wedges.h>
#include <Shape_interpolation/internal/Three_column_solve.h>
#include <Shape_interpolation/Rigid_motion.h>
#include <Shape_interpolation/Triangle_connectivity.h>
#include <Shape_interpolation/internal/Counted_refinement.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numeric>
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
/// together. Weights 1/l*^2 would make the energy scale-relative like E, but the matrix
/// would depend on the targets: factored at every call they lower the reached E somewhat
/// at the price of a factorization per frame, and a few conjugate-gradient steps
/// preconditioned by the uniform factorization converge too slowly on irregular meshes
/// (figures in \ref md_doc_benchmarks "Benchmarks").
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
    std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > m_solver;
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

  /// Builds the elements of `c`, numbers the unknowns and factors the matrix of the global step.
  /// \throws Numerical_failure if the factorization fails.
  State prepare(const Triangle_connectivity& c) const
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

    if(state.m_unknowns == 0)
      return state;
    // Entry of an edge: minus the number of elements holding it; only the lower triangle
    // is given, the only part SimplicialLDLT reads.
    std::vector<double> multiplicity(c.number_of_edges(), 0.);
    for(const internal::Refinement_element& el : state.m_elements)
      for(int k = 0; k < el.number_of_edges(); ++k)
        multiplicity[el.edges[k]] += 1;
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
    state.m_solver.reset(new Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> >(matrix));
    if(state.m_solver->info() != Eigen::Success)
      throw Numerical_failure("wedge refinement: factorization of the global matrix failed");
    return state;
  }

  using internal::Counted_refinement<Wedge_local_global_refinement>::refine;

  /// Improves `x` in place towards the minimum of `intrinsic_energy(c, targets, x)` by at
  /// most `iterations` local/global iterations (`iterations()` when not given), E evaluated
  /// as `checks` says; E does not increase, rows of vertices in no face are not touched,
  /// and the mesh keeps its place (see the class description).
  /// \throws Invalid_input if `state` was not prepared for `c`, or `targets` or `x` do not
  ///         match `c`.
  void refine(const State& state, const Triangle_connectivity& c, const Intrinsic_targets& targets,
              Point_matrix& x, int iterations, Energy_checks checks = Energy_checks::every_iteration) const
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

    const std::vector<internal::Rest_element_shape> rest = rest_shapes(state, targets);
    double best_energy = intrinsic_energy(c, targets, x), previous = best_energy;
    Point_matrix current = x, best;
    Row_points rows = x;
    Row_points rhs(state.m_unknowns + 1, 3);
    Eigen::Matrix<double, Eigen::Dynamic, 3> solution(state.m_unknowns, 3);
    for(int it = 0; it < iterations; ++it)
    {
      assemble_right_hand_side(state, rest, rows, rhs);
      solution = rhs.topRows(state.m_unknowns);
      internal::solve_three_columns(*state.m_solver, solution);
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

  /// The rest wedge of the interior edge from i to j with target lengths `lengths` =
  /// (|ij|, |ik1|, |jk1|, |ik2|, |jk2|) and target dihedral angle `angle` (radians, the
  /// convention of `signed_dihedral_angle()`): the rows are i, j, k1 and k2 in the local
  /// frame (i at the origin, j on the x axis, k1 in the xy plane, y > 0).
  static Eigen::Matrix<double, 4, 3> rest_wedge(const std::array<double, 5>& lengths, double angle)
  {
    const internal::Rest_element_shape r = internal::wedge_rest_shape(lengths, angle);
    Eigen::Matrix<double, 4, 3> p;
    p << 0, 0, 0, r.s, 0, 0, r.x1, r.y1, 0, r.x2, r.y2c, r.y2s;
    return p;
  }

private:
  // Positions with the coordinates of a vertex next to each other in memory, for the local
  // step's reads and writes by vertex.
  typedef Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> Row_points;

  static std::vector<internal::Rest_element_shape> rest_shapes(const State& state, const Intrinsic_targets& targets)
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

  // Local step (a rotation per element) fused with the assembly of the global step's
  // right-hand side; row m_unknowns collects the pinned vertices' terms and is dropped.
  static void assemble_right_hand_side(const State& state, const std::vector<internal::Rest_element_shape>& rest,
                                       const Row_points& x, Row_points& rhs)
  {
    rhs.setZero();
    Eigen::Vector3d d[5], e[5];
    for(std::size_t k = 0; k < rest.size(); ++k)
    {
      const internal::Refinement_element& el = state.m_elements[k];
      const int ne = el.number_of_edges();
      internal::rest_edge_vectors(rest[k], d);
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      double dd = 0, ee = 0;
      for(int q = 0; q < ne; ++q)
      {
        e[q] = (x.row(el.vertices[internal::element_edge_ends[q][1]]) -
                x.row(el.vertices[internal::element_edge_ends[q][0]])).transpose();
        covariance.noalias() += d[q] * e[q].transpose();
        dd += d[q].squaredNorm();
        ee += e[q].squaredNorm();
      }
      // sqrt(sum |d|^2 sum |e|^2) >= sum |d| |e| >= trace(R covariance) for every rotation R
      const Eigen::Matrix3d R = internal::closest_rotation_from_trace_bound(covariance, std::sqrt(dd * ee));
      for(int q = 0; q < ne; ++q)
      {
        const Eigen::RowVector3d v = (R * d[q]).transpose();
        rhs.row(state.m_column[el.vertices[internal::element_edge_ends[q][1]]]) += v;
        rhs.row(state.m_column[el.vertices[internal::element_edge_ends[q][0]]]) -= v;
      }
    }
  }

  // Moves every component of `y` by the rigid motion best fitting it onto `x`.
  static void align_components(const State& state, const Point_matrix& x, Point_matrix& y)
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

};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_REFINEMENT_WEDGE_LOCAL_GLOBAL_H
