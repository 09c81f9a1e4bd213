format: hyperspring-scenario/1
name: doorway
description: >
  A wall across the room with a 1.0 m doorway. The prior map puts the doorway
  0.40 m lower than it is (mapped door y in [1.5, 2.5], real [1.9, 2.9]), so the preplanned path (straight through the mapped
  door's centre) drives the 2.0 m x 0.4 m object into the lower jamb.
seed: 0
workspace: {lower: [-1.5, -1.0], upper: [7.5, 5.0], walls: true}
obstacles:
  boxes:
    - {center: [3.0, 0.45], size: [0.2, 2.9]}    # wall below the door, y in [-1.0, 1.9]
    - {center: [3.0, 3.95], size: [0.2, 2.1]}    # wall above the door, y in [2.9, 5.0]
prior_map:
  moved:
    boxes:
      - {index: 0, offset: [0.0, -0.4]}
      - {index: 1, offset: [0.0, -0.4]}
object: {length: 2.0, width: 0.4, mass: 10.0}
supports: {robot_distance: 1.5}
robots: {radius: 0.2}
start: [0.0, 2.0, 0deg]
goal: [6.0, 2.0, 0deg]
path: {points: 30, heading_rule: interpolate, waypoints: []}
method:
  default: hyperelliptic
  potential: {n: 10, B: 0.020, d_max: 1.0, d_min: 1.25}
  optimizer: {k: 3.0, iterations: 30}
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
  hyperelliptic: {optimize_collision_free: true, collided: false, reached_goal: true}
# `--realistic` / Scenario.with_overrides(realistic=True) runs with the drift and
# laser noise a user meets (docs/scenarios.md, "realistic": where the values come from);
# the default localisation (map correction) and formation control (relative) then act.
realistic:
  laser: {noise_std: 0.02}
  localization: {drift_xy: 0.03, drift_theta: 0.015}
