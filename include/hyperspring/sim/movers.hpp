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

}  // namespace hyperspring
