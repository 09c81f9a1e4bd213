"""A* versus SE(2) preplanned paths on the scenes of the map and BARN families.

For scenes 0..N-1 of scenarios/families/{map,barn}.yaml (family seeds 5 and 6, as in
scripts/evaluate_all.sh), once with the family parameter ``planner: astar`` and once with
``planner: se2`` (the generators' settings, python/hyperspring/evaluation/maps_kinds.py):
  - the wall time of the family's first-choice planner on the scene's prior map (one call;
    an SE(2) search that finds nothing counts with the time it spent), median and p90;
  - which planner the scene ended up with (SE(2) falls back to A*, then to the straight line);
  - scenes the generator cannot build (no free start/goal pose) are left out;
  - whether the preplanned path is collision-free on the prior map and on the true map:
    certify_path of the object's rectangle, motion between poses included (the families keep
    the robot discs inside the rectangle, so it covers them).
Writes benchmarks/results/preplanner_families.json and prints the markdown table of docs/planner.md.
Usage: .venv/bin/python benchmarks/preplanner_families.py [--n 200] [--families map,barn] [--tag _barn]
"""
import argparse
import json
import time
from pathlib import Path

import numpy as np

import hyperspring as hs
from hyperspring.evaluation import parse_family
from hyperspring.scenario import ScenarioError, exact_obstacles, parse_scenario

from hyperspring.yaml_limits import load_file

ROOT = Path(__file__).resolve().parents[1]
FAMILIES = {"map": 5, "barn": 6}


def family(name, planner):
    path = ROOT / "scenarios" / "families" / f"{name}.yaml"
    raw = load_file(path, "family file")  # the project's strict, bounded YAML reader
    raw.setdefault("parameters", {})["planner"] = planner
    return parse_family(raw, source=path.name, base_dir=path.parent)


def scene_row(fam, i, seed):
    try:
        gs = fam.scene(i, seed)
    except ScenarioError:      # no free start/goal pose (the evaluation's scene_error): not a planning case
        return None
    t0 = time.perf_counter()
    try:     # the first-choice planner alone, once, on a fresh scenario (parsing not timed)
        first = parse_scenario(gs.raw, source=gs.source, base_dir=gs.base_dir)
        t0 = time.perf_counter()
        first.waypoints()
        solved = True
    except ScenarioError:
        solved = False
    plan_ms = 1e3 * (time.perf_counter() - t0)
    sc = gs.scenario()     # with the fallbacks, as the evaluation harness builds it
    poses = np.ascontiguousarray(sc.preplanned().object_poses)
    L, H = sc.object["length"], sc.object["width"]
    prior = hs.certify_path(poses, L, H, exact_obstacles(sc.prior_map, sc.workspace))
    truth = hs.certify_path(poses, L, H, exact_obstacles(sc.obstacles, sc.workspace))
    return {"scene": i, "map": gs.params.get("map", "barn"), "plan_ms": plan_ms, "solved": solved,
            "preplanned_by": gs.params["preplanned_by"], "prior_free": bool(prior.collision_free),
            "prior_clearance": float(prior.min_clearance), "true_free": bool(truth.collision_free),
            "true_clearance": float(truth.min_clearance)}


def summarize(rows):
    t = np.array([r["plan_ms"] for r in rows])
    ts = np.array([r["plan_ms"] for r in rows if r["solved"]] or [np.nan])
    return {"n": len(rows), "solved": sum(r["solved"] for r in rows),
            "median_ms": float(np.median(t)), "p90_ms": float(np.percentile(t, 90)),
            "median_ms_solved": float(np.median(ts)), "p90_ms_solved": float(np.percentile(ts, 90)),
            "prior_free": sum(r["prior_free"] for r in rows), "true_free": sum(r["true_free"] for r in rows),
            "by": {k: sum(r["preplanned_by"] == k for r in rows) for k in ("se2", "astar", "waypoints")}}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--families", default="map,barn", help="comma-separated from map, barn")
    ap.add_argument("--tag", default="", help="suffix of the output files")
    a = ap.parse_args()
    out = {"n": a.n, "families": {}}
    lines = ["| family | map | preplanner | scenes | first choice solved | planning median / p90 [ms] | "
             "solved only: median / p90 [ms] | path used (se2/astar/line) | collision-free on prior | "
             "collision-free on truth |", "|---|---|---|---:|---:|---:|---:|---|---:|---:|"]
    for name, seed in ((f, FAMILIES[f]) for f in a.families.split(",")):
        for planner in ("astar", "se2"):
            fam = family(name, planner)
            rows = [r for r in (scene_row(fam, i, seed) for i in range(a.n)) if r is not None]
            out["families"][f"{name}-{planner}"] = {"rows": rows}
            groups = sorted({r["map"] for r in rows}) if name == "map" else ["barn"]
            for g in (groups + ["all"] if len(groups) > 1 else groups):
                sub = [r for r in rows if g in ("all", r["map"])]
                s = summarize(sub)
                out["families"][f"{name}-{planner}"][g] = s
                lines.append(f"| {name} | {g} | {planner} | {s['n']} | {s['solved']} | {s['median_ms']:.1f} / "
                             f"{s['p90_ms']:.1f} | {s['median_ms_solved']:.1f} / {s['p90_ms_solved']:.1f} | "
                             f"{s['by']['se2']}/{s['by']['astar']}/{s['by']['waypoints']} | {s['prior_free']} | "
                             f"{s['true_free']} |")
            print(lines[-1], flush=True)
    res = ROOT / "benchmarks" / "results"
    (res / f"preplanner_families{a.tag}.json").write_text(json.dumps(out, indent=1))
    (res / f"preplanner_families{a.tag}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
