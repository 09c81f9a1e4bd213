format: hyperspring-profile/1
name: slalom-hyperelliptic
description: hyperelliptic coefficients tuned by `hyperspring tune` on 100 training scenes of slalom (optimize,
  family seed 107); trial 3 of 12.
method: hyperelliptic
coefficients:
  potential: {n: 4, B: 0.07484950400970257, d_max: 0.26999660260435787, d_min: 1.0939736108058922, normalization: all_points}
  optimizer: {k: 0.43700780962115277, iterations: 42}
tuned_on:
  family: slalom
  family_file: slalom.yaml
  mode: optimize
  seed: 107
  train: {first: 0, count: 100}
  test: {first: 1000000, count: 300}
  study: slalom-hyperelliptic-optimize-seed107
  storage: sqlite:///out/tune/slalom-hyperelliptic/study.db
  trial: 3
  trials: 12
success:
  train:
    n: 100
    successes: 13
    rate: 0.13
    ci95: [0.07757167427240512, 0.20980351440076428]
  test:
    n: 300
    successes: 41
    rate: 0.13666666666666666
    ci95: [0.10236514609208625, 0.1801554129977505]
  paper_test:
    n: 300
    successes: 0
    rate: 0.0
    ci95: [0.0, 0.012642971224546034]
  paper_train:
    n: 100
    successes: 0
    rate: 0.0
    ci95: [0.0, 0.03699349820698568]
  corridor_turn:
    n: 100
    successes: 29
    rate: 0.29
    ci95: [0.2101483574912227, 0.3853889117557111]
  corridor_turn_paper:
    n: 100
    successes: 2
    rate: 0.02
    ci95: [0.00550196755016235, 0.07001179072854388]
