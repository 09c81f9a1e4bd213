format: hyperspring-family/1
name: warehouse_traffic
kind: warehouse_traffic
description: >
  The nav2 depot map: the object carried north through the gap between two
  shelf columns (as scenarios/depot.yaml) while a 2.0 m x 0.8 m forklift drives
  the east-west lane at y = 7 m to and fro at 0.8-1.5 m/s and one to three carts
  (1.0 m x 0.6 m) drive straight with random turns in the hall north of it at
  0.4-0.8 m/s; speed and separation monitoring on (docs/movers.md).
seed: 13
data:
  map: ../maps/depot/map.yaml
parameters:
  carts: {integer: [1, 3]}
  cart_speed: {uniform: [0.4, 0.8]}
  forklift_speed: {uniform: [0.8, 1.5]}
  forklift_phase: {uniform: [0.0, 1.0]}
scenario:
  method: {default: adaptive, potential: {n: 10, B: 0.020, d_max: 1.0, d_min: 1.25}, optimizer: {k: 3.0, iterations: 30}}
  sensor:
    laser: {beams: 360, angle_increment: 1deg, range_max: 4.0, noise_std: 0.02}
  localization: {drift_xy: 0.03, drift_theta: 0.015}   # the realistic sensing of scenarios/depot.yaml
  controller: {point_spacing: 0.03}
  simulation: {physics_rate: 60, timeout: 90}
