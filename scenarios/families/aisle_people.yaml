format: hyperspring-family/1
name: aisle_people
kind: aisle_people
description: >
  People walking along a 2.6-3.4 m aisle (to its ends and back) and across it
  (to and fro), 0.1-0.4 people per metre of aisle at 0.6-1.4 m/s, social-force
  walkers that make way for the formation; the object is carried 9 m down the
  aisle with speed and separation monitoring on (docs/movers.md).
seed: 11
parameters:
  density: {uniform: [0.1, 0.4]}
  speed: {uniform: [0.6, 1.4]}
  crossing_fraction: 0.5
  aisle_width: {uniform: [2.6, 3.4]}
scenario:
  method: {default: adaptive, potential: {n: 10, B: 0.020, d_max: 1.0, d_min: 1.25}, optimizer: {k: 3.0, iterations: 30}}
  sensor:
    laser: {beams: 360, angle_increment: 1deg, range_max: 4.0, noise_std: 0.02}
  localization: {drift_xy: 0.03, drift_theta: 0.015}   # the realistic sensing of scenarios/depot.yaml
  controller: {point_spacing: 0.03}
  simulation: {physics_rate: 60, timeout: 90}
