// The localisation seam and its open-loop model (localizer.hpp).
#include "sim/localizer.hpp"

#include "sim/localizer_registry.hpp"

namespace hyperspring::detail {

namespace {

class OpenLoopLocalizer final : public Localizer {
 public:
  explicit OpenLoopLocalizer(const Scene& scene)
      : odometry_(scene.localization, scene.seed), rate_(scene.localization.drift_xy * scene.localization.drift_xy) {}
  const char* name() const override { return "open_loop_drift"; }
  Pose2 believed(int robot, const Pose2& true_pose) const override { return odometry_.believed(robot, true_pose); }
  void advance(const std::array<double, 2>& distance) override {
    odometry_.advance(distance);
    for (std::size_t i = 0; i < 2; ++i) variance_[i] += rate_ * distance[i];
  }
  double variance(int robot) const override { return variance_[static_cast<std::size_t>(robot)]; }
  bool correct(long /*step*/, const Box2dWorld& /*world*/, const std::array<Pose2, 2>& /*truth*/,
               int* rejected) override {
    *rejected = 0;
    return false;
  }
  const LocalizationStats& stats() const override { return stats_; }

 private:
  Odometry odometry_;
  double rate_;  // σ_xy² [m²/m]
  std::array<double, 2> variance_{{0.0, 0.0}};
  LocalizationStats stats_;
};

}  // namespace

std::unique_ptr<Localizer> make_open_loop_localizer(const Scene& scene) {
  return std::make_unique<OpenLoopLocalizer>(scene);
}

std::unique_ptr<Localizer> make_localizer(const Scene& scene) {
  const LocalizationSettings& l = scene.localization;
  const LocalizerEntry& entry = selected_localizer(l);
  if (entry.make) return entry.make(scene);  // a plug-in
  // With both σ zero the odometry is exact: there is nothing to correct, and no scan is drawn.
  const bool exact = l.drift_xy == 0.0 && l.drift_theta == 0.0;
  if (entry.id == LocalizationModel::map_correction && !exact) return make_map_correction_localizer(scene);
  return make_open_loop_localizer(scene);
}

}  // namespace hyperspring::detail
