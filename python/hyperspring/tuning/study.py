"""``tune``: an Optuna study of one method's coefficients on a family's training split, on Dask.

The client process owns the study (``ask`` / ``tell`` on its storage, SQLite by default);
the Dask workers run the scenes. A trial's scenes are the training split's, always the
same ones in the same order, so trials are comparable. Each trial runs in two stages:
the first ``prune_fraction`` of the training scenes, then (unless pruned) the rest.
Objectives: success rate (maximise), mean path length [m] of the scenes (minimise).
Optuna's pruners are single-objective, so the rule is our own (docs/tuning.md): after
stage 1 a trial is pruned when the upper end of its Wilson 95 % interval is below the
best full-training success rate of the completed trials.
"""
from __future__ import annotations

import copy
import math
import os
import socket
import sys
import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Literal, Tuple

from .. import _core
from ..evaluation.families import Family, FamilyError, family_with_profile, load_family
from ..evaluation.stats import wilson
from .spaces import SearchSpace, space

TEST_OFFSET = 1_000_000     # test scene j is family scene TEST_OFFSET + j; training scene j is scene j
DIRECTIONS: Tuple[Literal["maximize", "minimize"], ...] = ("maximize", "minimize")   # success rate, mean path length [m]
# The `method:` coefficient sections a profile may give (the C++ method table's, in first-use order).
COEFF_SECTIONS = tuple(dict.fromkeys(s for m in _core.registered("method") for s in m["sections"]))


def splits(n_train: int, n_test: int) -> Dict[str, range]:
    """The scene indices of the two splits (disjoint for n_train ≤ TEST_OFFSET)."""
    if n_train < 1 or n_test < 1:
        raise ValueError(f"--n-train and --n-test: expected positive numbers of scenes, got {n_train}, {n_test}")
    if n_train > TEST_OFFSET:
        raise ValueError(f"--n-train: at most {TEST_OFFSET} (the test split starts at scene {TEST_OFFSET}), got {n_train}")
    return {"train": range(0, n_train), "test": range(TEST_OFFSET, TEST_OFFSET + n_test)}


def family_with_method(raw: Dict[str, Any], section: Dict[str, Dict[str, Any]], method: str) -> Dict[str, Any]:
    """The family document with its ``scenario.method`` coefficients replaced by ``section`` (default ``method``).

    The keys ``section`` sets are removed from the family's own section first, then merged in;
    the family's other settings (e.g. a quick optimizer setting it does not tune) stay."""
    out = copy.deepcopy(raw)
    scen = out.setdefault("scenario", {}) or {}
    out["scenario"] = scen
    m = scen.get("method")
    m = {"default": m} if isinstance(m, str) else dict(m or {})
    for sec, vals in section.items():
        own = dict(m.get(sec) or {})
        own.update(vals)
        m[sec] = own
    m["default"] = method
    scen["method"] = m
    return out


def _chunks(indices: Sequence[int], size: int) -> List[List[int]]:
    idx = list(indices)
    return [idx[i:i + size] for i in range(0, len(idx), size)]


def _tally(rows: List[Dict[str, Any]]) -> Dict[str, Any]:
    ok = [bool(r["success"]) for r in rows]
    lengths = [float(r.get("path_length", math.nan)) for r in rows]
    finite = [x for x in lengths if math.isfinite(x)]
    k, n = sum(ok), len(ok)
    lo, hi = wilson(k, n)
    return {"n": n, "successes": k, "rate": k / n if n else math.nan, "ci95": [lo, hi],
            "path_length_mean": sum(finite) / len(finite) if finite else math.nan,
            "failures": {f: sum(1 for r in rows if r.get("failure") == f) for f in sorted({r.get("failure", "") for r in rows}) if f},
            "wall_time": sum(float(r.get("wall_time", 0.0)) for r in rows)}
