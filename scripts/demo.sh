#!/usr/bin/env bash
# The main job: sets the machine up (scripts/setup.sh) and runs the paper's
# scenario end to end with `hyperspring demo`, writing figures, the animation
# and metrics.json to out/demo (or the folder given as $1). Further arguments
# go to `hyperspring demo` (e.g. --quick, --no-gif).
# Exit status is the demo's: 0 the hyperelliptic run reached the goal without
# collision and every run matched the scenario's `expected:` outcome; 1 the
# hyperelliptic run failed; 2 usage or scenario error; 3 a run's outcome differs
# from `expected:` (a WARNING on stderr names it). `hyperspring demo --help`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
out="${1:-out/demo}"
shift || true
exec .venv/bin/hyperspring demo --out "$out" "$@"
