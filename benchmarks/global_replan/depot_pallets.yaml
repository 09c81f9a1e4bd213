format: hyperspring-family/1
name: depot_pallets
kind: map
description: >
  Development scenes for global replanning: start/goal pairs 5-11 m apart on nav2's depot
  map (a real warehouse occupancy map, 5 cm cells), one or two unmapped boxes (0.4-0.8 m,
  pallets and carts) on the way, none of them in the prior map; A* on the prior map.
seed: 41
data:
  maps:
    depot: ../../scenarios/maps/depot/map.yaml
parameters:
  map: depot
  clutter: {integer: [1, 2]}
  missing_fraction: 1.0
  moved_fraction: 0.0
  added: 0
  distance: {uniform: [5.0, 11.0]}
  length: 1.6
  width: 0.4
scenario:
  method: {default: adaptive, potential: {n: 10, B: 0.020, d_max: 1.0, d_min: 1.25}, optimizer: {k: 3.0, iterations: 30}}
  sensor:
    laser: {beams: 360, angle_increment: 1deg, range_max: 4.0}
  controller: {point_spacing: 0.03}
  simulation: {physics_rate: 60, timeout: 90, stop_on_collision: true}
