"""Closed-loop real-time factor with each localiser, side by side in one run: the shipped
scenes under their `realistic` overrides (drift 0.03 m/sqrt(m), 0.015 rad/sqrt(m), 2 cm laser
noise), localization.model map_correction and ekf, REPS runs each, interleaved. Prints and
writes the median real-time factor (simulated / wall seconds), its spread and the ratio, and the
same by CPU time (simulated / process CPU seconds), which a loaded machine disturbs less.

    .venv/bin/python benchmarks/localization_rtf.py [--method adaptive] [--reps 3] [--quick]
        [--out benchmarks/results/localization_rtf.md]
"""
from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

import hyperspring as hs
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENES = ("paper", "doorway", "depot", "corridor_turn", "slalom")
MODELS = ("map_correction", "ekf")


def run_once(name: str, method: str, model: str, quick: bool):
    sc = load_scenario(ROOT / "scenarios" / f"{name}.yaml").with_overrides(method=method, realistic=True, quick=quick)
    s = sc.scene()
    loc = s.localization
    loc.model = model
    s.localization = loc
    sim = hs.Simulator(s)
    t0, c0 = time.perf_counter(), time.process_time()
    result = sim.run()
    return result, time.perf_counter() - t0, time.process_time() - c0  # the whole run, the setup excluded


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--method", default="adaptive")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="the scenes' quick overrides")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "localization_rtf.md"))
    a = ap.parse_args()
    rows = ["| scene | localiser | reached goal | real-time factor, median (min–max) | ekf / map_correction | "
            "real-time factor by CPU time, median | ekf / map_correction (CPU) |",
            "|---|---|---|---:|---:|---:|---:|"]
    for name in SCENES:
        factors = {m: [] for m in MODELS}
        cpu = {m: [] for m in MODELS}
        reached = {}
        for _ in range(a.reps):
            for m in MODELS:  # interleaved: both see the same load
                r, wall, used = run_once(name, a.method, m, a.quick)
                factors[m].append(r.time / wall)
                cpu[m].append(r.time / max(used, 1e-9))
                reached[m] = r.reached_goal
        med = {m: statistics.median(f) for m, f in factors.items()}
        cmed = {m: statistics.median(f) for m, f in cpu.items()}
        for m in MODELS:
            ratio = f"{med['ekf'] / med['map_correction']:.2f}" if m == "ekf" else ""
            cratio = f"{cmed['ekf'] / cmed['map_correction']:.2f}" if m == "ekf" else ""
            rows.append(f"| {name} | {m} | {reached[m]} | {med[m]:.0f}× ({min(factors[m]):.0f}–{max(factors[m]):.0f}) | {ratio} | "
                        f"{cmed[m]:.0f}× | {cratio} |")
            print(rows[-1], flush=True)
    load = os.getloadavg()[0]
    text = ("# Closed-loop real-time factor by localiser (`python benchmarks/localization_rtf.py`)\n\n"
            f"Method {a.method}, realistic overrides{', quick overrides' if a.quick else ''}; {a.reps} runs per scene "
            f"and localiser, interleaved in one process; load average {load:.1f} at the end on {os.cpu_count()} cores.\n\n"
            + "\n".join(rows) + "\n")
    out = Path(a.out)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, out)
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
