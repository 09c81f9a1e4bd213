// The `adaptive:` section (AdaptiveSettings) of a scenario file's `method:` and of
// a profile's `coefficients:`: every key by its C++ name, robot_radius from robots.radius,
// unknown keys, wrong types and out-of-range values named by their key paths; a profile's
// adaptive keys applied to a scenario; and the one method table the loaders' lists come from.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "hyperspring/io/profile.hpp"
#include "hyperspring/io/scenario.hpp"
#include "method/model_registry.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;
namespace io = hyperspring::io;
namespace fs = std::filesystem;

namespace {

std::string scenario(const std::string& method) {
  return "format: hyperspring-scenario/1\nname: s\nobstacles: {boxes: [{center: [3, 2], size: [0.5, 0.5]}]}\n"
         "robots: {radius: 0.15}\nstart: [0, 0]\ngoal: [5, 0]\n" + method;
}

std::string profile(const std::string& method, const std::string& coefficients) {
  return "format: hyperspring-profile/1\nmethod: " + method + "\ncoefficients: " + coefficients +
         "\ntuned_on: {family: doorway, mode: optimize, seed: 3, train: {first: 0, count: 10}, "
         "test: {first: 1000000, count: 5}}\nsuccess:\n  train: {n: 10, successes: 9, rate: 0.9, ci95: [0.6, 0.98]}\n"
         "  test: {n: 5, successes: 4, rate: 0.8, ci95: [0.38, 0.96]}\n";
}

#define EXPECT_SCENARIO_ERROR(stmt, message) EXPECT_THROW_MESSAGE(stmt, io::ScenarioError, message)

}  // namespace

TEST(AdaptiveKeys, ScenarioSectionSetsEveryTypeOfKey) {
  const io::Scenario sc = io::parse_scenario(scenario(
      "method:\n  default: adaptive\n  adaptive: {max_attempts: 7, time_budget: 1.5, B_max: 0.1, lattice: false,"
      " bending_k: 0.5, iterations_max: 150, proximity_weighting: false, rotate_step: 20deg}\n"));
  const hs::AdaptiveSettings& a = sc.scene.optimizer.adaptive;
  EXPECT_EQ(sc.method, "adaptive");
  EXPECT_EQ(a.max_attempts, 7);
  EXPECT_DOUBLE_EQ(a.time_budget, 1.5);
  EXPECT_DOUBLE_EQ(a.B_max, 0.1);
  EXPECT_FALSE(a.lattice);
  EXPECT_FALSE(a.proximity_weighting);
  EXPECT_DOUBLE_EQ(a.bending_k, 0.5);
  EXPECT_EQ(a.iterations_max, 150);
  EXPECT_NEAR(a.rotate_step, 20.0 * hs::kPi / 180.0, 1e-12);  // the angles take degrees strings as poses do
  EXPECT_DOUBLE_EQ(a.robot_radius, 0.15);              // from robots.radius
  EXPECT_DOUBLE_EQ(a.B_min, hs::AdaptiveSettings{}.B_min);  // a key not given keeps the C++ default
  const hs::Scene built = sc.build_scene("adaptive", true);  // the quick settings carry them too
  EXPECT_EQ(built.optimizer.adaptive.max_attempts, 7);
  EXPECT_EQ(built.optimizer.model, hs::ObstacleModel::adaptive);
}

TEST(AdaptiveKeys, ScenarioErrorsNameTheKeyPath) {
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("method: {adaptive: {B_maxx: 0.1}}\n"), "bad.yaml"),
                        "bad.yaml: method.adaptive.B_maxx: unknown key (did you mean 'B_max'?); allowed keys: "
                        "clearance_margin, check_tolerance");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("method: {adaptive: {robot_radius: 0.3}}\n"), "bad.yaml"),
                        "bad.yaml: method.adaptive.robot_radius: unknown key");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("method: {adaptive: {max_attempts: 2.5}}\n"), "bad.yaml"),
                        "bad.yaml: method.adaptive.max_attempts: expected an integer, got 2.5");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("method: {adaptive: {lattice: 3}}\n"), "bad.yaml"),
                        "bad.yaml: method.adaptive.lattice: expected true or false, got 3");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("method: {adaptive: {proximity_power: 9}}\n"), "bad.yaml"),
                        "bad.yaml: method.adaptive.proximity_power must be in [0, 8], got 9");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("method: {adaptive: {max_attempts: 0}}\n"), "bad.yaml"),
                        "bad.yaml: method.adaptive.max_attempts must be >= 1, got 0");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("method: {adaptive: {B_max: 0.01}}\n"), "bad.yaml"),
                        "bad.yaml: method.adaptive.B_max must be finite and >= B_min, got 0.01");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("method: {adaptive: [1]}\n"), "bad.yaml"),
                        "bad.yaml: method.adaptive: expected a mapping");
}

TEST(AdaptiveKeys, ProfileSectionRoundTripsIntoAScenario) {
  const io::CoefficientProfile p = io::parse_profile(
      profile("adaptive", "{potential: {B: 0.03}, adaptive: {B_max: 0.12, iterations_max: 90, bending: false}}"),
      "a.yaml");
  EXPECT_EQ(p.keys, (std::vector<std::string>{"potential.B", "adaptive.B_max", "adaptive.iterations_max",
                                              "adaptive.bending"}));
  const io::Scenario base = io::parse_scenario(scenario("method: {adaptive: {B_max: 0.05, shift_step: 0.4}}\n"));
  const io::Scenario sc = io::with_profile(base, p);
  for (const hs::AdaptiveSettings& a : {sc.scene.optimizer.adaptive, sc.quick.optimizer.adaptive}) {
    EXPECT_DOUBLE_EQ(a.B_max, 0.12);
    EXPECT_EQ(a.iterations_max, 90);
    EXPECT_FALSE(a.bending);
    EXPECT_DOUBLE_EQ(a.shift_step, 0.4);     // the scenario's own key the profile does not set
    EXPECT_DOUBLE_EQ(a.robot_radius, 0.15);  // never from a profile
  }
  EXPECT_EQ(sc.method, "adaptive");
  EXPECT_DOUBLE_EQ(sc.build_scene("adaptive").optimizer.adaptive.B_max, 0.12);
}

TEST(AdaptiveKeys, ProfileErrorsNameTheKeyPath) {
  EXPECT_SCENARIO_ERROR(io::parse_profile(profile("hyperelliptic", "{adaptive: {B_max: 0.1}}"), "p.yaml"),
                        "p.yaml: coefficients.adaptive: is not a coefficient of method hyperelliptic");
  EXPECT_SCENARIO_ERROR(io::parse_profile(profile("adaptive", "{adaptive: {bend: true}}"), "p.yaml"),
                        "p.yaml: coefficients.adaptive.bend: unknown key (did you mean 'bending'?)");
  EXPECT_SCENARIO_ERROR(io::parse_profile(profile("adaptive", "{adaptive: {bending_k: 11}}"), "p.yaml"),
                        "p.yaml: coefficients.adaptive.bending_k must be in [0, 10], got 11");
  EXPECT_SCENARIO_ERROR(io::parse_profile(profile("adaptive", "{adaptive: {time_budget: fast}}"), "p.yaml"),
                        "p.yaml: coefficients.adaptive.time_budget: expected a number, got 'fast'");
}

TEST(AdaptiveKeys, ScenarioMethodProfileSetsAdaptiveKeysOnce) {
  const fs::path dir = fs::temp_directory_path() / "hyperspring_adaptive_keys_profile";
  fs::create_directories(dir);
  std::ofstream(dir / "p.yaml", std::ios::binary) << profile("adaptive", "{adaptive: {B_max: 0.1, lattice: false}}");
  const io::Scenario sc =
      io::parse_scenario(scenario("method: {profile: p.yaml, adaptive: {shift_step: 0.3}}\n"), "s.yaml", dir.string());
  EXPECT_EQ(sc.method, "adaptive");
  EXPECT_DOUBLE_EQ(sc.scene.optimizer.adaptive.B_max, 0.1);
  EXPECT_FALSE(sc.scene.optimizer.adaptive.lattice);
  EXPECT_DOUBLE_EQ(sc.scene.optimizer.adaptive.shift_step, 0.3);
  EXPECT_SCENARIO_ERROR(
      io::parse_scenario(scenario("method: {profile: p.yaml, adaptive: {B_max: 0.2}}\n"), "s.yaml", dir.string()),
      "s.yaml: method.adaptive.B_max: is also set by the profile p.yaml; give it in one place");
  fs::remove_all(dir);
}

TEST(AdaptiveKeys, ProfilesListFillsTheCandidates) {
  const fs::path dir = fs::temp_directory_path() / "hyperspring_adaptive_keys_candidates";
  fs::create_directories(dir);
  std::ofstream(dir / "h.yaml", std::ios::binary)
      << "name: tight\n" + profile("hyperelliptic", "{potential: {n: 6, B: 0.05, d_max: 0.5, d_min: 0.9}, "
                                                      "optimizer: {k: 2.0, iterations: 60}}");
  std::ofstream(dir / "b.yaml", std::ios::binary) << profile("baseline", "{baseline: {radius: 0.5}}");
  const io::Scenario sc = io::parse_scenario(
      scenario("method: {default: adaptive, adaptive: {profiles: [h.yaml], max_attempts: 9}}\n"), "s.yaml", dir.string());
  const hs::AdaptiveSettings& a = sc.scene.optimizer.adaptive;
  ASSERT_EQ(a.candidates.size(), 1u);
  EXPECT_EQ(a.candidates[0].name, "tight");
  EXPECT_DOUBLE_EQ(a.candidates[0].n, 6.0);
  EXPECT_DOUBLE_EQ(a.candidates[0].B, 0.05);
  EXPECT_DOUBLE_EQ(a.candidates[0].d_max, 0.5);
  EXPECT_DOUBLE_EQ(a.candidates[0].d_min, 0.9);
  EXPECT_DOUBLE_EQ(a.candidates[0].k, 2.0);
  EXPECT_EQ(a.candidates[0].iterations, 60);
  EXPECT_EQ(a.max_attempts, 9);
  EXPECT_SCENARIO_ERROR(
      io::parse_scenario(scenario("method: {default: adaptive, adaptive: {profiles: [b.yaml]}}\n"), "s.yaml", dir.string()),
      "s.yaml: method.adaptive.profiles[0]: b.yaml is a baseline profile; adaptive.profiles takes hyperelliptic profiles");
  EXPECT_SCENARIO_ERROR(
      io::parse_scenario(scenario("method: {default: adaptive, adaptive: {profiles: [nope.yaml]}}\n"), "s.yaml", dir.string()),
      "s.yaml: method.adaptive.profiles[0]: ");
  EXPECT_SCENARIO_ERROR(
      io::parse_scenario(scenario("method: {default: adaptive, adaptive: {profiles: h.yaml}}\n"), "s.yaml", dir.string()),
      "s.yaml: method.adaptive.profiles: expected a list of profile files");
  // Not in a profile's own adaptive section (a profile does not name other profiles).
  EXPECT_SCENARIO_ERROR(io::parse_profile(profile("adaptive", "{adaptive: {profiles: [h.yaml]}}"), "p.yaml"),
                        "p.yaml: coefficients.adaptive.profiles: unknown key");
  fs::remove_all(dir);
}

TEST(AdaptiveKeys, MethodNamesComeFromOneTable) {
  const std::vector<std::string> names = io::method_names();
  ASSERT_EQ(names.size(), io::method_table().size());
  for (const io::MethodInfo& m : io::method_table()) {
    EXPECT_EQ(io::method_info(m.name).model, m.model);
    EXPECT_NO_THROW(hyperspring::detail::find_model(m.model)) << m.name;  // every method's model is registered
  }
  EXPECT_SCENARIO_ERROR(io::method_info("adaptiv"), "method: expected one of hyperelliptic, baseline, none, adaptive, "
                                                    "se2_replan");
  EXPECT_SCENARIO_ERROR(io::method_info("adaptiv"), "got 'adaptiv'");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(scenario("method: {default: adaptiv}\n"), "bad.yaml"),
                        "bad.yaml: method.default: expected one of hyperelliptic, baseline, none, adaptive, se2_replan");
}
