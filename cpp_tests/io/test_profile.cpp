// Coefficient profiles: the loader's checks name the file, the key path and
// what was expected; a scenario's method.profile applies the coefficients (and refuses a
// key given twice or another default method); with_profile is the CLI's --profile.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hyperspring/io/profile.hpp"
#include "hyperspring/io/scenario.hpp"

namespace io = hyperspring::io;
namespace fs = std::filesystem;

namespace {

const char* kProfile = R"(format: hyperspring-profile/1
name: t
method: hyperelliptic
coefficients:
  potential: {n: 6, B: 0.03, d_max: 0.8, d_min: 1.4, normalization: sum}
  optimizer: {k: 2.5, iterations: 40}
tuned_on: {family: doorway, mode: optimize, seed: 3, train: {first: 0, count: 10}, test: {first: 1000000, count: 5}}
success:
  train: {n: 10, successes: 9, rate: 0.9, ci95: [0.6, 0.98]}
  test: {n: 5, successes: 4, rate: 0.8, ci95: [0.38, 0.96]}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

void expect_error(const std::string& text, const std::string& message) {
  try {
    io::parse_profile(text, "p.yaml");
    ADD_FAILURE() << "no error; expected: " << message;
  } catch (const io::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  (std::string("hyperspring_profile_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
};

std::string scenario_with(const std::string& method) {
  return std::string("format: hyperspring-scenario/1\nname: s\nobstacles: {boxes: [{center: [3, 2], size: [0.5, 0.5]}]}\n"
                     "start: [0, 0]\ngoal: [5, 0]\n") + method;
}

}  // namespace

TEST(Profile, ReadsCoefficientsAndRecords) {
  const io::CoefficientProfile p = io::parse_profile(kProfile, "p.yaml");
  EXPECT_EQ(p.method, "hyperelliptic");
  EXPECT_DOUBLE_EQ(p.potential.n, 6.0);
  EXPECT_DOUBLE_EQ(p.potential.d_min, 1.4);
  EXPECT_EQ(p.potential.normalization, hyperspring::Normalization::sum);
  EXPECT_EQ(p.optimizer.iterations, 40);
  EXPECT_EQ(p.keys.size(), 7u);
  EXPECT_EQ(p.tuned_on.test_first, 1000000);
  EXPECT_EQ(p.success.at("test").successes, 4);
}

TEST(Profile, ErrorsNameTheFileTheKeyAndWhatWasExpected) {
  expect_error(replaced(kProfile, "n: 6", "n: ten"), "p.yaml: coefficients.potential.n: expected a number, got 'ten'");
  expect_error(replaced(kProfile, "d_min: 1.4", "d_min: 0.5"),
               "p.yaml: coefficients.potential.d_max must be <= d_min (d_max is the inner saturation bound, d_min the "
               "outer cut-off), got d_max = 0.8, d_min = 0.5");
  expect_error(replaced(kProfile, "iterations: 40", "iterations: 0"),
               "p.yaml: coefficients.optimizer.iterations must be in [1, 100000], got 0");
  expect_error(replaced(kProfile, "potential:", "baseline:"),
               "p.yaml: coefficients.baseline: is not a coefficient of method hyperelliptic");
  expect_error(replaced(kProfile, "successes: 4", "successes: 6"),
               "p.yaml: success.test.successes: expected an integer <= n (5), got 6");
  expect_error(replaced(kProfile, "first: 1000000", "first: 5"), "p.yaml: tuned_on.test: the test scenes overlap the training scenes");
  expect_error(replaced(kProfile, "format: hyperspring-profile/1", "format: x"),
               "p.yaml: format: expected 'hyperspring-profile/1', got 'x'");
  expect_error(replaced(kProfile, "method: hyperelliptic", "methd: hyperelliptic"),
               "p.yaml: methd: unknown key (did you mean 'method'?); allowed keys: format, name, description, method, "
               "coefficients, tuned_on, success");
}

TEST(Profile, ScenarioMethodProfileAppliesItsCoefficients) {
  TempDir d;
  d.write("t.yaml", kProfile);
  const io::Scenario sc = io::load_scenario(d.write("s.yaml", scenario_with("method: {profile: t.yaml}\n")));
  EXPECT_DOUBLE_EQ(sc.scene.potential.B, 0.03);
  EXPECT_DOUBLE_EQ(sc.scene.optimizer.k, 2.5);
  EXPECT_EQ(sc.method, "hyperelliptic");
  EXPECT_EQ(fs::path(sc.profile_file).filename(), "t.yaml");
  const hyperspring::Scene scene = sc.build_scene("hyperelliptic");
  EXPECT_EQ(scene.optimizer.iterations, 40);
  EXPECT_DOUBLE_EQ(scene.potential_params().n, 6.0);
}

TEST(Profile, ScenarioRefusesAKeyGivenTwiceAndAnotherMethod) {
  TempDir d;
  d.write("t.yaml", kProfile);
  try {
    io::load_scenario(d.write("a.yaml", scenario_with("method: {profile: t.yaml, optimizer: {k: 1}}\n")));
    ADD_FAILURE() << "no error";
  } catch (const io::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "a.yaml: method.optimizer.k: is also set by the profile t.yaml; give it in one place");
  }
  try {
    io::load_scenario(d.write("b.yaml", scenario_with("method: {default: baseline, profile: t.yaml}\n")));
    ADD_FAILURE() << "no error";
  } catch (const io::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "b.yaml: method.default: is baseline but the profile t.yaml is for hyperelliptic");
  }
  try {
    io::load_scenario(d.write("c.yaml", scenario_with("method: {profile: nowhere.yaml}\n")));
    ADD_FAILURE() << "no error";
  } catch (const io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml: method.profile: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nowhere.yaml: profile file does not exist"), std::string::npos) << e.what();
  }
}

TEST(Profile, WithProfileReplacesTheScenariosCoefficients) {
  const io::Scenario base = io::parse_scenario(scenario_with("method: {default: baseline, optimizer: {k: 7}}\n"));
  const io::Scenario sc = io::with_profile(base, io::parse_profile(kProfile, "p.yaml"));
  EXPECT_EQ(sc.method, "hyperelliptic");
  EXPECT_DOUBLE_EQ(sc.scene.optimizer.k, 2.5);
  EXPECT_DOUBLE_EQ(sc.quick.optimizer.k, 2.5);
  EXPECT_DOUBLE_EQ(base.scene.optimizer.k, 7.0);
}
