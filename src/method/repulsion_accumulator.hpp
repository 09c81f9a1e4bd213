// Accumulates the hyperelliptic pushes of obstacle points on one object pose: the
// body of HyperellipticPotential::net_repulsion, shared with the optimiser's culled
// inner loop (models/hyperelliptic). Private; no allocation.
#pragma once

#include <algorithm>
#include <limits>

#include "method/normalization.hpp"
#include "method/potential_kernel.hpp"

namespace hyperspring::detail {

class RepulsionAccumulator {
 public:
  explicit RepulsionAccumulator(const PotentialKernel& kernel) : k_(&kernel) {}
  void reset() {
    sum_.setZero();
    share1_.setZero();
    share2_.setZero();
    torque_ = 0.0;
    min_distance_ = std::numeric_limits<double>::infinity();
    active_ = 0;
  }
  /// Adds one obstacle point in the object's local frame [m]. Points that the
  /// cheap bound rules out cost two divisions; with `exact_min_distance` their
  /// d is still computed so that min_distance is exact over every point.
  void add_local(const Vector2d& local, bool exact_min_distance) {
    Vector2d push;
    double d;
    if (!k_->push_local(local, &push, &d)) {
      if (exact_min_distance) min_distance_ = std::min(min_distance_, k_->distance_at(local));
      return;
    }
    min_distance_ = std::min(min_distance_, d);
    if (d > k_->d_min()) return;
    accumulate(local.x(), push);
  }
  /// As add_local(point, false) for the push, torque, shares and active count (the
  /// same bits), but min_distance is not updated: for loops that need only the push.
  void add_local_push_only(const Vector2d& point_local) {
    Vector2d push;
    if (k_->push_only_local(point_local, &push)) accumulate(point_local.x(), push);
  }
  /// add_local_push_only(p0) then add_local_push_only(p1), the same bits, faster.
  void add_pair_push_only(const Vector2d& p0, const Vector2d& p1) {
    Vector2d push0, push1;
    const int pushed = k_->push_only_pair(p0, p1, &push0, &push1);
    if (pushed & 1) accumulate(p0.x(), push0);
    if (pushed & 2) accumulate(p1.x(), push1);
  }
  /// The normalised result in the world frame of an object with heading
  /// (cos θ, sin θ); `total_points` is the divisor of Normalization::all_points.
  NetRepulsion finish(const Vector2d& heading, Eigen::Index total_points) const {
    const double denom = normalization_divisor(k_->normalization(), active_, total_points);
    Matrix2d R;
    R << heading.x(), -heading.y(), heading.y(), heading.x();  // rotation(θ)
    NetRepulsion out;
    const double inv = 1.0 / denom;
    out.force = R * (sum_ * inv);
    out.torque = torque_ * inv;
    out.support_forces.row(0) = (R * (share1_ * inv)).transpose();
    out.support_forces.row(1) = (R * (share2_ * inv)).transpose();
    out.active = active_;
    out.min_distance = min_distance_;
    return out;
  }
  int active() const { return active_; }

 private:
  /// Adds one in-range point's push (object-local, [m]) at local x with the lever-rule split.
  void accumulate(double x_local, const Vector2d& push) {
    ++active_;
    // Lever rule (method.md): the push acts at the point's projection on the long
    // axis; robot 2 takes w, robot 1 takes 1 − w. Torque of the normal component.
    const double half = k_->half_length();
    const double w = k_->lever_share_robot2(x_local);
    sum_ += push;
    share1_ += (1.0 - w) * push;
    share2_ += w * push;
    torque_ += std::clamp(x_local, -half, half) * push.y();
  }
  const PotentialKernel* k_;
  Vector2d sum_ = Vector2d::Zero(), share1_ = Vector2d::Zero(), share2_ = Vector2d::Zero();
  double torque_ = 0.0;
  double min_distance_ = std::numeric_limits<double>::infinity();
  int active_ = 0;
};

}  // namespace hyperspring::detail
