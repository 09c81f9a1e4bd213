// The `ekf` localisation model (localizer.hpp, docs/localization.md): each robot's
// odometry (OdometryDrift, as in the other models) is the EKF's prediction, with the
// covariance growing by diag(σ_xy², σ_xy², σ_θ²) per metre travelled. Every
// round(control_rate / correction_rate) control steps each robot takes a registration
// scan (streams correction_robot1/2, as map correction), beams about 1° apart, and
//   1. laser odometry: registers it against its keyframe scan (scan_matcher.hpp: surfaces
//      point-to-line, edges such as door jambs point-to-point) and updates the EKF
//      through the keyframe's clone (pose_filter.hpp), gated;
//   2. map update: registers every correction_beam_stride-th beam against the prior map
//      (map_matcher.hpp, Cauchy weights) and updates the EKF per eigen-direction of the
//      fit's information, gating each direction by its Mahalanobis distance against the
//      covariance the laser odometry has tightened: a map registration that disagrees
//      with the laser odometry beyond both covariances is the map's error. Directions the
//      scan does not observe stay with the odometry.
//   3. a new keyframe, placed at the updated belief, when the scan no longer overlaps the
//      keyframe's (or lies too far from it).
#include <algorithm>
#include <cmath>
#include <limits>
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
/// Laser-odometry beams about this far apart [rad].
const double kOdometrySpacing = kPi / 180.0;
/// A new keyframe when fewer of the scan's surface and edge returns pair with the keyframe's …
constexpr double kKeepOverlap = 0.5;
/// … or when the robot is farther than this from where the keyframe was taken [m].
constexpr double kKeyframeDistance = 3.0;
/// The map registration's kernel: Huber (false) or Cauchy (true).
constexpr bool kMapCauchy = false;
/// A keyframe's error along a direction its returns do not observe [m² or rad²]: as good as unknown.
constexpr double kUnobservedVariance = 1.0;

PoseFilterSettings filter_settings(const LocalizationSettings& l) {
  PoseFilterSettings f;
  f.drift_xy = l.drift_xy;
  f.drift_theta = l.drift_theta;
  f.gating = l.ekf_gating;
  f.gate = l.ekf_gate;
  f.measurement_floor = l.ekf_measurement_floor;
  return f;
}

/// The registration scan of every `stride`-th beam from the true `pose`, in beam order, with the
/// laser's dropouts and noise drawn from `rng` (the draw order of registration_scan).
RangeScan range_scan(const Box2dWorld& world, const LaserSettings& laser, int stride, const Pose2& pose,
                     std::mt19937_64& rng) {
  RangeScan out;
  out.angle_min = laser.angle_min;
  out.angle_increment = stride * laser.angle_increment;
  const int n = (laser.beams + stride - 1) / stride;
  out.full_turn = n * out.angle_increment >= kTwoPi - 0.5 * out.angle_increment;
  out.range.assign(static_cast<std::size_t>(n), std::numeric_limits<double>::quiet_NaN());
  for (int k = 0; k < n; ++k) {
    const double a = laser.angle_min + k * out.angle_increment;
    const Vector2d dir(std::cos(pose.z() + a), std::sin(pose.z() + a));
    double r = world.ray_cast(pose.head<2>(), dir, laser.range_max);
    if (laser.dropout_probability > 0.0 && uniform01(rng) < laser.dropout_probability) continue;
    if (!std::isfinite(r)) continue;
    if (laser.noise_std > 0.0) r += laser.noise_std * standard_normal(rng);
    if (r > laser.range_max || r < laser.range_min) continue;
    out.range[static_cast<std::size_t>(k)] = r;
  }
  return out;
}

/// Every `every`-th return of `scan` in the sensor frame (the map registration's input).
std::vector<Vector2d> subsample(const RangeScan& scan, int every) {
  std::vector<Vector2d> out;
  for (std::size_t k = 0; k < scan.range.size(); k += static_cast<std::size_t>(every)) {
    const double r = scan.range[k], a = scan.angle_min + static_cast<double>(k) * scan.angle_increment;
    if (std::isfinite(r)) out.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return out;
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
    scan_stride_ = std::max(1, static_cast<int>(std::lround(kOdometrySpacing / laser_.angle_increment)));
    map_every_ = std::max(1, static_cast<int>(std::lround(static_cast<double>(l.correction_beam_stride) / scan_stride_)));
    if (!laser_odometry_) scan_stride_ = l.correction_beam_stride, map_every_ = 1;  // the map registration's beams only
    match_.min_points = l.correction_min_points;
    match_.max_distance = l.correction_max_distance;
    match_.min_inlier_fraction = l.correction_min_inlier_fraction;
    // Huber weights at three laser σ (at least 2 cm), as map correction: the registration sees what
    // the map says along every direction it constrains, and the filter's gate decides.
    match_.huber = std::max(0.02, 3.0 * laser_.noise_std);
    match_.cauchy = kMapCauchy;
    scan_match_.max_distance = l.correction_max_distance;
    scan_match_.kernel = match_.huber;
    scan_match_.range_max = laser_.range_max;
    scan_match_.min_points = std::max(3, l.correction_min_points / 2);
    noise2_ = laser_.noise_std * laser_.noise_std;
  }

  const char* name() const override { return "ekf"; }

  Pose2 believed(int robot, const Pose2& true_pose) const override {
    return odometry_.believed(robot, true_pose) + offset_[static_cast<std::size_t>(robot)];
  }

  void advance(const std::array<double, 2>& distance) override {
    odometry_.advance(distance);
    for (std::size_t i = 0; i < 2; ++i) filter_[i].predict(distance[i]);
  }
  double variance(int robot) const override {
    const Eigen::Matrix3d P = filter_[static_cast<std::size_t>(robot)].covariance();
    return 0.5 * (P(0, 0) + P(1, 1));
  }
  Eigen::Matrix3d covariance(int robot) const override { return filter_[static_cast<std::size_t>(robot)].covariance(); }

  bool correct(long step, const Box2dWorld& world, const std::array<Pose2, 2>& truth, int* rejected) override {
    *rejected = 0;
    if (step % every_ != 0) return false;
    bool changed = false;
    for (int i = 0; i < 2; ++i) {
      const std::size_t ii = static_cast<std::size_t>(i);
      const RangeScan scan = range_scan(world, laser_, scan_stride_, truth[ii], rng_[ii]);
      ScanFeatures features;
      bool keep = false;
      if (laser_odometry_) {
        features = extract_features(scan, scan_match_);
        changed |= keyframe_odometry(i, features, truth[ii], &keep);
      }
      changed |= map_update(i, subsample(scan, map_every_), truth[ii], rejected);
      const Pose2 now = believed(i, truth[ii]);
      if (laser_odometry_ && (!keep || (now.head<2>() - keyframe_[ii].reference_pose().head<2>()).norm() > kKeyframeDistance))
        new_keyframe(i, features, now);
    }
    return changed;
  }

  const LocalizationStats& stats() const override { return stats_; }

 private:
  /// Laser odometry of robot i against its keyframe; true if the belief moved. *keep: the
  /// scan still overlaps the keyframe enough to keep it.
  bool keyframe_odometry(int i, const ScanFeatures& scan, const Pose2& truth, bool* keep) {
    const std::size_t ii = static_cast<std::size_t>(i);
    *keep = false;
    if (!keyframe_[ii].has_reference()) return false;
    const Pose2 guess = believed(i, truth);
    const ScanMatch m = keyframe_[ii].match(scan, guess, scan_match_);
    if (!m.ok) return false;
    *keep = m.overlap >= kKeepOverlap;
    Pose2 x = guess;
    const double s2 = std::max(m.weighted_variance, noise2_);
    const FilterUpdate u = filter_[ii].keyframe_update(&x, keyframe_[ii].reference_pose(), m.pose, m.information, s2);
    if (u.applied == 0) return false;
    ++stats_.laser_odometry;
    offset_[ii] += x - guess;
    return true;
  }

  /// `scan` taken at the belief `now` becomes robot i's keyframe; registered against itself it
  /// gives the error every later registration against it shares.
  void new_keyframe(int i, const ScanFeatures& scan, const Pose2& now) {
    const std::size_t ii = static_cast<std::size_t>(i);
    keyframe_[ii].set_reference(scan, now, scan_match_);
    const ScanMatch self = keyframe_[ii].match(scan, now, scan_match_);
    filter_[ii].set_keyframe(now, self.information, std::max(self.weighted_variance, noise2_), kUnobservedVariance);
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
  std::array<ScanToScan, 2> keyframe_;
  std::array<std::mt19937_64, 2> rng_;
  std::array<Pose2, 2> offset_{{Pose2::Zero(), Pose2::Zero()}};  // corrections on top of the drift
  bool laser_odometry_ = true;
  long every_ = 1;
  int scan_stride_ = 1;  // laser beams per registration-scan beam
  int map_every_ = 1;    // registration-scan beams per map-registration return
  double noise2_ = 0.0;
  MatchSettings match_;
  ScanMatchSettings scan_match_;
  LocalizationStats stats_;
};

}  // namespace

std::unique_ptr<Localizer> make_ekf_localizer(const Scene& scene) { return std::make_unique<EkfLocalizer>(scene); }

}  // namespace hyperspring::detail
