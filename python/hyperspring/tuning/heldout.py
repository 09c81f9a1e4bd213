"""Evaluation of coefficients on a split of a family (the held-out test split, other families).

Runs the scenes on Dask with the evaluation harness (feasibility witnesses included) and
writes a folder that ``hyperspring report`` reads: ``results.parquet``, ``run.json``,
``summary.json``. Coefficients come either as a ``method:`` section (the paper's, or a
trial's) or as a profile file, which then goes through the C++ loader (``method.profile``).
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Dict, Sequence

from ..evaluation.stats import rate, summarize
from ..safe_io import atomic_path, atomic_write_text
from .study import _chunks
from ..evaluation.harness import results_frame, json_default, run_chunk
from .._optional import optional_module


def run_split(client, raw: Dict[str, Any], source: str, base_dir: str, indices: Sequence[int], method: str,
              mode: str, seed: int, out, label: str, chunk: int = 25, witness: bool = False) -> Dict[str, Any]:
    """Scenes ``indices`` of the family document ``raw`` with ``method``; writes ``out`` and returns
    ``{"all": rate, "feasible": rate}`` (rates with Wilson 95 % intervals; "feasible" needs ``witness``)."""
    wait = optional_module("dask.distributed").wait


    futures = [client.submit(run_chunk, raw, source, base_dir, c, [method], mode, seed, witness, pure=False)
               for c in _chunks(indices, chunk)]
    wait(futures)
    rows = [r for f in futures for r in f.result()]
    for r in rows:
        r["coefficients"] = label
    df = results_frame(rows)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with atomic_path(out / "results.parquet") as tmp:
        df.to_parquet(tmp, index=False)
    run = {"family": raw["name"], "kind": raw["kind"], "family_file": source, "family_file_raw": raw,
           "family_dir": base_dir, "methods": [method], "seed": seed, "mode": mode, "coefficients": label,
           "scenes": [int(indices[0]), int(indices[-1]) + 1]}
    atomic_write_text(out / "run.json", json.dumps(run, indent=2, default=json_default))
    summary = summarize(df)
    summary["config"] = {k: v for k, v in run.items() if k != "family_file_raw"}
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=2, default=json_default))
    feas = df[df["feasible"].fillna(False).astype(bool)] if "feasible" in df else df.iloc[:0]
    return {"all": rate(df["success"]), "feasible": rate(feas["success"]),
            "path_length_mean": float(df["path_length"].mean()) if "path_length" in df else None}


def record(r: Dict[str, Any]) -> Dict[str, Any]:
    """A profile's success record from a rate: {n, successes, rate, ci95}."""
    return {"n": int(r["n"]), "successes": int(r["successes"]), "rate": float(r["rate"]),
            "ci95": [float(r["ci95"][0]), float(r["ci95"][1])]}
