"""The `doorway_misplaced` family with three localisers side by side on the same scenes:
`ekf`, `ekf` with the chi-square gate off, and `map_correction`. Success = the run reached
the goal, i.e. the *true* object pose ended within the goal tolerance (and nothing collided
or dropped); prints and writes the rates with Wilson 95 % intervals, the final true
offsets from the goal (median, max) and the final localisation error along the door's wall
(believed minus true object centre, projected on the wall: median and 90th percentile of
its magnitude), the direction in which a misplaced door biases a registration.

    .venv/bin/python benchmarks/doorway_misplaced.py [--n 40] [--seed 41] [--method adaptive]
        [--out benchmarks/results/doorway_misplaced.md]
"""
from __future__ import annotations

import argparse
import math
import os
import statistics
import time
from pathlib import Path

import numpy as np

import hyperspring as hs
from hyperspring.evaluation.families import load_family
from hyperspring.evaluation.stats import wilson

ROOT = Path(__file__).resolve().parents[1]
VARIANTS = {"ekf": ("ekf", True), "ekf, gating off": ("ekf", False), "map_correction": ("map_correction", None)}


def run(sc, method: str, model: str, gating) -> hs.SimulationResult:
    s = sc.scene(method)
    loc = s.localization
    loc.model = model
    if gating is not None:
        loc.ekf_gating = gating
    s.localization = loc
    return hs.Simulator(s).run()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=40)
    ap.add_argument("--seed", type=int, default=None, help="family seed (default: the file's, a development seed)")
    ap.add_argument("--method", default="adaptive")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "doorway_misplaced.md"))
    a = ap.parse_args()
    fam = load_family(ROOT / "scenarios" / "families" / "doorway_misplaced.yaml")
    seed = fam.seed if a.seed is None else a.seed
    stats = {v: {"ok": 0, "err": [], "loc": [], "along": [], "fail": {}, "wall": []} for v in VARIANTS}
    for i in range(a.n):
        gs = fam.scene(i, seed)
        sc = gs.scenario()
        along_wall = np.array([math.cos(gs.params["wall_angle"]), math.sin(gs.params["wall_angle"])])
        for name, (model, gating) in VARIANTS.items():
            t0 = time.perf_counter()
            r = run(sc, a.method, model, gating)
            st = stats[name]
            st["wall"].append(time.perf_counter() - t0)
            ok = bool(r.reached_goal) and not r.collided and not r.dropped
            st["ok"] += ok
            if not ok:
                why = "collision" if r.collided else "dropped" if r.dropped else "timeout" if r.timed_out else "off goal"
                st["fail"][why] = st["fail"].get(why, 0) + 1
            st["err"].append(float(r.goal_position_error))
            st["loc"].append(float(r.final_localization_error))
            e = np.asarray(r.object_believed)[-1, :2] - np.asarray(r.object_true)[-1, :2]
            st["along"].append(abs(float(e @ along_wall)))
        print(f"scene {i}: " + ", ".join(f"{v} {stats[v]['err'][-1]:.3f} m" for v in VARIANTS), flush=True)
    rows = [f"doorway_misplaced, n = {a.n} scenes (family seed {seed}, development), method {a.method}; "
            "success = true object pose within the goal tolerance, no collision or drop.", "",
            "| localiser | success | Wilson 95 % | true offset from goal, median / max [m] | "
            "final localisation error, median / max [m] | along the wall, median / p90 [m] | failures | "
            "wall per run, median [s] |",
            "|---|---:|---|---|---|---|---|---:|"]
    for name, st in stats.items():
        lo, hi = wilson(st["ok"], a.n)
        fails = ", ".join(f"{k} {v}" for k, v in sorted(st["fail"].items())) or "-"
        rows.append(f"| {name} | {st['ok']}/{a.n} ({100 * st['ok'] / a.n:.1f} %) | {100 * lo:.1f}-{100 * hi:.1f} % | "
                    f"{statistics.median(st['err']):.3f} / {max(st['err']):.3f} | "
                    f"{statistics.median(st['loc']):.3f} / {max(st['loc']):.3f} | "
                    f"{statistics.median(st['along']):.3f} / {float(np.percentile(st['along'], 90)):.3f} | {fails} | "
                    f"{statistics.median(st['wall']):.2f} |")
    text = "\n".join(rows) + "\n"
    print(text)
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(text + f"\n`{' '.join(['benchmarks/doorway_misplaced.py', '--n', str(a.n), '--seed', str(seed), '--method', a.method])}`\n")
    os.replace(tmp, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
