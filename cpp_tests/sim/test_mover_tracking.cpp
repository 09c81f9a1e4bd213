// The mover tracker in the closed loop (docs/movers.md, "Tracking and prediction"): a person
// crossing the path ahead of the carried object is tracked as a mover and asks for a replan
// besides the clock; with mover_tracking.enabled off nothing is tracked.
#include <gtest/gtest.h>

#include "hyperspring/sim/simulator.hpp"
#include "sim/sim_test_scenes.hpp"

namespace hyperspring {
namespace {

Scene crossing_scene() {
  Scene s = testing::open_scene();
  s.goal = Pose2(6.0, 0.0, 0.0);
  s.optimizer.model = ObstacleModel::hyperelliptic;
  MoverSpec m;
  m.kind = MoverKind::person;
  m.model = "waypoints";
  m.start = Vector2d(5.0, -2.6);
  m.waypoints = RowMatrixX2d(1, 2);
  m.waypoints << 5.0, 2.6;
  m.speed = 0.8;
  m.start_time = 2.0;
  m.loop = false;
  s.movers.push_back(m);
  s.validate();
  return s;
}

TEST(MoverTracking, ACrossingPersonIsTrackedAndAsksForAReplan) {
  const SimulationResult r = simulate(crossing_scene());
  EXPECT_GE(r.mover_tracks, 1);
  EXPECT_GE(r.tracker_replans, 1);
  EXPECT_EQ(r.mover_hits, 0);
  // More replans than the clock's alone (replan_rate 1 Hz over the run).
  EXPECT_GT(static_cast<double>(r.replans), r.time * 1.0 + 0.5);
}

TEST(MoverTracking, OffTracksNothing) {
  Scene s = crossing_scene();
  s.mover_tracking.enabled = false;
  const SimulationResult r = simulate(s);
  EXPECT_EQ(r.mover_tracks, 0);
  EXPECT_EQ(r.tracker_replans, 0);
  EXPECT_LE(static_cast<double>(r.replans), r.time * 1.0 + 1.0);
}

TEST(MoverTracking, BadSettingsAreNamed) {
  Scene s = crossing_scene();
  s.mover_tracking.rate = 0.0;
  try {
    s.validate();
    FAIL() << "rate 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mover_tracking.rate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hyperspring
