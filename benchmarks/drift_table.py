"""The shipped scenes under localisation drift and laser noise,
before (open-loop drift, independent formation: no map correction) and
after (the defaults: map correction, automatic -> relative formation with compliance).

Usage: python benchmarks/drift_table.py [--seeds 20] [--drift-xy 0.03] [--drift-theta 0.015]
                                        [--noise 0.02] [--method hyperelliptic] [--markdown]
"""
import argparse
import time
from pathlib import Path

import numpy as np

import hyperspring as hs
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENES = ("paper", "doorway", "depot")


def configure(scene, seed, args, after):
    scene.seed = seed
    loc = scene.localization
    loc.drift_xy, loc.drift_theta = args.drift_xy, args.drift_theta
    if not after:
        loc.model = "open_loop_drift"
    scene.localization = loc
    laser = scene.laser
    laser.noise_std = args.noise
    scene.laser = laser
    ctl = scene.controller
    if not after:
        ctl.formation = hs.sim.FormationControl.independent
    scene.controller = ctl
    return scene


def measure(name, args, after):
    sc = load_scenario(str(ROOT / "scenarios" / f"{name}.yaml"))
    rows = []
    for seed in range(args.seeds):
        sim = hs.Simulator(configure(sc.scene(args.method), seed, args, after))
        r = sim.run()
        rows.append(r)
    ok = sum(r.reached_goal and not r.collided and not r.dropped for r in rows)
    return {
        "scene": name,
        "config": "after" if after else "before",
        "success": ok,
        "n": len(rows),
        "reached": sum(r.reached_goal for r in rows),
        "dropped": sum(r.dropped for r in rows),
        "collided": sum(r.collided for r in rows),
        "max_form_mm": 1e3 * max(r.max_formation_error for r in rows),
        "max_force": max(r.max_joint_force for r in rows),
        "final_loc_mm": 1e3 * float(np.median([r.final_localization_error for r in rows])),
        "max_loc_mm": 1e3 * max(r.max_localization_error for r in rows),
        "rejected": sum(r.localization_rejected_few_points + r.localization_rejected_map_mismatch
                        + r.localization_rejected_degenerate for r in rows),
        "corrections": sum(r.localization_corrections for r in rows),
        "rtf": float(np.median([r.real_time_factor for r in rows])),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--drift-xy", type=float, default=0.03)
    ap.add_argument("--drift-theta", type=float, default=0.015)
    ap.add_argument("--noise", type=float, default=0.02)
    ap.add_argument("--method", default="hyperelliptic")
    ap.add_argument("--scenes", nargs="*", default=list(SCENES))
    ap.add_argument("--only", choices=("before", "after", "both"), default="both")
    args = ap.parse_args()
    t0 = time.time()
    print(f"{args.method}, {args.seeds} seeds, drift {args.drift_xy} m/sqrt(m), {args.drift_theta} rad/sqrt(m), "
          f"laser noise {args.noise} m")
    print("| scene | config | success | dropped | collided | max form. err [mm] | max joint force [N] | "
          "median final loc. err [mm] | max loc. err [mm] | registrations ok / rejected | median RTF |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    configs = {"before": (False,), "after": (True,), "both": (False, True)}[args.only]
    for name in args.scenes:
        for after in configs:
            m = measure(name, args, after)
            print(f"| {m['scene']} | {m['config']} | {m['success']}/{m['n']} | {m['dropped']} | {m['collided']} | "
                  f"{m['max_form_mm']:.2f} | {m['max_force']:.0f} | {m['final_loc_mm']:.1f} | {m['max_loc_mm']:.0f} | "
                  f"{m['corrections']} / {m['rejected']} | {m['rtf']:.0f}x |", flush=True)
    print(f"({time.time() - t0:.0f} s wall)")


if __name__ == "__main__":
    main()
