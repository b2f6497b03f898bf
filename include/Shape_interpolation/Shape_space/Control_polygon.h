// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SHAPE_SPACE_CONTROL_POLYGON_H
#define SHAPE_INTERPOLATION_SHAPE_SPACE_CONTROL_POLYGON_H

/// \file Control_polygon.h
/// Pose weights from a 2D control polygon by mean value coordinates (paper section 3.4, figure 5).

#include <Shape_interpolation/Errors.h>

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// The shape space of k >= 3 poses laid out as the corners of a simple polygon in the
/// plane (paper section 3.4, figure 5): a point of the plane stands for the pose whose
/// weights are the point's mean value coordinates (after Floater 2003, for any point of the
/// plane after Hormann and Floater 2006) with respect to the corners, the coordinates of
/// CGAL's `Barycentric_coordinates::Mean_value_coordinates_2`. They are computed in double
/// precision with every half-angle tangent in the form that cancels no digits, so that their
/// relative error grows only linearly with the distance of the point from the polygon (about
/// 1e-10 at `max_query_distance`), and without products over the corners, which overflow
/// for many corners.
///
/// The weights sum to 1, are 1 for corner i's pose at corner i, vary linearly along every
/// side, and are smooth inside. Inside a convex polygon they lie in [0, 1]; inside a
/// non-convex one some may be slightly negative, and outside the polygon they extrapolate
/// (section 3.5). The weights of a point go straight into `Multiscale_interpolation::interpolate()`.
///
/// Mean value coordinates do not change when the corners and the query are scaled alike, and
/// the class computes them (and the tests of `contains()` and of simplicity) on the corners
/// scaled by a power of two, exactly, to an extent between 1 and 2: a polygon of any size
/// that doubles can represent, 1e-300 or 1e300, gives the weights of the same polygon of
/// size 1.
///
/// \tparam GeomTraits a model of CGAL's `BarycentricTraits_2`, e.g. a CGAL kernel;
///         the weights are returned as `double`.
template <class GeomTraits = CGAL::Simple_cartesian<double> >
class Control_polygon
{
public:
  /// The point type of the corners and queries.
  typedef typename GeomTraits::Point_2 Point_2;

  /// How far outside the corners' bounding box `weights()` answers, in units of the
  /// extent of the polygon (the larger side of that box). The weights of a point d
  /// extents away are of magnitude about d or more (they reproduce the point: the sum of
  /// w_i times corner i is the point), so beyond 1e6 extents they are dominated by rounding,
  /// and `Multiscale_interpolation::interpolate()` takes weights in [-1e7, 1e7] only.
  static constexpr double max_query_distance = 1e6;

  /// Lays pose i at `corners[i]`.
  /// \throws Invalid_input for fewer than 3 corners, a non-finite coordinate, or corners
  ///         that do not form a simple polygon (all corners at one point, repeated corners,
  ///         crossing sides); the size of the polygon is no reason.
  explicit Control_polygon(std::vector<Point_2> corners, const GeomTraits& traits = GeomTraits())
    : m_corners(std::move(corners)), m_traits(traits)
  {
    check_and_scale_corners();
  }

  /// The polygon's corners, one per pose.
  const std::vector<Point_2>& corners() const { return m_corners; }
  /// Number of poses (corners).
  std::size_t number_of_poses() const { return m_corners.size(); }

  /// Whether `query` lies inside the polygon or on its boundary.
  bool contains(const Point_2& query) const
  {
    if(!(query.x() >= m_low[0] && query.x() <= m_high[0] && query.y() >= m_low[1] && query.y() <= m_high[1]))
      return false;
    return CGAL::bounded_side_2(m_scaled.begin(), m_scaled.end(), scaled(query), m_traits) != CGAL::ON_UNBOUNDED_SIDE;
  }

  /// The pose weights of `query`: its mean value coordinates, one per corner, summing to 1.
  /// \throws Invalid_input if a coordinate of `query` is not finite, or if `query` lies
  ///         outside the corners' bounding box by more than `max_query_distance` times the
  ///         polygon's extent (in x or in y).
  std::vector<double> weights(const Point_2& query) const
  {
    const double x = CGAL::to_double(query.x()), y = CGAL::to_double(query.y());
    if(!std::isfinite(x) || !std::isfinite(y))
      throw Invalid_input("the query point of the control polygon has a non-finite coordinate");
    const double reach = max_query_distance * m_extent;
    if(!(x >= m_low_double[0] - reach && x <= m_high_double[0] + reach && y >= m_low_double[1] - reach &&
         y <= m_high_double[1] + reach))
      throw Invalid_input("the query point (" + internal::exact_number(x) + ", " + internal::exact_number(y) +
                          ") lies farther than " + internal::exact_number(max_query_distance) +
                          " times the control polygon's extent (" +
                          internal::exact_number(m_extent) + ") outside its corners' bounding box, where the weights "
                          "are too large to be computed to precision");
    const Point_2 q = scaled(query);
    return mean_value_coordinates({CGAL::to_double(q.x()), CGAL::to_double(q.y())});
  }

private:
  typedef typename GeomTraits::FT FT;
  typedef std::array<double, 2> Vector;

  // The mean value coordinates of `q` with respect to the scaled corners `m_points`:
  // w_i = (tan(a_{i-1} / 2) + tan(a_i / 2)) / r_i, normalized to sum 1, with r_i the distance
  // of corner i from q and a_i the signed angle at q from corner i to corner i + 1. The
  // tangent is c / (r_i r_{i+1} + d) for a_i in [-pi/2, pi/2] and (r_i r_{i+1} - d) / c
  // beyond (c and d the cross and dot products of the corners' offsets from q): no
  // subtraction of nearly equal terms. At a corner, and on a side, the weights are those of
  // the corner, and linear along the side.
  std::vector<double> mean_value_coordinates(const Vector& q) const
  {
    const std::size_t n = m_points.size();
    std::vector<Vector> d(n);
    std::vector<double> r(n), tangent(n), w(n, 0.0);
    for(std::size_t i = 0; i < n; ++i)
    {
      d[i] = {m_points[i][0] - q[0], m_points[i][1] - q[1]};
      r[i] = std::hypot(d[i][0], d[i][1]);
      if(r[i] == 0)
      {
        w[i] = 1;
        return w;
      }
    }
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::size_t j = (i + 1) % n;
      // The cross product of d_i and d_j as that of d_i and the side: no cancellation for q
      // far away.
      const double side[2] = {m_points[j][0] - m_points[i][0], m_points[j][1] - m_points[i][1]};
      const double c = d[i][0] * side[1] - d[i][1] * side[0];
      const double dot = d[i][0] * d[j][0] + d[i][1] * d[j][1];
      tangent[i] = dot >= 0 ? c / (r[i] * r[j] + dot) : (r[i] * r[j] - dot) / c;
      if(!std::isfinite(tangent[i])) // q on the side from corner i to corner j
      {
        w[i] = r[j] / (r[i] + r[j]);
        w[j] = r[i] / (r[i] + r[j]);
        return w;
      }
    }
    double sum = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      w[i] = (tangent[(i + n - 1) % n] + tangent[i]) / r[i];
      sum += w[i];
    }
    for(double& x : w)
      x /= sum;
    return w;
  }

  // `p` times 2^m_exponent, exact (in two factors, each a normal double, so that subnormal
  // coordinates scale too).
  Point_2 scaled(const Point_2& p) const
  {
    const FT a(std::ldexp(1.0, m_exponent / 2)), b(std::ldexp(1.0, m_exponent - m_exponent / 2));
    return Point_2(p.x() * a * b, p.y() * a * b);
  }

  // Checks the corners; sets their bounding box, the polygon's extent and the scaled corners.
  void check_and_scale_corners()
  {
    if(m_corners.size() < 3)
      throw Invalid_input("a control polygon needs at least 3 corners, got " + std::to_string(m_corners.size()));
    for(const Point_2& p : m_corners)
      if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())))
        throw Invalid_input("a corner of the control polygon has a non-finite coordinate");
    m_low = m_high = {m_corners[0].x(), m_corners[0].y()};
    for(const Point_2& p : m_corners)
      for(int c = 0; c < 2; ++c)
      {
        const FT v = c == 0 ? p.x() : p.y();
        m_low[c] = v < m_low[c] ? v : m_low[c];
        m_high[c] = m_high[c] < v ? v : m_high[c];
      }
    double half_extent = 0; // halves: no overflow
    for(int c = 0; c < 2; ++c)
    {
      m_low_double[c] = CGAL::to_double(m_low[c]);
      m_high_double[c] = CGAL::to_double(m_high[c]);
      half_extent = (std::max)(half_extent, 0.5 * m_high_double[c] - 0.5 * m_low_double[c]);
    }
    if(!(half_extent > 0))
      throw Invalid_input("the corners do not form a simple polygon (they all lie at one point)");
    m_extent = 2 * half_extent;
    m_exponent = -(std::ilogb(half_extent) + 1); // the scaled extent lies in [1, 2)
    m_scaled.clear();
    m_points.clear();
    for(const Point_2& p : m_corners)
    {
      m_scaled.push_back(scaled(p));
      m_points.push_back({CGAL::to_double(m_scaled.back().x()), CGAL::to_double(m_scaled.back().y())});
    }
    if(!CGAL::is_simple_2(m_scaled.begin(), m_scaled.end(), m_traits))
      throw Invalid_input("the corners do not form a simple polygon (repeated corners or crossing sides)");
  }

  std::vector<Point_2> m_corners;
  GeomTraits m_traits;
  std::array<FT, 2> m_low, m_high;                   // the corners' bounding box
  std::array<double, 2> m_low_double, m_high_double; // the same, in doubles
  double m_extent = 0;           // the larger side of the box (infinity beyond the doubles)
  int m_exponent = 0;            // the scaled corners are the corners times 2^m_exponent
  std::vector<Point_2> m_scaled; // the scaled corners
  std::vector<Vector> m_points;  // the same, in doubles
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SHAPE_SPACE_CONTROL_POLYGON_H
