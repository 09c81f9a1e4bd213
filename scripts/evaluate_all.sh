#!/usr/bin/env bash
# Runs every shipped family (optimize, then closed loop) into $OUT/<family>-<mode>/ and writes the
# reports; N_OPT / N_CL set the scene counts (the issue's bar: 1000 / 200). Resumes interrupted runs.
#   FAMILIES, MODES select; SEED (default: each family file's), METHODS (default: evaluate's) and
#   OUT (default out/eval) are passed on; scripts/evaluate_adaptive.sh sets them for the adaptive correction.
#   Development runs only: SEED_ROLE=test is refused; the published tables on the test seeds come from
#   scripts/publish_tables.py, which uses each test seed once (docs/evaluation.md, "Published tables").
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
py="${PYTHON:-.venv/bin/python}"
N_OPT="${N_OPT:-1000}"; N_CL="${N_CL:-200}"; WORKERS="${WORKERS:-2}"; OUT="${OUT:-out/eval}"
FAMILIES="${FAMILIES:-doorway corridor_turn clutter_aisle slalom map barn building}"
SEED_ROLE="${SEED_ROLE:-dev}"
if [ "$SEED_ROLE" = test ]; then
  echo "evaluate_all.sh: the test seeds are run once, by scripts/publish_tables.py --seed-role test (it keeps the ledger of used test seeds)" >&2
  exit 2
fi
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
    echo "[$tag] $f $mode n=$n ${SEED:+seed=$SEED }-> $out ($(date -u +%H:%M:%S))"
    "$py" -m hyperspring.cli evaluate "scenarios/families/$f.yaml" --n "$n" --mode "$mode" --workers "$WORKERS" \
      "${extra[@]}" --seed-role "$SEED_ROLE" --out "$out" --no-progress > "$out.table.md" 2> "$out.log" || echo "[$tag] $f $mode failed (see $out.log)"
    "$py" -m hyperspring.cli report "$out" > /dev/null 2>> "$out.log" || true
  done
done
