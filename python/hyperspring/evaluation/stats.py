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


def summarize(df) -> Dict[str, Any]:
    """Per method: success over all scenes and over feasible ones (Wilson 95 %), failure kinds, clearances."""
    out: Dict[str, Any] = {"methods": {}}
    if not len(df):
        return out
    scenes = df.drop_duplicates("scene")
    out["scenes"] = int(len(scenes))
    out["feasible_scenes"] = int(scenes["feasible"].fillna(False).astype(bool).sum()) if "feasible" in df else 0
    for m, g in df.groupby("method", sort=True):
        feas = g[g["feasible"].fillna(False).astype(bool)] if "feasible" in g else g.iloc[:0]
        out["methods"][m] = {
            "all": rate(g["success"]), "feasible": rate(feas["success"]),
            "failures": {str(k): int(v) for k, v in g["failure"].value_counts().sort_index().items() if k},
            "min_clearance_median": float(g["min_clearance"].median()) if "min_clearance" in g else None,
            "wall_time_mean": float(g["wall_time"].mean()),
        }
    return out
