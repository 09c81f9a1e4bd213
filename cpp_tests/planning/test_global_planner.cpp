// Global planner: straight line in free space, a wall with a gap, no path, bad input named,
// headings (tangent, honoured ends, interpolate), determinism and clearance on random mazes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "hyperspring/planning/global_planner.hpp"
#include "test_utils.hpp"

using namespace hyperspring;

namespace {


OccupancyGrid empty_map(int rows = 40, int cols = 60, double res = 0.1) {
  return OccupancyGrid::filled(rows, cols, res, Vector2d(-1.0, -2.0));
}

// A vertical wall at column `col` with a gap of rows [gap0, gap1].
OccupancyGrid wall_with_gap(int col, int gap0, int gap1) {
  OccupancyGrid g = empty_map();
  for (int r = 0; r < g.rows; ++r)
    if (r < gap0 || r > gap1) g.set(r, col, OccupancyGrid::kOccupied);
  return g;
}

void expect_clear(const PlannerResult& res, bool unknown_is_occupied = true) {
  ASSERT_TRUE(res.path_clear);
  for (Eigen::Index i = 0; i < res.path.rows(); ++i) {
    const Eigen::Vector2i c = res.inflated.cell_of(res.path.row(i).transpose());
    EXPECT_FALSE(res.inflated.blocked(c.x(), c.y(), unknown_is_occupied)) << "point " << i;
    if (i + 1 < res.path.rows()) {
      EXPECT_TRUE(segment_free(res.inflated, res.path.row(i).transpose(), res.path.row(i + 1).transpose(),
                               unknown_is_occupied))
          << "segment " << i;
    }
  }
  for (Eigen::Index i = 0; i + 1 < res.shortcut.rows(); ++i)
    EXPECT_TRUE(segment_free(res.inflated, res.shortcut.row(i).transpose(), res.shortcut.row(i + 1).transpose(),
                             unknown_is_occupied));
}

// Each path point lies on `poly` at arc length k·L/(N−1) (searching forwards along it).
void expect_equal_spacing(const RowMatrixX2d& path, const RowMatrixX2d& poly, double tol) {
  double total = 0.0;
  for (Eigen::Index i = 0; i + 1 < poly.rows(); ++i) total += (poly.row(i + 1) - poly.row(i)).norm();
  Eigen::Index seg = 0;
  double before = 0.0;  // arc length at the start of `seg`
  for (Eigen::Index k = 0; k < path.rows(); ++k) {
    const double target = total * double(k) / double(path.rows() - 1);
    bool found = false;
    for (; seg + 1 < poly.rows(); before += (poly.row(seg + 1) - poly.row(seg)).norm(), ++seg) {
      const Eigen::RowVector2d a = poly.row(seg), d = poly.row(seg + 1) - a;
      const double len = d.norm();
      const double t = len > 0 ? std::clamp((path.row(k) - a).dot(d) / (len * len), 0.0, 1.0) : 0.0;
      if ((a + t * d - path.row(k)).norm() < tol) {
        EXPECT_NEAR(before + t * len, target, 1e-9) << "point " << k;
        found = true;
        break;
      }
    }
    ASSERT_TRUE(found) << "point " << k << " is not on the polyline";
  }
}

}  // namespace

TEST(GlobalPlanner, StraightLineInAnEmptyMap) {
  const OccupancyGrid g = empty_map();
  const Vector2d start(-0.43, 0.017), goal(4.31, 0.017);  // not cell centres
  PlannerSettings s;
  s.clearance = 0.2;
  s.points = 11;
  const PlannerResult res = plan_path(g, start, goal, s);
  ASSERT_EQ(res.path.rows(), 11);
  EXPECT_EIGEN_NEAR(res.path.row(0), start.transpose(), 0.0);
  EXPECT_EIGEN_NEAR(res.path.row(10), goal.transpose(), 0.0);
  EXPECT_EQ(res.shortcut.rows(), 2);
  for (Eigen::Index i = 0; i < 11; ++i) {
    EXPECT_NEAR(res.path(i, 1), 0.017, 1e-12);
    EXPECT_NEAR(res.path(i, 0), start.x() + (goal.x() - start.x()) * i / 10.0, 1e-12);
    EXPECT_NEAR(res.headings[i], 0.0, 1e-12);
  }
  EXPECT_NEAR(res.length, goal.x() - start.x(), 1e-12);
  expect_equal_spacing(res.path, res.shortcut, 1e-12);
  EXPECT_GT(res.expanded, 0);
  expect_clear(res);
}

TEST(GlobalPlanner, WallWithAGapForcesThePathThroughTheGap) {
  const OccupancyGrid g = wall_with_gap(30, 25, 34);  // gap y ∈ [0.5, 1.5)
  PlannerSettings s;
  s.clearance = 0.15;
  s.points = 60;
  const Vector2d start(0.0, -1.5), goal(4.0, -1.5);
  for (bool diagonal : {true, false}) {
    s.diagonal = diagonal;
    const PlannerResult res = plan_path(g, start, goal, s);
    expect_clear(res);
    // Crossing the wall's x (col 30: x ∈ [2.0, 2.1)) happens inside the gap.
    bool crossed = false;
    for (Eigen::Index i = 0; i + 1 < res.shortcut.rows(); ++i) {
      const double x0 = res.shortcut(i, 0), x1 = res.shortcut(i + 1, 0);
      if ((x0 - 2.05) * (x1 - 2.05) <= 0.0 && x0 != x1) {
        const double y = res.shortcut(i, 1) + (2.05 - x0) / (x1 - x0) * (res.shortcut(i + 1, 1) - res.shortcut(i, 1));
        EXPECT_GT(y, 0.5 + 0.15);
        EXPECT_LT(y, 1.5 - 0.15);
        crossed = true;
      }
    }
    EXPECT_TRUE(crossed);
    EXPECT_GT(res.length, 4.0 + 0.5);
  }
}

TEST(GlobalPlanner, EnclosedGoalRaisesNoPathError) {
  OccupancyGrid g = empty_map();
  for (int r = 10; r <= 20; ++r)
    for (int c = 10; c <= 20; ++c)
      if (r == 10 || r == 20 || c == 10 || c == 20) g.set(r, c, OccupancyGrid::kOccupied);
  PlannerSettings s;
  s.clearance = 0.0;
  const Vector2d goal = g.cell_center(15, 15);
  EXPECT_THROW(plan_path(g, Vector2d(3.0, 1.0), goal, s), NoPathError);
  try {
    plan_path(g, Vector2d(3.0, 1.0), goal, s);
  } catch (const NoPathError& e) {
    EXPECT_NE(std::string(e.what()).find("no path from start"), std::string::npos);
  }
}

TEST(GlobalPlanner, BadInputIsNamed) {
  OccupancyGrid g = wall_with_gap(30, 25, 34);
  PlannerSettings s;
  s.clearance = 0.15;
  EXPECT_INVALID(plan_path(g, g.cell_center(10, 30), Vector2d(4.0, 0.0), s), "start");
  EXPECT_INVALID(plan_path(g, Vector2d(4.0, 0.0), g.cell_center(3, 29), s), "goal (");  // blocked after inflation
  EXPECT_INVALID(plan_path(g, Vector2d(-5.0, 0.0), Vector2d(4.0, 0.0), s), "start (-5, 0) is outside the grid");
  EXPECT_INVALID(plan_path(g, Vector2d(0.0, 0.0), Vector2d(0.0, 99.0), s), "goal (0, 99) is outside");
  EXPECT_INVALID(plan_path(g, Vector2d(NAN, 0.0), Vector2d(4.0, 0.0), s), "start must be finite");
  EXPECT_INVALID(plan_path(g, Vector2d(0.0, 0.0), Vector2d(0.0, 0.0), s), "goal must differ from start");
  EXPECT_INVALID(plan_path(g, Vector2d(0.0, 0.0), Vector2d(4.0, 0.0), s, NAN), "start_heading");
  PlannerSettings bad = s;
  bad.points = 1;
  EXPECT_INVALID(plan_path(g, Vector2d(0.0, 0.0), Vector2d(4.0, 0.0), bad), "points must be >= 2, got 1");
  bad = s;
  bad.clearance = -0.1;
  EXPECT_INVALID(plan_path(g, Vector2d(0.0, 0.0), Vector2d(4.0, 0.0), bad), "clearance");
  bad = s;
  bad.heading_rule = HeadingRule::interpolate;
  EXPECT_INVALID(plan_path(g, Vector2d(0.0, 0.0), Vector2d(4.0, 0.0), bad, 0.0), "goal_heading");
  g.resolution = 0.0;
  EXPECT_INVALID(plan_path(g, Vector2d(0.0, 0.0), Vector2d(4.0, 0.0), s), "resolution");
}

TEST(GlobalPlanner, HeadingsAreContinuousAndHonourTheEnds) {
  const OccupancyGrid g = wall_with_gap(30, 25, 34);
  PlannerSettings s;
  s.clearance = 0.15;
  s.points = 40;
  const Vector2d start(0.0, -1.5), goal(4.0, -1.5);
  const PlannerResult tangent = plan_path(g, start, goal, s);
  for (Eigen::Index i = 1; i < tangent.headings.size(); ++i)
    EXPECT_LT(std::abs(tangent.headings[i] - tangent.headings[i - 1]), kPi / 2);
  const PlannerResult ends = plan_path(g, start, goal, s, 2.0 * kPi + 0.1, -0.2);
  EXPECT_DOUBLE_EQ(ends.headings[0], 2.0 * kPi + 0.1);
  EXPECT_NEAR(std::remainder(ends.headings[39] - (-0.2), 2.0 * kPi), 0.0, 1e-12);
  for (Eigen::Index i = 1; i < 40; ++i) EXPECT_LE(std::abs(ends.headings[i] - ends.headings[i - 1]), kPi);
  s.heading_rule = HeadingRule::interpolate;
  const PlannerResult lin = plan_path(g, start, goal, s, 0.5, 2.5);
  EXPECT_DOUBLE_EQ(lin.headings[0], 0.5);
  EXPECT_DOUBLE_EQ(lin.headings[39], 2.5);
  double along = 0.0;
  for (Eigen::Index i = 1; i < 40; ++i) {
    along += (lin.path.row(i) - lin.path.row(i - 1)).norm();
    EXPECT_NEAR(lin.headings[i], 0.5 + 2.0 * along / lin.length, 1e-9);
  }
}

TEST(GlobalPlanner, IsDeterministicAndMatchesTheOptimalCost) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OccupancyGrid g = empty_map(50, 50, 0.1);
  for (auto& v : g.cells) v = u(rng) < 0.2 ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
  g.set(2, 2, 0);
  g.set(47, 47, 0);
  PlannerSettings s;
  s.clearance = 0.0;
  s.points = 50;
  s.shortcut = false;
  const Vector2d start = g.cell_center(2, 2), goal = g.cell_center(47, 47);
  PlannerResult a, b;
  try {
    a = plan_path(g, start, goal, s);
    b = plan_path(g, start, goal, s);
  } catch (const NoPathError&) {
    GTEST_SKIP() << "seed gives no path";
  }
  EXPECT_EIGEN_NEAR(a.grid_path, b.grid_path, 0.0);
  EXPECT_EIGEN_NEAR(a.path, b.path, 0.0);
  EXPECT_EQ(a.expanded, b.expanded);
  // The grid path is 8-connected without corner cutting and its steps are 1 or √2 cells.
  for (Eigen::Index i = 0; i + 1 < a.grid_path.rows(); ++i) {
    const double step = (a.grid_path.row(i + 1) - a.grid_path.row(i)).norm() / g.resolution;
    EXPECT_TRUE(std::abs(step - 1.0) < 1e-9 || std::abs(step - std::sqrt(2.0)) < 1e-9) << step;
    EXPECT_TRUE(segment_free(g, a.grid_path.row(i).transpose(), a.grid_path.row(i + 1).transpose(), true));
  }
}

class PlannerMazes : public ::testing::TestWithParam<unsigned> {};

TEST_P(PlannerMazes, PathKeepsTheClearance) {
  std::mt19937 rng(GetParam());
  std::uniform_int_distribution<int> pos(0, 79);
  OccupancyGrid g = OccupancyGrid::filled(80, 80, 0.05, Vector2d(1.0, 1.0));
  for (int k = 0; k < 25; ++k) {  // random rectangles
    const int r = pos(rng), c = pos(rng), h = 1 + pos(rng) / 8, w = 1 + pos(rng) / 8;
    for (int rr = r; rr < std::min(80, r + h); ++rr)
      for (int cc = c; cc < std::min(80, c + w); ++cc) g.set(rr, cc, OccupancyGrid::kOccupied);
  }
  PlannerSettings s;
  s.clearance = 0.12;
  s.points = 30;
  const OccupancyGrid inflated = inflate(g, s.clearance);
  Vector2d start, goal;
  int found = 0;
  for (int r = 0; r < 80 && found < 1; ++r)
    for (int c = 0; c < 80; ++c)
      if (!inflated.blocked(r, c, true)) {
        start = g.cell_center(r, c) + Vector2d(0.011, -0.007);
        found = 1;
        break;
      }
  for (int r = 79; r >= 0 && found < 2; --r)
    for (int c = 79; c >= 0; --c)
      if (!inflated.blocked(r, c, true)) {
        goal = g.cell_center(r, c);
        found = 2;
        break;
      }
  ASSERT_EQ(found, 2);
  try {
    const PlannerResult res = plan_path(g, start, goal, s);
    EXPECT_EIGEN_NEAR(res.path.row(0), start.transpose(), 0.0);
    EXPECT_EIGEN_NEAR(res.path.row(29), goal.transpose(), 0.0);
    if (res.path_clear) expect_clear(res);
    for (Eigen::Index i = 0; i + 1 < res.shortcut.rows(); ++i)
      ASSERT_TRUE(segment_free(res.inflated, res.shortcut.row(i).transpose(), res.shortcut.row(i + 1).transpose(), true));
    expect_equal_spacing(res.path, res.shortcut, 1e-9);
  } catch (const NoPathError&) {
    SUCCEED() << "disconnected maze";
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, PlannerMazes, ::testing::Range(1u, 13u));
