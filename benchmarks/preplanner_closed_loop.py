"""Closed-loop success with the A* versus the SE(2) preplanned path (docs/planner.md).

Reads two `hyperspring evaluate` result folders per family, the same scenes (family seed and
indices) preplanned by A* and by SE(2), keeps scenes 0..N-1 and the methods both have, and
writes per family, preplanner and method the success over all and over feasible scenes with
Wilson 95 % intervals, plus the paired count (scenes only one preplanner's run succeeded on).
Usage:
  .venv/bin/python benchmarks/preplanner_closed_loop.py --n 100 \
      map=out/preplanner/map-closed_loop,out/preplanner/map_se2-closed_loop \
      barn=docs/evaluation/barn-closed_loop,out/preplanner/barn_se2-closed_loop
Writes benchmarks/results/preplanner_closed_loop[TAG].{json,md}.
"""
import argparse
import json
from pathlib import Path

import pandas as pd

from hyperspring.evaluation.stats import rate

ROOT = Path(__file__).resolve().parents[1]


def cell(r):
    return f"{100 * r['rate']:.1f} % [{100 * r['ci95'][0]:.1f}, {100 * r['ci95'][1]:.1f}] ({r['successes']}/{r['n']})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, required=True)
    ap.add_argument("pairs", nargs="+", help="family=ASTAR_DIR,SE2_DIR")
    ap.add_argument("--tag", default="", help="suffix of the output files")
    a = ap.parse_args()
    lines = ["| family | method | preplanner | success, all scenes | success, feasible scenes | "
             "path by (se2/astar/line) | only this one succeeded |", "|---|---|---|---|---|---|---:|"]
    out = {"n": a.n, "families": {}}
    for spec in a.pairs:
        fam, dirs = spec.split("=", 1)
        frames = {}
        for name, d in zip(("astar", "se2"), dirs.split(",")):
            df = pd.read_parquet(Path(d) / "results.parquet")
            frames[name] = df[df["scene"] < a.n]
        methods = sorted(set(frames["astar"]["method"]) & set(frames["se2"]["method"]))
        out["families"][fam] = {"dirs": dirs.split(","), "methods": {}}
        for m in methods:
            g = {k: f[f["method"] == m].set_index("scene").sort_index() for k, f in frames.items()}
            assert list(g["astar"].index) == list(g["se2"].index) == list(range(a.n)), (fam, m)
            assert (g["astar"]["feasible"].fillna(False) == g["se2"]["feasible"].fillna(False)).all(), "not the same scenes"
            res = {}
            for k in ("astar", "se2"):
                other = "se2" if k == "astar" else "astar"
                x = g[k]
                feas = x["feasible"].fillna(False).astype(bool)
                by = x.get("param_preplanned_by", pd.Series(["astar"] * len(x), index=x.index)).value_counts()
                only = int((x["success"] & ~g[other]["success"]).sum())
                res[k] = {"all": rate(x["success"]), "feasible": rate(x["success"][feas]), "only_this": only,
                          "preplanned_by": {str(i): int(v) for i, v in by.items()}}
                lines.append(f"| {fam} | {m} | {k} | {cell(res[k]['all'])} | {cell(res[k]['feasible'])} | "
                             f"{by.get('se2', 0)}/{by.get('astar', 0)}/{by.get('waypoints', 0)} | {only} |")
            out["families"][fam]["methods"][m] = res
    res_dir = ROOT / "benchmarks" / "results"
    (res_dir / f"preplanner_closed_loop{a.tag}.json").write_text(json.dumps(out, indent=1, default=float))
    (res_dir / f"preplanner_closed_loop{a.tag}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
