// Private: the mover tracker (docs/movers.md, "Tracking and prediction"). Laser returns in the
// believed map frame that the prior map (and the walls) do not explain are clustered (single
// linkage within cluster_distance); each cluster is associated to a track by gated nearest
// neighbour on the Mahalanobis distance of its centre to the track's predicted position; each
// track is a constant-velocity Kalman filter (state x, y, vx, vy; white-noise acceleration). A
// track is confirmed after confirm_hits associated scans and dropped after drop_misses scans in a
// row without one; a confirmed track is a *mover* once it has moved min_travel from where it was
// born — a standing unmapped pallet stays a static track and is never predicted. A track inside a
// cluster it was not given (two people passing close merge into one) coasts without a miss, and
// such a cluster starts no track. Plain geometry,
// no simulator: the scans come in as points with the sensor each came from.
#pragma once

#include <cstdint>
#include <vector>

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/sim/movers.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail {

using Vector4d = Eigen::Matrix<double, 4, 1>;
using Matrix4d = Eigen::Matrix<double, 4, 4>;

/// One track: the filter's state and covariance and what the tracker counts about it.
struct MoverTrack {
  int id = 0;                                  ///< unique within a tracker, in birth order from 1
  Vector4d state = Vector4d::Zero();           ///< x, y [m], vx, vy [m/s] at `time`
  Matrix4d covariance = Matrix4d::Identity();  ///< of `state`
  double time = 0.0;                           ///< the state's time [s]
  double radius = 0.0;                         ///< the cluster's half extent, smoothed [m]
  Vector2d born = Vector2d::Zero();            ///< where it was first seen [m]
  int hits = 0;                                ///< associated scans
  int misses = 0;                              ///< scans in a row without an associated cluster
  bool confirmed = false;                      ///< hits ≥ confirm_hits once
  bool moving = false;                         ///< confirmed and moved ≥ min_travel from `born` once

  Vector2d position() const { return state.head<2>(); }
  Vector2d velocity() const { return state.tail<2>(); }
  /// The predicted position `dt` [s] after `time` and its largest standard deviation [m].
  Vector2d predict(double dt) const { return position() + dt * velocity(); }
  double position_std(double dt, double acceleration_std) const;
};

/// One cluster of unexplained returns.
struct MoverCluster {
  Vector2d centre = Vector2d::Zero();  ///< the estimated centre of the body [m]
  double radius = 0.0;                 ///< half its largest extent [m]
  int points = 0;
};

/// The returns of one scan in the believed map frame and the sensor position they came from.
struct ScanPoints {
  RowMatrixX2d points = RowMatrixX2d(0, 2);  ///< K×2 [m]
  Vector2d sensor = Vector2d::Zero();        ///< [m]
};

class MoverTracker {
 public:
  /// `prior`: the prior map's exact obstacles (walls included); [lower, upper]: the workspace.
  MoverTracker(const MoverTrackingSettings& settings, const Obstacles& prior, const Vector2d& lower,
               const Vector2d& upper);

  /// True when the prior map or the workspace bounds explain a return at `p` (within map_tolerance).
  bool explained(const Vector2d& p) const;
  /// The clusters of the unexplained returns of `scans`.
  std::vector<MoverCluster> cluster(const std::vector<ScanPoints>& scans) const;
  /// One tracker step at `time` [s] (≥ the last one): predict, associate, update, birth and drop.
  /// Returns the ids of the tracks that became movers in this step.
  std::vector<int> update(double time, const std::vector<ScanPoints>& scans);

  /// Every track alive (tentative, static and moving).
  const std::vector<MoverTrack>& tracks() const { return tracks_; }
  /// Tracks that became movers so far.
  int movers_seen() const { return movers_seen_; }
  double last_time() const { return last_time_; }
  const MoverTrackingSettings& settings() const { return settings_; }

 private:
  void predict_all(double time);
  std::vector<int> associate(const std::vector<MoverCluster>& clusters) const;
  void correct(MoverTrack& track, const MoverCluster& cluster) const;
  std::int64_t cell_key(const Vector2d& p) const;

  MoverTrackingSettings settings_;
  Vector2d lower_, upper_;
  double cell_ = 0.05;  // the explained grid's cell size [m]
  std::vector<std::int64_t> explained_cells_;  // sorted keys of cells within map_tolerance of the prior map
  std::vector<MoverTrack> tracks_;
  int next_id_ = 1;
  int movers_seen_ = 0;
  double last_time_ = -1.0;
};

}  // namespace hyperspring::detail
