// The exercise table of docs/architecture.md, C++ rows: a toy obstacle model, robot model and
// localiser registered from the test tree (plugins/toy_*.cpp, one registration line each) are
// listed by their registries, selected by name from a scenario string, and used by a run.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

#include "hyperspring/io/scenario.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"
#include "hyperspring/planning/se2_planner.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "method/model_registry.hpp"
#include "plugins/toys.hpp"
#include "planning/se2_fields.hpp"
#include "sim/localizer.hpp"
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

TEST(PluginObstacleModel, IsAMethodSelectedByNameFromAScenarioAndRuns) {
  const io::Scenario sc =
      io::parse_scenario(paper_with("default: hyperelliptic", "default: toy_shift"), "toy.yaml", kDir);
  EXPECT_EQ(sc.method, "toy_shift");
  ASSERT_TRUE(listed(io::method_names(), "toy_shift"));
  EXPECT_EQ(io::method_info("toy_shift").model, "toy_shift");
  const hs::Scene scene = sc.build_scene(sc.method, true);
  EXPECT_EQ(hs::selected_model_name(scene.optimizer), "toy_shift");
  // The former key of the model's selector, method.optimizer.model_name, still selects it.
  const io::Scenario old = io::parse_scenario(
      paper_with("optimizer: {k: 3.0,", "optimizer: {model_name: toy_shift, k: 3.0,"), "toy.yaml", kDir);
  EXPECT_EQ(old.method, "toy_shift");
  EXPECT_EQ(old.build_scene(old.method, true).optimizer.model, scene.optimizer.model);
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
  EXPECT_THROW_MESSAGE(io::parse_scenario(paper_with("default: hyperelliptic", "default: toy_shfit"), "toy.yaml", kDir),
                       io::ScenarioError, "toy_shift");
  EXPECT_THROW_MESSAGE(io::parse_scenario(paper_with("optimizer: {k: 3.0,", "optimizer: {model_name: toy_shfit, k: 3.0,"),
                                          "toy.yaml", kDir),
                       io::ScenarioError, "method.optimizer.model_name: expected one of");
}

TEST(PluginRobotModel, IsSelectedByNameFromAScenarioAndDrivesTheRun) {
  ASSERT_TRUE(listed(hd::robot_model_names(), "toy_omni"));
  const io::Scenario sc = io::parse_scenario(
      paper_with("max_acceleration: 1.0}", "max_acceleration: 1.0, drive: toy_omni}"), "toy.yaml", kDir);
  hs::Scene scene = sc.build_scene(sc.method, true);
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

TEST(PluginLocalizer, IsSelectedByNameFromAScenarioAndLocalisesTheRun) {
  const std::vector<std::string>& names = hd::localizer_names();
  ASSERT_TRUE(listed(names, "toy_counting"));
  EXPECT_EQ(names.front(), "map_correction");
  EXPECT_INVALID(hd::register_localizer({"toy_counting", "again", &hd::make_open_loop_localizer}),
                 "'toy_counting' is already registered");
  const std::string drifting = "localization: {drift_xy: 0.03, drift_theta: 0.015, model: toy_counting}";
  const io::Scenario sc =
      io::parse_scenario(paper_with("localization: {drift_xy: 0.0, drift_theta: 0.0}", drifting), "toy.yaml", kDir);
  hs::Scene scene = sc.build_scene(sc.method, true);
  EXPECT_EQ(scene.localization.model, "toy_counting");
  scene.simulation.timeout = 0.5;
  const long before = toys::toy_localizer_advances;
  const hs::SimulationResult r = hs::simulate(scene);
  EXPECT_GE(toys::toy_localizer_advances - before, 5);  // one advance per control period
  EXPECT_EQ(r.localization_model, "toy_counting");
  EXPECT_THROW_MESSAGE(io::parse_scenario(paper_with("localization: {drift_xy: 0.0, drift_theta: 0.0}",
                                                     "localization: {drift_xy: 0.03, model: toy_countign}"),
                                          "toy.yaml", kDir),
                       io::ScenarioError, "toy_counting");
}

#if HYPERSPRING_TEST_OMPL_PLUGIN
TEST(PluginSe2Planner, IsListedSelectedByNameFromAScenarioAndPlans) {
  const std::vector<std::string>& names = hd::se2_planner_names();
  ASSERT_TRUE(listed(names, "toy_rrt"));
  EXPECT_EQ(names.front(), "rrt_connect");
  const std::string path = "  heading_rule: interpolate\n  waypoints: []";
  const io::Scenario sc = io::parse_scenario(
      paper_with(path, "  planner: {type: se2, planner: toy_rrt, iterations: 20000}"), "toy.yaml", kDir);
  ASSERT_TRUE(sc.planner.has_value());
  EXPECT_EQ(sc.planner->se2.planner, "toy_rrt");
  // The selected planner plans: an open square, so that plain RRT finds the goal quickly.
  hs::Se2PlannerSettings s = sc.planner->se2;
  s.lower = hs::Vector2d(-1.0, -1.0);
  s.upper = hs::Vector2d(6.0, 6.0);
  const long before = toys::toy_se2_planners_made;
  const hs::Se2PlanResult r =
      hs::plan_se2(hs::Obstacles{}, hs::Se2System{}, hs::Pose2(1.5, 1.5, 0.0), hs::Pose2(3.5, 3.5, 0.5), s);
  EXPECT_EQ(toys::toy_se2_planners_made - before, 1);
  EXPECT_TRUE(r.solved);
  EXPECT_EQ(r.termination, "solved");
  EXPECT_THROW_MESSAGE(io::parse_scenario(paper_with(path, "  planner: {type: se2, planner: toy_rtr}"), "toy.yaml", kDir),
                       io::ScenarioError, "toy_rrt");
}
#endif
