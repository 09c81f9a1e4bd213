// The `ekf` localisation model (localizer.hpp, docs/localization.md): each robot's
// odometry (OdometryDrift, as in the other models) is the EKF's prediction, with the
// covariance growing by diag(σ_xy², σ_xy², σ_θ²) per metre travelled. Every
// round(control_rate / correction_rate) control steps each robot takes a registration
// scan (streams correction_robot1/2, as map correction) and
//   1. laser odometry: registers it against its previous scan (scan_matcher.hpp) and
//      fuses the measured motion with the wheel odometry's over the same stretch;
//   2. map update: registers it against the prior map (map_matcher.hpp, Cauchy weights)
//      and updates the EKF per eigen-direction of the fit's information, gating each
//      direction by its Mahalanobis distance (pose_filter.hpp); directions the scan does
//      not observe stay with the odometry.
// The scan is then kept, placed at the updated belief, as the next laser-odometry reference.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sim/localizer.hpp"
#include "sim/map_matcher.hpp"
#include "sim/pose_filter.hpp"
#include "sim/random_streams.hpp"
#include "sim/scan_matcher.hpp"

namespace hyperspring::detail {

namespace {

/// The start pose is known to 1 mm and 1 mrad.
const Eigen::Matrix3d kInitial = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();

PoseFilterSettings filter_settings(const LocalizationSettings& l) {
  PoseFilterSettings f;
  f.drift_xy = l.drift_xy;
  f.drift_theta = l.drift_theta;
  f.gating = l.ekf_gating;
  f.gate = l.ekf_gate;
  f.measurement_floor = l.ekf_measurement_floor;
  return f;
}

class EkfLocalizer final : public Localizer {
 public:
  explicit EkfLocalizer(const Scene& scene)
      : odometry_(scene.localization, scene.seed),
        laser_(scene.laser),
        matcher_(scene.prior_obstacles(), scene.localization.correction_max_distance),
        filter_{{PoseFilter(filter_settings(scene.localization), kInitial),
                 PoseFilter(filter_settings(scene.localization), kInitial)}},
        rng_{{std::mt19937_64(stream_seed(scene.seed, Stream::correction_robot1)),
              std::mt19937_64(stream_seed(scene.seed, Stream::correction_robot2))}},
        laser_odometry_(scene.localization.ekf_laser_odometry) {
    const LocalizationSettings& l = scene.localization;
    every_ = std::max(1L, std::lround(scene.controller.control_rate / l.correction_rate));
    stride_ = l.correction_beam_stride;
    match_.min_points = l.correction_min_points;
    match_.max_distance = l.correction_max_distance;
    match_.min_inlier_fraction = l.correction_min_inlier_fraction;
    match_.huber = std::max(0.02, 3.0 * laser_.noise_std);  // Cauchy scale: three laser σ, at least 2 cm
    match_.cauchy = true;
    scan_match_.max_distance = l.correction_max_distance;
    scan_match_.kernel = match_.huber;
    scan_match_.min_points = std::max(3, l.correction_min_points / 2);
    noise2_ = laser_.noise_std * laser_.noise_std;
  }

  const char* name() const override { return "ekf"; }

  Pose2 believed(int robot, const Pose2& true_pose) const override {
    return odometry_.believed(robot, true_pose) + offset_[static_cast<std::size_t>(robot)];
  }

  void advance(const std::array<double, 2>& distance) override {
    odometry_.advance(distance);
    for (std::size_t i = 0; i < 2; ++i) {
      const Eigen::Matrix3d before = filter_[i].covariance();
      filter_[i].predict(distance[i]);
      added_[i] += filter_[i].covariance() - before;
    }
  }
  double variance(int robot) const override {
    const Eigen::Matrix3d& P = filter_[static_cast<std::size_t>(robot)].covariance();
    return 0.5 * (P(0, 0) + P(1, 1));
  }
  Eigen::Matrix3d covariance(int robot) const override { return filter_[static_cast<std::size_t>(robot)].covariance(); }

  bool correct(long step, const Box2dWorld& world, const std::array<Pose2, 2>& truth, int* rejected) override {
    *rejected = 0;
    if (step % every_ != 0) return false;
    bool changed = false;
    for (int i = 0; i < 2; ++i) {
      const std::size_t ii = static_cast<std::size_t>(i);
      const std::vector<Vector2d> local = registration_scan(world, laser_, stride_, truth[ii], rng_[ii]);
      if (laser_odometry_) changed |= scan_to_scan(i, local, truth[ii]);
      added_[ii].setZero();
      changed |= map_update(i, local, truth[ii], rejected);
      previous_[ii].set_reference(local, believed(i, truth[ii]), scan_match_);
    }
    return changed;
  }

  const LocalizationStats& stats() const override { return stats_; }

 private:
  /// Laser odometry of robot i since its previous scan; true if the belief moved.
  bool scan_to_scan(int i, const std::vector<Vector2d>& local, const Pose2& truth) {
    const std::size_t ii = static_cast<std::size_t>(i);
    if (!previous_[ii].has_reference()) return false;
    const Pose2 guess = believed(i, truth);
    const ScanMatch m = previous_[ii].match(local, guess, scan_match_);
    if (!m.ok) return false;
    Pose2 x = guess;
    const double s2 = std::max(m.weighted_variance, noise2_);
    // wheel = 0, measured = m.pose − guess: the motion both saw, relative to where the wheels put it.
    if (filter_[ii].fuse_motion(&x, Pose2::Zero(), m.pose - guess, m.information, s2, added_[ii]) == 0) return false;
    ++stats_.laser_odometry;
    offset_[ii] += x - guess;
    return true;
  }

  /// Registration of robot i against the prior map and the EKF update; true if the belief moved.
  bool map_update(int i, const std::vector<Vector2d>& local, const Pose2& truth, int* rejected) {
    const std::size_t ii = static_cast<std::size_t>(i);
    const Pose2 guess = believed(i, truth);
    const MatchResult m = matcher_.match(local, guess, match_);
    switch (m.status) {
      case MatchStatus::accepted: break;
      case MatchStatus::few_points: ++stats_.rejected_few_points; ++*rejected; return false;
      case MatchStatus::map_mismatch: ++stats_.rejected_map_mismatch; ++*rejected; return false;
      case MatchStatus::degenerate: ++stats_.rejected_degenerate; ++*rejected; return false;
    }
    Pose2 x = guess;
    const FilterUpdate u = filter_[ii].update(&x, m.pose, m.information, std::max(m.weighted_variance, noise2_));
    stats_.gated += u.gated;
    stats_.unobserved += u.unobserved;
    if (u.applied == 0) {
      ++*rejected;
      return false;
    }
    ++stats_.corrections;
    if (u.applied < 3) ++stats_.partial;
    offset_[ii] += x - guess;
    return true;
  }

  Odometry odometry_;
  LaserSettings laser_;
  MapMatcher matcher_;
  std::array<PoseFilter, 2> filter_;
  std::array<ScanToScan, 2> previous_;
  std::array<Eigen::Matrix3d, 2> added_{{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()}};
  std::array<std::mt19937_64, 2> rng_;
  std::array<Pose2, 2> offset_{{Pose2::Zero(), Pose2::Zero()}};  // corrections on top of the drift
  bool laser_odometry_ = true;
  long every_ = 1;
  int stride_ = 1;
  double noise2_ = 0.0;
  MatchSettings match_;
  ScanMatchSettings scan_match_;
  LocalizationStats stats_;
};

}  // namespace

std::unique_ptr<Localizer> make_ekf_localizer(const Scene& scene) { return std::make_unique<EkfLocalizer>(scene); }

}  // namespace hyperspring::detail
