"""Tracking and prediction of the movers in the closed loop (docs/movers.md): scenes 0..N-1 of the
mover families, each run with ``mover_tracking.enabled`` on and off side by side in one process.
Reports per family and setting the success rate (goal reached, no static collision, no drop) with
its Wilson 95 % interval, the scenes with a contact caused by the robots or the object
(``mover_hit``), the failures, the replans' wall time (median, p99: the time-indexed correction's
cost with tracking, the plain correction's without) and the median real-time factor. Writes the
rows as JSON when ``--out`` is given (atomic).

    .venv/bin/python benchmarks/mover_tracking.py [--families aisle_people,doorway_crossing,warehouse_traffic]
        [--n 30] [--method adaptive] [--out benchmarks/results/mover_tracking.json]
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np

from hyperspring import _core
from hyperspring.evaluation.families import load_family
from hyperspring.evaluation.sensing import apply_sensing
from hyperspring.evaluation.stats import wilson

ROOT = Path(__file__).resolve().parents[1]


def run(sc, method: str, tracking: bool) -> dict:
    scene = sc.scene(method)
    scene.mover_tracking.enabled = tracking
    sim = _core.Simulator(scene)
    t0 = time.perf_counter()
    res = sim.run()
    wall = time.perf_counter() - t0
    ok = bool(res.reached_goal) and not res.collided and not res.dropped
    failure = "" if ok else ("collision" if res.collided else "dropped" if res.dropped else
                             "blocked" if res.outcome == "blocked" else "timeout" if res.timed_out else "stopped")
    return {"success": ok, "failure": failure, "mover_hits": int(res.mover_hits),
            "mover_walk_ins": int(res.mover_walk_ins), "replan_wall": [float(r.wall_time) for r in res.replans_log],
            "rtf": float(res.time) / wall if wall > 0 else float("inf"), "mover_tracks": int(res.mover_tracks),
            "tracker_replans": int(res.tracker_replans), "time_to_goal": float(res.time_to_goal)}


def summary(rows: list) -> dict:
    n, k = len(rows), sum(r["success"] for r in rows)
    lo, hi = wilson(k, n)
    caused = sum(r["mover_hits"] > 0 for r in rows)
    clo, chi = wilson(caused, n)
    walls = np.concatenate([np.asarray(r["replan_wall"]) for r in rows]) if rows else np.zeros(0)
    return {"n": n, "success": k, "wilson": [lo, hi], "caused": caused, "caused_wilson": [clo, chi],
            "walk_in_scenes": sum(r["mover_walk_ins"] > 0 for r in rows),
            "failures": dict(Counter(r["failure"] for r in rows if r["failure"])),
            "replans": int(walls.size), "replan_wall_median": float(np.median(walls)) if walls.size else float("nan"),
            "replan_wall_p99": float(np.percentile(walls, 99)) if walls.size else float("nan"),
            "rtf_median": statistics.median(r["rtf"] for r in rows) if rows else float("nan"),
            "tracker_replans": sum(r["tracker_replans"] for r in rows),
            "mover_tracks": sum(r["mover_tracks"] for r in rows)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--families", default="aisle_people,doorway_crossing,warehouse_traffic")
    ap.add_argument("--n", type=int, default=30)
    ap.add_argument("--method", default="adaptive")
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    if a.n < 1:
        print("mover_tracking.py: --n must be >= 1", file=sys.stderr)
        return 2
    out = {}
    print("| family | tracking | n | success [Wilson 95 %] | caused | walk-in scenes | failures | replans | "
          "replan wall median / p99 [ms] | RTF median | tracker replans |")
    print("|---|---|---:|---|---|---:|---|---:|---:|---:|---:|")
    for name in a.families.split(","):
        fam = load_family(ROOT / "scenarios" / "families" / f"{name}.yaml")
        rows = {True: [], False: []}
        for i in range(a.n):
            gs = fam.scene(i)
            apply_sensing(gs.raw, "realistic")
            sc = gs.scenario()
            for tracking in (True, False):
                rows[tracking].append(run(sc, a.method, tracking))
        for tracking in (True, False):
            s = summary(rows[tracking])
            out[f"{name}/{'tracking' if tracking else 'no_tracking'}"] = s
            fails = ", ".join(f"{k} {v}" for k, v in sorted(s["failures"].items())) or "—"
            print(f"| {name} | {'on' if tracking else 'off'} | {s['n']} | {s['success']}/{s['n']} = "
                  f"{100 * s['success'] / s['n']:.0f} % [{100 * s['wilson'][0]:.0f} %, {100 * s['wilson'][1]:.0f} %] | "
                  f"{s['caused']} [0 %, {100 * s['caused_wilson'][1]:.0f} %] | {s['walk_in_scenes']} | {fails} | "
                  f"{s['replans']} | {1e3 * s['replan_wall_median']:.1f} / {1e3 * s['replan_wall_p99']:.1f} | "
                  f"{s['rtf_median']:.0f}x | {s['tracker_replans']} |", flush=True)
    if a.out is not None:
        a.out.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=a.out.parent, prefix=a.out.name, suffix=".tmp")
        with os.fdopen(fd, "w") as f:
            json.dump({"method": a.method, "n": a.n, "families": out}, f, indent=1)
        os.replace(tmp, a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
