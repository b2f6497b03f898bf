// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_MESH_GENERATORS_H
#define SHAPE_INTERPOLATION_MESH_GENERATORS_H

/// \file Generators.h
/// Procedural shapes with fixed connectivity, into any mesh type that CGAL's
/// `polygon_soup_to_polygon_mesh()` fills: tubes (straight or wound into a helix), spheres,
/// tori and triangle strips. A shape built twice with other parameters (a straight tube
/// and a helix, a flat and a folded strip) gives two poses with identical combinatorics,
/// ready for `Multiscale_interpolation` without input files.

#include <Shape_interpolation/Errors.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationGenerators
/// An open tube of `segments` vertices around and `rings` vertex rings along its axis.
/// With `helix_turns == 0` the axis is the straight segment from (0,0,0) to
/// (0,0,`length`); otherwise it is a helix of radius `helix_radius` making that many full
/// turns, with the same arc length, so both poses have the same rest lengths along the axis.
struct Tube_parameters
{
  int segments = 12;         ///< vertices around the tube (at least 3)
  int rings = 100;           ///< vertex rings along the axis (at least 2)
  double length = 10;        ///< arc length of the axis
  double radius = 0.1;       ///< radius of the tube
  double helix_turns = 0;    ///< full turns of the helix; 0 for a straight tube
  double helix_radius = 0.4; ///< radius of the helix the axis follows
};

namespace internal {

template <class Mesh>
void mesh_from_soup(const std::vector<std::array<double, 3> >& xyz,
                    const std::vector<std::array<std::size_t, 3> >& triangles, Mesh& mesh)
{
  typedef typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::vector<Point> points;
  points.reserve(xyz.size());
  for(const std::array<double, 3>& p : xyz)
    points.push_back(Point(p[0], p[1], p[2]));
  CGAL::clear(mesh);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
}

// Quads (i, j) of a grid of `rows` x `columns` vertices, split into two outward triangles;
// columns wrap around when `wrap_columns`, rows when `wrap_rows`.
inline std::vector<std::array<std::size_t, 3> > grid_triangles(int rows, int columns, bool wrap_rows,
                                                              bool wrap_columns)
{
  std::vector<std::array<std::size_t, 3> > t;
  const int row_quads = wrap_rows ? rows : rows - 1;
  const int column_quads = wrap_columns ? columns : columns - 1;
  auto id = [&](int i, int j) { return static_cast<std::size_t>((i % rows) * columns + (j % columns)); };
  for(int i = 0; i < row_quads; ++i)
    for(int j = 0; j < column_quads; ++j)
    {
      t.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  return t;
}

} // namespace internal

/// \ingroup PkgShapeInterpolationGenerators
/// Builds the tube of `p` into `mesh` (cleared first).
/// \throws Invalid_input if `segments < 3`, `rings < 2`, or the helix cannot have the
///         tube's length (`length / (2 pi turns) <= helix_radius`).
template <class Mesh>
void make_tube(Mesh& mesh, const Tube_parameters& p = Tube_parameters())
{
  if(p.segments < 3 || p.rings < 2)
    throw Invalid_input("a tube needs at least 3 segments and 2 rings");
  const double rho = p.helix_turns > 0 ? p.length / (2 * M_PI * p.helix_turns) : 0.;
  if(p.helix_turns > 0 && !(rho > p.helix_radius))
    throw Invalid_input("the helix is too tight for the tube's length");
  const double pitch = p.helix_turns > 0 ? std::sqrt(rho * rho - p.helix_radius * p.helix_radius) : 0.;
  std::vector<std::array<double, 3> > xyz;
  for(int i = 0; i < p.rings; ++i)
  {
    const double s = p.length * i / (p.rings - 1);
    double c[3], n[3], b[3];
    if(p.helix_turns > 0)
    {
      const double phi = s / rho, R = p.helix_radius;
      const double cs = std::cos(phi), sn = std::sin(phi);
      const double tangent[3] = {-R * sn / rho, R * cs / rho, pitch / rho};
      c[0] = R * cs; c[1] = R * sn; c[2] = pitch * phi;
      n[0] = -cs; n[1] = -sn; n[2] = 0;
      b[0] = tangent[1] * n[2] - tangent[2] * n[1];
      b[1] = tangent[2] * n[0] - tangent[0] * n[2];
      b[2] = tangent[0] * n[1] - tangent[1] * n[0];
    }
    else
    {
      c[0] = 0; c[1] = 0; c[2] = s;
      n[0] = 1; n[1] = 0; n[2] = 0;
      b[0] = 0; b[1] = 1; b[2] = 0;
    }
    for(int j = 0; j < p.segments; ++j)
    {
      const double a = 2 * M_PI * j / p.segments;
      const double u = p.radius * std::cos(a), v = p.radius * std::sin(a);
      xyz.push_back({c[0] + u * n[0] + v * b[0], c[1] + u * n[1] + v * b[1], c[2] + u * n[2] + v * b[2]});
    }
  }
  internal::mesh_from_soup(xyz, internal::grid_triangles(p.rings, p.segments, false, true), mesh);
}

/// \ingroup PkgShapeInterpolationGenerators
/// Two poses: the tube `straight` (whose `helix_turns` is ignored) and the same tube wound
/// into a helix of `helix_turns` turns.
/// \throws Invalid_input as `make_tube()`.
template <class Mesh>
std::vector<Mesh> tube_and_helix(const Tube_parameters& straight = Tube_parameters(), double helix_turns = 3)
{
  std::vector<Mesh> poses(2);
  Tube_parameters p = straight;
  p.helix_turns = 0;
  make_tube(poses[0], p);
  p.helix_turns = helix_turns;
  make_tube(poses[1], p);
  return poses;
}

/// \ingroup PkgShapeInterpolationGenerators
/// A closed UV sphere of radius `radius` scaled by (`sx`, `sy`, `sz`): `rings - 1` vertex
/// rings of `segments` vertices between two poles.
template <class Mesh>
void make_sphere(Mesh& mesh, int rings = 12, int segments = 16, double radius = 1, double sx = 1,
                 double sy = 1, double sz = 1)
{
  if(rings < 3 || segments < 3)
    throw Invalid_input("a sphere needs at least 3 rings and 3 segments");
  std::vector<std::array<double, 3> > xyz;
  for(int i = 1; i < rings; ++i)
  {
    const double th = M_PI * i / rings;
    for(int j = 0; j < segments; ++j)
    {
      const double ph = 2 * M_PI * j / segments;
      xyz.push_back({sx * radius * std::sin(th) * std::cos(ph), sy * radius * std::sin(th) * std::sin(ph),
                     sz * radius * std::cos(th)});
    }
  }
  std::vector<std::array<std::size_t, 3> > t = internal::grid_triangles(rings - 1, segments, false, true);
  for(auto& tri : t)
    std::swap(tri[1], tri[2]); // outward for this parameterisation
  const std::size_t north = xyz.size(), south = north + 1;
  xyz.push_back({0, 0, sz * radius});
  xyz.push_back({0, 0, -sz * radius});
  const std::size_t last = static_cast<std::size_t>((rings - 2) * segments);
  for(int j = 0; j < segments; ++j)
  {
    const std::size_t a = j, b = (j + 1) % segments;
    t.push_back({north, a, b});
    t.push_back({south, last + b, last + a});
  }
  internal::mesh_from_soup(xyz, t, mesh);
}

/// \ingroup PkgShapeInterpolationGenerators
/// A torus of major radius `R` and minor radius `r` with `rings` x `segments` vertices;
/// the minor circle is bent by `bend` (0 = circular) to make distinct poses.
template <class Mesh>
void make_torus(Mesh& mesh, int rings = 24, int segments = 12, double R = 1, double r = 0.3, double bend = 0)
{
  if(rings < 3 || segments < 3)
    throw Invalid_input("a torus needs at least 3 rings and 3 segments");
  std::vector<std::array<double, 3> > xyz;
  for(int i = 0; i < rings; ++i)
  {
    const double u = 2 * M_PI * i / rings;
    for(int j = 0; j < segments; ++j)
    {
      const double v = 2 * M_PI * j / segments;
      const double rr = r * (1 + bend * std::cos(u));
      xyz.push_back({(R + rr * std::cos(v)) * std::cos(u), (R + rr * std::cos(v)) * std::sin(u),
                     rr * std::sin(v) + bend * 0.5 * std::sin(2 * u)});
    }
  }
  internal::mesh_from_soup(xyz, internal::grid_triangles(rings, segments, true, true), mesh);
}

/// \ingroup PkgShapeInterpolationGenerators
/// A strip of `triangles` triangles along the x axis; its upper vertex j is turned by
/// `fold * j` radians about the x axis (0 = planar).
template <class Mesh>
void make_triangle_strip(Mesh& mesh, int triangles = 2, double fold = 0)
{
  if(triangles < 1)
    throw Invalid_input("a strip needs at least one triangle");
  const std::size_t bottom = static_cast<std::size_t>((triangles + 1) / 2 + 1);
  const std::size_t top = static_cast<std::size_t>(triangles / 2 + 1);
  std::vector<std::array<double, 3> > xyz;
  for(std::size_t j = 0; j < bottom; ++j)
    xyz.push_back({static_cast<double>(j), 0, 0});
  for(std::size_t j = 0; j < top; ++j)
    xyz.push_back({j + 0.5, std::cos(fold * j), std::sin(fold * j)});
  std::vector<std::array<std::size_t, 3> > t;
  for(int k = 0; k < triangles; ++k)
  {
    const std::size_t j = static_cast<std::size_t>(k / 2);
    if(k % 2 == 0)
      t.push_back({j, j + 1, bottom + j});
    else
      t.push_back({j + 1, bottom + j + 1, bottom + j});
  }
  internal::mesh_from_soup(xyz, t, mesh);
}

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_MESH_GENERATORS_H
