// Obstacle model "compression_spring" (see the header) and its driver instance.
#include "method/models/compression_spring.hpp"

#include <algorithm>
#include <limits>

#include "common/validation.hpp"
#include "method/normalization.hpp"

namespace hyperspring::detail {

void CompressionSpringModel::validate(const OptimizerSettings& s) {
  require_positive("baseline_radius", s.baseline_radius);
  require_non_negative("baseline_k", s.baseline_k);
}

CompressionSpringModel::CompressionSpringModel(const ModelInputs& in)
    : r0_(in.settings.baseline_radius),
      kc_(in.settings.baseline_k),
      C_(in.potential.robot_distance()),
      normalization_(in.potential.normalization()),
      total_(in.obstacles.rows()),
      // Queries are r0-boxes around P and Q = P + C e: they reach C + r0 from P.
      // Cell size r0/2; the result does not depend on it (sums in input order).
      grid_(reachable_obstacle_grid(in.obstacles, in.P, in.settings.max_step, in.settings.iterations,
                                    C_ + r0_, 0.5 * r0_)),
      hits_(grid_.size()) {}

CompressionSpringModel::RobotPush CompressionSpringModel::robot_push(const Vector2d& X) {
  Vector2d sum = Vector2d::Zero();
  int active = 0;
  double min_r = std::numeric_limits<double>::infinity();
  hits_.clear();
  grid_.for_each_in_box(X.array() - r0_, X.array() + r0_, [&](const Vector2d& o, int index) {
    const Vector2d diff = X - o;
    if (diff.norm() > r0_) return;
    hits_.push_back({index, diff.x(), diff.y()});
  });
  hits_.sort_by_index();
  for (const Hit& h : hits_) {
    const Vector2d diff(h.x, h.y);
    const double r = diff.norm();
    ++active;
    min_r = std::min(min_r, r);
    // A point exactly at X has no direction: push along +y by convention.
    sum += kc_ * (r0_ - r) * (r > kTinyLength ? Vector2d(diff / r) : Vector2d(0.0, 1.0));
  }
  return {sum / normalization_divisor(normalization_, active, total_), active, min_r};
}

PoseDiagnostics CompressionSpringModel::diagnose(Eigen::Index, const Vector2d& P, const Vector2d& e) {
  const RobotPush a = robot_push(P), b = robot_push(P + C_ * e);
  return {a.push + b.push, a.active + b.active, std::min(a.min_r, b.min_r)};
}

OptimizerResult run_compression_spring(const OptimizeCall& call) { return run_driver<CompressionSpringModel>(call); }

}  // namespace hyperspring::detail
