#!/usr/bin/env bash
# A/B timing of one optimisation (paper configuration) between two git revisions,
# for a machine whose speed drifts: builds benchmarks/optimize_timer.cpp (this
# tree's copy) against each revision's sources, then alternates the two binaries
# for ROUNDS rounds of REPS optimisations and prints the median of each side's
# round medians and the median of the per-round ratios B/A.
# Usage: benchmarks/ab_compare.sh REV_A REV_B [ROUNDS=20] [REPS=100]
#        (REV_B may be WORKTREE for the uncommitted working tree)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 2 ] || { echo "usage: $0 REV_A REV_B [ROUNDS] [REPS]" >&2; exit 2; }
rounds="${3:-20}"
reps="${4:-100}"
py="${PY:-$root/.venv/bin/python}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
build() {  # build REV OUT
  local src="$root"
  if [ "$1" != WORKTREE ]; then
    src="$tmp/src-$2"
    mkdir -p "$src"
    git -C "$root" archive "$1" include src benchmarks | tar -x -C "$src"
  fi
  g++ -O3 -DNDEBUG -std=c++17 -I"$src/include" -I"$src/benchmarks" -I"$src/src" -I/usr/include/eigen3 \
    "$root/benchmarks/optimize_timer.cpp" $(find "$src/src" -name "*.cpp") -lbox2d -lpthread -o "$tmp/$2"
}
echo "building $1 and $2 ..." >&2
build "$1" A
build "$2" B
for _ in $(seq "$rounds"); do
  echo "$("$tmp/A" "$reps") $("$tmp/B" "$reps")"
done | "$py" -c "
import statistics as st, sys
rows = [tuple(map(float, line.split())) for line in sys.stdin]
a = [r[0] for r in rows]; b = [r[1] for r in rows]
print(f'A {sys.argv[1]}: median {st.median(a):.1f} us (rounds {min(a):.1f}-{max(a):.1f})')
print(f'B {sys.argv[2]}: median {st.median(b):.1f} us (rounds {min(b):.1f}-{max(b):.1f})')
print(f'B/A per-round ratio: median {st.median([y / x for x, y in rows]):.3f} over {len(rows)} rounds')
" "$1" "$2"
