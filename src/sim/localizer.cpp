// The localisation seam and its open-loop model (localizer.hpp).
#include "sim/localizer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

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

namespace {

using Factory = std::unique_ptr<Localizer> (*)(const Scene&);

// The factory of every registered localiser, by name (the names' table: localizer_registry.cpp).
std::map<std::string, Factory>& factories() {
  static std::map<std::string, Factory> table = {{"map_correction", &make_map_correction_localizer},
                                                 {"open_loop_drift", &make_open_loop_localizer},
                                                 {"ekf", &make_ekf_localizer}};
  return table;
}

}  // namespace

void register_localizer(const LocalizerEntry& entry) {
  if (!entry.make) throw std::invalid_argument("localiser '" + entry.name + "': a factory is required");
  localizer_infos().add({entry.name, entry.doc});
  factories()[entry.name] = entry.make;
}

std::unique_ptr<Localizer> make_localizer(const Scene& scene) {
  const LocalizationSettings& l = scene.localization;
  localizer_infos().get(l.model, "localization.model");  // an unknown name lists the known ones
  const auto f = factories().find(l.model);
  if (f == factories().end()) throw std::invalid_argument("localization.model: '" + l.model + "' has no factory");
  // With both σ zero the odometry is exact: there is nothing to correct, and no scan is drawn.
  const bool exact = l.drift_xy == 0.0 && l.drift_theta == 0.0;
  return exact ? make_open_loop_localizer(scene) : f->second(scene);
}

std::array<double, 6> localization_std(const Localizer& localizer) {
  std::array<double, 6> out{};
  for (int i = 0; i < 2; ++i) {
    const Eigen::Matrix3d P = localizer.covariance(i);
    for (int k = 0; k < 3; ++k) out[static_cast<std::size_t>(3 * i + k)] = std::sqrt(std::max(P(k, k), 0.0));
  }
  return out;
}

void report_localization(const Localizer& localizer, SimulationResult& r) {
  const LocalizationStats& ls = localizer.stats();
  r.localization_corrections = ls.corrections;
  r.localization_partial = ls.partial;
  r.localization_rejected_few_points = ls.rejected_few_points;
  r.localization_rejected_map_mismatch = ls.rejected_map_mismatch;
  r.localization_rejected_degenerate = ls.rejected_degenerate;
  r.localization_gated = ls.gated;
  r.localization_unobserved = ls.unobserved;
  r.localization_laser_odometry = ls.laser_odometry;
  r.final_localization_covariance.topRows<3>() = localizer.covariance(0);
  r.final_localization_covariance.bottomRows<3>() = localizer.covariance(1);
}

}  // namespace hyperspring::detail
