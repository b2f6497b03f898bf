// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MESH_TRIANGLE_CONNECTIVITY_H
#define SHAPE_INTERPOLATION_MESH_TRIANGLE_CONNECTIVITY_H

/// \file Triangle_connectivity.h
/// The indexed triangle connectivity that the numerical pipeline runs on.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <array>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// An interior edge seen from its two faces: halfedge i->j lies in face f1 whose third
/// vertex is k1; halfedge j->i lies in face f2 whose third vertex is k2.
struct Interior_edge
{
  int edge; ///< index of the edge
  int i;    ///< first vertex of the edge, the source of its halfedge in face f1
  int j;    ///< second vertex of the edge
  int k1;   ///< third vertex of face f1
  int k2;   ///< third vertex of face f2
  int f1;   ///< the face holding halfedge i->j
  int f2;   ///< the face holding halfedge j->i
};

/// \ingroup PkgShapeInterpolationRef
/// Indexed, orientation-consistent triangle connectivity: the only view of a mesh the
/// numerical pipeline uses (`Multiscale_interpolation::connectivity()`), and what the
/// metrics and refinement policies receive. Vertices are numbered as the vertex index map
/// of the poses numbers them; faces in the order of `faces(mesh)`, each rotated so that
/// its smallest vertex index comes first, which makes everything downstream independent of
/// the halfedge a mesh type happens to report for a face; edges in the order of their
/// first appearance in the faces.
class Triangle_connectivity
{
public:
  /// An empty connectivity.
  Triangle_connectivity() = default;

  /// The connectivity of `faces` (vertex index triples, consistently oriented) on
  /// `number_of_vertices` vertices.
  /// \throws Invalid_input for an index out of range, a face with a repeated vertex, an
  ///         edge of more than two faces or two faces of opposite orientation at an edge.

  Triangle_connectivity(std::size_t number_of_vertices, std::vector<std::array<int, 3> > faces);

  /// Number of vertices, including vertices of no face.
  std::size_t number_of_vertices() const { return m_number_of_vertices; }
  /// Number of faces.
  std::size_t number_of_faces() const { return m_faces.size(); }
  /// Number of edges.
  std::size_t number_of_edges() const { return m_edges.size(); }

  /// The faces, each rotated so that its smallest vertex index comes first.
  const std::vector<std::array<int, 3> >& faces() const { return m_faces; }
  /// Face `f`.
  const std::array<int, 3>& face(int f) const { return m_faces[f]; }
  /// The two vertices of edge `e`, smaller index first.
  const std::array<int, 2>& edge(int e) const { return m_edges[e]; }
  /// The edge of side `k` of face `f`, that is of halfedge face(f)[k] -> face(f)[(k+1)%3].
  int face_edge(int f, int k) const { return m_face_edges[f][k]; }
  /// The face across side `k` of face `f`, or -1 on the border.
  int face_neighbor(int f, int k) const
  {
    const std::array<int, 2>& ef = m_edge_faces[m_face_edges[f][k]];
    return ef[0] == f ? ef[1] : ef[0];
  }
  /// Index of edge `e` among the interior edges, or -1 for a border edge.
  int interior_index(int e) const { return m_interior_index[e]; }
  /// The interior edges (edges of two faces), in the order of their edge indices; the
  /// dihedral angles of `Intrinsic_targets` follow this order.
  const std::vector<Interior_edge>& interior_edges() const { return m_interior; }

  /// First of the faces incident to vertex `v`.
  const int* vertex_faces_begin(int v) const { return m_vf.data() + m_vf_start[v]; }
  /// Past the last of the faces incident to vertex `v`.
  const int* vertex_faces_end(int v) const { return m_vf.data() + m_vf_start[v + 1]; }

  /// Face-connected components (across edges), numbered 0.. in order of their first face.
  int number_of_components() const { return m_number_of_components; }
  /// The component of face `f`.
  int face_component(int f) const { return m_face_component[f]; }

private:
  void build_edges();
  int third_vertex(int f, int a, int b) const;
  void build_vertex_faces();
  void build_components();

  std::size_t m_number_of_vertices = 0;
  std::vector<std::array<int, 3> > m_faces;
  std::vector<std::array<int, 2> > m_edges;
  std::vector<std::array<int, 2> > m_edge_faces;
  std::vector<std::array<int, 3> > m_face_edges;
  std::vector<int> m_interior_index;
  std::vector<Interior_edge> m_interior;
  std::vector<int> m_vf_start, m_vf;
  std::vector<int> m_face_component;
  int m_number_of_components = 0;
};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Mesh/impl/Triangle_connectivity_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_MESH_TRIANGLE_CONNECTIVITY_H
