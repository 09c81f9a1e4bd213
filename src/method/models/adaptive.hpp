// Obstacle model of the `adaptive` correction (docs/method.md): the paper's
// hyperelliptic push per point, aggregated by proximity weights w = max(d, 0.02)^−p
// instead of the count average (option), optionally only its component across the
// object's axis, plus a bending (three-point) step on P and θ after each update.
// The escalation around it is adaptive_correction.cpp. Private.
#pragma once

#include <functional>

#include "common/key_paths.hpp"
#include "method/candidate_lists.hpp"
#include "method/obstacle_model.hpp"
#include "method/optimizer_driver.hpp"
#include "method/potential_kernel.hpp"

namespace hyperspring::detail {

class AdaptiveModel {
 public:
  static constexpr const char* kName = "adaptive";
  static constexpr const char* kDoc = "adapted coefficients, a self-check and escalation";
  static constexpr ObstacleModel kId = ObstacleModel::adaptive;
  static constexpr bool kPushes = true;
  static void validate(const OptimizerSettings& s, const KeyPaths& keys);

  explicit AdaptiveModel(const ModelInputs& in);

  PushShares push(Eigen::Index, const Vector2d& P, const Vector2d& e);
  PoseDiagnostics diagnose(Eigen::Index, const Vector2d& P, const Vector2d& e);
  /// Bending step: P_i moves by β(P_{i−1} + P_{i+1} − 2P_i)/2 and θ_i by
  /// β((θ_{i−1} + θ_{i+1})/2 − θ_i), β = k_b/(1 + k_b), bounded like the push.
  void bend(const PathState& w, Eigen::Index i, const StepLimits& lim, Vector2d* P, double* theta) const;
  /// After sweep `sweeps` (< the budget): true ends the sweeps (the escalation's
  /// in-attempt self-check, AdaptiveSettings::check_every). Without a callback: false.
  using Checkpoint = std::function<bool(const PathState&, int)>;
  bool checkpoint(const PathState& w, int sweeps) const { return on_sweep_ && on_sweep_(w, sweeps); }
  void set_checkpoint(Checkpoint f) { on_sweep_ = std::move(f); }

 private:
  struct Sums {
    Vector2d force = Vector2d::Zero(), share1 = Vector2d::Zero(), share2 = Vector2d::Zero();
    double weight = 0.0, min_d = std::numeric_limits<double>::infinity();
    int active = 0;
  };
  Sums gather(const Vector2d& P, const Vector2d& e) const;

  const PotentialKernel& kernel_;
  double s1_, reach_x_, reach_y_, power_, beta_;
  bool proximity_, lateral_, bending_;
  PointGrid grid_;
  Checkpoint on_sweep_;
};

/// One optimiser run of the adaptive model (the escalation calls it per attempt).
/// `checkpoint` (may be empty) is called after each sweep but the last and can end them.
OptimizerResult run_adaptive_attempt(const OptimizeCall& call, AdaptiveModel::Checkpoint checkpoint = {});
/// The whole adaptive correction: the registry's entry (adaptive_correction.cpp).
OptimizerResult run_adaptive(const OptimizeCall& call);

}  // namespace hyperspring::detail
