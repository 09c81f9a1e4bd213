#!/usr/bin/env bash
# The adaptive correction's measurement on held-out scenes: every shipped family with `adaptive` beside `none`
# and `hyperelliptic`, on a seed (default 2027) that no development run used, into
# out/eval12/<family>-<mode>/ with the reports (scripts/evaluate_all.sh with these defaults).
# N_OPT / N_CL set the scene counts; FAMILIES, MODES and METHODS select; resumes interrupted runs.
export SEED="${SEED:-2027}" N_CL="${N_CL:-1000}" MODES="${MODES:-optimize}" OUT="${OUT:-out/eval12}"
export METHODS="${METHODS:-none,hyperelliptic,adaptive}"
export FAMILIES="${FAMILIES:-doorway clutter_aisle slalom corridor_turn barn map}"
exec bash "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/evaluate_all.sh" "$@"
