"""Load the doorway scenario, optimise its preplanned path and certify it.

The Python twin of examples/doorway.cpp: the real doorway is 0.40 m above the mapped
one; the hyperelliptic potential and the virtual springs bend the straight preplanned
path through the real door, and the exact collision certificate decides. The obstacle
points (laser stand-ins) are the truth's boundary points every 2 cm.
Usage: python doorway.py [SCENARIO] [--plot FILE]  (SCENARIO: a file or a shipped name,
default the shipped doorway; --plot draws the result, needs hyperspring[plot]). Exit 0 when
the preplanned path collides and the optimised one is certified collision-free, 1 otherwise.
"""
import sys

import numpy as np

import hyperspring as hs
from hyperspring.scenario import load_scenario, obstacle_boundary_points


def main(argv):
    plot = argv[argv.index("--plot") + 1] if "--plot" in argv else None
    names = [a for i, a in enumerate(argv) if a != "--plot" and (i == 0 or argv[i - 1] != "--plot")]
    sc = load_scenario(names[0] if names else "doorway")  # a file, or a scenario shipped in the package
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
    if plot:
        print("figure:", hs.plot_result(result, points, plot, length=L, width=H,
                                        robot_radius=sc.robots["radius"], preplanned=pre.P))
    return 0 if (not before.collision_free and after.collision_free) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
