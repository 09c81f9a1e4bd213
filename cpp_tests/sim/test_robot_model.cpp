// The robot-model seam: the registry and the omnidirectional disc's limits.
#include <gtest/gtest.h>

#include "sim/box2d_world.hpp"
#include "sim/robot_model.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;

TEST(RobotModel, RegistryKnowsOmniAndNamesTheKnownOnes) {
  const hs::Scene scene;
  const auto names = hd::robot_model_names();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), hd::kDefaultRobotModel);
  const auto omni = hd::make_robot_model(scene, "omni");
  EXPECT_STREQ(omni->name(), "omni");
  EXPECT_EQ(omni->footprint().radius, scene.robot.radius);
  EXPECT_EQ(omni->footprint().mass, scene.robot.mass);
  EXPECT_INVALID(hd::make_robot_model(scene, "tank"), "robots.drive must be one of omni, differential_offset, got 'tank'");
}

TEST(RobotModel, OmniLimitsSpeedAndAccelerationJointly) {
  hs::Scene scene;
  scene.start = hs::Pose2(0.0, 0.0, 0.3);
  hd::WorldConfig cfg;
  cfg.object_pose = scene.start;
  hd::Box2dWorld world(cfg);
  const auto robot = hd::make_robot_model(scene, "omni");
  EXPECT_EQ(robot->true_pose(world, 1).z(), 0.3);  // keeps its start heading
  hd::SupportCommand cmd;
  cmd.velocity = {{hs::Vector2d(2.0, 0.0), hs::Vector2d(1.0, 0.0)}};  // 4× / 2× max_speed
  robot->command(cmd, {{hs::Pose2::Zero(), hs::Pose2::Zero()}});
  const double dt = 0.01;
  robot->apply(world, dt);
  // One acceleration step toward (0.5, 0) and (0.25, 0): the larger change gets a_max·dt.
  const double a = scene.robot.max_acceleration * dt;
  EXPECT_NEAR(world.robot_velocity(0).x(), a, 1e-7);
  EXPECT_NEAR(world.robot_velocity(1).x(), a / 2.0, 1e-7);
  for (int k = 0; k < 200; ++k) robot->apply(world, dt);
  EXPECT_NEAR(world.robot_velocity(0).x(), scene.robot.max_speed, 1e-7);
  EXPECT_NEAR(world.robot_velocity(1).x(), scene.robot.max_speed / 2.0, 1e-7);  // ratio kept
  world.detach();
  robot->apply(world, dt);
  EXPECT_EQ(world.robot_velocity(0), hs::Vector2d::Zero());
}
