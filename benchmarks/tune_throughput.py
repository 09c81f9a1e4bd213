"""Trials per minute of `hyperspring tune` with 1 and 2 LocalCluster workers (about 2x expected).

    .venv/bin/python benchmarks/tune_throughput.py [--family scenarios/families/doorway.yaml]
        [--method hyperelliptic] [--trials 8] [--n-train 40]

Each worker count gets a fresh LocalCluster and a fresh SQLite study in a temporary folder
and runs the same trial loop (`TrialLoop`: ask, scenes on Dask, tell) to --trials finished
trials, pruning off so every trial runs all its scenes. Timed from the loop's start (the
cluster is up) to its end, and separately with the cluster start-up. The machine is shared:
the 1-minute load average before and after each run is recorded. Writes
benchmarks/results/tune_throughput.json.
"""
from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(fam, method: str, trials: int, n_train: int, workers: int, seed: int) -> dict:
    from hyperspring.evaluation.harness import dask_client
    from hyperspring.tuning.runner import TrialLoop
    from hyperspring.tuning.spaces import space
    from hyperspring.tuning.tune import _config, open_study

    with tempfile.TemporaryDirectory() as tmp:
        load0 = os.getloadavg()[0]
        t0 = time.perf_counter()
        client, cluster = dask_client(workers, None)
        try:
            storage = f"sqlite:///{tmp}/study.db"
            st = open_study(storage, "bench", _config(fam, method, n_train, n_train, seed, "optimize"), seed)
            t1 = time.perf_counter()
            TrialLoop(st, fam, space(method), client, target=trials, n_train=n_train, stage1=n_train,
                      mode="optimize", seed=seed, workers=workers, chunk=max(1, n_train // 2), progress=False).run()
            t2 = time.perf_counter()
        finally:
            client.close()
            cluster.close()
        return {"workers": workers, "trials": trials, "n_train": n_train, "loop_seconds": round(t2 - t1, 3),
                "seconds_with_startup": round(t2 - t0, 3), "trials_per_minute": round(60 * trials / (t2 - t1), 3),
                "trials_per_minute_with_startup": round(60 * trials / (t2 - t0), 3),
                "load_average_before": round(load0, 2), "load_average_after": round(os.getloadavg()[0], 2)}


def main() -> None:
    from hyperspring.evaluation import load_family

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--family", default=str(ROOT / "scenarios" / "families" / "doorway.yaml"))
    ap.add_argument("--method", default="hyperelliptic")
    ap.add_argument("--trials", type=int, default=8)
    ap.add_argument("--n-train", type=int, default=40)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "tune_throughput.json"))
    a = ap.parse_args()
    fam = load_family(a.family)
    runs = [run(fam, a.method, a.trials, a.n_train, w, a.seed) for w in (1, 2)]
    ratio = runs[1]["trials_per_minute"] / runs[0]["trials_per_minute"]
    for r in runs:
        print(f"{r['workers']} worker(s): {r['trials_per_minute']:.2f} trials/min ({r['loop_seconds']:.1f} s loop, "
              f"{r['seconds_with_startup']:.1f} s with start-up), load {r['load_average_before']:.1f} -> "
              f"{r['load_average_after']:.1f}")
    print(f"ratio 2/1 workers: {ratio:.2f}x")
    doc = {"command": f"benchmarks/tune_throughput.py --family {Path(a.family).name} --method {a.method} "
                      f"--trials {a.trials} --n-train {a.n_train} --seed {a.seed}",
           "cpu_count": os.cpu_count(), "runs": runs, "ratio": round(ratio, 3)}
    Path(a.out).write_text(json.dumps(doc, indent=2) + "\n")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
