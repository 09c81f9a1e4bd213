#!/usr/bin/env bash
# Runs every shipped family (optimize, then closed loop) into $OUT/<family>-<mode>/ and writes the
# reports; N_OPT / N_CL set the scene counts (the issue's bar: 1000 / 200). Resumes interrupted runs.
#   FAMILIES, MODES select; SEED (default: each family file's), METHODS (default: evaluate's) and
#   OUT (default out/eval) are passed on; scripts/evaluate_adaptive.sh sets them for the adaptive correction.
#   SEED_ROLE=test runs each family once on its test seed (hyperspring.evaluation.seeds.TEST_SEEDS, the
#   published tables: docs/evaluation.md, "Seeds"); the default is a development run (SEED_ROLE=dev).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
py="${PYTHON:-.venv/bin/python}"
N_OPT="${N_OPT:-1000}"; N_CL="${N_CL:-200}"; WORKERS="${WORKERS:-2}"; OUT="${OUT:-out/eval}"
FAMILIES="${FAMILIES:-doorway corridor_turn clutter_aisle slalom map barn building}"
SEED_ROLE="${SEED_ROLE:-dev}"
MODES="${MODES:-optimize closed_loop}"
extra=()
[ -n "${SEED:-}" ] && extra+=(--seed "$SEED")
[ -n "${METHODS:-}" ] && extra+=(--methods "$METHODS")
tag="$(basename "$0" .sh)"
mkdir -p "$OUT"
for mode in $MODES; do
  for f in $FAMILIES; do
    n=$N_OPT; [ "$mode" = closed_loop ] && n=$N_CL
    out="$OUT/$f-$mode"
    seed=()
    if [ "$SEED_ROLE" = test ]; then
      seed=(--seed "$("$py" -c "from hyperspring.evaluation.seeds import TEST_SEEDS; print(TEST_SEEDS['$f'])")")
    fi
    echo "[$tag] $f $mode n=$n ${SEED:+seed=$SEED }-> $out ($(date -u +%H:%M:%S))"
    "$py" -m hyperspring.cli evaluate "scenarios/families/$f.yaml" --n "$n" --mode "$mode" --workers "$WORKERS" \
      "${extra[@]}" "${seed[@]}" --seed-role "$SEED_ROLE" --out "$out" --no-progress > "$out.table.md" 2> "$out.log" || echo "[$tag] $f $mode failed (see $out.log)"
    "$py" -m hyperspring.cli report "$out" > /dev/null 2>> "$out.log" || true
  done
done
