format: hyperspring-scenario/1
name: depot
description: >
  The nav2 depot map (30.2 m x 15.35 m, 5 cm cells): the object is carried north
  through the 1.2 m gap between two shelf columns (x from 16.4 to 17.6 m). A
  pallet left against the left shelf reaches 0.1 m into the object's band along
  the planner's path; it is not on the map, which is the prior. The preplanned
  path is A* on the map (clearance 0.3 m for the object's centre).
seed: 0
workspace: {lower: [0.0, 0.0], upper: [30.2, 15.35], walls: false}
obstacles:
  maps:
    - {file: maps/depot/map.yaml}
  boxes:
    - {center: [16.6, 5.5], size: [0.6, 0.8]}     # the pallet: x in [16.3, 16.9]
  unknown_is_occupied: false
prior_map:
  missing: {boxes: [0]}
object: {length: 1.6, width: 0.4, mass: 10.0}
supports: {robot_distance: 1.2}
robots: {radius: 0.2}
start: [17.0, 1.4, 90deg]
goal: [17.0, 8.6, 90deg]
path:
  points: 30
  heading_rule: interpolate
  planner: {type: astar, clearance: 0.3, unknown_is_occupied: true}
method:
  default: hyperelliptic
sensor:
  laser: {beams: 1000, range_max: 4.0}
simulation: {timeout: 60}
quick:
  laser: {beams: 360, angle_increment: 1deg}
  controller: {point_spacing: 0.03}
  simulation: {physics_rate: 60}
expected:   # measured: optimize_collision_free with `hyperspring optimize` (exact certificate);
            # collided / reached_goal with the closed loop, full settings (tests/test_cli.py)
  none: {optimize_collision_free: false, collided: true, reached_goal: false}
  baseline: {optimize_collision_free: false, collided: false, reached_goal: true}
  hyperelliptic: {optimize_collision_free: true, collided: false, reached_goal: true}
# `--realistic` / Scenario.with_overrides(realistic=True) runs with the drift and
# laser noise a user meets (docs/scenarios.md, "realistic": where the values come from);
# the default localisation (map correction) and formation control (relative) then act.
realistic:
  laser: {noise_std: 0.02}
  localization: {drift_xy: 0.03, drift_theta: 0.015}
