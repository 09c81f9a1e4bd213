format: hyperspring-profile/1
name: doorway-baseline
description: baseline coefficients tuned by `hyperspring tune` on 100 training scenes of doorway (optimize, family
  seed 101); trial 5 of 12.
method: baseline
coefficients:
  baseline: {radius: 0.5297527075411329, k: 0.5691156196680928}
  optimizer: {k: 8.321641040031356}
tuned_on:
  family: doorway
  family_file: doorway.yaml
  mode: optimize
  seed: 101
  train: {first: 0, count: 100}
  test: {first: 1000000, count: 500}
  study: doorway-baseline-optimize-seed101
  storage: sqlite:///out/tune/doorway-baseline/study.db
  trial: 5
  trials: 12
success:
  train:
    n: 100
    successes: 78
    rate: 0.78
    ci95: [0.6892964648501421, 0.8499871761539459]
  test:
    n: 500
    successes: 395
    rate: 0.79
    ci95: [0.7521551530407024, 0.8234227294915976]
  paper_test:
    n: 500
    successes: 168
    rate: 0.336
    ci95: [0.29598800782704915, 0.37851277584434007]
  paper_train:
    n: 100
    successes: 32
    rate: 0.32
    ci95: [0.23669147324999093, 0.41662618610452384]
  clutter_aisle:
    n: 200
    successes: 64
    rate: 0.32
    ci95: [0.25926533315468053, 0.38751898434113546]
  clutter_aisle_paper:
    n: 200
    successes: 0
    rate: 0.0
    ci95: [0.0, 0.018845326377266575]
