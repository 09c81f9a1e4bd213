#!/usr/bin/env python3
"""Add methods from an earlier evaluation run to a new one of the same family, seed and mode.

    .venv/bin/python scripts/merge_runs.py NEW_DIR OLD_DIR --methods none,hyperelliptic

When only one method's code changed (`adaptive`), re-running the unchanged methods
would reproduce their rows bit for bit (scenes depend on the family seed and index only, and the
fingerprints show the methods unchanged), so the new run evaluates the changed method alone and
this script takes the other methods' rows from the earlier run. It refuses runs whose family
file, seed or mode differ, or whose earlier run lacks one of NEW's scenes for a method, then
writes NEW/results.parquet, NEW/summary.json (with `merged_from`), NEW/run.json and the report.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

from hyperspring.evaluation.report import report
from hyperspring.evaluation.stats import summarize

SAME = ("family", "kind", "family_file_raw", "seed", "mode")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("new")
    ap.add_argument("old")
    ap.add_argument("--methods", required=True, help="comma-separated methods to take from OLD")
    a = ap.parse_args()
    new, old = Path(a.new), Path(a.old)
    run_new, run_old = (json.loads((d / "run.json").read_text()) for d in (new, old))
    for k in SAME:
        if run_new.get(k) != run_old.get(k):
            print(f"merge_runs: {k} differs between {new} and {old}", file=sys.stderr)
            return 2
    df_new, df_old = pd.read_parquet(new / "results.parquet"), pd.read_parquet(old / "results.parquet")
    take = [m for m in a.methods.split(",") if m]
    scenes = set(int(s) for s in df_new["scene"])
    parts = [df_new[~df_new["method"].isin(take)]]
    for m in take:
        rows = df_old[(df_old["method"] == m) & df_old["scene"].isin(scenes)]
        if set(int(s) for s in rows["scene"]) != scenes:
            print(f"merge_runs: {old} lacks some of {new}'s scenes for {m}", file=sys.stderr)
            return 2
        parts.append(rows)
    df = pd.concat(parts, ignore_index=True).sort_values(["scene", "method"]).reset_index(drop=True)
    df.to_parquet(new / "results.parquet", index=False)
    methods = [m for m in run_old["methods"] if m in take] + [m for m in run_new["methods"] if m not in take]
    run_new["methods"] = methods
    (new / "run.json").write_text(json.dumps(run_new, indent=2))
    summary = json.loads((new / "summary.json").read_text())
    summary.update(summarize(df))
    summary["merged_from"] = {m: str(old) for m in take}
    (new / "summary.json").write_text(json.dumps(summary, indent=2, default=float))
    report(new)
    print(f"merge_runs: {new}: {', '.join(methods)} over {len(scenes)} scenes ({', '.join(take)} from {old})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
