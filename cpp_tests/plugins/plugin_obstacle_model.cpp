// The toy obstacle model (toy_obstacle_model.cpp), registered in this binary only, selected by
// name from a scenario string and run by the optimiser.
#include <gtest/gtest.h>

#include "hyperspring/method/spring_path_optimizer.hpp"
#include "plugin_scenario.hpp"
#include "toys.hpp"

namespace hs = hyperspring;
namespace io = hyperspring::io;
using plugin_test::scenario;

TEST(PluginObstacleModel, IsAScenarioMethodWithItsOwnDeclaredParameters) {
  const std::vector<std::string> names = io::method_names();
  EXPECT_EQ(names.back(), "toy_push");
  const io::Scenario sc = io::parse_scenario(scenario("method: {default: toy_push, toy_push: {gain: 0.05}}\n"));
  EXPECT_EQ(sc.method, io::Method("toy_push"));
  const hs::Scene scene = sc.build_scene(sc.method);
  EXPECT_EQ(scene.optimizer.model.name(), "toy_push");
  EXPECT_EQ(scene.optimizer.model_parameters.at("gain"), 0.05);
  // Another method of the same file does not carry the plug-in's coefficients.
  EXPECT_TRUE(sc.build_scene(io::Method::hyperelliptic).optimizer.model_parameters.empty());
  // Not given: the declared default.
  const io::Scenario dflt = io::parse_scenario(scenario("method: toy_push\n"));
  EXPECT_EQ(dflt.scene.optimizer.model_parameters.at("gain"), 0.01);
}

TEST(PluginObstacleModel, RunsThroughTheOptimiserAndChecksItsRange) {
  hs::OptimizerSettings s;
  s.model = "toy_push";
  s.model_parameters["gain"] = 0.05;
  hs::RowMatrixX2d P(3, 2), obs(1, 2);
  P << 0, 0, 1, 0, 2, 0;
  obs << 1.0, -0.5;
  const hs::OptimizerResult r =
      hs::SpringPathOptimizer(hs::HyperellipticPotential(2.0, 0.5, 1.5), s).optimize(P, hs::VectorXd::Zero(3), obs);
  EXPECT_GT(r.P(1, 1), 0.0);  // pushed along +y
  EXPECT_EQ(r.active_points, 1);
  s.model_parameters["gain"] = 0.5;
  EXPECT_INVALID(hs::validate(s), "model_parameters['gain'] must be in [0, 0.1], got 0.5");
  s.model_parameters = {{"gian", 0.05}};
  EXPECT_INVALID(hs::validate(s), "model_parameters: 'gian' is not a parameter of model toy_push (it takes gain)");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("method: {default: toy_push, toy_push: {gain: 0.5}}\n"), "t.yaml"),
                        "t.yaml: method.toy_push.gain");
  EXPECT_INVALID(hs::obstacle_model_from_name("toy_push"), "a plug-in without an ObstacleModel value");
}
