// Exact obstacle geometry shared by the collision certificate, the simulator
// and the scene definition: points, convex polygons and circles, in metres,
// world frame. Polygons are convex with vertices counter-clockwise.
#pragma once

#include <string>
#include <vector>

#include "hyperspring/types.hpp"

namespace hyperspring {

struct ConvexPolygon {
  RowMatrixX2d vertices;  ///< K×2, K ≥ 3, counter-clockwise, convex [m]
};

struct Circle {
  Vector2d center = Vector2d::Zero();  ///< [m]
  double radius = 0.0;                 ///< [m] > 0
};

/// A set of obstacles of mixed kinds.
struct Obstacles {
  RowMatrixX2d points = RowMatrixX2d(0, 2);  ///< M×2 obstacle points [m]
  std::vector<ConvexPolygon> polygons;
  std::vector<Circle> circles;
};

/// An axis-aligned box as a ConvexPolygon (counter-clockwise), optionally rotated by θ about its centre.
/// center [m] finite; size_x, size_y [m] > 0 (full side lengths along the box's own x and y);
/// theta [rad] finite. Vertices start at the local (−x, −y) corner. For θ = 0 the
/// vertices are exactly center ± size/2 (no rotation rounding).
ConvexPolygon make_box(const Vector2d& center, double size_x, double size_y, double theta = 0.0);

/// What validate_polygon demands beyond convexity. The defaults are the geometric minimum
/// (any convex CCW polygon the certificate can handle); kSimulatedPolygon adds what the
/// simulator's Box2D world needs, and is what Scene and the scenario loader use.
struct PolygonRequirements {
  double min_edge = 0.0;         ///< shortest allowed edge [m]; 0: only zero-length edges are rejected
  bool strictly_convex = false;  ///< reject straight turns (collinear consecutive vertices) too
};
/// Box2D's requirements: no edge under 5 mm, no straight turn (degenerate fan triangles).
inline constexpr PolygonRequirements kSimulatedPolygon{0.005, true};

/// The one polygon validator. Throws std::invalid_argument unless the polygon has K ≥ 3
/// finite vertices, no zero-length edge (nor one shorter than `req.min_edge`), every turn
/// counter-clockwise (or straight, unless `req.strictly_convex`), positive area and a single
/// winding (convex, CCW). `name` prefixes the message, e.g. "polygons[2]".
void validate_polygon(const ConvexPolygon& polygon, const std::string& name = "polygon",
                      const PolygonRequirements& req = {});

/// Signed distance from a point [m] to a convex CCW polygon [m]: positive outside (Euclidean
/// distance to the boundary), negative inside (minus the distance to the nearest edge).
/// Unvalidated (call validate_polygon first when the polygon comes from a user).
double polygon_signed_distance(const ConvexPolygon& polygon, const Vector2d& point);

/// Throws std::invalid_argument naming the first bad entry: points finite,
/// every polygon valid (validate_polygon), every circle with a finite centre and radius > 0.
void validate_obstacles(const Obstacles& obstacles);

}  // namespace hyperspring
