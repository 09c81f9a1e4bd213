// The scan-to-prior-map registration alone (map_matcher.hpp): recovery of a known
// offset, its failure modes (too few matches, a map that disagrees, a single wall).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/map_matcher.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;

namespace {

/// A 6 × 4 m room of 0.2 m walls with a 0.6 m pillar off-centre: every direction observable.
hs::Obstacles room() {
  hs::Obstacles o;
  o.polygons = {hs::make_box(hs::Vector2d(0.0, -2.1), 6.4, 0.2), hs::make_box(hs::Vector2d(0.0, 2.1), 6.4, 0.2),
                hs::make_box(hs::Vector2d(-3.1, 0.0), 0.2, 4.0), hs::make_box(hs::Vector2d(3.1, 0.0), 0.2, 4.0),
                hs::make_box(hs::Vector2d(1.2, 0.7), 0.6, 0.6)};
  o.circles = {hs::Circle{hs::Vector2d(-1.5, -0.8), 0.3}};
  return o;
}

/// Ranges from `pose` against the exact geometry by marching (test-only, 1 mm steps are plenty).
double march(const hs::Obstacles& o, const hs::Vector2d& from, const hs::Vector2d& dir, double range_max) {
  const auto inside = [&](const hs::Vector2d& p) {
    for (const hs::Circle& c : o.circles)
      if ((p - c.center).norm() <= c.radius) return true;
    for (const hs::ConvexPolygon& poly : o.polygons) {
      bool in = true;
      const Eigen::Index n = poly.vertices.rows();
      for (Eigen::Index i = 0; i < n && in; ++i) {
        const hs::Vector2d a = poly.vertices.row(i).transpose(), b = poly.vertices.row((i + 1) % n).transpose();
        in = (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x() >= 0.0;
      }
      if (in) return true;
    }
    return false;
  };
  for (double r = 0.0; r <= range_max; r += 0.001)
    if (inside(from + r * dir)) return r;
  return std::numeric_limits<double>::infinity();
}

std::vector<hs::Vector2d> scan(const hs::Obstacles& o, const hs::Pose2& pose, int beams = 180) {
  std::vector<hs::Vector2d> out;
  for (int k = 0; k < beams; ++k) {
    const double a = -hs::kPi + k * hs::kTwoPi / beams;
    const double r = march(o, pose.head<2>(), hs::Vector2d(std::cos(pose.z() + a), std::sin(pose.z() + a)), 4.0);
    if (std::isfinite(r)) out.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return out;
}

}  // namespace

TEST(MapMatcher, NearestIsTheExactSurfaceWithItsOutwardNormal) {
  const hd::MapMatcher m(room(), 0.25);
  hs::Vector2d p, n;
  ASSERT_TRUE(m.nearest(hs::Vector2d(0.3, 1.9), &p, &n));  // 0.1 m below the top wall's inner face y = 2.0
  EXPECT_NEAR(p.y(), 2.0, 1e-12);
  EXPECT_NEAR(n.y(), -1.0, 1e-12);
  ASSERT_TRUE(m.nearest(hs::Vector2d(-1.5, -0.4), &p, &n));  // above the pillar circle
  EXPECT_NEAR((p - hs::Vector2d(-1.5, -0.5)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(m.nearest(hs::Vector2d(0.0, 0.0), &p, &n));   // nothing within 0.25 m
}

TEST(MapMatcher, RecoversAKnownOffsetToMillimetres) {
  const hs::Obstacles o = room();
  const hd::MapMatcher m(o, 0.25);
  const hs::Pose2 truth(-0.4, 0.3, 0.3);
  const std::vector<hs::Vector2d> pts = scan(o, truth);
  const hd::MatchResult r = m.match(pts, truth + hs::Pose2(0.06, -0.05, 0.02), hd::MatchSettings{});
  ASSERT_EQ(r.status, hd::MatchStatus::accepted);
  EXPECT_EQ(r.observed_directions, 3);
  EXPECT_LT((r.pose.head<2>() - truth.head<2>()).norm(), 3e-3);
  EXPECT_LT(std::abs(r.pose.z() - truth.z()), 2e-3);
  EXPECT_GT(r.variance, 0.0);
}

TEST(MapMatcher, TooFewMatchesKeepTheGuess) {
  const hs::Obstacles o = room();
  const hd::MapMatcher m(o, 0.25);
  const hs::Pose2 truth(0.0, 0.0, 0.0), guess(0.03, 0.0, 0.0);
  std::vector<hs::Vector2d> pts = scan(o, truth);
  pts.resize(10);
  const hd::MatchResult r = m.match(pts, guess, hd::MatchSettings{});
  EXPECT_EQ(r.status, hd::MatchStatus::few_points);
  EXPECT_EQ(r.pose, guess);
  const hd::MapMatcher empty(hs::Obstacles{}, 0.25);
  EXPECT_EQ(empty.match(scan(o, truth), guess, hd::MatchSettings{}).status, hd::MatchStatus::few_points);
}

TEST(MapMatcher, AMapWrongAroundTheRobotIsRejected) {
  // The truth has a long crate next to the robot that the map lacks: most returns find no map.
  hs::Obstacles truth = room();
  truth.polygons.push_back(hs::make_box(hs::Vector2d(0.0, 0.9), 5.0, 0.4));
  truth.polygons.push_back(hs::make_box(hs::Vector2d(0.0, -0.9), 5.0, 0.4));
  const hd::MapMatcher m(room(), 0.25);
  const hs::Pose2 pose(0.0, 0.0, 0.0), guess(0.02, 0.01, 0.0);
  const hd::MatchResult r = m.match(scan(truth, pose), guess, hd::MatchSettings{});
  EXPECT_EQ(r.status, hd::MatchStatus::map_mismatch);
  EXPECT_EQ(r.pose, guess);
  EXPECT_LT(r.matched, r.valid / 2);
}

TEST(MapMatcher, ASingleWallCorrectsOnlyWhatItObserves) {
  hs::Obstacles wall;
  wall.polygons = {hs::make_box(hs::Vector2d(0.0, 1.1), 20.0, 0.2)};  // face y = 1.0
  const hd::MapMatcher m(wall, 0.25);
  const hs::Pose2 truth(0.0, 0.0, 0.0), guess(0.07, -0.05, 0.0);
  const hd::MatchResult r = m.match(scan(wall, truth, 360), guess, hd::MatchSettings{});
  ASSERT_EQ(r.status, hd::MatchStatus::accepted);
  EXPECT_EQ(r.observed_directions, 2);        // y and θ; x along the wall is not observed
  EXPECT_NEAR(r.pose.y(), truth.y(), 3e-3);   // corrected across the wall
  EXPECT_NEAR(r.pose.x(), guess.x(), 1e-6);   // along it: the odometry stays
}
