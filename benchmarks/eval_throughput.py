"""Throughput of `hyperspring evaluate` with 1 and 2 LocalCluster workers (the issue's >= 1.8x target).

    .venv/bin/python benchmarks/eval_throughput.py [--family scenarios/families/doorway.yaml] [--n 200]
        [--mode optimize] [--repeats 1]

Each run starts its own LocalCluster, evaluates scenes 0..n-1 into a fresh folder
and is timed from the call to its return (cluster start-up included, so n should
be large enough to amortise it). Prints scenes/s per worker count and the ratio,
the load average before each run (other work on the machine lowers the ratio),
and writes benchmarks/results/eval_throughput.json. Also checks that both runs
give the same table (all columns but wall_time).
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    import pandas as pd

    from hyperspring.evaluation import evaluate
    from hyperspring.evaluation.harness import NONDETERMINISTIC

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--family", default=str(ROOT / "scenarios" / "families" / "doorway.yaml"))
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--mode", default="optimize")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "eval_throughput.json"))
    a = ap.parse_args()
    runs, tables = [], {}
    for rep in range(a.repeats):
        for w in (1, 2):
            d = Path(tempfile.mkdtemp(prefix=f"hs-bench-w{w}-"))
            load = os.getloadavg()[0]
            t0 = time.perf_counter()
            evaluate(a.family, n=a.n, mode=a.mode, out=d, workers=w, progress=False)
            dt = time.perf_counter() - t0
            tables[w] = pd.read_parquet(d / "results.parquet").drop(columns=list(NONDETERMINISTIC))
            shutil.rmtree(d)
            runs.append({"workers": w, "repeat": rep, "seconds": round(dt, 3), "scenes_per_second": round(a.n / dt, 3),
                         "load_average_before": round(load, 2)})
            print(f"workers {w}: {a.n} scenes in {dt:.1f} s = {a.n / dt:.2f} scenes/s (load average {load:.1f})")
    best = {w: max(r["scenes_per_second"] for r in runs if r["workers"] == w) for w in (1, 2)}
    ratio = best[2] / best[1]
    same = tables[1].equals(tables[2])
    print(f"2 workers / 1 worker: {ratio:.2f}x (best of {a.repeats}); identical tables: {same}")
    out = {"family": Path(a.family).name, "n": a.n, "mode": a.mode, "cpu_count": os.cpu_count(), "runs": runs,
           "best_scenes_per_second": best, "ratio": round(ratio, 3), "identical_tables": same}
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
