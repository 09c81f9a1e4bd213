// A simulation scene: the true world (workspace, obstacles), the prior map the
// planner believes, the carried object and its two robots, start and goal, the
// preplanned path, the path-correction method and the sensor, localisation,
// controller and timing settings, plus one seed for every random draw.
// SI units throughout (metres, radians, seconds, kilograms, newtons); world
// frame x right, y up, angles counter-clockwise; poses (x, y, θ).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hyperspring/method/hyperelliptic_potential.hpp"
#include "hyperspring/sim/faults.hpp"
#include "hyperspring/sim/laser_scan.hpp"
#include "hyperspring/sim/movers.hpp"
#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/planning/occupancy_grid.hpp"
#include "hyperspring/geometry/path_utils.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"
#include "hyperspring/formation.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring {

/// The rectangular workspace. With `walls`, four boxes of `wall_thickness` just
/// outside it are added to the true obstacles (physical, seen by the laser,
/// counted in the clearance) and to the prior map.
struct Workspace {
  Vector2d lower = Vector2d(-1.5, -1.5);  ///< lower-left corner [m]
  Vector2d upper = Vector2d(7.5, 7.5);    ///< upper-right corner [m], > lower (9 × 9 m as in Sec. IV-A)
  bool walls = true;
  double wall_thickness = 0.2;  ///< [m], > 0.05
};

/// A box obstacle: centre, full sizes along its own axes, rotation about the centre.
struct BoxObstacle {
  Vector2d center = Vector2d::Zero();  ///< [m]
  double size_x = 1.0;                 ///< full size along the box's x-axis [m], > 0
  double size_y = 1.0;                 ///< full size along the box's y-axis [m], > 0
  double theta = 0.0;                  ///< rotation [rad]
};

/// One set of obstacles of every kind the scene supports.
struct ObstacleSet {
  std::vector<BoxObstacle> boxes;
  std::vector<Circle> circles;           ///< radius > 0
  /// Convex, counter-clockwise, ≥ 3 vertices, no edge shorter than 5 mm. Box2D
  /// allows 8 vertices per polygon: larger ones are split into fans in the world adapter.
  std::vector<ConvexPolygon> polygons;
  /// Occupancy grids: occupied cells (unknown cells too when `grid_unknown_is_occupied`)
  /// become boxes via merge_occupied_cells, not one body per cell.
  std::vector<OccupancyGrid> grids;
  bool grid_unknown_is_occupied = false;
};

/// The carried L × H rectangle and where the robots hold it (method.md: s1 < s2 on the local x-axis).
struct ObjectSpec {
  static constexpr double kDefaultSupportFraction = 3.0 / 8.0;  ///< default supports ±(3/8)·L
  double length = 2.0;  ///< L along the object's x-axis [m], > 0
  double width = 0.4;   ///< H [m], > 0
  double mass = 10.0;   ///< [kg], > 0
  /// Support of robot 1 on the local x-axis [m], in [−L/2, L/2]. The one default rule for
  /// supports is s = ±(3/8)·L (kDefaultSupportFraction): ±0.75 m for the default L = 2 m, and
  /// what a scenario file without `supports` gets for its own L (potential_params() always
  /// passes s1, s2 on, so the potential's own ±L/4 fallback never applies to a scene).
  double s1 = -kDefaultSupportFraction * 2.0;
  double s2 = kDefaultSupportFraction * 2.0;  ///< support of robot 2 [m], s1 < s2 ≤ L/2; C = s2 − s1
};

/// The `differential_offset` drive (docs/simulator.md "Robot models"): two driven
/// wheels on one axle and the support point (the disc's centre, where the object rests)
/// `offset` ahead of the axle, as the paper's Sec. II robots ("an offset from the axle of
/// driving wheels"). The paper gives no dimensions: these defaults are chosen for the
/// default 0.2 m disc (wheels inside the footprint; 0.05 m × 12 rad/s = 0.6 m/s rim speed,
/// above max_speed; 30 rad/s² = 1.5 m/s² at the rim; e = half the radius).
struct DifferentialDriveSpec {
  double wheel_base = 0.30;              ///< distance between the two wheels [m], > 0
  double wheel_radius = 0.05;            ///< [m], > 0
  double max_wheel_speed = 12.0;         ///< bound on each wheel's |ω| [rad/s], > 0
  double max_wheel_acceleration = 30.0;  ///< bound on each wheel's |dω/dt| [rad/s²], > 0
  double offset = 0.10;                  ///< e: support point ahead of the axle [m], > 0
};

/// Both robots (identical): omnidirectional discs, or differential drives with the support ahead of the axle.
struct RobotSpec {
  double radius = 0.2;             ///< footprint radius [m], > 0
  double mass = 30.0;              ///< [kg], > 0
  double max_speed = 0.5;          ///< bound on |v| of the support point [m/s], > 0
  double max_acceleration = 1.0;   ///< bound on |dv/dt| [m/s²], > 0 (omni; the wheel limit for differential_offset)
  std::string drive = "omni";      ///< robot model: "omni" or "differential_offset"
  DifferentialDriveSpec differential;  ///< used when drive == "differential_offset"
};

/// Odometry-like drift of each robot's believed pose: an independent random walk
/// in x, y and θ whose increment over a travelled distance δ has standard
/// deviation σ·sqrt(δ), so the error after distance D has std σ·sqrt(D).
/// Both zero: believed == true exactly.
struct LocalizationSettings {
  double drift_xy = 0.0;     ///< σ for x and y [m/sqrt(m)], ≥ 0
  double drift_theta = 0.0;  ///< σ for θ [rad/sqrt(m)], ≥ 0
  // ---- map correction (skipped while both σ are 0: the odometry is exact) ----
  /// How the believed pose is formed: a registered localiser's name (docs/localization.md):
  /// open_loop_drift (odometry only), map_correction (odometry registered against the prior map),
  /// ekf (the registration weighed by an SE(2) EKF, gated, with laser odometry), or a plug-in.
  std::string model = "map_correction";
  double correction_rate = 5.0;      ///< scan-to-map registrations per second and robot [Hz], > 0, ≤ control_rate
  int correction_beam_stride = 4;    ///< the registration scan uses every k-th laser beam, ≥ 1
  int correction_min_points = 30;    ///< fewer matched returns: keep the odometry estimate (rejected), ≥ 3
  double correction_max_distance = 0.25;  ///< a return farther than this from the prior map is unmatched [m], > 0
  /// Fewer matched returns than this fraction of the valid ones: the map is wrong around the robot (rejected), in [0, 1].
  double correction_min_inlier_fraction = 0.5;
  // ---- model ekf (docs/localization.md) ----
  bool ekf_gating = true;              ///< reject registration directions the odometry covariance makes implausible
  double ekf_gate = 9.0;               ///< χ² threshold, 1 degree of freedom per direction (9: 3σ), > 0
  double ekf_measurement_floor = 0.01; ///< smallest σ of a registration along a direction [m, or rad for θ], > 0
  bool ekf_laser_odometry = true;      ///< fuse scan-to-scan motion with the wheel odometry
};

/// Formation control mode (ControllerSettings::formation).
enum class FormationControl { automatic, independent, relative };

/// What a path correction costs in simulated time (ControllerSettings::latency; docs/simulator.md,
/// "Correction latency").
enum class LatencyModel {
  none,      ///< a correction takes no simulated time (applied in the control step it started)
  modelled,  ///< the cost model below: deterministic for a seed
  measured,  ///< the correction's own wall time (not reproducible)
};

/// Tracking of the pathway points (see docs/simulator.md, "Tracking").
struct ControllerSettings {
  double control_rate = 20.0;   ///< control period 1/control_rate [Hz], > 0, ≤ physics_rate
  double replan_rate = 1.0;     ///< scans + path corrections per second [Hz], > 0, ≤ control_rate
  /// Speed of the reference along the path, measured at the faster robot [m/s], > 0, ≤ robot.max_speed.
  double cruise_speed = 0.4;
  double kp = 2.0;              ///< position gain of each robot's P-controller [1/s], > 0
  /// The reference stops advancing while a robot is farther than this from its setpoint [m], > 0.
  double lookahead = 0.15;
  double goal_tolerance = 0.05;          ///< believed centre within this of the goal [m], > 0
  double goal_heading_tolerance = 0.05;  ///< and believed heading within this [rad], > 0
  /// Scan points farther than (1 + d_min)·sqrt(a² + b²) (+ baseline reach) from every remaining
  /// pathway pose cannot push it and are dropped before the optimiser; `cull_margin` widens that [m], ≥ 0.
  double cull_margin = 0.1;
  /// Scan points are thinned to at most one per `point_spacing` × `point_spacing` cell
  /// (first in beam order, robot 1 first) before the optimiser [m], ≥ 0; 0 keeps every return.
  /// Default 2 cm: the beam spacing of the paper's laser at 3 m, so only the dense near returns are thinned.
  double point_spacing = 0.02;
  /// Where each replan starts: true (warm) from the path corrected at the last replan,
  /// false (cold) from the preplanned points, as the paper words it ("adjusts the
  /// preplanned pathway points"). Warm keeps corrections made from earlier scans; cold
  /// lets a correction made from stale or sparse returns disappear (docs/simulator.md).
  bool warm_start = true;
  // ---- formation control ----
  /// How robot 2's position is known: automatic (relative whenever localisation drifts, else
  /// independent), independent (its own global estimate, as before) or relative (robot 1's
  /// estimate + C along the object heading measured at the supports).
  FormationControl formation = FormationControl::automatic;
  double relative_heading_noise = 0.002;  ///< std of the support's relative-heading measurement [rad], ≥ 0
  /// Admittance: each robot's command gets compliance × (measured support force along the object
  /// axis), so the robots yield to each other [m/(s·N)], ≥ 0; used with relative formation only.
  double compliance = 1e-4;
  // ---- correction latency ----
  /// none: a correction applies at once. modelled / measured: a correction started at t works on
  /// the scans and believed poses of t while the robots keep tracking the previous path; its
  /// path applies at the first control step at or after t + cost, re-anchored where robot 1 then is.
  LatencyModel latency = LatencyModel::none;
  /// The modelled cost [s] of one replan: latency_base + latency_per_work · Σ sweeps·poses·points
  /// (over the optimiser's attempts) + latency_per_attempt · attempts, plus for each global SE(2)
  /// replan latency_global_base + latency_per_planner_iteration · planner iterations. Each ≥ 0.
  /// Defaults: hyperelliptic's fit (benchmarks/results/correction_cost.json).
  double latency_base = 0.000533;
  double latency_per_work = 1.66e-09;
  double latency_per_attempt = 0.0;
  double latency_global_base = 0.0293;
  double latency_per_planner_iteration = 0.000244;
};

/// Physics rate, termination, drop thresholds.
struct SimulationSettings {
  double physics_rate = 120.0;   ///< Box2D steps per second [Hz], > 0; rounded to a whole number per control period
  int velocity_iterations = 8;   ///< Box2D solver iterations, ≥ 1
  int position_iterations = 3;   ///< ≥ 1
  double timeout = 120.0;        ///< simulated time limit [s], > 0
  /// Past either threshold the object counts as dropped: the joints are removed and the run fails.
  /// Box2D's revolute joints are stiff, so robots that fight each other or an obstacle show up
  /// mostly as joint force; the formation error catches what the joints let through.
  double max_formation_error = 0.1;  ///< | |r1 − r2| − C | [m], > 0
  /// Reaction force of a support joint [N], > 0. Default 500 N: 50× the 10 N that accelerating the
  /// default 10 kg object at 1 m/s² takes, well under the ~1.8 kN of robots pushing it into a wall.
  double max_joint_force = 500.0;
  bool stop_on_collision = false;    ///< end the run at the first object or robot collision
};

/// Global replanning in the closed loop (docs/planner.md, "Global replanning"): the carried
/// system (object rectangle and both robot discs) planned again in SE(2) with OMPL on the sensed
/// occupancy (the prior map plus every cell the scans have hit that the prior map does not explain).
struct GlobalReplanSettings {
  /// `adaptive`: when its local correction cannot certify a way on, replan globally, then correct
  /// and certify that path; a run then ends reached, blocked or failed, never in a silent wait.
  bool enabled = true;
  /// Every replan is an SE(2) replan of the remaining way when the tracked path is no longer clear
  /// of the sensed occupancy, instead of a path correction (the `se2_replan` method).
  bool every_replan = false;
  int after_uncertified = 3;    ///< consecutive uncertified replans that trigger it (a stop before an unclear pose at once), ≥ 1
  int max_replans = 6;          ///< global replans allowed in one run; one more trigger fails the run, ≥ 1
  double cell = 0.05;           ///< cell of the sensed occupancy [m], > 0; a hit cell is a disc of half its diagonal
  double explained = 0.10;      ///< a hit cell within this of the prior map's obstacles is the map's [m], ≥ 0
  double margin = 0.03;         ///< clearance the SE(2) path keeps from the sensed occupancy [m], ≥ 0
  std::int64_t iterations = 20000;  ///< SE(2) planner budget per replan (deterministic), ≥ 1
  double point_spacing = 0.25;  ///< the new path has a point at least every this [m] of its length, > 0
};

/// The preplanned path derived from a scene: object poses and both robots' pathway points.
struct PreplannedPath {
  PoseMatrix object_poses;  ///< N×3 object centre and heading [m, rad]
  RowMatrixX2d P;           ///< N×2 robot 1's points, centre + s1(cos θ, sin θ) [m]
  RowMatrixX2d Q;           ///< N×2 robot 2's points, centre + s2(cos θ, sin θ) [m]
  VectorXd theta;           ///< N headings, continuous [rad]
};

struct Scene {
  Workspace workspace;
  ObstacleSet obstacles;  ///< the truth: what the robots hit and the laser sees
  ObstacleSet prior_map;  ///< what the planner believed (missing, moved or added obstacles)
  ObjectSpec object;
  RobotSpec robot;
  Pose2 start = Pose2(0.0, 0.0, 0.0);  ///< object centre and heading at t = 0
  Pose2 goal = Pose2(6.0, 6.0, 0.0);   ///< object pose to reach
  /// Via-points of the object's centre (K×2, may be empty: straight line start → goal).
  /// The start and goal centres are added at the ends unless already there (within 1e-9 m).
  RowMatrixX2d waypoints = RowMatrixX2d(0, 2);
  int path_points = 30;  ///< N, points of the resampled preplanned path (Sec. IV-A: 30), ≥ 2
  /// The preplanned object poses as given (N×3, N = path_points, continuous θ; e.g. the SE(2)
  /// planner's); when non-empty they replace waypoints + heading_rule.
  PoseMatrix path_poses = PoseMatrix(0, 3);
  HeadingRule heading_rule = HeadingRule::interpolate;  ///< headings along the preplanned path
  /// The potential's shape parameters (n, B, d_max, d_min, normalization). Its length,
  /// width, s1, s2 and robot_distance are ignored: they are taken from `object`.
  PotentialParams potential;
  /// The path correction. optimizer.model chooses the method: hyperelliptic (the paper),
  /// compression_spring (the baseline) or none (track the preplanned path unchanged; no scans).
  OptimizerSettings optimizer;
  LaserSettings laser;
  LocalizationSettings localization;
  ControllerSettings controller;
  SimulationSettings simulation;
  std::uint64_t seed = 0;  ///< seeds every random draw (noise, dropouts, drift)
  /// Faults injected into the closed loop (faults.hpp); empty: none.
  std::vector<FaultSpec> faults;
  SafetySettings safety;  ///< the safety monitor (on by default only when faults are listed)
  /// People, carts and forklifts that move (movers.hpp): in the truth only, never on the prior map.
  std::vector<MoverSpec> movers;
  SeparationSettings separation;  ///< speed and separation monitoring (only with movers)
  MoverTrackingSettings mover_tracking;  ///< tracking and prediction of the movers (only with movers)
  GlobalReplanSettings replanning;  ///< global SE(2) replanning in the closed loop

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
  /// Exact geometry of the true obstacles (boxes, grid cells and walls as polygons).
  Obstacles true_obstacles() const;
  /// Exact geometry of the prior map.
  Obstacles prior_obstacles() const;
  /// The potential the optimiser uses: `potential` with the object's L, H, s1, s2.
  PotentialParams potential_params() const;
  /// The preplanned path: waypoints resampled to N points by arc length, headings by heading_rule.
  PreplannedPath preplanned_path() const;
};

/// Exact geometry of an obstacle set (boxes and merged grid cells become polygons).
Obstacles to_obstacles(const ObstacleSet& set);

/// The workspace's four walls (when `walls` is on) appended to `out` as polygons: boxes of
/// wall_thickness just outside [lower, upper], overlapping at the corners.
void add_walls(const Workspace& workspace, Obstacles* out);

/// Points every `spacing` [m] (finite, > 0) on the boundaries of an obstacle set, M×2: box and
/// polygon edges (n = max(1, ceil(|edge|/spacing)) points per edge, from its first vertex),
/// circles (max(8, ceil(2πr/spacing)) points from angle 0), each grid's
/// occupied_boundary_points, and, when workspace.walls, the workspace's inner faces. Laser
/// stand-ins for the optimiser-only mode (`hyperspring optimize`, examples/doorway.cpp).
RowMatrixX2d boundary_points(const ObstacleSet& set, const Workspace& workspace, double spacing);

/// An obstacle set burnt into an occupancy grid for the global planner (rasterize in
/// occupancy_grid.hpp): its first grid with every other obstacle burnt in, or, without a grid,
/// a free grid over the workspace at `resolution` [m]. Boxes, polygons and circles mark the
/// cells within half a cell diagonal; grid_unknown_is_occupied marks unknown cells occupied.
OccupancyGrid rasterize(const ObstacleSet& set, const Workspace& workspace, double resolution);

// support_position (object pose → a robot's position): hyperspring/formation.hpp.

}  // namespace hyperspring
