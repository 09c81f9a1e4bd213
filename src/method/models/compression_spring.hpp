// Obstacle model "compression_spring": the baseline (Motoyashiki et al.), shape-
// blind compression springs. Each robot point X (robot 1's P and robot 2's Q) is
// pushed by k_c(r0 − r) along (X − o)/r from every obstacle point o within
// r = |X − o| ≤ r0, normalised as the potential's Normalization says. Private.
#pragma once

#include "common/key_paths.hpp"
#include "method/candidate_lists.hpp"
#include "method/obstacle_model.hpp"
#include "method/optimizer_driver.hpp"

namespace hyperspring::detail {

// Deliberately parallel to models/hyperelliptic.hpp (and models/none.hpp): each implements
// the obstacle-model interface of obstacle_model.hpp.
class CompressionSpringModel {
 public:
  static constexpr const char* kName = "compression_spring";
  static constexpr const char* kDoc = "the shape-blind compression-spring baseline";
  static constexpr ObstacleModel kId = ObstacleModel::compression_spring;
  static constexpr bool kPushes = true;
  /// baseline_radius r0 > 0 [m], baseline_k ≥ 0.
  static void validate(const OptimizerSettings& s, const KeyPaths& keys);

  explicit CompressionSpringModel(const ModelInputs& in);

  PushShares push(Eigen::Index, const Vector2d& P, const Vector2d& e) {
    return {robot_push(P).push, robot_push(P + C_ * e).push};
  }
  /// force: the two robots' pushes summed; active: springs in compression (both
  /// robots); min_distance: the smallest r [m] of those springs (+inf if none).
  PoseDiagnostics diagnose(Eigen::Index i, const Vector2d& P, const Vector2d& e);

 private:
  struct RobotPush {
    Vector2d push;
    int active;
    double min_r;
  };
  RobotPush robot_push(const Vector2d& X);

  double r0_, kc_, C_;
  Normalization normalization_;
  Eigen::Index total_;
  PointGrid grid_;
  HitBuffer hits_;
};

OptimizerResult run_compression_spring(const OptimizeCall& call);

}  // namespace hyperspring::detail
