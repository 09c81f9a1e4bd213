"""Load scenarios/doorway.yaml, optimise its preplanned path and certify it.

The Python twin of examples/doorway.cpp: the real doorway is 0.40 m above the mapped
one; the hyperelliptic potential and the virtual springs bend the straight preplanned
path through the real door, and the exact collision certificate decides. The obstacle
points (laser stand-ins) are the truth's boundary points every 2 cm.
Usage: python examples/doorway.py [scenario.yaml]. Exit 0 when the preplanned path
collides and the optimised one is certified collision-free, 1 otherwise.
"""
import sys
from pathlib import Path

import numpy as np

import hyperspring as hs
from hyperspring.scenario import load_scenario, obstacle_boundary_points

path = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[1] / "scenarios" / "doorway.yaml"
sc = load_scenario(path)
pre = sc.preplanned()
points = obstacle_boundary_points(sc.obstacles, sc.workspace, 0.02)
optimizer = hs.SpringPathOptimizer(sc.potential_object(), sc.optimizer_settings("hyperelliptic"))
result = optimizer.optimize(pre.P, pre.theta, points)
L, H, truth = sc.object["length"], sc.object["width"], sc.true_obstacles()
before = hs.certify_path(pre.object_poses, L, H, truth)
after = hs.certify_path(np.asarray(result.object_poses), L, H, truth)
print(f"{sc.name}: {len(points)} obstacle points")
print(f"preplanned: min clearance {before.min_clearance:+.4f} m "
      f"({'collision-free' if before.collision_free else 'collides'})")
print(f"optimised:  min clearance {after.min_clearance:+.4f} m "
      f"({'collision-free' if after.collision_free else 'collides'}), {result.sweeps} sweeps")
sys.exit(0 if (not before.collision_free and after.collision_free) else 1)
