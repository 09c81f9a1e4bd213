// The SE(2) planner: a doorway the object can only pass turned, determinism,
// the certificate agreeing with the plan, the resampling keeping the vertices, bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "hyperspring/planning/se2_planner.hpp"
#include "planning/se2_clearance.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;

namespace {

// A wall at x ∈ [2.9, 3.1] with a 0.9 m gap: the 2 m × 0.4 m object with robots of radius
// 0.2 m (system width 0.4) fits through only heading roughly along x.
hs::Obstacles wall_with_gap(double gap = 0.9) {
  hs::Obstacles o;
  o.polygons.push_back(hs::make_box(hs::Vector2d(3.0, -2.0 - gap / 4.0), 0.2, 4.0 - gap / 2.0));
  o.polygons.push_back(hs::make_box(hs::Vector2d(3.0, 2.0 + gap / 4.0), 0.2, 4.0 - gap / 2.0));
  return o;
}

hs::Se2PlannerSettings settings(const std::string& planner = "rrt_connect") {
  hs::Se2PlannerSettings s;
  s.planner = planner;
  s.lower = hs::Vector2d(-1.0, -3.5);
  s.upper = hs::Vector2d(7.0, 3.5);
  s.iterations = planner == "rrt_star" ? 3000 : 20000;
  s.seed = 7;
  return s;
}

const hs::Pose2 kStart(0.5, -2.0, hs::kPi / 2.0), kGoal(5.5, 2.0, -hs::kPi / 2.0);

}  // namespace

TEST(Se2Planner, PassesTheGapTurnedAndTheCertificateAgrees) {
  if (!hs::se2_planner_available()) GTEST_SKIP() << "built without OMPL";
  const hs::Obstacles obs = wall_with_gap();
  const hs::Se2System sys;
  for (const char* planner : {"rrt_connect", "rrt_star"}) {
    const hs::Se2PlanResult r = hs::plan_se2(obs, sys, kStart, kGoal, settings(planner));
    ASSERT_TRUE(r.solved) << planner;
    ASSERT_EQ(r.object_poses.rows(), 30);
    EXPECT_EIGEN_NEAR(r.object_poses.row(0), kStart.transpose(), 0.0);
    EXPECT_NEAR(r.object_poses(29, 0), kGoal.x(), 1e-12);
    EXPECT_NEAR(std::remainder(r.object_poses(29, 2) - kGoal.z(), hs::kTwoPi), 0.0, 1e-5);
    for (Eigen::Index k = 1; k < 30; ++k) EXPECT_LE(std::abs(r.object_poses(k, 2) - r.object_poses(k - 1, 2)), hs::kPi);
    EXPECT_GE(r.min_clearance, settings().margin) << planner;
    const hs::CertificateResult cert = hs::certify_path(r.object_poses, sys.length, sys.width, obs);
    EXPECT_TRUE(cert.collision_free) << planner;
    EXPECT_GE(cert.clearance_lower_bound, settings().margin - settings().motion_tolerance / 2.0 - 0.001);
    // Every simplified vertex is one of the output poses.
    for (Eigen::Index j = 0; j < r.raw_path.rows(); ++j) {
      double best = 1e9;
      for (Eigen::Index k = 0; k < 30; ++k) best = std::min(best, (r.object_poses.row(k) - r.raw_path.row(j)).norm());
      EXPECT_LT(best, 1e-9);
    }
    const hs::Vector2d u5(std::cos(r.object_poses(5, 2)), std::sin(r.object_poses(5, 2)));
    const hs::Vector2d p5 = r.object_poses.row(5).head<2>().transpose() + sys.s1 * u5;
    EXPECT_EIGEN_NEAR(r.P.row(5).transpose(), p5, 1e-12);
  }
}

TEST(Se2Planner, SameSeedSamePathOtherSeedOtherPath) {
  if (!hs::se2_planner_available()) GTEST_SKIP() << "built without OMPL";
  const hs::Obstacles obs = wall_with_gap();
  const hs::Se2PlanResult a = hs::plan_se2(obs, {}, kStart, kGoal, settings());
  const hs::Se2PlanResult b = hs::plan_se2(obs, {}, kStart, kGoal, settings());
  ASSERT_TRUE(a.solved);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.object_poses, b.object_poses);
  hs::Se2PlannerSettings other = settings();
  other.seed = 8;
  const hs::Se2PlanResult c = hs::plan_se2(obs, {}, kStart, kGoal, other);
  ASSERT_TRUE(c.solved);
  EXPECT_NE(a.object_poses, c.object_poses);
}

TEST(Se2Planner, NoPathWithinBudgetThroughAGapTooNarrow) {
  if (!hs::se2_planner_available()) GTEST_SKIP() << "built without OMPL";
  hs::Se2PlannerSettings s = settings();
  s.iterations = 2000;
  const hs::Se2PlanResult r = hs::plan_se2(wall_with_gap(0.35), {}, kStart, kGoal, s);
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.termination, "iterations");
  EXPECT_EQ(r.iterations, 2000);
  EXPECT_EQ(r.object_poses.rows(), 0);
}

TEST(Se2Planner, BadInputNamesTheField) {
  if (!hs::se2_planner_available()) GTEST_SKIP() << "built without OMPL";
  const hs::Obstacles obs = wall_with_gap();
  hs::Se2PlannerSettings s = settings();
  s.planner = "prm";
  EXPECT_INVALID(hs::plan_se2(obs, {}, kStart, kGoal, s), "settings.planner");
  s = settings();
  s.iterations = 0;
  EXPECT_INVALID(hs::plan_se2(obs, {}, kStart, kGoal, s), "settings.iterations");
  EXPECT_INVALID(hs::plan_se2(obs, {}, hs::Pose2(3.0, -2.0, 0.0), kGoal, settings()), "start");
  EXPECT_INVALID(hs::plan_se2(obs, {}, kStart, hs::Pose2(30.0, 0.0, 0.0), settings()), "goal");
}

TEST(Se2Clearance, MatchesTheCertificateAndTheDiscs) {
  const hs::Obstacles obs = wall_with_gap();
  const hs::Se2System sys;
  const hs::detail::Se2Clearance field(obs, sys, hs::Vector2d(-1.0, -3.5), hs::Vector2d(7.0, 3.5), 10.0);
  for (double x : {1.0, 1.9, 2.5, 3.0}) {
    const hs::Pose2 pose(x, 0.1, 0.2);
    const double rect = hs::certify_path(pose.transpose(), sys.length, sys.width, obs).min_clearance;
    EXPECT_LE(field.clearance(pose), rect + 1e-12);
    EXPECT_NEAR(field.clearance(pose), hs::se2_system_clearance(obs, sys, pose), 1e-12);
  }
  // Robot discs wider than the object: a circle beside robot 2 is nearer to its disc.
  hs::Obstacles circle;
  circle.circles.push_back(hs::Circle{hs::Vector2d(0.75, 0.7), 0.3});
  hs::Se2System wide;
  wide.robot_radius = 0.3;
  EXPECT_NEAR(hs::se2_system_clearance(circle, wide, hs::Pose2::Zero()), 0.1, 1e-12);  // disc: 0.7 − 0.3 − 0.3
  EXPECT_NEAR(hs::certify_path(hs::Pose2::Zero().transpose(), 2.0, 0.4, circle).min_clearance, 0.2, 1e-12);
}
