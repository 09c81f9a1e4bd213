// The collision certificate: exact signed clearance between the carried L×H
// rectangle and obstacles (points, convex polygons, circles), over a sequence
// of object poses AND the motion between consecutive poses. Independent of the
// potential: this decides every "collision-free" claim in the project.
// Clearance is the Euclidean distance between the rectangle and an obstacle
// when they are apart, and minus the penetration depth when they overlap;
// touching is clearance 0 and counts as a collision.
#pragma once

#include "hyperspring/obstacles.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring {

struct CertificateSettings {
  /// Largest distance any point of the rectangle may move between two checked
  /// poses on the interpolated motion (linear in x, y and θ) [m], > 0. The
  /// reported clearance of the motion is then exact at the checked poses and
  /// low by at most this tolerance between them.
  double corner_tolerance = 0.002;
};

struct CertificateResult {
  double min_clearance = 0.0;  ///< smallest signed clearance over every pose and motion [m]
  bool collision_free = false; ///< min_clearance > 0
  Eigen::Index segment = 0;    ///< the worst pose lies between poses[segment] and poses[segment + 1]
  double fraction = 0.0;       ///< ... at this fraction of that motion, in [0, 1]
  Pose2 worst_pose = Pose2::Zero();              ///< object pose where min_clearance occurs
  Vector2d witness_point = Vector2d::Zero();     ///< obstacle point closest to (or deepest in) the object there [m]
  Eigen::Index checks = 0;     ///< poses evaluated
};

/// Signed clearance between the rectangle at `pose` (centre, heading) and a point [m].
double rectangle_point_clearance(const Pose2& pose, double length, double width, const Vector2d& point);
/// Signed clearance between the rectangle at `pose` and a convex polygon [m].
double rectangle_polygon_clearance(const Pose2& pose, double length, double width, const ConvexPolygon& polygon);
/// Signed clearance between the rectangle at `pose` and a circle [m].
double rectangle_circle_clearance(const Pose2& pose, double length, double width, const Circle& circle);

/// Certifies a sequence of object poses (N×3, N ≥ 1). Throws std::invalid_argument on bad input.
CertificateResult certify_path(const PosesRef& poses, double length, double width, const Obstacles& obstacles,
                               const CertificateSettings& settings = {});

}  // namespace hyperspring
