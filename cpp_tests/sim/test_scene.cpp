// Scene validation (every bad field named) and the geometry and preplanned path derived from a scene.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hyperspring/sim/scene.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "sim/sim_test_scenes.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;
using hs::testing::doorway_scene;
using hs::testing::open_scene;

namespace {

hs::ConvexPolygon polygon(std::initializer_list<std::pair<double, double>> pts) {
  hs::ConvexPolygon p;
  p.vertices.resize(static_cast<Eigen::Index>(pts.size()), 2);
  Eigen::Index i = 0;
  for (const auto& q : pts) p.vertices.row(i++) << q.first, q.second;
  return p;
}

}  // namespace

TEST(Scene, DefaultsAndTestScenesValidate) {
  EXPECT_NO_THROW(hs::Scene().validate());
  EXPECT_NO_THROW(open_scene().validate());
  EXPECT_NO_THROW(doorway_scene(0.4, 0.0).validate());
}

TEST(Scene, BadSizesNameTheField) {
  hs::Scene s = open_scene();
  s.object.length = -1.0;
  EXPECT_INVALID(s.validate(), "object.length");
  s = open_scene();
  s.object.width = 0.0;
  EXPECT_INVALID(s.validate(), "object.width");
  s = open_scene();
  s.robot.radius = -0.1;
  EXPECT_INVALID(s.validate(), "robot.radius");
  s = open_scene();
  s.robot.max_speed = std::numeric_limits<double>::quiet_NaN();
  EXPECT_INVALID(s.validate(), "robot.max_speed");
  s = open_scene();
  s.obstacles.boxes.push_back(hs::BoxObstacle{hs::Vector2d(5.0, 2.0), -1.0, 1.0, 0.0});
  EXPECT_INVALID(s.validate(), "obstacles.boxes[0].size_x");
  s = open_scene();
  s.prior_map.circles.push_back(hs::Circle{hs::Vector2d(5.0, 2.0), -0.5});
  EXPECT_INVALID(s.validate(), "prior_map.circles[0].radius");
  s = open_scene();
  s.object.s1 = 0.8;
  EXPECT_INVALID(s.validate(), "object.s1");
  s = open_scene();
  s.controller.cruise_speed = 2.0 * s.robot.max_speed;
  EXPECT_INVALID(s.validate(), "controller.cruise_speed");
  s = open_scene();
  s.laser.beams = 0;
  EXPECT_INVALID(s.validate(), "laser.beams");
  s = open_scene();
  s.laser.dropout_probability = 1.0;
  EXPECT_INVALID(s.validate(), "laser.dropout_probability");
  s = open_scene();
  s.localization.drift_xy = -0.01;
  EXPECT_INVALID(s.validate(), "localization.drift_xy");
  s = open_scene();
  s.path_points = 1;
  EXPECT_INVALID(s.validate(), "path_points");
  s = open_scene();
  s.potential.d_min = 0.5;  // < d_max
  EXPECT_INVALID(s.validate(), "potential");
}

TEST(Scene, NaNIsRejected) {
  hs::Scene s = open_scene();
  s.start.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_INVALID(s.validate(), "start");
  s = open_scene();
  s.waypoints.resize(1, 2);
  s.waypoints << 1.0, std::numeric_limits<double>::infinity();
  EXPECT_INVALID(s.validate(), "waypoints");
}

TEST(Scene, StartInsideAnObstacleUsesExactClearance) {
  hs::Scene s = open_scene();
  s.goal = hs::Pose2(0.0, 2.0, 0.0);
  // The box's left face at x = 1.0 + 0.005: 5 mm from the object's nose at x = 1.0. Valid.
  s.obstacles.boxes.push_back(hs::BoxObstacle{hs::Vector2d(1.505, 0.0), 1.0, 0.2, 0.0});
  EXPECT_NO_THROW(s.validate());
  // 5 mm overlap: the start is inside it.
  s.obstacles.boxes[0].center.x() = 1.495;
  EXPECT_INVALID(s.validate(), "start: the object overlaps");
}

TEST(Scene, GoalOutsideTheWorkspace) {
  hs::Scene s = open_scene();
  s.goal = hs::Pose2(20.0, 0.0, 0.0);
  EXPECT_INVALID(s.validate(), "goal is outside the workspace");
  s.goal = hs::Pose2(8.5, 0.0, 0.0);  // centre inside, nose at 9.5 outside
  EXPECT_INVALID(s.validate(), "goal is outside the workspace");
}

TEST(Scene, PolygonsMustBeConvexCounterClockwise) {
  hs::Scene s = open_scene();
  s.obstacles.polygons.push_back(polygon({{5, 1}, {6, 1}, {5.5, 1.2}, {6, 2}, {5, 2}}));  // dent
  EXPECT_INVALID(s.validate(), "obstacles.polygons[0] must be convex");
  s.obstacles.polygons[0] = polygon({{5, 1}, {5, 2}, {6, 2}, {6, 1}});  // clockwise
  EXPECT_INVALID(s.validate(), "clockwise");
  s.obstacles.polygons[0] = polygon({{5, 1}, {6, 1}});
  EXPECT_INVALID(s.validate(), "at least 3 vertices");
  // A pentagram's vertex order turns left at every vertex but winds twice.
  hs::ConvexPolygon star;
  star.vertices.resize(5, 2);
  for (int i = 0; i < 5; ++i) {
    const double a = hyperspring::kTwoPi * (2 * i) / 5.0;
    star.vertices.row(i) << 6.0 + std::cos(a), 1.5 + std::sin(a);
  }
  s.obstacles.polygons[0] = star;
  EXPECT_INVALID(s.validate(), "convex");
}

TEST(Scene, LargeConvexPolygonsAreAccepted) {
  hs::Scene s = open_scene();
  hs::ConvexPolygon p;
  p.vertices.resize(20, 2);  // > 8 vertices: split into fans in the world
  for (int i = 0; i < 20; ++i) {
    const double a = hyperspring::kTwoPi * i / 20.0;
    p.vertices.row(i) << 5.0 + 0.8 * std::cos(a), 1.5 + 0.8 * std::sin(a);
  }
  s.obstacles.polygons.push_back(p);
  EXPECT_NO_THROW(s.validate());
  EXPECT_NO_THROW(hs::Simulator sim(s));
}

TEST(Scene, WallsAreObstacles) {
  hs::Scene s = doorway_scene(0.4, 0.0);
  EXPECT_EQ(s.true_obstacles().polygons.size(), 2u + 4u);
  EXPECT_EQ(s.prior_obstacles().polygons.size(), 2u + 4u);
  s.workspace.walls = false;
  EXPECT_EQ(s.true_obstacles().polygons.size(), 2u);
}

TEST(Scene, PreplannedPathIsResampledWithRobotsAtDistanceC) {
  hs::Scene s = open_scene();
  s.waypoints.resize(1, 2);
  s.waypoints << 1.5, 1.0;
  s.path_points = 30;
  const hs::PreplannedPath p = s.preplanned_path();
  ASSERT_EQ(p.P.rows(), 30);
  EXPECT_EIGEN_NEAR(p.object_poses.row(0), s.start.transpose(), 1e-12);
  EXPECT_EIGEN_NEAR(p.object_poses.row(29), s.goal.transpose(), 1e-12);
  const double C = s.object.s2 - s.object.s1;
  for (Eigen::Index i = 0; i < 30; ++i) EXPECT_NEAR((p.Q.row(i) - p.P.row(i)).norm(), C, 1e-12);
  // Without via-points (a straight line), the centres are equally spaced.
  s.waypoints.resize(0, 2);
  const hs::PreplannedPath q = s.preplanned_path();
  for (Eigen::Index i = 1; i < 29; ++i)
    EXPECT_NEAR((q.object_poses.row(i + 1).head<2>() - q.object_poses.row(i).head<2>()).norm(), 3.0 / 29.0, 1e-9);
}
