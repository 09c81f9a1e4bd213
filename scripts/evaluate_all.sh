#!/usr/bin/env bash
# Runs every shipped family (optimize, then closed loop) into out/eval/<family>-<mode>/ and writes the
# reports; N_OPT / N_CL set the scene counts (the issue's bar: 1000 / 200). Resumes interrupted runs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
py="${PYTHON:-.venv/bin/python}"
N_OPT="${N_OPT:-1000}"; N_CL="${N_CL:-200}"; WORKERS="${WORKERS:-2}"
FAMILIES="${FAMILIES:-doorway corridor_turn clutter_aisle slalom map barn}"
MODES="${MODES:-optimize closed_loop}"
for mode in $MODES; do
  for f in $FAMILIES; do
    n=$N_OPT; [ "$mode" = closed_loop ] && n=$N_CL
    out="out/eval/$f-$mode"
    echo "[evaluate_all] $f $mode n=$n -> $out ($(date -u +%H:%M:%S))"
    "$py" -m hyperspring.cli evaluate "scenarios/families/$f.yaml" --n "$n" --mode "$mode" --workers "$WORKERS" \
      --out "$out" --no-progress > "$out.table.md" 2> "$out.log" || echo "[evaluate_all] $f $mode failed (see $out.log)"
    "$py" -m hyperspring.cli report "$out" > /dev/null 2>> "$out.log" || true
  done
done
