// The tracker alone: reference interpolation, carrot speed, waiting, braking, commands.
#include <gtest/gtest.h>

#include <limits>

#include "hyperspring/formation.hpp"
#include "sim/path_tracker.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;

namespace {

// A straight path along +x with N points 1 m apart, heading 0.
hd::PathTracker straight(const hs::Scene& scene, int n, double dt) {
  hd::PathTracker t(scene, dt);
  hs::PoseMatrix poses(n, 3);
  hs::RowMatrixX2d P(n, 2), Q(n, 2);
  hs::VectorXd pre(n);
  for (int i = 0; i < n; ++i) {
    poses.row(i) << i, 0.0, 0.0;
    P.row(i) = hs::support_position(poses.row(i).transpose(), scene.object.s1).transpose();
    Q.row(i) = hs::support_position(poses.row(i).transpose(), scene.object.s2).transpose();
    pre[i] = i;
  }
  t.set_path(poses, P, Q, pre);
  return t;
}

std::array<hs::Vector2d, 2> on_setpoints(const hd::PathTracker& t) {
  const hs::Pose2 ref = t.reference();
  return {{t.setpoint(ref, 0), t.setpoint(ref, 1)}};
}

}  // namespace

TEST(PathTracker, ReferenceInterpolatesAndClamps) {
  const hs::Scene scene;
  const hd::PathTracker t = straight(scene, 5, 0.05);
  EXPECT_EQ(t.reference_pose(-1.0), hs::Pose2(0, 0, 0));
  EXPECT_DOUBLE_EQ(t.reference_pose(2.25).x(), 2.25);
  EXPECT_EQ(t.reference_pose(10.0), hs::Pose2(4, 0, 0));
  const hs::Pose2 ref(1.0, 2.0, 0.7);
  EXPECT_NEAR((t.setpoint(ref, 1) - t.setpoint(ref, 0)).norm(), scene.object.s2 - scene.object.s1, 1e-12);
}

TEST(PathTracker, CarrotMovesAtCruiseSpeedAndWaitsForALaggingRobot) {
  const hs::Scene scene;
  const double dt = 0.05;
  hd::PathTracker t = straight(scene, 20, dt);
  t.advance_carrot(on_setpoints(t));
  EXPECT_NEAR(t.sigma(), scene.controller.cruise_speed * dt, 1e-12);  // 1 m segments
  const double s = t.sigma();
  std::array<hs::Vector2d, 2> lagging = on_setpoints(t);
  lagging[1].y() += scene.controller.lookahead * 1.01;
  t.advance_carrot(lagging);
  EXPECT_EQ(t.sigma(), s);
}

TEST(PathTracker, CarrotBrakesNearTheEndAndStopsThere) {
  const hs::Scene scene;
  hd::PathTracker t = straight(scene, 3, 0.05);
  double last_step = 1.0;
  for (int k = 0; k < 1000 && !t.at_end(); ++k) {
    const double before = t.sigma();
    t.advance_carrot(on_setpoints(t));
    if (t.sigma() > 1.9) {
      EXPECT_LE(t.sigma() - before, last_step + 1e-12);  // not faster toward the end
    }
    last_step = t.sigma() - before;
  }
  EXPECT_TRUE(t.at_end());
  EXPECT_EQ(t.reference(), hs::Pose2(2, 0, 0));
}

TEST(PathTracker, CommandIsFeedForwardPlusProportional) {
  const hs::Scene scene;
  const double dt = 0.05;
  hd::PathTracker t = straight(scene, 20, dt);
  std::array<hs::Vector2d, 2> believed = on_setpoints(t);
  believed[0].y() -= 0.1;
  const hs::Vector2d old0 = t.setpoint(t.reference(), 0);
  const hd::SupportCommand c = t.step(believed);
  const hs::Vector2d ff = (c.setpoint[0] - old0) / dt;
  EXPECT_NEAR(ff.x(), scene.controller.cruise_speed, 1e-9);
  const hs::Vector2d expected = ff + scene.controller.kp * (c.setpoint[0] - believed[0]);
  EXPECT_EQ(c.velocity[0], expected);
  EXPECT_NEAR(c.velocity[0].y(), scene.controller.kp * 0.1, 1e-12);
}

// docs/method.md, "When nothing certifies": slower carrot, stop before the unclear parameter.
TEST(PathTracker, HoldSlowsTheCarrotAndStopsItShortOfTheUnclearPose) {
  const hs::Scene scene;
  const double dt = 0.05;
  hd::PathTracker t = straight(scene, 10, dt);  // 1 m segments
  t.hold_before(4.5, 0.3, 0.25);
  EXPECT_TRUE(t.holding());
  EXPECT_NEAR(t.hold_limit(), 4.2, 1e-12);
  EXPECT_NEAR(t.hold_gap(), 0.3, 1e-12);
  t.advance_carrot(on_setpoints(t));
  EXPECT_NEAR(t.sigma(), 0.25 * scene.controller.cruise_speed * dt, 1e-12);
  for (int k = 0; k < 2000 && !t.at_hold(); ++k) t.advance_carrot(on_setpoints(t));
  EXPECT_TRUE(t.at_hold());
  EXPECT_DOUBLE_EQ(t.sigma(), 4.2);
  for (int k = 0; k < 20; ++k) t.advance_carrot(on_setpoints(t));
  EXPECT_DOUBLE_EQ(t.sigma(), 4.2);  // it stays there
  EXPECT_FALSE(t.at_end());
}

TEST(PathTracker, HoldNeverGoesBehindTheStartAndANewPathLiftsIt) {
  const hs::Scene scene;
  hd::PathTracker t = straight(scene, 10, 0.05);
  t.hold_before(0.1, 0.5, 0.3);  // the stop would lie behind the start
  EXPECT_EQ(t.hold_limit(), 0.0);
  t.advance_carrot(on_setpoints(t));
  EXPECT_EQ(t.sigma(), 0.0);
  EXPECT_TRUE(t.at_hold());
  t.hold_before(std::numeric_limits<double>::infinity(), 0.5, 0.3);  // nowhere unclear: the end less the stop
  EXPECT_NEAR(t.hold_limit(), 8.5, 1e-12);
  const hs::PoseMatrix poses = t.poses();
  const hs::RowMatrixX2d P = t.P();
  const hs::VectorXd pre = t.pre_index();
  t.set_path(poses, P, P, pre);
  EXPECT_FALSE(t.holding());
  EXPECT_FALSE(t.at_hold());
}
