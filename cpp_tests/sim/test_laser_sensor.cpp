// The laser sensor alone: seeded streams, the external stream apart from the loop's.
#include <gtest/gtest.h>

#include "sim/box2d_world.hpp"
#include "sim/laser_sensor.hpp"
#include "sim/sim_test_utils.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;

namespace {

hd::WorldConfig walled() {
  hd::WorldConfig cfg;
  cfg.obstacles.polygons = {hs::testing::axis_box(-5.0, 1.0, 5.0, 1.3)};  // 1 m above the robots
  return cfg;
}

hs::LaserSettings noisy() {
  hs::LaserSettings L;
  L.beams = 90;
  L.angle_increment = hs::kTwoPi / 90.0;
  L.noise_std = 0.01;
  L.dropout_probability = 0.1;
  return L;
}

}  // namespace

TEST(LaserSensor, SameSeedSameScansAndTheExternalStreamIsApart) {
  const hd::Box2dWorld world(walled());
  hd::LaserSensor a(noisy(), 5), b(noisy(), 5);
  const hs::Pose2 pose(0.0, 0.0, 0.0);
  const hs::LaserScan ext = a.scan_external(world, 0, 0.0, pose, pose);  // only a draws externally
  const hs::LaserScan sa = a.scan(world, 0, 0.0, pose, pose), sb = b.scan(world, 0, 0.0, pose, pose);
  for (Eigen::Index k = 0; k < sa.ranges.size(); ++k) EXPECT_EQ(sa.ranges[k], sb.ranges[k]) << k;
  EXPECT_NE(ext.ranges, sa.ranges);
  // Robot 2 has a stream of its own: a's robot-2 scan equals b's although a scanned more with robot 1.
  a.scan(world, 0, 0.0, pose, pose);
  const hs::LaserScan a2 = a.scan(world, 1, 0.0, pose, pose), b2 = b.scan(world, 1, 0.0, pose, pose);
  for (Eigen::Index k = 0; k < a2.ranges.size(); ++k) EXPECT_EQ(a2.ranges[k], b2.ranges[k]) << k;
}

TEST(LaserSensor, NoiselessBeamUpHitsTheWallExactly) {
  const hd::Box2dWorld world(walled());
  hs::LaserSettings L;
  L.beams = 4;
  L.angle_min = 0.0;
  L.angle_increment = hs::kPi / 2;
  hd::LaserSensor laser(L, 0);
  const hs::Pose2 pose(0.0, 0.0, 0.0), believed(0.1, 0.0, 0.0);
  const hs::LaserScan s = laser.scan(world, 1, 2.5, pose, believed);
  EXPECT_EQ(s.robot, 1);
  EXPECT_EQ(s.time, 2.5);
  EXPECT_EQ(s.pose_believed, believed);
  EXPECT_NEAR(s.ranges[1], 1.0, 1e-9);  // beam 1 points along +y
  EXPECT_EQ(s.ranges[3], std::numeric_limits<double>::infinity());  // nothing below within 4 m
}
