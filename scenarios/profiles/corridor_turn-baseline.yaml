format: hyperspring-profile/1
name: corridor_turn-baseline
description: baseline coefficients tuned by `hyperspring tune` on 100 training scenes of corridor_turn (optimize,
  family seed 105); trial 11 of 12.
method: baseline
coefficients:
  baseline: {radius: 1.3723718606717508, k: 0.2678051552559937}
  optimizer: {k: 0.7760651477644475}
tuned_on:
  family: corridor_turn
  family_file: corridor_turn.yaml
  mode: optimize
  seed: 105
  train: {first: 0, count: 100}
  test: {first: 1000000, count: 300}
  study: corridor_turn-baseline-optimize-seed105
  storage: sqlite:///out/tune/corridor_turn-baseline/study.db
  trial: 11
  trials: 12
success:
  train:
    n: 100
    successes: 67
    rate: 0.67
    ci95: [0.5730534379509052, 0.7543687726587197]
  test:
    n: 300
    successes: 188
    rate: 0.6266666666666667
    ci95: [0.5706551328853308, 0.6794753144044509]
  paper_test:
    n: 300
    successes: 34
    rate: 0.11333333333333333
    ci95: [0.082244501875291, 0.15419939587169124]
  paper_train:
    n: 100
    successes: 15
    rate: 0.15
    ci95: [0.0930598528365663, 0.23283559590832364]
  slalom:
    n: 100
    successes: 9
    rate: 0.09
    ci95: [0.04807254000256516, 0.1622621285271631]
  slalom_paper:
    n: 100
    successes: 0
    rate: 0.0
    ci95: [0.0, 0.03699349820698568]
