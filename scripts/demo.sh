#!/usr/bin/env bash
# The main job: sets the machine up (scripts/setup.sh) and runs the paper's
# scenario end to end with `hyperspring demo`, writing figures, the animation
# and metrics.json to out/demo (or the folder given as $1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
out="${1:-out/demo}"
exec .venv/bin/hyperspring demo --out "$out"
