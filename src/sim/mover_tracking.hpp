// Private: the mover tracker in the closed loop (docs/movers.md, "Tracking and prediction"). The
// replanner owns one when the scene has movers and mover_tracking.enabled:
//  - between replans, at mover_tracking.rate, both lasers scan and the tracker steps; a new
//    mover or one whose time to closest approach to the object falls below approach_time
//    (nearer than approach_distance) asks for a replan now (step);
//  - at a replan its scans step the tracker too, and the returns of the moving tracks are taken
//    out of them (filter): neither the correction's points nor the sensed occupancy keep them;
//  - after the scan points are gathered, each moving track's predicted disc at each remaining
//    pose's planned time (arc length / cruise_speed) is added as points where that pose can
//    reach it, grown by inflation_sigmas position standard deviations (predict).
#pragma once

#include <array>
#include <set>

#include "hyperspring/sim/scene.hpp"
#include "sim/box2d_world.hpp"
#include "sim/laser_sensor.hpp"
#include "sim/mover_tracker.hpp"
#include "sim/recorder.hpp"

namespace hyperspring::detail {

class MoverTracking {
 public:
  explicit MoverTracking(const Scene& scene);

  /// At a control step between replans: scans and steps the tracker when due; true when a new
  /// or approaching mover asks for a replan now.
  bool step(double time, const std::array<Pose2, 2>& pose_true, const std::array<Pose2, 2>& pose_believed,
            const Box2dWorld& world, LaserSensor& laser);
  /// At a replan at `time`: steps the tracker with its scans and removes the moving tracks'
  /// returns from them (NaN: invalid); counts into the run's summary.
  void filter(double time, const std::array<Pose2, 2>& pose_believed, std::array<LaserScan, 2>* scans,
              Recorder& recorder);
  /// Appends the predicted discs for the remaining path (robot 1's points P, headings theta) to
  /// rows count… of `points` (grown as needed); returns the new count. `reach` [m]: how far from a
  /// pose's object centre a point can push it.
  Eigen::Index predict(const RowMatrixX2d& P, const VectorXd& theta, double reach, RowMatrixX2d* points,
                       Eigen::Index count) const;

  const MoverTracker& tracker() const { return tracker_; }

 private:
  void update(double time, const std::array<Pose2, 2>& pose_believed, const std::array<LaserScan, 2>& scans);
  bool approaching(const MoverTrack& track) const;

  MoverTracker tracker_;
  double s1_, cruise_speed_;
  Vector2d centre_ = Vector2d::Zero();    // the object's believed centre at the last step [m]
  Vector2d velocity_ = Vector2d::Zero();  // its velocity from the last two steps [m/s]
  double centre_time_ = -1.0;
  double last_replan_ = -1e9;
  bool pending_ = false;            // a trigger waiting for retrigger_interval
  std::set<int> approaching_;       // the tracks that asked for a replan as approaching
  int triggered_ = 0;               // replans the tracker asked for
};

}  // namespace hyperspring::detail
