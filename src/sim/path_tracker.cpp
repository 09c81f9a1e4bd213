// The carrot on the tracked path and the support commands it gives.
#include "sim/path_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "hyperspring/formation.hpp"

namespace hyperspring::detail {

PathTracker::PathTracker(const Scene& scene, double dt)
    : s1_(scene.object.s1),
      s2_(scene.object.s2),
      controller_(scene.controller),
      max_acceleration_(scene.robot.max_acceleration),
      dt_(dt) {}

void PathTracker::set_path(const PoseMatrix& poses, const RowMatrixX2d& P, const RowMatrixX2d& Q,
                           const VectorXd& pre_index) {
  poses_ = poses;
  P_ = P;
  Q_ = Q;
  pre_index_ = pre_index;
  const Eigen::Index m = poses.rows();
  seg_len_.resize(std::max<Eigen::Index>(m - 1, 0));
  for (Eigen::Index j = 0; j + 1 < m; ++j)
    seg_len_[j] = std::max((P.row(j + 1) - P.row(j)).norm(), (Q.row(j + 1) - Q.row(j)).norm());
  sigma_ = 0.0;
  holding_ = false;
  speed_fraction_ = 1.0;
  ++path_version_;
}

double PathTracker::arc_to(double s) const {
  const Eigen::Index m = poses_.rows();
  double out = 0.0;
  for (Eigen::Index j = 0; j + 1 < m && static_cast<double>(j) < s; ++j)
    out += seg_len_[j] * std::min(1.0, s - static_cast<double>(j));
  return out;
}

void PathTracker::hold_before(double unclear, double stop_distance, double speed_fraction) {
  const Eigen::Index m = poses_.rows();
  const double end = static_cast<double>(m - 1);
  holding_ = true;
  speed_fraction_ = speed_fraction;
  unclear_ = std::clamp(unclear, 0.0, end);
  const double target = arc_to(unclear_) - stop_distance;  // [m] from σ = 0
  limit_ = 0.0;
  if (target <= 0.0) return;
  double walked = 0.0;
  for (Eigen::Index j = 0; j + 1 < m; ++j) {
    const double len = seg_len_[j];
    if (walked + len >= target) {
      limit_ = static_cast<double>(j) + (len > 1e-12 ? (target - walked) / len : 0.0);
      return;
    }
    walked += len;
  }
  limit_ = end;
}

Pose2 PathTracker::reference_pose(double s) const {
  const Eigen::Index m = poses_.rows();
  if (s >= static_cast<double>(m - 1)) return poses_.row(m - 1).transpose();
  const Eigen::Index j = static_cast<Eigen::Index>(std::floor(std::max(s, 0.0)));
  const double f = std::max(s, 0.0) - static_cast<double>(j);
  return ((1.0 - f) * poses_.row(j) + f * poses_.row(j + 1)).transpose();
}

Vector2d PathTracker::setpoint(const Pose2& ref, int robot) const {
  const double s = robot == 0 ? s1_ - formation_offset_ / 2.0 : s2_ + formation_offset_ / 2.0;
  return support_position(ref, s);
}

double PathTracker::remaining_length() const {
  const Eigen::Index m = poses_.rows();
  const Eigen::Index j0 = static_cast<Eigen::Index>(std::floor(sigma_));
  double remaining = 0.0;
  for (Eigen::Index j = j0; j + 1 < m; ++j) remaining += seg_len_[j] * (j == j0 ? 1.0 - (sigma_ - std::floor(sigma_)) : 1.0);
  return remaining;
}

void PathTracker::advance_carrot(const std::array<Vector2d, 2>& believed) {
  const Eigen::Index m = poses_.rows();
  const Pose2 ref = reference_pose(sigma_);
  double lag = 0.0;
  for (int i = 0; i < 2; ++i) lag = std::max(lag, (setpoint(ref, i) - believed[static_cast<std::size_t>(i)]).norm());
  if (lag > controller_.lookahead) return;  // wait for the robots
  if (holding_) {
    advance_held(controller_.cruise_speed * speed_fraction_ * dt_);
    return;
  }
  // Brake toward the end: the carrot is never faster than a robot that decelerates at half
  // its limit could stop within the remaining path, so the robots do not overshoot the goal.
  const double v_stop = std::sqrt(max_acceleration_ * remaining_length());
  double budget = std::min(controller_.cruise_speed, std::max(v_stop, 0.02)) * dt_;
  while (budget > 0.0 && sigma_ < static_cast<double>(m - 1)) {
    const Eigen::Index j = static_cast<Eigen::Index>(std::floor(sigma_));
    const double f = sigma_ - static_cast<double>(j);
    const double len = seg_len_[j];
    const double rest = (1.0 - f) * len;
    if (len <= 1e-12 || budget >= rest) {
      budget -= std::max(rest, 0.0);
      sigma_ = static_cast<double>(j + 1);
    } else {
      sigma_ += budget / len;
      budget = 0.0;
    }
  }
}

// Under a hold: braking toward the limit as toward the goal, then standing at it.
void PathTracker::advance_held(double budget) {
  const double to_limit = std::max(0.0, arc_to(limit_) - arc_to(sigma_));
  budget = std::min(budget, std::max(std::sqrt(max_acceleration_ * to_limit), 0.02) * dt_);
  while (budget > 0.0 && sigma_ < limit_) {
    const Eigen::Index j = static_cast<Eigen::Index>(std::floor(sigma_));
    const double len = seg_len_[j];
    const double seg_end = std::min(static_cast<double>(j + 1), limit_);
    const double rest = (seg_end - sigma_) * len;
    if (len <= 1e-12 || budget >= rest) {
      budget -= std::max(rest, 0.0);
      sigma_ = seg_end;
    } else {
      sigma_ += budget / len;
      budget = 0.0;
    }
  }
}

SupportCommand PathTracker::step(const std::array<Vector2d, 2>& believed) {
  const Pose2 ref_old = reference();
  advance_carrot(believed);
  const Pose2 ref_new = reference();
  SupportCommand out;
  for (int i = 0; i < 2; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    const Vector2d sp_new = setpoint(ref_new, i), sp_old = setpoint(ref_old, i);
    const Vector2d ff = (sp_new - sp_old) / dt_;
    out.setpoint[ii] = sp_new;
    out.velocity[ii] = ff + controller_.kp * (sp_new - believed[ii]);
  }
  return out;
}

}  // namespace hyperspring::detail
