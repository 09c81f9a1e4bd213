// The closed loop: physics (the object follows its robots, drops past the
// thresholds, never touches them), end-to-end runs through a doorway the prior
// map misplaces, determinism, drift and noise.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "hyperspring/sim/scene.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "sim/sim_test_scenes.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;
using hs::testing::doorway_scene;
using hs::testing::open_scene;

namespace {

int count_events(const hs::SimulationResult& r, hs::EventKind kind) {
  int n = 0;
  for (const hs::SimulationEvent& e : r.events) n += e.kind == kind ? 1 : 0;
  return n;
}

}  // namespace

TEST(Physics, ObjectFollowsTheRobotsToTheGoal) {
  hs::Scene s = open_scene();
  s.waypoints.resize(1, 2);
  s.waypoints << 1.5, 0.8;  // a bend, so the object turns on its joints
  s.heading_rule = hs::HeadingRule::tangent;
  s.start.z() = std::atan2(0.8, 1.5);
  s.goal.z() = std::atan2(-0.8, 1.5);
  const hs::SimulationResult r = hs::Simulator(s).run();
  EXPECT_TRUE(r.reached_goal);
  EXPECT_FALSE(r.dropped);
  EXPECT_FALSE(r.collided);
  EXPECT_LT(r.goal_position_error, s.controller.goal_tolerance);
  EXPECT_LT(r.max_formation_error, 0.01);
  const double C = s.object.s2 - s.object.s1;
  for (Eigen::Index i = 0; i < r.t.size(); ++i) {
    // The object's pose is the one its robots imply (Eq. 8), to Box2D's joint slop.
    const Eigen::Vector2d r1 = r.robot1_true.row(i).head<2>().transpose();
    const Eigen::Vector2d r2 = r.robot2_true.row(i).head<2>().transpose();
    const double th = std::atan2(r2.y() - r1.y(), r2.x() - r1.x());
    const Eigen::Vector2d centre = r1 - s.object.s1 * Eigen::Vector2d(std::cos(th), std::sin(th));
    EXPECT_LT((r.object_true.row(i).head<2>().transpose() - centre).norm(), 5e-3) << "t = " << r.t[i];
    EXPECT_LT(std::abs(std::remainder(r.object_true(i, 2) - th, 2.0 * hs::kPi)), 5e-3);
    EXPECT_NEAR((r2 - r1).norm(), C, 0.01);
  }
  // Speed limit: no robot moved faster than max_speed (+ rounding).
  for (Eigen::Index i = 1; i < r.t.size(); ++i) {
    const double dt = r.t[i] - r.t[i - 1];
    EXPECT_LE((r.robot1_true.row(i) - r.robot1_true.row(i - 1)).head<2>().norm() / dt, s.robot.max_speed * 1.01);
  }
  EXPECT_NEAR(r.t[r.t.size() - 1], r.time, 1e-12);
  EXPECT_GT(r.path_length, 3.0);
  EXPECT_EQ(count_events(r, hs::EventKind::goal_reached), 1);
}

TEST(Physics, FormationErrorPastTheThresholdDropsTheObject) {
  hs::Scene s = open_scene();
  hs::Simulator sim(s);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(sim.step());
  sim.set_formation_offset(0.5);  // command the robots 0.5 m further apart
  const hs::SimulationResult r = sim.run();
  EXPECT_TRUE(r.dropped);
  EXPECT_FALSE(r.reached_goal);
  // The stiff revolute joints turn the commanded separation into joint force.
  EXPECT_TRUE(r.max_formation_error > s.simulation.max_formation_error ||
              r.max_joint_force > s.simulation.max_joint_force);
  ASSERT_EQ(count_events(r, hs::EventKind::dropped), 1);
  EXPECT_LT(r.time, 5.0);
  EXPECT_FALSE(sim.step());  // finished: nothing more happens
  // Detached: the robots stop, the object slides on by itself.
  const hs::SimulationState st = sim.state();
  EXPECT_TRUE(st.dropped);
}

TEST(Physics, WithoutTheOffsetNothingDrops) {
  hs::Scene s = open_scene();
  hs::Simulator sim(s);
  sim.set_formation_offset(0.0);
  const hs::SimulationResult r = sim.run();
  EXPECT_FALSE(r.dropped);
  EXPECT_LT(r.max_joint_force, 0.1 * s.simulation.max_joint_force);
}

TEST(Physics, ObjectNeverCollidesWithItsOwnRobots) {
  hs::Scene s = open_scene();
  // The robots sit inside the object's footprint the whole time; filtering keeps Box2D off them.
  const hs::SimulationResult r = hs::Simulator(s).run();
  EXPECT_TRUE(r.reached_goal);
  EXPECT_EQ(r.object_robot_contacts, 0);
  EXPECT_LT(r.max_joint_force, 100.0);  // only what accelerating 10 kg takes
}

TEST(Physics, ContactsAreRealAndClearanceExact) {
  // Drive straight into a box with no correction: Box2D stops the object at
  // contact; the exact clearance there is ≤ 0 and within a few mm of 0 (the skin does not leak).
  hs::Scene s = open_scene();
  s.obstacles.boxes.push_back(hs::BoxObstacle{hs::Vector2d(3.0, 0.0), 0.4, 2.0, 0.0});
  s.prior_map = hs::ObstacleSet{};
  s.goal = hs::Pose2(5.0, 0.0, 0.0);
  s.simulation.timeout = 15.0;
  s.simulation.max_joint_force = 1e9;  // keep it on the robots
  const hs::SimulationResult r = hs::Simulator(s).run();
  EXPECT_TRUE(r.object_collided);
  EXPECT_TRUE(r.timed_out);
  EXPECT_LE(r.min_clearance, 0.0);
  EXPECT_GT(r.min_clearance, -0.02);
  ASSERT_GE(count_events(r, hs::EventKind::object_collision), 1);
  for (const hs::SimulationEvent& e : r.events)
    if (e.kind == hs::EventKind::object_collision) { EXPECT_NEAR(e.position.x(), 2.8, 0.02); }
  // The nose stopped at the face x = 2.8.
  EXPECT_NEAR(r.object_true(r.t.size() - 1, 0) + 1.0, 2.8, 0.02);
}

TEST(Physics, StopOnCollisionEndsTheRun) {
  hs::Scene s = open_scene();
  s.obstacles.boxes.push_back(hs::BoxObstacle{hs::Vector2d(3.0, 0.0), 0.4, 2.0, 0.0});
  s.goal = hs::Pose2(5.0, 0.0, 0.0);
  s.simulation.stop_on_collision = true;
  const hs::SimulationResult r = hs::Simulator(s).run();
  EXPECT_TRUE(r.stopped);
  EXPECT_TRUE(r.collided);
  EXPECT_LT(r.time, 10.0);
}

TEST(Simulator, RequestStopAndObserver) {
  hs::Simulator sim(open_scene());
  int calls = 0;
  const hs::SimulationResult r = sim.run([&](const hs::SimulationState& st) {
    ++calls;
    EXPECT_EQ(st.step, calls);
    if (calls == 5) sim.request_stop();
  });
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(calls, 5);      // the stop takes effect at the next step, which does not move
  EXPECT_EQ(r.t.size(), 6); // row 0 (t = 0) and five steps
  EXPECT_THROW(sim.scan(2), std::out_of_range);
}

TEST(EndToEnd, DoorwayWithoutCorrectionCollides) {
  hs::Scene s = doorway_scene(0.4, 0.0);
  s.optimizer.model = hs::ObstacleModel::none;
  const hs::SimulationResult r = hs::Simulator(s).run();
  EXPECT_GT(r.preplanned_clearance_prior, 0.0);  // the prior map says the path is free...
  EXPECT_LE(r.preplanned_clearance_true, 0.0);   // ...the truth says it is not
  EXPECT_LE(r.clearance.minCoeff(), 0.0);
  EXPECT_TRUE(r.collided);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_EQ(r.replans, 0);
}

TEST(EndToEnd, DoorwayWithTheHyperellipticMethodPassesClear) {
  hs::Scene s = doorway_scene(0.4, 0.0);
  s.optimizer.model = hs::ObstacleModel::hyperelliptic;
  const hs::SimulationResult r = hs::Simulator(s).run();
  EXPECT_GT(r.clearance.minCoeff(), 0.0);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_GT(r.min_robot_clearance, 0.0);
  EXPECT_FALSE(r.collided);
  EXPECT_FALSE(r.dropped);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_GT(r.replans, 10);
  ASSERT_EQ(r.replans_log.size(), static_cast<std::size_t>(r.replans));
  for (const hs::ReplanRecord& rec : r.replans_log) {
    ASSERT_EQ(rec.P.rows(), rec.Q.rows());
    for (Eigen::Index i = 0; i < rec.P.rows(); ++i)
      EXPECT_NEAR((rec.Q.row(i) - rec.P.row(i)).norm(), s.object.s2 - s.object.s1, 1e-9);
  }
  std::printf("doorway: time %.2f s, wall %.4f s, real-time factor %.0f, optimiser %.4f s, replans %d, min clearance %.4f m\n",
              r.time, r.wall_time, r.real_time_factor, r.optimizer_wall_time, r.replans, r.min_clearance);
}

TEST(EndToEnd, SameSceneSameSeedSameHash) {
  hs::Scene s = doorway_scene(0.4, 0.0);
  s.laser.noise_std = 0.01;
  s.laser.dropout_probability = 0.05;
  s.localization.drift_xy = 0.005;
  s.localization.drift_theta = 0.002;
  s.simulation.timeout = 8.0;
  const hs::SimulationResult a = hs::Simulator(s).run();
  const hs::SimulationResult b = hs::Simulator(s).run();
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_TRUE(a.object_true == b.object_true);
  s.seed = 1;
  const hs::SimulationResult c = hs::Simulator(s).run();
  EXPECT_NE(a.hash(), c.hash());
}

TEST(EndToEnd, DriftAndNoiseStillReachTheGoalWithRoomToSpare) {
  hs::Scene s = doorway_scene(0.0, 0.0, 2.0);  // a 2 m doorway where the map says it is
  s.optimizer.model = hs::ObstacleModel::hyperelliptic;
  s.laser.noise_std = 0.01;
  s.laser.dropout_probability = 0.05;
  s.localization.drift_xy = 0.01;
  s.localization.drift_theta = 0.005;
  s.controller.goal_tolerance = 0.15;
  s.controller.goal_heading_tolerance = 0.1;
  const hs::SimulationResult r = hs::Simulator(s).run();
  EXPECT_TRUE(r.reached_goal);
  EXPECT_FALSE(r.collided);
  EXPECT_GT((r.robot1_believed.bottomRows(1) - r.robot1_true.bottomRows(1)).norm(), 0.0);
}
