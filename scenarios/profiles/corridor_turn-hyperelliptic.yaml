format: hyperspring-profile/1
name: corridor_turn-hyperelliptic
description: hyperelliptic coefficients tuned by `hyperspring tune` on 100 training scenes of corridor_turn (optimize,
  family seed 105); trial 11 of 12.
method: hyperelliptic
coefficients:
  potential: {n: 2, B: 0.006717778576220619, d_max: 0.37377527647770625, d_min: 1.6724431263044193, normalization: sum}
  optimizer: {k: 1.1087311763909475, iterations: 13}
tuned_on:
  family: corridor_turn
  family_file: corridor_turn.yaml
  mode: optimize
  seed: 105
  train: {first: 0, count: 100}
  test: {first: 1000000, count: 300}
  study: corridor_turn-hyperelliptic-optimize-seed105
  storage: sqlite:///out/tune/corridor_turn-hyperelliptic/study.db
  trial: 11
  trials: 12
success:
  train:
    n: 100
    successes: 52
    rate: 0.52
    ci95: [0.4231657776522397, 0.615354482419481]
  test:
    n: 300
    successes: 134
    rate: 0.44666666666666666
    ci95: [0.39143715496049114, 0.503244761970127]
  paper_test:
    n: 300
    successes: 16
    rate: 0.05333333333333334
    ci95: [0.03309191251909646, 0.08486914177483133]
  paper_train:
    n: 100
    successes: 5
    rate: 0.05
    ci95: [0.02154367915436796, 0.11175046923191913]
  slalom:
    n: 100
    successes: 0
    rate: 0.0
    ci95: [0.0, 0.03699349820698568]
  slalom_paper:
    n: 100
    successes: 0
    rate: 0.0
    ci95: [0.0, 0.03699349820698568]
