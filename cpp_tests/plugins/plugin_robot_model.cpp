// The toy robot model (toy_robot_model.cpp), selected by robots.drive from a scenario string.
#include <gtest/gtest.h>

#include "hyperspring/sim/simulator.hpp"
#include "plugin_scenario.hpp"
#include "toys.hpp"

namespace hs = hyperspring;
namespace io = hyperspring::io;
using plugin_test::scenario;

TEST(PluginRobotModel, IsSelectedByRobotsDriveAndDrivesTheSimulation) {
  const io::Scenario sc = io::parse_scenario(scenario("robots: {radius: 0.15, drive: toy_teleport}\nmethod: none\n"));
  hs::Scene scene = sc.build_scene(sc.method, true);
  EXPECT_EQ(scene.robot.drive, "toy_teleport");
  const long before = toy::robot_applies;
  hs::Simulator sim(scene);
  const hs::SimulationResult r = sim.run();
  EXPECT_GT(toy::robot_applies - before, 10);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("robots: {radius: 0.15, drive: toy_teleprt}\n"), "t.yaml"),
                        "t.yaml: robots.drive: expected one of omni, differential_offset, toy_teleport");
}
