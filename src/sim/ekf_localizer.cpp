// The `ekf` localisation model (localizer.hpp, docs/localization.md): each robot's
// odometry (OdometryDrift, as in the other models) is the EKF's prediction, with the
// covariance growing by diag(σ_xy², σ_xy², σ_θ²) per metre travelled. Every
// round(control_rate / correction_rate) control steps each robot takes a registration
// scan (streams correction_robot1/2, as map correction), beams about 1° apart, and
//   1. laser odometry: registers it against its keyframe scan (scan_matcher.hpp: surfaces
//      point-to-line, edges such as door jambs point-to-point) and updates the EKF
//      through the keyframe's clone (pose_filter.hpp), gated;
//   2. map update: registers every return of it against the prior map (map_matcher.hpp, Huber
//      weights, each return paired only with map surfaces facing its own surface's way) and
//      updates the EKF per eigen-direction of the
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
/// A map registration pairs a return only with map points whose normal agrees with the return's
/// surface normal within 45°: the real wall continuing where the prior map has a (misplaced)
/// door's opening never pairs with the mapped jamb's end face, which would pull along the wall.
const double kMapNormalAgreement = std::cos(kPi / 4.0);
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

/// The sensor-frame unit directions of every `stride`-th beam of `laser`.
std::vector<Vector2d> beam_units(const LaserSettings& laser, int stride) {
  std::vector<Vector2d> out;
  for (int k = 0; k < (laser.beams + stride - 1) / stride; ++k) {
    const double a = laser.angle_min + k * stride * laser.angle_increment;
    out.emplace_back(std::cos(a), std::sin(a));
  }
  return out;
}

/// The registration scan (into *out) of the beams `units` (every `stride`-th beam) from the true
/// `pose`, in beam order, with the laser's dropouts and noise drawn from `rng` (the draw order of
/// registration_scan).
void range_scan(const Box2dWorld& world, const LaserSettings& laser, int stride, const std::vector<Vector2d>& units,
                const Pose2& pose, std::mt19937_64& rng, RangeScan* out) {
  out->angle_min = laser.angle_min;
  out->angle_increment = stride * laser.angle_increment;
  const std::size_t n = units.size();
  out->full_turn = static_cast<double>(n) * out->angle_increment >= kTwoPi - 0.5 * out->angle_increment;
  out->range.assign(n, std::numeric_limits<double>::quiet_NaN());
  out->unit = units;
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d& u = units[k];
    const Vector2d dir(c * u.x() - s * u.y(), s * u.x() + c * u.y());
    double r = world.ray_cast(pose.head<2>(), dir, laser.range_max);
    if (laser.dropout_probability > 0.0 && uniform01(rng) < laser.dropout_probability) continue;
    if (!std::isfinite(r)) continue;
    if (laser.noise_std > 0.0) r += laser.noise_std * standard_normal(rng);
    if (r > laser.range_max || r < laser.range_min) continue;
    out->range[k] = r;
  }
}

/// The map registration's input: every `every`-th return of `scan` in the sensor frame, with its
/// surface normal from `features` (the scan's features, one per return; empty: no normals); the
/// scan carries its beams' unit directions.
void subsample(const RangeScan& scan, const ScanFeatures& features, int every, std::vector<Vector2d>* points,
               std::vector<Vector2d>* normals) {
  points->clear();
  normals->clear();
  std::size_t j = 0;  // index of beam k's return among the returns
  for (std::size_t k = 0; k < scan.range.size(); ++k) {
    const double r = scan.range[k];
    if (!std::isfinite(r)) continue;
    if (k % static_cast<std::size_t>(every) == 0) {
      points->push_back(r * scan.unit[k]);
      normals->push_back(j < features.normals.size() ? features.normals[j] : Vector2d::Zero());
    }
    ++j;
  }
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
    // The map registration uses every return of the registration scan (beams about 1° apart): past
    // a wall, correction_beam_stride-th beams alone leave too few returns to register at all.
    if (!laser_odometry_) scan_stride_ = l.correction_beam_stride;  // the map registration's beams only
    units_ = beam_units(laser_, scan_stride_);
    match_.min_points = l.correction_min_points;
    match_.max_distance = l.correction_max_distance;
    match_.min_inlier_fraction = l.correction_min_inlier_fraction;
    // Huber weights at three laser σ (at least 2 cm), as map correction: the registration sees what
    // the map says along every direction it constrains, and the filter's gate decides.
    match_.huber = std::max(0.02, 3.0 * laser_.noise_std);
    match_.cauchy = kMapCauchy;
    match_.normal_agreement = kMapNormalAgreement;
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
      range_scan(world, laser_, scan_stride_, units_, truth[ii], rng_[ii], &scan_);
      const RangeScan& scan = scan_;
      ScanFeatures features;
      bool keep = false;
      if (laser_odometry_) {
        features = extract_features(scan, scan_match_);
        changed |= keyframe_odometry(i, features, truth[ii], &keep);
      }
      subsample(scan, features, map_every_, &map_points_, &map_normals_);
      changed |= map_update(i, truth[ii], rejected);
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
  bool map_update(int i, const Pose2& truth, int* rejected) {
    const std::size_t ii = static_cast<std::size_t>(i);
    const Pose2 guess = believed(i, truth);
    const MatchResult m = matcher_.match(map_points_, guess, match_, &map_normals_);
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
  int map_every_ = 1;    // registration-scan beams per map-registration return (every one)
  double noise2_ = 0.0;
  MatchSettings match_;
  ScanMatchSettings scan_match_;
  std::vector<Vector2d> map_points_, map_normals_;  // the map registration's input, reused
  std::vector<Vector2d> units_;                     // the registration beams' directions (sensor frame)
  RangeScan scan_;                                  // the last registration scan, reused
  LocalizationStats stats_;
};

}  // namespace

std::unique_ptr<Localizer> make_ekf_localizer(const Scene& scene) { return std::make_unique<EkfLocalizer>(scene); }

}  // namespace hyperspring::detail
