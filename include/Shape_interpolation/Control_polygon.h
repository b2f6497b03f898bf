// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_CONTROL_POLYGON_H
#define SHAPE_INTERPOLATION_CONTROL_POLYGON_H

/// \file Control_polygon.h
/// Pose weights from a 2D control polygon by mean value coordinates (paper section 3.4, figure 5).

#include <Shape_interpolation/Errors.h>

#include <CGAL/Barycentric_coordinates_2/Mean_value_coordinates_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <iterator>
#include <string>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// The shape space of k >= 3 poses laid out as the corners of a simple polygon in the
/// plane (paper section 3.4, figure 5): a point of the plane stands for the pose whose
/// weights are the point's mean value coordinates (after Floater 2003) with respect to the
/// corners, computed by CGAL's `Barycentric_coordinates::Mean_value_coordinates_2`.
///
/// The weights sum to 1, are 1 for corner i's pose at corner i, vary linearly along every
/// side, and are smooth inside. Inside a convex polygon they lie in [0, 1]; inside a
/// non-convex one some may be slightly negative, and outside the polygon they extrapolate
/// (section 3.5). The weights of a point go straight into `Multiscale_interpolation::interpolate()`.
///
/// \tparam GeomTraits a model of CGAL's `BarycentricTraits_2`, e.g. a CGAL kernel;
///         the weights are returned as `double`.
template <class GeomTraits = CGAL::Simple_cartesian<double> >
class Control_polygon
{
public:
  /// The point type of the corners and queries.
  typedef typename GeomTraits::Point_2 Point_2;

  /// Lays pose i at `corners[i]`.
  /// \throws Invalid_input for fewer than 3 corners, a non-finite coordinate, or corners
  ///         that do not form a simple polygon (repeated corners, crossing sides).
  explicit Control_polygon(std::vector<Point_2> corners, const GeomTraits& traits = GeomTraits())
    : m_corners(check_corners(std::move(corners), traits)), m_traits(traits)
  {
  }

  /// The polygon's corners, one per pose.
  const std::vector<Point_2>& corners() const { return m_corners; }
  /// Number of poses (corners).
  std::size_t number_of_poses() const { return m_corners.size(); }

  /// Whether `query` lies inside the polygon or on its boundary.
  bool contains(const Point_2& query) const
  {
    return CGAL::bounded_side_2(m_corners.begin(), m_corners.end(), query, m_traits) != CGAL::ON_UNBOUNDED_SIDE;
  }

  /// The pose weights of `query`: its mean value coordinates, one per corner, summing to 1.
  /// \throws Invalid_input if a coordinate of `query` is not finite.
  std::vector<double> weights(const Point_2& query) const
  {
    if(!std::isfinite(CGAL::to_double(query.x())) || !std::isfinite(CGAL::to_double(query.y())))
      throw Invalid_input("the query point of the control polygon has a non-finite coordinate");
    std::vector<typename GeomTraits::FT> coordinates;
    coordinates.reserve(m_corners.size());
    // CGAL's class keeps scratch space and a reference to the corners: one per call keeps
    // this function const and thread-safe.
    Coordinates mean_value(m_corners, CGAL::Barycentric_coordinates::Computation_policy_2::PRECISE_WITH_EDGE_CASES,
                           m_traits);
    mean_value(query, std::back_inserter(coordinates));
    std::vector<double> w;
    w.reserve(coordinates.size());
    for(const auto& c : coordinates)
      w.push_back(CGAL::to_double(c));
    return w;
  }

private:
  typedef CGAL::Barycentric_coordinates::Mean_value_coordinates_2<std::vector<Point_2>, GeomTraits> Coordinates;

  static std::vector<Point_2> check_corners(std::vector<Point_2> corners, const GeomTraits& traits)
  {
    if(corners.size() < 3)
      throw Invalid_input("a control polygon needs at least 3 corners, got " + std::to_string(corners.size()));
    for(const Point_2& p : corners)
      if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())))
        throw Invalid_input("a corner of the control polygon has a non-finite coordinate");
    if(!CGAL::is_simple_2(corners.begin(), corners.end(), traits))
      throw Invalid_input("the corners do not form a simple polygon");
    return corners;
  }

  std::vector<Point_2> m_corners;
  GeomTraits m_traits;
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_CONTROL_POLYGON_H
