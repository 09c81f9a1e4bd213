format: hyperspring-profile/1
name: clutter_aisle-baseline
description: baseline coefficients tuned by `hyperspring tune` on 100 training scenes of clutter_aisle (optimize,
  family seed 103); trial 11 of 12.
method: baseline
coefficients:
  baseline: {radius: 0.8750577149795199, k: 0.8866388161593982}
  optimizer: {k: 6.796230372645804}
tuned_on:
  family: clutter_aisle
  family_file: clutter_aisle.yaml
  mode: optimize
  seed: 103
  train: {first: 0, count: 100}
  test: {first: 1000000, count: 300}
  study: clutter_aisle-baseline-optimize-seed103
  storage: sqlite:///out/tune/clutter_aisle-baseline/study.db
  trial: 11
  trials: 12
success:
  train:
    n: 100
    successes: 59
    rate: 0.59
    ci95: [0.4920143005341078, 0.6813268697886348]
  test:
    n: 300
    successes: 196
    rate: 0.6533333333333333
    ci95: [0.5978480299293977, 0.7049414588950748]
  paper_test:
    n: 300
    successes: 1
    rate: 0.0033333333333333335
    ci95: [0.0005886577218511581, 0.018636693694531237]
  paper_train:
    n: 100
    successes: 0
    rate: 0.0
    ci95: [0.0, 0.03699349820698568]
  doorway:
    n: 100
    successes: 81
    rate: 0.81
    ci95: [0.7222115462093562, 0.8748524849023126]
  doorway_paper:
    n: 100
    successes: 37
    rate: 0.37
    ci95: [0.28182360534324524, 0.4677947041905709]
