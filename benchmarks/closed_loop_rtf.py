"""Closed-loop real-time factor of the shipped scenes (requirement: "the closed loop stays >= 100x
real time"): each scene simulated REPS times per method, side by side in one run; prints and
writes the median real-time factor (simulated / wall seconds), its spread (min-max) and the
outcome.

    .venv/bin/python benchmarks/closed_loop_rtf.py [--methods adaptive,hyperelliptic] [--reps 5]
        [--out benchmarks/results/closed_loop_rtf.md]
"""
from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

import hyperspring as hs
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENES = ("paper", "doorway", "depot", "corridor_turn", "slalom")


def run_once(name: str, method: str):
    sc = load_scenario(ROOT / "scenarios" / f"{name}.yaml").with_overrides(method=method)
    sim = hs.Simulator(sc.scene())
    t0 = time.perf_counter()
    result = sim.run()
    return result, time.perf_counter() - t0  # wall of the whole run, setup of the Simulator excluded


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--methods", default="adaptive,hyperelliptic")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "closed_loop_rtf.md"))
    a = ap.parse_args()
    rows = ["| scene | method | reached goal | collided | uncertified replans | real-time factor, median (min–max) |",
            "|---|---|---|---|---:|---:|"]
    for name in SCENES:
        for method in a.methods.split(","):
            factors, r = [], None
            for _ in range(a.reps):
                r, wall = run_once(name, method)
                factors.append(r.time / wall)
            rows.append(f"| {name} | {method} | {r.reached_goal} | {r.collided} | "
                        f"{r.uncertified_replans} | {statistics.median(factors):.0f}× "
                        f"({min(factors):.0f}–{max(factors):.0f}) |")
            print(rows[-1], flush=True)
    load = os.getloadavg()[0]
    text = ("# Closed-loop real-time factor (`python benchmarks/closed_loop_rtf.py`)\n\n"
            f"{a.reps} runs per scene and method, one after another in one process; load average "
            f"{load:.1f} at the end on {os.cpu_count()} cores.\n\n" + "\n".join(rows) + "\n")
    Path(a.out).write_text(text)
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
