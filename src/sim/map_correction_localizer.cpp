// Map-corrected localisation: each robot's odometry (OdometryDrift, as in
// open-loop drift) is registered against the prior map from the robot's own scan,
// every round(control_rate / correction_rate) control steps, both robots at the same
// step. The registration scan has its own random streams (correction_robot1/2), uses
// every correction_beam_stride-th beam of the scene's laser with its noise and
// dropouts, and its returns are placed at the believed pose. A registration that
// fails (too few matched returns, a map that disagrees with the scan, nothing
// observable) keeps the odometry estimate and is counted; docs/simulator.md.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sim/localizer.hpp"
#include "sim/map_matcher.hpp"
#include "sim/random_streams.hpp"

namespace hyperspring::detail {

namespace {

class MapCorrectionLocalizer final : public Localizer {
 public:
  explicit MapCorrectionLocalizer(const Scene& scene)
      : odometry_(scene.localization, scene.seed),
        laser_(scene.laser),
        matcher_(scene.prior_obstacles(), scene.localization.correction_max_distance),
        rng_{{std::mt19937_64(stream_seed(scene.seed, Stream::correction_robot1)),
              std::mt19937_64(stream_seed(scene.seed, Stream::correction_robot2))}} {
    const LocalizationSettings& l = scene.localization;
    rate_ = l.drift_xy * l.drift_xy;
    every_ = std::max(1L, std::lround(scene.controller.control_rate / l.correction_rate));
    stride_ = l.correction_beam_stride;
    match_.min_points = l.correction_min_points;
    match_.max_distance = l.correction_max_distance;
    match_.min_inlier_fraction = l.correction_min_inlier_fraction;
    // Huber threshold: three laser σ, at least 2 cm.
    match_.huber = std::max(0.02, 3.0 * laser_.noise_std);
  }

  const char* name() const override { return "map_correction"; }

  Pose2 believed(int robot, const Pose2& true_pose) const override {
    return odometry_.believed(robot, true_pose) + offset_[static_cast<std::size_t>(robot)];
  }

  void advance(const std::array<double, 2>& distance) override {
    odometry_.advance(distance);
    for (std::size_t i = 0; i < 2; ++i) variance_[i] += rate_ * distance[i];
  }
  double variance(int robot) const override { return variance_[static_cast<std::size_t>(robot)]; }

  bool correct(long step, const Box2dWorld& world, const std::array<Pose2, 2>& truth, int* rejected) override {
    *rejected = 0;
    if (step % every_ != 0) return false;
    bool changed = false;
    for (int i = 0; i < 2; ++i) {
      const std::size_t ii = static_cast<std::size_t>(i);
      const Pose2 guess = believed(i, truth[ii]);
      const MatchResult m = matcher_.match(scan(world, truth[ii], rng_[ii]), guess, match_);
      switch (m.status) {
        case MatchStatus::accepted:
          ++stats_.corrections;
          if (m.observed_directions < 3) ++stats_.partial;
          offset_[ii] += m.pose - guess;
          if (m.observed_directions == 3) variance_[ii] = m.variance;  // else: the unobserved part keeps its drift
          changed = true;
          break;
        case MatchStatus::few_points: ++stats_.rejected_few_points; ++*rejected; break;
        case MatchStatus::map_mismatch: ++stats_.rejected_map_mismatch; ++*rejected; break;
        case MatchStatus::degenerate: ++stats_.rejected_degenerate; ++*rejected; break;
      }
    }
    return changed;
  }

  const LocalizationStats& stats() const override { return stats_; }

 private:
  std::vector<Vector2d> scan(const Box2dWorld& world, const Pose2& pose, std::mt19937_64& rng) const {
    return registration_scan(world, laser_, stride_, pose, rng);
  }

  Odometry odometry_;
  LaserSettings laser_;
  MapMatcher matcher_;
  std::array<std::mt19937_64, 2> rng_;
  std::array<Pose2, 2> offset_{{Pose2::Zero(), Pose2::Zero()}};  // correction on top of the drift
  double rate_ = 0.0;  // σ_xy² [m²/m]
  std::array<double, 2> variance_{{0.0, 0.0}};
  long every_ = 1;
  int stride_ = 1;
  MatchSettings match_;
  LocalizationStats stats_;
};

}  // namespace

std::vector<Vector2d> registration_scan(const Box2dWorld& world, const LaserSettings& laser, int stride,
                                        const Pose2& pose, std::mt19937_64& rng) {
  std::vector<Vector2d> out;
  out.reserve(static_cast<std::size_t>(laser.beams / stride + 1));
  for (int k = 0; k < laser.beams; k += stride) {
    const double a = laser.angle_min + k * laser.angle_increment;
    const Vector2d dir(std::cos(pose.z() + a), std::sin(pose.z() + a));
    double r = world.ray_cast(pose.head<2>(), dir, laser.range_max);
    // Same draw order as the laser: dropout, then noise for a finite range.
    if (laser.dropout_probability > 0.0 && uniform01(rng) < laser.dropout_probability) continue;
    if (!std::isfinite(r)) continue;
    if (laser.noise_std > 0.0) r += laser.noise_std * standard_normal(rng);
    if (r > laser.range_max || r < laser.range_min) continue;
    out.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return out;
}

std::unique_ptr<Localizer> make_map_correction_localizer(const Scene& scene) {
  return std::make_unique<MapCorrectionLocalizer>(scene);
}

}  // namespace hyperspring::detail
