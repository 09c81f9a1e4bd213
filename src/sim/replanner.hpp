// Private: the path correction at the replan rate (docs/simulator.md, "Tracking",
// step 1). Locates robot 1 on the tracked path, builds the remaining path (the
// believed pose, then the tracked points ahead, rest lengths from the preplanned
// arc lengths), gathers both robots' scans placed with the believed poses
// (culled to what can push a remaining pose, thinned to one point per cell),
// calls the SpringPathOptimizer and splices the corrected path into the tracker.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_set>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"
#include "hyperspring/sim/scene.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "hyperspring/types.hpp"
#include "sim/box2d_world.hpp"
#include "sim/global_replan.hpp"
#include "sim/laser_sensor.hpp"
#include "sim/mover_tracking.hpp"
#include "sim/path_tracker.hpp"
#include "sim/recorder.hpp"

namespace hyperspring::detail {

/// The optimiser's start: the remaining path with its rest lengths.
struct RemainingPath {
  RowMatrixX2d P;      ///< n×2 robot 1's points [m]
  VectorXd theta;      ///< n headings [rad]
  VectorXd pre_index;  ///< n fractional preplanned indices
  VectorXd l0p, l0q;   ///< n − 1 rest lengths of P and Q [m]
};

/// Preplanned arc length [m] at fractional index x of a cumulative arc table (clamped).
double preplanned_arc(const VectorXd& arc, double x);

/// Where a path first is not clear of `sensed` (docs/method.md, "When nothing certifies"): the
/// path parameter (points, fractional) of the first pose, on the linear interpolation the formation
/// certificate uses, whose certified clearance (object rectangle and both discs) is ≤ 0; +inf if
/// the whole path clears. Each segment is certified; an unclear one is cut into steps of at most
/// `step` [m] of pose motion (centre plus ½√(L² + H²)·|Δθ|), and the start of the first unclear
/// step is returned (if every step clears, the search goes on with the next segment).
double first_unclear_parameter(const PoseMatrix& poses, double L, double H, double s1, double s2, double robot_radius,
                               const Obstacles& sensed, const CertificateSettings& cs, double step);

/// How global replanning ended the run (none: it did not).
enum class ReplanVerdict { none, blocked, gave_up };

class Replanner {
 public:
  Replanner(const Scene& scene, const PreplannedPath& preplanned);
  Replanner(const Replanner&) = delete;
  Replanner& operator=(const Replanner&) = delete;

  /// False for optimizer.model none without replanning.every_replan: no scans, no corrections.
  bool enabled() const { return optimizer_.has_value() || every_replan_; }
  /// Set once global replanning found no way on (blocked) or gave up; reason() says why.
  ReplanVerdict verdict() const { return verdict_; }
  const std::string& reason() const { return reason_; }

  /// One replan at `time` (robots' true and believed poses as now): scans with both
  /// lasers, corrects the remaining path, hands it to the tracker, records it. Returns the
  /// simulated time the correction is charged (controller.latency; 0 with none) [s].
  /// `live` (with latency): the tracker the robots follow while the correction is under way; the
  /// collision guard checks it against the new scans at once (guard()).
  double replan(double time, const std::array<Pose2, 2>& pose_true, const std::array<Pose2, 2>& pose_believed,
              const Box2dWorld& world, LaserSensor& laser, PathTracker& tracker, Recorder& recorder,
              PathTracker* live = nullptr);
  /// While a correction is under way: scans with both lasers (adding them to the sensed map) and
  /// guards `live` with them; no correction.
  void scan_and_guard(double time, const std::array<Pose2, 2>& pose_true, const std::array<Pose2, 2>& pose_believed,
                      const Box2dWorld& world, LaserSensor& laser, PathTracker& live, Recorder& recorder);
  /// The collision guard (docs/simulator.md, "Collision guard"; `adaptive` and `se2_replan` only):
  /// checks the path `live` from robot 1's believed pose on against `scans` (adaptive: the returns,
  /// formation certificate > 0; se2_replan: the sensed map, the SE(2) planner's motion check) and,
  /// where it first is not clear, stops the carrot short of it at once (never ahead of the robot).
  /// `believed` (may be null): the believed poses, whose object pose is checked first. True if it stopped.
  bool guard(double time, const std::array<Pose2, 2>* believed, const Vector2d& robot1, PathTracker& live,
             Recorder& recorder);
  /// After a late correction took over: guards its path with the newest scans if they came after its start.
  void reguard(double time, const Vector2d& robot1, PathTracker& live, Recorder& recorder);

  /// Between replans: the mover tracker's step (mover_tracking.hpp); true when a new or approaching
  /// mover asks for a replan now. False without movers or tracking.
  bool track(double time, const std::array<Pose2, 2>& pose_true, const std::array<Pose2, 2>& pose_believed,
             const Box2dWorld& world, LaserSensor& laser) {
    return movers_ && movers_->step(time, pose_true, pose_believed, world, laser);
  }

  /// Robot 1's believed position projected onto the tracked path near the carrot, as a path parameter.
  static double locate(const PathTracker& tracker, const Vector2d& p);
  /// Where a corrected path that applies late takes over: the path parameter nearest to `p` among
  /// the segments that start within `reach` [m] of the path's start (the distance the robot moved).
  static double anchor(const PathTracker& tracker, const Vector2d& p, double reach);
  /// The remaining path from robot parameter s_robot, starting at the believed robot 1 pose.
  RemainingPath remaining_path(const PathTracker& tracker, double s_robot, const Pose2& r1b, const Pose2& r2b) const;
  /// Adds the returns of `scan` that can reach a remaining pose to the points (no repeat per cell).
  void gather(const LaserScan& scan, const RemainingPath& path);
  /// The points gathered since the last replan started.
  Eigen::Index points() const { return count_; }
  double cull_radius() const { return cull_radius_; }

 private:
  /// `adaptive` reported nothing certified: slow down, stop short of the first unclear pose, record it.
  void hold_uncertified(double time, const OptimizerResult& out, const std::array<Pose2, 2>& pose_true,
                        PathTracker& tracker, Recorder& recorder, ReplanRecord* rec);

  /// Global replanning (docs/planner.md): plans the remaining way in SE(2) on the sensed map and
  /// makes it the path the corrections start from; false (verdict set) when there is none.
  bool plan_global(double time, const std::array<Pose2, 2>& pose_believed, PathTracker& tracker, Recorder& recorder);
  /// The se2_replan method's replan: a global replan when the tracked path is not clear of the sensed map.
  void replan_se2(double time, const std::array<Pose2, 2>& pose_believed, PathTracker& tracker, Recorder& recorder,
                  ReplanRecord* rec);
  /// Corrects the tracked path from the believed poses with the gathered points and hands it on.
  OptimizerResult correct(const PathTracker& tracker, const std::array<Pose2, 2>& pose_believed,
                          const std::array<LaserScan, 2>& scans, RemainingPath* path);
  void end_run(ReplanVerdict verdict, const std::string& reason);
  /// The guard's first unclear parameter of `live` from robot parameter s on (+inf: clear).
  double guard_unclear(const PathTracker& live, double s, const std::array<Pose2, 2>* believed);
  /// Adds one optimiser call's modelled cost (controller.latency_*) to cost_.
  void charge(const OptimizerResult& out, Eigen::Index poses, Eigen::Index points);
  void rebase(const PreplannedPath& path);  ///< the path the rest lengths and cold starts come from

  const Scene* scene_;  // the simulator's scene (it outlives the replanner)
  bool every_replan_ = false;
  std::optional<SensedMap> sensed_;  // with global replanning only
  int streak_ = 0;        // consecutive uncertified replans
  int global_count_ = 0;  // global replans that gave a path
  ReplanVerdict verdict_ = ReplanVerdict::none;
  std::string reason_;
  double s1_, s2_, L_, H_;
  AdaptiveSettings adaptive_;  // its closed-loop fields and the self-check's radius and tolerance
  bool uncertified_ = false;   // the last replan certified nothing (adaptive)
  ControllerSettings controller_;
  PreplannedPath pre_;
  VectorXd arc_P_, arc_Q_;  // cumulative segment lengths of the preplanned P and Q [m]
  std::optional<SpringPathOptimizer> optimizer_;
  std::optional<MoverTracking> movers_;  // with movers and mover_tracking.enabled only
  double cull_radius_ = 0.0;  // scan points farther than this from every remaining pose are dropped [m]
  RowMatrixX2d scan_points_;  // scratch, 2 scans' worth (no allocation per beam)
  Eigen::Index count_ = 0;
  std::unordered_set<std::int64_t> cells_;
  double cost_ = 0.0;  // the modelled cost of the replan under way [s]
  ReplanRecord counts_;  // its work, attempts and planner iterations (the cost model's counts)
  bool guarded_ = false;  // adaptive and se2_replan: the collision guard runs
  std::array<LaserScan, 2> guard_scans_;  // the newest scans
  double guard_time_ = -1.0;      // when they were taken [s] (< 0: none yet)
  double correction_time_ = 0.0;  // the start of the last correction [s]
};

/// The correction under way when it costs simulated time (controller.latency; docs/simulator.md,
/// "Correction latency"): it works on the scans and believed poses of its start on a copy of the
/// tracker while the robots keep tracking the previous path; the copy takes over at the first
/// control step at or after start + cost, its carrot re-anchored where robot 1 then is. Replans
/// due while it is under way only scan and guard the path being followed (Replanner::guard).
class CorrectionLatency {
 public:
  explicit CorrectionLatency(const ControllerSettings& controller) : controller_(controller) {}
  bool busy() const { return pending_.has_value(); }
  /// Starts a replan at `time` (Replanner::replan); with latency none its path applies at once.
  /// While one is under way: Replanner::scan_and_guard on `tracker` instead.
  void start(Replanner& replanner, double time, const std::array<Pose2, 2>& pose_true,
             const std::array<Pose2, 2>& pose_believed, const Box2dWorld& world, LaserSensor& laser,
             PathTracker& tracker, Recorder& recorder);
  /// At control step `time`: a due correction's path takes over `tracker` (its record's applied_time set).
  void apply_if_due(double time, const Vector2d& robot1_believed, PathTracker& tracker, Recorder& recorder);

 private:
  ControllerSettings controller_;
  Replanner* replanner_ = nullptr;  // the replanner of the correction under way
  std::optional<PathTracker> pending_;
  double due_ = 0.0;                     // start + cost [s]
  Vector2d from_ = Vector2d::Zero();     // robot 1's believed position at the start [m]
};

}  // namespace hyperspring::detail
