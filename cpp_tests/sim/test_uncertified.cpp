// The closed loop when the adaptive correction certifies nothing (docs/method.md, "When
// nothing certifies"): an unmapped wall right across a walled corridor. The robots slow
// down, stop short of the first unclear pose and wait; the run times out, no collision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hyperspring/sim/scene.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "sim/sim_test_scenes.hpp"
#include "sim/sim_test_utils.hpp"

namespace hs = hyperspring;
using hs::testing::count_events;

namespace {

// A 2 m-wide corridor (workspace walls at y = ±1), start (0, 0, 0), goal (5, 0, 0); the truth
// has a wall across it at x ∈ [1.9, 2.1] that the prior map lacks: no path exists.
hs::Scene blocked_corridor(hs::ObstacleModel model) {
  hs::Scene s = hs::testing::open_scene();
  s.workspace.lower = hs::Vector2d(-2.0, -1.0);
  s.workspace.upper = hs::Vector2d(7.0, 1.0);
  s.workspace.walls = true;
  s.goal = hs::Pose2(5.0, 0.0, 0.0);
  s.obstacles.boxes = {hs::BoxObstacle{hs::Vector2d(2.0, 0.0), 0.2, 2.0, 0.0}};
  s.optimizer.model = model;
  s.optimizer.adaptive.max_attempts = 4;  // nothing can certify here: keep each correction short
  s.simulation.timeout = 12.0;
  s.replanning.enabled = false;  // the stop-and-wait behaviour alone (global replanning: below)
  return s;
}

double first_event_time(const hs::SimulationResult& r, hs::EventKind kind) {
  for (const hs::SimulationEvent& e : r.events)
    if (e.kind == kind) return e.time;
  return -1.0;
}

}  // namespace

TEST(Uncertified, AdaptiveStopsShortOfAnUnmappedWallAndTimesOut) {
  const hs::Scene scene = blocked_corridor(hs::ObstacleModel::adaptive);
  const hs::SimulationResult r = hs::simulate(scene);
  EXPECT_FALSE(r.collided);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_GT(r.min_robot_clearance, 0.0);
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_GE(count_events(r, hs::EventKind::uncertified_slowdown), 1);
  EXPECT_GE(count_events(r, hs::EventKind::uncertified_stop), 1);
  EXPECT_EQ(r.uncertified_stops, count_events(r, hs::EventKind::uncertified_stop));
  EXPECT_GT(r.uncertified_replans, 0);
  EXPECT_LE(r.uncertified_replans, r.replans);
  // Once stopped, it stays: the object's front (x + 1) ends short of the wall (x = 1.9).
  const double t_stop = first_event_time(r, hs::EventKind::uncertified_stop);
  ASSERT_GE(t_stop, 0.0);
  const Eigen::Index last = r.object_true.rows() - 1;
  EXPECT_LT(r.object_true(last, 0) + 1.0, 1.9 - 0.02);
  EXPECT_LT(t_stop, scene.simulation.timeout);
  for (const hs::ReplanRecord& rec : r.replans_log) {
    if (!rec.uncertified) continue;
    EXPECT_LE(rec.stop_parameter, rec.unclear_parameter);
    EXPECT_GE(rec.stop_parameter, 0.0);
  }
  EXPECT_LE(first_event_time(r, hs::EventKind::uncertified_slowdown), t_stop);
  // Slowly: never faster than the reduced cruise speed (plus the P-controller's catching up).
  const double v_max = scene.optimizer.adaptive.uncertified_speed_fraction * scene.controller.cruise_speed;
  const Eigen::Index rows = r.object_true.rows();
  const double dt = r.t[rows - 1] - r.t[rows - 2];
  double v_seen = 0.0;
  for (Eigen::Index i = 1; i < rows; ++i)
    v_seen = std::max(v_seen, (r.object_true.row(i).head<2>() - r.object_true.row(i - 1).head<2>()).norm() / dt);
  EXPECT_LT(v_seen, 1.5 * v_max);
}

// With global replanning (the default): the SE(2) planner finds no way on the sensed map, the
// run ends blocked, with why, long before the timeout, and still without contact.
TEST(Uncertified, GlobalReplanningEndsBlockedBeforeTheTimeout) {
  hs::Scene scene = blocked_corridor(hs::ObstacleModel::adaptive);
  scene.replanning = hs::GlobalReplanSettings{};
  scene.replanning.iterations = 3000;
  const hs::SimulationResult r = hs::simulate(scene);
  EXPECT_FALSE(r.collided);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.outcome, "blocked");
  EXPECT_NE(r.outcome_reason.find("no path on the sensed map"), std::string::npos) << r.outcome_reason;
  EXPECT_EQ(count_events(r, hs::EventKind::blocked), 1);
  EXPECT_LT(r.time, scene.simulation.timeout - 2.0);
  EXPECT_EQ(r.global_replans, 0);
}

TEST(Uncertified, ReplanningSettingsAreValidated) {
  hs::Scene scene = blocked_corridor(hs::ObstacleModel::adaptive);
  scene.replanning.after_uncertified = 0;
  EXPECT_THROW(scene.validate(), std::invalid_argument);
  scene.replanning.after_uncertified = 3;
  scene.replanning.cell = 0.0;
  EXPECT_THROW(scene.validate(), std::invalid_argument);
}

TEST(Uncertified, HyperellipticDrivesIntoTheSameWall) {
  const hs::SimulationResult r = hs::simulate(blocked_corridor(hs::ObstacleModel::hyperelliptic));
  EXPECT_TRUE(r.collided);
  EXPECT_EQ(count_events(r, hs::EventKind::uncertified_slowdown), 0);
  EXPECT_EQ(count_events(r, hs::EventKind::uncertified_stop), 0);
  EXPECT_EQ(r.uncertified_replans, 0);
}

TEST(Uncertified, SettingsAreValidated) {
  hs::Scene s = blocked_corridor(hs::ObstacleModel::adaptive);
  s.optimizer.adaptive.uncertified_speed_fraction = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.optimizer.adaptive.uncertified_speed_fraction = 1.5;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.optimizer.adaptive.uncertified_speed_fraction = 1.0;
  s.optimizer.adaptive.uncertified_stop_distance = -0.1;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.optimizer.adaptive.uncertified_stop_distance = std::nan("");
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.optimizer.adaptive.uncertified_stop_distance = 0.0;
  EXPECT_NO_THROW(s.validate());
}
