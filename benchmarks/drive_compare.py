"""Closed-loop outcome with the paper's off-axle differential drive next to the omni disc,
and with the SE(2) preplanned path next to the scene's own (waypoints or A*).

For the paper, doorway and depot scenes (and corridor_turn, slalom), every method, full settings:
collided, reached goal, min clearance, time, max formation error, max joint force.
Writes benchmarks/results/drive_compare.json and prints the markdown tables of docs/simulator.md
and docs/planner.md.  Usage: .venv/bin/python benchmarks/drive_compare.py
"""
import json
from pathlib import Path

import hyperspring as hs
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENES = ("paper", "doorway", "depot", "corridor_turn", "slalom")
METHODS = ("hyperelliptic", "baseline", "none")


def run(scene):
    r = hs.simulate(scene)
    return {"collided": bool(r.collided), "reached": bool(r.reached_goal), "dropped": bool(r.dropped),
            "min_clearance": float(r.min_clearance), "time": float(r.time),
            "max_formation_error_mm": 1e3 * float(r.max_formation_error), "max_joint_force": float(r.max_joint_force)}


def main():
    rows = []
    for name in SCENES:
        sc = load_scenario(ROOT / f"scenarios/{name}.yaml")
        for method in METHODS:
            for drive in ("omni", "differential_offset"):
                scene = sc.scene(method)
                scene.robot.drive = drive
                rows.append({"scene": name, "method": method, "drive": drive, "path": "scene", **run(scene)})
            # The SE(2) preplanned path on the prior map (omni robots).
            scene = sc.scene(method)
            settings = hs.se2_settings_for(scene, hs.Se2PlannerSettings(margin=0.05, iterations=50000, seed=0))
            try:
                plan = hs.plan_se2(scene.prior_obstacles(), scene.start, scene.goal, hs.se2_system_for(scene), settings)
            except ValueError as e:
                rows.append({"scene": name, "method": method, "drive": "omni", "path": "se2", "error": str(e)})
                continue
            if plan.solved:
                scene.path_poses = plan.object_poses
                rows.append({"scene": name, "method": method, "drive": "omni", "path": "se2", **run(scene)})
    (ROOT / "benchmarks/results/drive_compare.json").write_text(json.dumps(rows, indent=1))
    yn = lambda b: "yes" if b else "no"  # noqa: E731
    print("| scene | method | drive | collided | reached goal | min clearance [m] | time [s] | max form. err [mm] | max joint force [N] |")
    print("|---|---|---|---|---|---:|---:|---:|---:|")
    for r in rows:
        if r["path"] != "scene":
            continue
        print(f"| {r['scene']} | {r['method']} | {r['drive']} | {yn(r['collided'])} | {yn(r['reached'])} | "
              f"{r['min_clearance']:+.3f} | {r['time']:.1f} | {r['max_formation_error_mm']:.1f} | {r['max_joint_force']:.0f} |")
    print()
    print("| scene | method | preplanned path | collided | reached goal | min clearance [m] | time [s] |")
    print("|---|---|---|---|---|---:|---:|")
    for r in rows:
        if r["drive"] != "omni":
            continue
        if "error" in r:
            print(f"| {r['scene']} | {r['method']} | SE(2) | — | — | — | — | {r['error']}")
            continue
        label = "SE(2)" if r["path"] == "se2" else "scene's"
        print(f"| {r['scene']} | {r['method']} | {label} | {yn(r['collided'])} | {yn(r['reached'])} | "
              f"{r['min_clearance']:+.3f} | {r['time']:.1f} |")


if __name__ == "__main__":
    main()
