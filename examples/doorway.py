"""Optimise a preplanned path through an offset doorway and certify it.

The Python twin of examples/doorway.cpp (same scene as scenarios/doorway.yaml):
the real doorway is 0.40 m above the mapped one; the hyperelliptic potential and
the virtual springs bend the straight preplanned path through the real door, and
the exact collision certificate decides. Exit 0 when the preplanned path
collides and the optimised one is certified collision-free, 1 otherwise.
"""
import sys

import numpy as np

import hyperspring as hs

L, H, C = 2.0, 0.4, 1.5  # object length, width, robot distance [m]
walls = [hs.make_box(np.array([3.0, 0.45]), 0.2, 2.9), hs.make_box(np.array([3.0, 3.95]), 0.2, 2.1)]
truth = hs.Obstacles(polygons=walls)

centres = np.asarray(hs.resample_polyline(np.array([[0.0, 2.0], [6.0, 2.0]]), 30))
theta = np.zeros(len(centres))
pre = np.column_stack([centres, theta])
P = centres - [C / 2.0, 0.0]  # robot 1 at s1 = -C/2

points = []
for poly in walls:  # edge samples every 2 cm: stand-ins for laser returns
    v = np.asarray(poly.vertices)
    for a, b in zip(v, np.roll(v, -1, axis=0)):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / 0.02)))
        points.append(a + (b - a) * (np.arange(n)[:, None] / n))
points = np.ascontiguousarray(np.vstack(points))

optimizer = hs.SpringPathOptimizer(hs.HyperellipticPotential(L, H, robot_distance=C), hs.OptimizerSettings())
result = optimizer.optimize(np.ascontiguousarray(P), theta, points)
before = hs.certify_path(pre, L, H, truth)
after = hs.certify_path(np.asarray(result.object_poses), L, H, truth)
print(f"preplanned: min clearance {before.min_clearance:+.4f} m "
      f"({'collision-free' if before.collision_free else 'collides'})")
print(f"optimised:  min clearance {after.min_clearance:+.4f} m "
      f"({'collision-free' if after.collision_free else 'collides'}), {result.sweeps} sweeps, {len(points)} points")
sys.exit(0 if (not before.collision_free and after.collision_free) else 1)
