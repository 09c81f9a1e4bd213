"""What a path correction costs, per family and method, and the closed loop's real-time factor
with that cost charged (controller.latency: modelled) side by side with latency none.

Every scene runs under the evaluation's realistic sensing (hyperspring/evaluation/sensing.py) on
a development seed (the family's seed + 1000, never a test seed): once with latency modelled and
once with latency none, one after the other in one process. Each replan's wall time and the
counts the cost model uses (sweeps x poses x points, attempts, SE(2) planner iterations) are
collected; the model's coefficients are fitted per method by least absolute deviations (the
median: wall-time spikes of a loaded machine do not pull it up) with non-negative coefficients (a
negative one is dropped and the rest refitted), the global replan's pooled over the methods. Writes the fit, per family and method the median and p99 of the measured and the
modelled cost per correction and the median real-time factors, to benchmarks/results/correction_cost.json
and a Markdown table beside it.

    .venv/bin/python benchmarks/correction_cost.py [--families doorway,clutter_aisle,slalom,corridor_turn,barn,map]
        [--methods hyperelliptic,baseline,adaptive,se2_replan] [--scenes 4] [--out benchmarks/results/correction_cost.json]
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path
from typing import Dict, List

import numpy as np

import hyperspring as hs
from hyperspring import _core
from hyperspring.evaluation.families import load_family
from hyperspring.evaluation.sensing import apply_latency_coefficients, apply_sensing
from hyperspring.safe_io import atomic_write_text

ROOT = Path(__file__).resolve().parents[1]
DEV_SEED_OFFSET = 1000


def _median_fit(X: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Least absolute deviations (iteratively reweighted least squares): the conditional median, so the
    wall-time spikes of a loaded machine (preemption) do not pull the model up."""
    w = np.ones(len(y))
    c = np.zeros(X.shape[1])
    for _ in range(50):
        sw = np.sqrt(w)
        c, *_ = np.linalg.lstsq(X * sw[:, None], y * sw, rcond=None)
        w = 1.0 / np.maximum(np.abs(y - X @ c), 1e-6)
    return c


def _nonnegative_fit(X: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The median fit with every coefficient >= 0: a negative one is dropped (0) and the rest refitted."""
    keep = list(range(X.shape[1]))
    coef = np.zeros(X.shape[1])
    while keep:
        # Columns that are all zero (no attempts outside adaptive) carry no information: 0.
        keep = [k for k in keep if np.any(X[:, k] != 0.0)]
        c = _median_fit(X[:, keep], y)
        if np.all(c >= 0.0):
            coef[keep] = c
            return coef
        keep.pop(int(np.argmin(c)))
    return coef


def _sig(v: float) -> float:
    return float(f"{v:.3g}")


def _run(scene, latency: str):
    c = scene.controller
    c.latency = getattr(_core.LatencyModel, latency)
    scene.controller = c
    sim = hs.Simulator(scene)
    t0 = time.perf_counter()
    res = sim.run()
    return res, res.time / (time.perf_counter() - t0)


def collect(families: List[str], methods: List[str], scenes: int) -> List[Dict]:
    rows = []
    for name in families:
        fam = load_family(ROOT / "scenarios" / "families" / f"{name}.yaml")
        for i in range(scenes):
            gs = fam.scene(i, fam.seed + DEV_SEED_OFFSET)
            apply_sensing(gs.raw, "realistic")
            try:
                sc = gs.scenario()
            except Exception as e:  # noqa: BLE001 - a scene without a preplanned path is skipped, and said
                print(f"{name} #{i}: skipped ({type(e).__name__}: {e})", file=sys.stderr)
                continue
            for m in methods:
                scene = sc.scene(m)
                apply_latency_coefficients(scene, m)
                charged, rtf_charged = _run(scene, "modelled")
                free, rtf_free = _run(sc.scene(m), "none")
                recs = [{"wall": r.wall_time, "work": r.work, "attempts": r.attempts,
                         "iterations": int(r.planner_iterations), "global": bool(r.global_plan),
                         "cost": r.cost} for r in charged.replans_log]
                rows.append({"family": name, "scene": i, "method": m, "replans": recs,
                             "rtf_modelled": rtf_charged, "rtf_none": rtf_free,
                             "outcome_modelled": charged.outcome, "outcome_none": free.outcome})
                print(f"{name} #{i} {m}: {len(recs)} replans, rtf {rtf_charged:.0f}x charged / {rtf_free:.0f}x "
                      f"free, {charged.outcome} / {free.outcome}", file=sys.stderr, flush=True)
    return rows


def fit(rows: List[Dict], methods: List[str]) -> Dict[str, Dict[str, float]]:
    out: Dict[str, Dict[str, float]] = {}
    for m in methods:
        recs = [r for row in rows if row["method"] == m for r in row["replans"] if not r["global"]]
        if not recs:
            continue
        X = np.array([[1.0, r["work"], r["attempts"]] for r in recs])
        y = np.array([r["wall"] for r in recs])
        c = _nonnegative_fit(X, y)
        out[m] = {"latency_base": _sig(c[0]), "latency_per_work": _sig(c[1]), "latency_per_attempt": _sig(c[2])}
    glob = [(row["method"], r) for row in rows for r in row["replans"] if r["global"] and row["method"] in out]
    if glob:
        X = np.array([[1.0, r["iterations"]] for _, r in glob])
        y = np.array([r["wall"] - (out[m]["latency_base"] + out[m]["latency_per_work"] * r["work"]
                                   + out[m]["latency_per_attempt"] * r["attempts"]) for m, r in glob])
        c = _nonnegative_fit(X, y)
        out["global"] = {"latency_global_base": _sig(c[0]), "latency_per_planner_iteration": _sig(c[1]),
                         "replans": len(glob)}
    return out


def modelled(r: Dict, coef: Dict[str, float], glob: Dict[str, float]) -> float:
    c = coef["latency_base"] + coef["latency_per_work"] * r["work"] + coef["latency_per_attempt"] * r["attempts"]
    if r["global"]:
        c += glob.get("latency_global_base", 0.0) + glob.get("latency_per_planner_iteration", 0.0) * r["iterations"]
    return c


def table(rows: List[Dict], coefs: Dict) -> Dict[str, Dict[str, Dict]]:
    out: Dict[str, Dict[str, Dict]] = {}
    glob = coefs.get("global", {})
    for row in rows:
        out.setdefault(row["family"], {}).setdefault(row["method"], {"runs": []})["runs"].append(row)
    for fam, per in out.items():
        for m, d in per.items():
            runs = d.pop("runs")
            wall = np.array([r["wall"] for run in runs for r in run["replans"]])
            mod = np.array([modelled(r, coefs[m], glob) for run in runs for r in run["replans"]]) if m in coefs else wall
            d.update(scenes=len(runs), corrections=int(len(wall)),
                     measured_median_s=float(np.median(wall)) if len(wall) else None,
                     measured_p99_s=float(np.percentile(wall, 99)) if len(wall) else None,
                     modelled_median_s=float(np.median(mod)) if len(mod) else None,
                     modelled_p99_s=float(np.percentile(mod, 99)) if len(mod) else None,
                     rtf_latency_modelled_median=statistics.median(r["rtf_modelled"] for r in runs),
                     rtf_latency_none_median=statistics.median(r["rtf_none"] for r in runs),
                     rtf_latency_modelled_min=min(r["rtf_modelled"] for r in runs),
                     reached_latency_modelled=sum(r["outcome_modelled"] == "reached" for r in runs),
                     reached_latency_none=sum(r["outcome_none"] == "reached" for r in runs))
    return out


def markdown(result: Dict) -> str:
    lines = ["| family | method | scenes | corrections | measured median / p99 [ms] | modelled median / p99 [ms] "
             "| real-time factor, latency modelled / none (median) | reached, modelled / none |",
             "|---|---|---:|---:|---:|---:|---:|---:|"]
    for fam, per in result["families"].items():
        for m, d in per.items():
            if not d["corrections"]:
                continue
            lines.append(f"| {fam} | {m} | {d['scenes']} | {d['corrections']} | {1e3 * d['measured_median_s']:.1f} / "
                         f"{1e3 * d['measured_p99_s']:.1f} | {1e3 * d['modelled_median_s']:.1f} / "
                         f"{1e3 * d['modelled_p99_s']:.1f} | {d['rtf_latency_modelled_median']:.0f}× / "
                         f"{d['rtf_latency_none_median']:.0f}× | {d['reached_latency_modelled']} / "
                         f"{d['reached_latency_none']} |")
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--families", default="doorway,clutter_aisle,slalom,corridor_turn,barn,map")
    ap.add_argument("--methods", default="hyperelliptic,baseline,adaptive,se2_replan")
    ap.add_argument("--scenes", type=int, default=4)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "correction_cost.json"))
    a = ap.parse_args()
    if a.scenes < 1:
        ap.error("--scenes must be >= 1")
    families, methods = a.families.split(","), a.methods.split(",")
    rows = collect(families, methods, a.scenes)
    coefs = fit(rows, methods)
    result = {"command": "python benchmarks/correction_cost.py " + " ".join(sys.argv[1:]),
              "sensing": "realistic (hyperspring/evaluation/sensing.py)", "dev_seed_offset": DEV_SEED_OFFSET,
              "cpu_count": os.cpu_count(), "load_average_end": round(os.getloadavg()[0], 2),
              "fit": coefs, "families": table(rows, coefs)}
    atomic_write_text(Path(a.out), json.dumps(result, indent=2) + "\n")
    atomic_write_text(Path(a.out).with_suffix(".md"), "# Correction cost (`" + result["command"] + "`)\n\n"
                      f"Realistic sensing, {a.scenes} development scenes per family; load average "
                      f"{result['load_average_end']} at the end on {os.cpu_count()} cores.\n\n" + markdown(result))
    print(markdown(result))
    print(json.dumps(coefs, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
