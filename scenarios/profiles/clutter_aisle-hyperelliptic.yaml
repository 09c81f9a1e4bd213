format: hyperspring-profile/1
name: clutter_aisle-hyperelliptic
description: hyperelliptic coefficients tuned by `hyperspring tune` on 100 training scenes of clutter_aisle (optimize,
  family seed 103); trial 6 of 12.
method: hyperelliptic
coefficients:
  potential: {n: 18, B: 0.01727629824386948, d_max: 0.25645360442306964, d_min: 1.3566973002131044, normalization: active}
  optimizer: {k: 3.506198574358576, iterations: 34}
tuned_on:
  family: clutter_aisle
  family_file: clutter_aisle.yaml
  mode: optimize
  seed: 103
  train: {first: 0, count: 100}
  test: {first: 1000000, count: 300}
  study: clutter_aisle-hyperelliptic-optimize-seed103
  storage: sqlite:///out/tune/clutter_aisle-hyperelliptic/study.db
  trial: 6
  trials: 12
success:
  train:
    n: 100
    successes: 49
    rate: 0.49
    ci95: [0.3942199893044113, 0.5865198806597283]
  test:
    n: 300
    successes: 156
    rate: 0.52
    ci95: [0.4635710820137406, 0.5759231991372775]
  paper_test:
    n: 300
    successes: 42
    rate: 0.14
    ci95: [0.10527132693072412, 0.18383161235094903]
  paper_train:
    n: 100
    successes: 9
    rate: 0.09
    ci95: [0.04807254000256516, 0.1622621285271631]
  doorway:
    n: 100
    successes: 72
    rate: 0.72
    ci95: [0.6251197129007884, 0.7986031478881379]
  doorway_paper:
    n: 100
    successes: 93
    rate: 0.93
    ci95: [0.8625048526092651, 0.9656807389327273]
