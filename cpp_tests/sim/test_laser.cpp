// The simulated laser (Box2D ray casts refined in double on the exact shapes) and
// the odometry drift of the believed poses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hyperspring/sim/scene.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "sim/sim_test_scenes.hpp"
#include "test_utils.hpp"

namespace hs = hyperspring;
using hs::testing::open_scene;

namespace {


// Robot 2 sits at (0.75, 0); a 1 × 4 m box has its left face at x = 2.0 (y in [−2, 2]).
hs::Scene wall_scene() {
  hs::Scene s = open_scene();
  s.laser = hs::LaserSettings{};  // the paper's 1000 beams
  s.obstacles.boxes.push_back(hs::BoxObstacle{hs::Vector2d(2.5, 0.0), 1.0, 4.0, 0.0});
  s.goal = hs::Pose2(-1.0, 0.0, 0.0);
  return s;
}

// A closed 4.4 × 4.4 m room: every beam returns within 4 m.
hs::Scene room_scene() {
  hs::Scene s = open_scene();
  s.workspace.lower = hs::Vector2d(-2.2, -2.2);
  s.workspace.upper = hs::Vector2d(2.2, 2.2);
  s.workspace.walls = true;
  s.laser = hs::LaserSettings{};
  s.goal = hs::Pose2(1.0, 0.0, 0.0);
  return s;
}

}  // namespace

TEST(Laser, RangesToAWallAreExactDespiteFloat) {
  hs::Simulator sim(wall_scene());
  const hs::LaserScan scan = sim.scan(1);
  ASSERT_EQ(scan.ranges.size(), 1000);
  EXPECT_DOUBLE_EQ(scan.angle_min, -hs::kPi);
  EXPECT_NEAR(scan.angle_increment, 0.36 * hs::kPi / 180.0, 1e-15);
  EXPECT_NEAR(scan.angle_max, hs::kPi - scan.angle_increment, 1e-12);
  EXPECT_EQ(scan.pose_true.head<2>(), hs::Vector2d(0.75, 0.0));
  // Beam 500 points along +x: the face is 1.25 m away.
  EXPECT_NEAR(scan.ranges[500], 1.25, 1e-4);
  int checked = 0;
  for (Eigen::Index k = 0; k < 1000; ++k) {
    const double a = scan.angle_min + static_cast<double>(k) * scan.angle_increment;
    if (std::abs(a) < std::atan2(2.0, 1.25) - 0.01) {
      EXPECT_NEAR(scan.ranges[k], 1.25 / std::cos(a), 1e-4) << "beam " << k;
      ++checked;
    } else if (std::abs(a) > std::atan2(2.0, 1.25) + 0.01 && std::abs(a) < hs::kPi - 0.01) {
      // Beams that miss the box return nothing; beams pointing back (−x) see only
      // robot 1 and the object, which the laser never hits.
      EXPECT_EQ(scan.ranges[k], std::numeric_limits<double>::infinity()) << "beam " << k;
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(Laser, RobotsAndObjectAreNeverHit) {
  hs::Simulator sim(wall_scene());
  // Robot 1 at (−0.75, 0): its +x beam passes under the object and through robot 2.
  const hs::LaserScan scan = sim.scan(0);
  EXPECT_NEAR(scan.ranges[500], 2.75, 1e-4);
  // Backwards there is nothing at all.
  EXPECT_EQ(scan.ranges[0], std::numeric_limits<double>::infinity());
}

TEST(Laser, BeamsBeyondRangeMaxReturnNothing) {
  hs::Scene s = wall_scene();
  s.laser.range_max = 1.0;  // the face is 1.25 m away
  hs::Simulator sim(s);
  const hs::LaserScan scan = sim.scan(1);
  EXPECT_EQ(scan.valid_returns(), 0);
  s.laser.range_max = 4.0;
  s.laser.range_min = 1.5;  // too close: −inf (REP 117)
  hs::Simulator sim2(s);
  EXPECT_EQ(sim2.scan(1).ranges[500], -std::numeric_limits<double>::infinity());
}

TEST(Laser, PointsWorldUseThePoseGiven) {
  hs::Simulator sim(wall_scene());
  const hs::LaserScan scan = sim.scan(1);
  const hs::RowMatrixX2d pts = scan.points_world(scan.pose_true);
  ASSERT_EQ(pts.rows(), scan.valid_returns());
  for (Eigen::Index i = 0; i < pts.rows(); ++i) {
    // Every return lies on the box's boundary: its left face, or top/bottom faces.
    const bool on_face = std::abs(pts(i, 0) - 2.0) < 1e-6 || std::abs(std::abs(pts(i, 1)) - 2.0) < 1e-6;
    EXPECT_TRUE(on_face) << pts.row(i);
  }
}

TEST(Laser, NoiseStatisticsMatchTheSettings) {
  hs::Scene exact = room_scene();
  hs::Scene noisy = room_scene();
  noisy.laser.noise_std = 0.01;
  hs::Simulator a(exact), b(noisy);
  double sum = 0.0, sum2 = 0.0;
  long n = 0;
  for (int rep = 0; rep < 4; ++rep) {
    for (int r = 0; r < 2; ++r) {
      const hs::LaserScan sa = a.scan(r), sb = b.scan(r);
      for (Eigen::Index k = 0; k < sa.ranges.size(); ++k) {
        ASSERT_TRUE(std::isfinite(sa.ranges[k]));
        const double e = sb.ranges[k] - sa.ranges[k];
        sum += e;
        sum2 += e * e;
        ++n;
      }
    }
  }
  ASSERT_EQ(n, 8000);
  const double mean = sum / n;
  const double stddev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::abs(mean), 4.0 * 0.01 / std::sqrt(static_cast<double>(n)));
  EXPECT_NEAR(stddev, 0.01, 0.0005);  // ±5 %: ~6 standard errors of a 8000-sample std
}

TEST(Laser, DropoutFraction) {
  hs::Scene s = room_scene();
  s.laser.dropout_probability = 0.2;
  hs::Simulator sim(s);
  long dropped = 0, n = 0;
  for (int rep = 0; rep < 5; ++rep)
    for (int r = 0; r < 2; ++r) {
      const hs::LaserScan scan = sim.scan(r);
      for (Eigen::Index k = 0; k < scan.ranges.size(); ++k, ++n) dropped += std::isinf(scan.ranges[k]) ? 1 : 0;
    }
  EXPECT_NEAR(static_cast<double>(dropped) / n, 0.2, 0.02);  // 5 standard errors for n = 10000
}

TEST(Laser, ScansAreSeededAndDeterministic) {
  hs::Scene s = room_scene();
  s.laser.noise_std = 0.02;
  s.laser.dropout_probability = 0.1;
  hs::Simulator a(s), b(s);
  EXPECT_EQ(a.scan(0).ranges, b.scan(0).ranges);
  s.seed = 7;
  hs::Simulator c(s);
  EXPECT_NE(a.scan(1).ranges, c.scan(1).ranges);
}

TEST(Localization, DriftOffBelievedIsTrueExactly) {
  hs::Scene s = open_scene();
  const hs::SimulationResult r = hs::Simulator(s).run();
  ASSERT_TRUE(r.reached_goal);
  EXPECT_TRUE(r.robot1_believed == r.robot1_true);
  EXPECT_TRUE(r.robot2_believed == r.robot2_true);
}

TEST(Localization, DriftStdGrowsWithSqrtDistance) {
  const hs::LocalizationSettings L{0.02, 0.01};
  const int runs = 3000;
  std::vector<double> x1, x16, t16;
  for (int i = 0; i < runs; ++i) {
    hs::OdometryDrift d(L, static_cast<std::uint64_t>(i) * 7919u + 1u);
    for (int k = 0; k < 10; ++k) d.advance(0.1);  // 1 m
    x1.push_back(d.error().x());
    for (int k = 0; k < 150; ++k) d.advance(0.1);  // 16 m
    x16.push_back(d.error().y());
    t16.push_back(d.error().z());
  }
  const auto std_of = [](const std::vector<double>& v) {
    double s = 0.0, s2 = 0.0;
    for (double x : v) {
      s += x;
      s2 += x * x;
    }
    const double m = s / v.size();
    return std::sqrt(s2 / v.size() - m * m);
  };
  EXPECT_NEAR(std_of(x1), 0.02 * 1.0, 0.02 * 0.08);
  EXPECT_NEAR(std_of(x16), 0.02 * 4.0, 0.08 * 0.08);
  EXPECT_NEAR(std_of(t16), 0.01 * 4.0, 0.04 * 0.08);
}

TEST(Localization, DriftOnInTheLoopGrowsWithDistance) {
  hs::Scene s = open_scene();
  // The drift model itself: open loop, each robot on its own estimate (defaults would correct it).
  s.localization.model = "open_loop_drift";
  s.controller.formation = hs::FormationControl::independent;
  s.localization.drift_xy = 0.02;
  s.localization.drift_theta = 0.01;
  s.controller.goal_tolerance = 0.3;
  const hs::SimulationResult r = hs::Simulator(s).run();
  const Eigen::Index T = r.t.size();
  ASSERT_GT(T, 10);
  EXPECT_EQ((r.robot1_believed.row(0) - r.robot1_true.row(0)).norm(), 0.0);
  EXPECT_GT((r.robot1_believed.row(T - 1) - r.robot1_true.row(T - 1)).norm(), 0.0);
  // Error variance ∝ distance: averaged over both robots and a few seeds the late error exceeds the early one.
  double early = 0.0, late = 0.0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    s.seed = seed;
    const hs::SimulationResult q = hs::Simulator(s).run();
    const Eigen::Index n = q.t.size();
    for (const auto* pair : {&q.robot1_true, &q.robot2_true}) {
      const hs::PoseMatrix& tru = *pair;
      const hs::PoseMatrix& bel = pair == &q.robot1_true ? q.robot1_believed : q.robot2_believed;
      early += (bel.row(n / 10).head<2>() - tru.row(n / 10).head<2>()).squaredNorm();
      late += (bel.row(n - 1).head<2>() - tru.row(n - 1).head<2>()).squaredNorm();
    }
  }
  EXPECT_GT(late, 2.0 * early);
}
