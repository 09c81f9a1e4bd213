// The closed-loop simulator: two omnidirectional robots carry the object through
// the true world (Box2D physics, exact clearances), scan it with their lasers,
// localise with drifting odometry, correct the remaining preplanned path with
// the SpringPathOptimizer at the replan rate and track the corrected pathway
// points. All time is simulated time [s]; SI units; deterministic for a given
// scene and seed. Rates and conventions: docs/simulator.md.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "hyperspring/sim/laser_scan.hpp"
#include "hyperspring/sim/scene.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring {

/// Odometry-like drift of one robot's believed pose (LocalizationSettings): each
/// call adds independent N(0, σ²·δ) increments to the x, y and θ errors for a
/// travelled distance δ. With both σ zero the error stays exactly zero and no
/// random numbers are drawn.
class OdometryDrift {
 public:
  OdometryDrift(const LocalizationSettings& settings, std::uint64_t seed);
  /// Adds the drift for a travelled distance [m] (≥ 0) and returns the accumulated error (dx, dy, dθ).
  const Pose2& advance(double distance);
  /// Believed pose: true pose + accumulated error.
  Pose2 believed(const Pose2& true_pose) const { return true_pose + error_; }
  const Pose2& error() const { return error_; }

 private:
  LocalizationSettings settings_;
  std::mt19937_64 rng_;
  Pose2 error_ = Pose2::Zero();
};

enum class EventKind {
  object_collision,  ///< exact clearance object–true obstacles fell to ≤ 0 (start of a contact episode)
  robot_collision,   ///< a robot's exact clearance fell to ≤ 0
  dropped,           ///< formation error or joint force past its threshold: joints removed, run failed
  goal_reached,      ///< the robots believe the object is at the goal; the run ends
  timeout,           ///< simulated time reached simulation.timeout
  stopped,           ///< request_stop() or a stop on collision
  emergency_stop,    ///< the safety monitor stopped the robots (SimulationResult::safety_log says why)
  aborted,           ///< the safety monitor ended the run with the object held (safety_log says why)
  /// `adaptive` only: a replan certified nothing against the sensed scan after one that did (or
  /// the first replan): the robots follow the best path slowly and stop short of its first unclear pose.
  uncertified_slowdown,
  uncertified_stop,  ///< `adaptive` only: the carrot reached that stop; the robots wait for a certified replan
  /// A global SE(2) replan on the sensed occupancy gave a new path (value: its length [m]).
  global_replan,
  /// The run ends: no certified way on exists in what was sensed (SimulationResult::outcome_reason says why).
  blocked,
  /// The run ends: global replanning could not get the robots on (outcome_reason says why).
  gave_up,
  /// A contact with a mover that the robots or the object caused: the touching body moved towards
  /// the mover (robot: 0, 1, or −1 the object; value: that approach speed [m/s]; docs/movers.md).
  mover_hit,
  /// A contact a mover caused: it walked into a formation that stood or moved away (value: the
  /// formation body's approach speed, ≤ 0.02 m/s).
  mover_walk_in,
  /// Speed and separation monitoring: a mover inside the protective field stopped the robots
  /// (value: its distance [m]).
  protective_stop,
  /// The protective field has been clear for separation.resume_after: the robots go on (value: the distance [m]).
  separation_resumed,
  /// `adaptive` and `se2_replan` with correction latency: the newest scans put the path the robots
  /// follow in contact while a correction is under way; the carrot stops short of the first unclear
  /// pose at once (value: the path parameter of that pose; docs/simulator.md, "Collision guard").
  guard_stop,
};

struct SimulationEvent {
  double time = 0.0;                     ///< [s]
  EventKind kind = EventKind::timeout;
  Vector2d position = Vector2d::Zero();  ///< where: the witness point of a collision, else the object centre [m]
  int robot = -1;                        ///< 0 or 1 for robot events, else −1
  /// Clearance [m], formation error [m] or force [N] that triggered it; uncertified_slowdown: the
  /// returned path's clearance bound against the scan [m]; uncertified_stop: how far [m] the stop
  /// lies before the first unclear pose.
  double value = 0.0;
};

/// A snapshot after a control step (what the observer sees).
struct SimulationState {
  double time = 0.0;                 ///< [s]
  long step = 0;                     ///< control steps done
  Pose2 object_true = Pose2::Zero();      ///< object centre and heading in the physics world
  Pose2 object_believed = Pose2::Zero();  ///< implied by the believed robot positions (Eq. 8)
  Pose2 object_reference = Pose2::Zero(); ///< the carrot on the path being tracked
  Pose2 robot1_true = Pose2::Zero(), robot2_true = Pose2::Zero();
  Pose2 robot1_believed = Pose2::Zero(), robot2_believed = Pose2::Zero();
  double clearance = 0.0;        ///< smallest exact object clearance over this control period [m]
  double robot_clearance = 0.0;  ///< smallest exact clearance of either robot over this period [m]
  double formation_error = 0.0;  ///< largest | |r1 − r2| − C | over this period [m]
  double joint_force = 0.0;      ///< largest support-joint reaction force over this period [N]
  double progress = 0.0;         ///< position of the carrot on the current path, in points (0 … N − 1)
  int replans = 0;               ///< path corrections so far
  bool finished = false;
  bool reached_goal = false, collided = false, dropped = false;
  int localization_rejected = 0;  ///< robots whose map registration was rejected this period
  std::array<double, 6> localization_std{};  ///< believed σ_x, σ_y [m], σ_θ [rad] of robot 1, then robot 2
};

/// The corrected path of one replan, as the robots tracked it.
struct ReplanRecord {
  double time = 0.0;        ///< [s]
  RowMatrixX2d P, Q;        ///< M×2 pathway points of robots 1 and 2 (M ≤ N: the remaining path) [m]
  VectorXd theta;           ///< M headings [rad]
  int obstacle_points = 0;  ///< scan points given to the optimiser (after culling/thinning)
  int active_points = 0;    ///< of those, points with a non-zero push on the final path
  double wall_time = 0.0;   ///< optimiser wall time [s] (not part of hash())
  /// `adaptive` only (not part of hash()): nothing certified, the path is followed slowly up to
  /// `stop_parameter`; `unclear_parameter` is where its clearance against the scan first is ≤ 0
  /// (path parameter in points, +inf if nowhere).
  bool uncertified = false;
  double unclear_parameter = std::numeric_limits<double>::infinity();
  double stop_parameter = std::numeric_limits<double>::infinity();
  /// Not part of hash(): this replan planned the remaining way globally in SE(2) on the sensed occupancy.
  bool global_plan = false;
  /// Not part of hash(): the simulated time the correction was charged (controller.latency; 0 with none) [s],
  /// and when its path took over from the previous one [s] (time + cost, rounded up to a control step).
  double cost = 0.0;
  double applied_time = 0.0;
  /// Not part of hash(): what the cost model counts: Σ sweeps × poses × obstacle points over its optimiser
  /// calls, the optimiser's attempts (adaptive) and the SE(2) planner iterations of its global replans.
  double work = 0.0;
  int attempts = 0;
  std::int64_t planner_iterations = 0;
};

struct SimulationResult {
  // ---- time series, one row per control step (row 0: t = 0, before moving) ----
  VectorXd t;                                  ///< [s]
  PoseMatrix object_true, object_believed, object_reference;  ///< T×3
  PoseMatrix robot1_true, robot2_true, robot1_believed, robot2_believed;  ///< T×3
  VectorXd clearance;        ///< T, smallest exact object clearance in the period ending at t [m]
  VectorXd robot_clearance;  ///< T, smallest exact robot clearance [m]
  VectorXd formation_error;  ///< T, largest | |r1 − r2| − C | [m]
  VectorXd joint_force;      ///< T, largest joint reaction force [N]
  // ---- paths ----
  PreplannedPath preplanned;
  std::vector<ReplanRecord> replans_log;  ///< one per replan, in order
  std::vector<SimulationEvent> events;
  // ---- summary ----
  bool reached_goal = false;   ///< the true object pose ended within the goal tolerances
  bool collided = false;       ///< any object or robot clearance ≤ 0
  bool object_collided = false, robot_collided = false;
  bool dropped = false, timed_out = false, stopped = false;
  double time = 0.0;                 ///< simulated duration [s]
  double path_length = 0.0;          ///< length travelled by the true object centre [m]
  double min_clearance = 0.0;        ///< smallest exact object clearance of the whole run [m]
  double min_robot_clearance = 0.0;  ///< [m]
  double max_formation_error = 0.0;  ///< [m]
  double max_joint_force = 0.0;      ///< [N]
  double goal_position_error = 0.0;  ///< |true centre − goal| at the end [m]
  double goal_heading_error = 0.0;   ///< |true heading − goal heading| at the end [rad]
  /// Certified clearance of the preplanned path (object poses, motion between them
  /// included) against the prior map and against the truth [m].
  double preplanned_clearance_prior = 0.0, preplanned_clearance_true = 0.0;
  int replans = 0;
  int uncertified_replans = 0;  ///< `adaptive`: replans that certified nothing (not part of hash(); the events are)
  int uncertified_stops = 0;    ///< `adaptive`: uncertified_stop events
  // ---- how the run ended (not part of hash(); the events are) ----
  /// "reached" (the goal, judged on the true pose), "blocked" (no certified way on in what was
  /// sensed), "failed" (collision stop, drop, abort, timeout, stop, or replanning gave up) or
  /// "running" (not finished yet).
  std::string outcome = "running";
  std::string outcome_reason;  ///< why it was blocked or failed ("" when reached)
  int global_replans = 0;      ///< global SE(2) replans that gave a new path
  double global_replan_wall_time = 0.0;  ///< wall time of every global SE(2) plan, successful or not [s]
  long object_robot_contacts = 0;  ///< Box2D contacts between the object and its robots (filtered: 0)
  // ---- movers (docs/movers.md; not part of hash(), the events are) ----
  int mover_hits = 0;       ///< contacts with movers the robots or the object caused (mover_hit events)
  int mover_walk_ins = 0;   ///< contacts movers caused by walking into the formation (mover_walk_in events)
  int protective_stops = 0; ///< protective_stop events
  int gave_way = 0;         ///< times the carry slowed (warning field) or stopped for a mover, from full speed
  double time_stopped = 0.0;  ///< time in a protective stop [s]
  /// Smallest distance of any mover's exact shape to the object or a robot [m] (+inf: no movers).
  double min_mover_distance = std::numeric_limits<double>::infinity();
  double min_person_distance = std::numeric_limits<double>::infinity();  ///< of the people only [m]
  double time_to_goal = std::numeric_limits<double>::infinity();  ///< when the goal was reached [s] (+inf: never)
  int mover_tracks = 0;     ///< tracks the mover tracker saw move (mover_tracking)
  int tracker_replans = 0;  ///< replans a new or approaching mover track asked for, besides the clock
  /// (T·M)×3: the M movers' true poses (x, y, θ) at each recorded step; row t·M + j is mover j at t.
  PoseMatrix movers = PoseMatrix(0, 3);
  double wall_time = 0.0;          ///< [s] (not part of hash())
  double optimizer_wall_time = 0.0;///< total over replans [s]
  double real_time_factor = 0.0;   ///< time / wall_time
  // ---- localisation and formation (none of it is part of hash()) ----
  RowMatrixX2d localization_error;         ///< T×2, |believed − true| position of robots 1 and 2 [m]
  RowMatrixX2d object_localization_error;  ///< T×2, |believed − true| object centre [m] and |heading| [rad]
  VectorXd localization_rejections;        ///< T, map registrations rejected in the period ending at t
  double final_believed_position_error = 0.0;     ///< |believed centre − goal| at the end [m]
  double final_believed_heading_error = 0.0;      ///< |believed heading − goal heading| at the end [rad]
  double final_localization_error = 0.0;          ///< |believed − true| object centre at the end [m]
  double final_localization_heading_error = 0.0;  ///< |believed − true| object heading at the end [rad]
  double max_localization_error = 0.0;            ///< largest robot position error of the run [m]
  long localization_corrections = 0;              ///< map registrations accepted (both robots)
  long localization_partial = 0;                  ///< of those, with a direction left unobserved
  long localization_rejected_few_points = 0;      ///< rejected: too few matched returns
  long localization_rejected_map_mismatch = 0;    ///< rejected: the map disagrees with the scan
  long localization_rejected_degenerate = 0;      ///< rejected: no direction observable
  long localization_gated = 0;        ///< ekf: registration directions rejected by the χ² gate
  long localization_unobserved = 0;   ///< ekf: registration directions left to the odometry
  long localization_laser_odometry = 0;  ///< ekf: scan-to-scan motions fused
  /// T×6: believed σ_x, σ_y [m], σ_θ [rad] of robot 1, then robot 2 (models that track only the
  /// position: σ_x = σ_y = sqrt(variance), σ_θ = 0).
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> localization_std;
  Eigen::Matrix<double, 6, 3, Eigen::RowMajor> final_localization_covariance = Eigen::Matrix<double, 6, 3, Eigen::RowMajor>::Zero();  ///< 6×3: robot 1's 3×3 covariance (x, y, θ), then robot 2's
  std::string localization_model;  ///< the model that ran: open_loop_drift, map_correction or ekf
  bool relative_formation = false; ///< robot 2 formed from measured relative geometry (formation resolved)
  // ---- fault injection (not part of hash(), though its events are) ----
  bool aborted = false;  ///< the safety monitor ended the run (object held, robots stopped)
  std::vector<SafetyRecord> safety_log;  ///< faults that began / ended and the monitor's reactions, in order

  /// Optimiser wall time of each replan [s].
  VectorXd replan_wall_times() const;
  /// FNV-1a (64-bit) over the bytes of the time series, the replanned paths and
  /// the events: equal for equal runs (wall times excluded).
  std::uint64_t hash() const;
};

/// Called after every control step with the new state.
using SimulationObserver = std::function<void(const SimulationState&)>;

class Simulator {
 public:
  /// Validates the scene (std::invalid_argument naming the field) and builds the world.
  explicit Simulator(const Scene& scene);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Advances one control period (1/controller.control_rate). Returns false once
  /// the run has finished (goal, drop, timeout, stop); then it does nothing.
  bool step();
  /// Steps until finished, calling `observer` (if set) after every control step.
  SimulationResult run(const SimulationObserver& observer = {});
  /// A scan of robot `robot` (0 or 1) from its current true pose, placed with its believed
  /// pose. Noise and dropouts use a stream of their own, so calling this does not change
  /// the run. Throws std::out_of_range for another index.
  LaserScan scan(int robot) const;
  SimulationState state() const;
  /// Ends the run at the next step (thread-safe; callable from the observer).
  void request_stop();
  bool finished() const;
  /// The result so far (complete once finished()).
  SimulationResult result() const;
  const Scene& scene() const;

  /// External control (the ROS 2 sim node): from this call on, step() runs no replanner and no
  /// tracker; the supports are driven at v1, v2 [m/s] (world frame) until the next call, and the
  /// goal counts as reached once the object is within the goal tolerances. std::invalid_argument
  /// for a non-finite velocity.
  void command_supports(const Vector2d& v1, const Vector2d& v2);

  /// Test hook: adds `offset` [m] to the setpoint distance between the robots
  /// (robot 1 backwards, robot 2 forwards along the object's axis), to provoke a drop.
  void set_formation_offset(double offset);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot: Simulator(scene).run(observer).
SimulationResult simulate(const Scene& scene, const SimulationObserver& observer = {});

}  // namespace hyperspring
