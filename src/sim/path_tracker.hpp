// Private: the tracker. Holds the path being tracked (object poses, both robots'
// pathway points, each point's fractional preplanned index), moves the carrot σ
// along it at the cruise speed (braking near the goal, waiting for a robot that
// lags) and turns the carrot into support setpoints and commanded support
// velocities (feed-forward + kp·error on the believed positions) for the robot
// model. docs/simulator.md, "Tracking", steps 2 and 3.
#pragma once

#include <algorithm>
#include <array>

#include "hyperspring/sim/scene.hpp"
#include "hyperspring/types.hpp"
#include "sim/robot_model.hpp"

namespace hyperspring::detail {

class PathTracker {
 public:
  /// `dt`: the control period [s].
  PathTracker(const Scene& scene, double dt);

  /// Tracks a new path from its start (σ = 0), at full speed to its end. `pre_index`: each point's preplanned index.
  void set_path(const PoseMatrix& poses, const RowMatrixX2d& P, const RowMatrixX2d& Q, const VectorXd& pre_index);
  /// Counts set_path calls: tells whether a copy of the tracker was given a new path since.
  long path_version() const { return path_version_; }
  /// Puts the carrot at path parameter `s` (clamped to the path): where a late correction takes over.
  void resume_at(double s) { sigma_ = std::clamp(s, 0.0, static_cast<double>(std::max<Eigen::Index>(poses_.rows() - 1, 0))); }
  /// Until the next set_path: the carrot moves at `speed_fraction` × cruise_speed and stops
  /// `stop_distance` [m] (measured like the cruise speed) before path parameter `unclear`
  /// (docs/method.md, "When nothing certifies"); never behind σ = 0.
  void hold_before(double unclear, double stop_distance, double speed_fraction);
  /// A hold is set and the carrot stands at its limit.
  bool at_hold() const { return holding_ && sigma_ >= limit_; }
  bool holding() const { return holding_; }
  double hold_limit() const { return limit_; }
  /// Under a hold: the length [m] from the limit to the unclear parameter (clamped to the path's end).
  double hold_gap() const { return arc_to(unclear_) - arc_to(limit_); }

  /// One control period: moves the carrot and returns the command for both robots,
  /// given their believed support positions.
  SupportCommand step(const std::array<Vector2d, 2>& believed);
  /// Moves the carrot by one control period's budget unless a robot lags more than the lookahead.
  void advance_carrot(const std::array<Vector2d, 2>& believed);

  /// The pose at path parameter s (points; linear between points, clamped to the ends).
  Pose2 reference_pose(double s) const;
  Pose2 reference() const { return reference_pose(sigma_); }
  /// Robot i's setpoint for the reference pose (with the formation offset).
  Vector2d setpoint(const Pose2& ref, int robot) const;

  double sigma() const { return sigma_; }
  bool at_end() const { return sigma_ >= static_cast<double>(poses_.rows() - 1); }
  const PoseMatrix& poses() const { return poses_; }
  const RowMatrixX2d& P() const { return P_; }
  const VectorXd& pre_index() const { return pre_index_; }
  /// Test hook (Simulator::set_formation_offset): widens the setpoint distance by `offset` [m].
  void set_formation_offset(double offset) { formation_offset_ = offset; }

 private:
  double remaining_length() const;
  void advance_held(double budget);  ///< advance_carrot's move under a hold (up to limit_)
  double arc_to(double s) const;     ///< length [m] from σ = 0 to parameter s (the carrot's measure)

  double s1_, s2_;
  ControllerSettings controller_;
  double max_acceleration_;
  double dt_;
  PoseMatrix poses_;
  RowMatrixX2d P_, Q_;
  VectorXd pre_index_;
  VectorXd seg_len_;  // per segment: larger of the two robots' displacements [m]
  double sigma_ = 0.0;  // carrot position on the path, in points
  double formation_offset_ = 0.0;
  bool holding_ = false;     // hold_before is in force
  double limit_ = 0.0;       // the carrot's last parameter under the hold
  double unclear_ = 0.0;     // the hold's unclear parameter, clamped to the path
  double speed_fraction_ = 1.0;
  long path_version_ = 0;
};

}  // namespace hyperspring::detail
