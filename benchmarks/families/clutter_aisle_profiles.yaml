format: hyperspring-family/1
name: clutter_aisle
kind: clutter_aisle
description: 2-4 boxes on either side of an aisle reaching into the object's band,
  each mapped further out than it is; alternating sides or random. With the four shipped
  hyperelliptic profiles as adaptive candidates (docs/tuning.md, "Profiles inside
  adaptive"); the same scenes as scenarios/families/clutter_aisle.yaml.
seed: 3
parameters:
  box_count:
    integer:
    - 2
    - 4
  alternating:
    choice:
    - true
    - false
  intrusion:
    uniform:
    - 0.05
    - 0.3
  map_offset:
    uniform:
    - 0.2
    - 0.6
  box_size:
    uniform:
    - 0.5
    - 1.0
  aisle_width:
    uniform:
    - 2.6
    - 3.4
scenario:
  method:
    default: hyperelliptic
    potential:
      n: 10
      B: 0.02
      d_max: 1.0
      d_min: 1.25
    optimizer:
      k: 3.0
      iterations: 30
    adaptive:
      profiles:
      - ../../scenarios/profiles/slalom-hyperelliptic.yaml
      - ../../scenarios/profiles/clutter_aisle-hyperelliptic.yaml
      - ../../scenarios/profiles/corridor_turn-hyperelliptic.yaml
      - ../../scenarios/profiles/doorway-hyperelliptic.yaml
  sensor:
    laser:
      beams: 360
      angle_increment: 1deg
      range_max: 4.0
  controller:
    point_spacing: 0.03
  simulation:
    physics_rate: 60
    timeout: 60
    stop_on_collision: true
