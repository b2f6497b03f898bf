// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_HIERARCHY_IMPL_PATCH_HIERARCHY_IMPL_H
#define SHAPE_INTERPOLATION_HIERARCHY_IMPL_PATCH_HIERARCHY_IMPL_H

// The definitions of Patch_hierarchy.h (see internal/Compiled_definitions.h).

#include <Shape_interpolation/Hierarchy/Patch_hierarchy.h>

#include <algorithm>
#include <limits>

namespace Shape_interpolation {

SHAPE_INTERPOLATION_INLINE
Patch_hierarchy::Patch_hierarchy(const Triangle_connectivity& c, int patches_per_node, unsigned int seed,
                                 int leaf_faces)
  : m_connectivity(&c), m_patches_per_node(patches_per_node), m_leaf_faces(leaf_faces),
    m_random(seed)
{
  internal::require_at_least("patches_per_node", patches_per_node, 2);
  internal::require_at_least("leaf_faces", leaf_faces, 0);
  const int nf = static_cast<int>(c.number_of_faces());
  m_mark.assign(nf, 0);
  m_label.assign(nf, -1);
  m_distance.assign(nf, 0);
  std::vector<std::vector<int> > component_faces(c.number_of_components());
  for(int f = 0; f < nf; ++f)
    component_faces[c.face_component(f)].push_back(f);
  for(std::vector<int>& faces : component_faces)
  {
    m_roots.push_back(static_cast<int>(m_nodes.size()));
    add_node(std::move(faces), -1, 0);
  }
  for(std::size_t n = 0; n < m_nodes.size(); ++n)
    split(static_cast<int>(n));
  m_connectivity = nullptr;
}

SHAPE_INTERPOLATION_INLINE void Patch_hierarchy::add_node(std::vector<int> faces, int parent, int level)
{
  Patch_node node;
  node.parent = parent;
  node.level = level;
  for(int f : faces)
    for(int v : m_connectivity->face(f))
      node.vertices.push_back(v);
  std::sort(node.vertices.begin(), node.vertices.end());
  node.vertices.erase(std::unique(node.vertices.begin(), node.vertices.end()), node.vertices.end());
  node.faces = std::move(faces);
  m_nodes.push_back(std::move(node));
}

SHAPE_INTERPOLATION_INLINE void Patch_hierarchy::split(int n)
{
  const std::vector<int> faces = m_nodes[n].faces; // copy: m_nodes grows below
  const int size = static_cast<int>(faces.size());
  if(size < (std::max)(m_patches_per_node, m_leaf_faces))
    return;

  const int in_patch = new_stamp();
  for(int f : faces)
    m_mark[f] = in_patch;

  std::vector<int> frontier = farthest_seeds(faces, in_patch);
  for(int s = 0; s < m_patches_per_node; ++s)
    m_label[frontier[s]] = s;
  // Simultaneous region growing: breadth first from all seeds at once.
  for(std::size_t q = 0; q < frontier.size(); ++q)
  {
    const int f = frontier[q];
    for(int k = 0; k < 3; ++k)
    {
      const int g = m_connectivity->face_neighbor(f, k);
      if(g != -1 && m_mark[g] == in_patch && m_label[g] == -1)
      {
        m_label[g] = m_label[f];
        frontier.push_back(g);
      }
    }
  }
  std::vector<std::vector<int> > regions(m_patches_per_node);
  for(int f : faces)
    regions[m_label[f]].push_back(f);
  for(int f : faces)
    m_label[f] = -1;

  std::vector<std::vector<int> > children;
  for(const std::vector<int>& region : regions)
  {
    std::vector<int> child = widened(region, in_patch);
    if(static_cast<int>(child.size()) == size)
      return; // cannot split this patch into smaller children: it stays a leaf
    children.push_back(std::move(child));
  }
  std::sort(children.begin(), children.end());
  children.erase(std::unique(children.begin(), children.end()), children.end());
  for(std::vector<int>& child : children)
  {
    m_nodes[n].children.push_back(static_cast<int>(m_nodes.size()));
    add_node(std::move(child), n, m_nodes[n].level + 1);
  }
}

SHAPE_INTERPOLATION_INLINE std::vector<int> Patch_hierarchy::farthest_seeds(const std::vector<int>& faces, int in_patch)
{
  const int size = static_cast<int>(faces.size());
  std::vector<int> seeds(1, faces[m_random.get_int(0, size)]);
  for(int f : faces)
    m_distance[f] = std::numeric_limits<int>::max();
  std::vector<int> queue;
  while(static_cast<int>(seeds.size()) < m_patches_per_node)
  {
    queue.assign(1, seeds.back());
    m_distance[seeds.back()] = 0;
    for(std::size_t q = 0; q < queue.size(); ++q)
    {
      const int f = queue[q];
      for(int k = 0; k < 3; ++k)
      {
        const int g = m_connectivity->face_neighbor(f, k);
        if(g != -1 && m_mark[g] == in_patch && m_distance[g] > m_distance[f] + 1)
        {
          m_distance[g] = m_distance[f] + 1;
          queue.push_back(g);
        }
      }
    }
    int best = -1;
    for(int f : faces)
      if(m_distance[f] > 0 && (best == -1 || m_distance[f] > m_distance[best]))
        best = f;
    seeds.push_back(best);
  }
  return seeds;
}

SHAPE_INTERPOLATION_INLINE std::vector<int> Patch_hierarchy::widened(const std::vector<int>& region, int in_patch)
{
  const int taken = new_stamp();
  std::vector<int> child;
  auto add = [&](int g) {
    if(g != -1 && m_mark[g] == in_patch)
    {
      m_mark[g] = taken;
      child.push_back(g);
    }
  };
  for(int f : region)
    add(f);
  for(int f : region)
    for(int k = 0; k < 3; ++k)
      add(m_connectivity->face_neighbor(f, k));
  for(int g : child)
    m_mark[g] = in_patch; // restore the patch mark for the next child
  std::sort(child.begin(), child.end());
  return child;
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_HIERARCHY_IMPL_PATCH_HIERARCHY_IMPL_H
