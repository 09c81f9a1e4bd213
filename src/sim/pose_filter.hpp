// Private: an extended Kalman filter on one robot's SE(2) pose (x [m], y [m], θ [rad])
// for the `ekf` localisation model (ekf_localizer.cpp, docs/localization.md).
//   predict  the odometry travelled δ metres: P ← P + diag(σ_xy², σ_xy², σ_θ²)·δ (the
//            simulated drift is an additive random walk in the world frame, so the
//            motion Jacobian is the identity)
//   update   a registration z of the pose with information Λ (the matcher's normal matrix)
//            and residual variance s²: R = s²Λ⁻¹ is diagonal in Λ's eigenbasis {v_k}, so the
//            update is one scalar update per eigen-direction, each gated on its own
//            (innovation y_k = v_kᵀ(z − x), S_k = v_kᵀPv_k + r_k, y_k²/S_k ≤ gate). A
//            direction whose eigenvalue is below the floor (along a wall, down a corridor)
//            is not updated: it stays with the odometry and its variance keeps growing.
//   fuse_motion  laser odometry: a relative motion measured scan-to-scan, fused with the
//            wheel odometry's over the same stretch in the directions the scans observe.
#pragma once

#include <Eigen/Core>

#include "hyperspring/types.hpp"

namespace hyperspring::detail {

struct PoseFilterSettings {
  double drift_xy = 0.0;          ///< σ of x and y per √m travelled [m/√m]
  double drift_theta = 0.0;       ///< σ of θ per √m travelled [rad/√m]
  bool gating = true;             ///< reject directions whose innovation fails the χ² test
  double gate = 9.0;              ///< χ² threshold (1 degree of freedom) per direction
  double measurement_floor = 0.01;  ///< smallest σ of a registration along a direction [m or rad]
  double motion_floor = 0.003;      ///< the same for a scan-to-scan motion (two scans, no map error) [m or rad]
  double min_information = 2.0;     ///< eigenvalue floor of Λ: below it, a direction is unobserved [1/m²]
  double relative_information = 1e-3;  ///< … or below this fraction of Λ's largest eigenvalue
};

/// What one update did, per eigen-direction of the registration's information.
struct FilterUpdate {
  int applied = 0;     ///< directions updated
  int gated = 0;       ///< directions rejected by the χ² gate
  int unobserved = 0;  ///< directions left to the odometry (eigenvalue below the floor)
  double max_mahalanobis2 = 0.0;  ///< largest y_k²/S_k of the observed directions
};

class PoseFilter {
 public:
  /// `initial`: the covariance of the start pose.
  PoseFilter(const PoseFilterSettings& settings, const Eigen::Matrix3d& initial);
  /// The robot travelled `distance` ≥ 0 [m] on odometry.
  void predict(double distance);
  /// Registration `z` of the believed pose `x` (updated in place); `information` in (x, y, θ),
  /// `residual_variance` s² [m²].
  FilterUpdate update(Pose2* x, const Pose2& z, const Eigen::Matrix3d& information, double residual_variance);
  /// Laser odometry over the stretch since the last call: the scans measured the motion `measured`
  /// (world frame, at the believed pose) with information `information`, the wheel odometry
  /// moved the belief by `wheel`. Corrects *x along the observed directions, shrinking the
  /// covariance the wheel odometry added over the stretch (`added`). Returns directions used.
  int fuse_motion(Pose2* x, const Pose2& wheel, const Pose2& measured, const Eigen::Matrix3d& information,
                  double residual_variance, const Eigen::Matrix3d& added);
  const Eigen::Matrix3d& covariance() const { return P_; }
  const PoseFilterSettings& settings() const { return settings_; }

 private:
  PoseFilterSettings settings_;
  Eigen::Matrix3d P_;
};

}  // namespace hyperspring::detail
