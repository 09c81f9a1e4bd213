// A shape-aware preplanned path: sampling-based planning in SE(2) for the
// carried system (the L × H rectangle and both robot discs), with OMPL. The state is the
// object pose (x, y, θ); a state is valid when the exact clearance of the rectangle and of
// both discs against the obstacles is ≥ margin; a motion (x, y linear, θ the shorter way)
// is checked with the collision certificate's bound: no point of the system moves more
// than |Δc| + R·|Δθ| (R = the system's largest distance from the centre), so a pose of
// clearance c guarantees ≥ margin over the next c − margin of that displacement; steps
// never shrink below `motion_tolerance`, so the motion's clearance is ≥ margin − tol/2.
// Planners: RRT-Connect (first solution) or RRT* (asymptotically optimal, path length in
// the same displacement metric). Then OMPL's path simplification (seeded), and a
// resampling to `points` poses that keeps every simplified vertex, so every chord lies on
// the checked path. Deterministic: see Se2PlannerSettings::iterations.
//
// OMPL is an optional dependency (CMake HYPERSPRING_WITH_OMPL); without it plan_se2 throws
// std::runtime_error and se2_planner_available() is false.
#pragma once

#include <cstdint>
#include <string>

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring {

/// The carried system: the rectangle and the two robot discs at its supports.
struct Se2System {
  double length = 2.0;        ///< L [m], > 0
  double width = 0.4;         ///< H [m], > 0
  double s1 = -0.75;          ///< robot 1's support on the object's x-axis [m]
  double s2 = 0.75;           ///< robot 2's support [m], > s1
  double robot_radius = 0.2;  ///< [m], > 0
};

struct Se2PlannerSettings {
  /// "rrt_connect" (stops at the first solution) or "rrt_star" (runs all its iterations, keeps the shortest).
  std::string planner = "rrt_connect";
  double margin = 0.05;            ///< clearance every pose and motion keeps (less tol/2 on motions) [m], ≥ 0
  double motion_tolerance = 0.01;  ///< smallest step of the motion check, in displacement [m], > 0
  /// The deterministic budget: planner iterations (OMPL termination-condition evaluations,
  /// one sample and extension each), ≥ 1. The same inputs and seed give the same path.
  std::int64_t iterations = 20000;
  /// Optional wall-clock cap [s], ≥ 0 (0: none). Reaching it makes the result depend on the
  /// machine (Se2PlanResult::termination == "time"); it is a guard, not the budget.
  double time_limit = 0.0;
  double range = 0.0;              ///< planner step in the displacement metric [m], ≥ 0 (0: OMPL's default)
  double goal_tolerance = 1e-6;    ///< the goal state is reached within this distance [m], > 0
  std::uint64_t seed = 0;          ///< seeds the samplers, the planner and the simplifier
  bool simplify = true;            ///< OMPL reduceVertices + shortcutPath (seeded), then collapse
  int points = 30;                 ///< poses of the output, ≥ 2 (the scene's path_points)
  /// Bounds of the object's centre [m]; lower < upper.
  Vector2d lower = Vector2d(-1.5, -1.5);
  Vector2d upper = Vector2d(7.5, 7.5);
};

struct Se2PlanResult {
  bool solved = false;                 ///< an exact solution (start to goal) was found
  std::string termination;             ///< "solved", "iterations" (budget spent) or "time" (the wall-clock cap)
  PoseMatrix object_poses = PoseMatrix(0, 3);  ///< `points` × 3 poses, continuous θ; empty unless solved
  RowMatrixX2d P = RowMatrixX2d(0, 2);  ///< robot 1's points, centre + s1(cos θ, sin θ) [m]
  RowMatrixX2d Q = RowMatrixX2d(0, 2);  ///< robot 2's points [m]
  PoseMatrix raw_path = PoseMatrix(0, 3);   ///< the simplified planner path (its vertices), continuous θ
  std::int64_t iterations = 0;          ///< iterations used
  std::int64_t states_checked = 0;      ///< validity evaluations (states and motion sub-steps)
  double planning_time = 0.0;           ///< wall time of the whole call [s]
  double length = 0.0;                  ///< length of object_poses in the displacement metric [m]
  /// Smallest exact clearance (rectangle and discs) at the poses the motion check visited on
  /// the output's chords [m] (capped at 1 m). When it is ≥ margin, the whole motion keeps
  /// ≥ margin − motion_tolerance/2 (the bound); it is below margin only when a chord failed
  /// (possible only with more simplified vertices than points).
  double min_clearance = 0.0;
};

/// True when the library was built with OMPL.
bool se2_planner_available();

/// Plans the object from `start` to `goal` (poses, centre [m] and heading [rad]) among
/// `obstacles` (polygons and circles; points ignored). std::invalid_argument naming the
/// field for bad settings, or for a start or goal that violates the margin. Side effect:
/// OMPL's process-wide console log level is set to warnings (its info lines are noise here).
Se2PlanResult plan_se2(const Obstacles& obstacles, const Se2System& system, const Pose2& start, const Pose2& goal,
                       const Se2PlannerSettings& settings = {});

/// Exact clearance [m] of the system at `pose` against `obstacles` (rectangle and both discs;
/// the smallest of the three; +inf without obstacles).
double se2_system_clearance(const Obstacles& obstacles, const Se2System& system, const Pose2& pose);

/// Smallest exact system clearance [m] over a pose sequence (N×3, θ continuous, interpolated
/// linearly as certify_path does), sampled so that no point of the system moves more than
/// `tolerance` [m] > 0 between samples: the continuous motion keeps at least this − tolerance/2.
double se2_path_clearance(const Obstacles& obstacles, const Se2System& system, const PosesRef& poses,
                          double tolerance = 0.002);

}  // namespace hyperspring
