// Private: scan-to-keyframe registration for laser odometry (the `ekf` localisation model).
// A scan is kept in beam order so that each return knows its neighbours. Every return gets
//   - a surface normal facing the sensor: the principal axis of the returns around it in
//     beam order (within `link` of each other and `normal_radius` of it), where they lie on
//     one flat surface; a return pairs only with reference returns whose normal agrees
//     (within 45°), so that the two faces of a 0.2 m wall are never taken for one another;
//   - an edge: where a flat surface ends in front of free space (the next two beams return
//     nothing, or something farther by more than `link` off the surface's line) and well
//     inside the range limit —
//     a door jamb, a pillar's side; not a shadow behind a nearer object, not where a
//     wall runs out of range. An edge keeps its outward tangent;
//   - a corner: where two flat surfaces meet at more than 45° (a jamb's front corner when
//     its end face is seen), placed at their lines' intersection.
// The reference (keyframe) scan is placed at the belief it was taken from. The current
// scan is registered by Gauss–Newton with Cauchy weights: an edge of the current scan
// pairs with the nearest reference edge of the same orientation, its residual the offset
// along the reference edge's tangent (the only residual that sees along a wall; along the
// tangent, so that a jamb's front and back corners, 0.2 m apart across the wall, agree),
// a corner point-to-point with the nearest reference corner, every other return
// point-to-line with the nearest reference return's surface facing the same way; the pose
// moves only along the directions the residuals observe, as MapMatcher does against the
// prior map.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "hyperspring/types.hpp"

namespace hyperspring::detail {

struct ScanMatchSettings {
  double max_distance = 0.25;   ///< correspondence gate [m]
  double link = 0.3;            ///< neighbouring returns farther apart than this are not one surface [m]
  double normal_radius = 0.2;   ///< returns within this of a return fit its surface [m]
  double kernel = 0.05;         ///< Cauchy scale [m]
  double range_max = 4.0;       ///< the laser's range [m]
  double edge_margin = 0.3;     ///< an edge lies at least this much inside range_max [m]
  int min_points = 20;          ///< matched returns needed
  int iterations = 15;
};

/// One registration scan in beam order.
struct RangeScan {
  double angle_min = 0.0;        ///< angle of beam 0 in the sensor frame [rad]
  double angle_increment = 0.0;  ///< [rad]
  bool full_turn = false;        ///< the last beam neighbours the first
  std::vector<double> range;     ///< per beam [m]; NaN where the beam returned nothing
  /// Optional: each beam's unit direction in the sensor frame (cos, sin of its angle), one per
  /// beam, so that the features need no trigonometry; empty: computed from the angles.
  std::vector<Vector2d> unit;
};

/// Returns of a scan with their surfaces and edges, in the sensor frame.
struct ScanFeatures {
  std::vector<Vector2d> points;
  std::vector<Vector2d> normals;  ///< unit, or zero where no flat surface was found
  std::vector<Vector2d> edges;    ///< outward unit tangent at an edge, zero elsewhere
  std::vector<char> corners;      ///< 1 where the point is a corner (two flat surfaces' intersection)
  int edge_count = 0;
  int corner_count = 0;
};

ScanFeatures extract_features(const RangeScan& scan, const ScanMatchSettings& settings);

struct ScanMatch {
  bool ok = false;                ///< enough matches and a step that converged within the gate
  Pose2 pose = Pose2::Zero();     ///< registered pose (the guess unless ok)
  int matched = 0;                ///< returns paired with the reference
  int edges = 0;                  ///< of them, edge and corner pairs
  double overlap = 0.0;           ///< matched / returns of the current scan with a surface or an edge
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  ///< Σ w J Jᵀ in (x, y, θ)
  double weighted_variance = 0.0;                         ///< Σ w r² / Σ w [m²]
};

class ScanToScan {
 public:
  /// Stores `scan` (sensor frame) taken at `pose` as the reference.
  void set_reference(const ScanFeatures& scan, const Pose2& pose, const ScanMatchSettings& settings);
  bool has_reference() const { return !points_.empty(); }
  /// The pose at which the reference was placed.
  const Pose2& reference_pose() const { return pose_; }
  ScanMatch match(const ScanFeatures& scan, const Pose2& guess, const ScanMatchSettings& settings) const;

 private:
  /// Index of the reference surface point nearest q within the gate whose normal agrees with
  /// `normal` (points_.size() if none).
  std::size_t nearest(const Vector2d& q, const Vector2d& normal, double gate2) const;
  /// Index of the reference edge nearest q within the gate whose tangent agrees with `tangent`.
  std::size_t nearest_edge(const Vector2d& q, const Vector2d& tangent, double gate2) const;
  /// Index of the reference corner nearest q within the gate.
  std::size_t nearest_corner(const Vector2d& q, double gate2) const;
  /// A return of the current scan and its reference partner (index, or points_.size() if none).
  struct Pair {
    std::size_t j;
    char kind;  // 0 none, 1 edge (along the tangent), 2 corner (both axes), 3 surface (along the normal)
  };
  /// Pairs every return of `scan` placed at `x` with its reference partner.
  void pair_up(const ScanFeatures& scan, const Pose2& x, double gate2, std::vector<Pair>* pairs) const;

  Pose2 pose_ = Pose2::Zero();
  std::vector<Vector2d> points_, normals_, tangents_;  // world frame
  std::vector<std::size_t> edges_, corners_;           // indices of the edges and corners
  // Fine uniform grid over the reference surface points, cells of kCell, in compressed rows:
  // cell c holds cell_points_[cell_start_[c] … cell_start_[c + 1]). A search visits rings of cells
  // around the query outward and stops once no farther ring can hold a nearer point, so it finds
  // exactly the nearest point within the gate while visiting a few cells.
  Vector2d origin_ = Vector2d::Zero();
  long nx_ = 0, ny_ = 0;
  std::vector<std::size_t> cell_start_, cell_points_;
  // Cells within `near_gate_` of some reference surface point: a return in any other cell has no
  // pair and is answered without a search.
  std::vector<char> near_;
  double near_gate_ = 0.0;
};

}  // namespace hyperspring::detail
