format: hyperspring-family/1
name: doorway_misplaced
kind: doorway_hall
description: >
  A doorway in a hall wider than the laser's range, with a prior map that is wrong
  where it matters: the real door lies 0.3-0.6 m along its wall from the mapped one,
  the goal 1.4-2.2 m past the wall (there the door's jambs are the only feature along
  the wall), the odometry drifts
  0.03 m/sqrt(m) and 0.015 rad/sqrt(m), the laser has 2 cm range noise. The robots
  localise with the EKF (localization.model: ekf); the goal counts as reached only
  when the true object pose ends within the goal tolerance (docs/localization.md).
seed: 41
parameters:
  wall_angle: {uniform: [60deg, 120deg]}
  door_width: {uniform: [0.8, 1.3]}
  door_offset: {uniform: [0.3, 0.6]}
  goal_after: {uniform: [1.4, 2.2]}
  offset_side: {choice: [-1, 1]}
  length: {uniform: [1.6, 2.4]}
  width: {uniform: [0.3, 0.5]}
  support_fraction: {uniform: [0.6, 0.8]}
  drift_xy: 0.03
  drift_theta: 0.015
  laser_noise: 0.02
scenario:
  method: {default: hyperelliptic, potential: {n: 10, B: 0.020, d_max: 1.0, d_min: 1.25}, optimizer: {k: 3.0, iterations: 30}}
  sensor:
    laser: {beams: 360, angle_increment: 1deg, range_max: 4.0}
  localization: {model: ekf}
  controller: {point_spacing: 0.03}
  simulation: {physics_rate: 60, timeout: 60, stop_on_collision: true}
