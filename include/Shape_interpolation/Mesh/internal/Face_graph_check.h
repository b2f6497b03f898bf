// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MESH_INTERNAL_FACE_GRAPH_CHECK_H
#define SHAPE_INTERPOLATION_MESH_INTERNAL_FACE_GRAPH_CHECK_H

#include <iterator>
#include <type_traits>
#include <utility>

namespace Shape_interpolation {
namespace internal {

/// True if `Mesh` offers the part of CGAL's FaceGraph concept the library uses: the free
/// functions `vertices(g)`, `num_vertices(g)`, `faces(g)`, `halfedge(f, g)`, `next(h, g)`
/// and `target(h, g)`, found as the library finds them (argument-dependent lookup). It is
/// the condition of the `static_assert` that makes a mesh type without them a one-line
/// error instead of pages of errors from inside Boost.Graph.
template <class Mesh, class = void>
struct is_face_graph : std::false_type
{};

template <class Mesh>
struct is_face_graph<
  Mesh, std::void_t<decltype(std::begin(vertices(std::declval<const Mesh&>()))),
                    decltype(num_vertices(std::declval<const Mesh&>())),
                    decltype(target(next(halfedge(*std::begin(faces(std::declval<const Mesh&>())), std::declval<const Mesh&>()),
                                         std::declval<const Mesh&>()),
                                    std::declval<const Mesh&>()))> > : std::true_type
{};

} // namespace internal
} // namespace Shape_interpolation

/// The first line of the compiler's error for a mesh type that is not a FaceGraph.
#define SHAPE_INTERPOLATION_FACE_GRAPH_MESSAGE                                                                      \
  "Shape_interpolation: the mesh type is not a model of CGAL's FaceGraph concept: it needs a boost::graph_traits " \
  "specialization and the free functions vertices(g), num_vertices(g), faces(g), halfedge(f, g), next(h, g) and "  \
  "target(h, g) (CGAL::Surface_mesh, CGAL::Polyhedron_3 and OpenMesh meshes with CGAL's graph traits are models)"

#endif // SHAPE_INTERPOLATION_MESH_INTERNAL_FACE_GRAPH_CHECK_H
