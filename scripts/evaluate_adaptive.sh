#!/usr/bin/env bash
# Issue 12's measurement on held-out scenes: every shipped family with `adaptive` beside `none`
# and `hyperelliptic`, on a seed (default 2027) that no development run used, into
# out/eval12/<family>-<mode>/ with the reports. N_OPT / N_CL set the scene counts; FAMILIES,
# MODES and METHODS select; resumes interrupted runs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
py="${PYTHON:-.venv/bin/python}"
SEED="${SEED:-2027}"; N_OPT="${N_OPT:-1000}"; N_CL="${N_CL:-1000}"; WORKERS="${WORKERS:-2}"
FAMILIES="${FAMILIES:-doorway clutter_aisle slalom corridor_turn barn map}"
MODES="${MODES:-optimize}"
METHODS="${METHODS:-none,hyperelliptic,adaptive}"
for mode in $MODES; do
  for f in $FAMILIES; do
    n=$N_OPT; [ "$mode" = closed_loop ] && n=$N_CL
    out="out/eval12/$f-$mode"
    mkdir -p out/eval12
    echo "[evaluate_adaptive] $f $mode n=$n seed=$SEED -> $out ($(date -u +%H:%M:%S))"
    "$py" -m hyperspring.cli evaluate "scenarios/families/$f.yaml" --methods "$METHODS" --n "$n" --seed "$SEED" \
      --mode "$mode" --workers "$WORKERS" --out "$out" --no-progress > "$out.table.md" 2> "$out.log" \
      || echo "[evaluate_adaptive] $f $mode failed (see $out.log)"
    "$py" -m hyperspring.cli report "$out" > /dev/null 2>> "$out.log" || true
  done
done
