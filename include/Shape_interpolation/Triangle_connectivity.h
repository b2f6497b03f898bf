// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_TRIANGLE_CONNECTIVITY_H
#define SHAPE_INTERPOLATION_TRIANGLE_CONNECTIVITY_H

/// \file Triangle_connectivity.h
/// The indexed triangle connectivity that the numerical pipeline runs on.

#include <Shape_interpolation/Errors.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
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

  Triangle_connectivity(std::size_t number_of_vertices, std::vector<std::array<int, 3> > faces)
    : m_number_of_vertices(number_of_vertices), m_faces(std::move(faces))
  {
    for(std::array<int, 3>& f : m_faces)
    {
      for(int v : f)
        if(v < 0 || static_cast<std::size_t>(v) >= m_number_of_vertices)
          throw Invalid_input("a face refers to a vertex index out of range");
      if(f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
        throw Invalid_input("a face has a repeated vertex");
      std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    }
    build_edges();
    build_vertex_faces();
    build_components();
  }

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
  void build_edges()
  {
    std::unordered_map<std::uint64_t, int> index;
    index.reserve(m_faces.size() * 2);
    m_face_edges.resize(m_faces.size());
    std::vector<std::array<int, 2> > first_halfedge; // (face, side) of the first occurrence
    for(std::size_t f = 0; f < m_faces.size(); ++f)
    {
      for(int k = 0; k < 3; ++k)
      {
        const int a = m_faces[f][k], b = m_faces[f][(k + 1) % 3];
        const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
                                  static_cast<std::uint32_t>(std::max(a, b));
        auto it = index.find(key);
        if(it == index.end())
        {
          const int e = static_cast<int>(m_edges.size());
          index.emplace(key, e);
          m_edges.push_back({std::min(a, b), std::max(a, b)});
          m_edge_faces.push_back({static_cast<int>(f), -1});
          first_halfedge.push_back({static_cast<int>(f), k});
          m_face_edges[f][k] = e;
          continue;
        }
        const int e = it->second;
        if(m_edge_faces[e][1] != -1)
          throw Invalid_input("non-manifold edge (" + std::to_string(a) + ", " + std::to_string(b) +
                              ") shared by more than two faces");
        const std::array<int, 2> fk = first_halfedge[e];
        if(m_faces[fk[0]][fk[1]] == a)
          throw Invalid_input("inconsistently oriented faces at edge (" + std::to_string(a) + ", " +
                              std::to_string(b) + ")");
        m_edge_faces[e][1] = static_cast<int>(f);
        m_face_edges[f][k] = e;
      }
    }
    m_interior_index.assign(m_edges.size(), -1);
    for(std::size_t e = 0; e < m_edges.size(); ++e)
    {
      if(m_edge_faces[e][1] == -1)
        continue;
      const std::array<int, 2> fk = first_halfedge[e];
      const std::array<int, 3>& f1 = m_faces[fk[0]];
      const int f2 = m_edge_faces[e][1];
      Interior_edge ie;
      ie.edge = static_cast<int>(e);
      ie.f1 = fk[0];
      ie.f2 = f2;
      ie.i = f1[fk[1]];
      ie.j = f1[(fk[1] + 1) % 3];
      ie.k1 = f1[(fk[1] + 2) % 3];
      ie.k2 = third_vertex(f2, ie.i, ie.j);
      m_interior_index[e] = static_cast<int>(m_interior.size());
      m_interior.push_back(ie);
    }
  }

  int third_vertex(int f, int a, int b) const
  {
    for(int v : m_faces[f])
      if(v != a && v != b)
        return v;
    return -1; // unreachable for a valid face
  }

  void build_vertex_faces()
  {
    m_vf_start.assign(m_number_of_vertices + 1, 0);
    for(const std::array<int, 3>& f : m_faces)
      for(int v : f)
        ++m_vf_start[v + 1];
    for(std::size_t v = 0; v < m_number_of_vertices; ++v)
      m_vf_start[v + 1] += m_vf_start[v];
    m_vf.resize(m_vf_start.back());
    std::vector<int> fill(m_vf_start.begin(), m_vf_start.end() - 1);
    for(std::size_t f = 0; f < m_faces.size(); ++f)
      for(int v : m_faces[f])
        m_vf[fill[v]++] = static_cast<int>(f);
  }

  void build_components()
  {
    m_face_component.assign(m_faces.size(), -1);
    m_number_of_components = 0;
    std::vector<int> stack;
    for(std::size_t s = 0; s < m_faces.size(); ++s)
    {
      if(m_face_component[s] != -1)
        continue;
      const int c = m_number_of_components++;
      m_face_component[s] = c;
      stack.push_back(static_cast<int>(s));
      while(!stack.empty())
      {
        const int f = stack.back();
        stack.pop_back();
        for(int k = 0; k < 3; ++k)
        {
          const int g = face_neighbor(f, k);
          if(g != -1 && m_face_component[g] == -1)
          {
            m_face_component[g] = c;
            stack.push_back(g);
          }
        }
      }
    }
  }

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

#endif // SHAPE_INTERPOLATION_TRIANGLE_CONNECTIVITY_H
