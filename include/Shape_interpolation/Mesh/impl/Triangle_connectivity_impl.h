// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MESH_IMPL_TRIANGLE_CONNECTIVITY_IMPL_H
#define SHAPE_INTERPOLATION_MESH_IMPL_TRIANGLE_CONNECTIVITY_IMPL_H

// The definitions of Triangle_connectivity.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Mesh/Triangle_connectivity.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE
Triangle_connectivity::Triangle_connectivity(std::size_t number_of_vertices, std::vector<std::array<int, 3> > faces)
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

SHAPE_INTERPOLATION_INLINE void Triangle_connectivity::build_edges()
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

SHAPE_INTERPOLATION_INLINE int Triangle_connectivity::third_vertex(int f, int a, int b) const
{
  for(int v : m_faces[f])
    if(v != a && v != b)
      return v;
  return -1; // unreachable for a valid face
}

SHAPE_INTERPOLATION_INLINE void Triangle_connectivity::build_vertex_faces()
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

SHAPE_INTERPOLATION_INLINE void Triangle_connectivity::build_components()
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

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_MESH_IMPL_TRIANGLE_CONNECTIVITY_IMPL_H
