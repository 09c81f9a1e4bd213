format: hyperspring-scenario/1
name: corridor_turn
description: >
  An L-shaped corridor, 1.4 m wide: east along y = 0, then north along x = 4.
  The 2.0 m x 0.4 m object must rotate by 90 degrees through the turn. A
  cabinet at the inner corner is not on the prior map; the preplanned path
  (rounded corner, heading along the path) sweeps the object's rear end through it.
seed: 0
workspace: {lower: [-1.5, -1.5], upper: [6.5, 6.5], walls: true}
obstacles:
  boxes:
    - {center: [0.9, 3.6], size: [4.8, 5.8]}      # inner block: x in [-1.5, 3.3], y in [0.7, 6.5]
    - {center: [2.5, -1.1], size: [8.0, 0.8]}     # outer wall below: y in [-1.5, -0.7]
    - {center: [5.6, 2.9], size: [1.8, 7.2]}      # outer wall right: x in [4.7, 6.5], y in [-0.7, 6.5]
    - {center: [3.1, 0.6], size: [0.6, 0.5]}      # the cabinet at the inner corner (not mapped)
prior_map:
  missing: {boxes: [3]}
object: {length: 2.0, width: 0.4, mass: 10.0}
supports: {robot_distance: 1.5}
robots: {radius: 0.2}
start: [0.0, 0.0, 0deg]
goal: [4.0, 5.0, 90deg]
path:
  points: 30
  heading_rule: tangent
  waypoints: [[2.4, 0.0], [3.6, 0.3], [4.0, 1.6]]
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
  baseline: {optimize_collision_free: false, collided: true, reached_goal: false}
  hyperelliptic: {optimize_collision_free: false, collided: true, reached_goal: false, note: 'measured: no method clears the unmapped cabinet with the paper coefficients (optimiser alone)'}
# `--realistic` / Scenario.with_overrides(realistic=True) runs with the drift and
# laser noise a user meets (docs/scenarios.md, "realistic": where the values come from);
# the default localisation (map correction) and formation control (relative) then act.
realistic:
  laser: {noise_std: 0.02}
  localization: {drift_xy: 0.03, drift_theta: 0.015}
