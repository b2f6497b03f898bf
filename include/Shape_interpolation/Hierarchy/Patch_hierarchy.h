// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_HIERARCHY_PATCH_HIERARCHY_H
#define SHAPE_INTERPOLATION_HIERARCHY_PATCH_HIERARCHY_H

/// \file Patch_hierarchy.h
/// The hierarchy of overlapping patches (paper section 3.3), built from connectivity only.

#include <Shape_interpolation/Errors.h>
#include <Shape_interpolation/Mesh/Triangle_connectivity.h>
#include <Shape_interpolation/internal/Compiled_definitions.h>

#include <CGAL/Random.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// One patch of the hierarchy.
struct Patch_node
{
  /// Faces of the patch (indices of `Triangle_connectivity`), increasing.
  std::vector<int> faces;
  /// Vertices of the patch, increasing; a vertex's position in this list is its local index.
  std::vector<int> vertices;
  /// Child patches (node indices); empty for a leaf.
  std::vector<int> children;
  /// Parent node, or -1 for a root.
  int parent = -1;
  /// Depth below the root (0 for a root).
  int level = 0;
};

namespace internal {

/// The position of `global` in the increasing list `sorted` (a node's local index of a
/// vertex or face it holds; `sorted.size()` if it is above every entry).
inline int local_index(const std::vector<int>& sorted, int global)
{
  return static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), global) - sorted.begin());
}

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// The two settings of a `Patch_hierarchy`: seed patches per split (m of the paper) and the
/// face count below which a patch is a leaf.
struct Patch_hierarchy_settings
{
  /// Seed patches per split, at least 2.
  int patches_per_node = 6;
  /// Patches of fewer faces than this (or than `patches_per_node`) are leaves; 0 gives the
  /// paper's leaves, of fewer than `patches_per_node` faces.
  int leaf_faces = 0;

  /// Refined meshes of at least this many faces get the wide hierarchy by default.
  static constexpr std::size_t wide_from_faces = 20000;

  /// The defaults of `Multiscale_interpolation` for a mesh of `number_of_faces` faces whose
  /// frames are refined (`refined`: the refinement policy's `is_enabled()`) or not: the wide
  /// hierarchy (24, 192) for refined meshes of at least `wide_from_faces` faces, the paper's
  /// (6, 0) otherwise. Wide nodes and large leaves give a tree of few levels and few nodes,
  /// so the hierarchy's part of a frame, its preprocessing and its memory shrink; its frames
  /// are coarser, which the refinement makes up for on large meshes, where the refined E
  /// depends more on the seed than on the hierarchy, and less so on small ones, hence the
  /// threshold. Without refinement the hierarchy's result is final, so the paper's method
  /// keeps the paper's hierarchy (see \ref md_doc_benchmarks "Benchmarks", "The default
  /// hierarchy of large meshes").
  static Patch_hierarchy_settings defaults_for(std::size_t number_of_faces, bool refined)
  {
    return refined && number_of_faces >= wide_from_faces ? Patch_hierarchy_settings{24, 192}
                                                         : Patch_hierarchy_settings{6, 0};
  }

  /// These settings with `patches_per_node` and `leaf_faces` in place of their own where
  /// those are given (a caller's options over `defaults_for()`).
  Patch_hierarchy_settings with(std::optional<int> patches_per_node, std::optional<int> leaf_faces) const
  {
    return {patches_per_node.value_or(this->patches_per_node), leaf_faces.value_or(this->leaf_faces)};
  }
};

/// \ingroup PkgShapeInterpolationRef
/// Recursive split of every face-connected component into `m` overlapping, connected
/// patches (paper section 3.3). A patch of fewer than `m` faces (or of fewer than
/// `leaf_faces`, if that is larger) is a leaf. Otherwise `m`
/// seed faces are chosen: the first at random, each next one farthest (in face steps) from
/// those chosen so far, which gives compact children of similar size; regions grow simultaneously (breadth first over
/// the edge-adjacent faces of the patch) until they meet, and each region is widened by one
/// strip: the faces of the patch that share an edge with it. Neighbouring children then
/// overlap by a strip of faces (at least the two faces at every shared region edge). If a
/// child would not be smaller than its parent, the patch stays a leaf. Identical children are merged.
/// Nodes are stored parents before children; the result is a function of the
/// connectivity, `m`, `leaf_faces` and the seed only.
class Patch_hierarchy
{
public:
  Patch_hierarchy() = default;

  /// Builds the hierarchy: patches of fewer than max(`patches_per_node`, `leaf_faces`)
  /// faces are leaves.
  /// \throws Invalid_input if `patches_per_node < 2` or `leaf_faces < 0`.
  Patch_hierarchy(const Triangle_connectivity& c, int patches_per_node, unsigned int seed, int leaf_faces = 0);

  /// All nodes, parents before children (`Patch_node::children` and `Patch_node::parent`
  /// index this vector).
  const std::vector<Patch_node>& nodes() const { return m_nodes; }
  /// One root per face-connected component, in order of the components.
  const std::vector<int>& roots() const { return m_roots; }
  /// The settings the hierarchy was built with.
  Patch_hierarchy_settings settings() const { return {m_patches_per_node, m_leaf_faces}; }

private:
  void add_node(std::vector<int> faces, int parent, int level);

  // Marks with a fresh stamp; m_mark[f] == m_stamp means "in the current set".
  int new_stamp() { return ++m_stamp; }

  void split(int n);

  // A random first seed, then each next seed the face farthest (breadth-first over edge
  // adjacency inside the patch) from the seeds so far; ties go to the earliest face.
  std::vector<int> farthest_seeds(const std::vector<int>& faces, int in_patch);

  // The region plus the faces of the patch that share an edge with it, sorted. Connected
  // because the region is.
  std::vector<int> widened(const std::vector<int>& region, int in_patch);

  const Triangle_connectivity* m_connectivity = nullptr;
  int m_patches_per_node = 6;
  int m_leaf_faces = 0; // patches of fewer faces than this or m_patches_per_node are leaves
  CGAL::Random m_random;
  std::vector<Patch_node> m_nodes;
  std::vector<int> m_roots;
  std::vector<int> m_mark;
  std::vector<int> m_label;
  std::vector<int> m_distance;
  int m_stamp = 0;
};

} // namespace Shape_interpolation

#if SHAPE_INTERPOLATION_INCLUDE_DEFINITIONS
#include <Shape_interpolation/Hierarchy/impl/Patch_hierarchy_impl.h>
#endif

#endif // SHAPE_INTERPOLATION_HIERARCHY_PATCH_HIERARCHY_H
