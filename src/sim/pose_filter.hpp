// Private: an extended Kalman filter on one robot's SE(2) pose (x [m], y [m], θ [rad])
// for the `ekf` localisation model (ekf_localizer.cpp, docs/localization.md). The state
// is the current pose c and a clone k of the pose at which the laser-odometry keyframe
// was taken (stochastic cloning), 6 × 6 covariance.
//   predict  the odometry travelled δ metres: P_cc ← P_cc + diag(σ_xy², σ_xy², σ_θ²)·δ (the
//            simulated drift is an additive random walk in the world frame, so the
//            motion Jacobian is the identity)
//   update   a registration z of c against the prior map with information Λ (the matcher's
//            normal matrix) and residual variance s²: R = s²Λ⁻¹ is diagonal in Λ's
//            eigenbasis {v_k}, so the update is one scalar update per eigen-direction, each
//            gated on its own (innovation y_k = v_kᵀ(z − c), S_k = v_kᵀP_cc v_k + r_k,
//            y_k²/S_k ≤ gate). A direction whose eigenvalue is below the floor (along a
//            wall, down a corridor) is not updated: it stays with the odometry.
//   keyframe_update  laser odometry: the current scan registered against the keyframe's
//            (placed at the belief K₀ it was taken from) measures K₀ ⊕ (k⁻¹ ⊕ c); k is where
//            the keyframe's own returns put it (the true keyframe pose plus the error all
//            registrations against it share, added to its covariance when it is taken); the same
//            gated per-direction update, through the Jacobians in c and k. A map
//            registration that disagrees with what the laser odometry measured since the
//            keyframe fails the gate against the tightened covariance.
#pragma once

#include <Eigen/Core>

#include "hyperspring/types.hpp"

namespace hyperspring::detail {

struct PoseFilterSettings {
  double drift_xy = 0.0;          ///< σ of x and y per √m travelled [m/√m]
  double drift_theta = 0.0;       ///< σ of θ per √m travelled [rad/√m]
  bool gating = true;             ///< reject map-registration directions whose innovation fails the χ² test
  double gate = 9.0;              ///< χ² threshold (1 degree of freedom) per direction
  double measurement_floor = 0.01;  ///< smallest σ of a map registration along a direction [m or rad]
  double motion_floor = 0.003;      ///< the same for a laser-odometry registration (two scans, no map error) [m or rad]
  double min_information = 2.0;     ///< eigenvalue floor of a map registration's Λ: below it, unobserved [1/m²]
  double motion_min_information = 0.5;  ///< the same for laser odometry (one edge pair is 1) [1/m²]
  double relative_information = 1e-3;  ///< … or below this fraction of Λ's largest eigenvalue
};

/// What one update did, per eigen-direction of the registration's information.
struct FilterUpdate {
  int applied = 0;     ///< directions updated
  int gated = 0;       ///< directions rejected by the χ² gate
  int unobserved = 0;  ///< directions left to the odometry (eigenvalue below the floor)
  double max_mahalanobis2 = 0.0;  ///< largest y_k²/S_k of the observed directions
};

using Matrix6d = Eigen::Matrix<double, 6, 6>;

class PoseFilter {
 public:
  /// `initial`: the covariance of the start pose.
  PoseFilter(const PoseFilterSettings& settings, const Eigen::Matrix3d& initial);
  /// The robot travelled `distance` ≥ 0 [m] on odometry.
  void predict(double distance);
  /// Map registration `z` of the believed pose `x` (updated in place); `information` in (x, y, θ),
  /// `residual_variance` s² [m²]. Gated when settings().gating.
  FilterUpdate update(Pose2* x, const Pose2& z, const Eigen::Matrix3d& information, double residual_variance);
  /// A new keyframe taken at the believed pose `x`: the clone k becomes x, correlated with it
  /// through x's covariance, plus the keyframe scan's own registration error s²Λ⁻¹
  /// (`information` Λ, `residual_variance` s²: the keyframe registered against itself) that
  /// every later registration against it shares; directions Λ does not observe get
  /// `unobserved_variance`.
  void set_keyframe(const Pose2& x, const Eigen::Matrix3d& information = Eigen::Matrix3d::Zero(),
                    double residual_variance = 0.0, double unobserved_variance = 0.0);
  bool has_keyframe() const { return has_keyframe_; }
  /// The clone's estimate (the keyframe's pose as the filter now believes it).
  const Pose2& keyframe() const { return k_; }
  /// Laser odometry: the current scan, registered against the keyframe's scan placed at
  /// `placed`, gives `z` for the believed pose `x` (updated in place). Always gated (an
  /// implausible scan-to-scan jump is a wrong association).
  FilterUpdate keyframe_update(Pose2* x, const Pose2& placed, const Pose2& z, const Eigen::Matrix3d& information,
                               double residual_variance);
  /// Covariance of the current pose.
  Eigen::Matrix3d covariance() const { return P_.topLeftCorner<3, 3>(); }
  const Matrix6d& joint_covariance() const { return P_; }
  const PoseFilterSettings& settings() const { return settings_; }

 private:
  PoseFilterSettings settings_;
  Matrix6d P_;
  Pose2 k_ = Pose2::Zero();
  bool has_keyframe_ = false;
};

}  // namespace hyperspring::detail
