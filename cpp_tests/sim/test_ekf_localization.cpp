// The `ekf` localisation model: the SE(2) pose filter alone (prediction, gated
// per-direction updates, directions left to odometry, laser odometry through the keyframe
// clone and the map registrations it rejects), the scan-to-keyframe matcher (door jambs
// measure along a wall, a plain wall does not) and in the closed loop (laser odometry
// where the prior map offers nothing, the believed covariance in the result).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "hyperspring/sim/simulator.hpp"
#include "sim/map_matcher.hpp"
#include "sim/pose_filter.hpp"
#include "sim/scan_matcher.hpp"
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

TEST(PoseFilter, LaserOdometryFromTheKeyframeBoundsTheDriftByTheKeyframesCovariance) {
  hd::PoseFilter f(drift(), kStart);
  const hs::Pose2 key(1.0, 2.0, 0.3);
  f.set_keyframe(key);
  f.predict(4.0);  // σ_xy = 6 cm since the keyframe
  // The truth moved by (0.8, 0.1, 0.05) in the keyframe's frame; the odometry believes 4 cm more along x.
  const hs::Pose2 truth(1.0 + 0.8 * std::cos(0.3) - 0.1 * std::sin(0.3), 2.0 + 0.8 * std::sin(0.3) + 0.1 * std::cos(0.3), 0.35);
  hs::Pose2 x = truth + hs::Pose2(0.04, 0.0, 0.0);
  const hd::FilterUpdate u = f.keyframe_update(&x, key, truth, kRich, 4e-4);  // the scans see the true motion
  EXPECT_EQ(u.applied, 3);
  EXPECT_NEAR(x.x(), truth.x(), 2e-3);
  EXPECT_NEAR(x.y(), truth.y(), 2e-3);
  // The pose is now known about as well as the keyframe was (1 mm) plus the registration's 3 mm floor.
  EXPECT_LT(f.covariance()(0, 0), 2e-5);
  EXPECT_GT(f.covariance()(0, 0), 0.003 * 0.003 * 0.5);
  EXPECT_THROW(hd::PoseFilter(drift(), kStart).keyframe_update(&x, key, truth, kRich, 4e-4), std::invalid_argument);
}

TEST(PoseFilter, AMapMatchContradictingTheLaserOdometryIsRejected) {
  // A map registration 10 cm off along x: plausible against the odometry alone (σ 6 cm) …
  hd::PoseFilter odometry_only(drift(), kStart);
  odometry_only.set_keyframe(hs::Pose2::Zero());
  odometry_only.predict(4.0);
  hs::Pose2 a(2.0, 0.0, 0.0);
  const hs::Pose2 map_says = a + hs::Pose2(0.10, 0.0, 0.0);
  EXPECT_EQ(odometry_only.update(&a, map_says, kRich, 4e-4).applied, 3);
  EXPECT_GT(a.x(), 2.05);
  // … but not once the laser odometry has measured the motion since the keyframe: the map is wrong there.
  hd::PoseFilter f(drift(), kStart);
  f.set_keyframe(hs::Pose2::Zero());
  f.predict(4.0);
  hs::Pose2 b(2.0, 0.0, 0.0);
  ASSERT_EQ(f.keyframe_update(&b, hs::Pose2::Zero(), b, kRich, 4e-4).applied, 3);
  const hd::FilterUpdate u = f.update(&b, map_says, kRich, 4e-4);
  EXPECT_EQ(u.gated, 1);
  EXPECT_EQ(u.applied, 2);
  EXPECT_GT(u.max_mahalanobis2, 9.0);
  EXPECT_NEAR(b.x(), 2.0, 1e-9);
  // Without the gate the map's error comes back.
  hd::PoseFilterSettings off = drift();
  off.gating = false;
  hd::PoseFilter g(off, kStart);
  g.set_keyframe(hs::Pose2::Zero());
  g.predict(4.0);
  hs::Pose2 c(2.0, 0.0, 0.0);
  g.keyframe_update(&c, hs::Pose2::Zero(), c, kRich, 4e-4);
  for (int k = 0; k < 20; ++k) {  // the map registration, every 0.2 m, unweighed against the laser odometry
    g.predict(0.2);
    EXPECT_EQ(g.update(&c, map_says, kRich, 4e-4).applied, 3);
  }
  EXPECT_GT(c.x(), 2.05);
}

namespace {

/// A scan by exact ray casting against segments (no noise), beams 1° apart over a full turn.
hd::RangeScan cast(const std::vector<std::array<hs::Vector2d, 2>>& walls, const hs::Pose2& pose, double range_max = 4.0) {
  hd::RangeScan s;
  s.angle_min = -hs::kPi;
  s.angle_increment = hs::kPi / 180.0;
  s.full_turn = true;
  for (int k = 0; k < 360; ++k) {
    const double a = pose.z() + s.angle_min + k * s.angle_increment;
    const hs::Vector2d d(std::cos(a), std::sin(a)), o = pose.head<2>();
    double best = std::numeric_limits<double>::quiet_NaN();
    for (const auto& w : walls) {
      const hs::Vector2d e = w[1] - w[0];
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      const hs::Vector2d r = w[0] - o;
      const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / den, u = (d.x() * r.y() - d.y() * r.x()) / den;
      if (t > 0.0 && t <= range_max && u >= 0.0 && u <= 1.0 && !(t >= best)) best = t;
    }
    s.range.push_back(best);
  }
  return s;
}

/// A wall along y at x = 2 (front face), 0.2 m thick; with a door 1 m wide around y = 0.3 if `door`.
std::vector<std::array<hs::Vector2d, 2>> wall(bool door) {
  using V = hs::Vector2d;
  if (!door) return {{V(2.0, -6.0), V(2.0, 6.0)}, {V(2.2, -6.0), V(2.2, 6.0)}};
  return {{V(2.0, -6.0), V(2.0, -0.2)}, {V(2.0, 0.8), V(2.0, 6.0)},   // front faces
          {V(2.0, -0.2), V(2.2, -0.2)}, {V(2.0, 0.8), V(2.2, 0.8)},   // jamb faces
          {V(2.2, -6.0), V(2.2, -0.2)}, {V(2.2, 0.8), V(2.2, 6.0)}};  // back faces
}

double along_y_information(const Eigen::Matrix3d& information) { return information(1, 1); }

}  // namespace

TEST(ScanToScan, DoorJambEdgesMeasureTheMotionAlongTheWall) {
  hd::ScanMatchSettings st;
  const hs::Pose2 key(0.0, 0.0, 0.1), now(0.4, 0.12, 0.12);
  const hd::ScanFeatures kf = hd::extract_features(cast(wall(true), key), st);
  EXPECT_GE(kf.edge_count, 2);  // both jambs
  hd::ScanToScan ref;
  ref.set_reference(kf, key, st);
  const hd::ScanFeatures cur = hd::extract_features(cast(wall(true), now), st);
  const hs::Pose2 guess = now + hs::Pose2(0.02, -0.06, 0.0);  // odometry 6 cm off along the wall
  const hd::ScanMatch m = ref.match(cur, guess, st);
  ASSERT_TRUE(m.ok);
  EXPECT_GE(m.edges, 1);  // the jamb whose end face the sensor does not see
  EXPECT_NEAR(m.pose.x(), now.x(), 0.005);
  EXPECT_NEAR(m.pose.y(), now.y(), 0.02);   // along the wall: from the edges alone (beams 1° apart)
  EXPECT_GE(along_y_information(m.information), 1.0);
}

TEST(ScanToScan, AJambsFrontCornerIsFoundWhereItsEndFaceIsInView) {
  hd::ScanMatchSettings st;
  const hs::Pose2 at(1.6, 0.3, 0.0);  // 0.4 m before the wall, the lower jamb's end face in view
  const hd::ScanFeatures f = hd::extract_features(cast(wall(true), at), st);
  ASSERT_GE(f.corner_count, 1);
  double best = 1.0;
  for (std::size_t k = 0; k < f.points.size(); ++k)
    if (f.corners[k]) best = std::min(best, (f.points[k] - hs::Vector2d(0.4, -0.5)).norm());  // (2, −0.2) − (1.6, 0.3)
  EXPECT_LT(best, 0.01);  // the two lines' intersection, not the nearest return
}

TEST(ScanToScan, APlainWallLeavesTheDirectionAlongItToOdometry) {
  hd::ScanMatchSettings st;
  const hs::Pose2 key(0.0, 0.0, 0.0), now(0.4, 0.1, 0.0);
  hd::ScanToScan ref;
  const hd::ScanFeatures kf = hd::extract_features(cast(wall(false), key), st);
  EXPECT_EQ(kf.edge_count, 0);  // where the wall runs out of range is no edge
  ref.set_reference(kf, key, st);
  const hs::Pose2 guess = now + hs::Pose2(0.03, -0.06, 0.0);
  const hd::ScanMatch m = ref.match(hd::extract_features(cast(wall(false), now), st), guess, st);
  ASSERT_TRUE(m.ok);
  EXPECT_NEAR(m.pose.x(), now.x(), 0.005);     // across the wall: registered
  EXPECT_NEAR(m.pose.y(), guess.y(), 1e-9);    // along it: nothing observed, the guess kept
  EXPECT_LT(along_y_information(m.information), 1e-6);
  // And the filter leaves that direction to the odometry.
  hd::PoseFilter f(drift(), kStart);
  f.set_keyframe(key);
  f.predict(1.0);
  hs::Pose2 x = guess;
  const hd::FilterUpdate u = f.keyframe_update(&x, key, m.pose, m.information, 4e-4);
  EXPECT_GE(u.unobserved, 1);
  EXPECT_NEAR(x.y(), guess.y(), 1e-3);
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

namespace {

/// The wall of wall(true) as the prior map has it: the door `shift` [m] along the wall (y).
hs::Obstacles mapped_wall(double shift) {
  hs::Obstacles o;
  const double lo = -0.2 + shift, hi = 0.8 + shift;  // the mapped opening
  o.polygons = {hs::make_box(hs::Vector2d(2.1, 0.5 * (lo - 6.0)), 0.2, lo + 6.0),
                hs::make_box(hs::Vector2d(2.1, 0.5 * (hi + 6.0)), 0.2, 6.0 - hi)};
  return o;
}

/// The returns of `scan` in the sensor frame, 1 cm short and long in turn (the laser's noise,
/// deterministic: half the returns lie behind the surface they hit), and their surface normals
/// (extract_features' of the exact scan).
void returns_and_normals(const hd::RangeScan& scan, const hd::ScanFeatures& f, std::vector<hs::Vector2d>* points,
                         std::vector<hs::Vector2d>* normals) {
  std::size_t j = 0;
  for (std::size_t k = 0; k < scan.range.size(); ++k) {
    const double r = scan.range[k] + (k % 2 ? 0.01 : -0.01), a = scan.angle_min + static_cast<double>(k) * scan.angle_increment;
    if (!std::isfinite(r)) continue;
    points->emplace_back(r * std::cos(a), r * std::sin(a));
    normals->push_back(f.normals[j++]);
  }
}

}  // namespace

TEST(MapMatcher, ReturnsPairOnlyWithMapSurfacesFacingTheirWaySoAMisplacedJambDoesNotPullAlongTheWall) {
  hd::ScanMatchSettings st;
  const hs::Pose2 truth(1.0, 0.3, 0.0);  // 1 m before the wall, facing the door
  const hd::RangeScan scan = cast(wall(true), truth);
  std::vector<hs::Vector2d> points, normals;
  returns_and_normals(scan, hd::extract_features(scan, st), &points, &normals);
  const hd::MapMatcher map(mapped_wall(-0.4), 0.25);  // the prior map's door 0.4 m off along the wall
  hd::MatchSettings ms;
  ms.min_points = 10;
  ms.huber = 0.06;
  // Without normals the real wall where the map has its opening pairs with the mapped jamb's end
  // face (a return behind the front face's line is nearer the end face's interior than the front
  // face's end): the fit, started at the true pose, slides along the wall (here beyond the gate,
  // so that the registration is refused as a map mismatch).
  const hd::MatchResult plain = map.match(points, truth, ms);
  EXPECT_TRUE(plain.status != hd::MatchStatus::accepted || std::abs(plain.pose.y() - truth.y()) > 0.02);
  // With normals no return pairs across a 90° turn of the surface: the fit stays at the true pose.
  ms.normal_agreement = std::cos(hs::kPi / 4.0);
  const hd::MatchResult faced = map.match(points, truth, ms, &normals);
  ASSERT_EQ(faced.status, hd::MatchStatus::accepted);
  EXPECT_LT(std::abs(faced.pose.y() - truth.y()), 0.005);
  EXPECT_LT(std::abs(faced.pose.x() - truth.x()), 0.005);
  // Off (the default), the normals change nothing: map_correction's registration stays as it was.
  ms.normal_agreement = -2.0;
  const hd::MatchResult off = map.match(points, truth, ms, &normals);
  EXPECT_EQ(off.pose, plain.pose);
  EXPECT_EQ(off.matched, plain.matched);
  // One normal per return, or a clear error.
  normals.pop_back();
  EXPECT_THROW(map.match(points, truth, ms, &normals), std::invalid_argument);
}
