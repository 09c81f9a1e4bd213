// The toy localiser (toy_localizer.cpp), selected by localization.model from a scenario string.
#include <gtest/gtest.h>

#include "hyperspring/sim/simulator.hpp"
#include "plugin_scenario.hpp"
#include "toys.hpp"

namespace hs = hyperspring;
namespace io = hyperspring::io;
using plugin_test::scenario;

TEST(PluginLocalizer, IsSelectedByLocalizationModelAndRuns) {
  const io::Scenario sc = io::parse_scenario(
      scenario("localization: {model: toy_oracle, drift_xy: 0.05, drift_theta: 0.02}\n"
               "controller: {formation: independent}\nmethod: none\n"));
  const hs::Scene scene = sc.build_scene(sc.method, true);
  EXPECT_EQ(scene.localization.model.name(), "toy_oracle");
  const long before = toy::localizer_builds;
  hs::Simulator sim(scene);
  const hs::SimulationResult r = sim.run();
  EXPECT_EQ(toy::localizer_builds - before, 1);
  EXPECT_EQ(r.localization_model, "toy_oracle");
  EXPECT_EQ(r.max_localization_error, 0.0);  // the oracle believes the truth despite the drift
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("localization: {model: toy_orcale}\n"), "t.yaml"),
                        "t.yaml: localization.model: expected one of open_loop_drift, map_correction, toy_oracle");
}
