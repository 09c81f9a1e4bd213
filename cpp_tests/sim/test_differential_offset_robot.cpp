// The differential drive with the support ahead of the axle: the support point
// is omnidirectional (follows any planar velocity), the wheel limits hold, the axle does
// not slip sideways, the scene validates its fields, and a closed loop reaches the goal.
#include <gtest/gtest.h>

#include <cmath>

#include "hyperspring/sim/simulator.hpp"
#include "sim/box2d_world.hpp"
#include "sim/robot_model.hpp"
#include "sim_test_scenes.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;

namespace {

hs::Scene diff_scene() {
  hs::Scene scene = hs::testing::open_scene();
  scene.robot.drive = "differential_offset";
  return scene;
}

hd::WorldConfig world_config(const hs::Scene& scene, bool fixed_rotation) {
  hd::WorldConfig cfg;
  cfg.object_pose = scene.start;
  cfg.robot_fixed_rotation = fixed_rotation;
  return cfg;
}

// Lateral velocity of robot i's axle midpoint after a step [m/s].
double axle_slip(const hd::Box2dWorld& world, int i, double e) {
  const double phi = world.robot_angle(i);
  const hs::Vector2d n(-std::sin(phi), std::cos(phi));
  const hs::Vector2d axle_velocity = world.robot_velocity(i) - e * world.robot_angular_velocity(i) * n;
  return std::abs(axle_velocity.dot(n));
}

struct FollowStats {
  double max_velocity_error = 0.0;  // |Ȯ − u| after the first second [m/s]
  double max_position_error = 0.0;  // |O − O_ref| (P-feedback as the tracker's) [m]
  double max_slip = 0.0;            // axle lateral velocity after a step [m/s]
  double max_wheel = 0.0, max_wheel_step = 0.0;
};

// Both robots follow the same planar velocity u(t) (a rigid translation of the object
// whose direction turns through a full circle, starting sideways to the robots),
// commanded at 20 Hz with the tracker's law u + kp·(O_ref − O), physics at 120 Hz.
FollowStats follow_circle_of_directions(double speed, double omega) {
  const hs::Scene scene = diff_scene();
  hd::Box2dWorld world(world_config(scene, false));
  const auto robot = hd::make_robot_model(scene, "differential_offset");
  const double dt = 0.05, dt_phys = dt / 6.0, kp = 2.0;
  const auto u_of = [&](double t) {
    return hs::Vector2d(speed * std::cos(omega * t + hs::kPi / 2.0), speed * std::sin(omega * t + hs::kPi / 2.0));
  };
  std::array<hs::Vector2d, 2> ref{{world.robot_position(0), world.robot_position(1)}};
  FollowStats s;
  std::vector<double> last = robot->actuators();
  double t = 0.0;
  for (int step = 0; step < 300; ++step) {
    hd::SupportCommand cmd;
    std::array<hs::Pose2, 2> believed;
    for (int i = 0; i < 2; ++i) {
      believed[i] = robot->true_pose(world, i);
      cmd.velocity[i] = u_of(t) + kp * (ref[i] - believed[i].head<2>());
    }
    robot->command(cmd, believed);
    for (int k = 0; k < 6; ++k) {
      robot->apply(world, dt_phys);
      world.step(dt_phys, 8, 3);
      for (int i = 0; i < 2; ++i) {
        ref[i] += u_of(t + dt_phys / 2.0) * dt_phys;  // midpoint rule for ∫u
        s.max_slip = std::max(s.max_slip, axle_slip(world, i, scene.robot.differential.offset));
      }
      t += dt_phys;
      const std::vector<double> w = robot->actuators();
      for (std::size_t j = 0; j < 4; ++j) {
        s.max_wheel = std::max(s.max_wheel, std::abs(w[j]));
        s.max_wheel_step = std::max(s.max_wheel_step, std::abs(w[j] - last[j]));
      }
      last = w;
      if (t > 1.0)
        for (int i = 0; i < 2; ++i) {
          s.max_velocity_error = std::max(s.max_velocity_error, (world.robot_velocity(i) - u_of(t)).norm());
          s.max_position_error = std::max(s.max_position_error, (world.robot_position(i) - ref[i]).norm());
        }
    }
  }
  return s;
}

}  // namespace

TEST(DifferentialOffsetRobot, RegistryAndFootprint) {
  const hs::Scene scene = diff_scene();
  const auto robot = hd::make_robot_model(scene, "differential_offset");
  EXPECT_STREQ(robot->name(), "differential_offset");
  EXPECT_FALSE(robot->footprint().fixed_rotation);
  EXPECT_EQ(robot->footprint().radius, scene.robot.radius);
  EXPECT_EQ(robot->actuators().size(), 4u);
  EXPECT_INVALID(hd::make_robot_model(scene, "tank"), "differential_offset");
}

// Stated error: a 0.3 m/s support velocity whose direction turns at 0.5 rad/s (a full circle
// in 12.6 s, starting perpendicular to the heading) is followed within 5 cm/s after the first
// second (measured 3.6 cm/s: the 20 Hz zero-order hold of the command and the P-feedback),
// and the support point stays within 2.5 cm of the integrated reference (measured 1.6 cm).
TEST(DifferentialOffsetRobot, SupportPointFollowsAnyPlanarVelocity) {
  const FollowStats s = follow_circle_of_directions(0.3, 0.5);
  EXPECT_LT(s.max_velocity_error, 0.05);
  EXPECT_LT(s.max_position_error, 0.025);
  EXPECT_LT(s.max_slip, 0.02);  // the velocity projection: what one step's impulses leave
  const hs::DifferentialDriveSpec d;
  EXPECT_LE(s.max_wheel, d.max_wheel_speed + 1e-9);
  EXPECT_LE(s.max_wheel_step, d.max_wheel_acceleration * (0.05 / 6.0) + 1e-9);
}

TEST(DifferentialOffsetRobot, WheelLimitsKeepTheCommandedDirection) {
  const hs::Scene scene = diff_scene();
  hd::Box2dWorld world(world_config(scene, false));
  const auto robot = hd::make_robot_model(scene, "differential_offset");
  hd::SupportCommand cmd;
  // Far beyond every limit: 3 m/s sideways-and-back for robot 1, half of it for robot 2.
  cmd.velocity = {{hs::Vector2d(-1.0, 3.0), hs::Vector2d(-0.5, 1.5)}};
  const std::array<hs::Pose2, 2> believed{{robot->true_pose(world, 0), robot->true_pose(world, 1)}};
  robot->command(cmd, believed);
  const hs::DifferentialDriveSpec& d = scene.robot.differential;
  const double dt = 0.01;
  robot->apply(world, dt);
  // First step: the wheels moved by at most α·dt, and the support velocity set has the command's direction.
  std::vector<double> w = robot->actuators();
  double wmax = 0.0;
  for (double x : w) wmax = std::max(wmax, std::abs(x));
  EXPECT_NEAR(wmax, d.max_wheel_acceleration * dt, 1e-9);
  for (int i = 0; i < 2; ++i) {
    const hs::Vector2d v = world.robot_velocity(i);
    EXPECT_NEAR(v.normalized().dot(cmd.velocity[i].normalized()), 1.0, 1e-6);
  }
  EXPECT_NEAR(world.robot_velocity(1).norm() / world.robot_velocity(0).norm(), 0.5, 1e-6);  // rigid ratio
  for (int k = 0; k < 200; ++k) robot->apply(world, dt);
  w = robot->actuators();
  wmax = 0.0;
  for (double x : w) wmax = std::max(wmax, std::abs(x));
  EXPECT_NEAR(wmax, d.max_wheel_speed, 1e-9);  // saturated at the limit, not beyond
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(world.robot_velocity(i).normalized().dot(cmd.velocity[i].normalized()), 1.0, 1e-6);
  world.detach();
  robot->apply(world, dt);
  EXPECT_EQ(world.robot_velocity(0), hs::Vector2d::Zero());
}

TEST(DifferentialOffsetRobot, SceneValidatesDriveFields) {
  hs::Scene scene = diff_scene();
  EXPECT_NO_THROW(scene.validate());
  scene.robot.differential.offset = 0.0;
  EXPECT_INVALID(scene.validate(), "robots.differential.offset");
  scene = diff_scene();
  scene.robot.differential.max_wheel_speed = -1.0;
  EXPECT_INVALID(scene.validate(), "robots.differential.max_wheel_speed");
  scene = diff_scene();
  scene.robot.drive = "tank";
  EXPECT_INVALID(scene.validate(), "robots.drive");
  scene.robot.drive = "omni";
  EXPECT_NO_THROW(scene.validate());
  scene.robot.differential.wheel_base = 0.0;  // checked whichever drive is selected
  EXPECT_INVALID(scene.validate(), "robots.differential.wheel_base");
}

TEST(DifferentialOffsetRobot, ClosedLoopReachesTheGoalAndTurnsTheRobots) {
  hs::Scene scene = diff_scene();
  scene.goal = hs::Pose2(3.0, 1.0, 0.5);  // a sideways component and a turn of the object
  const hs::SimulationResult r = hs::simulate(scene);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_FALSE(r.dropped);
  EXPECT_LT(r.max_formation_error, 0.01);
}
