#!/usr/bin/env bash
# Runs every benchmark and writes benchmarks/results/*.csv (+ scaling.png):
# the C++ Google Benchmarks (CSV, medians of repetitions), the Python-vs-NumPy
# comparison and the scaling sweep. Builds the C++ benchmarks first (Release).
# Usage: benchmarks/run_all.sh   (env: BUILD=build/cpp PY=/work/venv-perf/bin/python REPS=5 JOBS=2)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${BUILD:-build/cpp}"
py="${PY:-.venv/bin/python}"
reps="${REPS:-5}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHYPERSPRING_BUILD_BENCHMARKS=ON > /dev/null
cmake --build "$build" -j"${JOBS:-2}" > /dev/null
mkdir -p benchmarks/results
for b in bench_potential bench_optimizer bench_simulator bench_adaptive; do
  filter=.
  [ "$b" = bench_optimizer ] && filter='Doorway'   # the scaling series: scaling.py
  echo "== $b"
  "$build/benchmarks/$b" --benchmark_filter="$filter" --benchmark_repetitions="$reps" \
    --benchmark_report_aggregates_only=true --benchmark_format=console \
    --benchmark_out="benchmarks/results/$b.json" --benchmark_out_format=json
  "$py" benchmarks/json_to_csv.py "benchmarks/results/$b.json" "benchmarks/results/$b.csv"
done
echo "== python vs numpy, batches"
"$py" benchmarks/bench_python.py --repeats "$reps"
echo "== scaling"
"$py" benchmarks/scaling.py --build "$build" --repetitions 3
echo "== result fingerprint (bit-identity check across changes)"
"$build/benchmarks/result_fingerprint" | tail -1
