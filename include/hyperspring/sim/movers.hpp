// Moving obstacles (docs/movers.md): people (discs), carts and forklifts (boxes) that the
// simulator moves as kinematic bodies along a motion model chosen by name, never part of the
// prior map and seen by both lasers; and the speed and separation monitoring that slows the
// carry near them and stops it inside a protective field. A scene without movers runs
// bit-identically to one without this header.
#pragma once

#include <string>

#include "hyperspring/types.hpp"

namespace hyperspring {

/// What moves: its shape and, for the metrics, whether it is a person.
enum class MoverKind {
  person,    ///< a disc of `radius`
  cart,      ///< a box `length` × `width`, heading along its motion
  forklift,  ///< a box `length` × `width`, heading along its motion
};

/// One moving obstacle (a scenario file's `obstacles.movers` entry).
struct MoverSpec {
  MoverKind kind = MoverKind::person;
  /// The motion model by name (docs/movers.md): "waypoints", "constant_velocity" or "social_force".
  std::string model = "waypoints";
  Vector2d start = Vector2d::Zero();  ///< position at t = 0 [m]
  double heading = 0.0;               ///< initial heading [rad] (constant_velocity: its first direction)
  double radius = 0.25;               ///< person: disc radius [m], > 0
  double length = 1.2;                ///< cart, forklift: box length along the heading [m], > 0
  double width = 0.7;                 ///< cart, forklift: box width [m], > 0
  double speed = 1.0;                 ///< walking or driving speed [m/s], ≥ 0
  double start_time = 0.0;            ///< stands at `start` until then [s], ≥ 0
  /// waypoints, social_force: the points visited after `start` (K×2, K ≥ 1) [m].
  RowMatrixX2d waypoints = RowMatrixX2d(0, 2);
  bool loop = true;  ///< after the last waypoint: back to `start` and round again (false: stay there)
  // ---- constant_velocity ----
  double turn_interval = 2.0;  ///< a random turn every this long [s], > 0
  double turn_std = 0.5;       ///< standard deviation of each turn [rad], ≥ 0
  // ---- social_force (Helbing's model, the formation as the only other agent) ----
  double relaxation_time = 0.5;  ///< τ: how fast the walker returns to its desired velocity [s], > 0
  double repulsion = 3.0;        ///< A: repulsion of the object and robots at contact [m/s²], ≥ 0
  double repulsion_range = 0.4;  ///< B: the repulsion's decay length [m], > 0
};

/// Speed and separation monitoring (ISO 3691-4 style fields around the object and both robots),
/// measured on the movers' exact shapes (an ideal safety sensor, docs/movers.md).
struct SeparationSettings {
  bool enabled = true;              ///< monitor when the scene has movers (never without)
  double warning_distance = 1.5;    ///< below this the commanded speed scales down linearly [m], > protective
  double protective_distance = 0.3; ///< at or below this: protective stop [m], > 0
  double resume_margin = 0.1;       ///< resume only beyond protective + this [m], ≥ 0
  double resume_after = 0.5;        ///< ... for this long [s], ≥ 0
  double min_speed_fraction = 0.1;  ///< the scale never goes below this outside the protective field, in [0, 1]
};

/// Tracking of the movers from the scans (docs/movers.md, "Tracking and prediction"): returns
/// the prior map does not explain are clustered, each cluster kept as a constant-velocity
/// Kalman track; the tracks that move are removed from the correction's scans and given to it as
/// predicted discs at each remaining pose's planned time, and a new or approaching one replans.
struct MoverTrackingSettings {
  bool enabled = true;               ///< track when the scene has movers and the method corrects the path
  double rate = 10.0;                ///< tracker scans per second (the replans' scans count too) [Hz], > 0
  double map_tolerance = 0.15;       ///< a return this close to the prior map or the walls is explained [m], > 0
  double cluster_distance = 0.35;    ///< returns closer than this are one cluster [m], > 0
  int min_points = 2;                ///< a cluster has at least this many returns, ≥ 1
  double max_extent = 3.0;           ///< wider clusters are structure, not movers [m], > 0
  double gate = 3.0;                 ///< association gate: Mahalanobis distance of a cluster to a track, > 0
  int confirm_hits = 3;              ///< a track is born after this many associated scans, ≥ 1
  int drop_misses = 5;               ///< and dropped after this many scans in a row without one, ≥ 1
  double acceleration_std = 1.0;     ///< the filter's white-noise acceleration [m/s²], > 0
  double measurement_std = 0.08;     ///< a cluster centre's error [m], > 0
  double initial_speed_std = 1.5;    ///< a new track's velocity uncertainty [m/s], > 0
  double min_travel = 0.4;           ///< a track is a mover once it moved this far from where it was born [m], > 0
  double horizon = 3.0;              ///< predictions reach this far ahead of the replan [s], ≥ 0
  double inflation_sigmas = 1.0;     ///< a predicted disc grows by this many position standard deviations, ≥ 0
  double max_inflation = 0.3;        ///< ... by at most this much [m], ≥ 0
  double approach_time = 3.0;        ///< replan when a mover's time to closest approach is below this [s], ≥ 0
  double approach_distance = 1.5;    ///< ... and that approach nearer than this to the object's centre [m], ≥ 0
  double retrigger_interval = 0.5;   ///< no triggered replan sooner than this after the last replan [s], ≥ 0
};

}  // namespace hyperspring
