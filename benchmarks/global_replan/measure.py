"""Global replanning on a real warehouse map: adaptive without and with it, and se2_replan.

Scenes: benchmarks/global_replan/depot_pallets.yaml (nav2's depot map, 5 cm cells, start and goal
5-11 m apart, one or two unmapped boxes on the way). A scene counts when the SE(2) feasibility
oracle (`feasibility_witness`, its default budget of 50 000 iterations) certifies a carry on the
TRUE map; the others are reported as infeasible or undecided. Each counted scene is run three
ways, side by side in one process:

  adaptive_local  adaptive with replanning.enabled = false (the local correction only)
  adaptive        adaptive with global replanning (the default)
  se2_replan      OMPL SE(2) replanning on the sensed occupancy, no correction

Prints a table (reached / blocked / failed counts with Wilson 95 % intervals, median time to
goal, path length, compute per replan) and writes every run to --out (JSON).

    nice .venv/bin/python benchmarks/global_replan/measure.py --n 30 --seed 41 \
        --out benchmarks/global_replan/result.json
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

import hyperspring as hs
from hyperspring.evaluation.families import load_family
from hyperspring.evaluation.stats import wilson

HERE = Path(__file__).resolve().parent
ARMS = ("adaptive_local", "adaptive", "se2_replan")
EXTRA_ARMS = ("adaptive_k5",)   # adaptive with replanning.after_uncertified = 5 (the trigger's sensitivity)


def scene_for(sc, arm):
    scene = sc.scene("se2_replan" if arm == "se2_replan" else "adaptive")
    if arm == "adaptive_local":
        scene.replanning.enabled = False
    if arm == "adaptive_k5":
        scene.replanning.after_uncertified = 5
    return scene


def run(scene):
    t0 = time.perf_counter()
    r = hs.sim.simulate(scene)
    walls = [rec.wall_time for rec in r.replans_log]
    return {"outcome": r.outcome, "reason": r.outcome_reason, "reached": bool(r.reached_goal),
            "collided": bool(r.collided), "dropped": bool(r.dropped), "time": float(r.time),
            "path_length": float(r.path_length), "replans": int(r.replans),
            "uncertified_replans": int(r.uncertified_replans), "global_replans": int(r.global_replans),
            "replan_wall_median": float(np.median(walls)) if walls else float("nan"),
            "replan_wall_p99": float(np.quantile(walls, 0.99)) if walls else float("nan"),
            "global_replan_wall_time": float(r.global_replan_wall_time), "wall_time": time.perf_counter() - t0}


def table(rows, n, arms=ARMS):
    out = [f"{'arm':<15}{'reached':>9}{'95 % CI':>15}{'blocked':>9}{'failed':>8}{'collided':>9}"
           f"{'t goal [s]':>11}{'path [m]':>9}{'ms/replan':>10}{'p99 ms':>8}{'glob.':>6}"]
    for arm in arms:
        rs = [r[arm] for r in rows]
        k = sum(r["outcome"] == "reached" for r in rs)
        lo, hi = wilson(k, n)
        done = [r for r in rs if r["outcome"] == "reached"]
        walls = [r["replan_wall_median"] for r in rs if r["replans"]]
        p99 = [r["replan_wall_p99"] for r in rs if r["replans"]]
        med = lambda xs: statistics.median(xs) if xs else float("nan")  # noqa: E731
        out.append(f"{arm:<15}{k:>5}/{n:<3}{f'{100 * lo:.0f}-{100 * hi:.0f} %':>15}"
                   f"{sum(r['outcome'] == 'blocked' for r in rs):>9}{sum(r['outcome'] == 'failed' for r in rs):>8}"
                   f"{sum(r['collided'] for r in rs):>9}{med([r['time'] for r in done]):>11.1f}"
                   f"{med([r['path_length'] for r in done]):>9.2f}{1000 * med(walls):>10.1f}{1000 * med(p99):>8.0f}"
                   f"{sum(r['global_replans'] for r in rs):>6}")
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=30, help="scenes to draw (feasible ones are run)")
    ap.add_argument("--seed", type=int, default=41, help="family seed (a development seed)")
    ap.add_argument("--out", type=Path, default=None, help="JSON file for every run")
    ap.add_argument("--arms", default=",".join(ARMS), help=f"comma-separated from {', '.join(ARMS + EXTRA_ARMS)}")
    args = ap.parse_args(argv)
    args.arms = tuple(a for a in args.arms.split(",") if a)
    if not args.arms or set(args.arms) - set(ARMS + EXTRA_ARMS):
        ap.error(f"--arms: expected names from {', '.join(ARMS + EXTRA_ARMS)}, got {','.join(args.arms)!r}")
    fam = load_family(HERE / "depot_pallets.yaml")
    rows, skipped, text = [], {}, ""
    for i in range(args.n):
        sc = fam.scene(i, args.seed).scenario()
        w = hs.sim.feasibility_witness(sc.scene("adaptive"))
        if not w.found:
            skipped[w.status] = skipped.get(w.status, 0) + 1
            continue
        row = {"scene": i, **{arm: run(scene_for(sc, arm)) for arm in args.arms}}
        rows.append(row)
        print(f"scene {i:>3}: " + "  ".join(f"{a} {row[a]['outcome']:<8}{row[a]['time']:5.1f} s" for a in args.arms),
              file=sys.stderr, flush=True)
        text = save(args, rows, skipped, i + 1)   # after every scene: an interrupted run keeps what it measured
    print(text)


def save(args, rows, skipped, drawn):
    n = len(rows)
    text = (f"depot_pallets, seed {args.seed}: {drawn} scenes drawn, {n} certified feasible by the SE(2) oracle"
            f" (not run: {skipped or 'none'})\n" + table(rows, n, args.arms))
    if args.out:
        tmp = args.out.with_suffix(".tmp")
        tmp.write_text(json.dumps({"seed": args.seed, "drawn": drawn, "feasible": n, "not_run": skipped,
                                   "table": text, "runs": rows}, indent=1))
        tmp.replace(args.out)
    return text


if __name__ == "__main__":
    main()
