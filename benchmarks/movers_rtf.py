"""Closed-loop real-time factor with movers (docs/movers.md; requirement: ">= 100x real time with
10 movers"): scenarios/doorway.yaml as shipped and with 10 people added beyond the wall
(social_force, waypoints and constant_velocity walkers), each simulated REPS times per method,
side by side in one run. Prints the median real-time factor (simulated / wall seconds) and its
spread.

    .venv/bin/python benchmarks/movers_rtf.py [--methods adaptive,none] [--reps 3] [--movers 10]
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
MODELS = ("social_force", "waypoints", "constant_velocity")


def people(count: int):
    """`count` people in the doorway scene's far room (x in [4, 7] m, y in [-0.5, 4.5] m), walking to and fro."""
    out = []
    for k in range(count):
        m = hs.sim.MoverSpec()
        m.kind = hs.sim.MoverKind.person
        m.model = MODELS[k % len(MODELS)]
        y = -0.4 + 4.8 * (k + 0.5) / max(count, 1)
        m.start = [4.2 + 0.25 * (k % 3), y]
        m.waypoints = [[6.8, y], [4.2, 4.4 - y + 0.0]]
        m.heading = 0.3 * k
        m.speed = 0.8 + 0.05 * k
        out.append(m)
    return out


def run_once(method: str, count: int):
    scene = load_scenario(ROOT / "scenarios" / "doorway.yaml").with_overrides(method=method).scene()
    scene.movers = people(count)
    sim = hs.Simulator(scene)
    t0 = time.perf_counter()
    r = sim.run()
    return r, time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--methods", default="adaptive,none")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--movers", type=int, default=10)
    a = ap.parse_args()
    print("| method | movers | reached goal | mover hits | walk-ins | protective stops | real-time factor, median (min–max) |")
    print("|---|---:|---|---:|---:|---:|---:|")
    for method in a.methods.split(","):
        for count in (0, a.movers):
            factors, r = [], None
            for _ in range(a.reps):
                r, wall = run_once(method, count)
                factors.append(r.time / wall)
            print(f"| {method} | {count} | {r.reached_goal} | {r.mover_hits} | {r.mover_walk_ins} | "
                  f"{r.protective_stops} | {statistics.median(factors):.0f}× ({min(factors):.0f}–{max(factors):.0f}) |",
                  flush=True)
    print(f"load average {os.getloadavg()[0]:.1f} (2 cores shared)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
