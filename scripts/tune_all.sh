#!/usr/bin/env bash
# The shipped tuning runs (docs/tuning.md): hyperelliptic and baseline (and adaptive) on the shipped
# families, each judged on its held-out test split and on its partner family (OTHER below).
# Resumable: rerunning continues each study from its SQLite file in out/tune/. Then copies the
# profiles to scenarios/profiles/ and the reports and plots to docs/tuning/.
#   TRIALS (30) N_TRAIN (150) N_TEST (500) N_CROSS (300) WORKERS (2) METHODS FAMILIES TUNE_ARGS (extra options)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
py=.venv/bin/python
TRIALS=${TRIALS:-30}; N_TRAIN=${N_TRAIN:-150}; N_TEST=${N_TEST:-500}; N_CROSS=${N_CROSS:-300}; WORKERS=${WORKERS:-2}
METHODS=${METHODS:-"hyperelliptic baseline"}
FAMILIES=${FAMILIES:-"doorway clutter_aisle"}
declare -A SEED=([doorway]=101 [clutter_aisle]=103 [corridor_turn]=105 [slalom]=107 [map]=109 [barn]=111)
declare -A OTHER=([doorway]=clutter_aisle [clutter_aisle]=doorway [corridor_turn]=slalom [slalom]=corridor_turn
                  [map]=barn [barn]=map)
for fam in $FAMILIES; do
  for m in $METHODS; do
    out="out/tune/$fam-$m"
    echo "[tune_all] $fam $m -> $out ($(date -u +%H:%M:%S), load $(cut -d' ' -f1 /proc/loadavg))"
    $py -m hyperspring tune "scenarios/families/$fam.yaml" --method "$m" --trials "$TRIALS" --n-train "$N_TRAIN" \
      --n-test "$N_TEST" --seed "${SEED[$fam]}" --workers "$WORKERS" \
      --cross "scenarios/families/${OTHER[$fam]}.yaml" --n-cross "$N_CROSS" --out "$out" ${TUNE_ARGS:-}
    mkdir -p scenarios/profiles "docs/tuning/$fam-$m"
    cp "$out/profile.yaml" "scenarios/profiles/$fam-$m.yaml"
    cp "$out"/report.md "$out"/tune.json "$out"/*.png "docs/tuning/$fam-$m/"
    [ -f "$out/importances.json" ] && cp "$out/importances.json" "docs/tuning/$fam-$m/"
  done
done
echo "[tune_all] done $(date -u +%H:%M:%S)"
