// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_NODE_CORRESPONDENCES_IMPL_H
#define SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_NODE_CORRESPONDENCES_IMPL_H

// The definitions of Hierarchy/internal/Node_correspondences.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Hierarchy/internal/Node_correspondences.h>

#include <algorithm>
#include <map>
#include <utility>

namespace Shape_interpolation {
namespace internal {

SHAPE_INTERPOLATION_INLINE Node_correspondences
make_node_correspondences(const Triangle_connectivity& c,
                          const std::vector<Patch_node>& nodes, const Patch_node& node)
{
  Node_correspondences result;
  Blending_stencil& stencil = result.stencil;
  stencil.number_of_vertices = static_cast<int>(node.vertices.size());
  const int m = static_cast<int>(node.children.size());
  std::vector<std::vector<std::pair<int, int> > > copies(node.vertices.size()); // (child, child-local index)
  stencil.to_node.resize(m);
  for(int k = 0; k < m; ++k)
  {
    const Patch_node& child = nodes[node.children[k]];
    std::vector<int>& to_node = stencil.to_node[k];
    to_node.resize(child.vertices.size());
    for(std::size_t i = 0; i < child.vertices.size(); ++i)
    {
      to_node[i] = local_index(node.vertices, child.vertices[i]);
      copies[to_node[i]].push_back({k, static_cast<int>(i)});
    }
    std::vector<int> edges;
    for(int f : child.faces)
      for(int s = 0; s < 3; ++s)
        edges.push_back(c.face_edge(f, s));
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for(int e : edges)
    {
      Blending_row row;
      row.patch = k;
      row.pi = local_index(child.vertices, c.edge(e)[0]);
      row.pj = local_index(child.vertices, c.edge(e)[1]);
      row.i = to_node[row.pi];
      row.j = to_node[row.pj];
      row.edge = e;
      stencil.rows.push_back(row);
    }
  }
  std::map<std::pair<int, int>, std::size_t> overlap_of;
  for(const std::vector<std::pair<int, int> >& list : copies)
    for(std::size_t x = 0; x < list.size(); ++x)
      for(std::size_t y = x + 1; y < list.size(); ++y)
      {
        const std::pair<int, int> key(list[x].first, list[y].first);
        auto it = overlap_of.find(key);
        if(it == overlap_of.end())
        {
          it = overlap_of.emplace(key, result.overlaps.size()).first;
          Patch_overlap o;
          o.first = key.first;
          o.second = key.second;
          result.overlaps.push_back(o);
        }
        result.overlaps[it->second].vertex_pairs.push_back({list[x].second, list[y].second});
      }
  return result;
}

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_HIERARCHY_INTERNAL_NODE_CORRESPONDENCES_IMPL_H
