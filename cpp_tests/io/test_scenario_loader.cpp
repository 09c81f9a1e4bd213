// The scenario loader: every shipped file loads into a valid Scene, the doorway's
// numbers are the file's, and every error class names the file, the key path and
// what was expected (unknown key with suggestion, wrong type, out of range, missing
// key, missing file, bad map, bad YAML). Out-of-range values are the C++
// validation's rules: the same text as for a Scene built in code.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "hyperspring/io/scenario.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;
namespace io = hyperspring::io;

namespace {

const std::string kDir = HYPERSPRING_SCENARIO_DIR;

std::string read(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The paper scenario with `from` replaced by `to` (must occur), parsed as "bad.yaml".
io::Scenario parse_edited(const std::string& from, const std::string& to) {
  std::string text = read(kDir + "/paper.yaml");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return io::parse_scenario(text, "bad.yaml", kDir);
}

#define EXPECT_SCENARIO_ERROR(stmt, message) EXPECT_THROW_MESSAGE(stmt, io::ScenarioError, message)

}  // namespace

TEST(ScenarioLoader, EveryShippedFileLoadsAndBuilds) {
  for (const char* name : {"paper", "doorway", "corridor_turn", "slalom", "depot"}) {
    const io::Scenario sc = io::load_scenario(kDir + "/" + name + ".yaml");
    EXPECT_EQ(sc.name, name);
    EXPECT_EQ(sc.source, std::string(name) + ".yaml");
    EXPECT_EQ(sc.expected.size(), 3u) << name;
    for (const char* m : {"hyperelliptic", "baseline", "none"}) {
      const hs::Scene s = sc.build_scene(m, true);
      EXPECT_EQ(s.optimizer.model.name(), io::method_info(m).model);
      EXPECT_NO_THROW(s.validate());
    }
  }
}

TEST(ScenarioLoader, DoorwayIsTheFilesNumbers) {
  const io::Scenario sc = io::load_scenario(kDir + "/doorway.yaml");
  const hs::Scene& s = sc.scene;
  ASSERT_EQ(s.obstacles.boxes.size(), 2u);
  EXPECT_EQ(s.obstacles.boxes[0].center, hs::Vector2d(3.0, 0.45));
  EXPECT_EQ(s.obstacles.boxes[0].size_y, 2.9);
  EXPECT_EQ(s.prior_map.boxes[0].center, hs::Vector2d(3.0, 0.45 - 0.4));  // moved by the file's offset
  EXPECT_EQ(s.object.s1, -0.75);
  EXPECT_EQ(s.object.s2, 0.75);
  EXPECT_EQ(s.start, hs::Pose2(0.0, 2.0, 0.0));
  EXPECT_TRUE(s.workspace.walls);
  EXPECT_EQ(s.simulation.timeout, 60.0);
  EXPECT_EQ(s.controller.replan_rate, hs::ControllerSettings{}.replan_rate);  // not in the file: the struct's
  EXPECT_EQ(sc.quick.laser.beams, 360);
  EXPECT_DOUBLE_EQ(sc.quick.laser.angle_increment, hs::kPi / 180.0);
  EXPECT_TRUE(*sc.expected.at("hyperelliptic").optimize_collision_free);
  EXPECT_TRUE(*sc.expected.at("none").collided);
}

TEST(ScenarioLoader, DefaultSupportsAreThreeEighthsOfTheLength) {
  std::string text = read(kDir + "/paper.yaml");
  text.replace(text.find("supports: {robot_distance: 1.5}"), 31, "supports: {}");
  text.replace(text.find("object: {length: 2.0,"), 21, "object: {length: 2.4,");
  const io::Scenario sc = io::parse_scenario(text, "paper.yaml", kDir);
  EXPECT_EQ(sc.scene.object.s1, -2.4 * 3.0 / 8.0);
  EXPECT_EQ(sc.scene.object.s2, 2.4 * 3.0 / 8.0);
}

TEST(ScenarioLoader, DepotPlansOnTheMap) {
  const io::Scenario sc = io::load_scenario(kDir + "/depot.yaml");
  ASSERT_TRUE(sc.planner.has_value());
  ASSERT_EQ(sc.scene.obstacles.grids.size(), 1u);
  EXPECT_EQ(sc.scene.obstacles.grids[0].rows, 307);
  EXPECT_EQ(sc.scene.obstacles.grids[0].cols, 604);
  EXPECT_EQ(sc.scene.prior_map.boxes.size(), 0u);  // the pallet is missing from the map
  const hs::RowMatrixX2d w = sc.waypoints();
  EXPECT_EQ(w.rows(), 30);
  EXPECT_NEAR(w(0, 0), 17.0, 1e-9);
}

TEST(ScenarioLoader, UnknownKeySuggestsTheClosest) {
  EXPECT_SCENARIO_ERROR(parse_edited("controller:", "controler:"),
                        "bad.yaml: controler: unknown key (did you mean 'controller'?); allowed keys: format, name");
  EXPECT_SCENARIO_ERROR(parse_edited("size: [1.2, 1.0], theta: 45deg}   # upper", "sizee: [1.2, 1.0], theta: 45deg}   # upper"),
                        "bad.yaml: obstacles.boxes[0].sizee: unknown key (did you mean 'size'?)");
}

TEST(ScenarioLoader, WrongTypeIsNamed) {
  EXPECT_SCENARIO_ERROR(parse_edited("n: 10,", "n: ten,"), "bad.yaml: method.potential.n: expected a number, got 'ten'");
  EXPECT_SCENARIO_ERROR(parse_edited("beams: 1000", "beams: 10.5"),
                        "bad.yaml: sensor.laser.beams: expected an integer, got 10.5");
  EXPECT_SCENARIO_ERROR(parse_edited("walls: false", "walls: 'yes'"), "workspace.walls: expected true or false, got 'yes'");
  EXPECT_SCENARIO_ERROR(parse_edited("start: [0.0, 0.0, 45deg]", "start: [0.0, 0.0, 45 degrees]"),
                        "start[2]: expected an angle in radians or a string like '90deg', got '45 degrees'");
  EXPECT_SCENARIO_ERROR(parse_edited("format: hyperspring-scenario/1", "format: hyperspring-scenario/2"),
                        "format: expected 'hyperspring-scenario/1', got 'hyperspring-scenario/2'");
}

// Deliberately a table: one edited line and its expected message per case.
TEST(ScenarioLoader, OutOfRangeIsNamed) {
  EXPECT_SCENARIO_ERROR(parse_edited("size: [1.2, 0.8]", "size: [1, -2]"),
                        "bad.yaml: obstacles.boxes[2].size must be finite and >= 0.005 m in x and y, got [1, -2]");
  EXPECT_SCENARIO_ERROR(parse_edited("width: 0.4", "width: 0"), "bad.yaml: object.width must be finite and > 0, got 0");
  EXPECT_SCENARIO_ERROR(parse_edited("d_max: 1.0", "d_max: 2.0"),
                        "bad.yaml: method.potential.d_max must be <= d_min");
  EXPECT_SCENARIO_ERROR(parse_edited("d_max: 1.0", "d_max: 2.0"), "got d_max = 2, d_min = 1.25");
  EXPECT_SCENARIO_ERROR(parse_edited("cruise_speed: 0.4", "cruise_speed: 2.0"),
                        "bad.yaml: controller.cruise_speed must be <= robots.max_speed, got 2 > 0.5");
  EXPECT_SCENARIO_ERROR(parse_edited("beams: 1000", "beams: 0"), "bad.yaml: sensor.laser.beams must be >= 1, got 0");
  EXPECT_SCENARIO_ERROR(parse_edited("{k: 3.0,", "{k: 0,"), "bad.yaml: method.optimizer.k must be finite and > 0, got 0");
  EXPECT_SCENARIO_ERROR(parse_edited("baseline: {radius: 0.6", "baseline: {radius: -0.6"),
                        "bad.yaml: method.baseline.radius must be finite and > 0, got -0.6");
  EXPECT_SCENARIO_ERROR(parse_edited("radius: 0.35}", "radius: 0}"),
                        "bad.yaml: obstacles.circles[0].radius must be finite and > 0, got 0");
  EXPECT_SCENARIO_ERROR(parse_edited("robots: {radius: 0.2", "robots: {radius: -0.2"),
                        "bad.yaml: robots.radius must be finite and > 0, got -0.2");
  EXPECT_SCENARIO_ERROR(parse_edited("{index: 1, offset", "{index: 9, offset"),
                        "prior_map.moved.boxes[0].index: expected an index into obstacles.boxes (0 … 3), got 9");
  EXPECT_SCENARIO_ERROR(parse_edited("walls: false", "walls: true, wall_thickness: 0.04"),
                        "bad.yaml: workspace.wall_thickness must be >= 0.05 m, got 0.04");
  // 0.05 itself is accepted: the rule Scene::validate applies.
  EXPECT_NO_THROW(parse_edited("walls: false", "walls: false, wall_thickness: 0.05"));
}

TEST(ScenarioLoader, QuickOverridesAreValidated) {
  EXPECT_SCENARIO_ERROR(parse_edited("laser: {beams: 360,", "laser: {beams: 0,"),
                        "bad.yaml: quick.laser.beams must be >= 1, got 0");
  EXPECT_SCENARIO_ERROR(parse_edited("controller: {point_spacing: 0.03}", "controller: {cruise_speed: 0.9}"),
                        "bad.yaml: quick.controller.cruise_speed must be <= robots.max_speed, got 0.9 > 0.5");
  EXPECT_SCENARIO_ERROR(parse_edited("simulation: {physics_rate: 60}", "simulation: {physics_rate: 10}"),
                        "bad.yaml: quick.controller.control_rate must be <= quick.simulation.physics_rate, got 20 > 10");
}

TEST(ScenarioLoader, PlannerSettingsAreThePlannersRules) {
  std::string text = read(kDir + "/depot.yaml");
  text.replace(text.find("clearance: 0.3"), 14, "clearance: -0.1");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(text, "depot.yaml", kDir),
                        "depot.yaml: path.planner.clearance must be finite and >= 0, got -0.1");
}

// The proof that each rule lives once: a bad value gives the same text from a file as from a
// Scene built in code (the file's message is "<file>: " + Scene::validate's).
TEST(ScenarioLoader, ARuleReadsTheSameFromAFileAndFromCode) {
  struct Case {
    const char* from;
    const char* to;
    void (*edit)(hs::Scene*);
  };
  const Case cases[] = {
      {"walls: false", "walls: true, wall_thickness: 0.049", [](hs::Scene* s) {
         s->workspace.walls = true;
         s->workspace.wall_thickness = 0.049;
       }},
      {"width: 0.4", "width: 0", [](hs::Scene* s) { s->object.width = 0.0; }},
      {"beams: 1000", "beams: 0", [](hs::Scene* s) { s->laser.beams = 0; }},
      {"{k: 3.0,", "{k: -1,", [](hs::Scene* s) { s->optimizer.k = -1.0; }},
      {"cruise_speed: 0.4", "cruise_speed: 2.0", [](hs::Scene* s) { s->controller.cruise_speed = 2.0; }},
      {"size: [1.2, 0.8]", "size: [1, -2]", [](hs::Scene* s) { s->obstacles.boxes[2].size_y = -2.0; s->obstacles.boxes[2].size_x = 1.0; }},
  };
  const hs::Scene good = io::load_scenario(kDir + "/paper.yaml").scene;
  for (const Case& c : cases) {
    hs::Scene s = good;
    c.edit(&s);
    std::string in_code;
    try {
      s.validate();
      ADD_FAILURE() << "Scene::validate accepted " << c.to;
    } catch (const std::invalid_argument& e) {
      in_code = e.what();
    }
    std::string in_file;
    try {
      parse_edited(c.from, c.to);
      ADD_FAILURE() << "the loader accepted " << c.to;
    } catch (const io::ScenarioError& e) {
      in_file = e.what();
    }
    EXPECT_FALSE(in_code.empty());
    EXPECT_EQ(in_file, "bad.yaml: " + in_code) << c.to;
  }
}

TEST(ScenarioLoader, MissingThingsAreNamed) {
  EXPECT_SCENARIO_ERROR(parse_edited("goal: [6.0, 6.0, 45deg]", ""), "bad.yaml: goal: missing required key");
  EXPECT_SCENARIO_ERROR(io::load_scenario(kDir + "/nope.yaml"), "nope.yaml: scenario file does not exist");
  EXPECT_SCENARIO_ERROR(parse_edited("  circles:", "  maps:\n    - {file: maps/nowhere/map.yaml}\n  circles:"),
                        "bad.yaml: obstacles.maps[0].file: map file '");
  EXPECT_SCENARIO_ERROR(io::parse_scenario("format: [unclosed\n", "broken.yaml"), "broken.yaml: not valid YAML");
}

TEST(ScenarioLoader, BadMapIsNamed) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hyperspring_io_bad_map";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "map.yaml") << "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.25\n";
  std::ofstream(dir / "map.pgm", std::ios::binary) << "P5 3 2 255\n" << std::string(2, '\0');  // 2 of 6 samples
  const std::string text = "format: hyperspring-scenario/1\nname: m\nobstacles: {maps: [{file: map.yaml}]}\n"
                           "workspace: {lower: [0, 0], upper: [5, 5], walls: false}\n"
                           "object: {length: 0.5, width: 0.2}\nsupports: {robot_distance: 0.5}\n"
                           "robots: {radius: 0.1}\nstart: [2, 2]\ngoal: [3, 3]\n";
  EXPECT_SCENARIO_ERROR(io::parse_scenario(text, "m.yaml", dir.string()),
                        "m.yaml: obstacles.maps[0].file: cannot load map '");
  EXPECT_SCENARIO_ERROR(io::parse_scenario(text, "m.yaml", dir.string()), "PGM raster holds 2 samples, expected 3x2 = 6");
  std::filesystem::remove_all(dir);
}

TEST(ScenarioLoader, MethodNames) {
  EXPECT_EQ(io::method_info("baseline").model, "compression_spring");
  EXPECT_EQ(io::method_for_model("compression_spring").name, "baseline");
  EXPECT_TRUE(io::method_info("se2_replan").replans);
  EXPECT_THROW(io::method_info("magic"), io::ScenarioError);
  EXPECT_THROW(io::method_for_model("magic"), io::ScenarioError);
}
