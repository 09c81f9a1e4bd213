// Obstacle construction and validation. Convexity is checked with exact cross
// products (cross ≥ 0 at every vertex) plus a single winding, so a polygon that
// turns left everywhere but loops twice is rejected too.
#include "hyperspring/geometry/obstacles.hpp"

#include <cmath>

#include "common/validation.hpp"
#include "geometry/geometry_kernel.hpp"

namespace hyperspring {

ConvexPolygon make_box(const Vector2d& center, double size_x, double size_y, double theta) {
  if (!center.allFinite())
    throw_invalid("center must be finite, got (" + format_value(center.x()) + ", " + format_value(center.y()) + ")");
  require_positive("size_x", size_x);
  require_positive("size_y", size_y);
  require_finite("theta", theta);
  const double hx = 0.5 * size_x, hy = 0.5 * size_y;
  // θ = 0 gives c = 1, s = 0 exactly, hence vertices exactly center ± half-size.
  const double c = std::cos(theta), s = std::sin(theta);
  const double local[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  ConvexPolygon box;
  box.vertices.resize(4, 2);
  for (int k = 0; k < 4; ++k) {
    box.vertices(k, 0) = center.x() + (c * local[k][0] - s * local[k][1]);
    box.vertices(k, 1) = center.y() + (s * local[k][0] + c * local[k][1]);
  }
  return box;
}

void validate_polygon(const ConvexPolygon& polygon, const std::string& name, const PolygonRequirements& req) {
  const RowMatrixX2d& v = polygon.vertices;
  const Eigen::Index k = v.rows();
  if (k < 3)
    throw_invalid(name + " must have at least 3 vertices (K×2, K ≥ 3), got " + std::to_string(k) + "×2");
  for (Eigen::Index i = 0; i < k; ++i)
    if (!std::isfinite(v(i, 0)) || !std::isfinite(v(i, 1)))
      throw_invalid(name + " vertices must be finite, got (" + format_value(v(i, 0)) + ", " + format_value(v(i, 1)) +
                    ") at row " + std::to_string(i));
  double area2 = 0.0, turning = 0.0;
  for (Eigen::Index i = 0; i < k; ++i) {
    const Eigen::Index j = (i + 1) % k, l = (i + 2) % k;
    const double ex = v(j, 0) - v(i, 0), ey = v(j, 1) - v(i, 1);
    const double fx = v(l, 0) - v(j, 0), fy = v(l, 1) - v(j, 1);
    if (ex == 0.0 && ey == 0.0)
      throw_invalid(name + " has a zero-length edge: vertices " + std::to_string(i) + " and " + std::to_string(j) +
                    " coincide at (" + format_value(v(i, 0)) + ", " + format_value(v(i, 1)) + ")");
    if (req.min_edge > 0.0 && std::hypot(ex, ey) < req.min_edge)
      throw_invalid(name + ": edge " + std::to_string(i) + " is shorter than " + format_value(req.min_edge * 1000.0) +
                    " mm (" + format_value(std::hypot(ex, ey)) + " m); Box2D cannot represent it");
    const double cross = ex * fy - ey * fx;
    if (req.strictly_convex && cross == 0.0)
      throw_invalid(name + " must be strictly convex, but the turn at vertex " + std::to_string(j) + " (" +
                    format_value(v(j, 0)) + ", " + format_value(v(j, 1)) + ") is straight");
    if (cross < 0.0)
      throw_invalid(name + " must be convex and counter-clockwise, but turns clockwise at vertex " +
                    std::to_string(j) + " (" + format_value(v(j, 0)) + ", " + format_value(v(j, 1)) +
                    "), cross product " + format_value(cross));
    area2 += v(i, 0) * v(j, 1) - v(j, 0) * v(i, 1);
    turning += std::atan2(cross, ex * fx + ey * fy);
  }
  if (!(area2 > 0.0))
    throw_invalid(name + " must have positive area (convex, counter-clockwise), got signed area " +
                  format_value(0.5 * area2));
  // Left turns everywhere sum to 2π for a simple convex polygon, 2πw for one winding w times.
  if (std::abs(turning - 2.0 * kPi) > 1e-6)
    throw_invalid(name + " must wind once (a simple convex polygon), its turning angle is " + format_value(turning) +
                  " rad, expected 2π");
}

double polygon_signed_distance(const ConvexPolygon& polygon, const Vector2d& point) {
  return detail::point_polygon_signed_distance(point, polygon.vertices, nullptr);
}

void validate_obstacles(const Obstacles& obstacles) {
  require_finite_points("obstacles.points", obstacles.points);
  for (std::size_t i = 0; i < obstacles.polygons.size(); ++i)
    validate_polygon(obstacles.polygons[i], "obstacles.polygons[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < obstacles.circles.size(); ++i) {
    const Circle& c = obstacles.circles[i];
    const std::string name = "obstacles.circles[" + std::to_string(i) + "]";
    if (!c.center.allFinite())
      throw_invalid(name + ".center must be finite, got (" + format_value(c.center.x()) + ", " +
                    format_value(c.center.y()) + ")");
    if (!std::isfinite(c.radius) || !(c.radius > 0.0))
      throw_invalid(name + ".radius must be finite and > 0, got " + format_value(c.radius));
  }
}

}  // namespace hyperspring
