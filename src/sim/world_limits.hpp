// Private: the physics world's limits (docs/reliability.md, "Limits") and the check of a world
// configuration against them, for the Box2D adapter (box2d_world.cpp).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/validation.hpp"
#include "sim/box2d_world.hpp"

namespace hyperspring::detail {

// Physics limits (docs/reliability.md, "Limits"): Box2D works in float32, so the
// world is re-centred on the object's start when that is farther than kRecentreBeyond
// from (0, 0), and no shape may lie farther than kPhysicsExtent from Box2D's origin
// (float spacing there ~1 mm). Masses and inertias must stay well inside float range.
constexpr double kRecentreBeyond = 1000.0;  // [m]
constexpr double kPhysicsExtent = 1e4;      // [m]
constexpr double kMinMass = 1e-6, kMaxMass = 1e12;  // [kg]

inline void check_range(const char* what, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    throw std::invalid_argument(std::string(what) + " must be in [" + format_value(lo) + ", " + format_value(hi) +
                                "] for the physics (float32), got " + format_value(value));
}

// Everything Box2D would assert on or silently replace (a float mass of 0 becomes 1 kg).
inline void check_physics_config(const WorldConfig& c) {
  check_range("object mass [kg]", c.object_mass, kMinMass, kMaxMass);
  check_range("robot mass [kg]", c.robot_mass, kMinMass, kMaxMass);
  check_range("object length [m]", c.object_length, 0.01, kPhysicsExtent);
  check_range("object width [m]", c.object_width, 0.01, kPhysicsExtent);
  check_range("robot radius [m]", c.robot_radius, 0.005, kPhysicsExtent);
  const double inertia = c.object_mass * (c.object_length * c.object_length + c.object_width * c.object_width) / 12.0;
  check_range("object inertia [kg m^2]", inertia, 1e-12, 1e30);
  if (!std::isfinite(c.object_pose.z())) throw std::invalid_argument("object heading must be finite");
}

}  // namespace hyperspring::detail
