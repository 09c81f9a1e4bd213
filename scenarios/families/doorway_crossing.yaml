format: hyperspring-family/1
name: doorway_crossing
kind: doorway_crossing
description: >
  A wall across the path with a 1.0-1.6 m door on it; one or two people cross
  the path just beyond the door, the first arriving within 2 s of the object's
  front reaching the door, at 0.6-1.4 m/s (social-force walkers); speed and
  separation monitoring on (docs/movers.md); laser noise and odometry drift as
  scenarios/depot.yaml "realistic".
seed: 12
parameters:
  door_width: {uniform: [1.0, 1.6]}
  people: {integer: [1, 2]}
  speed: {uniform: [0.6, 1.4]}
  timing: {uniform: [-2.0, 2.0]}
  spacing: {uniform: [1.0, 3.0]}
  beyond: {uniform: [0.6, 1.2]}
scenario:
  method: {default: adaptive, potential: {n: 10, B: 0.020, d_max: 1.0, d_min: 1.25}, optimizer: {k: 3.0, iterations: 30}}
  sensor:
    laser: {beams: 360, angle_increment: 1deg, range_max: 4.0, noise_std: 0.02}
  localization: {drift_xy: 0.03, drift_theta: 0.015}   # the realistic sensing of scenarios/depot.yaml
  controller: {point_spacing: 0.03}
  simulation: {physics_rate: 60, timeout: 60}
