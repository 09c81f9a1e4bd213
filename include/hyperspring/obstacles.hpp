// Exact obstacle geometry shared by the collision certificate, the simulator
// and the scene definition: points, convex polygons and circles, in metres,
// world frame. Polygons are convex with vertices counter-clockwise.
#pragma once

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
ConvexPolygon make_box(const Vector2d& center, double size_x, double size_y, double theta = 0.0);

}  // namespace hyperspring
