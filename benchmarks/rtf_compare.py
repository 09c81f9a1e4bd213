"""Closed-loop real-time factor of two builds side by side in one run, and whether their results
agree exactly. BASELINE is a directory holding another build's `hyperspring` package (for
example `pip install --no-deps --target /tmp/base .` in a checkout of the other revision); the
current one is the package this interpreter imports. Every run happens in a fresh worker
process (the build is chosen by PYTHONPATH), the two builds alternating run by run, so both see
the same machine load. Each worker times Simulator.run() only (imports and setup excluded) and
returns the outcome, the step count and the final true and believed poses, which must be
bit-identical between the builds for a pure speed-up.

Suites (the scenes and settings of closed_loop_rtf.py, localization_rtf.py and movers_rtf.py):
  closed_loop   ideal sensing, methods adaptive and hyperelliptic
  localization  realistic sensing (drift, laser noise) and latency, adaptive, map_correction and ekf
  movers        scenarios/doorway.yaml with 0 and 10 people, adaptive and none

    .venv/bin/python benchmarks/rtf_compare.py --baseline DIR [--suites closed_loop,localization,movers]
        [--reps 3] [--scenes paper,doorway,...] [--out-dir benchmarks/results]
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Any, Dict, List, Tuple

ROOT = Path(__file__).resolve().parents[1]
SCENES = ("paper", "doorway", "depot", "corridor_turn", "slalom")
TITLES = {"closed_loop": ("closed_loop_rtf.md", "Closed-loop real-time factor, ideal sensing"),
          "localization": ("localization_rtf.md", "Closed-loop real-time factor by localiser, realistic sensing"),
          "movers": ("movers_rtf.md", "Closed-loop real-time factor with movers")}


def worker(case: Dict[str, Any]) -> Dict[str, Any]:
    """One run of `case` in this process; its wall time and what must agree between builds."""
    import time

    import hyperspring as hs
    from hyperspring.scenario import load_scenario

    realistic = case["suite"] == "localization"
    sc = load_scenario(ROOT / "scenarios" / f"{case['scene']}.yaml").with_overrides(method=case["method"],
                                                                                   realistic=realistic)
    scene = sc.scene()
    if realistic:
        loc = scene.localization
        loc.model = case["localizer"]
        scene.localization = loc
    if case.get("movers"):
        sys.path.insert(0, str(ROOT / "benchmarks"))
        import movers_rtf  # the benchmark's own people (benchmarks/ is no package)

        scene.movers = movers_rtf.people(case["movers"])
    sim = hs.Simulator(scene)
    t0 = time.perf_counter()
    r = sim.run()
    wall = time.perf_counter() - t0
    st = sim.state()
    return {"wall": wall, "time": r.time, "reached": bool(r.reached_goal), "collided": bool(r.collided),
            "steps": int(st.step), "replans": int(r.replans), "outcome": str(r.outcome),
            "object": [float(x) for x in st.object_true], "believed": [float(x) for x in st.object_believed],
            "min_clearance": float(r.min_clearance)}


def cases(suite: str, scenes: List[str], movers: int) -> List[Dict[str, Any]]:
    if suite == "closed_loop":
        return [{"suite": suite, "scene": s, "method": m} for s in scenes for m in ("adaptive", "hyperelliptic")]
    if suite == "localization":
        return [{"suite": suite, "scene": s, "method": "adaptive", "localizer": m}
                for s in scenes for m in ("map_correction", "ekf")]
    if suite == "movers":
        return [{"suite": suite, "scene": "doorway", "method": m, "movers": n} for m in ("adaptive", "none")
                for n in (0, movers)]
    raise SystemExit(f"unknown suite {suite!r}: expected closed_loop, localization or movers")


def run(case: Dict[str, Any], package_dir: str) -> Dict[str, Any]:
    env = dict(os.environ)
    if package_dir:
        env["PYTHONPATH"] = package_dir + os.pathsep + env.get("PYTHONPATH", "")
    out = subprocess.run([sys.executable, __file__, "--worker", json.dumps(case)], env=env, check=True,
                         capture_output=True, text=True, cwd=str(ROOT))
    return json.loads(out.stdout.strip().splitlines()[-1])


def label(case: Dict[str, Any]) -> Tuple[str, str]:
    what = case.get("localizer") or case["method"]
    if case["suite"] == "movers":
        return case["method"], str(case["movers"])
    return case["scene"], what


def factor_cell(runs: List[Dict[str, Any]]) -> Tuple[float, str]:
    f = [r["time"] / r["wall"] for r in runs]
    return statistics.median(f), f"{statistics.median(f):.0f}× ({min(f):.0f}–{max(f):.0f})"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--baseline", help="directory holding the baseline build's hyperspring package")
    ap.add_argument("--suites", default="closed_loop,localization,movers")
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--movers", type=int, default=10)
    ap.add_argument("--out-dir", default=str(ROOT / "benchmarks" / "results"))
    a = ap.parse_args()
    if a.worker:
        print(json.dumps(worker(json.loads(a.worker))))
        return 0
    if not a.baseline or not (Path(a.baseline) / "hyperspring" / "__init__.py").is_file():
        print("rtf_compare: --baseline must name a directory that holds a hyperspring package", file=sys.stderr)
        return 2
    if a.reps < 1:
        print(f"rtf_compare: --reps must be >= 1, got {a.reps}", file=sys.stderr)
        return 2
    command = "python benchmarks/rtf_compare.py " + " ".join(sys.argv[1:])
    for suite in a.suites.split(","):
        header = ("| scene | localiser |" if suite == "localization" else "| method | movers |" if suite == "movers"
                  else "| scene | method |")
        rows = [header + " reached goal | collided | results identical | baseline RTF, median (min–max) | "
                "this build RTF, median (min–max) | speed-up |", "|---|---|---|---|---|---:|---:|---:|"]
        for case in cases(suite, a.scenes.split(","), a.movers):
            side: Dict[str, List[Dict[str, Any]]] = {"base": [], "new": []}
            for _ in range(a.reps):
                side["base"].append(run(case, str(Path(a.baseline).resolve())))
                side["new"].append(run(case, ""))
            keys = ("time", "reached", "collided", "steps", "replans", "outcome", "object", "believed",
                    "min_clearance")
            same = all({k: r[k] for k in keys} == {k: side["base"][0][k] for k in keys}
                       for r in side["base"] + side["new"])
            mb, cb = factor_cell(side["base"])
            mn, cn = factor_cell(side["new"])
            first, second = label(case)
            r0 = side["new"][0]
            rows.append(f"| {first} | {second} | {r0['reached']} | {r0['collided']} | {'yes' if same else 'NO'} | "
                        f"{cb} | {cn} | {mn / mb:.2f} |")
            print(rows[-1], flush=True)
        name, title = TITLES[suite]
        text = (f"# {title} (`{command}`)\n\n"
                f"Baseline and this build side by side in one run, {a.reps} runs each per row, alternating, one "
                f"fresh process per run (Simulator.run() timed); load average {os.getloadavg()[0]:.1f} at the end "
                f"on {os.cpu_count()} cores shared with other work. \"results identical\": time, outcome, step "
                "count, replans, final true and believed poses and minimum clearance equal bit for bit across "
                "all runs of both builds.\n\n" + "\n".join(rows) + "\n")
        out = Path(a.out_dir) / name
        tmp = out.with_name(out.name + ".tmp")
        tmp.write_text(text)
        os.replace(tmp, out)
        print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
