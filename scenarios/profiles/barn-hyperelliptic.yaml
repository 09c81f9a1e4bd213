format: hyperspring-profile/1
name: barn-hyperelliptic
description: hyperelliptic coefficients tuned by `hyperspring tune` on 40 training scenes of barn (optimize, family
  seed 111); trial 0 of 6.
method: hyperelliptic
coefficients:
  potential: {n: 10, B: 0.02, d_max: 1.0, d_min: 1.25, normalization: active}
  optimizer: {k: 3.0, iterations: 30}
tuned_on:
  family: barn
  family_file: barn.yaml
  mode: optimize
  seed: 111
  train: {first: 0, count: 40}
  test: {first: 1000000, count: 100}
  study: barn-hyperelliptic-optimize-seed111
  storage: sqlite:///out/tune/barn-hyperelliptic/study.db
  trial: 0
  trials: 6
success:
  train:
    n: 40
    successes: 29
    rate: 0.725
    ci95: [0.5716504419378943, 0.8389198375233267]
  test:
    n: 100
    successes: 62
    rate: 0.62
    ci95: [0.5220975529551107, 0.7090240074752127]
  paper_test:
    n: 100
    successes: 62
    rate: 0.62
    ci95: [0.5220975529551107, 0.7090240074752127]
  paper_train:
    n: 40
    successes: 29
    rate: 0.725
    ci95: [0.5716504419378943, 0.8389198375233267]
  map:
    n: 50
    successes: 15
    rate: 0.3
    ci95: [0.19103553500880954, 0.437503504644534]
  map_paper:
    n: 50
    successes: 15
    rate: 0.3
    ci95: [0.19103553500880954, 0.437503504644534]
