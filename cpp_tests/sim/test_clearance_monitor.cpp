// The clearance monitor alone: exact clearances equal the brute-force ones, a
// contact episode is one event, a formation error past its threshold is a drop.
#include <gtest/gtest.h>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "sim/box2d_world.hpp"
#include "sim/clearance_monitor.hpp"
#include "geometry/geometry_kernel.hpp"
#include "sim/sim_test_utils.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;
using hs::testing::count_events;

namespace {

// A 1 × 1 box at (3, 0), a circle at (0, 3), a long wall at y = −2.
hs::Obstacles obstacles() {
  hs::Obstacles o;
  o.polygons = {hs::testing::axis_box(2.5, -0.5, 3.5, 0.5), hs::testing::axis_box(-20.0, -2.2, 20.0, -2.0)};
  o.circles = {hs::Circle{hs::Vector2d(0.0, 3.0), 0.3}};
  return o;
}

}  // namespace

TEST(ClearanceMonitor, EqualsTheBruteForceClearances) {
  const hs::Obstacles o = obstacles();
  hd::ClearanceMonitor mon(o, 2.0, 0.4, 0.2);
  for (double x = -1.0; x <= 2.0; x += 0.37) {
    for (double th = 0.0; th < 3.0; th += 0.7) {
      const hs::Pose2 pose(x, 0.3 * x, th);
      double brute = std::numeric_limits<double>::infinity();
      for (const hs::ConvexPolygon& p : o.polygons) brute = std::min(brute, hs::rectangle_polygon_clearance(pose, 2.0, 0.4, p));
      for (const hs::Circle& c : o.circles) brute = std::min(brute, hs::rectangle_circle_clearance(pose, 2.0, 0.4, c));
      EXPECT_EQ(mon.object_clearance(pose, nullptr), brute) << x << " " << th;
      const hs::Vector2d centre = pose.head<2>();
      hs::Vector2d w1 = hs::Vector2d::Zero(), w2 = hs::Vector2d::Zero();
      EXPECT_EQ(mon.robot_clearance(centre, &w1), hd::disc_clearance(centre, 0.2, o, &w2));
      EXPECT_EQ(w1, w2);
    }
  }
}

TEST(ClearanceMonitor, FlagsEachCollisionEpisodeOnce) {
  hd::ClearanceMonitor mon(obstacles(), 2.0, 0.4, 0.2);
  hd::Recorder rec(1);
  const std::array<hs::Vector2d, 2> robots_free{{hs::Vector2d(0.0, 0.0), hs::Vector2d(1.5, 0.0)}};
  const hs::Pose2 free_pose(0.75, 0.0, 0.0), touching(1.8, 0.0, 0.0);  // object end at 2.8 > 2.5
  hd::StepClearance c = mon.check(0.0, free_pose, robots_free, rec);
  EXPECT_GT(c.object, 0.0);
  EXPECT_TRUE(rec.result().events.empty());
  c = mon.check(0.1, touching, robots_free, rec);
  EXPECT_LT(c.object, 0.0);
  mon.check(0.2, touching, robots_free, rec);  // same episode
  mon.check(0.3, free_pose, robots_free, rec);
  mon.check(0.4, touching, robots_free, rec);  // a new one
  hs::SimulationResult r = rec.result();
  ASSERT_EQ(count_events(r, hs::EventKind::object_collision), 2);
  EXPECT_TRUE(r.object_collided);
  EXPECT_DOUBLE_EQ(r.events[0].time, 0.1);
  EXPECT_LT(r.events[0].value, 0.0);
  EXPECT_EQ(r.events[0].robot, -1);
  EXPECT_FALSE(r.robot_collided);

  // Robot 2 driven into the circle.
  const std::array<hs::Vector2d, 2> robot2_in{{hs::Vector2d(0.0, 0.0), hs::Vector2d(0.0, 2.6)}};
  c = mon.check(0.5, free_pose, robot2_in, rec);
  EXPECT_NEAR(c.robot[1], 0.4 - 0.3 - 0.2, 1e-12);
  r = rec.result();
  ASSERT_EQ(count_events(r, hs::EventKind::robot_collision), 1);
  EXPECT_EQ(r.events.back().robot, 1);
  EXPECT_TRUE(r.robot_collided);
}

TEST(ClearanceMonitor, FormationErrorPastTheThresholdIsADrop) {
  hd::WorldConfig cfg;  // default object, supports at ±0.75 (C = 1.5), at the origin
  hd::Box2dWorld world(cfg);
  hs::SimulationSettings limits;
  hd::JointLoad load = hd::ClearanceMonitor::joint_load(world, 1.5, 120.0, limits);
  EXPECT_LT(load.formation_error, 1e-6);
  EXPECT_FALSE(load.drop);
  load = hd::ClearanceMonitor::joint_load(world, 1.5 + 0.2, 120.0, limits);  // as if the robots were 0.2 m off
  EXPECT_TRUE(load.drop);
  EXPECT_NEAR(load.value, 0.2, 1e-6);
}
