"""Prints the closed-loop result hash (SimulationResult.hash()) of every shipped
scenario with every method, then one line over all of them. Run it before and
after a refactor: equal hashes mean bit-identical closed-loop runs.

Usage: python benchmarks/closed_loop_fingerprint.py [SCENARIO.yaml ...]
"""
import sys
from pathlib import Path

import hyperspring as hs
from hyperspring.scenario import load_scenario

root = Path(__file__).resolve().parents[1]
files = sys.argv[1:] or [str(root / "scenarios" / f"{n}.yaml") for n in ("paper", "doorway", "depot")]
total = 1469598103934665603
for f in files:
    sc = load_scenario(f)
    for m in ("hyperelliptic", "baseline", "none"):
        sim = hs.Simulator(sc.scene(m))
        sim.run()
        r = sim.result()
        h = r.hash()
        total = ((total ^ h) * 1099511628211) % (1 << 64)
        print(f"{Path(f).stem:10s} {m:14s} {h:016x} reached={r.reached_goal} collided={r.collided} min_clearance={r.min_clearance:.6f}")
print(f"ALL {total:016x}")
