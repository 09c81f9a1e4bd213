"""How many scenes of a family the SE(2) feasibility oracle leaves undecided (development seeds only).

    .venv/bin/python scripts/oracle_undecided.py scenarios/families/building.yaml --n 40 --seed 101 [--json FILE]

Classifies scenes 0..N-1 of the family (seed SEED, which must not be the family's test seed) with
the oracle's default budget, one line per scene (verdict, how, RRT iterations, grid cells, wall
time), then the counts and the undecided fraction with its Wilson 95 % interval.
"""
from __future__ import annotations

import argparse
import collections
import json
import sys
import time
from pathlib import Path

from hyperspring.evaluation import load_family
from hyperspring.evaluation.oracle import classify
from hyperspring.evaluation.seeds import check_seed_role
from hyperspring.evaluation.stats import wilson
from hyperspring.safe_io import atomic_write_text


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("family")
    ap.add_argument("--n", type=int, default=40)
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--json", default=None, help="also write the counts here")
    a = ap.parse_args()
    fam = load_family(a.family)
    check_seed_role(fam.name, a.seed, "dev")
    counts: collections.Counter = collections.Counter()
    t0 = time.perf_counter()
    for i in range(a.n):
        try:
            scene = fam.scene(i, a.seed).scenario().scene()
        except ValueError as e:
            counts["scene_error"] += 1
            print(f"{i} scene_error {e}", flush=True)
            continue
        v = classify(scene)
        counts[v.verdict] += 1
        print(f"{i} {v.verdict} {v.how or '-'} rrt {v.rrt_iterations} grid {v.grid_states} {v.wall_time:.2f} s", flush=True)
    classified = a.n - counts["scene_error"]
    lo, hi = wilson(counts["undecided"], classified)
    out = {"family": fam.name, "seed": a.seed, "n": a.n, **{k: counts[k] for k in ("feasible", "infeasible", "undecided",
                                                                                     "scene_error")},
           "undecided_fraction": counts["undecided"] / classified if classified else None, "undecided_ci95": [lo, hi],
           "wall_seconds": round(time.perf_counter() - t0, 1)}
    print(json.dumps(out))
    if a.json:
        atomic_write_text(Path(a.json), json.dumps(out, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
