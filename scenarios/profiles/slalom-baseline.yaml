format: hyperspring-profile/1
name: slalom-baseline
description: baseline coefficients tuned by `hyperspring tune` on 100 training scenes of slalom (optimize, family
  seed 107); trial 10 of 12.
method: baseline
coefficients:
  baseline: {radius: 1.4610038788807498, k: 0.6168026409699193}
  optimizer: {k: 3.928149842523673}
tuned_on:
  family: slalom
  family_file: slalom.yaml
  mode: optimize
  seed: 107
  train: {first: 0, count: 100}
  test: {first: 1000000, count: 300}
  study: slalom-baseline-optimize-seed107
  storage: sqlite:///out/tune/slalom-baseline/study.db
  trial: 10
  trials: 12
success:
  train:
    n: 100
    successes: 25
    rate: 0.25
    ci95: [0.17545211362287672, 0.34304463548061603]
  test:
    n: 300
    successes: 69
    rate: 0.23
    ci95: [0.18597181807303015, 0.28085538638822466]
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
    successes: 68
    rate: 0.68
    ci95: [0.5833738138954762, 0.7633085267500092]
  corridor_turn_paper:
    n: 100
    successes: 4
    rate: 0.04
    ci95: [0.01566330399154762, 0.0983707143588792]
