"""How far `adaptive` overruns its time_budget on a large case (docs/reliability.md, "Limits").

The case: robot 1's path straight along y = 0 for LENGTH m in N poses, obstacle points every
1 cm at y = 0.1 (inside the object's band all along: nothing certifies, every certificate,
sweep and lattice search is large), 20 000 iterations. For each budget, REPEATS corrections;
prints the median and the largest wall time and overrun (wall time − budget), and whether
each result says budget_exhausted. Usage:
    python benchmarks/adaptive_budget_overrun.py [--n 20000] [--length 200] [--repeats 5]
        [--budgets 0.05,0.2,1.0]
"""
import argparse
import statistics
import time

import numpy as np

import hyperspring as hs


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=20000, help="poses (default 20000)")
    ap.add_argument("--length", type=float, default=200.0, help="path length [m] (default 200)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--budgets", default="0.05,0.2,1.0", help="time budgets [s], comma-separated")
    a = ap.parse_args()
    P = np.column_stack([np.linspace(0.0, a.length, a.n), np.zeros(a.n)])
    theta = np.zeros(a.n)
    xs = np.arange(0.0, a.length, 0.01)
    pts = np.column_stack([xs, np.full_like(xs, 0.1)])
    pot = hs.HyperellipticPotential(2.0, 0.4, robot_distance=1.5)
    print(f"{a.n} poses over {a.length:g} m, {len(pts)} points, {a.repeats} repeats per budget")
    print(f"{'budget [s]':>10} {'median [s]':>11} {'max [s]':>8} {'median overrun [s]':>19} {'max overrun [s]':>16}"
          f"  budget_exhausted  attempts")
    for budget in (float(b) for b in a.budgets.split(",")):
        s = hs.OptimizerSettings(iterations=20000, tolerance=0.0,
                                 adaptive=hs.AdaptiveSettings(time_budget=budget, max_attempts=50))
        walls, flags, attempts = [], [], []
        for _ in range(a.repeats):
            t0 = time.perf_counter()
            r = hs.correct_path(pot, P, theta, pts, method="adaptive", settings=s)
            walls.append(time.perf_counter() - t0)
            flags.append(r.budget_exhausted)
            attempts.append(len(r.attempts))
        med = statistics.median(walls)
        print(f"{budget:>10.3f} {med:>11.3f} {max(walls):>8.3f} {med - budget:>19.3f} {max(walls) - budget:>16.3f}"
              f"  {sum(flags)}/{len(flags):<15} {statistics.median(attempts):g}")


if __name__ == "__main__":
    main()
