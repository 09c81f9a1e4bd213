#!/usr/bin/env python3
"""The adaptive correction's table from held-out evaluations (scripts/evaluate_adaptive.sh): per family and mode,
`adaptive` over all and over feasible scenes, `none` and `hyperelliptic` over feasible scenes
(Wilson 95 % intervals), by BARN scale, the preplanned paths that were already free and that
`adaptive` turned into a collision, and the median path-length ratio adaptive / hyperelliptic where both succeed.

    .venv/bin/python scripts/adaptive_results.py [--runs out/eval12] [--copy docs/evaluation/adaptive]
"""
from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import pandas as pd

from hyperspring.evaluation.stats import wilson


def rate(ok: pd.Series) -> str:
    k, n = int(ok.sum()), int(len(ok))
    if n == 0:
        return "–"
    lo, hi = wilson(k, n)
    return f"{100.0 * k / n:.1f} % [{100.0 * lo:.1f}, {100.0 * hi:.1f}] ({k}/{n})"


def row(name: str, df: pd.DataFrame) -> str:
    by = {m: g.set_index("scene") for m, g in df.groupby("method")}
    a = by["adaptive"]
    feas = a[a["feasible"].fillna(False).astype(bool)]
    cells = [name, rate(a["success"]), rate(feas["success"])]
    for m in ("none", "hyperelliptic"):
        cells.append(rate(by[m].loc[feas.index, "success"]) if m in by else "–")
    free = a[a["preplanned_clearance"] > 0]
    cells.append(f"{int((free['failure'] == 'collision').sum())} of {len(free)}")
    if "hyperelliptic" in by:
        h = by["hyperelliptic"]
        both = a.index[a["success"] & h.loc[a.index, "success"]]
        ratio = (a.loc[both, "path_length"] / h.loc[both, "path_length"]).median() if len(both) else float("nan")
        cells.append(f"{ratio:.3f} (n = {len(both)})" if len(both) else "–")
    else:
        cells.append("–")
    if "param_scale" in a.columns:
        cells[2] += "; " + ", ".join(f"scale {s:g}: {rate(g['success'])}"
                                     for s, g in sorted(feas.groupby("param_scale"), key=lambda t: -t[0]))
    return "| " + " | ".join(cells) + " |"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", default="out/eval12")
    ap.add_argument("--copy", default=None, help="copy each run's results, summary and report here")
    args = ap.parse_args()
    print("| family, mode (seed, n) | adaptive, all | adaptive, feasible | none, feasible | hyperelliptic, feasible"
          " | free preplanned paths adaptive broke | median length adaptive / hyperelliptic (both succeed) |")
    print("|---|---|---|---|---|---|---:|")
    for d in sorted(Path(args.runs).glob("*-*")):
        if not (d / "results.parquet").is_file():
            continue
        run = json.loads((d / "run.json").read_text())
        df = pd.read_parquet(d / "results.parquet")
        n = df["scene"].nunique()
        print(row(f"{run['family']}, {run['mode'].replace('_', ' ')} ({run['seed']}, {n})", df))
        if args.copy:
            dst = Path(args.copy) / d.name
            dst.mkdir(parents=True, exist_ok=True)
            for f in ("results.parquet", "summary.json", "run.json", "report.md"):
                if (d / f).is_file():
                    shutil.copy2(d / f, dst / f)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
