"""Success rates with Wilson score intervals, overall, over feasible scenes and by parameter bins."""
from __future__ import annotations

import math
from typing import Any, Dict, List, Tuple

import numpy as np
from .._optional import optional_module

Z95 = 1.959963984540054


def wilson(k: int, n: int, z: float = Z95) -> Tuple[float, float]:
    """The Wilson score interval for k successes in n trials (95 % by default); (nan, nan) for n = 0."""
    if n <= 0:
        return float("nan"), float("nan")
    p = k / n
    den = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return max(0.0, min(p, centre - half)), min(1.0, max(p, centre + half))


def rate(success) -> Dict[str, Any]:
    s = np.asarray(success, dtype=bool)
    k, n = int(s.sum()), int(s.size)
    lo, hi = wilson(k, n)
    return {"n": n, "successes": k, "rate": k / n if n else float("nan"), "ci95": [lo, hi]}


def param_columns(df) -> List[str]:
    return [c for c in df.columns if c.startswith("param_") and df[c].nunique(dropna=True) > 1]


def bins(series, count: int = 4) -> Tuple[List[str], Any]:
    """Labels and a per-row bin label: equal-width numeric bins, or the values themselves when few."""
    pd = optional_module("pandas")

    vals = series.dropna().unique()
    numeric = pd.api.types.is_numeric_dtype(series) and not pd.api.types.is_bool_dtype(series)
    if not numeric or len(vals) <= count + 2:
        labels = [str(v) for v in sorted(vals, key=lambda v: (str(type(v)), v))]
        return labels, series.map(str)
    lo, hi = float(series.min()), float(series.max())
    edges = np.linspace(lo, hi, count + 1)
    idx = np.clip(np.searchsorted(edges, series.to_numpy(dtype=float), side="right") - 1, 0, count - 1)
    labels = [f"[{edges[i]:.3g}, {edges[i + 1]:.3g}{']' if i == count - 1 else ')'}" for i in range(count)]
    pd = optional_module("pandas")

    return labels, pd.Series([labels[i] for i in idx], index=series.index)


def feasible_mask(g):
    return g["feasible"].astype("boolean").fillna(False).astype(bool) if "feasible" in g else g["scene"] < 0


def oracle_counts(df) -> Dict[str, int]:
    """Scenes per verdict of the feasibility oracle (feasible, infeasible, undecided, not run)."""
    scenes = df.drop_duplicates("scene")
    if "oracle" not in scenes:
        return {"feasible": int(feasible_mask(scenes).sum()), "infeasible": 0, "undecided": 0,
                "not_run": int(len(scenes) - feasible_mask(scenes).sum())}
    v = scenes["oracle"].fillna("not_run").astype(str)
    return {k: int((v == k).sum()) for k in ("feasible", "infeasible", "undecided", "not_run")}


def outcome_counts(g) -> Dict[str, Any]:
    """Runs that reached the goal, were blocked (no certified way in what was sensed) or failed; scene
    errors apart; collisions caused by the object or a robot (closed loop: the run's own flags). Results
    written before these columns existed: outcome from success and failure, collisions from the failure
    kind, the object/robot split None."""
    if "outcome" in g:
        out = g["outcome"].fillna("").astype(str)
    else:
        out = g["success"].astype(bool).map({True: "reached", False: "failed"}).where(g["failure"] != "blocked", "blocked")
    err = g["failure"].isin(["scene_error", "error"])
    res: Dict[str, Any] = {"reached": int(((out == "reached") & ~err).sum()),
                           "blocked": int(((out == "blocked") & ~err).sum()),
                           "failed": int((~out.isin(["reached", "blocked"]) & ~err).sum()), "errors": int(err.sum())}
    if "object_collided" in g and "robot_collided" in g:
        obj = g["object_collided"].astype("boolean").fillna(False).astype(bool)
        rob = g["robot_collided"].astype("boolean").fillna(False).astype(bool)
        res.update(collisions=int((obj | rob).sum()), object_collisions=int(obj.sum()), robot_collisions=int(rob.sum()))
    else:
        res.update(collisions=int((g["failure"] == "collision").sum()), object_collisions=None, robot_collisions=None)
    return res


def summarize(df) -> Dict[str, Any]:
    """Per method: success over all scenes and over the oracle's feasible ones (Wilson 95 %), outcome
    and failure counts, clearances; the oracle's verdict counts and its undecided fraction."""
    out: Dict[str, Any] = {"methods": {}}
    if not len(df):
        return out
    scenes = df.drop_duplicates("scene")
    counts = oracle_counts(df)
    out["scenes"] = int(len(scenes))
    out["feasible_scenes"] = counts["feasible"]
    out["infeasible_scenes"] = counts["infeasible"]
    out["undecided_scenes"] = counts["undecided"]
    out["oracle"] = dict(counts, undecided_fraction=counts["undecided"] / len(scenes), undecided_ci95=list(
        wilson(counts["undecided"], int(len(scenes)))))
    for m, g in df.groupby("method", sort=True):
        feas = g[feasible_mask(g)]
        out["methods"][m] = {
            "all": rate(g["success"]), "feasible": rate(feas["success"]), "outcomes": outcome_counts(g),
            "outcomes_feasible": outcome_counts(feas),
            "failures": {str(k): int(v) for k, v in g["failure"].value_counts().sort_index().items() if k},
            "min_clearance_median": float(g["min_clearance"].median()) if "min_clearance" in g else None,
            "wall_time_mean": float(g["wall_time"].mean()),
        }
    return out
