// The `ekf` localisation model: the SE(2) pose filter alone (prediction, gated
// per-direction updates, directions left to odometry) and in the closed loop (laser
// odometry where the prior map offers nothing, the believed covariance in the result).
#include <gtest/gtest.h>

#include <cmath>

#include "hyperspring/sim/simulator.hpp"
#include "sim/pose_filter.hpp"
#include "sim_test_scenes.hpp"

namespace hs = hyperspring;
namespace hd = hyperspring::detail;

namespace {

hd::PoseFilterSettings drift() {
  hd::PoseFilterSettings f;
  f.drift_xy = 0.03;
  f.drift_theta = 0.015;
  return f;
}

const Eigen::Matrix3d kStart = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();
/// A well-observed registration: 10⁴ unit normals' worth in every direction.
const Eigen::Matrix3d kRich = Eigen::Vector3d(1e4, 1e4, 1e4).asDiagonal();

}  // namespace

TEST(PoseFilter, CovarianceGrowsLinearlyWithTheDistanceTravelled) {
  hd::PoseFilter f(drift(), kStart);
  f.predict(4.0);
  EXPECT_NEAR(f.covariance()(0, 0), 1e-6 + 0.03 * 0.03 * 4.0, 1e-12);
  EXPECT_NEAR(f.covariance()(1, 1), 1e-6 + 0.03 * 0.03 * 4.0, 1e-12);
  EXPECT_NEAR(f.covariance()(2, 2), 1e-6 + 0.015 * 0.015 * 4.0, 1e-12);
  f.predict(5.0);
  EXPECT_NEAR(f.covariance()(0, 0), 1e-6 + 0.03 * 0.03 * 9.0, 1e-12);
  EXPECT_EQ(f.covariance()(0, 1), 0.0);
  EXPECT_THROW(f.predict(-1.0), std::invalid_argument);
}

TEST(PoseFilter, ACorrectionInsideTheGateIsAppliedWeighedByBothCovariances) {
  hd::PoseFilter f(drift(), kStart);
  f.predict(4.0);  // σ_xy = 6 cm
  hs::Pose2 x(1.0, 2.0, 0.1);
  const hs::Pose2 z = x + hs::Pose2(0.05, -0.04, 0.01);
  const double before = f.covariance()(0, 0);
  const hd::FilterUpdate u = f.update(&x, z, kRich, 4e-4);  // r = max(4e-4 / 1e4, 1e-4) = 1e-4
  EXPECT_EQ(u.applied, 3);
  EXPECT_EQ(u.gated, 0);
  const double gain = before / (before + 1e-4);
  EXPECT_NEAR(x.x(), 1.0 + gain * 0.05, 1e-9);
  EXPECT_NEAR(x.y(), 2.0 - gain * 0.04, 1e-9);
  EXPECT_NEAR(f.covariance()(0, 0), before * 1e-4 / (before + 1e-4), 1e-12);
}

TEST(PoseFilter, AnImplausibleCorrectionIsRejectedAndComesBackWithoutTheGate) {
  hd::PoseFilter f(drift(), kStart);
  f.predict(4.0);  // σ_xy = 6 cm: a 0.45 m jump along x is 7σ
  hs::Pose2 x(1.0, 2.0, 0.0);
  const hs::Pose2 z = x + hs::Pose2(0.45, 0.01, 0.0);
  const hd::FilterUpdate u = f.update(&x, z, kRich, 4e-4);
  EXPECT_EQ(u.gated, 1);
  EXPECT_EQ(u.applied, 2);       // y and θ agree with the odometry: applied
  EXPECT_GT(u.max_mahalanobis2, 9.0);
  EXPECT_NEAR(x.x(), 1.0, 1e-12);  // x kept from odometry
  EXPECT_GT(x.y(), 2.0);
  EXPECT_GT(f.covariance()(0, 0), 0.03 * 0.03 * 4.0);  // the rejected direction keeps its variance

  hd::PoseFilterSettings off = drift();
  off.gating = false;
  hd::PoseFilter g(off, kStart);
  g.predict(4.0);
  hs::Pose2 y(1.0, 2.0, 0.0);
  EXPECT_EQ(g.update(&y, z, kRich, 4e-4).applied, 3);
  EXPECT_GT(y.x(), 1.4);  // the bias the gate keeps out
}

TEST(PoseFilter, ADegenerateCorridorDirectionIsLeftToOdometry) {
  hd::PoseFilter f(drift(), kStart);
  f.predict(4.0);
  // Two walls along x: every normal is ±y, nothing constrains x.
  const Eigen::Matrix3d corridor = Eigen::Vector3d(0.0, 1e4, 1e3).asDiagonal();
  hs::Pose2 x(1.0, 0.0, 0.0);
  const double pxx = f.covariance()(0, 0), pyy = f.covariance()(1, 1);
  const hd::FilterUpdate u = f.update(&x, x + hs::Pose2(0.2, 0.02, 0.0), corridor, 4e-4);
  EXPECT_EQ(u.unobserved, 1);
  EXPECT_EQ(u.applied, 2);
  EXPECT_EQ(x.x(), 1.0);
  EXPECT_NEAR(f.covariance()(0, 0), pxx, 1e-15);
  EXPECT_LT(f.covariance()(1, 1), 0.1 * pyy);
  f.predict(1.0);
  EXPECT_NEAR(f.covariance()(0, 0), pxx + 0.03 * 0.03, 1e-12);  // and keeps growing with odometry
}

namespace {

/// Boards at alternating angles on both sides of a 6 m straight carry, none of them in the
/// prior map: the map offers nothing to register, the scans see structure from one period
/// to the next.
hs::Scene pillars(std::uint64_t seed, bool laser_odometry) {
  hs::Scene s = hs::testing::open_scene();
  s.goal = hs::Pose2(6.0, 0.0, 0.0);
  for (int k = -1; k <= 4; ++k)
    for (double y : {-1.7, 1.7})
      s.obstacles.boxes.push_back(hs::BoxObstacle{hs::Vector2d(2.0 * k + (y > 0 ? 1.0 : 0.0), y), 1.5, 0.1, (k % 2 ? 0.4 : -0.4)});
  s.localization.drift_xy = 0.03;
  s.localization.drift_theta = 0.015;
  s.localization.model = "ekf";
  s.localization.ekf_laser_odometry = laser_odometry;
  s.laser.noise_std = 0.02;
  s.seed = seed;
  s.validate();
  return s;
}

}  // namespace

TEST(EkfLocalization, LaserOdometrySlowsTheDriftWhereTheMapOffersNothing) {
  double with = 0.0, without = 0.0, with_final = 0.0, without_final = 0.0;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const hs::SimulationResult on = hs::Simulator(pillars(seed, true)).run();
    const hs::SimulationResult off = hs::Simulator(pillars(seed, false)).run();
    EXPECT_EQ(on.localization_model, "ekf");
    EXPECT_GT(on.localization_laser_odometry, 20);
    EXPECT_EQ(off.localization_laser_odometry, 0);
    EXPECT_EQ(on.localization_corrections, 0);  // nothing in the prior map to register against
    with += on.max_localization_error;
    without += off.max_localization_error;
    with_final += on.final_localization_error;
    without_final += off.final_localization_error;
  }
  // Measured: 0.24 vs 0.43 m (largest robot error, summed over the four seeds), 0.15 vs 0.26 m at the end.
  EXPECT_LT(with, 0.7 * without);
  EXPECT_LT(with_final, 0.7 * without_final);
}

TEST(EkfLocalization, TheBelievedCovarianceIsReported) {
  const hs::SimulationResult r = hs::Simulator(pillars(1, false)).run();
  ASSERT_EQ(r.localization_std.rows(), r.t.size());
  // Odometry only: σ_x grows as 0.03 √(distance), monotonically.
  const Eigen::Index T = r.localization_std.rows();
  EXPECT_GT(r.localization_std(T - 1, 0), 0.03 * std::sqrt(4.0));
  for (Eigen::Index k = 1; k < T; ++k) EXPECT_GE(r.localization_std(k, 0), r.localization_std(k - 1, 0));
  EXPECT_NEAR(r.final_localization_covariance(0, 0), r.localization_std(T - 1, 0) * r.localization_std(T - 1, 0), 1e-9);
  EXPECT_GT(r.final_localization_covariance(5, 2), 0.0);  // robot 2's θ variance
}
