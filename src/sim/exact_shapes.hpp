// Private: the exact shapes of the world adapter (box2d_world.cpp), in double and without
// Box2D: the inset of polygon contact pieces and the exact ray casts that replace Box2D's
// float hits (static polygons and circles, and the movers' discs and boxes).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail::exact {

inline double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Outward unit normal of the edge a → b of a counter-clockwise polygon.
inline Vector2d outward_normal(const Vector2d& a, const Vector2d& b) {
  const Vector2d e = b - a;
  return Vector2d(e.y(), -e.x()).normalized();
}

// True if the vertices form a strictly convex counter-clockwise polygon whose
// edges are all longer than `min_edge` [m] (what b2PolygonShape::Set needs).
inline bool strictly_convex_ccw(const std::vector<Vector2d>& v, double min_edge) {
  const std::size_t n = v.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d& a = v[i];
    const Vector2d& b = v[(i + 1) % n];
    const Vector2d& c = v[(i + 2) % n];
    if ((b - a).norm() <= min_edge) return false;
    if (cross(b - a, c - b) <= 1e-12) return false;
  }
  return true;
}

// Moves each edge j inward by offset[j] [m] and intersects neighbouring edges.
// Returns an empty vector if the result is degenerate.
inline std::vector<Vector2d> inset_polygon(const std::vector<Vector2d>& v, const std::vector<double>& offset) {
  const std::size_t n = v.size();
  std::vector<Vector2d> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;  // edge prev: v[prev] → v[i]; edge i: v[i] → v[i+1]
    const Vector2d n0 = outward_normal(v[prev], v[i]);
    const Vector2d n1 = outward_normal(v[i], v[(i + 1) % n]);
    // Solve x·n0 = v_i·n0 − o_prev, x·n1 = v_i·n1 − o_i.
    const double det = n0.x() * n1.y() - n0.y() * n1.x();
    if (std::abs(det) < 1e-9) return {};
    const double r0 = v[i].dot(n0) - offset[prev];
    const double r1 = v[i].dot(n1) - offset[i];
    out[i] = Vector2d((r0 * n1.y() - r1 * n0.y()) / det, (n0.x() * r1 - n1.x() * r0) / det);
  }
  return out;
}

// Exact ray–convex-polygon intersection (Cyrus–Beck) in double. Returns the
// entry distance in [0, max_range] (0 if the origin is inside) or +inf.
inline double ray_polygon(const std::vector<Vector2d>& v, const Vector2d& o, const Vector2d& d, double max_range) {
  double t_enter = 0.0, t_exit = max_range;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d normal = outward_normal(v[i], v[(i + 1) % n]);
    const double num = normal.dot(v[i] - o);  // > 0: origin on the inner side of this edge
    const double den = normal.dot(d);
    if (den == 0.0) {
      if (num < 0.0) return std::numeric_limits<double>::infinity();
      continue;
    }
    const double t = num / den;
    if (den < 0.0) t_enter = std::max(t_enter, t);
    else t_exit = std::min(t_exit, t);
    if (t_enter > t_exit) return std::numeric_limits<double>::infinity();
  }
  return t_enter;
}

inline double ray_circle(const Circle& c, const Vector2d& o, const Vector2d& d, double max_range) {
  const Vector2d m = o - c.center;
  const double b = m.dot(d);
  const double cc = m.squaredNorm() - c.radius * c.radius;
  if (cc <= 0.0) return 0.0;
  const double disc = b * b - cc;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(disc);
  if (t < 0.0 || t > max_range) return std::numeric_limits<double>::infinity();
  return t;
}


}  // namespace hyperspring::detail::exact
