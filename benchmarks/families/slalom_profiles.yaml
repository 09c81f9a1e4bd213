format: hyperspring-family/1
name: slalom
kind: slalom
description: Pallets alternately left and right of the straight path, each mapped
  further out. With the four shipped hyperelliptic profiles as adaptive candidates
  (docs/tuning.md, "Profiles inside adaptive"); the same scenes as scenarios/families/slalom.yaml.
seed: 4
parameters:
  pallet_count:
    integer:
    - 3
    - 5
  spacing:
    uniform:
    - 1.8
    - 2.6
  intrusion:
    uniform:
    - 0.05
    - 0.2
  map_offset:
    uniform:
    - 0.2
    - 0.4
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
