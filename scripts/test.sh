#!/usr/bin/env bash
# Runs every test: sets the machine up (scripts/setup.sh), builds the C++ core
# and its GoogleTest suite (ctest), installs the CMake package and builds the
# examples against it with find_package(hyperspring) (and again as shared libraries, without
# and with the simulator: scripts/check_shared.sh), checks the Python stubs, runs mypy,
# checks the wheel (scripts/check_wheel.sh), runs pytest, then rebuilds the C++
# tests with ASan+UBSan and runs them again.
# Exits non-zero on the first failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# ccache (when installed) shares compilations between this checkout's builds and other
# clones of the project on the machine: paths are taken relative to the checkout.
export CCACHE_BASEDIR="$root"
jobs="${HYPERSPRING_JOBS:-2}"

bash scripts/setup.sh
export PATH="$root/.venv/bin:$PATH"

echo "== C++ build + ctest"
cmake -S . -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$root/build/prefix" -DHYPERSPRING_BUILD_BENCHMARKS=ON \
  -DHYPERSPRING_WERROR=ON
cmake --build build/cpp -j"$jobs"
ctest --test-dir build/cpp --output-on-failure -j"$jobs"

echo "== install + find_package(hyperspring) from a separate project"
rm -rf build/prefix build/consumer
cmake --install build/cpp
cmake -S examples -B build/consumer -G Ninja -DCMAKE_PREFIX_PATH="$root/build/prefix" -DHYPERSPRING_WERROR=ON
cmake --build build/consumer -j"$jobs"
for exe in build/consumer/example_*; do
  echo "-- running $exe"; "$exe" > /dev/null
done

echo "== shared libraries without the simulator (no Box2D) and with it: install + find_package consumers (scripts/check_shared.sh)"
bash scripts/check_shared.sh

echo "== size rules (files <= 500 lines, functions <= 80), layers (docs/architecture.md), Python stubs and field tables in sync"
.venv/bin/python scripts/check_sizes.py
.venv/bin/python scripts/check_layers.py
.venv/bin/python scripts/check_stubs.py
.venv/bin/python scripts/field_tables.py

echo "== mypy on python/ and examples/ (pinned; settings in pyproject.toml)"
.venv/bin/python -m mypy

echo "== the wheel in a clean venv, README snippets and CLI examples outside the checkout"
bash scripts/check_wheel.sh

echo "== pytest"
.venv/bin/python -m pytest -q

echo "== fuzzing, time-boxed (atheris; fuzz/run.py, docs/reliability.md)"
.venv/bin/python fuzz/run.py --seed "${HYPERSPRING_FUZZ_SEED:-1}" --time "${HYPERSPRING_FUZZ_SECONDS:-7}"

echo "== C++ tests under AddressSanitizer + UndefinedBehaviorSanitizer"
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYPERSPRING_SANITIZE=ON \
  -DHYPERSPRING_BUILD_BENCHMARKS=OFF -DHYPERSPRING_BUILD_EXAMPLES=OFF -DHYPERSPRING_WERROR=ON
cmake --build build/asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan --output-on-failure -j"$jobs"

echo "== all tests passed"
