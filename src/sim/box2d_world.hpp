// Private adapter around a Box2D world: the only code that knows Box2D. Everything
// here is double in metres; the conversion to Box2D's float happens inside
// box2d_world.cpp and its laser index (laser_index.cpp), the only files that include
// <box2d/box2d.h>. Holds static
// obstacles (contact shapes inset by Box2D's polygon skin, plus exact-geometry
// fixtures that only the laser sees), the carried object and the two robots
// joined to it by revolute joints at the supports, and the movers: kinematic discs and boxes
// that push the robots and the object and that the laser sees at their exact double pose.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/types.hpp"
#include "sim/robot_world.hpp"

namespace hyperspring::detail {

/// A mover's shape and initial pose (people are discs, carts and forklifts boxes).
struct MoverShape {
  bool disc = true;
  double radius = 0.25;              ///< disc [m]
  double length = 1.2, width = 0.7;  ///< box, along and across its heading [m]
  Pose2 pose = Pose2::Zero();        ///< initial centre and heading [m, rad]
};

/// A contact that began between a mover and the formation.
struct MoverContact {
  int mover = 0;
  int body = -1;  ///< −1 the object, 0 or 1 a robot
  Vector2d point = Vector2d::Zero();   ///< contact point [m]
  Vector2d normal = Vector2d::UnitX(); ///< unit, from the formation's body towards the mover
  Vector2d formation_velocity = Vector2d::Zero();  ///< the body's velocity at the point [m/s]
  Vector2d mover_velocity = Vector2d::Zero();      ///< [m/s]
};

struct WorldConfig {
  Obstacles obstacles;  ///< exact polygons (any vertex count, convex CCW) and circles; points ignored
  double object_length = 2.0, object_width = 0.4, object_mass = 10.0;  ///< [m], [m], [kg]
  double s1 = -0.75, s2 = 0.75;                                        ///< supports [m]
  double robot_radius = 0.2, robot_mass = 30.0;                        ///< [m], [kg]
  Pose2 object_pose = Pose2::Zero();                                   ///< initial object pose
  /// Robots that keep their start heading (the omni disc) or turn (a wheeled model that
  /// sets an angular velocity too, e.g. differential_offset). The robots start at the
  /// object's heading either way.
  bool robot_fixed_rotation = true;
  std::vector<MoverShape> movers;  ///< none: the world is exactly the one without movers
};

/// Counts of contacts that began, by pair of bodies (from the contact listener).
struct ContactCounts {
  long object_obstacle = 0;
  long robot_obstacle = 0;
  long object_robot = 0;  ///< must stay 0: collision filtering keeps the object off its robots
  long robot_robot = 0;
};

// Deliberately the same owning-pimpl shape as hyperspring::Simulator (simulator.hpp):
// non-copyable, explicit constructor from its configuration. Robot models see it as a
// RobotWorld (robot_world.hpp); final, so the simulator's own calls are not virtual.
class Box2dWorld final : public RobotWorld {
 public:
  explicit Box2dWorld(const WorldConfig& config);
  ~Box2dWorld() override;
  Box2dWorld(const Box2dWorld&) = delete;
  Box2dWorld& operator=(const Box2dWorld&) = delete;

  /// Sets robot i's (0 or 1) linear velocity [m/s] for the next step.
  void set_robot_velocity(int robot, const Vector2d& velocity) override;
  /// Sets robot i's linear velocity [m/s] and angular velocity [rad/s] for the next step
  /// (the angular one only matters without robot_fixed_rotation).
  void set_robot_velocity(int robot, const Vector2d& velocity, double angular_velocity) override;
  double robot_angle(int robot) const override;    ///< body heading [rad] (continuous, not wrapped)
  double robot_angular_velocity(int robot) const;  ///< [rad/s]
  Vector2d robot_position(int robot) const override;  ///< [m]
  Vector2d robot_velocity(int robot) const;  ///< [m/s]
  Pose2 object_pose() const;                 ///< centre and heading [m, rad]

  /// Advances the world by dt [s] (> 0).
  void step(double dt, int velocity_iterations, int position_iterations);
  /// Magnitude of the reaction force of support joint i over the last step [N]; 0 once detached.
  double joint_force(int robot, double inv_dt) const;
  /// Removes both support joints (the object is dropped).
  void detach();
  bool attached() const override;

  /// Distance from `origin` along the unit `direction` to the closest obstacle
  /// within max_range [m], or +inf. Box2D finds the fixture; the hit is then
  /// recomputed in double on the exact shape. Robots and the object are never hit.
  /// The static obstacles are indexed once (laser_index.hpp); the answer is always the one
  /// Box2D's own tree walk gives (ray_cast_tree), bit for bit. The index keeps scratch state:
  /// one thread at a time per world (as the Simulator's use guard ensures).
  double ray_cast(const Vector2d& origin, const Vector2d& direction, double max_range) const;
  /// The same cast through Box2D's tree walk only (the reference that ray_cast equals).
  double ray_cast_tree(const Vector2d& origin, const Vector2d& direction, double max_range) const;
  /// Casts of ray_cast answered by the index and casts it left to the tree walk, since the last
  /// change of the static obstacles.
  std::array<std::size_t, 2> ray_cast_counts() const;

  const ContactCounts& contacts() const;

  /// Moves mover i over the next step of dt [s] to `next` (kinematic velocity); the laser sees
  /// it at `next` exactly once the step is done.
  void move_mover(std::size_t mover, const Pose2& next, double dt);
  /// The mover contacts that began since the last call, in the order Box2D reported them.
  std::vector<MoverContact> take_mover_contacts();

  /// Adds a static circle obstacle now (fault injection: an obstacle that appears).
  void add_circle(const Circle& circle);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyperspring::detail
