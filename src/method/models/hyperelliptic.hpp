// Obstacle model "hyperelliptic": the paper's method (Eqs. 1–5). The push on the
// object at (P_i, θ_i) is the normalised sum of the hyperelliptic pushes of the
// obstacle points in the cut-off rectangle |x| ≤ (1 + d_min)a, |y| ≤ (1 + d_min)b,
// split by the lever rule; updates read per-point candidate lists, the result's
// diagnostics the exact d. Private; see obstacle_model.hpp for the interface.
#pragma once

#include "common/key_paths.hpp"
#include "method/candidate_lists.hpp"
#include "method/obstacle_model.hpp"
#include "method/optimizer_driver.hpp"
#include "method/repulsion_accumulator.hpp"

namespace hyperspring::detail {

class HyperellipticModel {
 public:
  static constexpr const char* kName = "hyperelliptic";
  static constexpr const char* kDoc = "the paper's hyperelliptic potential (Eqs. 1-5)";
  static constexpr ObstacleModel kId = ObstacleModel::hyperelliptic;
  static constexpr bool kPushes = true;
  /// Its settings are the potential's (validated by its constructor): nothing more.
  static void validate(const OptimizerSettings&, const KeyPaths&) {}

  explicit HyperellipticModel(const ModelInputs& in);

  /// The updates' push at point i, from its candidate list (rebuilt when it no
  /// longer covers the pose); the pushes come two at a time, in list order.
  PushShares push(Eigen::Index i, const Vector2d& P, const Vector2d& e) {
    const Vector2d c = centre_from_support(P, e, s1_);
    const std::size_t li = static_cast<std::size_t>(i);
    if (!lists_.covers(li, c, e) && !rebuild(li, c, e)) return shares(query(P, e, false));
    acc_.reset();
    Vector2d pending;
    bool have_pending = false;
    lists_.for_each_listed(li, c, e, [&](const Vector2d& local) {
      if (have_pending) acc_.add_pair_push_only(pending, local);
      else pending = local;
      have_pending = !have_pending;
    });
    if (have_pending) acc_.add_local_push_only(pending);
    return shares(acc_.finish(e, total_));
  }

  /// The result's diagnostics at point i: from i's candidate list while it still
  /// holds every point of the cut-off rectangle (the same points in the same order
  /// as the grid query, so the same bits), else from the grid.
  PoseDiagnostics diagnose(Eigen::Index i, const Vector2d& P, const Vector2d& e);

 private:
  static PushShares shares(const NetRepulsion& r) {
    return {r.support_forces.row(0).transpose(), r.support_forces.row(1).transpose()};
  }
  /// Normalised push at (P, e) from a grid query; with `need_distance` false
  /// min_distance is left out and most roots are skipped.
  NetRepulsion query(const Vector2d& P, const Vector2d& e, bool need_distance);
  /// Rebuilds list i at (c, e) from the grid; false if it does not fit.
  bool rebuild(std::size_t i, const Vector2d& c, const Vector2d& e);

  const PotentialKernel& kernel_;
  double s1_, reach_x_, reach_y_;
  Eigen::Index total_;  // every obstacle point given (Normalization::all_points)
  CullBox box_;
  PointGrid grid_;
  HitBuffer hits_;
  CandidateLists lists_;
  RepulsionAccumulator acc_;
};

OptimizerResult run_hyperelliptic(const OptimizeCall& call);

}  // namespace hyperspring::detail
