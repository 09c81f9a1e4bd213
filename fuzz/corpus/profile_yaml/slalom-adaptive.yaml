format: hyperspring-profile/1
name: slalom-adaptive
description: adaptive coefficients tuned by `hyperspring tune` on 60 training scenes of slalom (optimize, family
  seed 107); trial 4 of 8.
method: adaptive
coefficients:
  adaptive: {B_max: 0.05457562268427391, intrusion_scale: 0.2814871550346632, iterations_max: 72, proximity_power: 2.1972720218707584,
    bending_k: 0.08168397172614228, shift_step: 0.28419732548563936}
tuned_on:
  family: slalom
  family_file: slalom.yaml
  mode: optimize
  seed: 107
  train: {first: 0, count: 60}
  test: {first: 1000000, count: 300}
  study: slalom-adaptive-optimize-seed107
  storage: sqlite:///out/tune/slalom-adaptive/study.db
  trial: 4
  trials: 8
success:
  train:
    n: 60
    successes: 60
    rate: 1.0
    ci95: [0.93982814785791, 1.0]
  test:
    n: 300
    successes: 295
    rate: 0.9833333333333333
    ci95: [0.9615846051669054, 0.9928605226493666]
  paper_test:
    n: 300
    successes: 295
    rate: 0.9833333333333333
    ci95: [0.9615846051669054, 0.9928605226493666]
  paper_train:
    n: 60
    successes: 60
    rate: 1.0
    ci95: [0.93982814785791, 1.0]
  corridor_turn:
    n: 100
    successes: 97
    rate: 0.97
    ci95: [0.9154806357094724, 0.9897454759759611]
  corridor_turn_paper:
    n: 100
    successes: 98
    rate: 0.98
    ci95: [0.929988209271456, 0.9944980324498376]
