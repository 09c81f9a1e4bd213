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
  # A revision from before the layout by subsystem (flat include/hyperspring/X.hpp):
  # shims map this tree's include/hyperspring/<subsystem>/X.hpp paths to it, so that
  # the timer and bench_scene.hpp (this tree's copies) compile against both layouts.
  local shim="$tmp/shim-$2"
  mkdir -p "$shim"
  for h in "$root"/include/hyperspring/*/*.hpp; do
    local rel="${h#"$root"/include/}" flat
    flat="hyperspring/$(basename "$h")"
    if [ ! -e "$src/include/$rel" ] && [ -e "$src/include/$flat" ]; then
      mkdir -p "$shim/$(dirname "$rel")"
      echo "#include \"$flat\"" > "$shim/$rel"
    fi
  done
  # kPi/kTwoPi came to types.hpp after the flat layout: the same constants, for the timer.
  local compat=()
  if ! grep -q "kPi" "$src/include/hyperspring/types.hpp"; then
    printf '#include "hyperspring/types.hpp"\nnamespace hyperspring {\ninline constexpr double kPi = %s;\ninline constexpr double kTwoPi = 2.0 * kPi;\n}\n' \
      "$(sed -n 's/.*constexpr double kPi = \([0-9.]*\);.*/\1/p' "$root/include/hyperspring/types.hpp")" > "$shim/compat_pi.hpp"
    compat=(-include "$shim/compat_pi.hpp")
  fi
  local flags=(-O3 -DNDEBUG -std=c++17 -I"$src/include" -I"$shim" -I"$src/benchmarks" -I"$src/src" -I/usr/include/eigen3)
  g++ "${flags[@]}" "${compat[@]}" -c "$root/benchmarks/optimize_timer.cpp" -o "$tmp/timer-$2.o"
  g++ "${flags[@]}" "$tmp/timer-$2.o" $(find "$src/src" -name "*.cpp") -lbox2d -lpthread -o "$tmp/$2"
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
