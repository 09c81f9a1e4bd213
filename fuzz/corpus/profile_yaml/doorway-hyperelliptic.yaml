format: hyperspring-profile/1
name: doorway-hyperelliptic
description: hyperelliptic coefficients tuned by `hyperspring tune` on 100 training scenes of doorway (optimize,
  family seed 101); trial 18 of 20.
method: hyperelliptic
coefficients:
  potential: {n: 19, B: 0.014019136250422512, d_max: 0.5573595980190876, d_min: 1.2894505321440906, normalization: active}
  optimizer: {k: 0.4413573093200163, iterations: 30}
tuned_on:
  family: doorway
  family_file: doorway.yaml
  mode: optimize
  seed: 101
  train: {first: 0, count: 100}
  test: {first: 1000000, count: 500}
  study: doorway-hyperelliptic-optimize-seed101
  storage: sqlite:///out/tune/doorway-hyperelliptic/study.db
  trial: 18
  trials: 20
success:
  train:
    n: 100
    successes: 100
    rate: 1.0
    ci95: [0.9630065017930143, 1.0]
  test:
    n: 500
    successes: 494
    rate: 0.988
    ci95: [0.9740696388835527, 0.9944890048259724]
  paper_test:
    n: 500
    successes: 454
    rate: 0.908
    ci95: [0.8794612618638256, 0.930317276319548]
  paper_train:
    n: 100
    successes: 90
    rate: 0.9
    ci95: [0.8256343384950865, 0.9447708629393249]
  clutter_aisle:
    n: 200
    successes: 69
    rate: 0.345
    ci95: [0.2825979437674894, 0.4132441074094632]
  clutter_aisle_paper:
    n: 200
    successes: 31
    rate: 0.155
    ci95: [0.11139636927689314, 0.21160690592342077]
