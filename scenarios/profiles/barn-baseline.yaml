format: hyperspring-profile/1
name: barn-baseline
description: baseline coefficients tuned by `hyperspring tune` on 40 training scenes of barn (optimize, family seed
  111); trial 4 of 6.
method: baseline
coefficients:
  baseline: {radius: 0.5727186686443093, k: 0.9519828015633768}
  optimizer: {k: 0.8965492725744878}
tuned_on:
  family: barn
  family_file: barn.yaml
  mode: optimize
  seed: 111
  train: {first: 0, count: 40}
  test: {first: 1000000, count: 100}
  study: barn-baseline-optimize-seed111
  storage: sqlite:///out/tune/barn-baseline/study.db
  trial: 4
  trials: 6
success:
  train:
    n: 40
    successes: 32
    rate: 0.8
    ci95: [0.652426936536005, 0.895000102745623]
  test:
    n: 100
    successes: 87
    rate: 0.87
    ci95: [0.7901964855992357, 0.9224283257275948]
  paper_test:
    n: 100
    successes: 60
    rate: 0.6
    ci95: [0.5020025867910618, 0.6905987135675411]
  paper_train:
    n: 40
    successes: 24
    rate: 0.6
    ci95: [0.44595893660346186, 0.7365167431570808]
  map:
    n: 50
    successes: 17
    rate: 0.34
    ci95: [0.2243694922250009, 0.478461739497674]
  map_paper:
    n: 50
    successes: 14
    rate: 0.28
    ci95: [0.17474170665911232, 0.4166512369595657]
