// Private: 2-D scan-to-prior-map registration for map-corrected localisation.
// Point-to-line ICP against the prior map's exact geometry: every
// polygon edge and circle of the prior map, bucketed in a uniform grid so that a
// return finds its candidates in one cell. Each Gauss–Newton step minimises the
// Huber-weighted residuals n·(R p + t − m) along the map normal at the closest map
// point m, and moves the pose only along the directions the matched returns
// observe (eigenvalues of the normal matrix above a floor); a direction nobody
// observes (a single wall, a corridor) keeps its odometry value.
// Why not a library: Debian has no 2-D map-based matcher outside ROS (AMCL,
// slam_toolbox, cartographer need the ROS stack; PCL/small_gicp/KISS-ICP are 3-D
// scan-to-scan or scan-to-local-map registrations without an exact prior map).
#pragma once

#include <cstddef>
#include <vector>

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail {

enum class MatchStatus {
  accepted,      ///< corrected pose (possibly only along observed directions)
  few_points,    ///< fewer matched returns than min_points: odometry kept
  map_mismatch,  ///< too small a fraction matched, or the fit jumped farther than any match: odometry kept
  degenerate,    ///< no direction observed: odometry kept
};

struct MatchSettings {
  int min_points = 30;              ///< matched returns needed
  double max_distance = 0.25;       ///< correspondence gate [m]
  double min_inlier_fraction = 0.5; ///< matched / valid returns needed
  int iterations = 20;              ///< Gauss–Newton steps at most
  double huber = 0.05;              ///< Huber threshold on residuals [m] (the Cauchy scale when cauchy)
  /// Cauchy weights w = 1 / (1 + (r/c)²) instead of Huber's: a return far from the map (a
  /// misplaced door's jamb) loses its pull instead of keeping a constant one.
  bool cauchy = false;
  /// With the returns' surface normals given (match's `normals`): a return pairs only with map
  /// points whose outward normal agrees with its own within this cosine (a front face never with
  /// a jamb's end face); a return without a normal (zero) pairs with any. Below −1: off.
  double normal_agreement = -2.0;
};

struct MatchResult {
  MatchStatus status = MatchStatus::few_points;
  Pose2 pose = Pose2::Zero();  ///< the corrected pose (the guess unless accepted)
  int valid = 0;               ///< returns given
  int matched = 0;             ///< returns within max_distance of the map at the final pose
  int observed_directions = 0; ///< 0 … 3
  double rms = 0.0;            ///< residual RMS of the matched returns [m]
  /// Position variance per axis of the fit [m²]: rms² over the weakest translation eigenvalue.
  double variance = 0.0;
  /// Huber-weighted normal matrix Σ w J Jᵀ of the last step in (x [m], y [m], θ [rad]):
  /// the fit's information up to the residual variance (the EKF's measurement covariance).
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  double weighted_variance = 0.0;  ///< Σ w r² / Σ w of the matched returns of the last step [m²]
};

class MapMatcher {
 public:
  /// `prior`: the prior map's exact geometry (polygons, circles; points ignored);
  /// `max_distance` [m] > 0 sizes the buckets.
  MapMatcher(const Obstacles& prior, double max_distance);

  /// Closest map point to q within max_distance, and the map's outward unit normal there.
  bool nearest(const Vector2d& q, Vector2d* point, Vector2d* normal) const;
  /// The same among the map points whose normal n has n·`facing` ≥ `agreement`.
  bool nearest(const Vector2d& q, Vector2d* point, Vector2d* normal, const Vector2d& facing, double agreement) const;

  /// Registers returns given in the sensor frame (x forward) starting from `guess`; `normals`
  /// (optional, sensor frame, one per return, unit or zero) restrict the pairs as
  /// settings.normal_agreement says.
  MatchResult match(const std::vector<Vector2d>& local, const Pose2& guess, const MatchSettings& settings,
                    const std::vector<Vector2d>* normals = nullptr) const;

 private:
  struct Segment {
    Vector2d a, b;  // a → b along a counter-clockwise polygon: outward normal is the right-hand side
  };
  std::size_t cell(long ix, long iy) const { return static_cast<std::size_t>(iy * nx_ + ix); }
  void insert(std::size_t item, const Vector2d& lo, const Vector2d& hi);
  void prune();

  std::vector<Segment> segments_;
  std::vector<Circle> circles_;
  double max_distance_, cell_size_;
  Vector2d origin_ = Vector2d::Zero();
  long nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> buckets_;  // item < segments_.size(): a segment, else a circle
};

}  // namespace hyperspring::detail
