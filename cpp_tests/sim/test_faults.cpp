// Fault injection in the closed loop (faults.hpp, docs/reliability.md): each fault
// runs to a safe end (no collision where stopping is possible, the object not dropped) and
// the result names the fault and the reaction. A run without the monitor shows what the
// monitor prevents, so each test could fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "hyperspring/io/scenario.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "sim/sim_test_scenes.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;
using hs::FaultKind;
using hs::FaultSpec;

namespace {

bool logged(const hs::SimulationResult& r, const std::string& what, const std::string& fragment) {
  return std::any_of(r.safety_log.begin(), r.safety_log.end(), [&](const hs::SafetyRecord& e) {
    return e.what == what && (e.fault.find(fragment) != std::string::npos || e.detail.find(fragment) != std::string::npos);
  });
}

bool has_event(const hs::SimulationResult& r, hs::EventKind kind) {
  return std::any_of(r.events.begin(), r.events.end(), [&](const hs::SimulationEvent& e) { return e.kind == kind; });
}

std::string log_text(const hs::SimulationResult& r) {
  std::string s;
  for (const hs::SafetyRecord& e : r.safety_log) s += std::to_string(e.time) + " " + e.what + ": " + e.detail + "\n";
  s += "goal " + std::to_string(r.reached_goal) + " aborted " + std::to_string(r.aborted) + " dropped " +
       std::to_string(r.dropped) + " collided " + std::to_string(r.collided) + " time " + std::to_string(r.time) +
       " min_clearance " + std::to_string(r.min_clearance) + "\n";
  return s;
}

hs::Scene with_fault(const FaultSpec& f, hs::SafetyMode mode = hs::SafetyMode::automatic) {
  hs::Scene s = hs::testing::open_scene();
  s.faults = {f};
  s.safety.mode = mode;
  return s;
}

FaultSpec fault(FaultKind kind, double start, double duration = 1e300, int robot = -1) {
  FaultSpec f;
  f.kind = kind;
  f.start = start;
  f.duration = duration;
  f.robot = robot;
  return f;
}

// Ended safely: not dropped, no collision, and a definite outcome (goal or a named abort).
void expect_safe_end(const hs::SimulationResult& r) {
  EXPECT_FALSE(r.dropped) << log_text(r);
  EXPECT_FALSE(r.collided) << log_text(r);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_TRUE(r.reached_goal || r.aborted) << log_text(r);
  EXPECT_FALSE(r.timed_out) << log_text(r);
}

}  // namespace

TEST(Faults, MonitorOnWithoutFaultsRaisesNoAlarmInTheOpen) {
  hs::Scene s = hs::testing::open_scene();
  s.safety.mode = hs::SafetyMode::on;
  const hs::SimulationResult r = hs::simulate(s);
  EXPECT_TRUE(r.reached_goal) << log_text(r);
  EXPECT_TRUE(r.safety_log.empty()) << log_text(r);
  // Same trajectory as without the monitor: it only watches.
  EXPECT_EQ(r.hash(), hs::simulate(hs::testing::open_scene()).hash());
}

TEST(Faults, ObstacleAppearingAheadStopsTheRobotsBeforeContact) {
  FaultSpec f = fault(FaultKind::obstacle_appears, 2.0);
  f.distance = 0.5;
  const hs::SimulationResult r = hs::simulate(with_fault(f));
  expect_safe_end(r);
  EXPECT_TRUE(logged(r, "fault_start", "obstacle_appears")) << log_text(r);
  EXPECT_TRUE(logged(r, "emergency_stop", "sensed return")) << log_text(r);
  EXPECT_TRUE(has_event(r, hs::EventKind::emergency_stop));
  // Without the monitor the object drives into it.
  const hs::SimulationResult off = hs::simulate(with_fault(f, hs::SafetyMode::off));
  EXPECT_TRUE(off.object_collided) << log_text(off);
}

TEST(Faults, ObstacleAppearingIsStillSeenWithMostBeamsDropped) {
  FaultSpec f = fault(FaultKind::obstacle_appears, 2.0);
  f.distance = 0.5;
  FaultSpec d = fault(FaultKind::laser_dropout, 0.0);
  d.fraction = 0.9;
  hs::Scene s = with_fault(f);
  s.faults.push_back(d);
  const hs::SimulationResult r = hs::simulate(s);
  expect_safe_end(r);
  EXPECT_TRUE(logged(r, "fault_start", "laser_dropout")) << log_text(r);
  EXPECT_TRUE(logged(r, "emergency_stop", "sensed return")) << log_text(r);
}

TEST(Faults, LaserBlackoutHoldsUntilTheLaserIsBack) {
  const hs::SimulationResult r = hs::simulate(with_fault(fault(FaultKind::laser_blackout, 2.0, 2.0)));
  expect_safe_end(r);
  EXPECT_TRUE(r.reached_goal) << log_text(r);
  EXPECT_TRUE(logged(r, "emergency_stop", "laser blind")) << log_text(r);
  EXPECT_TRUE(logged(r, "fault_end", "laser_blackout")) << log_text(r);
  EXPECT_TRUE(logged(r, "resumed", "")) << log_text(r);
  // The hold made the run longer than the fault-free one.
  EXPECT_GT(r.time, hs::simulate(hs::testing::open_scene()).time + 1.0);
}

TEST(Faults, WheelStallIsHeldWithoutDroppingTheObject) {
  const FaultSpec f = fault(FaultKind::wheel_stall, 2.0, 2.0, 1);
  const hs::SimulationResult r = hs::simulate(with_fault(f));
  expect_safe_end(r);
  EXPECT_TRUE(logged(r, "fault_start", "wheel_stall")) << log_text(r);
  EXPECT_TRUE(logged(r, "emergency_stop", "load on the object")) << log_text(r);
  const hs::SimulationResult off = hs::simulate(with_fault(f, hs::SafetyMode::off));
  EXPECT_TRUE(off.dropped) << "without the monitor the stall should drop the object\n" << log_text(off);
}

TEST(Faults, WheelAtHalfSpeedEndsSafely) {
  FaultSpec f = fault(FaultKind::wheel_slowdown, 1.0, 1e300, 0);
  f.fraction = 0.5;
  const hs::SimulationResult r = hs::simulate(with_fault(f));
  expect_safe_end(r);
  EXPECT_TRUE(logged(r, "fault_start", "wheel_slowdown")) << log_text(r);
  EXPECT_TRUE(logged(r, "emergency_stop", "")) << log_text(r);
}

TEST(Faults, LocalizationJumpAbortsWithTheObjectHeld) {
  FaultSpec f = fault(FaultKind::localization_jump, 2.0, 1e300, 0);
  f.offset = hs::Pose2(0.5, 0.3, 0.0);
  const hs::SimulationResult r = hs::simulate(with_fault(f));
  expect_safe_end(r);
  EXPECT_TRUE(r.aborted) << log_text(r);
  EXPECT_TRUE(has_event(r, hs::EventKind::aborted));
  EXPECT_TRUE(logged(r, "aborted", "localization jump")) << log_text(r);
  EXPECT_LT(r.time, 3.0);
}

TEST(Faults, ValidationNamesTheKeyPath) {
  hs::Scene s = hs::testing::open_scene();
  FaultSpec f = fault(FaultKind::laser_dropout, 1.0, 1.0);
  f.fraction = 1.5;
  s.faults = {fault(FaultKind::laser_blackout, 0.0, 1.0), f};
  EXPECT_INVALID(s.validate(), "faults[1].fraction must be in (0, 1], got 1.5");
  s.faults = {fault(FaultKind::laser_blackout, -1.0, 1.0)};
  EXPECT_INVALID(s.validate(), "faults[0].start must be a finite time >= 0 s");
  s.faults = {fault(FaultKind::laser_blackout, 100.0, 1.0)};
  EXPECT_INVALID(s.validate(), "faults[0].start must be <= simulation.timeout");
  s.faults = {};
  s.safety.abort_after = 0.0;
  EXPECT_INVALID(s.validate(), "safety.abort_after must be in (0, 1e6]");
}

TEST(Faults, ScenarioFileFaultsAreParsedAndChecked) {
  const std::string dir = HYPERSPRING_SCENARIO_DIR;
  std::ifstream in(dir + "/paper.yaml");
  const std::string base((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string faults =
      "faults:\n"
      "  - {kind: laser_blackout, robot: 1, start: 5, duration: 3}\n"
      "  - {kind: laser_dropout, start: 2, fraction: 0.8}\n"
      "  - {kind: wheel_slowdown, robot: 2, start: 4, duration: 2}\n"
      "  - {kind: localization_jump, robot: both, start: 6, offset: [0.5, 0, 10deg]}\n"
      "  - {kind: obstacle_appears, start: 3, distance: 0.6, radius: 0.2}\n"
      "safety: {margin: 0.2, abort_after: 5}\n";
  const hs::io::Scenario sc = hs::io::parse_scenario(base + faults, "faults.yaml", dir);
  ASSERT_EQ(sc.scene.faults.size(), 5u);
  EXPECT_EQ(sc.scene.faults[0].kind, FaultKind::laser_blackout);
  EXPECT_EQ(sc.scene.faults[0].robot, 0);
  EXPECT_EQ(sc.scene.faults[1].robot, -1);
  EXPECT_DOUBLE_EQ(sc.scene.faults[1].fraction, 0.8);
  EXPECT_DOUBLE_EQ(sc.scene.faults[2].fraction, 0.5);
  EXPECT_EQ(sc.scene.faults[2].robot, 1);
  EXPECT_NEAR(sc.scene.faults[3].offset.z(), hs::kPi / 18.0, 1e-15);
  EXPECT_DOUBLE_EQ(sc.scene.faults[4].radius, 0.2);
  EXPECT_DOUBLE_EQ(sc.scene.safety.margin, 0.2);
  EXPECT_DOUBLE_EQ(sc.scene.safety.abort_after, 5.0);
  EXPECT_THROW_MESSAGE(hs::io::parse_scenario(base + "faults:\n  - {kind: laser_blackout, start: 1, fraction: 0.5}\n",
                                              "f.yaml", dir),
                       hs::io::ScenarioError, "f.yaml: faults[0].fraction: unknown key");
  EXPECT_THROW_MESSAGE(hs::io::parse_scenario(base + "faults:\n  - {kind: meteor, start: 1}\n", "f.yaml", dir),
                       hs::io::ScenarioError, "f.yaml: faults[0].kind: expected one of laser_blackout");
  EXPECT_THROW_MESSAGE(hs::io::parse_scenario(base + "faults:\n  - {kind: wheel_stall, start: 1, robot: 3}\n",
                                              "f.yaml", dir),
                       hs::io::ScenarioError, "f.yaml: faults[0].robot: expected 1, 2 or both, got 3");
  EXPECT_THROW_MESSAGE(hs::io::parse_scenario(base + "faults:\n  - {kind: laser_dropout, start: 1, fraction: 2}\n",
                                              "f.yaml", dir),
                       hs::io::ScenarioError, "f.yaml: faults[0].fraction must be in (0, 1]");
}
