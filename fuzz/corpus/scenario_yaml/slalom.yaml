format: hyperspring-scenario/1
name: slalom
description: >
  A 3.2 m wide aisle with three pallets (0.8 m x 0.8 m) alternately on its left
  and right. The prior map has each pallet 0.3 m further from the aisle's centre
  line than it is; in reality each one reaches 0.1 m into the object's swept
  band along the straight preplanned path, so the object must weave between them.
seed: 0
workspace: {lower: [-1.5, -1.6], upper: [10.0, 1.6], walls: true}
obstacles:
  boxes:
    - {center: [2.5, 0.5], size: [0.8, 0.8]}
    - {center: [4.5, -0.5], size: [0.8, 0.8]}
    - {center: [6.5, 0.5], size: [0.8, 0.8]}
prior_map:
  moved:
    boxes:
      - {index: 0, offset: [0.0, 0.3]}
      - {index: 1, offset: [0.0, -0.3]}
      - {index: 2, offset: [0.0, 0.3]}
object: {length: 2.0, width: 0.4, mass: 10.0}
supports: {robot_distance: 1.5}
robots: {radius: 0.2}
start: [0.0, 0.0, 0deg]
goal: [8.5, 0.0, 0deg]
path: {points: 30, heading_rule: interpolate, waypoints: []}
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
  hyperelliptic: {optimize_collision_free: false, collided: true, reached_goal: false, note: 'measured: the pushes of pallets ahead and behind fight each other; no method clears all three (optimiser alone)'}
# `--realistic` / Scenario.with_overrides(realistic=True) runs with the drift and
# laser noise a user meets (docs/scenarios.md, "realistic": where the values come from);
# the default localisation (map correction) and formation control (relative) then act.
realistic:
  laser: {noise_std: 0.02}
  localization: {drift_xy: 0.03, drift_theta: 0.015}
