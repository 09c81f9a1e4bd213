// Obstacle model "none": springs only (the preplanned path, smoothed). No push, no
// obstacle index; its diagnostics are zero push, 0 active points and min_distance
// +inf (no point is in the range of a model that has none). Private.
#pragma once

#include "common/key_paths.hpp"
#include "method/obstacle_model.hpp"
#include "method/optimizer_driver.hpp"

namespace hyperspring::detail {

// Deliberately parallel to models/hyperelliptic.hpp and models/compression_spring.hpp:
// all three implement the obstacle-model interface of obstacle_model.hpp.
class NoObstacleModel {
 public:
  static constexpr const char* kName = "none";
  static constexpr const char* kDoc = "springs only: the preplanned path, smoothed";
  static constexpr ObstacleModel kId = ObstacleModel::none;
  static constexpr bool kPushes = false;
  static void validate(const OptimizerSettings&, const KeyPaths&) {}

  explicit NoObstacleModel(const ModelInputs&) {}
  PushShares push(Eigen::Index, const Vector2d&, const Vector2d&) { return {}; }
  PoseDiagnostics diagnose(Eigen::Index, const Vector2d&, const Vector2d&) { return {}; }
};

OptimizerResult run_none(const OptimizeCall& call);

}  // namespace hyperspring::detail
