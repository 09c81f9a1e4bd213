// The scenario keys robots.drive / robots.differential and path.planner {type: se2}.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "hyperspring/io/scenario.hpp"
#include "hyperspring/planning/se2_planner.hpp"

namespace hs = hyperspring;
namespace io = hyperspring::io;

namespace {

std::string doorway_with(const std::string& from, const std::string& to) {
  std::ifstream in(std::string(HYPERSPRING_SCENARIO_DIR) + "/doorway.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    io::parse_scenario(text, "bad.yaml", HYPERSPRING_SCENARIO_DIR);
    ADD_FAILURE() << "expected ScenarioError containing " << fragment;
  } catch (const io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(ScenarioSe2, RobotsDriveAndDifferentialKeys) {
  const io::Scenario sc = io::parse_scenario(
      doorway_with("robots: {radius: 0.2}",
                   "robots: {radius: 0.2, drive: differential_offset, differential: {offset: 0.12, wheel_base: 0.3}}"),
      "d.yaml", HYPERSPRING_SCENARIO_DIR);
  EXPECT_EQ(sc.scene.robot.drive, "differential_offset");
  EXPECT_EQ(sc.scene.robot.differential.offset, 0.12);
  EXPECT_EQ(sc.scene.robot.differential.wheel_radius, hs::DifferentialDriveSpec{}.wheel_radius);
  expect_error(doorway_with("robots: {radius: 0.2}", "robots: {radius: 0.2, drive: tank}"), "robots.drive");
  expect_error(doorway_with("robots: {radius: 0.2}", "robots: {radius: 0.2, differential: {offset: -1}}"),
               "robots.differential.offset");
}

TEST(ScenarioSe2, PathPlannerSe2GivesPosesWithHeadings) {
  if (!hs::se2_planner_available()) GTEST_SKIP() << "built without OMPL";
  const io::Scenario sc = io::parse_scenario(
      doorway_with("path: {points: 30, heading_rule: interpolate, waypoints: []}",
                   "path: {points: 30, planner: {type: se2, planner: rrt_connect, margin: 0.05, seed: 2}}"),
      "s.yaml", HYPERSPRING_SCENARIO_DIR);
  ASSERT_TRUE(sc.planner.has_value());
  EXPECT_EQ(sc.planner->type, "se2");
  EXPECT_EQ(sc.planner->se2.seed, 2u);
  const hs::Scene scene = sc.build_scene("hyperelliptic");
  ASSERT_EQ(scene.path_poses.rows(), 30);
  const hs::PreplannedPath pre = scene.preplanned_path();
  EXPECT_EQ(pre.object_poses, scene.path_poses);
  const hs::CertificateResult cert =
      hs::certify_path(pre.object_poses, scene.object.length, scene.object.width, scene.prior_obstacles());
  EXPECT_TRUE(cert.collision_free);  // the SE(2) path is clear on the prior map
  expect_error(doorway_with("path: {points: 30, heading_rule: interpolate, waypoints: []}",
                            "path: {points: 30, planner: {type: se2, clearance: 0.3}}"),
               "path.planner.clearance");
  expect_error(doorway_with("path: {points: 30, heading_rule: interpolate, waypoints: []}",
                            "path: {points: 30, planner: {type: se2, planner: prm}}"),
               "path.planner.planner");
}
