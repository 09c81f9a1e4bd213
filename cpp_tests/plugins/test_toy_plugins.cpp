// The exercise table of docs/architecture.md, C++ rows: a toy obstacle model and a toy robot
// model registered from the test tree (plugins/toy_*.cpp, one registration line each) are
// listed by their registries, selected by name from a scenario string, and used by a run.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

#include "hyperspring/io/scenario.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "method/model_registry.hpp"
#include "plugins/toys.hpp"
#include "sim/robot_model.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;
namespace io = hyperspring::io;

namespace {

const std::string kDir = HYPERSPRING_SCENARIO_DIR;

// The paper scenario with `from` replaced by `to` (which must occur).
std::string paper_with(const std::string& from, const std::string& to) {
  std::ifstream in(kDir + "/paper.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

TEST(PluginObstacleModel, IsRegisteredAfterTheBuiltInsAndNotTwice) {
  const std::vector<std::string> names = hs::obstacle_model_names();
  ASSERT_TRUE(listed(names, "toy_shift"));
  EXPECT_EQ(names.front(), "hyperelliptic");
  const hd::ModelEntry& e = hd::find_model("toy_shift");
  EXPECT_FALSE(e.id.has_value());
  EXPECT_EQ(e.parameters, std::vector<std::string>{"gain"});
  EXPECT_INVALID(hd::register_obstacle_model(e), "'toy_shift' is already registered");
}

TEST(PluginObstacleModel, IsSelectedByNameFromAScenarioAndRuns) {
  const io::Scenario sc = io::parse_scenario(
      paper_with("optimizer: {k: 3.0,", "optimizer: {model_name: toy_shift, k: 3.0,"), "toy.yaml", kDir);
  const hs::Scene scene = sc.build_scene(true);
  EXPECT_EQ(hs::selected_model_name(scene.optimizer), "toy_shift");
  hs::OptimizerSettings s = scene.optimizer;
  s.model_parameters["gain"] = 0.02;
  hs::RowMatrixX2d P(3, 2);
  P << 0.0, 0.0, 1.0, 0.0, 2.0, 0.0;
  hs::RowMatrixX2d obstacles(1, 2);
  obstacles << 10.0, 10.0;
  const long before = toys::toy_obstacle_pushes;
  const hs::OptimizerResult r =
      hs::SpringPathOptimizer(hs::HyperellipticPotential(2.0, 0.5, 1.5), s).optimize(P, hs::VectorXd::Zero(3), obstacles);
  EXPECT_GT(toys::toy_obstacle_pushes, before);
  EXPECT_GT(r.P(1, 1), 0.0);  // pushed along +y, the direction no built-in would take here
  // A misspelt name is an error that lists the plug-in with the built-ins.
  EXPECT_THROW_MESSAGE(io::parse_scenario(paper_with("optimizer: {k: 3.0,", "optimizer: {model_name: toy_shfit, k: 3.0,"),
                                          "toy.yaml", kDir),
                       io::ScenarioError, "toy_shift");
}

TEST(PluginRobotModel, IsSelectedByNameFromAScenarioAndDrivesTheRun) {
  ASSERT_TRUE(listed(hd::robot_model_names(), "toy_omni"));
  const io::Scenario sc = io::parse_scenario(
      paper_with("max_acceleration: 1.0}", "max_acceleration: 1.0, drive: toy_omni}"), "toy.yaml", kDir);
  hs::Scene scene = sc.build_scene(true);
  EXPECT_EQ(scene.robot.drive, "toy_omni");
  scene.simulation.timeout = 0.5;
  const long before = toys::toy_robot_steps;
  const hs::SimulationResult r = hs::simulate(scene);
  EXPECT_GT(toys::toy_robot_steps - before, 10);
  EXPECT_GT(r.time, 0.0);
  EXPECT_THROW_MESSAGE(io::parse_scenario(paper_with("max_acceleration: 1.0}", "max_acceleration: 1.0, drive: toy_omin}"),
                                          "toy.yaml", kDir),
                       io::ScenarioError, "toy_omni");
}
