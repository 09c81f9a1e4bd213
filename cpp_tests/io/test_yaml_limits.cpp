// a "billion laughs" alias bomb (1.8 KB, 9^9 nodes when expanded),
// a recursive alias and a flood of aliases are refused by the scenario and map
// readers with a ScenarioError / invalid_argument naming the file and the limit,
// before anything walks the expanded tree. Before the bound the scenario case took
// 49 s and 5.6 GB building the value shown in the error message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hyperspring/io/map_io.hpp"
#include "hyperspring/io/scenario.hpp"
#include "test_utils.hpp"

namespace io = hyperspring::io;

namespace {

// Nine levels of nine aliases each: "l9" expands to 9^9 = 387 420 489 strings.
std::string laughs() {
  std::string s = "l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i <= 9; ++i) {
    const std::string prev = "*l" + std::to_string(i - 1);
    s += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int j = 0; j < 9; ++j) s += (j ? ", " : "") + prev;
    s += "]\n";
  }
  return s;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST(YamlLimits, BillionLaughsIsSmallButRefusedInAScenario) {
  const std::string bomb = laughs() + "start: *l9\n";
  EXPECT_LT(bomb.size(), 2000u);
  EXPECT_THROW_MESSAGE(io::parse_scenario(bomb, "bomb.yaml", "."), io::ScenarioError,
                       "bomb.yaml: YAML document refused at line");
  EXPECT_THROW_MESSAGE(io::parse_scenario(bomb, "bomb.yaml", "."), io::ScenarioError, "expands to more than");
}

TEST(YamlLimits, BillionLaughsRefusedInAMapFile) {
  const std::string path = temp_file("hyperspring_bomb_map.yaml", laughs() + "resolution: *l9\nimage: m.pgm\n");
  EXPECT_THROW_MESSAGE(io::read_map_metadata(path), std::invalid_argument, "expands to more than");
  std::filesystem::remove(path);
}

TEST(YamlLimits, RecursiveAliasRefused) {
  EXPECT_THROW_MESSAGE(io::parse_scenario("start: &a [1, *a]\n", "loop.yaml", "."), io::ScenarioError,
                       "loop.yaml: YAML document refused at line 1: an alias refers to a node that contains it");
}

TEST(YamlLimits, TooManyAliasesRefused) {
  std::string s = "x: &x 1\nlist: [";
  for (int i = 0; i < 10001; ++i) s += (i ? ", " : "") + std::string("*x");
  EXPECT_THROW_MESSAGE(io::parse_scenario(s + "]\n", "many.yaml", "."), io::ScenarioError,
                       "more than 10000 aliases");
}

TEST(YamlLimits, ModestAliasesStillWork) {
  // A few aliases expanding to a small tree are ordinary YAML and reach the reader's own checks.
  EXPECT_THROW_MESSAGE(io::parse_scenario("p: &p [1, 2]\nstart: *p\ngoal: *p\n", "ok.yaml", "."),
                       io::ScenarioError, "ok.yaml: p: unknown key");
}

TEST(YamlLimits, ErrorMessageOfALargeValueIsCut) {
  std::string s = "name: x\nobstacles: {}\nstart: [0, 0]\ngoal: [1, 1]\nformat: [";
  for (int i = 0; i < 5000; ++i) s += (i ? ", " : "") + std::to_string(i);
  try {
    io::parse_scenario(s + "]\n", "long.yaml", ".");
    FAIL() << "no error";
  } catch (const io::ScenarioError& e) {
    EXPECT_LT(std::string(e.what()).size(), 300u) << e.what();
    EXPECT_NE(std::string(e.what()).find("format: expected"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("..."), std::string::npos) << e.what();
  }
}

TEST(YamlLimits, DeepNestingIsInvalidYamlNotACrash) {
  EXPECT_THROW_MESSAGE(io::parse_scenario("start: " + std::string(100000, '['), "deep.yaml", "."),
                       io::ScenarioError, "deep.yaml: not valid YAML");
}
