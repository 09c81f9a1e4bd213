#!/usr/bin/env bash
# Builds the hyperspring wheel (once, incrementally in build/py-*, compiled through ccache,
# its progress on the terminal), repairs it with auditwheel to a manylinux tag (Box2D,
# yaml-cpp, OMPL and what they need copied into hyperspring.libs/), leaves it in dist/ and
# installs it into a clean virtual environment (no checkout on the path, only the wheel and
# its declared dependencies). There it proves with auditwheel show and ldd that _core
# resolves every library other than glibc and the C/C++ runtime from inside the wheel, and,
# from a temporary folder outside the checkout, runs the README's Python snippets and its
# quick start; first without the `plot` extra (figures must be skipped with a note, `plot`
# must refuse with the install hint), then with matplotlib and Pillow (`plot` must write
# figures). Called by scripts/test.sh; expects scripts/setup.sh to have run (.venv with
# scikit-build-core, pybind11, auditwheel and patchelf). Prints the build time and what
# ccache served.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
work="$(mktemp -d "${TMPDIR:-/tmp}/hyperspring-wheel.XXXXXX")"
trap 'rm -rf "$work"' EXIT
pin() { grep -i "^$1==" "$root/requirements-dev.txt"; }
export PATH="$root/.venv/bin:$PATH"   # auditwheel finds the pinned patchelf here
export CCACHE_BASEDIR="$root"

echo "-- building the wheel (ninja's progress below; objects come from ccache when unchanged)"
export CCACHE_STATSLOG="$work/ccache.log"
t0=$(date +%s)
set +e
.venv/bin/python -m pip wheel -v --no-build-isolation --no-deps -w "$work/raw" . 2>&1 \
  | grep --line-buffered -E '^ *\[[0-9]+/[0-9]+\] |error|Error|FAILED' | sed -u 's/^ */   /'
status=${PIPESTATUS[0]}
set -e
[ "$status" -eq 0 ] || { echo "the wheel build failed (exit $status)"; exit 1; }
t1=$(date +%s)
hits="$(ccache --show-log-stats 2>/dev/null | grep -iE '^ *(hits|misses)' | tr -s ' ' | paste -sd';' - || true)"
echo "   built in $((t1 - t0)) s; ccache: ${hits:-no compilations logged (nothing to rebuild)}"
unset CCACHE_STATSLOG
raw="$(ls "$work"/raw/hyperspring-*.whl)"

echo "-- repairing it with auditwheel (the libraries it needs go inside)"
.venv/bin/python -m auditwheel repair -w "$work/dist" "$raw" 2>&1 | grep -E "Fixed-up wheel|Repairing|Previous" || true
wheel="$(ls "$work"/dist/hyperspring-*manylinux*.whl)"
echo "   repaired in $(($(date +%s) - t1)) s: $(basename "$wheel") ($(du -k "$wheel" | cut -f1) KiB; before: $(du -k "$raw" | cut -f1) KiB)"
.venv/bin/python -m auditwheel show "$wheel" | sed 's/^/   /' | head -12
mkdir -p "$root/dist"
cp "$wheel" "$root/dist/"
.venv/bin/python - "$wheel" <<'PY'
import sys, zipfile
names = zipfile.ZipFile(sys.argv[1]).namelist()
need = ["hyperspring/scenarios/doorway.yaml", "hyperspring/scenarios/maps/depot/map.pgm",
        "hyperspring/scenarios/families/doorway.yaml", "hyperspring/scenarios/barn/barn_train.json",
        "hyperspring/scenarios/barn/LICENSE", "hyperspring/scenarios/maps/LICENSE.md",
        "hyperspring/docs/scenarios.md", "hyperspring/docs/evaluation.md", "hyperspring/py.typed",
        "hyperspring/examples/doorway.py", "hyperspring/examples/simulate_doorway.py",
        "hyperspring/examples/doorway.cpp"]
missing = [n for n in need if n not in names]
assert not missing, f"the wheel lacks {missing}"
assert any(n.endswith("LICENSE") and ".dist-info/" in n for n in names), "no LICENSE in the wheel's metadata"
libs = sorted(n.rsplit("/", 1)[-1] for n in names if n.startswith("hyperspring.libs/") and not n.endswith("/"))
for want in ("libbox2d", "libyaml-cpp", "libompl"):
    assert any(l.startswith(want) for l in libs), f"the wheel does not carry {want} (hyperspring.libs: {libs})"
print(f"   {len(names)} files: scenarios, maps, format docs, examples and {len(libs)} libraries "
      f"({', '.join(l.split('-')[0] for l in libs)})")
PY

echo "-- clean venv: the wheel with its core dependencies only"
python3 -m venv "$work/venv"
py="$work/venv/bin/python"
"$py" -m pip install -q --disable-pip-version-check "$(pin numpy)" "$(pin pyyaml)" "$wheel" 2>&1 \
  | grep -v "is neither a file nor a directory" || true
core="$("$py" -c 'import hyperspring._core as c; print(c.__file__)')"
case "$core" in "$work/venv/"*) ;; *) echo "_core comes from $core, not the clean venv"; exit 1 ;; esac
# Every library _core needs must resolve inside the venv (the wheel's hyperspring.libs), except
# glibc's own and the C/C++ runtime, which manylinux lets a wheel take from the system.
ldd "$core" > "$work/ldd.txt"
if grep -q "not found" "$work/ldd.txt"; then cat "$work/ldd.txt"; echo "ldd: unresolved libraries"; exit 1; fi
system='^(linux-vdso|ld-linux[^ ]*|libc|libm|libdl|librt|libpthread|libutil|libstdc\+\+|libgcc_s)\.so'
outside="$(awk '{n = $1; sub(".*/", "", n); print n, $3}' "$work/ldd.txt" | grep -vF " $work/venv/" \
           | awk '{print $1}' | grep -vE "$system" || true)"
if [ -n "$outside" ]; then cat "$work/ldd.txt"; echo "_core needs libraries outside the wheel: $outside"; exit 1; fi
echo "   ldd: $(grep -c "$work/venv/" "$work/ldd.txt") libraries from the wheel, the rest glibc and the C/C++ runtime"

mkdir "$work/run"
cd "$work/run"   # outside the checkout: nothing may come from it
export PATH="$work/venv/bin:$PATH"
"$py" - "$root/README.md" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
blocks = re.findall(r"```python\n(.*?)```", text, re.S)
assert len(blocks) >= 2, "README: expected at least two Python snippets"
import hyperspring
assert "/site-packages/" in hyperspring.__file__, hyperspring.__file__
for code in blocks:
    exec(compile(code, "README.md", "exec"), {})
for mod in ("matplotlib", "PIL"):
    assert mod not in sys.modules, f"{mod} was imported although no figure was asked for"
print("   README Python snippets ran (no matplotlib, no Pillow)")
PY
# The README's quick start (every command of its bash blocks), run as written.
sed -n '/^## Quick start/,/^## /p' "$root/README.md" | sed -n '/^```bash/,/^```/p' | grep -vE '^```' \
  | sed 's/  *# .*$//' > quick_start.txt
[ "$(wc -l < quick_start.txt)" -ge 5 ] || { echo "README: too few quick-start commands"; exit 1; }
while read -r cmd; do
  echo "   \$ $cmd"
  set +e; bash -c "$cmd" > out.txt 2> err.txt; rc=$?; set -e
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 1 ]; then cat out.txt err.txt; echo "exit $rc: $cmd"; exit 1; fi
done < quick_start.txt
test -f demo/metrics.json && test -f doorway/result.npz && test -f examples/doorway.py
hyperspring run doorway --quick --out r1 > /dev/null 2> err.txt || true
grep -q "figures skipped" err.txt && [ -f r1/result.npz ] && [ -f r1/metrics.json ]
python -m hyperspring --version | grep -q "^hyperspring "
test -f mydir/depot.yaml && test -f mydir/maps/depot/map.pgm
hyperspring scenarios --format | grep -q "hyperspring-scenario/1"
set +e; hyperspring plot r1/result.npz > out.txt 2> err.txt; rc=$?; set -e
[ "$rc" -eq 2 ] && grep -q "pip install 'hyperspring\[plot\]'" err.txt
echo "   quick start ran; figures skipped and plot refused with the hint, as documented"

echo "-- with the plot extra (matplotlib, Pillow)"
"$py" -m pip install -q --disable-pip-version-check "$(pin matplotlib)" "$(pin pillow)" 2>&1 \
  | grep -v "is neither a file nor a directory" || true
# a result stays plottable after its scenario file is gone (the .npz embeds it)
hyperspring scenarios copy doorway mine > /dev/null 2>&1
hyperspring run mine/doorway.yaml --quick --out r2 > /dev/null 2>&1 || true
rm -rf mine && mv r2 moved
hyperspring plot moved/result.npz --out figs > /dev/null 2>&1
test -s figs/trajectory_hyperelliptic.png && test -s figs/time_series_hyperelliptic.png
hyperspring plot moved/result.npz --out figs --format svg --dpi 72 > /dev/null 2>&1
test -s figs/trajectory_hyperelliptic.svg
python examples/doorway.py --plot door.png > /dev/null && test -s door.png
echo "== wheel check passed: $(basename "$wheel")"
