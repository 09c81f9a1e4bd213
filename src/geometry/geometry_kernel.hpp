// Private geometry kernel, in double, shared by the obstacle checks (geometry/), the occupancy
// grid and SE(2) clearance (planning/), the scene and the simulator (sim/): the exact clearance
// of a disc (a robot's footprint) against obstacles, bounding circles for culling, angle
// wrapping, and the polygon checks the scene validation needs.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail {

/// Angle wrapped to [−π, π] (std::remainder by 2π) [rad].
inline double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

inline double cross2(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Signed distance from a point to a convex counter-clockwise polygon [m]:
/// positive outside (Euclidean distance), negative inside (minus the depth to the nearest edge).
/// `closest` receives the nearest boundary point.
inline double point_polygon_signed_distance(const Vector2d& p, const RowMatrixX2d& v, Vector2d* closest) {
  const Eigen::Index n = v.rows();
  double best = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vector2d a = v.row(i).transpose();
    const Vector2d b = v.row((i + 1) % n).transpose();
    const Vector2d e = b - a;
    const double len2 = e.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
    const Vector2d q = a + s * e;
    const double dist = (p - q).norm();
    if (dist < best) {
      best = dist;
      if (closest) *closest = q;
    }
    const double line = len2 > 0.0 ? cross2(e, p - a) / std::sqrt(len2) : 0.0;  // > 0: inner side (CCW)
    if (line < 0.0) inside = false;
  }
  return inside ? -best : best;
}

/// Exact signed clearance of a disc (centre, radius) against one circle [m];
/// `witness` gets the circle's point closest to the disc.
inline double disc_circle_clearance(const Vector2d& center, double radius, const Circle& c, Vector2d* witness) {
  const Vector2d diff = center - c.center;
  const double len = diff.norm();
  *witness = len > 0.0 ? Vector2d(c.center + diff * (c.radius / len)) : c.center;
  return len - c.radius - radius;
}

/// Keeps the smaller of `best` and d, with its witness.
inline void keep_closest(double d, const Vector2d& q, double* best, Vector2d* witness) {
  if (d < *best) {
    *best = d;
    if (witness) *witness = q;
  }
}

/// Exact signed clearance of a disc (centre, radius) against every polygon and
/// circle of `obstacles` [m] (points ignored); `witness` gets the closest obstacle point.
inline double disc_clearance(const Vector2d& center, double radius, const Obstacles& obstacles, Vector2d* witness) {
  double best = std::numeric_limits<double>::infinity();
  Vector2d q = Vector2d::Zero();
  for (const ConvexPolygon& p : obstacles.polygons)
    keep_closest(point_polygon_signed_distance(center, p.vertices, &q) - radius, q, &best, witness);
  for (const Circle& c : obstacles.circles)
    keep_closest(disc_circle_clearance(center, radius, c, &q), q, &best, witness);
  return best;
}

/// Smallest circle-ish bound: centroid of the vertices and the largest distance to them.
inline void bounding_circle(const RowMatrixX2d& v, Vector2d* center, double* radius) {
  *center = v.colwise().mean().transpose();
  double r = 0.0;
  for (Eigen::Index i = 0; i < v.rows(); ++i) r = std::max(r, (v.row(i).transpose() - *center).norm());
  *radius = r;
}

}  // namespace hyperspring::detail
