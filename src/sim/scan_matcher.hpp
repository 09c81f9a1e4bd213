// Private: scan-to-scan registration for laser odometry (the `ekf` localisation model).
// The reference is the previous registration scan placed at the belief it was taken
// from; each of its returns whose neighbours in beam order lie within `link` of it and
// continue one flat surface (chords within 20°) gets the line through them as its surface. The current scan is registered by
// point-to-line Gauss–Newton with Cauchy weights, moving only along the directions its
// returns observe, as MapMatcher does against the prior map.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "hyperspring/types.hpp"

namespace hyperspring::detail {

struct ScanMatchSettings {
  double max_distance = 0.25;  ///< correspondence gate [m]
  double link = 0.3;           ///< neighbouring returns farther apart than this are not one surface [m]
  double kernel = 0.05;        ///< Cauchy scale [m]
  int min_points = 20;         ///< matched returns needed
  int iterations = 15;
};

struct ScanMatch {
  bool ok = false;                ///< enough matches and a step that converged within the gate
  Pose2 pose = Pose2::Zero();     ///< registered pose (the guess unless ok)
  int matched = 0;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  ///< Σ w J Jᵀ in (x, y, θ)
  double weighted_variance = 0.0;                         ///< Σ w r² / Σ w [m²]
};

class ScanToScan {
 public:
  /// Stores `local` (sensor frame) taken at `pose` as the next reference.
  void set_reference(const std::vector<Vector2d>& local, const Pose2& pose, const ScanMatchSettings& settings);
  bool has_reference() const { return !points_.empty(); }
  ScanMatch match(const std::vector<Vector2d>& local, const Pose2& guess, const ScanMatchSettings& settings) const;

 private:
  /// Index of the reference point nearest q within the gate (points_.size() if none).
  std::size_t nearest(const Vector2d& q, double gate2) const;

  std::vector<Vector2d> points_, normals_;  // world frame; unit normals
  // Uniform grid over the reference points (cells of max(link, gate)): a return's
  // candidates are the 3 × 3 cells around it.
  Vector2d origin_ = Vector2d::Zero();
  double cell_ = 0.3;
  long nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace hyperspring::detail
