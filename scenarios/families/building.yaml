format: hyperspring-family/1
name: building
kind: building
description: >
  Real building occupancy maps (scenarios/maps: nav2's warehouse and depot,
  Apache-2.0; AWS RoboMaker's small warehouse and bookstore, MIT-0): start and goal poses of a 1.6 x 0.4 m object on free space, the
  goal 4-12 m away and connected for the object's width; one or two pallets or
  carts on the way that the prior map does not have; A* on the prior map.
  Any ROS map YAML can be named under data.maps (docs/evaluation.md, building).
seed: 8
data:
  maps:
    warehouse: ../maps/warehouse/map.yaml
    depot: ../maps/depot/map.yaml
    aws_small_warehouse: ../maps/aws_small_warehouse/map.yaml
    aws_bookstore: ../maps/aws_bookstore/map.yaml
parameters:
  map: {choice: [warehouse, depot, aws_small_warehouse, aws_bookstore]}
  pallets: {integer: [1, 2]}
  pallet_length: {uniform: [0.8, 1.2]}
  pallet_width: {uniform: [0.6, 0.8]}
  offset: {uniform: [-0.8, 0.8]}
  distance: {uniform: [4.0, 12.0]}
  length: 1.6
  width: 0.4
scenario:
  method: {default: hyperelliptic, potential: {n: 10, B: 0.020, d_max: 1.0, d_min: 1.25}, optimizer: {k: 3.0, iterations: 30}}
  sensor:
    laser: {beams: 360, angle_increment: 1deg, range_max: 4.0}
  controller: {point_spacing: 0.03}
  simulation: {physics_rate: 60, timeout: 90, stop_on_collision: true}
