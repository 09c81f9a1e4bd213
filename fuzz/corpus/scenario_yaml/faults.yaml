format: hyperspring-scenario/1
name: paper
description: >
  Reconstruction of Sec. IV: a 9 x 9 m workspace, start (0, 0), goal (6, 6), a
  2.0 m x 0.4 m object carried lengthwise along the diagonal by two robots 1.5 m
  apart, through a 45-degree passage between two pallet stacks. The prior map
  has the lower-right stack 0.70 m further from the path than it really is: the
  preplanned path (the centre line of the mapped 1.6 m passage, 0.60 m clearance
  on each side) cuts 0.10 m into the real stack, and the real passage is 0.9 m. Sizes and the map error are ours
  (the paper's figures are lost); docs/scenarios.md says why.
seed: 0
# No boundary walls: the paper gives a 9 x 9 m working space, not walls; with walls the
# corner behind the goal lies inside the potential's long reach (1 + d_min)a = 2.3 m
# and folds the last pathway points (measured: longer path, 0.067 m clearance).
workspace: {lower: [-1.5, -1.5], upper: [7.5, 7.5], walls: false}
obstacles:
  boxes:
    # the passage, axis along the diagonal (45 deg); size [along, across] [m]
    - {center: [2.0808, 3.9192], size: [1.2, 1.0], theta: 45deg}   # upper-left stack
    - {center: [3.4243, 2.5757], size: [1.2, 1.0], theta: 45deg}   # lower-right stack (truth)
    # clutter off the path
    - {center: [5.6, 1.2], size: [1.2, 0.8]}
    - {center: [0.6, 5.8], size: [0.8, 1.4]}
  circles:
    - {center: [1.0, 3.0], radius: 0.35}
    - {center: [6.2, 3.6], radius: 0.3}
prior_map:
  moved:
    boxes:
      - {index: 1, offset: [0.4950, -0.4950]}   # mapped 0.70 m away from the path
object: {length: 2.0, width: 0.4, mass: 10.0}
supports: {robot_distance: 1.5}
robots: {radius: 0.2, mass: 30.0, max_speed: 0.5, max_acceleration: 1.0}
start: [0.0, 0.0, 45deg]
goal: [6.0, 6.0, 45deg]
path:
  points: 30
  heading_rule: interpolate
  waypoints: []          # the planner's path on the prior map: the passage's centre line
method:
  default: hyperelliptic
  potential: {n: 10, B: 0.020, d_max: 1.0, d_min: 1.25, normalization: active}
  optimizer: {k: 3.0, iterations: 30, order: sweep_major}
  baseline: {radius: 0.6, k: 0.05}
sensor:
  laser: {beams: 1000, angle_min: -180deg, angle_increment: 0.36deg, range_max: 4.0}
localization: {drift_xy: 0.0, drift_theta: 0.0}
controller: {control_rate: 20, replan_rate: 2, cruise_speed: 0.4}
simulation: {physics_rate: 120, timeout: 60}
quick:
  laser: {beams: 360, angle_increment: 1deg}
  controller: {point_spacing: 0.03}
  simulation: {physics_rate: 60}
expected:   # measured: optimize_collision_free with `hyperspring optimize` (exact certificate);
            # collided / reached_goal with the closed loop, full settings (tests/test_cli.py)
  none: {optimize_collision_free: false, collided: true, reached_goal: false}
  baseline: {optimize_collision_free: false, collided: false, reached_goal: true, note: 'the closed loop, replanning twice a second, clears what the optimiser alone does not'}
  hyperelliptic: {optimize_collision_free: true, collided: false, reached_goal: true}
# `--realistic` / Scenario.with_overrides(realistic=True) runs with the drift and
# laser noise a user meets (docs/scenarios.md, "realistic": where the values come from);
# the default localisation (map correction) and formation control (relative) then act.
realistic:
  laser: {noise_std: 0.02}
  localization: {drift_xy: 0.03, drift_theta: 0.015}
faults:
  - {kind: laser_blackout, robot: 1, start: 5, duration: 3}
  - {kind: laser_dropout, start: 2, fraction: 0.8}
  - {kind: wheel_slowdown, robot: 2, start: 4, duration: 2}
  - {kind: wheel_stall, robot: 1, start: 8, duration: 1}
  - {kind: localization_jump, robot: both, start: 6, offset: [0.5, 0, 10deg]}
  - {kind: obstacle_appears, start: 3, distance: 0.6, radius: 0.2}
safety: {mode: on, margin: 0.2, abort_after: 5}
