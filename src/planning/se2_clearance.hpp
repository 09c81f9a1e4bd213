// Private: the exact clearance of the carried system (rectangle + two robot discs) at an
// object pose, and the certified motion sweep the SE(2) planner checks motions with.
// Obstacles near a pose are found through a uniform grid of cells: each polygon or circle
// is listed in every cell whose centre region could hold a pose within `cap` of it, so
// one cell lookup gives every obstacle that can matter; clearances ≥ cap read as cap.
#pragma once

#include <cstdint>
#include <vector>

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/planning/se2_planner.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail {

class Se2Clearance {
 public:
  /// `lower`/`upper`: the region of object centres queried often (outside it every obstacle is checked).
  Se2Clearance(const Obstacles& obstacles, const Se2System& system, const Vector2d& lower, const Vector2d& upper,
               double cap = 1.0);
  /// min(exact clearance of the rectangle and both discs, cap) [m].
  double clearance(const Pose2& pose) const;
  /// Largest distance of any point of the system from the object's centre [m].
  double reach() const { return reach_; }
  /// Displacement bound of the motion a → b (θ the shorter way): |Δc| + reach·|Δθ| [m].
  double displacement(const Pose2& a, const Pose2& b) const;
  /// The pose at fraction t of the motion a → b (x, y linear, θ the shorter way, continuous from a).
  static Pose2 interpolate(const Pose2& a, const Pose2& b, double t);

  /// Sweeps the motion a → b: poses are checked at steps of max(tol, c − margin) in
  /// displacement (c the last clearance), so between checks the clearance stays ≥ margin,
  /// or ≥ margin − tol/2 where the step was tol. Returns false at the first checked pose
  /// below margin; `last_valid` (if set) gets the fraction of the last pose that passed,
  /// `min_clearance` (if set) the smallest clearance checked.
  bool sweep(const Pose2& a, const Pose2& b, double margin, double tol, double* last_valid,
             double* min_clearance) const;

  std::int64_t evaluations() const { return evaluations_; }

 private:
  double obstacle_clearance(std::size_t k, const Pose2& pose, const Vector2d& p, const Vector2d& q) const;

  Obstacles obstacles_;
  Se2System system_;
  double cap_, reach_;
  std::vector<Vector2d> centre_;  // bounding circles: polygons first, then circles
  std::vector<double> radius_;
  Vector2d origin_;
  double cell_ = 0.5;
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> start_, items_;  // CSR lists of obstacle indices per cell
  mutable std::int64_t evaluations_ = 0;
};

}  // namespace hyperspring::detail
