// Movers (docs/movers.md): each motion model deterministic for a seed, seen by the laser,
// contacts attributed, and the speed and separation monitoring's protective stop that
// triggers inside the protective field and releases outside it.
#include <gtest/gtest.h>

#include <cmath>

#include "hyperspring/sim/simulator.hpp"
#include "sim/sim_test_scenes.hpp"

namespace hyperspring {
namespace {

// The open field; the object goes 3 m along +x (front edge from x = 1 m to 4 m).
Scene with_person(const RowMatrixX2d& waypoints, const Vector2d& start, const std::string& model, double start_time) {
  Scene s = testing::open_scene();
  MoverSpec m;
  m.kind = MoverKind::person;
  m.model = model;
  m.start = start;
  m.waypoints = waypoints;
  m.speed = 1.0;
  m.start_time = start_time;
  m.loop = false;
  s.movers.push_back(m);
  s.validate();
  return s;
}

RowMatrixX2d points(std::initializer_list<std::array<double, 2>> list) {
  RowMatrixX2d p(static_cast<Eigen::Index>(list.size()), 2);
  Eigen::Index i = 0;
  for (const auto& q : list) p.row(i++) << q[0], q[1];
  return p;
}

int count(const SimulationResult& r, EventKind kind) {
  int n = 0;
  for (const SimulationEvent& e : r.events) n += e.kind == kind;
  return n;
}

const SimulationEvent* first(const SimulationResult& r, EventKind kind) {
  for (const SimulationEvent& e : r.events)
    if (e.kind == kind) return &e;
  return nullptr;
}

class EachMotionModel : public ::testing::TestWithParam<const char*> {};

TEST_P(EachMotionModel, IsDeterministicForASeedAndMoves) {
  Scene s = with_person(points({{{6.0, 2.0}}, {{6.0, -2.0}}}), Vector2d(6.0, -2.0), GetParam(), 0.0);
  s.movers[0].loop = true;
  s.simulation.timeout = 6.0;
  s.seed = 7;
  const SimulationResult a = simulate(s), b = simulate(s);
  const Eigen::Index T = a.t.size();
  ASSERT_EQ(a.movers.rows(), T);  // one mover: one row per recorded step
  EXPECT_EQ(a.movers, b.movers);
  EXPECT_EQ(a.hash(), b.hash());
  // It moved: at 1 m/s over 6 s it travels far from its start.
  double moved = 0.0;
  for (Eigen::Index k = 0; k < T; ++k) moved = std::max(moved, (a.movers.row(k).head<2>() - a.movers.row(0).head<2>()).norm());
  EXPECT_GT(moved, 2.0);
  // ... never faster than 1.3 × its speed (social_force's cap) per control period.
  for (Eigen::Index k = 1; k < T; ++k)
    EXPECT_LE((a.movers.row(k).head<2>() - a.movers.row(k - 1).head<2>()).norm(), 1.3 * 1.0 * (a.t[k] - a.t[k - 1]) + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Models, EachMotionModel, ::testing::Values("waypoints", "constant_velocity", "social_force"));

TEST(Movers, ConstantVelocityTurnsDependOnTheSeed) {
  Scene s = with_person(RowMatrixX2d(0, 2), Vector2d(6.0, 0.0), "constant_velocity", 0.0);
  s.movers[0].turn_interval = 0.5;
  s.movers[0].turn_std = 1.0;
  s.simulation.timeout = 4.0;
  s.seed = 1;
  const SimulationResult a = simulate(s);
  s.seed = 2;
  const SimulationResult b = simulate(s);
  ASSERT_EQ(a.movers.rows(), b.movers.rows());
  EXPECT_GT((a.movers.bottomRows(1) - b.movers.bottomRows(1)).norm(), 0.1);
  // Reflected off the workspace: it never leaves it.
  for (Eigen::Index k = 0; k < a.movers.rows(); ++k) {
    EXPECT_GE(a.movers(k, 0), s.workspace.lower.x());
    EXPECT_LE(a.movers(k, 0), s.workspace.upper.x());
  }
}

TEST(Movers, TheLaserSeesAStandingPerson) {
  Scene s = with_person(points({{{2.5, 0.0}}}), Vector2d(2.5, 0.0), "waypoints", 1e9);  // stands
  s.laser.noise_std = 0.0;
  s.laser.dropout_probability = 0.0;
  Simulator sim(s);
  const LaserScan scan = sim.scan(1);  // robot 2 at x = 0.75 m, looking along +x: beam 180 (angle 0)
  const double expected = 2.5 - 0.25 - 0.75;
  EXPECT_NEAR(scan.ranges[180], expected, 1e-9);
  Scene empty = testing::open_scene();
  empty.laser = s.laser;
  EXPECT_FALSE(Simulator(empty).scan(1).ranges[180] < 5.0);  // nothing there without the mover
}

TEST(Movers, ProtectiveStopTriggersInsideTheFieldAndReleasesOutsideIt) {
  // A person stands on the path 0.95 m ahead of the object's front until t = 12 s, then walks off
  // it. Slowed by the warning field the formation creeps up to the protective field, stops, and
  // goes on once the person has left.
  const double leaves = 12.0;
  Scene s = with_person(points({{{2.2, 3.0}}}), Vector2d(2.2, 0.0), "waypoints", leaves);
  const SimulationResult r = simulate(s);
  const SimulationEvent* stop = first(r, EventKind::protective_stop);
  const SimulationEvent* resume = first(r, EventKind::separation_resumed);
  ASSERT_NE(stop, nullptr);
  ASSERT_NE(resume, nullptr);
  EXPECT_LE(stop->value, s.separation.protective_distance);             // inside the field
  EXPECT_GT(stop->value, s.separation.protective_distance - 0.05);      // ... caught at its edge
  EXPECT_LT(stop->time, leaves);
  EXPECT_GT(resume->time, leaves + s.separation.resume_after - 1e-9);   // not before the person left
  EXPECT_GT(resume->value, s.separation.protective_distance + s.separation.resume_margin);  // outside it
  EXPECT_EQ(count(r, EventKind::mover_hit), 0);
  EXPECT_EQ(r.mover_hits + r.mover_walk_ins, 0);
  EXPECT_GT(r.min_person_distance, 0.2);
  EXPECT_GT(r.time_stopped, leaves - stop->time);
  EXPECT_GE(r.gave_way, 1);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_NEAR(r.time_to_goal, first(r, EventKind::goal_reached)->time, 0.0);
  // While stopped the object stands still (after braking).
  for (Eigen::Index k = 1; k < r.t.size(); ++k)
    if (r.t[k] > stop->time + 1.0 && r.t[k] < resume->time) {
      EXPECT_LT((r.object_true.row(k).head<2>() - r.object_true.row(k - 1).head<2>()).norm(), 1e-3);
    }
}

TEST(Movers, ContactsAreAttributed) {
  // Without the monitoring the formation drives into a standing person: the robots' doing.
  Scene hit = with_person(points({{{2.2, 0.0}}}), Vector2d(2.2, 0.0), "waypoints", 1e9);
  hit.separation.enabled = false;
  const SimulationResult a = simulate(hit);
  EXPECT_GE(a.mover_hits, 1);
  EXPECT_EQ(a.mover_walk_ins, 0);
  EXPECT_LE(a.min_person_distance, 0.0);
  // A person who walks into the side of the object of a formation that is stopped
  // (the monitoring holds it): the person's doing.
  Scene walk = with_person(points({{{0.0, -3.0}}}), Vector2d(0.0, 2.0), "waypoints", 0.5);
  walk.movers[0].speed = 0.8;
  const SimulationResult b = simulate(walk);
  EXPECT_EQ(b.mover_hits, 0);
  EXPECT_GE(b.mover_walk_ins, 1);
  ASSERT_NE(first(b, EventKind::mover_walk_in), nullptr);
  EXPECT_LE(first(b, EventKind::mover_walk_in)->value, 0.02);
}

TEST(Movers, BadMoversAreNamed) {
  Scene s = testing::open_scene();
  MoverSpec m;
  m.model = "teleport";
  m.start = Vector2d(5.0, 0.0);
  m.waypoints = points({{{5.0, 1.0}}});
  s.movers.push_back(m);
  try {
    s.validate();
    FAIL() << "accepted an unknown model";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("obstacles.movers[0].model"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("social_force"), std::string::npos) << e.what();
  }
  s.movers[0].model = "waypoints";
  s.movers[0].waypoints = RowMatrixX2d(0, 2);
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.movers[0].waypoints = points({{{5.0, 1.0}}});
  s.movers[0].speed = std::nan("");
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.movers[0].speed = 1.0;
  s.separation.warning_distance = 0.2;  // inside the protective field
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace hyperspring

namespace hyperspring {
namespace {

const char* kMoverFile = R"(format: hyperspring-scenario/1
name: movers
workspace: {lower: [-2, -3], upper: [8, 3]}
obstacles:
  boxes: [{center: [4, 2.5], size: [1, 0.5]}]
  movers:
    - {kind: person, model: social_force, start: [5, -2], waypoints: [[5, 2]], speed: 1.2}
    - {kind: forklift, model: waypoints, start: [6, 0], heading: 90deg, length: 2, width: 0.8, waypoints: [[6, 1]]}
separation: {warning_distance: 2.0, protective_distance: 0.4}
start: [0, 0, 0]
goal: [5, 0, 0]
)";

TEST(MoverFiles, AreReadIntoTheTruthOnly) {
  const Scene s = io::parse_scenario(kMoverFile).build_scene("none");
  ASSERT_EQ(s.movers.size(), 2u);
  EXPECT_EQ(s.movers[0].model, "social_force");
  EXPECT_EQ(s.movers[1].kind, MoverKind::forklift);
  EXPECT_NEAR(s.movers[1].heading, kPi / 2, 1e-12);
  EXPECT_EQ(s.movers[1].waypoints.rows(), 1);
  EXPECT_DOUBLE_EQ(s.separation.protective_distance, 0.4);
  EXPECT_EQ(s.prior_map.boxes.size(), 1u);  // movers are never on the prior map
  EXPECT_EQ(s.obstacles.boxes.size(), 1u);
}

TEST(MoverFiles, BadEntriesAreNamedByKeyPath) {
  const auto message = [](const std::string& text) {
    try {
      io::parse_scenario(text);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::string bad = kMoverFile;
  bad.replace(bad.find("speed: 1.2"), 10, "sped: 1.2");
  EXPECT_NE(message(bad).find("obstacles.movers[0]"), std::string::npos) << message(bad);
  bad = kMoverFile;
  bad.replace(bad.find("model: waypoints"), 16, "model: jump");
  EXPECT_NE(message(bad).find("obstacles.movers[1].model"), std::string::npos) << message(bad);
  bad = kMoverFile;
  bad.replace(bad.find("start: [6, 0]"), 13, "start: [4, 2.5]");  // inside the box
  EXPECT_NE(message(bad).find("obstacles.movers[1].start"), std::string::npos) << message(bad);
  bad = std::string(kMoverFile) + "prior_map:\n  added:\n    movers: []\n";
  EXPECT_NE(message(bad).find("prior_map.added"), std::string::npos) << message(bad);
}

}  // namespace
}  // namespace hyperspring
