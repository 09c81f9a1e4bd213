// Eq. 8 of the paper in one place: the rigid formation of the carried object and
// its two supports. Robot 1 holds the object at s1, robot 2 at s2 on the object's
// long (local x) axis, C = s2 − s1 > 0. With e = (cos θ, sin θ):
//   P = c + s1·e,  Q = c + s2·e,  c = P − s1·e,  θ = atan2(Q − P).
// Everything here is inline and written exactly as the library evaluates it, so
// that results do not change by a bit when a caller switches to these helpers.
#pragma once

#include <cmath>

#include "hyperspring/types.hpp"

namespace hyperspring {

/// Unit heading vector e = (cos θ, sin θ).
inline Vector2d heading_vector(double theta) { return Vector2d(std::cos(theta), std::sin(theta)); }

/// A support point of an object with centre c and heading vector e: c + s·e [m].
inline Vector2d support_point(const Vector2d& centre, const Vector2d& e, double s) { return centre + s * e; }

/// The object centre from the support point at s and the heading vector e: P − s·e [m].
inline Vector2d centre_from_support(const Vector2d& support, const Vector2d& e, double s) { return support - s * e; }

/// Heading of the line from robot 1 (P) to robot 2 (Q) [rad].
inline double formation_heading(const Vector2d& P, const Vector2d& Q) {
  return std::atan2(Q.y() - P.y(), Q.x() - P.x());
}

/// The object pose (centre, θ) from robot 1's support point P at s1 and the heading θ.
inline Pose2 object_pose_from_support(const Vector2d& P, double theta, double s1) {
  return Pose2(P.x() - s1 * std::cos(theta), P.y() - s1 * std::sin(theta), theta);
}

/// The support point at s of an object pose (x, y, θ) [m].
inline Vector2d support_position(const Pose2& pose, double s) {
  return Vector2d(pose.x() + s * std::cos(pose.z()), pose.y() + s * std::sin(pose.z()));
}

}  // namespace hyperspring
